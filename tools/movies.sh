#!/bin/sh
# movies.sh IBVALVE : `make movies` -- run every teaching scene of scenes/ (not the valve) in
# build/movies/ ($IBV_MOVIES moves it) and render its markers as NAME.mp4 (gnuplot PNG frames, scenes/movie.gp, then
# ffmpeg; tools/deps.sh movie installs both). Opt-in: about a minute of CPU in all.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -eu
ib=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(pwd)
out=${IBV_MOVIES:-build/movies}
mkdir -p "$out/frames"
cd "$out"
for cfg in "$root"/scenes/*.cfg; do
  name=$(basename "$cfg" .cfg)
  [ "$name" = valve ] && continue
  "$ib" run "$cfg" -q --out "$name"
  [ -s "${name}_markers.tsv" ] || { echo "movies: $name writes no markers (markers_interval = 0)"; continue; }
  # the box of the scene: x and y ranges from its cells, size and lo
  box=$(awk '/^box/,/};/' "$cfg" | tr -d ' ')
  sx=$(printf '%s' "$box" | sed -n 's/.*size=\[\([^],]*\),\([^],]*\).*/\1/p')
  sy=$(printf '%s' "$box" | sed -n 's/.*size=\[\([^],]*\),\([^],]*\).*/\2/p')
  rm -f frames/"$name"_*.png
  gnuplot -e "name='$name'; xr='0:$sx'; yr='0:$sy'" "$root/scenes/movie.gp"
  ffmpeg -loglevel error -y -framerate 12 -i "frames/${name}_%04d.png" -pix_fmt yuv420p \
    -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' "$name.mp4"
  echo "wrote $out/$name.mp4"
done
