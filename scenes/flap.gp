# gnuplot scenes/flap.gp (after `ibvalve run scenes/flap.cfg`) -> flap.png
set terminal pngcairo size 1100,420 noenhanced
set output 'flap.png'
set multiplot layout 1,2
set title 'the flap at t = 0, 0.25, 0.5, 1, 3 s (flow left to right)'; set size ratio -1
set xrange [0.3:1.0]; set yrange [0:0.5]; set xlabel 'x (cm)'; set ylabel 'y (cm)'
plot for [i in '0 5 10 20 60'] 'flap_markers.tsv' index (i+0) u 1:2 w p pt 7 ps 0.3 t 't = '.sprintf('%.2f', i*0.05)
set size noratio; set autoscale; set xlabel 'u (cm/s), x-averaged'; set ylabel 'y (cm)'
set title 'velocity across the channel at t_end'
G = 3.2; mu = 0.1; W = 0.5
set parametric; set trange [0:W]
plot "flap_profile.tsv" u 3:1 w lp t "with the flap", G/(2*mu)*t*(W - t), t dt 2 t "Poiseuille without it"
unset multiplot
