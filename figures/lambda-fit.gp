# caption: The exponential rates of the collagen law fitted again (paper, \S ``Setting the constitutive law''): May-Newman et al.'s strip-biaxial stress of specimen P35 against strain $E$ (points; first point set to $(0, 0)$ as the authors do) and the least-squares fits $\sigma = A(e^{\lambda E} - 1)$ (lines) by \texttt{build/verify/paper\_inputs} (case lambda-fit). The fitted rates and residuals are printed in Section~\ref{sec:inputs}.
set terminal pdfcairo size 5in,3in font ',9' enhanced
set output out.'/lambda-fit.pdf'
f = results.'/lambda-fit.dat'
set xlabel 'strain E = stretch - 1'
set ylabel 'stress (kPa)'
set key left top
set xrange [0:0.65]
plot f index 0 u 1:($2/1e3) w p pt 7 lc '#d62728' t 'circumferential data', \
     f index 2 u 1:($2/1e3) w l lw 2 lc '#d62728' t 'fit, λ_{c}', \
     f index 1 u 1:($2/1e3) w p pt 5 lc '#1f77b4' t 'radial data', \
     f index 2 u 1:($3/1e3) w l lw 2 lc '#1f77b4' t 'fit, λ_{r}'
