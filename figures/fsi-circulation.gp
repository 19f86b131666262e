# caption: The Windkessel coupled to the fluid (empty channel, $n_x = 24$, 5 ms from rest). Backward Euler's $P_{wk}$ against the exact solution of the Windkessel ODE driven by the run's own flow $Q$ (first order in $dt$), and the discrete charge balance $\sum Q\,dt - C\,\Delta P_{wk} - \sum P_{wk}\,dt/R_d$ (ml) against its round-off bound (case fsi-circulation).
set terminal pdfcairo size 4.5in,3in font ',9' enhanced
set output out.'/fsi-circulation.pdf'
set logscale xy
set format xy '10^{%T}'
set xlabel 'dt (s)'
# two kinds of series share the axis: P_{wk}'s error (dyn/cm^2) and the charge balance (ml)
set ylabel 'error (dyn/cm^{2});  charge residual (ml)'
set key bottom right font ',7'
f = results.'/fsi-circulation.dat'
plot "< grep '^channel' ".f u 2:7 w lp pt 7 t '|P_{wk}(BE) - P_{wk}(exact)| (dyn/cm^{2})', \
     "< grep '^channel' ".f u 2:5 w lp pt 5 t 'charge balance residual (ml)', \
     "< grep '^channel' ".f u 2:6 w lp pt 4 dt 2 t 'round-off bound (ml)', \
     3e5*x w l dt 2 lc rgb 'black' t 'O(dt)'  # slope guide only: set above the P_{wk} error (through it, it was hidden)
