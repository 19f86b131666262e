# valve-view.gp -- the PNG of `ibvalve design --png FILE`: the loaded leaflets,
# side view and view from the aorta, one colour a leaflet.
# The program embeds this script at build time (tools/embed.sh), writes the
# curves to FILE.dat and runs gnuplot with dat, out and heading set:
#   gnuplot -e "dat='valve.png.dat'; out='valve.png'; heading='...'" figures/program/valve-view.gp
# dat: index m = leaflet m, blocks of x y z (cm) along circumferential fibres
# and radial curves.
set terminal pngcairo size 1400,700 font ',11'
set output out
set multiplot layout 1,2 title heading
set view equal xyz
set xyplane 0
set xlabel 'x (cm)'; set ylabel 'y (cm)'; set zlabel 'z (cm)'
set title 'loaded leaflets, side view'
set view 70, 30
splot for [m=0:2] dat index m with lines lw 1 title sprintf('leaflet %d', m+1)
set title 'view from the aorta (+z)'
set view 0, 0
unset zlabel; unset ztics
splot for [m=0:2] dat index m with lines lw 1 notitle
unset multiplot
