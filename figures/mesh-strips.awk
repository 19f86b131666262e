# mesh-strips.awk : prepare a (j, k) grid file for pm3d so that the paper's every-eighth
# fibre and cross-fibre curves can be drawn as part of the depth-sorted surface.
#
# Input: rows "j k x y z [values...]", a blank line after each row k, '#' comments (the files
# of `ibvalve design --data`). Output: the same surface with one extra grid column inserted a
# fraction f = 0.2 of a cell after each column j = 0, 8, 16, ... (before the last column, when
# that one is a multiple of 8), and likewise one extra row after each row k = 0, 8, 16, ...;
# every column is interpolated linearly ("nan" stays nan), and a last column is appended: 1
# where the cell that starts at the point is one of those thin cells, 0 elsewhere. Drawn with
# `corners2color c1`, the flagged cells are thin strips along the every-eighth curves, sorted
# with the rest of the surface by `set pm3d depthorder`, so they are hidden exactly where the
# surface hides them and visible everywhere else. Used by figures/aortic-*.gp only.
BEGIN { f = 0.2; nk = 0; nj = 0; cur = 0 }
/^#/ { next }
NF == 0 { if (cur > 0) { nk++; cur = 0 } next }
{
  for (c = 1; c <= NF; c++) v[nk, cur, c] = $c
  nc = NF; cur++; if (cur > nj) nj = cur
}
END {
  if (cur > 0) nk++
  # refined positions along one direction: index a, b and weight w; flag for the cell after it
  nr = refine(nj, cj, cb, cw, cf)
  ns = refine(nk, rj, rb, rw, rf)
  for (s = 0; s < ns; s++) {
    for (r = 0; r < nr; r++) {
      line = ""
      for (c = 1; c <= nc; c++) {
        x = bilerp(rj[s], rb[s], rw[s], cj[r], cb[r], cw[r], c)
        line = line (c > 1 ? " " : "") x
      }
      print line, ((cf[r] || rf[s]) ? 1 : 0)
    }
    print ""
  }
}
function refine(n, ia, ib, iw, fl,    i, m) {
  m = 0
  for (i = 0; i < n; i++) {
    if (i == n - 1 && i % 8 == 0 && i > 0) { ia[m] = i - 1; ib[m] = i; iw[m] = 1 - f; fl[m] = 1; m++ }
    ia[m] = i; ib[m] = i; iw[m] = 0; fl[m] = (i % 8 == 0 && i < n - 1); m++
    if (i % 8 == 0 && i < n - 1) { ia[m] = i; ib[m] = i + 1; iw[m] = f; fl[m] = 0; m++ }
  }
  return m
}
function lerp(a, b, w) {
  if (a == "nan" || b == "nan") return "nan"
  return w == 0 ? a : sprintf("%.8g", (1 - w) * a + w * b)
}
function bilerp(k0, k1, wk, j0, j1, wj, c,    p, q) {
  p = lerp(v[k0, j0, c], v[k0, j1, c], wj)
  q = lerp(v[k1, j0, c], v[k1, j1, c], wj)
  return wk == 0 ? p : lerp(p, q, wk)
}
