#!/bin/sh
# cli.sh IBVALVE : the ibvalve program's command-line contract.
# Bad input exits with status 2, names what was wrong, and writes nothing;
# --help works for every command; a small design writes its HDF5 file.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
ib=$1
tmp=${IBV_TMP:-build/tmp}/cli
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
printf 'version = 1;\ndesign = {\n  N = 48;\n  colour = 3;\n};\n' > "$tmp/unknown.scene"
printf 'version = 1;\ndesign = { N = 50; };\n' > "$tmp/badn.scene"
printf 'version = 1;\ndesign = { a_annulus = "big"; };\n' > "$tmp/type.scene"
printf 'version = 1;\ndesign = { N = 24; };\n' > "$tmp/good.scene"
expect 0 "usage: ibvalve COMMAND" --help
expect 0 "usage: ibvalve design" design --help
expect 2 "unknown.scene:4: unknown key 'colour'" design "$tmp/unknown.scene" --out "$tmp/a.h5" --no-png
expect 2 "badn.scene:2: design: N = 50" design "$tmp/badn.scene" --out "$tmp/b.h5" --no-png
expect 2 "type.scene:2: key 'a_annulus' expects a number" design "$tmp/type.scene" --out "$tmp/c.h5" --no-png
expect 2 "cannot open scene file" design "$tmp/missing.scene" --out "$tmp/d.h5" --no-png
expect 2 "N = 100" design --N 100 --out "$tmp/e.h5" --no-png
expect 2 "pressure > 0" design --pressure -5 --out "$tmp/f.h5" --no-png
expect 2 "expected an integer" design --N abc --out "$tmp/g.h5" --no-png
expect 2 "unknown option" design --frobnicate
expect 2 "law variant 'stiff'" design --law stiff --out "$tmp/h.h5" --no-png
expect 2 "geometry variant 'tall'" design --geometry tall --out "$tmp/i.h5" --no-png
expect 2 "--tune needs two values" design --tune 3.5
expect 2 "expected lengths > 0" design --tune 3.5 -1 --out "$tmp/j.h5" --no-png
expect 2 "comma-separated" design --static-load 20,,40 --out "$tmp/s1.h5" --no-png
expect 2 "'abc': expected a number" design --static-load 20,abc --out "$tmp/s2.h5" --no-png
expect 2 "pressure 0 mmHg: expected > 0 and <= 1000" design --static-load 40,0 --out "$tmp/s3.h5" --no-png
expect 2 "not --loaded-only" design --N 24 --loaded-only --static-load 60 --out "$tmp/s4.h5" --no-png
printf 'version = 1;\ndesign = { law = 3; };\n' > "$tmp/lawtype.scene"
printf 'version = 1;\ndesign = { law = "soft"; };\n' > "$tmp/lawname.scene"
printf 'version = 1;\ndesign = { tune_height = 1.9; };\n' > "$tmp/tune.scene"
expect 2 "lawtype.scene:2: key 'law' expects a string" design "$tmp/lawtype.scene" --out "$tmp/k.h5" --no-png
expect 2 "lawname.scene:2: design: law variant 'soft'" design "$tmp/lawname.scene" --out "$tmp/l.h5" --no-png
expect 2 "tune_free_edge and tune_height" design "$tmp/tune.scene" --out "$tmp/m.h5" --no-png
expect 2 "unknown command" frobnicate
expect 0 "usage: ibvalve frames" frames --help
expect 2 "expected a time > 0" fsi --frame-interval -1
expect 2 "expected a frames file" frames "$tmp/missing_frames.h5" --out "$tmp/slices"
left=$(find "$tmp" -maxdepth 1 \( -name '*.h5' -o -name '*.tmp' \) | head -n 3)
if [ -n "$left" ]; then echo "FAIL: bad input wrote files: $left"; fails=$((fails+1)); fi
expect 0 "free edge" design "$tmp/good.scene" --out "$tmp/good.h5" --no-png
[ -f "$tmp/good.h5" ] || { echo "FAIL: good.h5 not written"; fails=$((fails+1)); }
printf 'version = 1;\ndesign = { N = 24; law = "linear"; geometry = "plus2mm_free_edge"; };\n' > "$tmp/variant.scene"
expect 0 "linear (no compression)" design "$tmp/variant.scene" --out "$tmp/variant.h5" --no-png --data "$tmp/data"
for f in loaded.dat open.dat vertex_maps.dat constitutive_curves.dat figures.gp; do
  [ -s "$tmp/data/$f" ] || { echo "FAIL: --data did not write $f"; fails=$((fails+1)); }
