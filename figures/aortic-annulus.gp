# caption: The aortic annulus at $N = 384$ (paper, Fig.~\texttt{aortic\_annulus}), from above (left) and from the side (right): the Dirichlet curve $k = 0$ of each leaflet (three colours: the leaflets' spans between commissures), the three commissure attachment columns (black, from $0.9r = 1.125$ to $1.4r = 1.75$~cm) and their tips (dots). Axes in cm. Data: \texttt{annulus.dat} of \texttt{ibvalve design --data}.
set terminal pdfcairo size 6.5in,3.0in font ',9' noenhanced
set output out.'/aortic-annulus.pdf'
a = design.'/annulus.dat'
set multiplot layout 1,2
set view equal xyz
set xyplane at 0
set xlabel 'x (cm)'; set ylabel 'y (cm)'; set zlabel 'z (cm)' rotate
set ticslevel 0
set key off
set palette defined (0 '#1f77b4', 1 '#2ca02c', 2 '#d62728')
unset colorbox
set cbrange [0:2]
set xtics 0.5; set ytics 0.5; set ztics 0.5
set title 'from above'
set view 0, 0, 1.3
unset ztics; unset zlabel
splot a index 0:2 u 1:2:3:4 w l lw 3 lc palette, a index 3:5 u 1:2:3 w l lw 3 lc 'black', a index 6 u 1:2:3 w p pt 7 ps 0.8 lc 'black'
set title 'from the side'
set ztics 0.5; set zlabel 'z (cm)' rotate
set view 70, 30, 1.3
splot a index 0:2 u 1:2:3:4 w l lw 3 lc palette, a index 3:5 u 1:2:3 w l lw 3 lc 'black', a index 6 u 1:2:3 w p pt 7 ps 0.8 lc 'black'
unset multiplot
