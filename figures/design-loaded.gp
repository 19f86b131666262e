# caption: Loaded-configuration solve. Left: Newton residual history at each N, all full steps, quadratic at the end. Right: self-convergence of the loaded configuration between $N$ and $2N$, the coordinates' differences at the shared points, $(j,k)$ of $N$ against $(2j,2k)$ of $2N$, summed with the weight $du^2$ (L1), as a root of the sum of squares times $du$ (L2) and at their largest (L$\infty$), $du$ the parameter spacing (first order, limited by the one-sided free-edge stencil and the commissure kinks) (case design-loaded).
set terminal pdfcairo size 6.5in,2.8in font ',9'
set output out.'/design-loaded.pdf'
set multiplot layout 1,2
set logscale y
set format y '10^{%T}'
set xlabel 'Newton iteration'
set ylabel '|F|_2 (dyn)'
f = results.'/design-loaded-newton.dat'
# the data blocks (two blank lines apart) that hold data: gnuplot's STATS_blocks also counts the
# empty one after the file's last separator
blocks(file) = int(system("awk 'BEGIN { b = 0; blank = 2 } /^[ \\t]*$/ { blank++; next } /^#/ { next } { if (blank >= 2) b++; blank = 0 } END { print b }' '".file."'"))
plot for [b=0:blocks(f)-1] f index b using 2:3 with linespoints pt 7 ps 0.5 title sprintf('N = %d', 48*2**b), \
     1e-3 with lines dt 3 lc 'gray' title 'tolerance'
set logscale xy
set format x '%g'
set xlabel 'N (coarse)'
set ylabel 'difference to 2N (cm)'
g = results.'/design-loaded.dat'
plot g using 1:($8>0?$8:1/0) with linespoints pt 7 title 'L1·du^2', \
     g using 1:($9>0?$9:1/0) with linespoints pt 5 title 'L2·du', \
     g using 1:($10>0?$10:1/0) with linespoints pt 9 title 'L∞', \
     0.2/x with lines dt 2 title 'first order'
unset multiplot
