# gnuplot scenes/ellipse.gp (in the folder where `ibvalve run scenes/ellipse.cfg` ran) -> ellipse.png
set terminal pngcairo size 1100,420 noenhanced
set output 'ellipse.png'
set multiplot layout 1,3
set key bottom center; set title 'the membrane at t = 0, 0.1, 0.2, 2 s'; set size ratio -1; set xlabel 'x (cm)'; set ylabel 'y (cm)'
plot 'ellipse_markers.tsv' index 0 u 1:2 w l lw 2 t 't = 0', '' index 5 u 1:2 w l t 't = 0.1', \
     '' index 10 u 1:2 w l t 't = 0.2', '' index 100 u 1:2 w l lw 2 t 't = 2'
set size noratio
set title 'semi-axes: a damped oscillation about sqrt(ab)'; set xlabel 't (s)'; set ylabel 'cm'
plot 'ellipse_trace.tsv' u 1:3 w l t 'a(t) (x)', '' u 1:4 w l t 'b(t) (y)', sqrt(0.3*0.2) dt 2 t 'sqrt(ab)'
set title 'area change A(t)/A(0) - 1'; set ylabel ''; set format y '%.0e'
stats 'ellipse_trace.tsv' every ::0::0 u 2 nooutput
plot 'ellipse_trace.tsv' u 1:($2/STATS_min - 1) w l t 'area drift'
unset multiplot
