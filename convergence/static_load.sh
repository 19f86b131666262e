#!/bin/sh
# static_load.sh [--bin PATH] [--out DIR] [VARIANT ...] : the closed valve of each constitutive
# law and shape under the pressures of the three loads, without fluid (`ibvalve design
# --static-load`, src/valve/static_load.h). A few minutes a variant (the design at N = 192, the
# coarse runs' valve, then one Newton continuation a pressure); not part of make test or verify.
#
#   sh convergence/static_load.sh                  the paper's six laws and four shapes, and the
#                                                  checks (below), into convergence/data/static_load
#   sh convergence/static_load.sh linear           one variant: a law (standard, linear, half_rate,
#                                                  double_rate, low_strain, high_strain) or a shape
#                                                  (minus2mm_free_edge, ..., plus2mm_height; the
#                                                  standard law); VARIANT.N384 at another mesh
#                                                  (N = 3 2^k), VARIANT.p80 designed at another
#                                                  pressure (mmHg). The checks: linear.N96,
#                                                  linear.N384, standard.N384, half_rate.N384 (the
#                                                  paper's mesh, about 5 min each), linear.p80
#
# Writes DIR/VARIANT.dat (the columns of static_load.dat: p_mmHg newton_its strain_circ strain_radial
# free_edge_cm slack centre_reach_cm prolapse_cm; a pressure without an equilibrium is a comment
# line), DIR/VARIANT.txt (the design report and the table) and DIR/loads.dat (the diastolic pressure
# differences of the kept runs at the three loads). figures/static-load.gp draws them.
# Exit status: 0; 1 if a design failed; 2 for a malformed VARIANT. A pressure without an
# equilibrium is not a failure: it is what the law does, and the .dat says so.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/bin/ibvalve
out=$root/convergence/data/static_load
while [ $# -gt 0 ]; do
  case $1 in
    --bin) bin=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -*) echo "static_load: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
laws="standard linear half_rate double_rate low_strain high_strain"
shapes="minus2mm_free_edge plus2mm_free_edge minus2mm_height plus2mm_height"
# the checks quoted in convergence/README: the mesh (N = 96, 384) and the linear law designed at 80 mmHg
checks="linear.N96 linear.N384 standard.N384 half_rate.N384 linear.p80"
[ $# -gt 0 ] || set -- $laws $shapes $checks
[ -x "$bin" ] || { (cd "$root" && make -s bin/ibvalve) || exit 1; }
# the diastolic pressure differences of the three loads (P_ao - P_lv in diastole, convergence/README)
# and around them; 60 mmHg is the design pressure
pressures=20,25,30,35,40,45,50,60,70,80,85,90,100,110,120,140,160,180,200
mkdir -p "$out"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM
status=0
for law in "$@"; do
  name=${law%%.*} extra=
  case $law in
    *.N[0-9]*) extra="--N ${law##*.N}" ;;     # VARIANT.N384: another mesh
    *.p[0-9]*) extra="--pressure ${law##*.p}" ;; # VARIANT.p80: another design pressure (mmHg)
    *.*) echo "static_load: '$law': expected VARIANT, VARIANT.N<N> or VARIANT.p<mmHg>" >&2; status=2; continue ;;
  esac
  case " $laws " in *" $name "*) variant="--law $name" ;; *) variant="--geometry $name" ;; esac
  echo "static_load: $law ..."
  "$bin" design $variant $extra --no-png --out "$tmp/$law.h5" --data "$tmp/$law" --static-load $pressures > "$tmp/$law.txt" 2>&1
  rc=$?
  if [ -s "$tmp/$law/static_load.dat" ]; then
    cp "$tmp/$law/static_load.dat" "$out/$law.dat"
    # the report and the table, without the progress lines and the temporary paths
    grep -v -e '^ *\(loaded\|open\) *Newton' -e '^  static .* mmHg: Newton' -e 'wrote' -e "$tmp" "$tmp/$law.txt" > "$out/$law.txt"
    [ $rc -eq 0 ] || echo "static_load: $law: some pressures have no equilibrium (see $out/$law.txt)"
  else
    echo "static_load: $law: the design failed:"; tail -n 5 "$tmp/$law.txt"; status=1
  fi
done
# the loads' diastolic pressure differences, from the kept three-beat runs (their third beat,
# 1.62-2.05 s: from just after the closure at 1.56-1.58 s to before the next opening), for the figure
{
  echo "# load dP_min_mmHg dP_max_mmHg: P_ao - P_lv over 1.62-2.05 s of the kept run convergence/data/LOAD"
  for load in hypotensive normal hypertensive; do
    bc=$root/convergence/data/$load/${load}_bc.dat
    [ -s "$bc" ] && awk -v l=$load '!/^#/ && $1 >= 1.62 && $1 < 2.05 { d = $2 - $5; if (n++ == 0 || d < lo) lo = d; if (n == 1 || d > hi) hi = d }
      END { if (n) printf "%s %.1f %.1f\n", l, lo, hi }' "$bc"
  done
} > "$out/loads.dat"
echo "static_load: wrote $out"
exit $status
