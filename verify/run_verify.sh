#!/bin/sh
# run_verify.sh PROGRAM... : run every verification program at $SCALE (ci or full).
#
# Each program prints its table, writes verify/results/<case>.dat and appends
# lines "case quantity measured bound PASS|FAIL|INFO wall_s" to
# verify/results/summary.tsv. The suite fails if
#   - a program exits non-zero,
#   - a program records no PASS or FAIL line at all (INFO lines alone assert
#     nothing: a program that checks nothing cannot fail, so it is a FAIL),
#   - a program runs past the per-program limit $IBV_TIME_LIMIT seconds
#     (default 300 at SCALE=ci, 7200 at SCALE=full; the whole CI suite has
#     20 minutes on 2 cores), or
#   - any summary line says FAIL.
# The last three add a FAIL line of their own to summary.tsv, under the
# program's name, so the summary shows why.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
results=${IBV_RESULTS:-verify/results}
if [ "${SCALE:-ci}" = full ]; then limit=${IBV_TIME_LIMIT:-7200}; else limit=${IBV_TIME_LIMIT:-300}; fi
mkdir -p "$results"
sum="$results/summary.tsv"
tab=$(printf '\t')
printf 'case\tquantity\tmeasured\tbound\tstatus\twall_s\n' > "$sum"
printf 'case\tresolution\terror\twall_s\n' > "$results/error_time.tsv"
bad=""
for v in "$@"; do
  echo "== $v (SCALE=${SCALE:-ci}, limit ${limit} s)"
  name=$(basename "$v")
  before=$(wc -l < "$sum")
  start=$(date +%s)
  timeout -k 10 "$limit" "$v"
  rc=$?
  wall=$(( $(date +%s) - start ))
  echo "   ($wall s)"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    printf '%s\twall time past the limit\t%s\t<= %s s\tFAIL\t%s\n' "$name" "$wall" "$limit" "$wall" >> "$sum"
    bad="$bad $v(time)"
  elif [ "$rc" -ne 0 ]; then
    bad="$bad $v"
  fi
  asserted=$(tail -n +"$((before + 1))" "$sum" | awk -F"$tab" '$5 == "PASS" || $5 == "FAIL"' | wc -l)
  if [ "$asserted" -eq 0 ]; then
    printf '%s\tchecks recorded (PASS or FAIL lines)\t0\t>= 1\tFAIL\t%s\n' "$name" "$wall" >> "$sum"
    bad="$bad $v(no-check)"
  fi
done
echo; echo "== summary ($sum)"
column -t -s "$tab" "$sum" 2>/dev/null || cat "$sum"
if grep -q "${tab}FAIL${tab}" "$sum"; then bad="$bad (FAIL lines in summary)"; fi
if [ -n "$bad" ]; then echo "verification FAILED:$bad"; exit 1; fi
echo "verification passed"
