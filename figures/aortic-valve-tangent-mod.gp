# caption: Emergent tangent modulus at the prescribed strains in one leaflet at $N = 384$ (paper, Fig.~\texttt{aortic\_valve\_tangent\_mod}; estimator of model.md \S C12, the one behind the paper's means 1.43e8 / 5.75e6). Top: circumferential (left) and radial (right) on the same scale, $0$--$4\cdot10^8$~dyn/cm$^2$ (the cap the authors' plotting script uses; higher values near the commissures and annulus are drawn at the cap). Bottom: ratio circumferential/radial, capped at 100 (our choice: the paper's source does not record its cap), and the radial modulus on its own scale $0$--$10^7$~dyn/cm$^2$ (larger values, in the rows nearest the annulus, drawn at the cap). Black: every eighth fibre and cross-fibre curve, drawn as thin cells of the depth-sorted surface (\texttt{figures/mesh-strips.awk}). Data: \texttt{leaflet0.dat}.
set terminal pdfcairo size 6.5in,5.6in font ',9' enhanced
set output out.'/aortic-valve-tangent-mod.pdf'
# the leaflet with thin flagged cells along every 8th fibre / cross-fibre (figures/mesh-strips.awk)
L0 = '< awk -f figures/mesh-strips.awk '.design.'/leaflet0.dat'
cap(x, c) = x > c ? c : x
set view equal xyz
unset border; unset xtics; unset ytics; unset ztics; unset key
set pm3d depthorder border retrace corners2color c1
# palette rgbformulae 33,13,10 written out, so that a cell's colour can be given directly
# (black on the every-eighth curves, the palette elsewhere)
set palette rgbformulae 33,13,10
clip(x) = x < 0 ? 0 : (x > 1 ? 1 : x)
rgb(x) = int(255*clip(abs(2*x - 0.5)))*65536 + int(255*clip(sin(pi*x)))*256 + int(255*clip(cos(pi/2*x)))
col(v, top, mesh) = mesh > 0.5 ? 0 : rgb(clip(v/top))
key = "L0 u 3:4:5:(1/0):(0) w p lc palette"
set cbtics offset -0.5,0
set view 60, 150, 1.45
set multiplot
set size 0.5, 0.5
set origin 0, 0.5; set colorbox vertical user origin 0.44, 0.6 size 0.015, 0.3
set title 'circumferential tangent modulus (10^8 dyn/cm^2)' offset 0,-1
set cbrange [0:4]
splot L0 u 3:4:5:(col(cap($8, 4e8)/1e8, 4, $11)) w pm3d fc rgb variable, @key
set origin 0.5, 0.5; set colorbox vertical user origin 0.94, 0.6 size 0.015, 0.3
set title 'radial tangent modulus (10^8 dyn/cm^2)'
splot L0 u 3:4:5:(col(cap($9, 4e8)/1e8, 4, $11)) w pm3d fc rgb variable, @key
set origin 0, 0; set colorbox vertical user origin 0.44, 0.1 size 0.015, 0.3
set title 'ratio circumferential / radial (capped at 100)'
set cbrange [0:100]
splot L0 u 3:4:5:(col(cap($10, 100), 100, $11)) w pm3d fc rgb variable, @key
set origin 0.5, 0; set colorbox vertical user origin 0.94, 0.1 size 0.015, 0.3
set title 'radial tangent modulus, own scale (10^7 dyn/cm^2)'
set cbrange [0:1]
splot L0 u 3:4:5:(col(cap($9, 1e7)/1e7, 1, $11)) w pm3d fc rgb variable, @key
unset multiplot
