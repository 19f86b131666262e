# gnuplot scenes/drive.gp (after bodyforce.cfg and pjump.cfg) -> drive.png
set terminal pngcairo size 1100,420 noenhanced
set output 'drive.png'
set multiplot layout 1,2
set title 'flux: body force P/H against the pressure jump P'; set xlabel 't (s)'; set ylabel 'Q (cm^2/s)'
plot 'bodyforce_trace.tsv' u 1:4 w l lw 4 t 'body force', 'pjump_trace.tsv' u 1:4 w l lw 1 t 'pressure jump'
set title 'mean pressure along the channel at t_end'; set xlabel 'y (cm)'; set ylabel 'p (dyn/cm^2)'
plot 'bodyforce_profile.tsv' u 1:2 w lp t 'body force: periodic p', 'pjump_profile.tsv' u 1:2 w lp t 'jump: p falls by P'
unset multiplot
