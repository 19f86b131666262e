#!/bin/sh
# paper_numbers.sh VALUES NUMBERS INPUTS N OUT_TSV OUT_TEX [BEATS_TSV [FSI_N]]
#
# The side-by-side table of the paper's numbers and ours.
#   VALUES    paper/paper_values.tsv: key, quantity, the paper's value as printed, unit, cmd, note
#   NUMBERS   numbers.tsv of `ibvalve design --N N --data DIR` (key value unit what)
#   INPUTS    paper-inputs.dat of build/verify/paper_inputs (lambda fit, Windkessel recipe)
#   BEATS_TSV optional: a run's PREFIX_beats.tsv (`ibvalve analyze PREFIX_bc.dat`); fills the
#             fsi: rows with the range over the full beats k >= 1. Without it they read "not yet run".
# Writes OUT_TSV (quantity, paper, ibvalve, relative difference, N, command, status, note) and
# OUT_TEX (a longtable). status: "as printed" when ours rounds to the paper's printed digits,
# "differs" otherwise (the note says why), "in range"/"outside" for the FSI ranges.
set -u
values=$1 numbers=$2 inputs=$3 N=$4 out=$5 tex=$6 beats=${7:-} fsiN=${8:--}
[ -n "$beats" ] && [ ! -r "$beats" ] && { echo "paper_numbers: cannot read $beats" >&2; exit 2; }
awk -F'\t' -v OFS='\t' -v N="$N" -v out="$out" -v beats="$beats" -v fsiN="$fsiN" -v tex="$tex" '
function tol(s,   m, e, p, d) {           # half a unit of the last printed digit
  m = s; e = 0
  if (index(s, "e")) { split(s, p, "e"); m = p[1]; e = p[2] + 0 }
  d = index(m, ".") ? length(m) - index(m, ".") : 0
  return 0.5 * 10 ^ (e - d)
}
function texesc(s) { gsub(/\\/, "\\textbackslash ", s); gsub(/[_%#&$]/, "\\\\&", s); gsub(/\^/, "\\^{}", s);
                     gsub(/~/, "\\~{}", s); return s }
FILENAME == ARGV[1] && FNR > 1 && !/^#/ { v[$1] = $2; next }
FILENAME == ARGV[2] && !/^#/ { v[$1] = $2; next }
FILENAME == ARGV[3] && FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
FILENAME == ARGV[3] { if ($1 + 0 >= 1) for (c in col) { x = $(col[c]) + 0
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
    if (key ~ /^fsi:/ && beats != "" && (c in lo)) {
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
  rows[++nr] = texesc(q u) " & " texesc(paper) " & " texesc(ours) " & " rel " & " texesc(st) " & " texesc(note) " \\\\"
}
END {
  print "\\begin{longtable}{@{}p{4.6cm}llrlp{5.2cm}@{}}\\toprule" > tex
  print "\\caption{The paper'"'"'s numbers (as printed) and ours, $N = " N "$.}\\label{tab:numbers}\\\\" > tex
  hdr = "quantity & paper & ibvalve & rel.\\ diff. & status & why it differs / note\\\\ \\midrule"
  print hdr "\\endfirsthead" > tex
  # the label only in the first head: \endhead repeats on every page (a label there is defined twice)
  print "\\caption[]{The paper'"'"'s numbers and ours (continued).}\\\\" > tex
  print hdr "\\endhead" > tex
  for (i = 1; i <= nr; i++) print rows[i] > tex
  print "\\bottomrule\\end{longtable}" > tex
}' "$numbers" "$inputs" "${beats:-/dev/null}" "$values"
