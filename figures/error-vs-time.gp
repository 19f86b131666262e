# caption: Error against run time across the suite: each point is one resolution of a convergence study, each line one series (a case; CASE\#1, CASE\#2 the two schemes or kernels of a case that runs two, in the order of its table): the valve design's self-convergence, the fluid cases (Taylor--Green, the shear layer, the duct, the walls), the pressurised and oscillating membranes, the target penalty, the Windkessel, and the FSI circulation's difference between two runs (dyn/cm$^2$); each case's error as its table defines it.
set terminal pdfcairo size 5.5in,3.5in font ',8' noenhanced
set output out.'/error-vs-time.pdf'
set logscale xy
set format xy '1e%T'
set xlabel 'wall time (s)'
set ylabel 'error'
set key outside right font ',6'
d = results.'/'
n = words(cases)
plot for [i=1:n] d.'error_time_blocks.dat' index (i-1) using ($3 > 0 ? $3 : 1e-6):2 w lp pt 7 ps 0.5 title word(cases, i), \
     d.'duct-poiseuille.dat' using 7:3 w lp pt 5 ps 0.5 t 'duct-poiseuille', \
     '< grep "^centred" '.d.'mms-walls.dat' using 8:4 w lp pt 9 ps 0.5 t 'mms-walls (centred)', \
     '< grep "^IB_5" '.d.'membrane-circle.dat' using 9:6 w lp pt 11 ps 0.5 t 'membrane-circle [p] (IB_5)', \
     '< grep "^IB_5" '.d.'membrane-sphere.dat' using 11:8 w lp pt 13 ps 0.5 t 'membrane-sphere [p] (IB_5)'
