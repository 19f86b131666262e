#!/bin/sh
# run_case.sh [options] CASE : run one case of the paper's fluid-structure results,
# resumable. Opt-in, hours a case: never part of make test / verify / paper.
#
#   sh convergence/run_case.sh normal                 design the valve, start (or resume) the run
#   sh convergence/run_case.sh --dry-run normal       print what it would do, run nothing
#   sh convergence/run_case.sh --list                 the case table
#   sh convergence/run_case.sh --status               every case: how far its run folder and its
#                                                     kept copy (convergence/data) have got
#   make fsi-case CASE=normal                         the same through make, then keeps the data
#
# Options:
#   --runs DIR     parent of the run folders (default $IBV_RUNS, else $HOME/runs); the case runs
#                  in DIR/CASE, outside the work tree or under a folder git ignores (checkpoints
#                  and 3-D fields are large and never tracked)
#   --t-end T      stop at T s instead of the case's end (a test, or a run in pieces: a later
#                  call with a larger T, or without --t-end, resumes from the checkpoint)
#   --threads N    OpenMP/FFTW threads (default 2). A restart is bitwise identical to an
#                  uninterrupted run only with the same thread count: keep N for a case.
#   --bin PATH     the ibvalve program (default bin/ibvalve of this repository, built if missing)
#   --dry-run      print the commands and the state of the run folder, run nothing
#
# In DIR/CASE: valve.h5 (ibvalve design), CASE_bc.dat, CASE_run.txt, CASE_checkpoint.h5,
# CASE_frames.h5 (+ CASE_rSTEP_frames.h5 for each resumed segment), CASE.log (progress),
# wisdom.txt (FFTW plans, so that a restart plans as the first segment did).
# Resuming: if CASE_checkpoint.h5 exists the run continues with `ibvalve fsi --restart` (the
# same bits as an uninterrupted run); if the trace already reaches the end the script says so
# and exits 0; otherwise it designs the valve (if valve.h5 is missing) and starts from rest.
# SIGTERM/SIGINT to ibvalve stops it after the step with a checkpoint (exit 75): run the
# script again to go on.
#
# Exit status: what ibvalve fsi returned (0 done, 75 stopped, resumable), 2 bad arguments.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)

