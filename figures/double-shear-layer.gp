# caption: Double shear layer (Bell, Colella and Glaz; $\delta = 1/30$, $\nu = 10^{-4}$, $t = 1$): self-convergence of the vorticity (RMS of the difference from the next coarser grid at its nodes) for the centred and upwind3 schemes against $h$ (case double-shear-layer). The dotted $O(h^2)$ line is a guide for reference only: with three grids each scheme has two differences, the vorticity is not yet asymptotic on them, and the observed orders are those of the summary table (Check results).
set terminal pdfcairo size 4.5in,3in font ',9' enhanced
set output out.'/double-shear-layer.pdf'
set logscale xy
set format xy '10^{%T}'
set xlabel 'h'
set ylabel 'RMS |ω_{h} - ω_{2h}|'
set key bottom right font ',7'
f = results.'/double-shear-layer.dat'
plot "< grep '^centred' ".f." | awk '$6 != \"nan\"'" u 3:6 w lp pt 7 t 'centred', \
     "< grep '^upwind3' ".f." | awk '$6 != \"nan\"'" u 3:6 w lp pt 5 t 'upwind3', \
     2e4*x**2 w l dt 3 t 'O(h^{2})'
