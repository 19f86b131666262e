#!/bin/sh
# make_paper.sh : rebuild every figure and table of paper/ibvalve.tex from source.
#
#   1. run the verification suite (SCALE=ci unless SCALE=full is set), which
#      writes verify/results/*.dat and summary.tsv, and the benchmarks
#      (PAPER_QUICK=1 skips this step and uses what verify/results holds);
#   2. the lambda fit and the Windkessel recipe (build/verify/paper_inputs);
#   3. design the standard valve at the paper's N = 384, draw it and write
#      its figure data and numbers (paper/build/design384);
#   4. the side-by-side table of the paper's numbers and ours
#      (paper/paper_numbers.sh -> verify/results/paper_numbers.tsv); with
#      FSI_BEATS=PREFIX_beats.tsv (from `ibvalve analyze PREFIX_bc.dat`) the
#      FSI rows are filled from that run, FSI_N names its resolution; by
#      default from the kept run of the paper's case (convergence/data/normal,
#      else the partial normal1: the paper's coarse case, N = 192, 48x48x96);
#   4b. the kept fluid-structure runs (convergence/data/CASE, tools/keep_run.sh;
#      never re-run here, `make fsi-case` does): for each, its trace figure
#      (figures/fsi-trace.gp) and slice views (figures/fsi-slices.gp) with the
#      case, N, grid and how far it got in the caption, and the table of sealing
#      and opening metrics of all of them (tools/fsi_metrics.sh --all);
#   5. run every figures/*.gp with gnuplot (results='verify/results',
#      out='figures/out'); the first line '# caption: ...' is its caption;
#      the paper's figures (paper_figures below) lead, the rest follow;
#   6. turn summary.tsv and bench.tsv into LaTeX tables;
#   7. pdflatex twice -> paper/ibvalve.pdf.
# A failing verification case does not stop the paper: it shows as FAIL in
# the summary table, and the script exits non-zero at the end.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
cd "$(dirname "$0")/.."
results=verify/results out=figures/out build=paper/build
mkdir -p "$out" "$build"
status=0
t0=$(date +%s)
if [ "${PAPER_QUICK:-0}" = 1 ]; then
  echo "make_paper: PAPER_QUICK=1, using the verification results already in $results"
  mkdir -p "$results"; [ -f "$results/summary.tsv" ] || printf 'case\tquantity\tmeasured\tbound\tstatus\twall_s\n' > "$results/summary.tsv"
else
  make verify SCALE="${SCALE:-ci}" || { echo "make_paper: verification reported failures (see the summary table)"; status=1; }
  make bench || { echo "make_paper: benchmarks failed"; status=1; }
fi
# paper_inputs appends its rows (cases lambda-fit, windkessel-recipe) to summary.tsv: drop those
# of an earlier build first, so that a second make paper (or PAPER_QUICK=1) lists them once
awk -F'\t' '$1 != "lambda-fit" && $1 != "windkessel-recipe"' "$results/summary.tsv" > "$build/summary.tmp" &&
  mv "$build/summary.tmp" "$results/summary.tsv"
make -s build/verify/paper_inputs && build/verify/paper_inputs > "$build/paper_inputs.txt" ||
  { echo "make_paper: lambda fit / Windkessel recipe failed"; status=1; }
cp "$results/summary.tsv" "$build/summary.tsv" 2>/dev/null
bin/ibvalve design --N 384 --out "$build/valve_N384.h5" --png "$out/loaded_N384.png" --data "$build/design384" \
  > "$build/design_N384.txt" ||
  { echo "make_paper: design at N = 384 failed"; status=1; }
# the FSI rows: the paper's case only (the standard valve, N = 192, 48x48x96, normal load)
fsi_data=convergence/data
if [ -z "${FSI_BEATS:-}" ]; then
  for c in normal normal1; do
    if [ -f "$fsi_data/$c/${c}_beats.tsv" ]; then
      FSI_BEATS=$fsi_data/$c/${c}_beats.tsv
      FSI_N=$(sed -n 's/^valve: *N = \([0-9]*\);.*/\1/p' "$fsi_data/$c/PROVENANCE"); break
    fi
  done
