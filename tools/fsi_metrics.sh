#!/bin/sh
# fsi_metrics.sh DIR PREFIX     the sealing and opening metrics of a kept run, one row a beat
# fsi_metrics.sh --all DATADIR  every kept run's rows (DATADIR/*/PREFIX_metrics.tsv) in one table,
#                               with the case, N, grid and status of its PROVENANCE
#
# From DIR/PREFIX_beats.tsv, PREFIX_beats_detail.tsv (ibvalve analyze) and PREFIX_orifice.tsv
# (ibvalve frames --orifice, optional). Columns:
#   beat, partial        the beat k ([k T, (k+1) T), T = $CYCLE, default 0.8 s); 1: cut short
#                        (a beat shorter than T / 100 is left out: the run's last row, at
#                        n dt = 1.600008 s for 66667 steps, only just past the beat's end)
#   t_close_s            closure time (analyze: the end of forward flow); NaN/- if it never opened
#                        (also - with Q_peak and dP_fwd in a partial beat cut off before its
#                        systole, where the mean P_lv - P_ao over the ejection is negative: its
#                        forward flow is the start-up from rest or ringing, not an opening)
#   reverse_ml           reverse volume of the beat = closing_ml + leakage_ml (the back-flow of
#                        the closing jet, then the leak once closed; beats.h)
#   Q_peak_ml_s          peak forward flow; dP_fwd_mmHg: mean P_lv - P_ao over the ejection
#                        (analyze: the stretch around the peak where Q >= 5% of it; beats.h)
#   forward_ml, net_ml
#   t_peak_frame_s       the frame of largest Q in the beat (frames every frame_interval, so up
#                        to half an interval from the trace's peak)
#   orifice_peak_cm2     orifice area of that frame (orifice.h: the free edges' polygon on z = 0)
#   open_fraction_peak   over the annulus's projected area
#   orifice_min_cm2      the smallest orifice area of the beat's frames: the closed valve's
#                        floor, the coaptation gap the IB method keeps (about a mesh width
#                        between coapting leaflets), a measure of resolution, not of a leak
#   slack_diastole       the free edges' slack (orifice.h: length over the straight path from
#                        commissure to the centre and back, less 1), the mean of the three
#                        leaflets averaged over the beat's frames from k T + 0.1 s to k T + 0.5 s
#                        (the closed valve in mid-diastole, before the opening at ~0.56 s of the
#                        beat); - where the orifice table has no slack column or no such frame
#   prolapse_max_cm      the largest prolapse depth of the beat's frames (orifice.h: the
#                        annulus's lowest z less the leaflets' lowest; > 0: a belly sags below
#                        the annulus, the paper's prolapse); - without a prolapse column
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
cycle=${CYCLE:-0.8}
if [ "${1:-}" = --all ]; then
  [ $# -eq 2 ] && [ -d "$2" ] || { echo "usage: fsi_metrics.sh --all DATADIR" >&2; exit 2; }
  first=1
  for m in "$2"/*/*_metrics.tsv; do
    [ -f "$m" ] || continue
    d=$(dirname "$m"); c=$(basename "$d")
    N=$(sed -n 's/^valve: *N = \([0-9?]*\);.*/\1/p' "$d/PROVENANCE")
    grid=$(sed -n 's/^valve:.*grid \([0-9x?]*\) cells.*/\1/p' "$d/PROVENANCE")
    st=$(sed -n 's/^status: *\([a-z]*\), t reached \([0-9.]*\) s.*/\1 (t = \2 s)/p' "$d/PROVENANCE")
    if [ $first = 1 ]; then printf 'case\tN\tgrid\tstatus\t'; head -n 1 "$m"; first=0; fi
    tail -n +2 "$m" | awk -v c="$c" -v N="$N" -v g="$grid" -v s="$st" '{ print c "\t" N "\t" g "\t" s "\t" $0 }'
  done
  exit 0
fi
[ $# -eq 2 ] || { sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0" >&2; exit 2; }
d=$1 p=$2
for f in "$d/${p}_beats.tsv" "$d/${p}_beats_detail.tsv"; do
  [ -r "$f" ] || { echo "fsi_metrics: cannot read $f (ibvalve analyze PREFIX_bc.dat)" >&2; exit 2; }
done
o=$d/${p}_orifice.tsv
[ -r "$o" ] || o=/dev/null
awk -F'\t' -v OFS='\t' -v cycle="$cycle" '
  FILENAME == ARGV[1] && FNR == 1 { for (i = 1; i <= NF; i++) cb[$i] = i; next }
  FILENAME == ARGV[1] && $cb["t_end"] - $cb["t_start"] < 0.01 * cycle { next }  # a sliver: the last row past k T
  FILENAME == ARGV[1] { k = $1; nb[++n] = k; Qp[k] = $cb["Q_peak_ml_s"]; fw[k] = $cb["forward_ml"]
                        rv[k] = $cb["reverse_ml"]; nt[k] = $cb["net_ml"]; next }
  FILENAME == ARGV[2] && FNR == 1 { for (i = 1; i <= NF; i++) cd[$i] = i; next }
  FILENAME == ARGV[2] { k = $1; pa[k] = $cd["partial"]; tc[k] = $cd["t_close"]; dp[k] = $cd["dp_forward_mmHg"]
                        cl[k] = $cd["closing_ml"]; lk[k] = $cd["leakage_ml"]; next }
  FILENAME == ARGV[3] && FNR == 1 { for (i = 1; i <= NF; i++) co[$i] = i; next }
  FILENAME == ARGV[3] { t = $co["t_s"]; k = int(t / cycle + 1e-9); q = $co["Q_ml_s"]; a = $co["orifice_cm2"]
                        if (!(k in qf) || q > qf[k]) { qf[k] = q; tf[k] = t; af[k] = a; ff[k] = $co["open_fraction"] }
                        if (!(k in amin) || a < amin[k]) amin[k] = a
                        if (("slack_mean" in co) && t >= k * cycle + 0.1 && t <= k * cycle + 0.5) {
                          ss[k] += $co["slack_mean"]; sn[k]++ }
                        if (("prolapse_cm" in co) && (!(k in pm) || $co["prolapse_cm"] + 0 > pm[k])) pm[k] = $co["prolapse_cm"] + 0
                        next }
  END {
    print "beat", "partial", "t_close_s", "reverse_ml", "closing_ml", "leakage_ml", "Q_peak_ml_s", "dP_fwd_mmHg",
          "forward_ml", "net_ml", "t_peak_frame_s", "orifice_peak_cm2", "open_fraction_peak", "orifice_min_cm2",
          "slack_diastole", "prolapse_max_cm"
    for (i = 1; i <= n; i++) { k = nb[i]
      shut = pa[k] == 1 && dp[k] + 0 < 0  # a partial beat that never reached its systole
      print k, pa[k], shut ? "-" : sprintf("%.4f", tc[k]), sprintf("%.3f", rv[k]), sprintf("%.3f", cl[k]), sprintf("%.3f", lk[k]),
            shut ? "-" : sprintf("%.1f", Qp[k]), shut ? "-" : sprintf("%.2f", dp[k]), sprintf("%.3f", fw[k]), sprintf("%.3f", nt[k]),
            (k in tf) ? sprintf("%.3f", tf[k]) : "-", (k in af) ? sprintf("%.4f", af[k]) : "-",
            (k in ff) ? sprintf("%.4f", ff[k]) : "-", (k in amin) ? sprintf("%.4f", amin[k]) : "-",
            (k in sn) ? sprintf("%.4f", ss[k] / sn[k]) : "-", (k in pm) ? sprintf("%.4f", pm[k]) : "-" }
  }' "$d/${p}_beats.tsv" "$d/${p}_beats_detail.tsv" "$o"