# The case table. Columns: case nx N dt t_end load law geometry frame_s field_s ckpt_s hours interp
# [kernel] (the IB kernel, ibvalve fsi --kernel; IB_5, the paper's, where the row has none)
#   hours: the expected wall time on the 2 cores of this machine with --threads 2 and no other
#   load, from make bench (README, "The FSI step"): coarse (48x48x96, N = 192) 51-61 ms a step
#   on two threads and 69-96 ms on one, quiet (100,000 steps for three beats); fine (96x96x192,
#   N = 384) 0.30 s a step on two threads and 0.37 s on one (BENCH=full), 160,000 steps for
#   0.8 s (13 h; the run of 2026-12-18 made 2.1-2.6 steps a second on two threads alone, 17-21 h).
#   Two cases side by side on one thread each ran 7-18 (coarse) and 1.8-2.4 (fine) steps a
#   second (their _run.txt records); with other work on the machine expect up to 3x more.
#   hypertensive runs at half the coarse dt: at 2.4e-5 it blew up at step 601 (t = 0.0144 s,
#   just after the start-up clamp, while the closing jet ran to -740 ml/s against 240 mmHg:
#   CFL 583, largest spring strain 0.83); at 1.2e-5 the same start closes and seals
#   (convergence/README.md, "The hypertensive time step").
#   double_rate runs at half the coarse dt too: at 2.4e-5 it blew up at step 665 (t = 0.016 s,
#   the closing jet from rest: CFL 9.9e5, largest spring strain 0.70; the doubled exponential
#   rates make the leaflets far stiffer above the design strain).
#   linear_hypotensive, half_rate_hypotensive: the two laws the paper reports leaking at the
#   low load (its figures of the constitutive laws at three loads); the normal-load runs of
#   both seal here where the paper's half_rate leaks. linear_hypertensive: the paper's linear
#   valve prolapses at the high load; it runs at the hypertensive case's dt (1.2e-5).
#   half_rate_hypertensive, double_rate_hypotensive, double_rate_hypertensive: the paper's
#   half-rate valve seals at the high load (and leaks at the low one, where ours seals), its
#   double-rate valve works at every load; all at 1.2e-5 (the hypertensive dt, and double_rate's own).
#   normal_ib3, half_rate_ib3, minus2mm_free_edge_ib3: a diagnostic, not the paper's method: the
#   3-point kernel (reach 1.5 h = 0.14 cm, near the paper's fine-grid IB_5 reach of 2.5 h_fine =
#   0.12 cm; the coarse IB_5 reaches 0.23 cm), to test whether the coarse kernel's reach is what
#   seals the two valves that leak in the paper (half_rate, minus2mm_free_edge) and seal here; the
#   standard valve with the same kernel is the control. IB_3 always takes the exact sums. At the
#   coarse dt 2.4e-5 both blew up in the closing jet from rest (normal_ib3 at step 663, t = 0.0159 s,
#   CFL 1.16, largest spring strain 0.83; half_rate_ib3 at step 735, t = 0.0176 s, CFL 13.9, strain
#   1.15): the narrower kernel smooths the spring forces less; they run at 1.2e-5.
#   Variants run two beats (the second beat's peak flow and closure are what their figures
#   show); the standard valve three beats at each load; the fine grid 0.8 s (first systole
#   and closure), extended with --t-end as sessions allow (the paper runs four beats).
#   interp: the interpolation sums (ibvalve fsi --interp), as each run was made: the first runs
#   before the fused sums existed are exact; fine changed to fused at t = 0.152 s (its record
#   shows both segments). normal_fused is the standard valve again with the fused sums, two beats:
#   a round-off change, to measure how much of a beat's closing jet the last bits decide (the
#   strain variants differ from the standard valve in beat 1's closing volume by a fifth).
cases='
normal        48  192 2.4e-5 2.4 normal       standard    standard          0.01 0.1  0.02  2.0  exact
hypotensive   48  192 2.4e-5 2.4 hypotensive  standard    standard          0.01 0.1  0.02  2.0  exact
hypertensive  48  192 1.2e-5 2.4 hypertensive standard    standard          0.01 0.1  0.01  4.0  exact
low_strain    48  192 2.4e-5 1.6 normal       low_strain  standard          0.01 0.1  0.02  1.3  exact
high_strain   48  192 2.4e-5 1.6 normal       high_strain standard          0.01 0.1  0.02  1.3  fused
normal_fused  48  192 2.4e-5 1.6 normal       standard    standard          0.01 0.1  0.02  1.3  fused
linear        48  192 2.4e-5 1.6 normal       linear      standard          0.01 0.1  0.02  1.3  fused
half_rate     48  192 2.4e-5 1.6 normal       half_rate   standard          0.01 0.1  0.02  1.3  fused
double_rate   48  192 1.2e-5 1.6 normal       double_rate standard          0.01 0.1  0.02  2.6  fused
minus2mm_free_edge 48 192 2.4e-5 1.6 normal   standard    minus2mm_free_edge 0.01 0.1 0.02  1.3  fused
plus2mm_free_edge  48 192 2.4e-5 1.6 normal   standard    plus2mm_free_edge  0.01 0.1 0.02  1.3  fused
minus2mm_height    48 192 2.4e-5 1.6 normal   standard    minus2mm_height    0.01 0.1 0.02  1.3  fused
plus2mm_height     48 192 2.4e-5 1.6 normal   standard    plus2mm_height     0.01 0.1 0.02  1.3  fused
linear_hypotensive    48 192 2.4e-5 1.6 hypotensive linear    standard   0.01 0.1 0.02  1.3  fused
half_rate_hypotensive 48 192 2.4e-5 1.6 hypotensive half_rate standard   0.01 0.1 0.02  1.3  fused
linear_hypertensive   48 192 1.2e-5 1.6 hypertensive linear   standard   0.01 0.1 0.01  2.6  fused
half_rate_hypertensive 48 192 1.2e-5 1.6 hypertensive half_rate standard 0.01 0.1 0.01 2.6  fused
double_rate_hypotensive 48 192 1.2e-5 1.6 hypotensive double_rate standard 0.01 0.1 0.01 2.6 fused
double_rate_hypertensive 48 192 1.2e-5 1.6 hypertensive double_rate standard 0.01 0.1 0.01 2.6 fused
normal_ib3    48  192 1.2e-5 1.6 normal       standard    standard          0.01 0.1  0.01  2.6  exact IB_3
half_rate_ib3 48  192 1.2e-5 1.6 normal       half_rate   standard          0.01 0.1  0.01  2.6  exact IB_3
minus2mm_free_edge_ib3 48 192 1.2e-5 1.6 normal standard minus2mm_free_edge 0.01 0.1 0.01 2.6 exact IB_3
fine          96  384 5e-6   0.8 normal       standard    standard          0.01 0.1  0.005 13  fused
small48       24  48  2.4e-5 1.6 normal       standard    standard          0.01 0.1  0.05  0.4  exact
'
# small48: the small valve of the teaching scenes (N = 48 on 24x24x48), not the paper's
# resolution; it runs in minutes and exercises the whole chain (frames, checkpoints, keep).

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; } # the comment above
runs=${IBV_RUNS:-$HOME/runs} t_end_opt= threads=2 bin= dry=0 status=0 case=
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) usage; exit 0 ;;
    --list) printf 'case nx N dt t_end load law geometry frame_s field_s checkpoint_s hours_2cores interp [kernel]\n'
            printf '%s\n' "$cases" | awk 'NF' ; exit 0 ;;
    --status) status=1 ;;
    --dry-run) dry=1 ;;
    --runs|--t-end|--threads|--bin)
      [ $# -ge 2 ] || { echo "run_case: $1 needs a value (see --help)" >&2; exit 2; }
      case $1 in --runs) runs=$2 ;; --t-end) t_end_opt=$2 ;; --threads) threads=$2 ;; --bin) bin=$2 ;; esac
      shift ;;
    -*) echo "run_case: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [ -z "$case" ] || { echo "run_case: more than one case ('$case', '$1')" >&2; exit 2; }; case=$1 ;;
  esac
  shift
