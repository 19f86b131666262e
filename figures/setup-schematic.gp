# caption: Simulation set-up (paper, Fig.~\texttt{schematic}), drawn from the structure that \texttt{ibvalve design --N 384} writes to the design file's \texttt{/structure} (layer 0) and the FSI box: the box $[-L, L]^2\times[z_{lo}, z_{lo} + 4L]$, $L = 2.25$, $z_{lo} = -4$~cm (grey; no-slip sides, periodic in $z$), the flat partition at $z = 0$ (grey dots: every 20th vertex on the left, every 4th on the right), the cylinder scaffold of height $\pi r/3$ (green: every 12th and every 3rd vertex), the valve in its open configuration (blue, every 4th vertex), the flow-meter ring (red) and the flow-straightener slab at the bottom, 0.2~cm (orange). Partition, cylinder and valve are drawn as dots (their key samples are single dots). Data: \texttt{setup.dat}.
set terminal pdfcairo size 6.5in,4.2in font ',9' noenhanced
set output out.'/setup-schematic.pdf'
S = design.'/setup.dat'
set multiplot
set size 0.5, 0.9; set origin 0, 0.1
set view equal xyz
set xlabel 'x (cm)'; set ylabel 'y (cm)'; set zlabel 'z (cm)' rotate
set ticslevel 0
set xtics 1; set ytics 1; set ztics 1
set key at screen 0.5, screen 0.095 center top horizontal box opaque font ',8' maxrows 2 width 1
set title 'the box'
set view 68, 30, 1.0
splot S index 0 u 1:2:3 w l lc 'gray40' t 'box', \
      S index 1 u 1:2:3 w l lw 2 lc '#ff7f0e' t 'straightener slab top', \
      S index 2 u 1:2:3 every 5 w d lc 'gray60' t 'partition', \
      S index 3 u 1:2:3 every 4 w d lc '#2ca02c' t 'cylinder', \
      S index 5 u 1:2:3 w d lc '#1f77b4' t 'valve (open)', \
      S index 4 u 1:2:3 w l lw 2 lc '#d62728' t 'flow meter'
set title 'near the valve'; set origin 0.47, 0.1
set view 68, 30, 1.35
set xrange [-1.6:1.6]; set yrange [-1.6:1.6]; set zrange [-0.3:2.0]
set xtics 0.5; set ytics 0.5; set ztics 0.5
unset key
splot S index 2 u 1:2:($1**2 + $2**2 < 2.56 ? $3 : 1/0) w d lc 'gray50', \
      S index 3 u 1:2:3 w d lc '#2ca02c', S index 5 u 1:2:3 w d lc '#1f77b4', \
      S index 4 u 1:2:3 w l lw 2 lc '#d62728'
unset multiplot