fi
sh paper/paper_numbers.sh paper/paper_values.tsv "$build/design384/numbers.tsv" "$results/paper-inputs.dat" 384 \
  "$results/paper_numbers.tsv" "$build/paper_numbers.tex" "${FSI_BEATS:-}" "${FSI_N:--}" "$fsi_data" ||
  { echo "make_paper: side-by-side table failed"; status=1; }

# error against run time: one block per series, for figures/error-vs-time.gp; a case that runs two
# series (two schemes or kernels, in the order its table lists them) gets a new block where the
# resolution turns back, titled CASE#1, CASE#2. Left out: the rows that are not errors (stiff-stability records the
# ratio of its measured to its estimated step limit, valve-closure a regurgitation ratio).
cases=$(tail -n +2 "$results/error_time.tsv" 2>/dev/null | cut -f1 | awk '!seen[$0]++' |
  grep -v -x -e stiff-stability -e valve-closure | tr '\n' ' ')
: > "$results/error_time_blocks.dat"
series=  # one title per block: the case, or CASE#1, CASE#2 for the series of a case that has two
for c in $cases; do
  k=$(awk -F'\t' -v c="$c" -v out="$results/error_time_blocks.dat" '$1 == c { r = $2 + 0
      if (n >= 2 && (r - p) * dir <= 0) { printf "\n\n" >> out; n = 0; s++ }
      else if (n == 1) { if (r == p) { printf "\n\n" >> out; n = 0; s++ } else dir = r > p ? 1 : -1 }
      print $2, $3, $4 >> out; p = r; n++ } END { printf "\n\n" >> out; print s + 1 }' "$results/error_time.tsv")
  if [ "$k" -eq 1 ]; then series="$series $c"; else j=1; while [ "$j" -le "$k" ]; do series="$series $c#$j"; j=$((j + 1)); done; fi
done

