# caption: The predicted loaded configuration at $N = 384$, 60~mmHg (paper, Fig.~\texttt{aortic\_closed}): from above (left), at an angle (centre) and one leaflet only (right). The paper also draws every eighth fibre and cross-fibre curve in black; ours are plotted but hidden by the depth-sorted surface (an open defect of this figure). The leaflets interpenetrate near the free edge, as in the paper, since no contact is modelled at this stage. Data: \texttt{loaded.dat}, \texttt{leaflet0.dat}, \texttt{*\_mesh8.dat}.
set terminal pdfcairo size 6.5in,2.6in font ',8' noenhanced
set output out.'/aortic-closed.pdf'
L = design.'/loaded.dat'; M = design.'/loaded_mesh8.dat'
L0 = design.'/leaflet0.dat'; M0 = design.'/leaflet0_mesh8.dat'
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key; unset colorbox
set pm3d depthorder border retrace lighting primary 0.5 specular 0.2
set palette defined (0 '#9ab8d8', 1 '#9ab8d8')
set style fill solid 1.0 noborder
set multiplot layout 1,3 margins 0.0,1.0,0.02,0.92 spacing 0.0
set title 'from above'
set view 0, 0, 1.45
splot L u 3:4:5:(0) w pm3d, M u 1:2:3 w l lc 'black' lw 1
set title 'at an angle'
set view 55, 35, 1.45
splot L u 3:4:5:(0) w pm3d, M u 1:2:3 w l lc 'black' lw 1
set title 'one leaflet'
set view 80, 330, 1.15
splot L0 u 3:4:5:(0) w pm3d, M0 u 1:2:3 w l lc 'black' lw 1
unset multiplot
