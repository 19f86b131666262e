# caption: Kept runs of the valve in fluid side by side. Top: aortic pressure (solid) and ventricular pressure (thin, dashed) of each run. Bottom: the flux through the meter disk. The runs' colours are the same in both panels.
#
# gnuplot -e "data='convergence/data'; cases='normal hypotensive hypertensive'; out='DIR'" figures/fsi-compare.gp
#   data   the folder of kept runs (tools/keep_run.sh): data/CASE/CASE_bc.dat for each case
#   cases  the runs to draw, separated by spaces (a case without a kept trace is skipped and
#          named in the figure); default 'normal hypotensive hypertensive'
#   out    output folder (default '.'); name: output file name without extension
#          (default 'fsi-compare')
#   term   'pdf' (default) or 'png'
#   cycle  beat length, s (default 0.8)
#   title  a line above the plots
# The paper draws the three loads (its figures of flows and pressures at physiological, low
# and high load) and the fine against the coarse grid (its convergence appendix) this way.
if (!exists("data")) data = 'convergence/data'
if (!exists("cases")) cases = 'normal hypotensive hypertensive'
if (!exists("out")) out = '.'
if (!exists("name")) name = 'fsi-compare'
if (!exists("term")) term = 'pdf'
if (!exists("cycle")) cycle = 0.8

trace(c) = data.'/'.c.'/'.c.'_bc.dat'
have(c) = system(sprintf("test -s '%s' && echo 1 || echo 0", trace(c))) + 0
kept = ''
missing = ''
do for [c in cases] { if (have(c)) { kept = kept.' '.c } else { missing = missing.' '.c } }

if (term eq 'png') {
  set terminal pngcairo size 1300,1000 font ',15' enhanced
  set output out.'/'.name.'.png'
} else {
  set terminal pdfcairo size 6.5in,5in font ',10' enhanced
  set output out.'/'.name.'.pdf'
}

if (words(kept) == 0) {
  unset border; unset tics; unset key
  set label 1 sprintf("no kept trace of%s under %s:\nrun convergence/run_case.sh CASE, then tools/keep_run.sh", cases, data) \
      at graph 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN
  exit
}

# the common time range: to the end of the longest run, in whole beats
t_hi = 0
do for [c in kept] {
  stats trace(c) using 1 nooutput name 'T'
  if (T_max > t_hi) { t_hi = T_max }
}
t_hi = ceil(t_hi / cycle - 1e-4) * cycle  # a trace ends a step past a beat: not a new beat
set xrange [0:t_hi]
set for [k = 1:int(t_hi / cycle + 0.5) - 1] arrow from k * cycle, graph 0 to k * cycle, graph 1 nohead dt 3 lc rgb '#999999'
colour(i) = word('#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e #8c564b #e377c2 #17becf', (i - 1) % 8 + 1)

ttl = exists("title") ? title : ''
if (strlen(missing) > 0) ttl = ttl.(strlen(ttl) > 0 ? '; ' : '').'not kept yet:'.missing
if (strlen(ttl) > 0) { set multiplot layout 2,1 margins 0.1, 0.97, 0.09, 0.93 spacing 0, 0.07 title ttl noenhanced } else {
  set multiplot layout 2,1 margins 0.1, 0.97, 0.09, 0.97 spacing 0, 0.07 }
set grid ytics lc rgb '#dddddd'
set key top left horizontal Left reverse samplen 2 width 1 opaque noenhanced
set ylabel 'pressure (mmHg)'
# headroom above the highest pressure of all runs for the key (it would hide the systolic peaks)
p_lo = 1e30; p_hi = -1e30
do for [c in kept] {
  stats trace(c) using 2 nooutput name 'PA'
  stats trace(c) using 5 nooutput name 'PL'
  p_lo = PA_min < p_lo ? PA_min : p_lo; p_lo = PL_min < p_lo ? PL_min : p_lo
  p_hi = PA_max > p_hi ? PA_max : p_hi; p_hi = PL_max > p_hi ? PL_max : p_hi
}
p_span = p_hi > p_lo ? p_hi - p_lo : 1
set yrange [p_lo - 0.05 * p_span : p_hi + 0.25 * p_span]
plot for [i = 1:words(kept)] trace(word(kept, i)) using 1:2 with lines lw 2 lc rgb colour(i) title word(kept, i), \
     for [i = 1:words(kept)] trace(word(kept, i)) using 1:5 with lines lw 0.8 dt 2 lc rgb colour(i) notitle
set xlabel 't (s)'
set ylabel 'Q (ml/s)'
set autoscale y
unset key
plot for [i = 1:words(kept)] trace(word(kept, i)) using 1:3 with lines lw 1.2 lc rgb colour(i) title word(kept, i)
unset multiplot
