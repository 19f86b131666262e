# caption: Spread of results under fractional shifts of the structure for each kernel (integer shifts agree to round-off; case translation-invariance). The largest stable time step in the valve's stiffness regime is in Figure~\ref{fig:stiff-stability}.
set terminal pdfcairo size 4in,2.8in font ',9' noenhanced
set output out.'/ib-stability.pdf'
set style data histograms
set style fill solid 0.6
set ylabel 'max difference, fractional shifts (h)'
set xtics rotate by -45 font ',7'
plot results.'/translation-invariance.dat' u 3:xtic(1) t ''
