#!/bin/sh
# layers.sh [SRC] : check that the library's layers include only what they may.
#
#   base    <- nothing          (errors, timing, constants, grid, HDF5 helpers)
#   fluid   <- base             (fast solvers, Navier-Stokes)
#   ib      <- fluid, base      (kernels, spreading, the structure, forces, IB step)
#   valve   <- ib, base         (the design of the valve; uses the structure type)
#   cardio  <- valve, ib, fluid, base   (circulation, box forcing, FSI, scenes)
#   prog    <- any layer        (the ibvalve program: thin drivers)
#
# Every #include "LAYER/..." of a file in src/X/ must name X or a layer X may
# use. Exit status 1 names each offending line; 0 when the rule holds.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
src=${1:-src}
status=0
allowed() {
  case "$1" in
    base)   echo "base" ;;
    fluid)  echo "fluid base" ;;
    ib)     echo "ib fluid base" ;;
    valve)  echo "valve ib base" ;;
    cardio) echo "cardio valve ib fluid base" ;;
    prog)   echo "prog cardio valve ib fluid base" ;;
    *)      echo "" ;;
  esac
}
for f in "$src"/*.c "$src"/*.h; do
  [ -e "$f" ] || continue
  echo "layers.sh: $f: library files live in a layer folder (base, fluid, ib, valve, cardio)"; status=1
done
for dir in "$src"/*/; do
  layer=$(basename "$dir")
  ok=$(allowed "$layer")
  if [ -z "$ok" ]; then echo "layers.sh: $dir: unknown layer"; status=1; continue; fi
  for f in "$dir"*.c "$dir"*.h; do
    [ -e "$f" ] || continue
    grep -n '#include "' "$f" | while IFS= read -r line; do
      inc=$(echo "$line" | sed 's/.*#include "\([^"]*\)".*/\1/')
      case "$inc" in
        */*) dep=${inc%%/*} ;;
        *) [ "$layer" = prog ] && continue
           echo "layers.sh: $f:${line%%:*}: \"$inc\" must name its layer (\"LAYER/$inc\")"; echo x >&3; continue ;;
      esac
      case " $ok " in
        *" $dep "*) ;;
        *) echo "layers.sh: $f:${line%%:*}: $layer may not include $inc (allowed: $ok)"; echo x >&3 ;;
      esac
    done 3>>"${TMPDIR:-/tmp}/layers.$$"
  done
done
if [ -s "${TMPDIR:-/tmp}/layers.$$" ]; then status=1; fi
rm -f "${TMPDIR:-/tmp}/layers.$$"
[ $status -eq 0 ] && echo "layers: the dependency rule holds (fluid <- base; ib <- fluid, base; valve <- ib, base; cardio, prog <- all)"
exit $status
