# caption: Pressures and flow of a run of the valve in fluid in the paper's layout. Top: ventricular, aortic and Windkessel pressure. Bottom: the flux through the meter disk, with the net volume of each beat (forward minus reverse, from ibvalve analyze) written on it.
#
# gnuplot -e "bc='PREFIX_bc.dat'; out='DIR'" figures/fsi-trace.gp
#   bc     the run's trace (ibvalve fsi); default results.'/fsi_bc.dat'
#   beats  its per-beat table (ibvalve analyze); default: bc with _bc.dat -> _beats.tsv
#   out    output folder (default '.'); name: output file name without extension
#          (default 'fsi-trace')
#   term   'pdf' (default, as every figure of the paper) or 'png'
#   cycle  beat length, s (default 0.8)
#   title  a line above the plots (make paper: the case, N, grid, how far the run got)
# Without a trace (make paper before any run is kept) it draws a page saying so,
# so the paper still builds.
if (!exists("out")) out = '.'
if (!exists("name")) name = 'fsi-trace'
if (!exists("term")) term = 'pdf'
if (!exists("cycle")) cycle = 0.8
if (!exists("bc")) bc = (exists("results") ? results : 'verify/results').'/fsi_bc.dat'
if (!exists("beats")) beats = (strstrt(bc, '_bc.dat') > 0 ? bc[1:strstrt(bc, '_bc.dat') - 1] : bc).'_beats.tsv'
have_bc = system(sprintf("test -s '%s' && echo 1 || echo 0", bc)) + 0
have_beats = system(sprintf("test -s '%s' && echo 1 || echo 0", beats)) + 0

if (term eq 'png') {
  set terminal pngcairo size 1300,1000 font ',15' enhanced
  set output out.'/'.name.'.png'
} else {
  set terminal pdfcairo size 6.5in,5in font ',10' enhanced
  set output out.'/'.name.'.pdf'
}

if (!have_bc) {
  unset border; unset tics; unset key
  set label 1 sprintf("no run trace '%s': run ibvalve fsi, then\ngnuplot -e \"bc='PREFIX_bc.dat'\" figures/fsi-trace.gp", bc) \
      at graph 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN
  exit
}

# the extent of the run, for the ranges and the beat boundaries
stats bc using 1 nooutput name 'T'
stats bc using 3 nooutput name 'Q'
t_lo = 0
t_hi = ceil(T_max / cycle - 1e-4) * cycle  # a trace ends a step past a beat: not a new beat
if (t_hi < T_max) t_hi = T_max
set xrange [t_lo:t_hi]
set for [k = 1:int(t_hi / cycle + 0.5) - 1] arrow from k * cycle, graph 0 to k * cycle, graph 1 nohead dt 3 lc rgb '#999999'

if (exists("title")) { set multiplot layout 2,1 margins 0.1, 0.97, 0.09, 0.93 spacing 0, 0.07 title title noenhanced } else {
  set multiplot layout 2,1 margins 0.1, 0.97, 0.09, 0.97 spacing 0, 0.07 }
set grid ytics lc rgb '#dddddd'
unset xlabel
set ylabel 'pressure (mmHg)'
# room above the curves for a one-line legend
stats bc using 5 nooutput name 'PLV'
stats bc using 2 nooutput name 'PAO'
p_hi = (PLV_max > PAO_max ? PLV_max : PAO_max)
p_lo = (PLV_min < PAO_min ? PLV_min : PAO_min)
p_span = p_hi - p_lo
if (p_span <= 0) p_span = 1
set yrange [p_lo - 0.05 * p_span : p_hi + 0.2 * p_span]
set key top center horizontal Left reverse samplen 2 width 2 opaque
plot bc using 1:5 with lines lw 2 lc rgb '#d62728' title 'P_{LV}', \
     bc using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'P_{Ao}', \
     bc using 1:4 with lines lw 1.5 dt 2 lc rgb '#2ca02c' title 'P_{Wk}'

# the flow, with each beat's net volume written on it
span = Q_max - Q_min
if (span <= 0) span = 1
set yrange [Q_min - 0.05 * span : Q_max + 0.22 * span]
y_label = Q_max + 0.12 * span
set xlabel 't (s)'
set ylabel 'Q (ml/s)'
unset key
# at the middle of each beat; a partial beat (the run starts or ends inside it) says so
beat_text(net, t0, t1) = sprintf("net %.1f ml%s", net, (t1 - t0 < 0.98 * cycle) ? " (partial)" : "")
if (have_beats) {
  plot bc using 1:3 with lines lw 1.5 lc rgb '#000000' title 'Q', \
       beats using (($1 + 0.5) * cycle):($3 - $2 < 0.01 * cycle ? NaN : y_label):(beat_text($11, $2, $3)) every ::1 with labels font ',13' \
             tc rgb '#9467bd' notitle
} else {
  set label 2 sprintf("(no %s: run ibvalve analyze for the volumes)", beats) at graph 0.98, 0.92 right noenhanced
  plot bc using 1:3 with lines lw 1.5 lc rgb '#000000' title 'Q'
}
unset multiplot
