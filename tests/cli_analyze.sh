#!/bin/sh
# cli_analyze.sh IBVALVE : the command-line contract of `ibvalve analyze`.
# Bad input exits with status 2 naming file and line and writes nothing; a
# good trace writes PREFIX_beats.tsv with the issue's columns (and the detail
# file); --help works. (Run by hand or from tests/cli.sh:
#   sh tests/cli_analyze.sh bin/ibvalve)
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
ib=$1
tmp=${IBV_TMP:-build/tmp}/cli_analyze
rm -rf "$tmp"; mkdir -p "$tmp"
IBV_FFTW_WISDOM=${IBV_FFTW_WISDOM-$(cd "$tmp" && pwd)/fftw.wisdom}; export IBV_FFTW_WISDOM # by hand: not ~/.cache
fails=0
expect() { # expect STATUS MESSAGE-FRAGMENT ARGS...
  want=$1; frag=$2; shift 2
  out=$("$ib" "$@" 2>&1); got=$?
  if [ "$got" -ne "$want" ] || ! printf '%s' "$out" | grep -q -- "$frag"; then
    echo "FAIL: ibvalve $* -> status $got (want $want), output: $out"; fails=$((fails+1))
  else echo "ok:   ibvalve $* -> $got"; fi
}
printf '# t P_ao Q P_wk P_lv\n0.1 120 1 119 20\n0.2 121 x 119 21\n' > "$tmp/bad_bc.dat"
printf '0.1 120 1 119 20\n0.1 121 2 119 21\n' > "$tmp/dup_bc.dat"
expect 0 "usage: ibvalve analyze" analyze --help
expect 2 "bad_bc.dat:3: expected five finite numbers" analyze "$tmp/bad_bc.dat"
expect 2 "dup_bc.dat:2: t = 0.1 does not increase" analyze "$tmp/dup_bc.dat"
expect 2 "cannot open" analyze "$tmp/none_bc.dat"
expect 2 "no trace given" analyze
expect 2 "expected a number" analyze "$tmp/bad_bc.dat" --cycle abc
expect 2 "unknown option" analyze --frobnicate
if ls "$tmp"/*.tsv >/dev/null 2>&1; then echo "FAIL: bad input wrote files: $(ls "$tmp")"; fails=$((fails+1)); fi
# one sine beat and a bit: Q = 100 sin(2 pi t / 0.8), 1000 rows per beat
awk 'BEGIN { for (j = 1; j <= 1200; j++) { t = 0.0008 * j; q = 100 * sin(2 * 3.14159265358979 * t / 0.8);
             printf "%.8f %.6f %.6f %.6f %.6f\n", t, 100 + q / 10, q, 100, 110 } }' > "$tmp/sine_bc.dat"
expect 0 "partial" analyze "$tmp/sine_bc.dat"
tsv="$tmp/sine_beats.tsv"
if [ "$(head -1 "$tsv")" != "$(printf 'beat\tt_start\tt_end\tP_ao_min_mmHg\tP_ao_max_mmHg\tP_ao_mean_mmHg\tP_lv_max_mmHg\tQ_peak_ml_s\tforward_ml\treverse_ml\tnet_ml\tregurgitant_fraction')" ] ||
   [ "$(wc -l < "$tsv")" -ne 3 ] || [ ! -s "$tmp/sine_beats_detail.tsv" ]; then
  echo "FAIL: $tsv: $(cat "$tsv")"; fails=$((fails+1))
else echo "ok:   sine_beats.tsv has the issue's columns and two beats"; fi
# forward volume of the full beat: 100 * 0.8 / pi = 25.46 ml
awk -F'\t' 'NR == 2 { d = $9 - 80 / 3.14159265358979; exit !(d < 1e-3 && d > -1e-3) }' "$tsv" ||
  { echo "FAIL: forward_ml of beat 0 is not 25.465 ml: $(sed -n 2p "$tsv")"; fails=$((fails+1)); }
expect 0 "wrote $tmp/x.tsv" analyze "$tmp/sine_bc.dat" --out "$tmp/x.tsv" --paper
[ -s "$tmp/x_detail.tsv" ] || { echo "FAIL: --out x.tsv did not write x_detail.tsv"; fails=$((fails+1)); }
[ "$fails" -eq 0 ] || { echo "cli_analyze: $fails failures"; exit 1; }
echo "cli_analyze: all passed"
