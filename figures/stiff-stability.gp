# caption: The valve's stiffness regime (case stiff-stability): a sheet of the design's exponential circumferential links and scaffold targets loaded by 120 mmHg. Left: largest stable time step (bisection, 500 steps at CI scale) against $h$ beside the estimate $2\sqrt{\rho h/(c(T_0\pi^2/h^2+s_t))}$ derived in verify/stiff\_stability.c, and the paper's $5\times10^{-6}$\,s at $h = 0.047$\,cm. Right: the ratio of measured to estimated limit for every run (the $h$ sweep, links $\times4$, $\times16$, targets alone), with the asserted band [0.7, 1.4].
#
# gnuplot -e "results='DIR'; out='DIR'" figures/stiff-stability.gp   (term='png' for a PNG)
if (!exists("results")) results = 'verify/results'
if (!exists("out")) out = '.'
if (!exists("term")) term = 'pdf'
f = results.'/stiff-stability.dat'
if (term eq 'png') {
  set terminal pngcairo size 1300,560 font ',14' enhanced
  set output out.'/stiff-stability.png'
} else {
  set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
  set output out.'/stiff-stability.pdf'
}
if (!(system(sprintf("test -s '%s' && echo 1 || echo 0", f)) + 0)) {
  unset border; unset tics; unset key
  set label 1 sprintf("no '%s': run build/verify/stiff_stability", f) at graph 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN
  exit
}
set multiplot layout 1,2
set logscale xy
set format x '%g'
set format y '10^{%T}'
set grid lc rgb '#dddddd'
set xlabel 'h (cm)'
set ylabel 'largest stable dt (s)'
set xrange [0.02:0.25]
set yrange [3e-6:1.5e-4]
set key top left font ',8'
set title 'against h (design tension, 120 mmHg)'
set xtics (0.025, 0.05, 0.1, 0.2)
plot "< grep '^h ' ".f u 2:5 w lp pt 7 lc rgb '#1f77b4' t 'dt_{max} (bisection)', \
     "< grep '^h ' ".f u 2:6 w lp pt 6 dt 2 lc rgb '#d62728' t 'estimate dt_{est}', \
     '+' u (0.046875):(5e-6) every ::0::0 w p pt 9 ps 1.8 lc rgb '#2ca02c' t "paper's 5·10^{-6} s (valve, h = 0.047 cm)"
set title 'measured / estimate, every run'
set xlabel 'estimate dt_{est} (s)'
set ylabel 'dt_{max} / dt_{est}'
set format x '%g'
set format y '%g'
unset logscale y
set xtics (1.5e-5, 2e-5, 3e-5, 5e-5, 7e-5, 1e-4)
set xrange [1.5e-5:1e-4]
set yrange [0.5:1.6]
set key top right font ',8'
plot 0.7 w l dt 2 lc rgb '#999999' t 'asserted band', 1.4 w l dt 2 lc rgb '#999999' notitle, \
     "< grep '^h ' ".f u 6:7 w p pt 7 ps 1.3 lc rgb '#1f77b4' t 'h sweep', \
     "< grep '^stiffness ' ".f u 6:7 w p pt 5 ps 1.3 lc rgb '#d62728' t 'links ×4, ×16, targets alone'
unset multiplot
