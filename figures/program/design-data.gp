# gnuplot figures.gp (in this directory): the paper's construction figures
set terminal pngcairo size 900,700 noenhanced
set output 'loaded.png'; set view equal xyz; set title 'predicted loaded configuration'
splot 'loaded.dat' u 3:4:5 w l lc rgb '#1f77b4' notitle
set output 'open.png'; set title 'open configuration (p = 0)'
splot 'open.dat' u 3:4:5 w l lc rgb '#2ca02c' notitle
set output 'tension_circ.png'; set title 'circumferential link force (dyn)'; set pm3d map
splot 'vertex_maps.dat' u 1:2:6 w pm3d notitle
set output 'modulus_circ.png'; set title 'circumferential tangent modulus (dyn/cm^2)'
splot 'vertex_maps.dat' u 1:2:8 w pm3d notitle
set output 'modulus_radial.png'; set title 'radial tangent modulus (dyn/cm^2)'
splot 'vertex_maps.dat' u 1:2:9 w pm3d notitle
unset pm3d; unset view; set output 'laws.png'; set title 'tension / loaded force'; set xlabel 'strain E'
set yrange [0:3]; set key left
names = 'standard_circ standard_radial linear_circ linear_radial half_circ half_radial double_circ double_radial'
plot for [c=2:9] 'constitutive_curves.dat' u 1:c w l lw 2 title word(names, c-1)