# the kept FSI runs: figures and the metrics table (fsi_runs.tex); nothing is simulated here
: > "$build/fsi_runs.tex"
fsi_cases=
for d in "$fsi_data"/*/; do  # a kept FSI run has a trace (static_load, the runs without fluid, has none)
  [ -f "$d/PROVENANCE" ] && ls "$d"/*_bc.dat > /dev/null 2>&1 && fsi_cases="$fsi_cases $(basename "$d")"
done
# a kept run's status line (PROVENANCE), the time it reached rounded to the millisecond
run_status() {
  sed -n 's/^status: *//p' "$1" | awk '{ if (match($0, /t reached [0-9.]+ s/)) {
      t = substr($0, RSTART + 10, RLENGTH - 12) + 0
      $0 = substr($0, 1, RSTART - 1) sprintf("t reached %.3f s", t) substr($0, RSTART + RLENGTH) }
    sub(/ of \? s/, " (its end time not recorded)"); print }'
}
# the paper's case first, the others in alphabetical order
case " $fsi_cases " in *" normal "*) fsi_cases="normal $(printf '%s\n' $fsi_cases | grep -v -x normal | tr '\n' ' ')" ;; esac
for c in $fsi_cases; do
  d=$fsi_data/$c; prov=$d/PROVENANCE
  valve=$(sed -n 's/^valve: *//p' "$prov"); st=$(run_status "$prov")
  note=$(sed -n 's/^note: *//p' "$prov" | sed 's/\.$//')
  desc="Kept run \\texttt{$(printf '%s' "$c" | sed 's/_/\\_/g')}: $(printf '%s' "$valve; $st.${note:+ Note: $note.}" | sed -e 's/[$&#_%]/\\&/g' \
      -e 's/\^/\\^{}/g' -e 's/~/$\\sim$/g' -e 's/[<>|]/$&$/g')"  # the run's own words, as text
  bc=$(ls "$d"/*_bc.dat | head -n 1)
  ttl=$(printf '%s' "$c: $valve; $st" | tr -d "'")
  if gnuplot -e "bc='$bc'; out='$out'; name='fsi-trace-$c'; title='$ttl'" figures/fsi-trace.gp; then
    printf '\\begin{figure}[htbp]\\centering\\includegraphics[width=\\textwidth]{../../%s/fsi-trace-%s.pdf}\\caption{%s %s}\\label{fig:fsi-trace-%s}\\end{figure}\n' \
      "$out" "$c" "$(sed -n '1s/^# caption: //p' figures/fsi-trace.gp)" "$desc" "$c" >> "$build/fsi_runs.tex"
  else echo "make_paper: figure fsi-trace for $c failed"; status=1; fi
  if [ -f "$d/slices/slices.gp" ]; then  # on a page turned: 16 panels drawn 10 in wide at their own size
    if gnuplot -e "data='$d/slices'; out='$out'; name='fsi-slices-$c'; title='$ttl'" figures/fsi-slices.gp; then
      printf '\\begin{landscape}\\begin{figure}[htbp]\\centering\\includegraphics[width=\\linewidth]{../../%s/fsi-slices-%s.pdf}\\caption{%s %s %s}\\label{fig:fsi-slices-%s}\\end{figure}\\end{landscape}\n' \
        "$out" "$c" "$(sed -n '1s/^# caption: //p' figures/fsi-slices.gp)" "$desc" "$(sed -n 's/^slices: *\(.*\)/Frames: \1./p' "$prov" | sed -e 's/^Frames: beat \([0-9]*\)/Frames: beat \1 (counted from 0)/' -e 's/_/\\_/g')" "$c" >> "$build/fsi_runs.tex"
    else echo "make_paper: figure fsi-slices for $c failed"; status=1; fi
  fi
  # each run's figures on their own page(s): LaTeX holds at most 18 floats waiting for a page
  printf '%s\n' '\clearpage' >> "$build/fsi_runs.tex"
done
# the runs side by side (figures/fsi-compare.gp): the loads, the grids, the laws, the shapes;
# a group is drawn once two of its runs are kept
for group in "loads:normal hypotensive hypertensive" "grids:normal fine" \
             "laws:normal linear half_rate double_rate low_strain high_strain" \
             "shapes:normal minus2mm_free_edge plus2mm_free_edge minus2mm_height plus2mm_height" \
             "lowload:hypotensive linear_hypotensive half_rate_hypotensive double_rate_hypotensive" \
             "highload:hypertensive linear_hypertensive half_rate_hypertensive double_rate_hypertensive" \
             "roundoff:normal normal_fused" \
             "kernel:normal normal_ib3 half_rate half_rate_ib3 minus2mm_free_edge minus2mm_free_edge_ib3"; do
  g=${group%%:*} members=${group#*:} n=0
  for c in $members; do [ -f "$fsi_data/$c/PROVENANCE" ] && n=$((n + 1)); done
  [ "$n" -ge 2 ] || continue
  # each run drawn: its N, grid and how far it got (as in the runs' own captions)
  runs=
  for c in $members; do
    [ -f "$fsi_data/$c/PROVENANCE" ] || continue
    runs="$runs${runs:+; }$c: $(sed -n 's/^valve: *N = \([0-9?]*\); grid \([0-9x?]*\) cells.*/N = \1, \2/p' "$fsi_data/$c/PROVENANCE"), $(run_status \
      "$fsi_data/$c/PROVENANCE" | sed 's/^\([a-z]*\), t reached \([0-9.]*\) s.*/\1 to t = \2 s/')"
  done
  case $g in roundoff) runs="$runs. The two runs differ only in the rounding of the interpolation sums and lie on top of each other (the second hides the first)" ;; esac
  if gnuplot -e "data='$fsi_data'; cases='$members'; out='$out'; name='fsi-compare-$g'; title='$g: $members'" figures/fsi-compare.gp; then
    printf '\\begin{figure}[htbp]\\centering\\includegraphics[width=\\textwidth]{../../%s/fsi-compare-%s.pdf}\\caption{%s (%s: %s.)}\\label{fig:fsi-compare-%s}\\end{figure}\n' \
      "$out" "$g" "$(sed -n '1s/^# caption: //p' figures/fsi-compare.gp)" "$g" "$(printf '%s' "$runs" | sed 's/_/\\_/g')" "$g" >> "$build/fsi_runs.tex"
  else echo "make_paper: figure fsi-compare for $g failed"; status=1; fi
