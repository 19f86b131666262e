#!/bin/sh
# cli_fsiruns.sh IBVALVE : the chain of the FSI-results tools on a run of a few steps (seconds):
#   - convergence/run_case.sh: --list, --dry-run, --status, refusals (status 2); the small48 case for 20
#     steps, then resumed to 40 from its checkpoint (two segments in _run.txt, 40 trace rows, the
#     trace bitwise that of one 40-step run), then "already there" (nothing run);
#   - tools/keep_run.sh: the decimated trace (first row, every 10th, rounded as documented), the
#     analyze tables, the orifice table, PROVENANCE's sha256 of the source trace;
#   - slices.gp's prolapse of panel 0 = the orifice table's for that frame;
#   - ibvalve frames --orifice: one row a frame, the area of frame 0 inside (0, annulus);
#     --beat-peaks one row for beat 0; refusals;
#   - tools/fsi_metrics.sh on hand-made tables: the orifice of the frame of largest Q;
#   - convergence/coarse_fine.sh on hand-made traces with a known difference, at 10 ms and 1 ms;
#   - tools/belly_depth.sh on a hand-made cut with a known sag and bulge; refusals;
#   - tools/metrics_table.sh: convergence/README.md's per-beat table is the kept data's (--check); a
#     hand-made metrics file's whole and partial beats; refusals.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
ib=$1
ib_abs=$(cd "$(dirname "$ib")" && pwd)/$(basename "$ib")
tmp=${IBV_TMP:-build/tmp}/cli_fsiruns
rm -rf "$tmp"; mkdir -p "$tmp"
IBV_FFTW_WISDOM=${IBV_FFTW_WISDOM-$(cd "$tmp" && pwd)/fftw.wisdom}; export IBV_FFTW_WISDOM # by hand: not ~/.cache
tmp=$(cd "$tmp" && pwd)
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok:   $*"; }
status() { want=$1; shift; "$@" > "$tmp/out.txt" 2>&1; got=$?
  [ "$got" -eq "$want" ] && ok "$* -> $got" || fail "$* -> $got (want $want): $(cat "$tmp/out.txt")"; }
rc=convergence/run_case.sh
status 0 sh $rc --list
grep -q '^fine  *96  *384 5e-6' "$tmp/out.txt" || fail "--list lacks the fine grid row"
status 0 sh $rc --dry-run --runs "$tmp/runs" normal
grep -q 'fsi --structure valve.h5 --nx 48 --dt 2.4e-5 --load normal' "$tmp/out.txt" || fail "dry run: $(cat "$tmp/out.txt")"
[ -e "$tmp/runs" ] && fail "--dry-run created $tmp/runs"
status 2 sh $rc --dry-run nosuchcase
status 2 sh $rc --t-end 0 normal
status 2 sh $rc --threads 0 normal
status 2 sh $rc --runs . normal
status 2 sh $rc
run="--runs $tmp/runs --threads 1 --bin $ib_abs"
status 0 sh $rc $run --t-end 0.00048 small48
status 0 sh $rc $run --t-end 0.00096 small48
grep -q 'resuming from small48_checkpoint.h5' "$tmp/out.txt" || fail "the second call did not resume"
d=$tmp/runs/small48
[ "$(grep -c '^== segment' "$d/small48_run.txt")" -eq 2 ] && ok "two segments in small48_run.txt" || fail "segments: $(cat "$d/small48_run.txt")"
[ "$(grep -vc '^#' "$d/small48_bc.dat")" -eq 40 ] && ok "40 trace rows" || fail "rows: $(grep -vc '^#' "$d/small48_bc.dat")"
mkdir -p "$tmp/one" && cp "$d/valve.h5" "$tmp/one/" &&
  (cd "$tmp/one" && "$ib_abs" fsi --structure valve.h5 --nx 24 --dt 2.4e-5 --t-end 0.00096 --threads 1 -q --out one \
     --fftw-wisdom "$d/wisdom.txt") &&
  cmp -s "$d/small48_bc.dat" "$tmp/one/one_bc.dat" && ok "resumed trace = one 40-step run, bit for bit" ||
  fail "resumed trace differs from one run ($(cmp "$d/small48_bc.dat" "$tmp/one/one_bc.dat" 2>&1))"
