#!/bin/sh
# run_bench.sh PROGRAM... : run the benchmarks; each appends rows to bench.tsv.
# Benchmarks whose targets are single-core (bench_design*) run with one
# OpenMP and one BLAS thread; the others use the machine's cores.
# OpenMP threads sleep instead of spinning while they wait (as bin/ibvalve sets it): on the
# shared machine spinning costs more than the second thread gains (README, "Threads").
# BENCH=full adds the fine grid (96x96x192, N = 384 valve) to bench_fsi: tens of minutes.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
: "${OMP_WAIT_POLICY:=PASSIVE}"
export OMP_WAIT_POLICY
results=${IBV_RESULTS:-verify/results}
mkdir -p "$results"
printf 'name\tvalue\tunit\treference\tratio\n' > "$results/bench.tsv"
for b in "$@"; do
  echo "== $b"
  case "$b" in
    *bench_design*) OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "$b" ;;
    *) "$b" ;;
  esac || { echo "benchmark $b failed"; exit 1; }
done
echo; column -t -s "$(printf '\t')" "$results/bench.tsv" 2>/dev/null || cat "$results/bench.tsv"