done
# the last time of a trace: of its last whole row (a running ibvalve writes it in blocks, so
# the last line can be cut short; a row has 5 columns)
last_t() { awk '!/^#/ && NF >= 5 { t = $1 } END { if (t != "") print t }' "$1" 2>/dev/null; }
if [ "$status" = 1 ]; then # one line a case: the run folder (progress, speed) and the kept copy
  printf '%-24s %-7s %-44s %s\n' case t_end "run folder ($runs)" "kept (convergence/data)"
  printf '%s\n' "$cases" | awk 'NF' | while read -r c nx N dt te rest; do
    d=$runs/$c r=$(last_t "$runs/$c/${c}_bc.dat") k=$(last_t "$root/convergence/data/$c/${c}_bc.dat")
    if [ -z "$r" ]; then run="-"
    else
      run=$(awk -v r="$r" -v e="$te" 'BEGIN { printf "t = %.4f s (%.0f%%)", r, 100 * r / e }')
      if pgrep -f "fsi.* --out $c( |\$)" >/dev/null 2>&1; then
        speed=$(tail -n 1 "$d/$c.log" 2>/dev/null | sed -n 's/.*CFL [^ ]* *\([0-9.]* steps\/s\).*/\1/p')
        run="$run running${speed:+, $speed}"
      elif [ -f "$d/${c}_checkpoint.h5" ] && awk -v r="$r" -v e="$te" -v dt="$dt" 'BEGIN { exit !(r + 0.5 * dt < e) }'; then
        run="$run stopped, resumable"
      fi
    fi
    printf '%-24s %-7s %-44s %s\n' "$c" "$te" "$run" "${k:+t = $k s}"
  done
  exit 0
fi
[ -n "$case" ] || { echo "run_case: no case given (see --list)" >&2; exit 2; }
row=$(printf '%s\n' "$cases" | awk -v c="$case" '$1 == c')
[ -n "$row" ] || { echo "run_case: unknown case '$case'; the cases: $(printf '%s\n' "$cases" | awk 'NF {printf "%s ", $1}')" >&2; exit 2; }
set -- $row
nx=$2 N=$3 dt=$4 t_end=$5 load=$6 law=$7 geometry=$8 frame=$9 field=${10} ckpt=${11} hours=${12} interp=${13} kernel=${14:-IB_5}
if [ -n "$t_end_opt" ]; then
  awk -v t="$t_end_opt" 'BEGIN { exit !(t + 0 > 0 && t ~ /^[0-9.eE+-]+$/) }' ||
    { echo "run_case: --t-end '$t_end_opt': expected a time > 0 (s)" >&2; exit 2; }
  t_end=$t_end_opt
