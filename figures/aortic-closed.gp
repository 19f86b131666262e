# caption: The predicted loaded configuration at $N = 384$, 60~mmHg (paper, Fig.~\texttt{aortic\_closed}): from above (left), at an angle (centre) and one leaflet only (right). Black: every eighth fibre and cross-fibre curve, as in the paper, drawn as thin cells of the depth-sorted surface (\texttt{figures/mesh-strips.awk}). The leaflets interpenetrate near the free edge, as in the paper, since no contact is modelled at this stage. Data: \texttt{loaded.dat}, \texttt{leaflet0.dat}.
set terminal pdfcairo size 6.5in,2.9in font ',8' noenhanced
set output out.'/aortic-closed.pdf'
# the surfaces with thin flagged cells along every 8th fibre / cross-fibre (figures/mesh-strips.awk)
L = '< awk -f figures/mesh-strips.awk '.design.'/loaded.dat'
L0 = '< awk -f figures/mesh-strips.awk '.design.'/leaflet0.dat'
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key; unset colorbox
set pm3d depthorder border retrace corners2color c1 lighting primary 0.5 specular 0.2
set style fill solid 1.0 noborder
col(mesh) = mesh > 0.5 ? 0 : 0x9ab8d8
# (no multiplot margins: with fixed margins gnuplot fills each panel and ignores the view's scale)
set multiplot layout 1,3
set lmargin 0; set rmargin 0; set tmargin 1.5; set bmargin 0
set title 'from above'
set view 0, 0, 1.5
splot L u 3:4:5:(col($6)) w pm3d fc rgb variable
set title 'at an angle'
set view 55, 35, 1.45
splot L u 3:4:5:(col($6)) w pm3d fc rgb variable
set title 'one leaflet'
set view 80, 330, 1.45
splot L0 u 3:4:5:(col($11)) w pm3d fc rgb variable
unset multiplot
