#!/bin/sh
# run_tests.sh PROGRAM... : run every Check unit-test program, report which failed.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
mkdir -p "${IBV_TMP:-build/tmp}"
failed=""
for t in "$@"; do
  echo "== $t"
  "$t" || failed="$failed $t"
done
if [ -n "$failed" ]; then echo "unit tests FAILED:$failed"; exit 1; fi
echo "all unit tests passed ($# programs)"
