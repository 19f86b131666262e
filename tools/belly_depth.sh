#!/bin/sh
# belly_depth.sh CUT [CUT ...]   how far a closed leaflet's cut sags below its chord
#
# CUT is a side cut of a kept run's slice frames (convergence/data/CASE/slices/side_cut_K.dat,
# written by `ibvalve frames`): the leaflets cut by the plane x = 0, segments of (y, z) points
# in cm, blank lines between segments. The plane x = 0 cuts two of the three leaflets, one on
# each side of the axis (y > 0 and y < 0). For each side:
#   annulus end   the point of the side farthest from the axis (largest |y|)
#   free edge     the point nearest the axis (smallest |y|)
#   chord         the segment between the two, and its length (cm)
#   below, above  the largest distance of a point of the side below the chord (z smaller
#                 than the chord's at that y) and above it, measured across the chord (cm)
# A closed leaflet under a diastolic load bellies toward the ventricle (z < 0 is upstream):
# "below" is its belly depth, the curvature the paper's three-pressures figure shows growing
# with the load. Output, one row a side:
#   file  side(+1|-1)  chord_cm  below_cm  above_cm  free_edge_z_cm
# Exit status 2 when a file is missing or holds no points on one side.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
[ $# -ge 1 ] || { echo "belly_depth: usage: belly_depth.sh CUT [CUT ...] (see --help)" >&2; exit 2; }
printf 'file\tside\tchord_cm\tbelow_cm\tabove_cm\tfree_edge_z_cm\n'
for f in "$@"; do
  [ -r "$f" ] || { echo "belly_depth: $f: cannot read" >&2; exit 2; }
  awk -v file="$f" '
    NF >= 2 && $1 !~ /^#/ {
      s = ($1 > 0) ? 1 : ($1 < 0 ? 2 : 0)
      if (!s) next
      n[s]++; y[s, n[s]] = $1 + 0; z[s, n[s]] = $2 + 0
    }
    END {
      for (s = 1; s <= 2; s++) {
        if (!n[s]) { printf "belly_depth: %s: no points with %s\n", file, s == 1 ? "y > 0" : "y < 0" > "/dev/stderr"; exit 2 }
        ia = 1; ib = 1
        for (i = 1; i <= n[s]; i++) {
          if (abs(y[s, i]) > abs(y[s, ia])) ia = i
          if (abs(y[s, i]) < abs(y[s, ib])) ib = i
        }
        dy = y[s, ib] - y[s, ia]; dz = z[s, ib] - z[s, ia]; L = sqrt(dy * dy + dz * dz)
        if (dy == 0) { printf "belly_depth: %s: side %d has no extent in y\n", file, s == 1 ? 1 : -1 > "/dev/stderr"; exit 2 }
        below = 0; above = 0
        for (i = 1; i <= n[s]; i++) {
          up = (z[s, i] - z[s, ia] - (y[s, i] - y[s, ia]) * dz / dy) * abs(dy) / L # across the chord
          if (-up > below) below = -up
          if (up > above) above = up
        }
        printf "%s\t%+d\t%.3f\t%.3f\t%.3f\t%.3f\n", file, s == 1 ? 1 : -1, L, below, above, z[s, ib]
      }
    }
    function abs(v) { return v < 0 ? -v : v }' "$f" || exit 2
done
