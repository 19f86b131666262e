# gnuplot scenes/layers.gp (after duct1.cfg and duct3.cfg) -> layers.png
set terminal pngcairo size 1100,420 noenhanced
set output 'layers.png'
set multiplot layout 1,2
set title '|flux| through the duct: the leak through the membrane'; set xlabel 't (s)'; set ylabel '|Q| (cm^2/s)'; set logscale y; set format y '%.0e'
plot 'duct1_trace.tsv' u 1:(abs($5)) w l lw 2 t 'one layer', 'duct3_trace.tsv' u 1:(abs($5)) w l lw 2 t 'three layers'
unset logscale y; set format y '%g'
set title 'mean pressure along the duct at t_end'; set xlabel 'y (cm)'; set ylabel 'p (dyn/cm^2)'
plot 'duct1_profile.tsv' u 1:2 w l t 'one layer', 'duct3_profile.tsv' u 1:2 w l t 'three layers'
unset multiplot
