#!/bin/sh
# coarse_fine.sh [--every DT] COARSE_bc.dat FINE_bc.dat [OUT] : the coarse/fine comparison of the
# convergence appendix over the window both traces cover: the aortic pressure and the valve flux of
# both runs every DT seconds (default 0.01; 0.001 resolves the closing transient of a short
# window), their differences, and the largest |dP_ao| and |dQ| (OUT, default stdout).
# The traces are those of run_case.sh's cases `normal` and `fine` (in $HOME/runs/CASE, or the
# decimated copies in convergence/data/CASE); each trace is interpolated linearly to the 10 ms
# marks (the first row is at t = dt: 0 s is compared from the first mark a trace brackets). Replaces the older
# fsi_coarse_fine.sh, which ran an N = 96 / N = 192 pair itself; the runs are run_case.sh's now.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
every=0.01
if [ "${1:-}" = --every ]; then
  every=${2:-}; shift 2 || exit 2
  case $every in 0.1|0.01|0.001|0.0001) ;; *) echo "coarse_fine: --every $every: expected 0.1, 0.01, 0.001 or 0.0001 (s)" >&2; exit 2 ;; esac
fi
[ $# -ge 2 ] && [ $# -le 3 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
for f in "$1" "$2"; do [ -s "$f" ] || { echo "coarse_fine: $f: no trace" >&2; exit 2; }; done
out=${3:-/dev/stdout}
awk -v per="$(awk -v e="$every" 'BEGIN { printf "%d", 1 / e + 0.5 }')" '
  # each trace linearly interpolated to every multiple of 1/per s it covers
  /^#/ { next }
  FNR == 1 || FILENAME != cur { cur = FILENAME; w = (FILENAME == ARGV[1]) ? 1 : 2; has = 0 }
  { t = $1 + 0
    if (has) for (m = int(t0 * per + 1 - 1e-6); m / per <= t + 1e-12; m++) if (m / per >= t0 - 1e-12) {
      s = t > t0 ? (m / per - t0) / (t - t0) : 0
      P[w, m] = P0 + s * ($2 - P0); Q[w, m] = Q0 + s * ($3 - Q0); if (m > top) top = m
    }
    has = 1; t0 = t; P0 = $2; Q0 = $3 }
  END {
    print "# t_s P_ao_coarse P_ao_fine dP_ao Q_coarse Q_fine dQ   (mmHg, ml/s; coarse " ARGV[1] ", fine " ARGV[2] ")"
    for (m = 0; m <= top; m++) {
      if (!((1, m) in P) || !((2, m) in P)) continue
      dp = P[2, m] - P[1, m]; dq = Q[2, m] - Q[1, m]
      printf "%.4f %.4f %.4f %.4f %.3f %.3f %.3f\n", m / per, P[1, m], P[2, m], dp, Q[1, m], Q[2, m], dq
      if (dp < 0) dp = -dp; if (dq < 0) dq = -dq; if (dp > mp) mp = dp; if (dq > mq) mq = dq; n++ }
    printf "# %d common times; max |dP_ao| %.4f mmHg, max |dQ| %.3f ml/s\n", n, mp, mq
  }' "$1" "$2" > "$out"
