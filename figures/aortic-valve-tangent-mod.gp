# caption: Emergent tangent modulus at the prescribed strains in one leaflet at $N = 384$ (paper, Fig.~\texttt{aortic\_valve\_tangent\_mod}; estimator of model.md \S C12, the one behind the paper's means 1.43e8 / 5.75e6). Top: circumferential (left) and radial (right) on the same scale, $0$--$4\cdot10^8$~dyn/cm$^2$ (the cap the authors' plotting script uses; higher values near the commissures and annulus are drawn at the cap). Bottom: ratio circumferential/radial, capped at 100 (our choice: the paper's source does not record its cap), and the radial modulus on its own scale $0$--$10^7$~dyn/cm$^2$. (The black every-eighth curves are plotted but mostly hidden by the surface.) Data: \texttt{leaflet0.dat}.
set terminal pdfcairo size 6.5in,5.6in font ',9' noenhanced
set output out.'/aortic-valve-tangent-mod.pdf'
L0 = design.'/leaflet0.dat'; M0 = design.'/leaflet0_mesh8.dat'
cap(x, c) = x > c ? c : x
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key
set pm3d depthorder border retrace corners2color mean
set palette rgbformulae 33,13,10
set colorbox vertical
set multiplot layout 2,2
set view 60, 150, 1.7
lines = "M0 u 1:2:3 w l lc 'black' lw 0.8"
set title 'circumferential tangent modulus (10^8 dyn/cm^2)'
set cbrange [0:4]
splot L0 u 3:4:5:(cap($8, 4e8)/1e8) w pm3d, @lines
set title 'radial tangent modulus (10^8 dyn/cm^2)'
splot L0 u 3:4:5:(cap($9, 4e8)/1e8) w pm3d, @lines
set title 'ratio circumferential / radial'
set cbrange [0:100]
splot L0 u 3:4:5:(cap($10, 100)) w pm3d, @lines
set title 'radial tangent modulus, rescaled (10^7 dyn/cm^2)'
set cbrange [0:1]
splot L0 u 3:4:5:(cap($9, 1e7)/1e7) w pm3d, @lines
unset multiplot
