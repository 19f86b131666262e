# caption: The model valve in fluid (N = 48 valve, $24\times24\times48$ grid, first 0.1 s of diastole). Left: flux through the annulus with the valve and in the unobstructed channel under the same drive. Right: aortic pressure: the closed valve holds it, the open channel drains (case valve-closure).
set terminal pdfcairo size 6.5in,2.8in font ',9' enhanced
set output out.'/valve-closure.pdf'
set multiplot layout 1,2
f = results.'/valve-closure.dat'
set xlabel 't (s)'
set ylabel 'Q (ml/s)'
set key bottom left
plot "< grep '^valve' ".f u 2:3 w l lw 2 t 'valve', "< grep '^channel' ".f u 2:3 w l lw 2 t 'no valve'
set ylabel 'pressure (mmHg)'
set key top right
plot "< grep '^valve' ".f u 2:4 w l lw 2 t 'P_{ao}, valve', "< grep '^channel' ".f u 2:4 w l lw 2 t 'P_{ao}, no valve', \
     "< grep '^valve' ".f u 2:5 w l dt 2 t 'P_{lv}'
unset multiplot
