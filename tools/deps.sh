#!/bin/sh
# deps.sh GROUP... : make sure the Debian packages that a build step needs are present.
#
#   build  compiler-side libraries of libibvalve (FFTW3, SuiteSparse, HDF5, libconfig)
#   test   the Check unit-test framework, and HDF5's command-line tools (the CLI tests read
#          checkpoints with h5dump)
#   h5dump HDF5's command-line tools alone (tools/keep_run.sh reads a design file's N with h5dump)
#   plot   gnuplot (every figure is drawn with it)
#   paper  a LaTeX set for `make paper`
#   paraview  ParaView's pvbatch and a virtual X server (`make check-paraview`, opt-in: ~440 MB)
#   movie  ffmpeg and gnuplot (`make movie` and `make movies`, opt-in)
#
# A package that is missing is installed non-interactively when we run as root
# (one `apt-get update`, then one `apt-get install`). Otherwise the script stops
# and prints the exact command to type. Exit status 0 means everything is there.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
pkgs=""
for group in "$@"; do
  case "$group" in
    build) pkgs="$pkgs gcc libc6-dev make pkg-config libfftw3-dev libsuitesparse-dev libhdf5-dev libconfig-dev libopenblas0-pthread" ;;
    test)  pkgs="$pkgs check hdf5-tools" ;;
    h5dump) pkgs="$pkgs hdf5-tools" ;;
    plot)  pkgs="$pkgs gnuplot-nox" ;;
    paper) pkgs="$pkgs texlive-latex-base texlive-latex-recommended texlive-fonts-recommended gnuplot-nox" ;;
    paraview) pkgs="$pkgs paraview python3-paraview python3-numpy xvfb xauth libgl1-mesa-dri" ;;
    movie) pkgs="$pkgs ffmpeg gnuplot-nox" ;;
    *) echo "deps.sh: unknown group '$group' (expected build, test, h5dump, plot, paper, paraview or movie)" >&2; exit 2 ;;
  esac
done
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "ibvalve needs these Debian packages:$missing"
if [ "$(id -u)" -ne 0 ]; then
  echo "Install them with:"
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends$missing"
  exit 1
fi
command -v apt-get >/dev/null 2>&1 || { echo "deps.sh: no apt-get on this machine; install the packages above by hand" >&2; exit 1; }
echo "installing them now (running as root) ..."
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq || { echo "deps.sh: apt-get update failed" >&2; exit 1; }
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends $missing || { echo "deps.sh: apt-get install failed; try: apt-get install -y$missing" >&2; exit 1; }
exit 0