status 0 sh $rc $run --t-end 0.00096 small48
grep -q 'already reaches' "$tmp/out.txt" || fail "a finished run was run again: $(cat "$tmp/out.txt")"
# --status: the case stopped at 0.00096 s of its 1.6 is resumable; a case never started shows '-'
status 0 sh $rc --status --runs "$tmp/runs"
grep -q '^small48  *1.6  *t = 0.0010 s (0%) stopped, resumable' "$tmp/out.txt" || fail "--status small48: $(grep small48 "$tmp/out.txt")"
grep -q '^linear  *1.6  *- ' "$tmp/out.txt" || fail "--status linear: $(grep '^linear' "$tmp/out.txt")"

# keep_run
status 0 env KEEP_DIR="$tmp/data" IBVALVE="$ib_abs" sh tools/keep_run.sh small48 "$d"
k=$tmp/data/small48
for f in small48_bc.dat small48_beats.tsv small48_beats_detail.tsv small48_run.txt small48_orifice.tsv \
         small48_metrics.tsv slices/slices.gp slices/side_0.dat PROVENANCE; do
  [ -s "$k/$f" ] || fail "keep_run did not write $f"
done
# the slices' prolapse depth of panel 0 is the orifice table's for the same frame
fr0=$(awk -F'\t' '$1 == 0 { print $3 }' "$k/slices/frames.tsv")
pr0=$(sed -n 's/^annulus_z_0 = -*[0-9.]*; prolapse_0 = \(.*\)$/\1/p' "$k/slices/slices.gp")
awk -F'\t' -v f="$fr0" -v p="$pr0" 'NR > 1 && $1 == f { found = 1; ok = $11 == p } END { exit !(found && ok && p != "") }' \
  "$k/small48_orifice.tsv" && ok "slices.gp: panel 0's prolapse ($pr0 cm) = the orifice table's, frame $fr0" ||
  fail "slices.gp prolapse_0 '$pr0' against frame $fr0 of small48_orifice.tsv"
ls "$k" | grep -q -e checkpoint -e state -e 'valve.h5' && fail "keep_run kept a checkpoint, state or design: $(ls "$k")"
want=$(awk '!/^#/ { n++; if (n == 1 || n % 10 == 0) printf "%.8f %.3f %.3f %.3f %.3f\n", $1, $2, $3, $4, $5 }' "$d/small48_bc.dat")
got=$(grep -v '^#' "$k/small48_bc.dat")
[ "$want" = "$got" ] && ok "decimated trace: rows 1, 10, 20, 30, 40" || fail "decimated trace: $got"
sha=$(sha256sum < "$d/small48_bc.dat" | cut -c1-64)
grep -q "small48_bc.dat $(wc -c < "$d/small48_bc.dat" | tr -d ' ') $sha" "$k/PROVENANCE" && ok "PROVENANCE: size and sha256" ||
  fail "PROVENANCE: $(cat "$k/PROVENANCE")"
grep -q '^valve: *N = 48; grid 24x24x48' "$k/PROVENANCE" || fail "PROVENANCE valve line: $(grep valve: "$k/PROVENANCE")"

# frames --orifice
f=$d/small48_frames.h5
status 0 "$ib" frames "$f" --orifice
[ "$(tail -n +2 "$tmp/out.txt" | wc -l)" -eq "$("$ib" frames "$f" --list | grep -vc '^#')" ] && ok "--orifice: a row a frame" ||
  fail "--orifice rows: $(cat "$tmp/out.txt")"
awk -F'\t' 'NR == 2 { exit !($5 > 0 && $5 < $6 && $7 == sprintf("%.5f", $5 / $6)) }' "$tmp/out.txt" &&
  ok "frame 0: 0 < orifice < annulus" || fail "frame 0 orifice: $(sed -n 2p "$tmp/out.txt")"
