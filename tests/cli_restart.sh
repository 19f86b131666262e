#!/bin/sh
# cli_restart.sh IBVALVE : checkpoint and restart of `ibvalve fsi`, across processes.
# On a 16x16x32 box with an N = 48 valve (100 steps of 2e-5 s, seconds):
#   - 2n steps against n + --restart + n: _bc.dat byte for byte, and the final
#     checkpoint's fields, positions and state (h5diff, exact) and the snapshot;
#     both runs plan with one FFTW wisdom file (--fftw-wisdom), as FFTW_MEASURE
#     may otherwise pick other plans in another process and change the last bits;
#   - the frames files of the two segments, read as one series (ibvalve frames A B), are
#     the uninterrupted run's frames; files out of order or of another grid are refused;
#   - a run folder moved elsewhere restarts from the trace beside its checkpoint;
#   - SIGTERM: the run finishes its step, writes the checkpoint, exits 75; the
#     restart continues to the same bits;
#   - SIGKILL, after 47 rows, of a run that checkpoints every 20 steps: the
#     checkpoint left is readable, the restart drops the trace rows after its step
#     and again ends on the same bits;
#   - refusals (status 2, nothing written): another grid, dt, kernel or structure,
#     a t_end before the checkpoint, a foreign, corrupt or truncated file;
#   - --interp fused (the default) and exact agree to round-off; the record says which
#     (exact with the 3-point IB_3, whose rows are too short for the fused sums);
#   - --threads 0, --t-end -1, --checkpoint-interval 0 are refused; a linear-law
#     valve (rates 0) runs; PREFIX_run.txt records both segments.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
ib=$1
tmp=${IBV_TMP:-build/tmp}/cli_restart
rm -rf "$tmp"; mkdir -p "$tmp"
IBV_FFTW_WISDOM=${IBV_FFTW_WISDOM-$(cd "$tmp" && pwd)/fftw.wisdom}; export IBV_FFTW_WISDOM # by hand: not ~/.cache
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
expect() { # expect STATUS MESSAGE-FRAGMENT ARGS...
  want=$1; frag=$2; shift 2
  out=$("$ib" "$@" 2>&1); got=$?
  if [ "$got" -ne "$want" ] || ! printf '%s' "$out" | grep -q -- "$frag"; then
    fail "ibvalve $* -> status $got (want $want), output: $out"
  else echo "ok:   ibvalve $* -> $got"; fi
}
same_run() { # same_run A B WHAT: bc rows and final checkpoint of prefixes A and B agree bit for bit
  if cmp -s "$1_bc.dat" "$2_bc.dat" && h5diff "$1_checkpoint.h5" "$2_checkpoint.h5" /fluid /fluid >/dev/null &&
     h5diff "$1_checkpoint.h5" "$2_checkpoint.h5" /ib /ib >/dev/null &&
     h5diff "$1_checkpoint.h5" "$2_checkpoint.h5" /state /state >/dev/null &&
     h5diff "$1_state.h5" "$2_state.h5" >/dev/null; then
    echo "ok:   $3: _bc.dat, fields, positions and state bitwise equal"
  else fail "$3: differs from the uninterrupted run ($(cmp "$1_bc.dat" "$2_bc.dat" 2>&1))"; fi
}
rows() { r=$(grep -vc '^#' "$1" 2>/dev/null); echo "${r:-0}"; }
restart() { # restart CHECKPOINT T_END: must succeed
  "$ib" fsi --restart "$1" --t-end "$2" -q && echo "ok:   ibvalve fsi --restart $1 --t-end $2 -> 0" || fail "restart of $1"
}
wait_rows() { # wait_rows FILE N: until FILE holds N data rows (at most about 60 s; says so if not)
  k=0; while [ "$(rows "$1")" -lt "$2" ] && [ $k -lt 600 ]; do sleep 0.1; k=$((k+1)); done
  [ "$(rows "$1")" -ge "$2" ] || fail "$1: $(rows "$1") rows after waiting 60 s for $2 (a loaded machine?)"
}
"$ib" design --N 48 --no-png -q --out "$tmp/v48.h5" >/dev/null 2>&1 || fail "design --N 48"
"$ib" design --N 48 --law linear --no-png -q --out "$tmp/lin.h5" >/dev/null 2>&1 || fail "design --law linear"
run="fsi --structure $tmp/v48.h5 --nx 16 --dt 2e-5 --fftw-wisdom $tmp/wisdom -q"
# the uninterrupted reference, 100 steps
$ib $run --t-end 2e-3 --out "$tmp/A" || fail "reference run"
# n + restart + n
$ib $run --t-end 1e-3 --out "$tmp/B" && [ "$(rows "$tmp/B_bc.dat")" -eq 50 ] || fail "first half"
restart "$tmp/B_checkpoint.h5" 2e-3
same_run "$tmp/A" "$tmp/B" "50 steps + restart + 50"
grep -q "== segment 2 ==" "$tmp/B_run.txt" && grep -q "from:      $tmp/B_checkpoint.h5, step 50" "$tmp/B_run.txt" &&
  grep -q "^version:   ibvalve " "$tmp/B_run.txt" && grep -q "hash [0-9a-f]\{16\}, 5389 markers" "$tmp/B_run.txt" &&
  grep -q "steps per second" "$tmp/B_run.txt" && echo "ok:   B_run.txt records both segments" ||
  fail "B_run.txt: $(cat "$tmp/B_run.txt")"
