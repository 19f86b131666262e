# gnuplot scenes/pressure.gp (after circle.cfg and sphere.cfg) -> pressure.png
set terminal pngcairo size 1100,420 noenhanced
set output 'pressure.png'
set multiplot layout 1,2
set title 'pressure along x, averaged over the cross-section'; set xlabel 'x (cm)'; set ylabel 'p - p(0) (dyn/cm^2)'
stats 'circle_profile.tsv' every ::0::0 u 2 nooutput; c0 = STATS_min
stats 'sphere_profile.tsv' every ::0::0 u 2 nooutput; s0 = STATS_min
plot 'circle_profile.tsv' u 1:($2 - c0) w lp t 'circle (2-D), T/R = 4', 'sphere_profile.tsv' u 1:($2 - s0) w lp t 'sphere (3-D)'
set title 'pressure jump and spurious currents in time'; set xlabel 't (s)'; set ylabel 'dp (dyn/cm^2)'
set yrange [0:16]; set y2label 'max |u| (cm/s)'; set y2tics; set logscale y2; set ytics nomirror
plot 'circle_trace.tsv' u 1:7 w l t 'circle dp', 4 dt 2 t 'T/R', 'sphere_trace.tsv' u 1:5 w l t 'sphere dp', \
     'circle_trace.tsv' u 1:5 axes x1y2 w l t 'circle max|u|', 'sphere_trace.tsv' u 1:3 axes x1y2 w l t 'sphere max|u|'
unset multiplot