done
expect 0 "tuning" design --N 24 --tune 3.45 1.8 --out "$tmp/tuned.h5" --no-png
expect 0 "static load" design --N 24 --static-load 30,60,90 --out "$tmp/static.h5" --no-png --data "$tmp/sdata"
[ "$(grep -vc '^#' "$tmp/sdata/static_load.dat" 2>/dev/null)" = 3 ] &&
  awk '!/^#/ && $1 == 60 { ok = ($3 - 0.15) ^ 2 < 1e-12 } END { exit !ok }' "$tmp/sdata/static_load.dat" &&
  echo "ok:   design --static-load: three rows, the design strain at the design pressure" ||
  { echo "FAIL: design --static-load data"; fails=$((fails+1)); }
expect 0 "Newton" design --N 24 --loaded-only --out "$tmp/loaded.h5" --no-png
if command -v gnuplot >/dev/null 2>&1; then # the PNG view, drawn by the script compiled into the program
  ib_abs=$(cd "$(dirname "$ib")" && pwd)/$(basename "$ib") # run from elsewhere: no script path is needed
  (cd "$tmp" && "$ib_abs" design --N 24 -q --out png.h5 --png view.png) && [ -s "$tmp/view.png" ] &&
    [ ! -e "$tmp/view.png.dat" ] && echo "ok:   ibvalve design --png, run from another directory" ||
    { echo "FAIL: design --png did not draw view.png"; fails=$((fails+1)); }
fi
# ibvalve fsi: bad input, a short run, and the blow-up guard keeping the last good state
printf 'version = 1;\nfsi = { load = "low"; };\n' > "$tmp/fsiload.scene"
printf 'version = 1;\nfsi = { nx = 16;\n  colour = 1; };\n' > "$tmp/fsikey.scene"
expect 0 "usage: ibvalve fsi" fsi --help
expect 2 "fsiload.scene:2: fsi: load 'low'" fsi "$tmp/fsiload.scene" --out "$tmp/fa"
expect 2 "fsikey.scene:3: unknown key 'colour'" fsi "$tmp/fsikey.scene" --out "$tmp/fb"
expect 2 "cannot" fsi --structure "$tmp/none.h5" --out "$tmp/fc"
expect 2 "expected nx >= 4" fsi --nx 2 --out "$tmp/fd"
expect 2 "unknown option" fsi --frobnicate
if ls "$tmp"/f[a-d]_* >/dev/null 2>&1; then echo "FAIL: bad fsi input wrote files"; fails=$((fails+1)); fi
expect 0 "done in" fsi --nx 8 --t-end 1e-3 --dt 1e-4 --out "$tmp/channel"
[ "$(grep -vc '^#' "$tmp/channel_bc.dat")" -eq 10 ] || { echo "FAIL: channel_bc.dat does not hold 10 steps"; fails=$((fails+1)); }
"$ib" fsi --structure "$tmp/good.h5" --nx 8 --dt 5e-2 --t-end 1 --out "$tmp/blow" -q > "$tmp/blow.txt" 2>&1
st=$?
if [ "$st" -ne 6 ] || ! grep -q "last good state" "$tmp/blow.txt" || [ ! -s "$tmp/blow_state.h5" ]; then
  echo "FAIL: blow-up: status $st (want 6), output: $(cat "$tmp/blow.txt")"; fails=$((fails+1))
