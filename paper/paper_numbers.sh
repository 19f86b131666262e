#!/bin/sh
# paper_numbers.sh VALUES NUMBERS INPUTS N OUT_TSV OUT_TEX [BEATS_TSV [FSI_N [FSI_DATA]]]
#
# The side-by-side table of the paper's numbers and ours.
#   VALUES    paper/paper_values.tsv: key, quantity, the paper's value as printed, unit, cmd, note,
#             ours (figure rows: our figure and the kept cases it draws)
#   NUMBERS   numbers.tsv of `ibvalve design --N N --data DIR` (key value unit what)
#   INPUTS    paper-inputs.dat of build/verify/paper_inputs (lambda fit, Windkessel recipe)
#   BEATS_TSV optional: a run's PREFIX_beats.tsv (`ibvalve analyze PREFIX_bc.dat`); fills the
#             fsi: rows with the range over the full beats k >= 1. Without it they read "not yet run".
#   FSI_DATA  optional: the folder of kept runs (convergence/data, tools/keep_run.sh); fills the
#             fsi@CASE: rows from CASE/CASE_beats.tsv (the range over the full beats k >= 1, the
#             relative difference of the last one: the paper's value there is a single target) and
#             the fig: rows from each case's PROVENANCE (which cases are kept, done or partial).
# Writes OUT_TSV (quantity, paper, ibvalve, relative difference, N, command, status, note) and
# OUT_TEX (a longtable). status: "as printed" when ours rounds to the paper's printed digits,
# "differs" otherwise (the note says why), "in range"/"outside" for the FSI ranges; a figure row
# "drawn" (every case it needs kept and done), "drawn, partial runs", "partly run" (some
# cases kept) or "not yet run"; a slice figure counts a case only with its slices kept.
case ${1:-} in -h|--help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;; esac # the comment above
set -u
values=$1 numbers=$2 inputs=$3 N=$4 out=$5 tex=$6 beats=${7:-} fsiN=${8:--} fsidata=${9:-}
[ -n "$beats" ] && [ ! -r "$beats" ] && { echo "paper_numbers: cannot read $beats" >&2; exit 2; }
[ -n "$fsidata" ] && [ ! -d "$fsidata" ] && { echo "paper_numbers: no folder $fsidata" >&2; exit 2; }
awk -F'\t' -v OFS='\t' -v N="$N" -v out="$out" -v beats="$beats" -v fsiN="$fsiN" -v tex="$tex" -v data="$fsidata" '
function tol(s,   m, e, p, d) {           # half a unit of the last printed digit
  m = s; e = 0
  if (index(s, "e")) { split(s, p, "e"); m = p[1]; e = p[2] + 0 }
  d = index(m, ".") ? length(m) - index(m, ".") : 0
  return 0.5 * 10 ^ (e - d)
}
# the range over the full beats k >= 1 of column col of the beats file of a kept case, and its last
# beat value: "lo hi last" ("" when the case or the column is missing or has no such beat)
function case_beats(c, col,   f, line, a, n, i, j, x, lo, hi, last, nb) {
  if (data == "") return ""
  f = data "/" c "/" c "_beats.tsv"; j = 0; nb = 0
  while ((getline line < f) > 0) {
    n = split(line, a, "\t")
    if (a[1] == "beat") { for (i = 1; i <= n; i++) if (a[i] == col) j = i; continue }
    if (j == 0 || a[1] + 0 < 1 || a[3] - a[2] < 0.799) continue   # full beats after the first
    x = a[j] + 0; if (!nb || x < lo) lo = x; if (!nb || x > hi) hi = x; last = x; nb++
  }
  close(f)
  return nb ? lo " " hi " " last : ""
}
# "STATUS|TEXT" of a kept case from its PROVENANCE: done/partial, grid, N, time reached
function case_prov(c,   f, line, st, grid, nn, t) {   # also sets prov_N
  prov_N = "-"; if (data == "") return ""
  f = data "/" c "/PROVENANCE"; st = ""
  while ((getline line < f) > 0) {
    if (line ~ /^status:/) { st = line; sub(/^status: */, "", st); sub(/,.*/, "", st)
                             t = line; sub(/.*t reached /, "", t); sub(/ s of.*/, "", t) }
    if (line ~ /^valve:/) { nn = line; sub(/.*N = /, "", nn); sub(/;.*/, "", nn)
                            grid = line; sub(/.*grid /, "", grid); sub(/ cells.*/, "", grid) }
  }
  close(f)
  prov_N = nn
  if (st == "") return ""
  return st "|" c " (" grid ", N = " nn (st == "done" ? ", done" : sprintf(", partial to %.3g s", t)) ")"
}
function texesc(s) { gsub(/\\/, "\\textbackslash ", s); gsub(/[_%#&$]/, "\\\\&", s); gsub(/\^/, "\\^{}", s);
                     gsub(/~/, "\\~{}", s); gsub(/[<>|]/, "\\ensuremath{&}", s); gsub(/\+-/, "\\ensuremath{\\pm}", s)
                     while (match(s, /"[^"]*"/)) s = substr(s, 1, RSTART - 1) "``" substr(s, RSTART + 1, RLENGTH - 2) "\047\047" substr(s, RSTART + RLENGTH)
                     gsub(/--/, "-{}-", s)  # an option, not an en dash
                     while (match(s, /\\\^\{\}-?[0-9]+/)) s = substr(s, 1, RSTART - 1) "$^{" substr(s, RSTART + 4, RLENGTH - 4) "}$" substr(s, RSTART + RLENGTH)
                     return s }  # OT1 would print < > as inverted marks, " as a closing quote; powers of units raised
FILENAME == ARGV[1] && FNR > 1 && !/^#/ { v[$1] = $2; next }
FILENAME == ARGV[2] && !/^#/ { v[$1] = $2; next }
FILENAME == ARGV[3] && FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
FILENAME == ARGV[3] { if ($1 + 0 >= 1 && $(col["t_end"]) - $(col["t_start"]) >= 0.799) for (c in col) { x = $(col[c]) + 0
                        if (!(c in lo) || x < lo[c]) lo[c] = x; if (!(c in hi) || x > hi[c]) hi[c] = x } ; nb++; next }
FILENAME == ARGV[4] && /^#/ { next }
FILENAME == ARGV[4] && $1 == "key" { print "quantity", "paper", "ibvalve", "relative difference", "N", "command",
                                     "status", "note" > out; next }
FILENAME == ARGV[4] {
  key = $1; q = $2; paper = $3; unit = $4; cmd = $5; note = $6
  u = unit == "1" || unit == "-" ? "" : " " unit
  if (cmd == "design") { how = "ibvalve design --N " N " --data DIR"; n = N }
  else if (cmd == "inputs") { how = "build/verify/paper_inputs"; n = "-" }
  else { how = "ibvalve analyze PREFIX_bc.dat"; n = fsiN }
  if (cmd == "fsi") {
    c = key; sub(/^fsi:/, "", c); sub(/^fig:/, "", c)
    if (key ~ /^fsi@/) {                      # fsi@CASE:COLUMN, a kept case against a printed target
      cs = key; sub(/^fsi@/, "", cs); ccol = cs; sub(/:.*/, "", cs); sub(/^[^:]*:/, "", ccol)
      r = case_beats(cs, ccol); n = case_prov(cs) == "" ? "-" : prov_N; how = "ibvalve analyze " cs "_bc.dat"
      if (r == "") { ours = "not yet run"; st = "not yet run"; rel = "-" }
      else { split(r, b, " "); ours = sprintf("%.4g-%.4g", b[1], b[2]); p = paper + 0
             rel = sprintf("%+.2e", b[3] / p - 1)
             st = (b[3] - p <= tol(paper) * (1 + 1e-9) && p - b[3] <= tol(paper) * (1 + 1e-9)) ? "as printed" : "differs" }
    } else if (key ~ /^fig:/ && data != "") { # our figure and the cases it draws
      nf = split($7, fc, " "); ours = fc[1] ":"; nk = 0; ndone = 0
      slices = fc[1] ~ /^fsi-(slices|diastole|peak)/  # these draw the kept slice frames, the rest the traces
      for (i = 2; i <= nf; i++) { sep = i > 2 ? "; " : " "  # the cases, one after another
        r = case_prov(fc[i]); if (r == "") { ours = ours sep fc[i] " (not run)"; continue }
        split(r, b, "|")
        if (slices && (getline line < (data "/" fc[i] "/slices/slices.gp")) <= 0) { ours = ours sep b[2] " without slices"; continue }
        close(data "/" fc[i] "/slices/slices.gp")
        ours = ours sep b[2]; nk++; if (b[1] == "done") ndone++ }
      st = nk == 0 ? "not yet run" : nk < nf - 1 ? "partly run" : ndone == nk ? "drawn" : "drawn, partial runs"
      rel = "-"; n = "-"; how = "make paper (convergence/data)"
    } else if (key ~ /^fsi:/ && beats != "" && (c in lo)) {
      ours = sprintf("%.4g-%.4g", lo[c], hi[c]); split(paper, pr, "-")
      st = (lo[c] >= pr[1] && hi[c] <= pr[2]) ? "in range" : "outside"; rel = "-"
    } else if (key ~ /^fig:/) { ours = "not yet run"; st = "not yet run"; rel = "-"; n = "-"; how = "ibvalve fsi (fine grid, 3 beats)" }
    else if (key ~ /^fsi:/ && beats != "") { ours = "no full beat k >= 1 yet"; st = "not yet run"; rel = "-" }
    else { ours = "not yet run"; st = "not yet run"; rel = "-" }
  } else if (!(key in v)) { ours = "missing"; st = "missing"; rel = "-" }
  else {
    x = v[key] + 0; p = paper + 0
    ours = sprintf("%.5g", x); rel = p != 0 ? sprintf("%+.2e", x / p - 1) : "-"
    st = (x - p <= tol(paper) * (1 + 1e-9) && p - x <= tol(paper) * (1 + 1e-9)) ? "as printed" : "differs"
  }
  print q u, paper, ours, rel, n, how, st, note > out
  tours = ours; tnote = note                 # a figure row: the cases go to the wide note column
  if (key ~ /^fig:/ && data != "") { tours = fc[1]; tnote = substr(ours, length(fc[1]) + 3) (note != "" ? "; " note : "") }
  # a note longer than a few lines goes below the table (a longtable row cannot break across pages)
  if (length(tnote) > 300) { long[++nl] = texesc(tnote); tnote = "see note " nl " below the table" }
  # a figure row names our figure by its number where the report has it (\figref, ibvalve.tex)
  ttex = key ~ /^fig:/ && data != "" ? "\\figref{" fc[1] "}" : texesc(tours)
  rows[++nr] = texesc(q u) " & " texesc(paper) " & " ttex " & " rel " & " texesc(st) " & " texesc(tnote) " \\\\"
}
END {
  print "\\begin{longtable}{@{}p{4.6cm}llrlp{4.4cm}@{}}\\toprule" > tex
  print "\\caption{The paper'"'"'s numbers (as printed) and ours: the construction at $N = " N "$" \
    (fsiN != "" && fsiN != "-" ? "; the fluid--structure rows from the kept runs at $N = " fsiN "$ (Section~\\ref{sec:fsi})" : "") \
    ".}\\label{tab:numbers}\\\\" > tex
  hdr = "quantity & paper & ibvalve & rel.\\ diff. & status & why it differs / note\\\\ \\midrule"
  print hdr "\\endfirsthead" > tex
  # the label only in the first head: \endhead repeats on every page (a label there is defined twice)
  print "\\caption[]{The paper'"'"'s numbers and ours (continued).}\\\\" > tex
  print hdr "\\endhead" > tex
  for (i = 1; i <= nr; i++) print rows[i] > tex
  print "\\bottomrule\\end{longtable}" > tex
  if (nl) {
    print "\\paragraph{Notes to Table~\\ref{tab:numbers}.}" > tex
    for (i = 1; i <= nl; i++) print "\\textbf{" i ".} " long[i] "\\par\\smallskip" > tex
  }
}' "$numbers" "$inputs" "${beats:-/dev/null}" "$values"
