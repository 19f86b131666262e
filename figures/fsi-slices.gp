# caption: Slice views of a run of the valve in fluid at eight times of a beat picked from the flow (closed, unloading, opening, just open, peak flow, decelerating, closing, just closed; \emph{end of beat} instead where the closing back-flow, or the ringing of the closed valve, still exceeds 5\% of the peak flow at the beat's last frame). Top row: z-velocity w on the plane x = 0 (side view, y across, z up); bottom row: w on the plane z = 0 (top view) with the free edge of the middle leaflet layer seen from above (grey). Black: the leaflets' cut by the plane; dashed: the level of the annulus's lowest point (a leaflet below it prolapses). One colour scale for all frames, to the largest $|w|$ of the peak-flow frame (the closing back-flow, faster near the leaflets, saturates it).
#
#   bin/ibvalve frames PREFIX_frames.h5 --out DIR [--beat K]     (the plain data, see --help)
#   gnuplot -e "data='DIR'; out='FOLDER'" figures/fsi-slices.gp
#   data   the folder `ibvalve frames` wrote; default results.'/fsi_slices'
#   out    output folder (default '.'); name: file name without extension (default 'fsi-slices')
#   term   'pdf' (default, as every figure of the paper) or 'png'
#   title  a line above the panels (make paper: the case, N, grid, how far the run got)
#   panel  draw only this panel (side over top, one frame: the movie's frames, `make movie`)
# Without the data (make paper before any run with frames is kept) it draws a page saying
# so, so the paper still builds.
if (!exists("out")) out = '.'
if (!exists("name")) name = 'fsi-slices'
if (!exists("term")) term = 'pdf'
if (!exists("data")) data = (exists("results") ? results : 'verify/results').'/fsi_slices'
have = system(sprintf("test -s '%s/slices.gp' && echo 1 || echo 0", data)) + 0
single = exists("panel")

if (term eq 'png') {
  if (single) { set terminal pngcairo size 600,1000 font ',16' enhanced }
  else { set terminal pngcairo size 2400,1150 font ',17' enhanced }
  set output out.'/'.name.'.png'
} else {
  set terminal pdfcairo size 10in,4.8in font ',9' enhanced
  set output out.'/'.name.'.pdf'
}
if (!have) {
  unset border; unset tics; unset key
  set label 1 sprintf("no slice data in %s:\nrun ibvalve fsi --frame-interval T, then ibvalve frames PREFIX\\_frames.h5 --out %s", data, data) at screen 0.5, 0.5 center
  plot [0:1][0:1] NaN notitle
  exit
}
load data.'/slices.gp'
L = half_width
# a diverging palette: blue (backward) - white - red (forward), symmetric about w = 0
set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 '#b2182b')
# the colour scale: the peak-flow frame's largest |w| (side and top view), so that the jet is
# drawn at full strength; the faster, local back-flow of the closing saturates it. Frames not
# picked from the flow (no "peak flow" panel) take the largest |w| of all (wmax, slices.gp).
wscale = wmax
if (panels == 8 && label_4 eq "peak flow") {
  stats data.'/side_4.dat' using (abs($3)) nooutput name 'WS'
  stats data.'/top_4.dat' using (abs($3)) nooutput name 'WT'
  wscale = WS_max > WT_max ? WS_max : WT_max
}
set cbrange [-wscale:wscale]
unset key
set tics out nomirror scale 0.5
set size ratio -1
first = single ? panel : 0
last = single ? panel : panels - 1
n = last - first + 1
if (exists("title")) { set multiplot title title noenhanced } else { set multiplot }
# column width and the two rows (side: 4L x 2L aspect 2; top: square)
lm = single ? 0.13 : 0.04; rm = single ? 0.76 : 0.93
cw = (rm - lm) / n
do for [p = first:last] {
  c = p - first
  set lmargin at screen lm + c * cw + 0.012
  set rmargin at screen lm + (c + 1) * cw - 0.004
  # side view: w on x = 0
  set tmargin at screen 0.86; set bmargin at screen 0.38
  set xrange [-L:L]; set yrange [z_lo:z_hi]
  set xtics L; set ytics 2
  set format x (c == 0 ? '%g' : ''); set format y (c == 0 ? '%g' : '')
  set ylabel (c == 0 ? 'z (cm)' : '') offset 1.5,0
  set xlabel (c == 0 ? 'y (cm)' : '') offset 0,0.2
  set title sprintf("{/:Bold %s}\nt = %.3f s\nQ = %.0f ml/s", value(sprintf('label_%d', p)), value(sprintf('time_%d', p)), (abs(value(sprintf('q_%d', p))) < 0.5 ? 0 : value(sprintf('q_%d', p)))) offset 0,-0.4  # no "-0"
  if (p == last) {
    set colorbox user origin screen rm + 0.015, 0.38 size screen 0.012, 0.48
    set cblabel 'w (cm/s)'
  } else { unset colorbox }
  # the annulus's lowest point (slices.gp of data kept before 2026-12-17 has none)
  if (exists(sprintf('annulus_z_%d', p))) {
    za = value(sprintf('annulus_z_%d', p))
    set arrow 1 from -L, za to L, za nohead dt 2 lw 1 lc rgb '#444444' front
  }
  plot sprintf('%s/side_%d.dat', data, p) using 1:2:3 with image, \
       sprintf('%s/side_cut_%d.dat', data, p) using 1:2 with lines lw 2.5 lc rgb 'black'
  unset arrow 1
  # top view: w on z = 0
  unset title
  set tmargin at screen 0.31; set bmargin at screen 0.07
  set yrange [-L:L]; set ytics L
  set ylabel (c == 0 ? 'y (cm)' : '') offset 1.5,0
  set xlabel (c == 0 ? 'x (cm)' : '') offset 0,0.2
  unset colorbox
  plot sprintf('%s/top_%d.dat', data, p) using 1:2:3 with image, \
       sprintf('%s/top_edge_%d.dat', data, p) using 1:2 with lines lw 1.5 lc rgb '#555555', \
       sprintf('%s/top_cut_%d.dat', data, p) using 1:2 with lines lw 2.5 lc rgb 'black'
}
unset multiplot
