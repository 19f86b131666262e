# caption: Left: the ventricular pressure of the three loads, recomputed from the Yellin-based control points (a$_0$ + 599 Fourier pairs, period 0.8 s; case lv-pressure). Right: first-order convergence of the backward-Euler Windkessel to the exact relaxation $P_0e^{-t/(R_dC)}$ and to the exact response to a sinusoidal flow (cases windkessel-decay, windkessel-sine).
set terminal pdfcairo size 6.5in,2.8in font ',9'
set output out.'/lv-pressure.pdf'
set multiplot layout 1,2
set xlabel 't (s)'
set ylabel 'p_{LV} (mmHg)'
set key top left
f = results.'/lv-pressure.dat'
plot f using 1:2 with lines lw 2 title 'normal', f using 1:3 with lines lw 2 title 'hypotensive', \
     f using 1:4 with lines lw 2 title 'hypertensive'
set logscale xy
set format xy '10^{%T}'
set xlabel 'dt (s)'
set ylabel 'relative error'
plot results.'/windkessel-decay.dat' index 0 using 2:3 with linespoints pt 7 title 'decay, Q = 0', \
     results.'/windkessel-sine.dat' using 1:2 with linespoints pt 5 title 'sinusoidal Q (P_{ao})', \
     0.15*x with lines dt 2 lc rgb 'black' title 'first order'  # slope guide only: set between the two series (through the decay one, it was hidden)
unset multiplot