done
# the paper's eight models at peak flow (figures/fsi-peak.gp), once two have slices kept
n=0
for c in normal linear half_rate double_rate minus2mm_free_edge plus2mm_free_edge minus2mm_height plus2mm_height; do
  [ -f "$fsi_data/$c/slices/slices.gp" ] && n=$((n + 1))
done
if [ "$n" -ge 2 ]; then
  if gnuplot -e "data='$fsi_data'; out='$out'" figures/fsi-peak.gp; then
    printf '\\begin{figure}[htbp]\\centering\\includegraphics[width=\\textwidth]{../../%s/fsi-peak.pdf}\\caption{%s}\\label{fig:fsi-peak}\\end{figure}\n' \
      "$out" "$(sed -n '1s/^# caption: //p' figures/fsi-peak.gp)" >> "$build/fsi_runs.tex"
  else echo "make_paper: figure fsi-peak failed"; status=1; fi
fi
# side views in diastole (panel 0, "closed", of each run's last kept beat, one colour scale),
# drawn once two of the cases have slices: diastole_figure NAME 'CASES' CAPTION_START CAPTION_END
diastole_figure() {
  # (its own variable names: $cases and $series are the error-against-time lists of the figures below)
  dname=$1 dcases=$2 n=0
  for c in $dcases; do [ -f "$fsi_data/$c/slices/slices.gp" ] && n=$((n + 1)); done
  [ "$n" -ge 2 ] || return 0
  if gnuplot -e "data='$fsi_data'; cases='$dcases'; peak=0; name='$dname'; out='$out'" figures/fsi-peak.gp; then
    printf '\\begin{figure}[htbp]\\centering\\includegraphics[width=0.8\\textwidth]{../../%s/%s.pdf}\\caption{%s, side by side: z-velocity w on the plane x = 0 (side view) at the frame \\emph{closed} (mid-diastole) of each run'"'"'s last kept beat, with the leaflets'"'"' cut by the plane (black); one colour scale. %s}\\label{fig:%s}\\end{figure}\n' \
      "$out" "$dname" "$3" "$4" "$dname" >> "$build/fsi_runs.tex"
  else echo "make_paper: figure $dname failed"; status=1; fi
}
diastole_figure fsi-diastole 'hypotensive normal hypertensive' 'The valve under the three loads in diastole' \
  'The paper shows the same view in the third beat and reports slightly less curvature at low and slightly more at high pressure.'
diastole_figure fsi-diastole-laws-low 'hypotensive linear_hypotensive half_rate_hypotensive double_rate_hypotensive' \
  'The standard, linear, half-rate and double-rate laws under the hypotensive load in diastole' \
  'The paper reports that its linear and half-rate valves regurgitate at this load and that its double-rate valve functions well.'
diastole_figure fsi-diastole-laws-high 'hypertensive linear_hypertensive' \
  'The standard and linear laws under the hypertensive load in diastole' \
  'The paper reports that its linear valve prolapses at this load (the prolapse column of the metrics table measures it).'