# frames across a restart: the segments' two frames files read as one series are the
# uninterrupted run's frames (list, orifice areas, slice data), the restart's first frame
# standing for the last of the first file; the files in the wrong order are refused
fr="--frame-interval 2e-4"
$ib $run $fr --t-end 2e-3 --out "$tmp/FA" && $ib $run $fr --t-end 1e-3 --out "$tmp/FB" &&
  "$ib" fsi --restart "$tmp/FB_checkpoint.h5" --t-end 2e-3 -q $fr || fail "frames runs"
fb="$tmp/FB_frames.h5 $tmp/FB_r000050_frames.h5"
"$ib" frames "$tmp/FA_frames.h5" --list > "$tmp/fa.txt" && "$ib" frames $fb --list > "$tmp/fb.txt" &&
  [ "$(grep -vc '^#' "$tmp/fb.txt")" -eq 11 ] && cmp -s "$tmp/fa.txt" "$tmp/fb.txt" &&
  "$ib" frames "$tmp/FA_frames.h5" --orifice > "$tmp/oa.txt" && "$ib" frames $fb --orifice > "$tmp/ob.txt" &&
  cmp -s "$tmp/oa.txt" "$tmp/ob.txt" &&
  "$ib" frames "$tmp/FA_frames.h5" --frames 0,4,5,6,10 --out "$tmp/sa" > /dev/null &&
  "$ib" frames $fb --frames 0,4,5,6,10 --out "$tmp/sb" > /dev/null && diff -r "$tmp/sa" "$tmp/sb" > /dev/null &&
  echo "ok:   frames of two segments read as one series = the uninterrupted run's" ||
  fail "frames across a restart: $(diff "$tmp/fa.txt" "$tmp/fb.txt")"
expect 2 "give the files in the order of the run" frames "$tmp/FB_r000050_frames.h5" "$tmp/FB_frames.h5" --list
$ib fsi --structure "$tmp/v48.h5" --nx 12 --dt 2e-5 -q $fr --t-end 4e-4 --out "$tmp/FC" || fail "12^2 x 24 frames run"
expect 2 "not segments of one run" frames "$tmp/FB_frames.h5" "$tmp/FC_frames.h5" --list
# a moved run folder: the trace beside the checkpoint is continued (the old prefix is gone)
$ib $run --t-end 1e-3 --out "$tmp/M" || fail "run to move"
mkdir -p "$tmp/moved" && mv "$tmp"/M_* "$tmp/moved/"
"$ib" fsi --restart "$tmp/moved/M_checkpoint.h5" --out "$tmp/moved/M" --t-end 2e-3 -q &&
  echo "ok:   restart of a moved run folder -> 0" || fail "restart of a moved run folder"
