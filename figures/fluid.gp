# caption: Fluid solver. Left: max-norm error against the grid spacing $h$ for the square-duct Poiseuille flow, the start-up flow, the manufactured solution with no-slip walls, the 2-D Taylor--Green and 3-D Beltrami vortices and the inviscid energy drift, with $h^2$ for reference. Right: the same errors against the run's wall time (cases duct-poiseuille, duct-startup, mms-walls, taylor-green-2d, taylor-green-3d, energy).
set terminal pdfcairo size 6.5in,3.2in font ',8' enhanced
set output out.'/fluid.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '10^{%T}'
set key left top font ',6'
d = results.'/'
# one colour per series, the same in both panels
c_duct = '#1f77b4'; c_start = '#ff7f0e'; c_mmsu = '#2ca02c'; c_mmsp = '#d62728'; c_mmsu3 = '#9467bd'
c_tg2c = '#8c564b'; c_tg2u = '#e377c2'; c_tg3u = '#17becf'; c_energy = '#bcbd22'
# duct-poiseuille and duct-startup have nearly the same errors: the first as large open
# circles, the second as small filled squares on a dashed line inside them
set xlabel 'h (cm)'
set ylabel 'max-norm error'
plot d.'duct-poiseuille.dat' using 2:3 w lp pt 6 ps 1.0 lc rgb c_duct t 'duct-poiseuille w', \
     '< grep "^space" '.d.'duct-startup.dat' using 5:6 w lp pt 5 ps 0.4 dt 2 lc rgb c_start t 'duct-startup w', \
     '< grep "^centred" '.d.'mms-walls.dat' using 3:4 w lp pt 9 ps 0.5 lc rgb c_mmsu t 'mms-walls u (centred)', \
     '< grep "^centred" '.d.'mms-walls.dat' using 3:6 w lp pt 11 ps 0.5 lc rgb c_mmsp t 'mms-walls p (centred)', \
     '< grep "^upwind3" '.d.'mms-walls.dat' using 3:4 w lp pt 13 ps 0.5 lc rgb c_mmsu3 t 'mms-walls u (upwind3)', \
     '< grep "^centred" '.d.'taylor-green-2d.dat' using 3:4 w lp pt 6 ps 0.5 lc rgb c_tg2c t 'taylor-green-2d u (centred)', \
     '< grep "^upwind3" '.d.'taylor-green-2d.dat' using 3:4 w lp pt 4 ps 0.5 lc rgb c_tg2u t 'taylor-green-2d u (upwind3)', \
     '< grep "^upwind3" '.d.'taylor-green-3d.dat' using 3:4 w lp pt 8 ps 0.5 lc rgb c_tg3u t 'taylor-green-3d u (upwind3)', \
     d.'energy.dat' using 2:4 w lp pt 10 ps 0.5 lc rgb c_energy t 'energy drift (inviscid)', \
     0.3*x**2 w l dt 2 lc rgb 'black' t 'h^{2}'  # slope guide only: its constant puts it in the gap between the series
set xlabel 'wall time (s)'
plot d.'duct-poiseuille.dat' using 7:3 w lp pt 6 ps 1.0 lc rgb c_duct t 'duct-poiseuille w', \
     '< grep "^centred" '.d.'mms-walls.dat' using 8:4 w lp pt 9 ps 0.5 lc rgb c_mmsu t 'mms-walls u (centred)', \
     '< grep "^upwind3" '.d.'mms-walls.dat' using 8:4 w lp pt 13 ps 0.5 lc rgb c_mmsu3 t 'mms-walls u (upwind3)', \
     '< grep "^upwind3" '.d.'taylor-green-2d.dat' using 10:4 w lp pt 4 ps 0.5 lc rgb c_tg2u t 'taylor-green-2d u (upwind3)', \
     '< grep "^upwind3" '.d.'taylor-green-3d.dat' using 10:4 w lp pt 8 ps 0.5 lc rgb c_tg3u t 'taylor-green-3d u (upwind3)', \
     d.'energy.dat' using 6:4 w lp pt 10 ps 0.5 lc rgb c_energy t 'energy drift (inviscid)'
unset multiplot
