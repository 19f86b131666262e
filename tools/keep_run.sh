#!/bin/sh
# keep_run.sh CASE RUNDIR [PREFIX] : copy into the repository (convergence/data/CASE/) only what the
# FSI figures and tables need from a run of `ibvalve fsi` in RUNDIR (files PREFIX_*, PREFIX default
# CASE), small and with provenance. The run folder is only read (copy, never move); a run still
# going is kept as far as it got (marked partial). Never checkpoints, states or 3-D fields.
#
# Writes convergence/data/CASE/ (replacing what was there):
#   PREFIX_bc.dat            the trace decimated: the header, the first row, every 10th row
#                            (steps 10, 20, ...) and the last row; t to 1e-8 s, pressures to 1e-3
#                            mmHg, Q to 1e-3 ml/s
#   PREFIX_beats.tsv,        `ibvalve analyze` of the full (not decimated) trace
#   PREFIX_beats_detail.tsv
#   PREFIX_run.txt           the run record (command, version, grid, segments)
#   PREFIX_orifice.tsv       `ibvalve frames --orifice` of every frame (all frame series of the
#                            run, PREFIX_frames.h5 and the restarts' PREFIX_rSTEP_frames.h5)
#   PREFIX_metrics.tsv       per beat: the sealing and opening metrics (tools/fsi_metrics.sh)
#   slices/                  `ibvalve frames --beat B --out` of the last full beat (beat 0 if
#                            none is full): eight panels, w to 4 digits
#   PROVENANCE               where it came from: folder, date, sizes and sha256 of the
#                            source files, the time reached and whether the run is done/partial
# Environment: IBVALVE (default bin/ibvalve), CYCLE (0.8 s), KEEP_DIR (instead of
# convergence/data: the tests), NOTE (a line for PROVENANCE: what
# the record lacks, e.g. a run by an older binary without PREFIX_run.txt).
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
[ $# -ge 2 ] && [ $# -le 3 ] || { sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0" >&2; exit 2; }
case=$1 run=$2 prefix=${3:-$1}
root=$(cd "$(dirname "$0")/.." && pwd)
ib=${IBVALVE:-$root/bin/ibvalve} cycle=${CYCLE:-0.8}
case $case in ''|*/*|.*) echo "keep_run: CASE '$case': expected a plain name" >&2; exit 2 ;; esac
bc=$run/${prefix}_bc.dat
[ -s "$bc" ] || { echo "keep_run: $bc: no trace (expected the PREFIX_bc.dat of ibvalve fsi)" >&2; exit 2; }
[ -x "$ib" ] || { echo "keep_run: $ib: no ibvalve program (make bin/ibvalve)" >&2; exit 2; }
dest=${KEEP_DIR:-$root/convergence/data}/$case
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
# A snapshot of the trace (the run may be writing it): only whole lines.
cp "$bc" "$tmp/source_bc.dat" || exit 1
awk '/^#/ || NF == 5' "$tmp/source_bc.dat" > "$tmp/${prefix}_bc.dat"
rm -rf "$dest" && mkdir -p "$dest/slices" || exit 1
awk '/^#/ { print; next }
     { n++; if (n == 1 || n % 10 == 0) { printf "%.8f %.3f %.3f %.3f %.3f\n", $1, $2, $3, $4, $5; last = n } else held = $0 }
     END { if (n != last) { split(held, c, " "); printf "%.8f %.3f %.3f %.3f %.3f\n", c[1], c[2], c[3], c[4], c[5] } }' \
  "$tmp/${prefix}_bc.dat" > "$dest/${prefix}_bc.dat"
"$ib" analyze "$tmp/${prefix}_bc.dat" --cycle "$cycle" > "$tmp/analyze.txt" ||
  { echo "keep_run: ibvalve analyze failed on $bc" >&2; cat "$tmp/analyze.txt"; exit 1; }
cp "$tmp/${prefix}_beats.tsv" "$tmp/${prefix}_beats_detail.tsv" "$dest/"
[ -f "$run/${prefix}_run.txt" ] && cp "$run/${prefix}_run.txt" "$dest/"
t_reached=$(awk '!/^#/ { t = $1 } END { print t }' "$tmp/${prefix}_bc.dat")
t_end=$(sed -n 's/^dt: .*t_end \([0-9.e+-]*\) s.*/\1/p' "$run/${prefix}_run.txt" 2>/dev/null | tail -n 1)
state=partial
[ -n "$t_end" ] && awk -v r="$t_reached" -v e="$t_end" 'BEGIN { exit !(r + 1e-7 >= e) }' &&
  grep -q '^end: *[0-9]' "$run/${prefix}_run.txt" 2>/dev/null && state=done

# frames: every series of the run that holds frames (a restart that ended before its first
# frame step leaves an empty one), oldest first. Each is read from a copy: HDF5 refuses to open
# a file that a running ibvalve holds open for writing (the copy is what a reader sees after the
# frame written last, since the writer flushes after each frame).
frames=
mkdir -p "$tmp/h5"
for f in $(ls "$run/${prefix}_frames.h5" "$run/${prefix}"_r[0-9]*_frames.h5 2>/dev/null); do
  c=$tmp/h5/$(basename "$f")
  cp "$f" "$c" && "$ib" frames "$c" --list > /dev/null 2>&1 && frames="$frames $c" ||
    echo "keep_run: $f: no readable frames (skipped)" >&2
done
nfull=$(awk -v r="$t_reached" -v c="$cycle" 'BEGIN { printf "%d", (r + 1e-7) / c }')
beat=$((nfull > 0 ? nfull - 1 : 0))
if [ -n "$frames" ]; then
  : > "$tmp/orifice.tsv"
  for f in $frames; do
    "$ib" frames "$f" --orifice > "$tmp/o.tsv" || { echo "keep_run: ibvalve frames --orifice failed on $f" >&2; exit 1; }
    tail -n +2 "$tmp/o.tsv" | awk -v s="$(basename "$f")" '{ print $0 "\t" s }' >> "$tmp/orifice.tsv"
  done
  { printf 'frame\tstep\tt_s\tQ_ml_s\torifice_cm2\tannulus_cm2\topen_fraction\tfree_edge_cm\tslack_mean\tslack_max\tprolapse_cm\tseries\n'
    sort -t "$(printf '\t')" -k2,2n -s "$tmp/orifice.tsv" | awk -F'\t' '!seen[$2]++'; } > "$dest/${prefix}_orifice.tsv"
  # slices: the beat's frames of all the series read as one (a beat that a restart splits is
  # whole only so; ibvalve frames --help)
  bestn=$("$ib" frames $frames --list | awk -v a="$beat" -v c="$cycle" '!/^#/ && $3 >= a * c - 1e-9 && $3 < (a + 1) * c - 1e-9' | wc -l)
  if [ "$bestn" -gt 0 ]; then
    "$ib" frames $frames --beat "$beat" --cycle "$cycle" --out "$tmp/slices" > "$tmp/frames.txt" 2>&1 ||
      { echo "keep_run: ibvalve frames failed on$frames"; cat "$tmp/frames.txt"; exit 1; } >&2
    for p in "$tmp"/slices/*.dat; do
      awk 'NF == 3 { printf "%.4f %.4f %.4g\n", $1, $2, $3; next } NF == 2 { printf "%.5f %.5f\n", $1, $2; next } { print }' \
        "$p" > "$dest/slices/$(basename "$p")"
    done
    cp "$tmp/slices/frames.tsv" "$tmp/slices/slices.gp" "$dest/slices/"
    names=$(for f in $frames; do basename "$f"; done | tr '\n' ' ')
    printf 'slices: beat %d of %s(%d frames in the beat)\n' "$beat" "$names" "$bestn" > "$tmp/slices_note"
  fi
fi
[ -f "$tmp/slices_note" ] || { rmdir "$dest/slices" 2>/dev/null; echo "slices: none (no readable frames file)" > "$tmp/slices_note"; }
sh "$root/tools/fsi_metrics.sh" "$dest" "$prefix" > "$dest/${prefix}_metrics.tsv" || exit 1

# the valve's N: the frames' leaflet mesh, else a design file in the run folder
N=-
command -v h5dump >/dev/null 2>&1 ||
  echo "keep_run: no h5dump (Debian hdf5-tools: sh tools/deps.sh h5dump): PROVENANCE's valve line will say N = ?" >&2
for f in $frames "$run"/valve*.h5; do
  [ -f "$f" ] || continue
  N=$(h5dump -a /mesh/leaflet/N "$f" 2>/dev/null | sed -n 's/^ *(0): //p')
  [ -n "$N" ] || N=$(h5dump -a /loaded/N "$f" 2>/dev/null | sed -n 's/^ *(0): //p')
  [ -n "$N" ] && break
done
grid=$(sed -n 's/^grid: *\([0-9x]*\) cells.*/\1/p' "$run/${prefix}_run.txt" 2>/dev/null | head -n 1)
[ -n "$grid" ] || grid=$(sed -n '1s/.*(grid \([0-9x]*\),.*/\1/p' "$tmp/${prefix}_bc.dat")
{
  echo "case:       $case"
  src_dir=$(cd "$run" && pwd); case "$src_dir" in "$HOME"/*) src_dir="~${src_dir#"$HOME"}" ;; esac  # no machine paths in the repository
  echo "source:     $src_dir (prefix $prefix), kept $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "by:         tools/keep_run.sh at $(git -C "$root" describe --always --dirty 2>/dev/null); the run: $(sed -n "s/^version: *//p" "$run/${prefix}_run.txt" 2>/dev/null | sort -u | tr "\n" " ")"
  echo "valve:      N = ${N:-?}; grid ${grid:-?} cells"
  echo "status:     $state, t reached $t_reached s of ${t_end:-?} s ($nfull full beat(s) of $cycle s)"
  cat "$tmp/slices_note"
  [ -z "${NOTE:-}" ] || echo "note:       $NOTE"
  [ -f "$run/${prefix}_run.txt" ] || { echo "command (first line of the run's progress, no PREFIX_run.txt):"; head -n 1 "$run/${prefix}.log" 2>/dev/null | sed 's/^/  /'; }
  echo "trace:      $(grep -vc '^#' "$tmp/${prefix}_bc.dat") rows, decimated to $(grep -vc '^#' "$dest/${prefix}_bc.dat") (first, every 10th, last)"
  echo "sources (bytes, sha256 of the copies read, taken at the time of keeping):"
  cp "$tmp/source_bc.dat" "$tmp/h5/${prefix}_bc.dat"
  for f in "$tmp/h5/${prefix}_bc.dat" "$run/${prefix}_run.txt" $frames; do
    [ -f "$f" ] && printf '  %s %s %s\n' "$(basename "$f")" "$(wc -c < "$f" | tr -d ' ')" "$(sha256sum < "$f" | cut -c1-64)"
  done
  echo "not kept:   checkpoints, PREFIX_state.h5, 3-D fields, the design file (re-made by convergence/run_case.sh)"
} > "$dest/PROVENANCE"
echo "keep_run: $case ($state, t = $t_reached s) -> $dest ($(du -sk "$dest" | cut -f1) KB)"
