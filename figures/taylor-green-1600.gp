# caption: Taylor--Green vortex at $Re = 1600$, $64^3$, upwind3 (SCALE=full only): kinetic-energy dissipation rate $-dE/dt$ against time; the spectral DNS peaks near $\varepsilon \approx 0.0127$ at $t \approx 9$ (Brachet et al. 1983; van Rees et al. 2011; values as recalled, marked by the cross) (case taylor-green-1600).
set terminal pdfcairo size 4.5in,3in font ',9' enhanced
set output out.'/taylor-green-1600.pdf'
set xlabel 't'
set ylabel '-dE/dt'
set key top left font ',7'
f = results.'/taylor-green-1600.dat'
# the spectral DNS's peak of -dE/dt (as recalled; see verify/fluid_shear_layer.c): the cross
t_dns = 9; eps_dns = 0.0127
set samples 2
if (system("test -s ".f." && echo 1 || echo 0") + 0 == 1) {
  plot f u 1:3 w l lw 2 t 'upwind3, 64^{3}', '+' u (t_dns):(eps_dns) every ::0::0 w p pt 2 ps 2 t 'DNS peak (recalled)'
} else {
  # not run: the axes and the reference cross the caption describes, with a note
  set label 1 'not run (SCALE=full only)' at graph 0.5, 0.3 center
  set key right center
  plot [0:12][0:0.016] '+' u (t_dns):(eps_dns) every ::0::0 w p pt 2 ps 2 t 'DNS peak (recalled)'
}