if [ -n "$fsi_cases" ]; then
  printf '%s\n' '\clearpage' >> "$build/fsi_runs.tex"  # the comparison figures placed before the table
  sh tools/fsi_metrics.sh --all "$fsi_data" > "$results/fsi_metrics.tsv"
  {
    printf '%s\n' '\begin{landscape}{\scriptsize\setlength\tabcolsep{2pt}\setlength\LTcapwidth{\linewidth}\begin{longtable}{@{}llllrrrrrrrrrrrr@{}}\caption{Sealing and opening metrics of the kept runs, per beat (tools/fsi\_metrics.sh; partial: the beat was cut short). $t_c$ closure time; $V_{rev} = V_{close} + V_{leak}$ reverse volume split into the closing jet and the leak after closure; $\overline{\Delta P}$ the mean $P_{lv} - P_{ao}$ over the ejection (the stretch around the peak where $Q$ exceeds 5\,\% of it; it can be negative where the bellies of a prolapsed valve, springing back, push fluid forward before the valve opens); $A_o$ the geometric orifice area at the frame of peak flow and its open fraction; $A_{min}$ the smallest over the beat (the coaptation gap the IB method keeps, a measure of resolution); slack the free-edge length over the straight path from commissure to the centre and back, less 1, in mid-diastole (0.1--0.5 s into the beat); prol.\ the largest prolapse depth of the beat, the lowest point of the annulus less the lowest of the leaflets (cm; $> 0$: a belly below the annulus).}\label{tab:fsi-metrics}\\'
    hdr='case & N & grid & beat & $t_c$ (s) & $V_{rev}$ (ml) & $V_{close}$ (ml) & $V_{leak}$ (ml) & $Q_{peak}$ (ml/s) & $\overline{\Delta P}$ (mmHg) & net (ml) & $A_o$ (cm$^2$) & open & $A_{min}$ (cm$^2$) & slack & prol.\ (cm)\\ \midrule'
    printf '%s\n' "\\toprule $hdr\\endfirsthead" "\\caption[]{Sealing and opening metrics of the kept runs (continued).}\\\\" "\\toprule $hdr\\endhead"
    tail -n +2 "$results/fsi_metrics.tsv" | awk -F'\t' '{ c = $1; gsub(/_/, "\\_", c); b = $5 ($6 == 1 ? " (partial)" : "")
      printf "%s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s & %s\\\\\n", c, $2, $3, b, $7, $8, $9, $10, $11, $12, $14, $16, $17, $18, $19, $20 }'
    printf '%s\n' '\bottomrule\end{longtable}}\end{landscape}'  # 16 columns: the page turned (pdflscape)
    # the per-beat table of every kept run (ibvalve analyze: CASE_beats.tsv, partial from _beats_detail.tsv)
    hdr='case & beat & from & to & $P_{ao}^{min}$ & $P_{ao}^{max}$ & $\overline{P}_{ao}$ & $P_{lv}^{max}$ & $Q_{peak}$ & fwd & rev & net & RF\\ \midrule'
    printf '%s\n' '{\footnotesize\setlength\tabcolsep{3pt}\begin{longtable}{@{}llrrrrrrrrrrr@{}}\caption{Pressures and volumes of the kept runs, per beat, as \texttt{ibvalve analyze} writes them (\texttt{CASE\_beats.tsv}; partial: the run covers only part of the beat): the beat from and to (s), the aortic pressure'"'"'s minimum, maximum and mean and the ventricular maximum (mmHg), the peak flow (ml/s), the forward, reverse and net volumes (ml) and the regurgitant fraction RF, reverse over forward.}\label{tab:fsi-beats}\\' \
      "\\toprule $hdr\\endfirsthead" "\\caption[]{Pressures and volumes of the kept runs (continued).}\\\\" "\\toprule $hdr\\endhead"
    for c in $fsi_cases; do
      bt=$fsi_data/$c/${c}_beats.tsv bd=$fsi_data/$c/${c}_beats_detail.tsv
      [ -f "$bt" ] || continue
      awk -F'\t' -v c="$c" 'FILENAME == ARGV[1] && FNR > 1 { part[$1] = $2; next }
        FILENAME == ARGV[2] && FNR > 1 && $3 - $2 >= 0.008 {  # not the sliver of a last row past k T
          n = c; gsub(/_/, "\\_", n)
          printf "%s & %s%s & %.3f & %.3f & %.1f & %.1f & %.1f & %.1f & %.1f & %.2f & %.2f & %.2f & %.3f\\\\\n", n, $1,
            part[$1] == 1 ? " (partial)" : "", $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12 }' "$bd" "$bt"
    done
    printf '%s\n' '\bottomrule\end{longtable}}'
  } >> "$build/fsi_runs.tex"
else
  printf '%s\n' 'No run is kept yet (\texttt{make fsi-case CASE=normal}, then \texttt{make paper}).' >> "$build/fsi_runs.tex"
fi

