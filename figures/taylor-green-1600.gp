# caption: Taylor--Green vortex at $Re = 1600$, $64^3$, upwind3 (SCALE=full only): kinetic-energy dissipation rate $-dE/dt$ against time; the spectral DNS peaks near $\varepsilon \approx 0.0127$ at $t \approx 9$ (Brachet et al. 1983; van Rees et al. 2011; values as recalled, marked by the cross) (case taylor-green-1600).
set terminal pdfcairo size 4.5in,3in font ',9' noenhanced
set output out.'/taylor-green-1600.pdf'
set xlabel 't'
set ylabel '-dE/dt'
set key top left font ',7'
f = results.'/taylor-green-1600.dat'
if (system("test -s ".f." && echo 1 || echo 0") + 0 == 1) {
  set samples 2
  plot f u 1:3 w l lw 2 t 'upwind3, 64^3', '+' u (9):(0.0127) every ::0::0 w p pt 2 ps 2 t 'DNS peak (recalled)'
} else {
  set label 1 'not run (SCALE=full only)' at graph 0.3, 0.5
  plot [0:12][0:0.015] NaN notitle
}
