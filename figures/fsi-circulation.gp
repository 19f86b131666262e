# caption: The Windkessel coupled to the fluid (empty channel, $n_x = 24$, 5 ms from rest). Backward Euler's $P_{wk}$ against the exact solution of the Windkessel ODE driven by the run's own flow $Q$ (first order in $dt$), and the discrete charge balance $\sum Q\,dt - C\,\Delta P_{wk} - \sum P_{wk}\,dt/R_d$ (ml) against its round-off bound (case fsi-circulation).
set terminal pdfcairo size 4.5in,3in font ',9' noenhanced
set output out.'/fsi-circulation.pdf'
set logscale xy
set format xy '1e%T'
set xlabel 'dt (s)'
set key bottom right font ',7'
f = results.'/fsi-circulation.dat'
plot "< grep '^channel' ".f u 2:7 w lp pt 7 t '|P_wk(BE) - P_wk(exact)| (dyn/cm^2)', \
     "< grep '^channel' ".f u 2:5 w lp pt 5 t 'charge balance residual (ml)', \
     "< grep '^channel' ".f u 2:6 w lp pt 4 dt 2 t 'round-off bound (ml)', \
     9e4*x w l dt 3 t 'O(dt)'
