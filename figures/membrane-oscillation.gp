# caption: Oscillating membrane in viscous fluid (mode 3, 2-D slab), against the linear theory derived in verify/membrane\_oscillation.c. Left: relative error of the frequency $\omega$ and of the decay rate $\sigma$ against $h$ ($dt = 0.032\,h$) for IB\_4 and IB\_5. Right: self-convergence in $dt$ of $\omega$ on $h = 1/32$ (difference from $dt = 2.5\times10^{-4}$\,s) (case membrane-oscillation).
set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
set output out.'/membrane-oscillation.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '10^{%T}'
set key bottom right font ',7'
f = results.'/membrane-oscillation.dat'
# kernel names as written (IB\_4: '\_' is a literal '_' in enhanced text)
set xlabel 'h (cm)'
set ylabel 'relative error'
set title 'error against the linear theory'
# O(h), O(h^2): slope guides only, their constants put them above and below the data
plot "< grep '^IB_4' ".f u 3:7 w lp pt 7 t 'IB\_4 ω', "< grep '^IB_4' ".f u 3:10 w lp pt 5 t 'IB\_4 σ', \
     "< grep '^IB_5' ".f u 3:7 w lp pt 6 t 'IB\_5 ω', "< grep '^IB_5' ".f u 3:10 w lp pt 4 t 'IB\_5 σ', \
     8*x w l dt 2 lc rgb 'gray40' t 'O(h)', 30*x**2 w l dt 3 lc rgb 'black' t 'O(h^{2})'
set xlabel 'dt (s)'
set ylabel '|ω(dt) / ω(dt = 2.5·10^{-4} s) - 1|'
set title 'ω, self-convergence in dt (h = 1/32)'
# O(dt^2): slope guide only, set below the data (through it, it was hidden)
plot "< grep '^# dt-sweep IB_4' ".f." | cut -c3-" u 5:8 w lp pt 7 t 'IB\_4', "< grep '^# dt-sweep IB_5' ".f." | cut -c3-" u 5:8 w lp pt 6 t 'IB\_5', \
     5*x**2 w l dt 3 lc rgb 'black' t 'O(dt^{2})'
unset multiplot
