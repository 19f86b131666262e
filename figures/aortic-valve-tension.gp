# caption: Emergent tension in one leaflet of the predicted loaded configuration at $N = 384$ (paper, Fig.~\texttt{aortic\_valve\_tension}), drawn on the 3-D loaded leaflet, seen from the aortic side: circumferential, fibre-direction link tension (left) and radial, cross-fibre tension (right), in $10^3$~dyn as in the paper; the colour scale of each runs from 0 to its maximum over the valve (1.30e4 and 1.56e3~dyn). (The black every-eighth curves are plotted but mostly hidden by the surface.) The radial tension is about ten times lower. The commissure columns, which carry no radial link, take their neighbour's colour. Data: \texttt{leaflet0.dat}.
set terminal pdfcairo size 6.5in,3.0in font ',9' noenhanced
set output out.'/aortic-valve-tension.pdf'
L0 = design.'/leaflet0.dat'; M0 = design.'/leaflet0_mesh8.dat'
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key
set pm3d depthorder border retrace corners2color mean
set palette rgbformulae 33,13,10
set colorbox vertical
set multiplot layout 1,2
set view 60, 150, 1.7
set title 'circumferential tension (10^3 dyn)'
set cbrange [0:13]
splot L0 u 3:4:5:($6/1e3) w pm3d, M0 u 1:2:3 w l lc 'black' lw 0.8
set title 'radial tension (10^3 dyn)'
set cbrange [0:1.6]
splot L0 u 3:4:5:($7/1e3) w pm3d, M0 u 1:2:3 w l lc 'black' lw 0.8
unset multiplot
