# caption: Emergent tension in one leaflet of the predicted loaded configuration at $N = 384$ (paper, Fig.~\texttt{aortic\_valve\_tension}), drawn on the 3-D loaded leaflet, seen from the aortic side: circumferential, fibre-direction link tension (left) and radial, cross-fibre tension (right), in $10^3$~dyn as in the paper; the colour scale of each runs from 0 to its maximum over the valve (1.30e4 and 1.56e3~dyn). Black: every eighth fibre and cross-fibre curve, drawn as thin cells of the depth-sorted surface (\texttt{figures/mesh-strips.awk}). The radial tension is about ten times lower. The commissure columns, which carry no radial link, take their neighbour's colour. Data: \texttt{leaflet0.dat}.
set terminal pdfcairo size 6.5in,3.0in font ',9' enhanced
set output out.'/aortic-valve-tension.pdf'
# the leaflet with thin flagged cells along every 8th fibre / cross-fibre (figures/mesh-strips.awk)
L0 = '< awk -f figures/mesh-strips.awk '.design.'/leaflet0.dat'
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key
set pm3d depthorder border retrace corners2color c1
# palette rgbformulae 33,13,10 written out, so that a cell's colour can be given directly
# (black on the every-eighth curves, the palette elsewhere)
set palette rgbformulae 33,13,10
clip(x) = x < 0 ? 0 : (x > 1 ? 1 : x)
rgb(x) = int(255*clip(abs(2*x - 0.5)))*65536 + int(255*clip(sin(pi*x)))*256 + int(255*clip(cos(pi/2*x)))
col(v, top, mesh) = mesh > 0.5 ? 0 : rgb(clip(v/top))
set cbtics offset -0.5,0
set multiplot
set view 60, 150, 1.45
set size 0.5, 1; set colorbox vertical user origin 0.44, 0.2 size 0.015, 0.6
set origin 0, 0
set title 'circumferential tension (10^3 dyn)' offset 0,-1
set cbrange [0:13]
splot L0 u 3:4:5:(col($6/1e3, 13, $11)) w pm3d fc rgb variable, L0 u 3:4:5:(1/0):(0) w p lc palette
set origin 0.5, 0; set colorbox vertical user origin 0.94, 0.2 size 0.015, 0.6
set title 'radial tension (10^3 dyn)'
set cbrange [0:1.6]
splot L0 u 3:4:5:(col($7/1e3, 1.6, $11)) w pm3d fc rgb variable, L0 u 3:4:5:(1/0):(0) w p lc palette
unset multiplot