else echo "ok:   ibvalve fsi with dt far past the stable limit -> 6, state kept"; fi
# ibvalve run: general IB scenes (cardio/ibscene.h)
printf 'version = 1;\nbox = { cells = [8, 8]; size = [1.0, 1.0]; };\ntime = { dt = 1e-3; t_end = 0.002; };\nstructure = (\n  { shape = "ellipse"; radius = 0.2; centre = [0.5, 0.5]; tension = 1.0; colour = 2; }\n);\n' > "$tmp/run_key.cfg"
printf 'version = 1;\nbox = {\n  cells = [8, 8]; size = [1.0, 1.0];\n  boundary = ["periodic", "open"];\n};\n' > "$tmp/run_bnd.cfg"
printf 'version = 1;\nbox = { cells = [8, 8]; size = [1.0, 2.0]; };\n' > "$tmp/run_h.cfg"
printf 'version = 1;\nbox = { cells = [16, 16]; size = [1.0, 1.0]; };\ntime = { dt = 1e-3; t_end = 0.003; };\nstructure = ( { shape = "ellipse"; radius = 0.25; centre = [0.5, 0.5]; tension = 1.0; } );\noutput = { prefix = "%s/ok"; trace = ["area", "umax"]; };\n' "$tmp" > "$tmp/run_ok.cfg"
printf 'version = 1;\nbox = { cells = [8, 8]; size = [1.0, 1.0]; };\noutput = {\n  frames = -0.1;\n};\n' > "$tmp/run_fr.cfg"
expect 0 "usage: ibvalve run" run --help
expect 2 "run_key.cfg:5: unknown key 'colour'" run "$tmp/run_key.cfg"
expect 2 "run_bnd.cfg:4: box: boundary\[1\]" run "$tmp/run_bnd.cfg"
expect 2 "run_h.cfg:2: box: size/cells" run "$tmp/run_h.cfg"
expect 2 "cannot open scene file" run "$tmp/none.cfg"
expect 2 "stiffness factor -1" run "$tmp/run_ok.cfg" --stiffness -1
expect 2 "no scene file" run
expect 0 "done at t = 0.003" run "$tmp/run_ok.cfg"
if [ "$(grep -vc '^#' "$tmp/ok_trace.tsv" 2>/dev/null || echo 0)" != 4 ]; then
  echo "FAIL: run: ok_trace.tsv should have 4 rows (t = 0 and 3 steps)"; fails=$((fails+1))
else echo "ok:   ibvalve run writes one trace row a step"; fi
# frames: none without the key; --frames T writes the frames and XDMF of `ibvalve fsi`
[ ! -e "$tmp/ok_frames.h5" ] && [ ! -e "$tmp/ok.xdmf" ] && echo "ok:   ibvalve run without frames writes none" ||
  { echo "FAIL: run: frames written without output.frames"; fails=$((fails+1)); }
expect 2 "run_fr.cfg:3: output: expected frames >= 0" run "$tmp/run_fr.cfg"
expect 2 "--frames -1, expected T >= 0" run "$tmp/run_ok.cfg" --frames -1
expect 0 "4 frames in" run "$tmp/run_ok.cfg" --frames 0.001
grep -q 'ok_frames.h5:/frames/000003/markers/X' "$tmp/ok.xdmf" && grep -q 'TopologyType="Polyline"' "$tmp/ok.xdmf" &&
  echo "ok:   ibvalve run --frames: XDMF of markers and springs" || { echo "FAIL: run --frames: XDMF"; fails=$((fails+1)); }
# every shell script of the repository parses as a whole (sh -n: --help below reads only its start),
# prints its usage (its opening comment) for --help and runs nothing
for s in tools/*.sh paper/*.sh verify/*.sh tests/*.sh convergence/*.sh; do
  sh -n "$s" 2> "$tmp/syntax.txt" || { echo "FAIL: $s does not parse: $(cat "$tmp/syntax.txt")"; fails=$((fails+1)); }
  out=$(sh "$s" --help 2>&1); st=$?
  name=$(basename "$s")
  case $out in "$name "*|"$name:"*) [ "$st" -eq 0 ] && continue ;; esac
  echo "FAIL: $s --help -> status $st: $(printf '%s' "$out" | head -n 2)"; fails=$((fails+1))
done
echo "ok:   every shell script parses and has --help"
[ "$fails" -eq 0 ] || { echo "cli: $fails failures"; exit 1; }
echo "cli: all passed"