awk -F'\t' 'NR == 1 { h = $11 == "prolapse_cm" } NR == 2 { good = h && $11 < 0 && $11 > -1 } END { exit !good }' "$tmp/out.txt" &&
  ok "frame 0: the designed valve's belly above its annulus (-1 < prolapse < 0)" || fail "frame 0 prolapse: $(sed -n 1,2p "$tmp/out.txt")"
status 0 "$ib" frames "$f" --orifice --beat-peaks
[ "$(tail -n +2 "$tmp/out.txt" | wc -l)" -eq 1 ] && head -n 1 "$tmp/out.txt" | grep -q '^beat' || fail "--beat-peaks: $(cat "$tmp/out.txt")"
status 2 "$ib" frames "$f" --orifice --layer 3
status 2 "$ib" frames "$f" --beat-peaks
status 2 "$ib" frames "$tmp/none_frames.h5" --orifice

# fsi_metrics on hand-made tables: beat 1's orifice is frame 7's (largest Q of the beat)
m=$tmp/metrics; mkdir -p "$m"
printf 'beat\tt_start\tt_end\tP_ao_min_mmHg\tP_ao_max_mmHg\tP_ao_mean_mmHg\tP_lv_max_mmHg\tQ_peak_ml_s\tforward_ml\treverse_ml\tnet_ml\tregurgitant_fraction\n0\t0\t0.8\t80\t120\t100\t125\t300\t70\t5\t65\t7.1\n1\t0.8\t1.6\t80\t120\t100\t125\t310\t71\t4\t67\t5.6\n' > "$m/x_beats.tsv"
printf 'beat\tpartial\tt_open\tt_close\tq_threshold_ml_s\tdp_forward_mmHg\tclosing_ml\tleakage_ml\n0\t0\t0.3\t0.6\t15\t10\t4.5\t0.5\n1\t0\t1.1\t1.4\t15\t11\t3.5\t0.5\n' > "$m/x_beats_detail.tsv"
printf 'frame\tstep\tt_s\tQ_ml_s\torifice_cm2\tannulus_cm2\topen_fraction\n6\t1\t0.9\t100\t1.0\t4\t0.25\n7\t2\t1.0\t305\t2.5\t4\t0.625\n8\t3\t1.2\t200\t3.0\t4\t0.75\n9\t4\t1.5\t-5\t0.8\t4\t0.2\n' > "$m/x_orifice.tsv"
got=$(sh tools/fsi_metrics.sh "$m" x | awk -F'\t' '$1 == 1 { print $3, $4, $5, $6, $11, $12, $13, $14 }')
[ "$got" = "1.4000 4.000 3.500 0.500 1.000 2.5000 0.6250 0.8000" ] && ok "fsi_metrics: beat 1 row" || fail "fsi_metrics beat 1: '$got'"
got=$(sh tools/fsi_metrics.sh "$m" x | awk -F'\t' '$1 == 0 { print $11, $12 }')
[ "$got" = "- -" ] && ok "fsi_metrics: no frames in beat 0 -> -" || fail "fsi_metrics beat 0: '$got'"
got=$(sh tools/fsi_metrics.sh "$m" x | awk -F'\t' '$1 == 1 { print $15 }')
[ "$got" = "-" ] && ok "fsi_metrics: an orifice table without slack -> -" || fail "fsi_metrics slack without column: '$got'"
# slack_diastole: the mean over beat 1's frames in [0.9, 1.3] s ((0.10 + 0.20 + 0.30) / 3), not 1.5 s's
cp "$m/x_beats.tsv" "$m/y_beats.tsv"; cp "$m/x_beats_detail.tsv" "$m/y_beats_detail.tsv"
printf 'frame\tstep\tt_s\tQ_ml_s\torifice_cm2\tannulus_cm2\topen_fraction\tfree_edge_cm\tslack_mean\tslack_max\n6\t1\t0.9\t100\t1.0\t4\t0.25\t3.3\t0.10\t0.2\n7\t2\t1.0\t305\t2.5\t4\t0.625\t3.3\t0.20\t0.2\n8\t3\t1.2\t200\t3.0\t4\t0.75\t3.3\t0.30\t0.4\n9\t4\t1.5\t-5\t0.8\t4\t0.2\t3.3\t9.0\t9.0\n' > "$m/y_orifice.tsv"
got=$(sh tools/fsi_metrics.sh "$m" y | awk -F'\t' '$1 == 1 { print $12, $15 }')
[ "$got" = "2.5000 0.2000" ] && ok "fsi_metrics: slack_diastole, the mid-diastole mean" || fail "fsi_metrics slack: '$got'"
got=$(sh tools/fsi_metrics.sh "$m" y | awk -F'\t' '$1 == 1 { print $16 }')
[ "$got" = "-" ] && ok "fsi_metrics: an orifice table without prolapse -> -" || fail "fsi_metrics prolapse without column: '$got'"
# prolapse_max_cm: the largest of each beat's frames (beat 0: 0.4; beat 1, 0.9-1.5 s: 0.05)
cp "$m/x_beats.tsv" "$m/z_beats.tsv"; cp "$m/x_beats_detail.tsv" "$m/z_beats_detail.tsv"
printf 'frame\tstep\tt_s\tQ_ml_s\torifice_cm2\tannulus_cm2\topen_fraction\tfree_edge_cm\tslack_mean\tslack_max\tprolapse_cm\n5\t0\t0.5\t0\t1.0\t4\t0.25\t3.3\t0.1\t0.1\t0.4\n6\t1\t0.9\t100\t1.0\t4\t0.25\t3.3\t0.10\t0.2\t-0.1\n7\t2\t1.0\t305\t2.5\t4\t0.625\t3.3\t0.20\t0.2\t0.05\n8\t3\t1.5\t200\t3.0\t4\t0.75\t3.3\t0.30\t0.4\t-0.02\n' > "$m/z_orifice.tsv"
got=$(sh tools/fsi_metrics.sh "$m" z | awk -F'\t' '{ print $1, $16 }' | tr '\n' ' ')
[ "$got" = "beat prolapse_max_cm 0 0.4000 1 0.0500 " ] && ok "fsi_metrics: prolapse_max_cm, the beat's largest" || fail "fsi_metrics prolapse: '$got'"

