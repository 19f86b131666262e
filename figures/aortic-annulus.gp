# caption: The aortic annulus at $N = 384$ (paper, Fig.~\texttt{aortic\_annulus}), from above (left) and from the side (right): the Dirichlet curve $k = 0$ of each leaflet (three colours: the leaflets' spans between commissures), the three commissure attachment columns (black, from $0.9r = 1.125$ to $1.4r = 1.75$~cm) and their tips (dots). Axes in cm. Data: \texttt{annulus.dat} of \texttt{ibvalve design --data}.
set terminal pdfcairo size 6.5in,3.0in font ',9' noenhanced
set output out.'/aortic-annulus.pdf'
a = design.'/annulus.dat'
set multiplot layout 1,2
set key off
set palette defined (0 '#1f77b4', 1 '#2ca02c', 2 '#d62728')
unset colorbox
set cbrange [0:2]
# from above: the (x, y) projection as a 2-D plot, so that each axis carries its own
# label (a splot seen from above put y's label on the right and x's far below)
set title 'from above'
set size ratio -1
set xlabel 'x (cm)'; set ylabel 'y (cm)'
set xtics 0.5; set ytics 0.5
plot a index 0:2 u 1:2:4 w l lw 3 lc palette, a index 3:5 u 1:2 w l lw 3 lc 'black', a index 6 u 1:2 w p pt 7 ps 0.8 lc 'black'
set size noratio
set title 'from the side'
set view equal xyz
set xyplane at 0
set ticslevel 0
set view 70, 30, 1.3
# x and y tics stop at +-1 (the range still reaches +-1.5): the +-1.5 labels met the
# z axis's 0 and each other at the box's corners ('0-1.5')
set xtics -1, 0.5, 1; set ytics -1, 0.5, 1; set ztics 0.5
set xrange [-1.5:1.5]; set yrange [-1.5:1.5]
set xlabel 'x (cm)'; set ylabel 'y (cm)'; set zlabel 'z (cm)' rotate
splot a index 0:2 u 1:2:3:4 w l lw 3 lc palette, a index 3:5 u 1:2:3 w l lw 3 lc 'black', a index 6 u 1:2:3 w p pt 7 ps 0.8 lc 'black'
unset multiplot
