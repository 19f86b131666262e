# caption: Pressurised membranes (Laplace's law). Relative error of the measured pressure jump against $T/R$ (circle, 2-D slab) and $2T/R$ (sphere), and the largest spurious velocity, against the grid spacing $h$ for the IB\_4 and IB\_5 kernels (cases membrane-circle, membrane-sphere).
set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
set output out.'/membrane.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '10^{%T}'
set xlabel 'h (cm)'
# two quantities share the axis: the relative error of [p], and max|u| in cm/s
set ylabel 'relative error of [p];  max|u| (cm/s)'
set key top left font ',7'
# IB\_4: a literal '_' in enhanced text. O(h), O(h^2): slope guides only, their constants
# put them clear of the data (through it, they were hidden)
c = results.'/membrane-circle.dat'
set title 'circle: [p] = T/R'
plot "< grep '^IB_4' ".c u 3:6 w lp pt 7 t 'IB\_4 pressure error', "< grep '^IB_4' ".c u 3:7 w lp pt 5 t 'IB\_4 max|u|', \
     "< grep '^IB_5' ".c u 3:6 w lp pt 6 t 'IB\_5 pressure error', "< grep '^IB_5' ".c u 3:7 w lp pt 4 t 'IB\_5 max|u|', \
     x/30 w l dt 2 lc rgb 'gray40' t 'O(h)', 40*x**2 w l dt 3 lc rgb 'black' t 'O(h^{2})'
s = results.'/membrane-sphere.dat'
set title 'sphere: [p] = 2T/R'
plot "< grep '^IB_4' ".s u 3:8 w lp pt 7 t 'IB\_4 pressure error', "< grep '^IB_4' ".s u 3:9 w lp pt 5 t 'IB\_4 max|u|', \
     "< grep '^IB_5' ".s u 3:8 w lp pt 6 t 'IB\_5 pressure error', "< grep '^IB_5' ".s u 3:9 w lp pt 4 t 'IB\_5 max|u|', \
     x/3 w l dt 2 lc rgb 'gray40' t 'O(h)', 0.15*x**2 w l dt 3 lc rgb 'black' t 'O(h^{2})'
unset multiplot
