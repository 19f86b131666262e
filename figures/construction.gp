# caption: Construction of the model valve at the paper's resolution $N = 384$. Top: circumferential and radial link forces (dyn) of the predicted loaded configuration over the parameter domain (column $j$, row $k$; the three leaflets side by side). Bottom left: circumferential tangent modulus (dyn/cm$^2$, capped at $4\cdot10^8$ as in the paper). Bottom right: the four constitutive laws, tension relative to the loaded link force against strain.
set terminal pdfcairo size 6.5in,5in font ',8' enhanced
set output out.'/construction.pdf'
set multiplot layout 2,2
v = design.'/vertex_maps.dat'
set view map
set xlabel 'column j'
set ylabel 'row k'
set palette rgbformulae 33,13,10
set title 'circumferential link force (dyn)'
splot v u 1:2:6 w pm3d notitle
set title 'radial link force (dyn)'
splot v u 1:2:7 w pm3d notitle
set title 'circumferential tangent modulus (dyn/cm^{2})'
set cbrange [0:4e8]
splot v u 1:2:($8 > 4e8 ? 4e8 : $8) w pm3d notitle
unset cbrange
unset view
set title 'constitutive laws'
set xlabel 'strain E'
set ylabel 'tension / loaded force'
set yrange [0:3]
set key left top font ',6'
names = 'standard_circ standard_radial linear_circ linear_radial half_circ half_radial double_circ double_radial'
# key titles with a space for the '_' (which the enhanced terminal would read as a subscript)
sp(s) = (i_ = strstrt(s, '_'), i_ ? s[1:i_-1].' '.s[i_+1:] : s)
plot for [c=2:9] design.'/constitutive_curves.dat' u 1:c w l lw 2 title sp(word(names, c-1))
unset multiplot
