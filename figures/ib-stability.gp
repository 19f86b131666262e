# caption: Left: largest stable time step of a membrane of linear springs against its tension, found by bisection, beside the estimate $\sqrt{2\rho h^3/(\pi^3T)}$ (case stiff-stability). Right: spread of results under fractional shifts of the structure for each kernel (integer shifts agree to round-off; case translation-invariance).
set terminal pdfcairo size 6.5in,2.8in font ',9' noenhanced
set output out.'/ib-stability.pdf'
set multiplot layout 1,2
set logscale xy
set format xy '1e%T'
set xlabel 'tension T (dyn/cm)'
set ylabel 'dt (s)'
f = results.'/stiff-stability.dat'
plot f u 1:2 w lp pt 7 t 'dt_max (bisection)', f u 1:3 w lp pt 5 t 'estimate'
unset logscale x
set format x '%g'
set style data histograms
set style fill solid 0.6
set ylabel 'max difference, fractional shifts (h)'
set xtics rotate by -45 font ',7'
plot results.'/translation-invariance.dat' u 3:xtic(1) t ''
unset multiplot
