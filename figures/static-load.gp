# caption: The designed valve of each constitutive law (top) and shape (bottom), closed and without fluid, under a uniform pressure p on its aortic side (the design's links, annulus and commissures held, free edge free, no contact; \texttt{ibvalve design -{}-static-load}, data of convergence/static\_load.sh, N = 192). Left: how far the middle of each free edge reaches past the valve's axis ($< 0$: a gap at the centre). Middle: the prolapse depth, the leaflets' lowest point below the annulus's ($> 0$: prolapse). Right: the mean circumferential strain (laws) and the free edges' slack (shapes). Shaded: the diastolic pressure differences P$_{ao}$ - P$_{lv}$ of the kept runs' third beat at the hypotensive, normal and hypertensive loads; dotted: the design pressure, 60 mmHg. A curve that stops has no equilibrium beyond it.
#
# gnuplot -e "out='DIR'" figures/static-load.gp     (static='convergence/data/static_load' by default)
if (!exists("out")) out = '.'
if (!exists("static")) static = 'convergence/data/static_load'
set terminal pdfcairo size 7in,5in font ',8'
set output out.'/static-load.pdf'
f(l) = static.'/'.l.'.dat'
# (joined, not sprintf: gnuplot 5.4's sprintf cuts long results short)
kept(list) = system("for l in ".list."; do test -s '".static."'/$l.dat && printf '%s ' $l; done")
group1 = kept('standard linear half_rate double_rate low_strain high_strain')
group2 = kept('standard minus2mm_free_edge plus2mm_free_edge minus2mm_height plus2mm_height')
if (words(group1) + words(group2) == 0) {
  set label 1 'no data: run sh convergence/static_load.sh' at graph 0.5, graph 0.5 center noenhanced
  plot [0:1][0:1] NaN notitle
  exit
}
name(l) = system(sprintf("printf '%%s' '%s' | tr _ ' '", l))
loads = static.'/loads.dat'
nloads = system(sprintf("test -s '%s' && grep -vc '^#' '%s' || echo 0", loads, loads)) + 0
lo(i) = system(sprintf("awk '!/^#/ && ++n == %d { print $2 }' '%s'", i, loads)) + 0
hi(i) = system(sprintf("awk '!/^#/ && ++n == %d { print $3 }' '%s'", i, loads)) + 0
load(i) = system(sprintf("awk '!/^#/ && ++n == %d { sub(/tensive/, \"\", $1); print $1 }' '%s'", i, loads))
set style rect fc rgb '#e8e8e8' fs solid 1.0 noborder
do for [i = 1:nloads] {
  set object i rect from lo(i), graph 0 to hi(i), graph 1 behind
  # the band's name just above the frame, where no curve runs
  set label 10 + i load(i) at first (lo(i) + hi(i)) / 2, graph 1 center offset 0, 0.6 font ',7' tc rgb 'gray30'
}
set arrow 1 from 60, graph 0 to 60, graph 1 nohead dt 3 lc rgb 'gray40' back
set xrange [0:210]
set xlabel 'p (mmHg)'
set multiplot layout 2,3
set tmargin 3.5   # room above each frame for the band names and the row's title
do for [g = 1:2] {
  laws = g == 1 ? group1 : group2
  # the row's name as the first panel's title (inside the frame, curves ran through it)
  set title (g == 1 ? 'the laws' : 'the shapes (standard law)') offset 0, 0.9 font ',8'
  set key bottom right samplen 2 font ',7'
  # the shapes' curves lie (all but a first point) above the dashed zero line: room below
  # it for the key, which the line would otherwise strike through
  if (g == 2) { set offsets 0, 0, 0, graph 0.45 }
  set ylabel 'free edge past the axis (cm)'
  plot for [l in laws] f(l) using 1:7 with linespoints pt 7 ps 0.3 lw 1.5 title name(l), \
       0 with lines lc rgb 'black' dt 2 notitle
  unset key
  unset title
  set offsets 0, 0, 0, 0
  set ylabel 'prolapse depth (cm)'
  plot for [l in laws] f(l) using 1:8 with linespoints pt 7 ps 0.3 lw 1.5 notitle, \
       0 with lines lc rgb 'black' dt 2 notitle
  # the laws differ in strain; the shapes (one law) in how much their free edges bow
  set ylabel (g == 1 ? 'mean circumferential strain' : 'free-edge slack')
  plot for [l in laws] f(l) using 1:(g == 1 ? $3 : $6) with linespoints pt 7 ps 0.3 lw 1.5 notitle
}
unset multiplot
