# gnuplot scenes/stiff.gp (after the loop at the top of scenes/stiff.md) -> stiff.png
set terminal pngcairo size 900,420 noenhanced
set output 'stiff.png'
set title 'the same membrane, dt = 2e-3 s, growing stiffness'; set xlabel 't (s)'; set ylabel 'max |u| (cm/s)'
set logscale y; set key left top
plot for [f in '1 4 16 64'] 'stiff_'.f.'_trace.tsv' u 1:6 w l lw 2 t 'stiffness x '.f
