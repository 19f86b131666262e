# caption: Target-point penalty (case target-penalty): a sheet of the valve's links held by targets at every 8th marker, loaded by 80 mmHg. Left: the targets' mean displacement $d$ against the exact $\Delta P\,L\,D/(n_t\kappa_t)$, and the differences of the mid-span deflection $w(\kappa_t/4) - w(\kappa_t)$, both first order in $1/\kappa_t$. Right: relative error of $d$ against the exact value (asserted $\le 10^{-3}$).
#
# gnuplot -e "results='DIR'; out='DIR'" figures/target-penalty.gp   (term='png' for a PNG)
if (!exists("results")) results = 'verify/results'
if (!exists("out")) out = '.'
if (!exists("term")) term = 'pdf'
f = results.'/target-penalty.dat'
if (term eq 'png') {
  set terminal pngcairo size 1300,560 font ',14' enhanced
  set output out.'/target-penalty.png'
} else {
  set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
  set output out.'/target-penalty.pdf'
}
if (!(system(sprintf("test -s '%s' && echo 1 || echo 0", f)) + 0)) {
  unset border; unset tics; unset key
  set label 1 sprintf("no '%s': run build/verify/target_penalty", f) at graph 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN
  exit
}
stats f u 1 nooutput name 'S'
k0 = S_min
set multiplot layout 1,2
set logscale xy
set format x '%.0t·10^{%T}'
set format y '10^{%T}'
set grid lc rgb '#dddddd'
set xlabel 'target stiffness κ_{t} (dyn/cm)'
set xrange [k0 / 1.6:k0 * 16 * 1.6]
set xtics (1e7, 3e7, 1e8, 3e8)
set title 'convergence in 1/κ_{t}'
set ylabel 'displacement (cm)'
set key top right font ',8'
plot f u 1:4 w lp pt 7 lc rgb '#1f77b4' t 'd, targets (measured)', \
     f u 1:5 w l dt 2 lw 2 lc rgb '#000000' t 'd exact = ΔP L D / (n_{t} κ_{t})', \
     f u 1:($9 > 0 ? $9 : 1/0) w lp pt 5 lc rgb '#d62728' t 'w(κ_{t}/4) - w(κ_{t}), mid-span'
set title 'error of d against the exact value'
set ylabel 'relative error'
set yrange [1e-6:1e-2]
set key top left font ',8'
plot f u 1:6 w lp pt 7 lc rgb '#1f77b4' t '|d / d_{exact} - 1|', 1e-3 w l dt 2 lc rgb '#999999' t 'asserted bound'
unset multiplot
