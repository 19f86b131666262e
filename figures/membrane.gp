# caption: Pressurised membranes (Laplace's law). Relative error of the measured pressure jump against $T/R$ (circle, 2-D slab) and $2T/R$ (sphere), and the largest spurious velocity, against the grid spacing $h$ for the IB\_4 and IB\_5 kernels (cases membrane-circle, membrane-sphere).
set terminal pdfcairo size 6.5in,2.8in font ',9' noenhanced
set output out.'/membrane.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '1e%T'
set xlabel 'h (cm)'
set key bottom right font ',7'
c = results.'/membrane-circle.dat'
set title 'circle: [p] = T/R'
plot "< grep '^IB_4' ".c u 3:6 w lp pt 7 t 'IB_4 pressure error', "< grep '^IB_4' ".c u 3:7 w lp pt 5 t 'IB_4 max|u|', \
     "< grep '^IB_5' ".c u 3:6 w lp pt 6 t 'IB_5 pressure error', "< grep '^IB_5' ".c u 3:7 w lp pt 4 t 'IB_5 max|u|', \
     x/8 w l dt 2 t 'O(h)', 4*x**2 w l dt 3 t 'O(h^2)'
s = results.'/membrane-sphere.dat'
set title 'sphere: [p] = 2T/R'
plot "< grep '^IB_4' ".s u 3:8 w lp pt 7 t 'IB_4 pressure error', "< grep '^IB_4' ".s u 3:9 w lp pt 5 t 'IB_4 max|u|', \
     "< grep '^IB_5' ".s u 3:8 w lp pt 6 t 'IB_5 pressure error', "< grep '^IB_5' ".s u 3:9 w lp pt 4 t 'IB_5 max|u|', \
     x/8 w l dt 2 t 'O(h)', 0.3*x**2 w l dt 3 t 'O(h^2)'
unset multiplot
