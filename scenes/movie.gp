# movie.gp -- PNG frames of a scene's markers (tools/movies.sh runs it):
#   gnuplot -e "name='ellipse'; xr='0:1'; yr='0:1'" scenes/movie.gp  -> frames/ellipse_0000.png ...
# One frame per block of NAME_markers.tsv (x y z per marker; a 3-D scene shows x-y).
set terminal pngcairo size 640,640 noenhanced
stats name.'_markers.tsv' u 1 nooutput
set size ratio -1; set xlabel 'x (cm)'; set ylabel 'y (cm)'
eval 'set xrange ['.xr.']'; eval 'set yrange ['.yr.']'
do for [i=0:STATS_blocks-2] {  # the file ends with two blank lines: one empty block more
  set output sprintf('frames/%s_%04d.png', name, i)
  set title sprintf('%s: snapshot %d', name, i)
  plot name.'_markers.tsv' index i u 1:2 w p pt 7 ps 0.4 lc rgb '#1f77b4' notitle
}
