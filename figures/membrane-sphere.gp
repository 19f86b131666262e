# caption: Pressurised sphere in 3-D (case membrane-sphere; its Laplace-law error is in Figure~\ref{fig:membrane}). Left: the spurious velocity as a capillary number $\max|u|\,\mu/T$ against $h$, asserted $\le 10^{-3}$ on every grid and to decay. Right: the enclosed-volume drift per second, $|\dot V|/V$, against $h$, with the asserted first-order bound $0.025\,h$, for the IB\_4 and IB\_5 kernels.
#
# gnuplot -e "results='DIR'; out='DIR'" figures/membrane-sphere.gp   (term='png' for a PNG)
if (!exists("results")) results = 'verify/results'
if (!exists("out")) out = '.'
if (!exists("term")) term = 'pdf'
f = results.'/membrane-sphere.dat'
if (term eq 'png') {
  set terminal pngcairo size 1300,560 font ',14' enhanced
  set output out.'/membrane-sphere.png'
} else {
  set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
  set output out.'/membrane-sphere.pdf'
}
if (!(system(sprintf("test -s '%s' && echo 1 || echo 0", f)) + 0)) {
  unset border; unset tics; unset key
  set label 1 sprintf("no '%s': run build/verify/membrane_sphere", f) at graph 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN
  exit
}
mu = 0.1   # poise, verify/membrane_sphere.c
T = 1.0    # dyn/cm
set multiplot layout 1,2
set logscale xy
set format xy '%g'
set grid lc rgb '#dddddd'
set xlabel 'h (cm)'
set xrange [0.012:0.08]
set xtics (0.015, 0.02, 0.03, 0.05, 0.07)
set key bottom right font ',8'
set title 'spurious velocity'
# IB\_4: a literal '_' in enhanced text; O(h) is a slope guide, set below the data
set ylabel 'max|u| μ / T'
set yrange [1e-4:3e-3]
set ytics (1e-4, 2e-4, 5e-4, 1e-3, 2e-3)
plot "< grep '^IB_4' ".f u 3:($9 * mu / T) w lp pt 7 lc rgb '#1f77b4' t 'IB\_4', \
     "< grep '^IB_5' ".f u 3:($9 * mu / T) w lp pt 5 lc rgb '#d62728' t 'IB\_5', \
     1e-3 w l dt 2 lc rgb '#999999' t 'asserted bound', 0.008 * x w l dt 3 lc rgb '#000000' t 'O(h)'
set title 'volume drift'
set ylabel '|volume drift| per s (1/s)'
set yrange [1e-4:3e-3]
set ytics (1e-4, 2e-4, 5e-4, 1e-3, 2e-3)
plot "< grep '^IB_4' ".f u 3:(abs($10)) w lp pt 7 lc rgb '#1f77b4' t 'IB\_4', \
     "< grep '^IB_5' ".f u 3:(abs($10)) w lp pt 5 lc rgb '#d62728' t 'IB\_5', \
     0.025 * x w l dt 2 lc rgb '#999999' t 'asserted bound 0.025 h'
unset multiplot
