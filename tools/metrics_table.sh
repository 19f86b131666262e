#!/bin/sh
# metrics_table.sh [METRICS_TSV] : the per-beat table of the kept fluid-structure runs as a
# Markdown table, from the metrics file that tools/fsi_metrics.sh --all writes
# (default convergence/data/metrics.tsv), one row a run and beat, in the file's order.
#
#   sh tools/metrics_table.sh                       the table of convergence/data/metrics.tsv
#   sh tools/metrics_table.sh --check README.md     exit 1 unless README.md holds that table
#                                                   between its two marker lines (below)
#
# convergence/README.md keeps the table between the lines
#   <!-- begin: sh tools/metrics_table.sh -->  and  <!-- end: sh tools/metrics_table.sh -->
# and tests/cli_fsiruns.sh checks it with --check, so the table cannot drift from the data.
#
# Columns: the beat (0 is the closure from rest), the closure time, the reverse volume split
# into the closing jet and the leak after closure (bold from 0.1 ml), peak forward flow, mean
# forward pressure difference, net volume, the geometric orifice at peak flow and its fraction
# of the annulus, the smallest orifice over the beat's frames (the closed valve's floor), the free edges' slack in
# mid-diastole and the prolapse depth (> 0: a belly below the annulus's lowest point). A
# partial beat, cut by the end of a kept run, shows only what such a beat measures: its
# reverse volume, smallest orifice, slack and prolapse (and, for a run cut in its first beat,
# the start-up jet's net volume); '-' where the run has no frames.
# Numbers are rounded as printf rounds them.
#
# Exit status: 0, 1 (--check: the table differs; the difference is printed), 2 bad input.
set -u
check=
case ${1:-} in
  -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
  --check) [ $# -ge 2 ] || { echo "metrics_table: --check needs a file" >&2; exit 2; }
           check=$2; shift 2 ;;
esac
root=$(cd "$(dirname "$0")/.." && pwd)
tsv=${1:-$root/convergence/data/metrics.tsv}
[ -r "$tsv" ] || { echo "metrics_table: cannot read '$tsv'" >&2; exit 2; }
head -n 1 "$tsv" | grep -q '^case	N	grid	status	beat	partial	t_close_s' ||
  { echo "metrics_table: $tsv:1: expected the header of tools/fsi_metrics.sh --all (case N grid status beat partial t_close_s ...)" >&2; exit 2; }

table() {
  echo '| case | beat | t_close (s) | reverse = closing + leak (ml) | Q_peak (ml/s) | mean ΔP fwd (mmHg) | net (ml) | A_o at peak (cm²) / open fraction | A_min (cm²) | slack (mid-diastole) | prolapse (cm) |'
  echo '|---|---|---|---|---|---|---|---|---|---|---|'
  awk -F '\t' -v file="$tsv" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    function v(name) { return $(col[name]) }
    function num(name, fmt) { x = v(name); return (x == "nan" || x == "-" || x == "") ? "–" : sprintf(fmt, x) }
    NF < 20 { printf "metrics_table: %s:%d: expected 20 columns, found %d\n", file, NR, NF > "/dev/stderr"; exit 2 }
    {
      beat = v("beat") == 0 ? "0 (from rest)" : v("beat")
      partial = v("partial") == 1
      if (partial) {
        reached = v("status"); sub(/.*t = /, "", reached); sub(/ s\).*/, "", reached)
        beat = sprintf("%s (partial, to %.3f s)", v("beat") == 0 ? "0, from rest" : v("beat"), reached)
      }
      leak = v("leakage_ml") >= 0.1 ? sprintf("**%.2f**", v("leakage_ml")) : sprintf("%.3f", v("leakage_ml"))
      reverse = sprintf("%.2f = %.2f + %s", v("reverse_ml"), v("closing_ml"), leak)
      if (partial) {
        net = v("beat") == 0 ? num("net_ml", "%.1f") : "–"
        printf "| %s | %s | – | %s | – | – | %s | – | %s | %s | %s |\n", v("case"), beat, reverse, net,
          num("orifice_min_cm2", "%.2f"), num("slack_diastole", "%.3f"), num("prolapse_max_cm", "%.3f")
      } else
        printf "| %s | %s | %s | %s | %s | %s | %s | %s / %s | %s | %s | %s |\n", v("case"), beat,
          num("t_close_s", "%.3f"), reverse, num("Q_peak_ml_s", "%.1f"), num("dP_fwd_mmHg", "%.1f"),
          num("net_ml", "%.1f"), num("orifice_peak_cm2", "%.2f"), num("open_fraction_peak", "%.2f"),
          num("orifice_min_cm2", "%.2f"), num("slack_diastole", "%.3f"), num("prolapse_max_cm", "%.3f")
    }' "$tsv"
}

if [ -z "$check" ]; then table; exit $?; fi
[ -r "$check" ] || { echo "metrics_table: cannot read '$check'" >&2; exit 2; }
begin='<!-- begin: sh tools/metrics_table.sh -->' end='<!-- end: sh tools/metrics_table.sh -->'
grep -qxF "$begin" "$check" && grep -qxF "$end" "$check" ||
  { echo "metrics_table: $check: expected the marker lines '$begin' and '$end'" >&2; exit 2; }
tmp=${TMPDIR:-/tmp}/metrics_table.$$
trap 'rm -f "$tmp.want" "$tmp.have"' EXIT
table > "$tmp.want" || exit 2
awk -v b="$begin" -v e="$end" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' "$check" > "$tmp.have"
if cmp -s "$tmp.want" "$tmp.have"; then exit 0; fi
echo "metrics_table: the table in $check differs from $tsv (< in the file, > from the data):"
diff "$tmp.have" "$tmp.want" | head -n 40
echo "metrics_table: regenerate it with sh tools/metrics_table.sh and paste it between the markers"
exit 1
