# caption: Oscillating membrane in viscous fluid (mode 3, 2-D slab), against the linear theory derived in verify/membrane\_oscillation.c. Left: relative error of the frequency $\omega$ and of the decay rate $\sigma$ against $h$ ($dt = 0.032\,h$) for IB\_4 and IB\_5. Right: self-convergence in $dt$ of $\omega$ on $h = 1/32$ (difference from $dt = 2.5\times10^{-4}$\,s) (case membrane-oscillation).
set terminal pdfcairo size 6.5in,2.8in font ',9' noenhanced
set output out.'/membrane-oscillation.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '1e%T'
set key bottom right font ',7'
f = results.'/membrane-oscillation.dat'
set xlabel 'h (cm)'
set title 'error against the linear theory'
plot "< grep '^IB_4' ".f u 3:7 w lp pt 7 t 'IB_4 omega', "< grep '^IB_4' ".f u 3:10 w lp pt 5 t 'IB_4 sigma', \
     "< grep '^IB_5' ".f u 3:7 w lp pt 6 t 'IB_5 omega', "< grep '^IB_5' ".f u 3:10 w lp pt 4 t 'IB_5 sigma', \
     4*x w l dt 2 t 'O(h)', 100*x**2 w l dt 3 t 'O(h^2)'
set xlabel 'dt (s)'
set title 'omega, self-convergence in dt (h = 1/32)'
plot "< grep '^# dt-sweep IB_4' ".f." | cut -c3-" u 5:8 w lp pt 7 t 'IB_4', "< grep '^# dt-sweep IB_5' ".f." | cut -c3-" u 5:8 w lp pt 6 t 'IB_5', \
     20*x**2 w l dt 3 t 'O(dt^2)'
unset multiplot