# convergence/coarse_fine.sh on two hand-made traces: P_ao(t) = 100 + 10 t and 1 mmHg above it,
# Q(t) = 50 t on both, rows 2.5 ms apart over [0.0025, 0.05]: the common 10 ms marks are 0.01 ..
# 0.05 (5), the 1 ms marks 0.003 .. 0.05 (48); dP_ao = 1 and dQ = 0 at every one (linear
# interpolation of linear data is exact)
awk 'BEGIN { print "# coarse"; for (i = 1; i <= 20; i++) { t = 0.0025 * i; printf "%.8f %.6f %.6f 0 0\n", t, 100 + 10 * t, 50 * t } }' > "$tmp/c_bc.dat"
awk 'BEGIN { print "# fine"; for (i = 1; i <= 20; i++) { t = 0.0025 * i; printf "%.8f %.6f %.6f 0 0\n", t, 101 + 10 * t, 50 * t } }' > "$tmp/f_bc.dat"
for e in 0.01:5 0.001:48; do
  sh convergence/coarse_fine.sh --every ${e%%:*} "$tmp/c_bc.dat" "$tmp/f_bc.dat" > "$tmp/cf.txt"
  if grep -q "^# ${e#*:} common times; max |dP_ao| 1.0000 mmHg, max |dQ| 0.000 ml/s" "$tmp/cf.txt" &&
     awk '!/^#/ { if ($4 + 0 < 0.99999 || $4 + 0 > 1.00001) bad = 1 } END { exit bad }' "$tmp/cf.txt"; then
    ok "coarse_fine --every ${e%%:*}: ${e#*:} marks, dP_ao = 1, dQ = 0"
  else fail "coarse_fine --every ${e%%:*}: $(tail -1 "$tmp/cf.txt")"; fi