same_run "$tmp/A" "$tmp/moved/M" "moved folder + restart"
# SIGTERM: finish the step, checkpoint, exit 75
$ib $run --t-end 1 --output-interval 2e-4 --out "$tmp/T" & pid=$!
wait_rows "$tmp/T_bc.dat" 10
kill -TERM $pid; wait $pid 2>/dev/null; st=$?
n=$(h5dump -a /state/step "$tmp/T_checkpoint.h5" 2>/dev/null | sed -n 's/^ *(0): //p')
if [ "$st" -ne 75 ] || [ -z "$n" ] || [ "$n" -ne "$(rows "$tmp/T_bc.dat")" ]; then
  fail "SIGTERM: status $st (want 75), checkpoint step '$n', $(rows "$tmp/T_bc.dat") rows"
else echo "ok:   SIGTERM at step $n -> 75, checkpoint at the trace's last row"; fi
grep -q "stopped by SIGTERM, checkpoint written at step $n" "$tmp/T_run.txt" || fail "T_run.txt: $(tail -2 "$tmp/T_run.txt")"
restart "$tmp/T_checkpoint.h5" 2e-3
same_run "$tmp/A" "$tmp/T" "SIGTERM + restart"
# SIGKILL while checkpointing every 20 steps: the trace runs ahead of the checkpoint
$ib $run --t-end 1 --checkpoint-interval 4e-4 --output-interval 1e-4 --out "$tmp/K" & pid=$!
wait_rows "$tmp/K_bc.dat" 47
kill -KILL $pid; wait $pid 2>/dev/null
n=$(h5dump -a /state/step "$tmp/K_checkpoint.h5" 2>/dev/null | sed -n 's/^ *(0): //p')
if [ -z "$n" ] || [ "$n" -lt 20 ] || [ $((n % 20)) -ne 0 ]; then fail "SIGKILL: checkpoint step '$n'"
else echo "ok:   SIGKILL: checkpoint at step $n readable, trace has $(rows "$tmp/K_bc.dat") rows"; fi
restart "$tmp/K_checkpoint.h5" 2e-3
same_run "$tmp/A" "$tmp/K" "SIGKILL + restart from the last checkpoint"
# refusals: exit 2, nothing written (the trace and the checkpoint unchanged, no new files)
sum0=$(cat "$tmp/B_bc.dat" "$tmp/B_checkpoint.h5" | cksum); ls "$tmp" > "$tmp/files0"
ck="$tmp/B_checkpoint.h5"
expect 2 "grid is 16x16x32, the command asks for 12x12x24" fsi --restart "$ck" --nx 12 --t-end 3e-3 -q
expect 2 "dt is 2.0000000000000002e-05 s, the command asks for 1.0000000000000001e-05" fsi --restart "$ck" --dt 1e-5 -q
expect 2 "kernel is IB_5, the command asks for IB_4" fsi --restart "$ck" --kernel IB_4 -q
expect 2 "hash" fsi --restart "$ck" --structure "$tmp/lin.h5" -q
expect 2 "has a structure, the command gives none" fsi --restart "$ck" --structure "" -q
expect 2 "ends before the checkpoint" fsi --restart "$ck" --t-end 1e-3 -q
expect 2 "not an ibvalve checkpoint" fsi --restart "$tmp/v48.h5" -q
printf 'step 3\n' > "$tmp/text.h5"
expect 2 "not a readable HDF5 file (corrupt or truncated?)" fsi --restart "$tmp/text.h5" -q
head -c 20000 "$ck" > "$tmp/cut.h5"
expect 2 "corrupt or truncated" fsi --restart "$tmp/cut.h5" -q
expect 2 "cannot open" fsi --restart "$tmp/none.h5" -q
expect 2 "takes the scene from the checkpoint" fsi "$tmp/text.h5" --restart "$ck"
rm -f "$tmp/text.h5" "$tmp/cut.h5"
ls "$tmp" | grep -v '^files' > "$tmp/files1"; grep -v '^files' "$tmp/files0" > "$tmp/files0b"
[ "$(cat "$tmp/B_bc.dat" "$tmp/B_checkpoint.h5" | cksum)" = "$sum0" ] && cmp -s "$tmp/files0b" "$tmp/files1" &&
  echo "ok:   refused restarts wrote nothing" || fail "a refused restart changed files: $(diff "$tmp/files0b" "$tmp/files1")"
