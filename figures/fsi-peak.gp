# caption: The kept runs at peak flow, side by side: z-velocity w on the plane x = 0 (side view, y across, z up) at the frame of peak forward flow of each run's last kept beat, with the leaflets' cut by the plane (black) and the level of the annulus's lowest point (dashed: a leaflet below it prolapses). One colour scale for all panels. A run's last kept beat is its third where it ran three (normal) and its second where it ran two (the variants), and the beats differ (the standard valve's peak flow rises from its second beat to its third, Table~\ref{tab:fsi-metrics}): compare a variant with the standard valve's second beat there. The paper's figure of its eight models at peak flow compares the same views.
#
# gnuplot -e "data='convergence/data'; cases='normal linear half_rate'; out='DIR'" figures/fsi-peak.gp
#   data   the folder of kept runs: data/CASE/slices/ as tools/keep_run.sh writes it (the
#          eight panels of `ibvalve frames --out`; panel `peak` is the peak-flow frame)
#   cases  the runs, separated by spaces; one without slices is skipped and named
#   peak   the panel to draw (default 4, "peak flow"; 0-7: closed ... just closed or end of beat)
#   out, name, term, title   as in figures/fsi-slices.gp (name default 'fsi-peak')
if (!exists("data")) data = 'convergence/data'
# the paper's eight models at peak flow, in its order
if (!exists("cases")) cases = 'normal linear half_rate double_rate minus2mm_free_edge plus2mm_free_edge minus2mm_height plus2mm_height'
if (!exists("out")) out = '.'
if (!exists("name")) name = 'fsi-peak'
if (!exists("term")) term = 'pdf'
if (!exists("peak")) peak = 4

dir(c) = data.'/'.c.'/slices'
have(c) = system(sprintf("test -s '%s/slices.gp' && echo 1 || echo 0", dir(c))) + 0
# one value of a case's slices.gp (a line "panels = 8; wmax = ...; half_width = ...")
val(c, key) = system(sprintf("sed -n 's/.*\\<%s = \\([-0-9.eE+]*\\).*/\\1/p' '%s/slices.gp' | head -n 1", key, dir(c))) + 0
has(c, key) = system(sprintf("grep -c '\\<%s = ' '%s/slices.gp'", key, dir(c))) + 0
label(c, p) = system(sprintf("sed -n 's/^label_%d = \"\\(.*\\)\";.*/\\1/p' '%s/slices.gp'", p, dir(c)))
kept = ''
missing = ''
do for [c in cases] { if (have(c)) { kept = kept.' '.c } else { missing = missing.' '.c } }
n = words(kept)

# the canvas, width over height (the colour bar is sized to the panels that 'size ratio -1' draws)
canvas_aspect = term eq 'png' ? (n > 0 ? 380.0 * n + 200 : 800) / 1000.0 : (n > 4 ? 10 / 3.2 : 6.5 / 4.5)
if (term eq 'png') {
  set terminal pngcairo size (n > 0 ? 380 * n + 200 : 800),1000 font ',14' enhanced
  set output out.'/'.name.'.png'
} else {
  set terminal pdfcairo size (n > 4 ? 10 : 6.5)in,(n > 4 ? 3.2 : 4.5)in font ',9' enhanced
  set output out.'/'.name.'.pdf'
}
if (n == 0) {
  unset border; unset tics; unset key
  set label 1 sprintf("no slice data of%s under %s:\nkeep runs with frames (tools/keep_run.sh)", cases, data) at screen 0.5, 0.5 center noenhanced
  plot [0:1][0:1] NaN notitle
  exit
}
# one colour scale: the largest |w| in the panels drawn (not over all eight panels of a case,
# whose peak flow would wash out a diastolic view)
wmax = 0
do for [c in kept] {
  stats sprintf('%s/side_%d.dat', dir(c), peak) using 3 nooutput name 'W'
  w = abs(W_min) > abs(W_max) ? abs(W_min) : abs(W_max)
  if (w > wmax) { wmax = w }
}
if (wmax <= 0) { wmax = 1 }
set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')
set cbrange [-wmax:wmax]
unset key
set tics out nomirror scale 0.5
set size ratio -1
ttl = exists("title") ? title : ''
if (strlen(missing) > 0) ttl = ttl.(strlen(ttl) > 0 ? '; ' : '').'no slices kept yet:'.missing
if (strlen(ttl) > 0) { set multiplot title ttl noenhanced } else { set multiplot }
lm = 0.05; rm = 0.91
cw = (rm - lm) / n
do for [i = 1:n] {
  c = word(kept, i)
  L = val(c, 'half_width')
  set lmargin at screen lm + (i - 1) * cw + 0.012
  set rmargin at screen lm + i * cw - 0.004
  set tmargin at screen 0.86; set bmargin at screen 0.08
  set xrange [-L:L]; set yrange [val(c, 'z_lo'):val(c, 'z_hi')]
  set xtics L; set ytics 2
  set format x (i == 1 ? '%g' : ''); set format y (i == 1 ? '%g' : '')
  set ylabel (i == 1 ? 'z (cm)' : '') offset 1.5,0
  set xlabel (i == 1 ? 'y (cm)' : '') offset 0,0.2
  set title sprintf("%s\n%s, t = %.3f s\nQ = %.0f ml/s", c, label(c, peak), val(c, sprintf("time_%d", peak)), (abs(val(c, sprintf("q_%d", peak))) < 0.5 ? 0 : val(c, sprintf("q_%d", peak)))) noenhanced offset 0,-0.4  # no "-0"
  if (i == n) {  # the bar as tall as a panel: its width times the box's aspect, from the panels' foot
    ph = (cw - 0.016) * canvas_aspect * (val(c, 'z_hi') - val(c, 'z_lo')) / (2 * L)
    ph = ph > 0.78 ? 0.78 : ph
    set colorbox user origin screen rm + 0.015, 0.08 size screen 0.012, ph
    set cblabel 'w (cm/s)'
  } else { unset colorbox }
  # the annulus's lowest point (slices kept before 2026-12-17 have none)
  if (has(c, sprintf('annulus_z_%d', peak))) {
    za = val(c, sprintf('annulus_z_%d', peak))
    set arrow 1 from -L, za to L, za nohead dt 2 lw 1 lc rgb '#444444' front
  }
  plot sprintf('%s/side_%d.dat', dir(c), peak) using 1:2:3 with image, \
       sprintf('%s/side_cut_%d.dat', dir(c), peak) using 1:2 with lines lw 2 lc rgb 'black'
  unset arrow 1
}
unset multiplot
