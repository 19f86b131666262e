# gnuplot scenes/cylinder.gp (where `ibvalve run` ran scenes/cylinder.cfg and scenes/ellipse.cfg)
#   -> cylinder.png: the tube's rings seen along z, its semi-axes on the 2-D ellipse's, the area drift
set terminal pngcairo size 1100,420 noenhanced
set output 'cylinder.png'
set multiplot layout 1,3
set key bottom center; set title 'all four rings along z, t = 0, 0.1, 0.2, 2 s'; set size ratio -1
set xlabel 'x (cm)'; set ylabel 'y (cm)'
plot 'cylinder_markers.tsv' index 0 u 1:2 w p pt 7 ps 0.2 t 't = 0', '' index 5 u 1:2 w p pt 7 ps 0.2 t 't = 0.1', \
     '' index 10 u 1:2 w p pt 7 ps 0.2 t 't = 0.2', '' index 100 u 1:2 w p pt 7 ps 0.2 t 't = 2'
set size noratio; set key top right; set xlabel 't (s)'
set title 'semi-axes: tube (lines), 2-D ellipse (points)'; set ylabel 'cm'
plot 'cylinder_trace.tsv' u 1:3 w l lw 2 t 'tube a(t)', '' u 1:4 w l lw 2 t 'tube b(t)', \
     'ellipse_trace.tsv' every 4 u 1:3 w p pt 6 ps 0.6 t 'ellipse a(t)', '' every 4 u 1:4 w p pt 6 ps 0.6 t 'ellipse b(t)'
set title 'mean ring area A(t)/A(0) - 1'; set ylabel ''; set format y '%.0e'
stats 'cylinder_trace.tsv' every ::0::0 u 2 nooutput name 'T'
stats 'ellipse_trace.tsv' every ::0::0 u 2 nooutput name 'E'
plot 'cylinder_trace.tsv' u 1:($2/T_min - 1) w l lw 2 t 'tube', 'ellipse_trace.tsv' u 1:($2/E_min - 1) w l dt 2 t 'ellipse'
unset multiplot