done
status 2 sh convergence/coarse_fine.sh --every 0.003 "$tmp/c_bc.dat" "$tmp/f_bc.dat"
# paper/paper_numbers.sh with a hand-made data folder: case a done, two full beats after the
# first (P_ao max 61, 60.2: the last rounds to the target 60 -> "as printed", range 60.2-61),
# case b partial with one beat (no full beat k >= 1 -> "not yet run"), case c absent; a trace
# figure of a and c is "partly run", one of a alone "drawn", a slice figure of a (no slices) counts
# nothing; the relative difference is the last beat's
pd=$tmp/pn; mkdir -p "$pd/data/a" "$pd/data/b"
hdr='beat\tt_start\tt_end\tP_ao_min_mmHg\tP_ao_max_mmHg\n'
printf "$hdr"'0\t0\t0.8\t40\t70\n1\t0.8\t1.6\t41\t61\n2\t1.6\t2.4\t42\t60.2\n3\t2.4\t2.5\t42\t59\n' > "$pd/data/a/a_beats.tsv"
printf "$hdr"'0\t0\t0.8\t40\t70\n1\t0.8\t1.0\t41\t61\n' > "$pd/data/b/b_beats.tsv"
printf 'valve:      N = 192; grid 48x48x96 cells\nstatus:     done, t reached 2.5 s of 2.5 s (3 full beat(s) of 0.8 s)\n' > "$pd/data/a/PROVENANCE"
printf 'valve:      N = 384; grid 96x96x192 cells\nstatus:     partial, t reached 1.0 s of 2.4 s (1 full beat(s) of 0.8 s)\n' > "$pd/data/b/PROVENANCE"
printf 'key\tquantity\tpaper\tunit\tcmd\tnote\tours\n' > "$pd/values.tsv"
printf 'fsi@a:P_ao_max_mmHg\tqa\t60\tmmHg\tfsi\t\t\nfsi@b:P_ao_max_mmHg\tqb\t60\tmmHg\tfsi\t\t\n' >> "$pd/values.tsv"
printf 'fsi@c:P_ao_max_mmHg\tqc\t60\tmmHg\tfsi\t\t\nfsi@a:P_ao_min_mmHg\tqd\t40\tmmHg\tfsi\t\t\n' >> "$pd/values.tsv"
printf 'fig:f1\tf1\tfigure\t-\tfsi\t\tfsi-trace-x a c\nfig:f2\tf2\tfigure\t-\tfsi\t\tfsi-trace-a a\n' >> "$pd/values.tsv"
printf 'fig:f3\tf3\tfigure\t-\tfsi\t\tfsi-slices-a a\nfig:f4\tf4\tfigure\t-\tfsi\t\tfsi-trace-b a b\n' >> "$pd/values.tsv"
: > "$pd/none"
if sh paper/paper_numbers.sh "$pd/values.tsv" "$pd/none" "$pd/none" 192 "$pd/out.tsv" "$pd/out.tex" "" - "$pd/data"; then
  got=$(awk -F'\t' 'NR > 1 { printf "%s|%s|%s|%s|%s;", $1, $3, $4, $5, $7 }' "$pd/out.tsv")
  want='qa mmHg|60.2-61|+3.33e-03|192|as printed;qb mmHg|not yet run|-|384|not yet run;qc mmHg|not yet run|-|-|not yet run;qd mmHg|41-42|+5.00e-02|192|differs;'
  want=$want'f1|fsi-trace-x: a (48x48x96, N = 192, done); c (not run)|-|-|partly run;f2|fsi-trace-a: a (48x48x96, N = 192, done)|-|-|drawn;'
  want=$want'f3|fsi-slices-a: a (48x48x96, N = 192, done) without slices|-|-|not yet run;f4|fsi-trace-b: a (48x48x96, N = 192, done); b (96x96x192, N = 384, partial to 1 s)|-|-|drawn, partial runs;'
  [ "$got" = "$want" ] && ok "paper_numbers: fsi@ and fig: rows from a data folder" || fail "paper_numbers: got '$got'"