# figures: the paper's construction figures first (paper_figures.tex), then the verification figures
paper_figures="aortic-annulus aortic-closed aortic-valve-tension aortic-valve-tangent-mod setup-schematic lambda-fit construction"
: > "$build/figures.tex"; : > "$build/paper_figures.tex"; nfig=0
for gp in figures/*.gp; do
  name=$(basename "$gp" .gp)
  dest="$build/figures.tex"
  # the FSI figures are drawn per kept run above; here only while none is kept (their "no data" page)
  case $name in fsi-trace|fsi-slices) [ -z "$fsi_cases" ] || continue ;; fsi-compare|fsi-peak) continue ;; esac
  case " $paper_figures " in *" $name "*) dest="$build/paper_figures.tex" ;; esac
  if gnuplot -e "results='$results'; out='$out'; cases='$series'; design='$build/design384'" "$gp"; then
    caption=$(sed -n '1s/^# caption: //p' "$gp")
    printf '\\begin{figure}[htbp]\\centering\\includegraphics[width=\\textwidth]{../../%s/%s.pdf}\\caption{%s}\\label{fig:%s}\\end{figure}\n' \
      "$out" "$name" "$caption" "$name" >> "$dest"
    # a page break after every sixth verification figure (LaTeX's queue of waiting floats is 18 long)
    [ "$dest" = "$build/figures.tex" ] && nfig=$((nfig + 1)) && [ $((nfig % 6)) -eq 0 ] &&
      printf '%s\n' '\clearpage' >> "$dest"
  else
    echo "make_paper: figure $gp failed"; status=1
  fi
done
# the paper's figures in the paper's order
: > "$build/paper_figures_ordered.tex"
for name in $paper_figures; do grep -F "{fig:$name}" "$build/paper_figures.tex" >> "$build/paper_figures_ordered.tex"; done

# tables: LaTeX-escape underscores, '%', '#', '&' and '<=' style bounds
tex_escape() { sed -e 's/\\/\\textbackslash /g' -e 's/[{}$&#_%]/\\&/g' -e 's/\^/\\^{}/g' -e 's/~/\\~{}/g' \
                   -e 's/<=/\\ensuremath{\\le}/g' -e 's/>=/\\ensuremath{\\ge}/g' -e 's/+-/\\ensuremath{\\pm}/g' \
                   -e 's/</\\ensuremath{<}/g' -e 's/>/\\ensuremath{>}/g' -e 's/|/\\ensuremath{|}/g'; }
{
  printf '%s\n' '\begin{longtable}{@{}p{2.6cm}p{5.4cm}rp{3.9cm}lr@{}}\toprule case & quantity & measured & bound & status & wall (s)\\ \midrule\endhead'
  tail -n +2 "$build/summary.tsv" | tex_escape | awk -F'\t' '{printf "%s & %s & %s & %s & %s & %s\\\\\n",$1,$2,$3,$4,$5,$6}'
  printf '%s\n' '\bottomrule\end{longtable}'
} > "$build/summary.tex"
{
  printf '%s\n' '\begin{longtable}{lrlrr}\toprule benchmark & value & unit & target & ratio\\ \midrule\endhead'
  tail -n +2 "$results/bench.tsv" 2>/dev/null | tex_escape | awk -F'\t' '{printf "%s & %s & %s & %s & %s\\\\\n",$1,$2,$3,$4,$5}'
  printf '%s\n' '\bottomrule\end{longtable}'
} > "$build/bench.tex"
sed -e 's/^/    /' "$build/design_N384.txt" > "$build/design_N384.verb" 2>/dev/null

(cd "$build" && pdflatex -interaction=nonstopmode -halt-on-error ../ibvalve.tex > latex.log &&
                pdflatex -interaction=nonstopmode -halt-on-error ../ibvalve.tex > latex.log) ||
  { echo "make_paper: pdflatex failed, see $build/latex.log"; tail -20 "$build/latex.log"; exit 1; }
cp "$build/ibvalve.pdf" paper/ibvalve.pdf
echo "make_paper: wrote paper/ibvalve.pdf and $results/paper_numbers.tsv in $(( $(date +%s) - t0 )) s"
exit $status
