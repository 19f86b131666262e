#!/bin/sh
# cli_extreme.sh IBVALVE : extreme inputs to `ibvalve design` and `ibvalve fsi` (what a demanding user tries)
# Each case either works, and then its answer is checked against
# what must hold, or stops with a clear message and its own exit status:
#   0 done, 1 run-time failure, 2 bad input (nothing written), 6 blow-up.
# Every run is under `timeout`: a run past its limit (status 124, a hang or
# an unbounded run) or one killed by a signal (status > 128, a crash) fails.
#
#   design  pressure 1 and 200 mmHg at N = 48: both work, and the loaded
#           geometry is the same (the decreasing-tension law scales with the
#           pressure, so the loaded shape is pressure-independent: model.md
#           §C2) while the link stiffnesses kappa scale by 200 (to the
#           report's 3 digits);
#           pressure 0, -5, nan, 1e9 and N = 47, 1536 refused (status 2,
#           the limits 0 < p <= 1000 mmHg and N <= 768 of --help).
#           N = 768 is allowed but not run here: it did not finish within
#           5 min on the loaded 2-core CI machine (see valve/loaded.h).
#   fsi     dt = 1e-2 s (400 times the default) stops at step 1 with status 6,
#           a message naming the step and the last good state written;
#           the hypertensive load (peak 255 mmHg) on a 16-cell grid runs;
#           dt 0, t_end -1, nx 0, threads 0, output interval 0 (each once
#           read as "option not given", which ran the default 0.8 s beat) and
#           a grid larger than the machine's memory are refused (status 2).
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
ib=$1
tmp=${IBV_TMP:-build/tmp}/cli_extreme
rm -rf "$tmp"; mkdir -p "$tmp"
IBV_FFTW_WISDOM=${IBV_FFTW_WISDOM-$(cd "$tmp" && pwd)/fftw.wisdom}; export IBV_FFTW_WISDOM # by hand: not ~/.cache
fails=0
run() { # run LIMIT_S STATUS FRAGMENT ARGS... ; output in $out
  lim=$1; want=$2; frag=$3; shift 3
  out=$(timeout -k 5 "$lim" "$ib" "$@" 2>&1); got=$?
  if [ "$got" -eq 124 ] || [ "$got" -eq 137 ]; then
    echo "FAIL: ibvalve $* ran past ${lim} s (hang?)"; fails=$((fails+1)); return 1
  elif [ "$got" -gt 128 ]; then
    echo "FAIL: ibvalve $* killed by signal $((got-128))"; fails=$((fails+1)); return 1
  elif [ "$got" -ne "$want" ] || { [ -n "$frag" ] && ! printf '%s' "$out" | grep -q -- "$frag"; }; then
    echo "FAIL: ibvalve $* -> status $got (want $want, message '$frag'), output: $out"; fails=$((fails+1)); return 1
  fi
  echo "ok:   ibvalve $* -> $got"; return 0
}
field() { # field FILE KEY N: the N-th number after KEY on its report line
  grep "^  $2" "$1" | head -1 | tr -s ' ,;' '\n' | grep -E '^-?[0-9]*[.]?[0-9]+(e[-+]?[0-9]+)?$' | sed -n "$3p"
}

# design: pressures
for p in 1 200; do
  run 120 0 "wrote" design --N 48 --pressure $p --no-png --out "$tmp/p$p.h5" && printf '%s\n' "$out" > "$tmp/p$p.txt"
done
if [ -s "$tmp/p1.txt" ] && [ -s "$tmp/p200.txt" ]; then
  m1=$(grep '^  morphology' "$tmp/p1.txt"); m200=$(grep '^  morphology' "$tmp/p200.txt")
  if [ -n "$m1" ] && [ "$m1" = "$m200" ]; then echo "ok:   loaded geometry at 1 and 200 mmHg: $m1"
  else echo "FAIL: loaded geometry differs: '$m1' vs '$m200'"; fails=$((fails+1)); fi
  k1=$(field "$tmp/p1.txt" kappa 3); k200=$(field "$tmp/p200.txt" kappa 3)
  if awk -v a="$k1" -v b="$k200" 'BEGIN { r = b / a / 200; exit !(a > 0 && r > 0.99 && r < 1.01) }'; then
    echo "ok:   mean kappa_c 200 mmHg / 1 mmHg = $k200 / $k1 = 200"
  else echo "FAIL: mean kappa_c $k200 / $k1 is not 200"; fails=$((fails+1)); fi
fi
run 30 2 "pressure > 0 and <= 1000" design --N 48 --pressure 0 --no-png --out "$tmp/x.h5"
run 30 2 "pressure > 0 and <= 1000" design --N 48 --pressure -5 --no-png --out "$tmp/x.h5"
run 30 2 "pressure > 0 and <= 1000" design --N 48 --pressure nan --no-png --out "$tmp/x.h5"
run 30 2 "pressure > 0 and <= 1000" design --N 48 --pressure 1e9 --no-png --out "$tmp/x.h5"
run 30 2 "N = 47" design --N 47 --no-png --out "$tmp/x.h5"
run 30 2 "at most 768" design --N 1536 --no-png --out "$tmp/x.h5"
if [ -e "$tmp/x.h5" ]; then echo "FAIL: a refused design wrote $tmp/x.h5"; fails=$((fails+1)); fi

# fsi
v="$tmp/p200.h5"
if [ -s "$v" ]; then
  run 60 6 "blow-up at step 1" fsi --structure "$v" --nx 16 --dt 1e-2 --t-end 0.1 -q --out "$tmp/big"
  if [ -s "$tmp/big_state.h5" ]; then echo "ok:   the blown-up run kept its last good state"
  else echo "FAIL: no last good state after the blow-up"; fails=$((fails+1)); fi
  run 120 0 "" fsi --structure "$v" --nx 16 --load hypertensive --t-end 0.002 -q --out "$tmp/hyp"
  last=$(tail -1 "$tmp/hyp_bc.dat" 2>/dev/null)
  if printf '%s\n' "$last" | awk '{ for (i = 1; i <= NF; i++) if ($i != $i + 0 || $i ~ /nan|inf/) exit 1; exit !(NF == 5) }'; then
    echo "ok:   hypertensive run's last line is finite: $last"
  else echo "FAIL: hypertensive run's last line: '$last'"; fails=$((fails+1)); fi
  run 30 2 "dt = 0, expected dt > 0" fsi --structure "$v" --dt 0 -q --out "$tmp/bad"
  run 30 2 "t_end = -1" fsi --structure "$v" --t-end -1 -q --out "$tmp/bad"
  run 30 2 "nx = 0" fsi --structure "$v" --nx 0 -q --out "$tmp/bad"
  run 30 2 "threads = 0" fsi --structure "$v" --threads 0 -q --out "$tmp/bad"
  run 30 2 "output_interval = 0" fsi --structure "$v" --output-interval 0 -q --out "$tmp/bad"
  run 30 2 "more than this machine's" fsi --structure "$v" --nx 100000 -q --out "$tmp/bad"
  if ls "$tmp"/bad* >/dev/null 2>&1; then echo "FAIL: a refused fsi run wrote output"; fails=$((fails+1)); fi
else echo "FAIL: no design $v to run the fsi checks with"; fails=$((fails+1)); fi
run 10 0 "at most; 768\|768 at most" design --help
run 10 0 "larger than" fsi --help

if [ "$fails" -ne 0 ]; then echo "cli_extreme.sh: $fails failure(s)"; exit 1; fi
echo "cli_extreme.sh: all extreme inputs handled"