else fail "paper_numbers.sh failed on the hand-made data folder"; fi
status 2 sh paper/paper_numbers.sh "$pd/values.tsv" "$pd/none" "$pd/none" 192 "$pd/out.tsv" "$pd/out.tex" "" - "$pd/nosuch"
# tools/belly_depth.sh on a hand-made cut: side +1 sags 0.3 cm below a level chord of 1.2 cm,
# side -1 bulges 0.2 cm above its chord (the points at y = 0 belong to neither side)
printf '1.2 0.0\n0.6 -0.3\n\n0.6 -0.3\n0.01 0.0\n0 5\n\n-1.2 0.0\n-0.6 0.2\n-0.01 0.0\n' > "$tmp/cut.dat"
if sh tools/belly_depth.sh "$tmp/cut.dat" > "$tmp/cut.tsv"; then
  got=$(cut -f2-6 "$tmp/cut.tsv" | tail -n 2 | tr '\t\n' ' ')
  want="+1 1.190 0.300 0.000 0.000 -1 1.190 0.000 0.200 0.000 "
  [ "$got" = "$want" ] && ok "belly_depth: depth below and height above the chord" || fail "belly_depth: got '$got', want '$want'"
else fail "belly_depth.sh failed on a hand-made cut"; fi
printf '1.2 0.0\n0.6 -0.3\n' > "$tmp/cut1.dat"
status 2 sh tools/belly_depth.sh "$tmp/cut1.dat"
status 2 sh tools/belly_depth.sh "$tmp/nosuch.dat"
# tools/metrics_table.sh: the per-beat table of convergence/README.md is the kept data's; on a
# hand-made metrics file, a whole beat, a partial one and a leak (bold); refusals
status 0 sh tools/metrics_table.sh --check convergence/README.md
h='case\tN\tgrid\tstatus\tbeat\tpartial\tt_close_s\treverse_ml\tclosing_ml\tleakage_ml\tQ_peak_ml_s\tdP_fwd_mmHg\tforward_ml\tnet_ml\tt_peak_frame_s\torifice_peak_cm2\topen_fraction_peak\torifice_min_cm2\tslack_diastole\tprolapse_max_cm\n'
printf "$h"'a\t192\t48x48x96\tpartial (t = 1.14 s)\t0\t0\t0.7596\t11.006\t10.5\t0.506\t334.44\t-4.46\t55.4\t44.398\t0.62\t2.7243\t0.5734\t0.7202\t0.074\t0.5457\n' > "$tmp/m.tsv"
printf 'a\t192\t48x48x96\tpartial (t = 1.14 s)\t1\t1\tnan\t0.478\t0.478\t0\t0.7\t-179\t0.15\t-0.33\t1.09\t0.61\t0.13\t0.6084\t0.0651\t0.1449\n' >> "$tmp/m.tsv"
got=$(sh tools/metrics_table.sh "$tmp/m.tsv" | tail -n 2)
want='| a | 0 (from rest) | 0.760 | 11.01 = 10.50 + **0.51** | 334.4 | -4.5 | 44.4 | 2.72 / 0.57 | 0.72 | 0.074 | 0.546 |
| a | 1 (partial, to 1.140 s) | – | 0.48 = 0.48 + 0.000 | – | – | – | – | 0.61 | 0.065 | 0.145 |'
[ "$got" = "$want" ] && ok "metrics_table: a whole and a partial beat" || fail "metrics_table: got '$got'"
status 2 sh tools/metrics_table.sh "$tmp/nosuch.tsv"
status 2 sh tools/metrics_table.sh tests/cli_fsiruns.sh
status 2 sh tools/metrics_table.sh --check "$tmp/m.tsv"
[ "$fails" -eq 0 ] && echo "cli_fsiruns: all passed" || echo "cli_fsiruns: $fails failed"
[ "$fails" -eq 0 ]