fi
case $threads in ''|*[!0-9]*|0) echo "run_case: --threads '$threads': expected a whole number >= 1" >&2; exit 2 ;; esac
case $runs in /*) ;; *) runs=$(pwd)/$runs ;; esac
# inside the work tree only where git ignores it (build/tmp of the tests): never tracked data
case "$runs/" in "$root"/*)
  git -C "$root" check-ignore -q "$runs/x" 2>/dev/null ||
    { echo "run_case: --runs $runs is inside the work tree; runs go outside it (or under an ignored folder)" >&2; exit 2; } ;;
esac
if [ -z "$bin" ]; then
  bin=$root/bin/ibvalve
  [ "$dry" = 1 ] || [ -x "$bin" ] || make -C "$root" -s bin/ibvalve || exit 1
fi
case $bin in /*) ;; *) bin=$(pwd)/$bin ;; esac
dir=$runs/$case
run() { # run LOG COMMAND...: in the run folder, appending stdout and stderr to LOG (- : none)
  log=$1; shift
  if [ "$dry" = 1 ]; then
    if [ "$log" = - ]; then echo "  (dry run) cd $dir && $*"; else echo "  (dry run) cd $dir && $* >> $(basename "$log")"; fi
  elif [ "$log" = - ]; then (cd "$dir" && "$@")
  else (cd "$dir" && "$@" >> "$log" 2>&1); fi
}

echo "run_case: $case: ${nx}x${nx}x$((2 * nx)) cells, N = $N, dt $dt s, t_end $t_end s, load $load, law $law," \
     "geometry $geometry, kernel $kernel, $interp sums, $threads threads; expected ~$hours h on 2 cores unloaded (case's full length)"
echo "run_case: folder $dir"
[ "$dry" = 1 ] || mkdir -p "$dir" || exit 1
reached=$(last_t "$dir/${case}_bc.dat")
if [ -n "$reached" ] && awk -v r="$reached" -v e="$t_end" -v dt="$dt" 'BEGIN { exit !(r + 0.5 * dt >= e) }'; then
  echo "run_case: $case already reaches t = $reached s (>= $t_end): nothing to run; keep it with tools/keep_run.sh $case $dir"
  exit 0
fi
common="--t-end $t_end --threads $threads --interp $interp --out $case --frame-interval $frame --field-interval $field --checkpoint-interval $ckpt"
if [ -f "$dir/${case}_checkpoint.h5" ]; then
  echo "run_case: resuming from ${case}_checkpoint.h5 (trace reaches t = ${reached:-?} s)"
  run "$dir/$case.log" "$bin" fsi --restart "${case}_checkpoint.h5" $common
  rc=$?
else
  if [ -f "$dir/${case}_bc.dat" ]; then
    echo "run_case: a trace without a checkpoint (t = ${reached:-?} s): it cannot be resumed, starting again from rest"
  fi
  if [ ! -f "$dir/valve.h5" ]; then
    run - "$bin" design --N "$N" --law "$law" --geometry "$geometry" --no-png -q --out valve.h5 || exit 1
  fi
  run "$dir/$case.log" "$bin" fsi --structure valve.h5 --nx "$nx" --dt "$dt" --load "$load" --kernel "$kernel" \
    --fftw-wisdom wisdom.txt $common
  rc=$?
fi
[ "$dry" = 1 ] && { echo "  (dry run) progress in $dir/$case.log"; exit 0; }
tail -n 3 "$dir/$case.log"
case $rc in
  0) echo "run_case: $case done to t = $t_end s; keep it: tools/keep_run.sh $case $dir" ;;
  75) echo "run_case: $case stopped with a checkpoint; run this script again to resume" ;;
  *) echo "run_case: $case: ibvalve exited $rc (see $dir/$case.log)" ;;
esac
exit $rc