# option values that used to pass as "not given"
expect 2 "threads = 0, expected threads >= 1" fsi --nx 8 --threads 0 --out "$tmp/o1"
expect 2 "t_end = -1, expected t_end >= 0" fsi --nx 8 --t-end -1 --out "$tmp/o2"
expect 2 "checkpoint_interval = 0" fsi --nx 8 --checkpoint-interval 0 --out "$tmp/o3"
expect 2 "expected an integer" fsi --nx 8.5 --out "$tmp/o4"
expect 2 "expected fused or exact" fsi --nx 8 --interp fast --out "$tmp/o5"
ls "$tmp"/o[1-5]_* >/dev/null 2>&1 && fail "bad options wrote files"
# --interp exact: the reference's 100 steps with the exact sums (A: the default, fused on FMA CPUs) agree
# with it to round-off (positions to 1e-12 cm, h = 0.28: h5diff -d; the trace as printed, to its
# last digit) and the run record says which sums were used
$ib $run --interp exact --t-end 2e-3 --out "$tmp/F" || fail "exact run"
if grep -q "^interp:    fused (FMA)" "$tmp/A_run.txt"; then
  h5diff -d 1e-12 "$tmp/A_checkpoint.h5" "$tmp/F_checkpoint.h5" /ib /ib >/dev/null &&
    awk 'NR == FNR { if ($1 !~ /^#/) a[FNR] = $0; next }
         $1 !~ /^#/ { split(a[FNR], x); for (c = 1; c <= NF; c++) { d = x[c] - $c; if (d < 0) d = -d; if (d > 0.0015) bad = 1 } }
         END { exit bad }' "$tmp/A_bc.dat" "$tmp/F_bc.dat" &&
    echo "ok:   --interp fused and exact: positions and trace equal to round-off" || fail "fused differs beyond round-off"
else
  grep -q "^interp:    exact (no FMA on this CPU)" "$tmp/A_run.txt" && echo "ok:   no FMA here: exact sums" ||
    fail "A_run.txt: no interp line: $(cat "$tmp/A_run.txt")"
fi
grep -q "^interp:    exact$" "$tmp/F_run.txt" || fail "F_run.txt: no 'interp: exact' line"
# a 3-point kernel cannot take the fused sums (4 points a row): the record says it ran the exact ones
if grep -q "^interp:    fused (FMA)" "$tmp/A_run.txt"; then
  $ib $run --kernel IB_3 --t-end 1e-4 --out "$tmp/K3" >/dev/null 2>&1 || fail "IB_3 run"
  grep -q "^interp:    exact (the kernel is narrower" "$tmp/K3_run.txt" && echo "ok:   IB_3: the record says exact sums" ||
    fail "K3_run.txt: $(grep '^interp' "$tmp/K3_run.txt")"
fi
# the linear-law valve's design file runs
expect 0 "done in" fsi --structure "$tmp/lin.h5" --nx 16 --dt 2e-5 --t-end 1e-4 --out "$tmp/lin"
# progress and the beat summary (an empty 4x4x8 channel past t = 0.8 s)
out=$("$ib" fsi --nx 4 --dt 4e-3 --t-end 0.808 --out "$tmp/beat" 2>&1)
printf '%s' "$out" | grep -q "step     202/202  t 0.80800 s .* steps/s  0 s left" &&
  [ "$(printf '%s\n' "$out" | grep -c '  step ')" -eq 101 ] &&
  printf '%s' "$out" | grep -q "beat 0  t_start 0.0040  t_end 0.8000 .* net .* regurgitant_fraction" &&
  echo "ok:   one progress line per percent and a beat summary" || fail "progress: $out"
[ "$fails" -eq 0 ] || { echo "cli_restart: $fails failures"; exit 1; }
echo "cli_restart: all passed"
