/* cmd_frames.c -- `ibvalve frames`: plain data for gnuplot from a run's frames file.
 *
 * Reads PREFIX_frames.h5 (layout: cardio/frames.h) and writes into a folder
 *   frames.tsv      the frames used: panel, label, frame, step, t_s, Q_ml_s
 *   side_P.dat      x = 0 slice of panel P: y z w (cm, cm, cm/s), a blank line between rows of z
 *   top_P.dat       z = 0 slice: x y w
 *   side_cut_P.dat  the middle leaflet layer cut by x = 0: segments "y z", blank-line separated
 *   top_cut_P.dat   the same cut by z = 0: "x y"
 *   top_edge_P.dat  the free edge (middle layer, row K-1) seen from above: "x y" per column
 *   slices.gp       gnuplot variables: panels, wmax (the largest |w| of all panels; the figure
 *                   scales its colours to the peak-flow panel's), half_width, z_lo, z_hi,
 *                   label_P, time_P, q_P, and where the middle layer is a grid of N columns
 *                   annulus_z_P (the annulus's lowest z, cm) and prolapse_P (the prolapse
 *                   depth, cm: cardio/orifice.h)
 * The panels are eight times of one beat picked from the frames' Q (ibv_beats_pick_frames,
 * cardio/beats.h; usage_frames says the same), or the frames named with --frames, or every
 * frame (--all, for a movie). */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "args.h"
#include "base/h5util.h"
#include "cardio/beats.h"
#include "cardio/orifice.h"
#include "commands.h"

static void usage_frames(FILE *out) {
  fprintf(out,
          "usage: ibvalve frames PREFIX_frames.h5 [PREFIX_rSTEP_frames.h5 ...] --out DIR [options]\n"
          "\n"
          "Write the slice views of a run's frames (ibvalve fsi --frame-interval) as plain data\n"
          "for gnuplot (figures/fsi-slices.gp): z-velocity on x = 0 and on z = 0 with the leaflets'\n"
          "cut, for eight times of one beat picked from the flow Q of the frames:\n"
          "  closed        (t0 + t_open) / 2          unloading   t_open - (t_open - t0) / 8\n"
          "  opening       t_open                     just open   (t_open + t_peak) / 2\n"
          "  peak flow     t_peak (largest Q)         decelerating (t_peak + t_close) / 2\n"
          "  closing       t_close                    just closed first |Q| < threshold after the\n"
          "                                                       closing back-flow's minimum\n"
          "                                           (\"end of beat\" where the back-flow, |Q| above\n"
          "                                           the threshold, outlasts the beat's frames)\n"
          "with t_open the first frame of the run of Q > 5%% of the peak around t_peak and t_close\n"
          "the first frame after it (Q at or below 5%%),\n"
          "t_peak, t0 the beat's start; each time takes the nearest frame. If Q never opens the\n"
          "valve, eight evenly spaced frames are used (and said so).\n"
          "\n"
          "A run resumed from checkpoints writes one frames file per segment (ibvalve fsi\n"
          "--restart: PREFIX_rSTEP_frames.h5). Give them all, in the order of the run: they are\n"
          "read as one series, numbered from 0, a file's frames from the time the next one\n"
          "starts left out (the segment after a restart holds them).\n"
          "\n"
          "  --out DIR      folder for the data (created)\n"
          "  --beat K       beat K: [K T, (K+1) T) (default 0)\n"
          "  --cycle T      cycle length, s (default 0.8)\n"
          "  --frames LIST  the frames to use instead, comma separated (e.g. 0,5,9)\n"
          "  --all          every frame (for `make movie`)\n"
          "  --list         print the frames (frame step t Q field) and exit\n"
          "  --orifice      print the geometric orifice area of every frame and exit: the free\n"
          "                 edges' polygon (middle layer, row K-1, commissure to commissure)\n"
          "                 projected on z = 0, signed in the annulus's sense (closed: ~0, crossed\n"
          "                 coaptation: < 0; src/cardio/orifice.h), the annulus's projected area\n"
          "                 and their ratio; the free edges' mean length (cm) and their slack, mean\n"
          "                 and largest of the three: length over the straight path commissure ->\n"
          "                 vertex nearest the axis -> commissure, less 1 (0: taut and straight to\n"
          "                 the centre; orifice.h); the prolapse depth: the annulus's lowest z\n"
          "                 less the leaflets' lowest (cm; > 0: a belly below the annulus); with\n"
          "                 --beat-peaks only the frame of largest Q of each beat (the orifice at\n"
          "                 peak flow)\n"
          "  --layer L      the leaflet layer of --orifice: 0 outer, 1 middle (default), 2 inner\n"
          "  -h, --help     this text\n"
          "\n"
          "Exit status: 0 done, 1 a file could not be written, 2 bad input.\n");
}

typedef struct frame_info {
  double t, Q;
  long step;
  int field;
  int src;   /* which of the frames files */
  long name; /* its group /frames/NNNNNN there */
} frame_info;

/* The frames of a run, one file or one per segment (see usage), read as one series. */
enum { MAX_FILES = 64 };
typedef struct frame_series {
  int nfiles;
  const char *path[MAX_FILES];
  hid_t file[MAX_FILES], fg[MAX_FILES];
} frame_series;

/* Frame i's group (H5Gclose it), or < 0. */
static hid_t frame_group(const frame_series *fs, const frame_info *fi, long i) {
  char name[32];
  snprintf(name, sizeof name, "%06ld", fi[i].name);
  return H5Gopen2(fs->fg[fi[i].src], name, H5P_DEFAULT);
}

static void series_close(frame_series *fs) {
  for (int f = 0; f < fs->nfiles; f++) {
    if (fs->fg[f] >= 0) H5Gclose(fs->fg[f]);
    if (fs->file[f] >= 0) H5Fclose(fs->file[f]);
  }
}

static double attr_d(hid_t g, const char *name) {
  double v = NAN;
  hid_t a = H5Aopen(g, name, H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
  }
  return v;
}


static double *read_d(hid_t loc, const char *name, int rank, hsize_t *d) {
  return ibv_h5_read_dataset(loc, name, H5T_NATIVE_DOUBLE, sizeof(double), rank, d);
}

/* Segments of the quads' cut by the plane x[a] = 0, written as the two other coordinates. */
static void write_cut(FILE *o, const double *X, const int *quad, size_t nq, size_t first, size_t last, int a) {
  int b0 = a == 0 ? 1 : 0, b1 = a == 2 ? 1 : 2;
  for (size_t q = 0; q < nq; q++) {
    const int *c = quad + 4 * q;
    if ((size_t)c[0] < first || (size_t)c[0] >= last) continue;
    double pts[4][2];
    int np = 0;
    for (int e = 0; e < 4 && np < 4; e++) {
      const double *A = X + 3 * c[e], *B = X + 3 * c[(e + 1) % 4];
      double sa = A[a], sb = B[a];
      if ((sa < 0) == (sb < 0) || sa == sb) continue;
      double s = sa / (sa - sb);
      pts[np][0] = A[b0] + s * (B[b0] - A[b0]);
      pts[np][1] = A[b1] + s * (B[b1] - A[b1]);
      np++;
    }
    for (int p = 0; p + 1 < np; p += 2)
      fprintf(o, "%.6f %.6f\n%.6f %.6f\n\n", pts[p][0], pts[p][1], pts[p + 1][0], pts[p + 1][1]);
  }
}

static int read_int_attr(hid_t file, const char *obj, const char *name, int *v) {
  hid_t g = H5Oexists_by_name(file, obj, H5P_DEFAULT) > 0 ? H5Gopen2(file, obj, H5P_DEFAULT) : -1;
  hid_t at = g >= 0 ? H5Aopen(g, name, H5P_DEFAULT) : -1;
  int bad = at < 0 || H5Aread(at, H5T_NATIVE_INT, v) < 0;
  if (at >= 0) H5Aclose(at);
  if (g >= 0) H5Gclose(g);
  return bad;
}

/* --orifice: the orifice area (orifice.h) of the middle layer of every frame, or (cycle > 0)
 * of the frame of largest Q in each beat [b cycle, (b + 1) cycle). */
static int print_orifice(const frame_series *fs, const frame_info *fi, long n, double cycle, int lay) {
  hid_t file = fs->file[0];
  const char *path = fs->path[0];
  int N = 0, K = 0;
  hsize_t d[2];
  int *layer = NULL;
  if (read_int_attr(file, "mesh/leaflet", "N", &N) || read_int_attr(file, "mesh/leaflet", "K", &K) ||
      !(layer = ibv_h5_read_dataset(file, "mesh/leaflet/layer", H5T_NATIVE_INT, sizeof(int), 1, d))) {
    fprintf(stderr, "ibvalve frames: %s: no leaflet mesh (/mesh/leaflet N, K, layer): not a valve run\n", path);
    return 2;
  }
  size_t nv = d[0], first = 0;
  while (first < nv && layer[first] < lay) first++;
  free(layer);
  if (first + (size_t)N * (size_t)K > nv) {
    fprintf(stderr, "ibvalve frames: %s: the leaflet mesh has no layer %d of N K = %d x %d vertices\n", path, lay, N,
            K);
    return 2;
  }
  long *which = calloc((size_t)n + 1, sizeof *which), m = 0;
  if (!which) return 1;
  if (cycle > 0) {
    for (long i = 0; i < n; i++) {
      long b = (long)floor(fi[i].t / cycle + 1e-9);
      if (m && (long)floor(fi[which[m - 1]].t / cycle + 1e-9) == b) {
        if (fi[i].Q > fi[which[m - 1]].Q) which[m - 1] = i;
      } else
        which[m++] = i;
    }
    printf("beat\t");
  } else
    for (long i = 0; i < n; i++) which[m++] = i;
  printf("frame\tstep\tt_s\tQ_ml_s\torifice_cm2\tannulus_cm2\topen_fraction\tfree_edge_cm\tslack_mean\tslack_max\t"
         "prolapse_cm\n");
  int status = 0;
  for (long w = 0; w < m && !status; w++) {
    long i = which[w];
    hid_t g = frame_group(fs, fi, i);
    double *X = g >= 0 ? read_d(g, "leaflet/X", 2, d) : NULL;
    double Ao = 0, Aa = 0, L[3], sl[3], pd = 0;
    ibv_err err;
    if (!X || d[0] != nv) {
      fprintf(stderr, "ibvalve frames: %s: frame %06ld has no leaflet positions of %zu vertices\n",
              fs->path[fi[i].src], fi[i].name, nv);
      status = 2;
    } else if (ibv_orifice_area(X + 3 * first, N, K, &Ao, &Aa, &err) ||
               ibv_free_edge_slack(X + 3 * first, N, K, L, sl, &err) ||
               ibv_prolapse_depth(X + 3 * first, N, K, &pd, NULL, &err)) {
      fprintf(stderr, "ibvalve frames: %s: frame %06ld: %s\n", fs->path[fi[i].src], fi[i].name, err.msg);
      status = 2;
    } else {
      if (cycle > 0) printf("%ld\t", (long)floor(fi[i].t / cycle + 1e-9));
      printf("%ld\t%ld\t%.6f\t%.4f\t%.6f\t%.6f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\n", i, fi[i].step, fi[i].t,
             fi[i].Q, Ao, Aa, Ao / Aa, (L[0] + L[1] + L[2]) / 3, (sl[0] + sl[1] + sl[2]) / 3,
             fmax(sl[0], fmax(sl[1], sl[2])), pd);
    }
    free(X);
    if (g >= 0) H5Gclose(g);
  }
  free(which);
  return status;
}

/* Opens the files of fs (paths set) and reads every frame's time, step and Q into *fi_out,
 * the segments joined (see usage); 0, or 2 after saying why. */
static int series_open(frame_series *fs, frame_info **fi_out, long *n_out) {
  long n = 0, cap = 0;
  frame_info *fi = NULL;
  int nc0[3] = {0, 0, 0};
  for (int f = 0; f < fs->nfiles; f++) fs->file[f] = fs->fg[f] = -1;
  for (int f = 0; f < fs->nfiles; f++) {
    const char *path = fs->path[f];
    hid_t file = fs->file[f] = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t fg = fs->fg[f] = file >= 0 ? H5Gopen2(file, "frames", H5P_DEFAULT) : -1;
    hsize_t nf = 0;
    if (fg >= 0) H5Gget_num_objs(fg, &nf);
    if (fg < 0 || nf == 0) {
      fprintf(stderr,
              "ibvalve frames: %s: expected a frames file with /frames/000000 ... (ibvalve fsi "
              "--frame-interval)\n",
              path);
      free(fi);
      return 2;
    }
    int nc[3] = {0, 0, 0};
    hid_t at = H5Aopen(file, "n_cells", H5P_DEFAULT);
    if (at >= 0) H5Aread(at, H5T_NATIVE_INT, nc), H5Aclose(at);
    if (f == 0) memcpy(nc0, nc, sizeof nc);
    if (memcmp(nc, nc0, sizeof nc)) {
      fprintf(stderr, "ibvalve frames: %s: %dx%dx%d cells, %s has %dx%dx%d: not segments of one run\n", path, nc[0],
              nc[1], nc[2], fs->path[0], nc0[0], nc0[1], nc0[2]);
      free(fi);
      return 2;
    }
    long first = n;
    for (long i = 0; i < (long)nf; i++) {
      char name[32];
      snprintf(name, sizeof name, "%06ld", i);
      hid_t g = H5Gopen2(fg, name, H5P_DEFAULT);
      if (g < 0) {
        fprintf(stderr, "ibvalve frames: %s: frame %s missing\n", path, name);
        free(fi);
        return 2;
      }
      if (n == cap) {
        cap = cap ? 2 * cap : 256;
        frame_info *more = realloc(fi, (size_t)cap * sizeof *fi);
        if (!more) {
          H5Gclose(g);
          free(fi);
          fprintf(stderr, "ibvalve frames: out of memory\n");
          return 1;
        }
        fi = more;
      }
      frame_info *x = fi + n++;
      x->t = attr_d(g, "t_s");
      x->Q = attr_d(g, "Q_ml_s");
      x->step = (long)attr_d(g, "step");
      x->field = H5Lexists(g, "field", H5P_DEFAULT) > 0;
      x->src = f;
      x->name = i;
      H5Gclose(g);
    }
    if (f > 0) { /* this segment takes over from its first frame on */
      double t_start = fi[first].t;
      long keep = first;
      while (keep > 0 && fi[keep - 1].t >= t_start - 1e-9) keep--;
      if (keep == 0 && first > 0) {
        fprintf(stderr, "ibvalve frames: %s starts at t = %.6f s, before every frame of %s: give the files in the "
                        "order of the run\n", path, t_start, fs->path[0]);
        free(fi);
        return 2;
      }
      memmove(fi + keep, fi + first, (size_t)(n - first) * sizeof *fi);
      n -= first - keep;
    }
  }
  *fi_out = fi;
  *n_out = n;
  return 0;
}

int cmd_frames(int argc, char **argv) {
  const char *dir = NULL, *list_frames = NULL;
  frame_series fs = {.nfiles = 0};
  double cycle = 0.8;
  int beat = 0, all = 0, list = 0, orifice = 0, peaks = 0, olayer = 1;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage_frames(stdout);
      return 0;
    }
    int takes = !strcmp(a, "--out") || !strcmp(a, "--beat") || !strcmp(a, "--cycle") || !strcmp(a, "--frames") ||
                !strcmp(a, "--layer");
    if (takes && !val) {
      fprintf(stderr, "ibvalve frames: command line: %s needs a value (see ibvalve frames --help)\n", a);
      return 2;
    }
    if (takes) i++;
    if (!strcmp(a, "--out"))
      dir = val;
    else if (!strcmp(a, "--frames"))
      list_frames = val;
    else if (!strcmp(a, "--layer")) {
      if (arg_int("frames", a, val, &olayer)) return 2;
      if (olayer < 0 || olayer > 2) {
        fprintf(stderr, "ibvalve frames: command line: --layer '%s': expected 0 (outer), 1 (middle) or 2 (inner)\n",
                val);
        return 2;
      }
    } else if (!strcmp(a, "--beat")) {
      if (arg_int("frames", a, val, &beat)) return 2;
    } else if (!strcmp(a, "--cycle")) {
      if (arg_number("frames", a, val, &cycle)) return 2;
      if (!(cycle > 0)) {
        fprintf(stderr, "ibvalve frames: command line: --cycle '%s': expected a time > 0 (s)\n", val);
        return 2;
      }
    } else if (!strcmp(a, "--all"))
      all = 1;
    else if (!strcmp(a, "--list"))
      list = 1;
    else if (!strcmp(a, "--orifice"))
      orifice = 1;
    else if (!strcmp(a, "--beat-peaks"))
      peaks = 1;
    else if (a[0] == '-') {
      fprintf(stderr, "ibvalve frames: command line: unknown option '%s' (see ibvalve frames --help)\n", a);
      return 2;
    } else if (fs.nfiles < MAX_FILES)
      fs.path[fs.nfiles++] = a;
    else {
      fprintf(stderr, "ibvalve frames: command line: more than %d frames files\n", MAX_FILES);
      return 2;
    }
  }
  if (peaks && !orifice) {
    fprintf(stderr, "ibvalve frames: command line: --beat-peaks goes with --orifice (see --help)\n");
    return 2;
  }
  if (orifice) dir = NULL, list = 0;
  if (!fs.nfiles || (!dir && !list && !orifice)) {
    fprintf(stderr, "ibvalve frames: command line: expected PREFIX_frames.h5 and --out DIR (see --help)\n");
    return 2;
  }
  ibv_h5_quiet qt;
  ibv_h5_quiet_begin(&qt);
  frame_info *fi = NULL;
  long n = 0;
  int status = series_open(&fs, &fi, &n);
  if (status) {
    series_close(&fs);
    ibv_h5_quiet_end(&qt);
    return status;
  }
  const char *path = fs.path[0];
  hid_t file = fs.file[0]; /* the mesh and the grid: the first segment's (checked alike above) */
  int *pick = calloc((size_t)n + 8, sizeof *pick), npick = 0;
  if (!pick) status = 1;
  if (!status && list) {
    printf("# frame step t_s Q_ml_s field\n");
    for (long i = 0; i < n; i++) printf("%ld %ld %.6f %.4f %d\n", i, fi[i].step, fi[i].t, fi[i].Q, fi[i].field);
  }
  if (!status && orifice) status = print_orifice(&fs, fi, n, peaks ? cycle : 0, olayer);
  static const char *labels[8] = {"closed",    "unloading",    "opening", "just open",
                                  "peak flow", "decelerating", "closing", "just closed"};
  int named = 0, unfinished = 0;
  if (!status && dir) {
    if (all) {
      for (long i = 0; i < n; i++) pick[npick++] = (int)i;
    } else if (list_frames) {
      const char *s = list_frames;
      char *end;
      while (*s && npick < n + 8) {
        long v = strtol(s, &end, 10);
        if (end == s || v < 0 || v >= n) {
          fprintf(stderr, "ibvalve frames: command line: --frames '%s': expected frame numbers 0 .. %ld\n", list_frames,
                  n - 1);
          status = 2;
          break;
        }
        pick[npick++] = (int)v;
        s = *end == ',' ? end + 1 : end;
      }
    } else {
      /* the frames' times and flux, for the picker (cardio/beats.h) */
      double *ft = malloc((size_t)n * sizeof *ft), *fq = malloc((size_t)n * sizeof *fq);
      int nomem = !ft || !fq, r = -1;
      if (!nomem) {
        for (long i = 0; i < n; i++) ft[i] = fi[i].t, fq[i] = fi[i].Q;
        r = ibv_beats_pick_frames(ft, fq, n, beat * cycle, (beat + 1) * cycle, pick);
      }
      free(ft);
      free(fq);
      if (nomem) {
        fprintf(stderr, "ibvalve frames: out of memory\n");
        status = 1;
      } else if (r < 0) {
        fprintf(stderr, "ibvalve frames: %s: no frames in beat %d [%g, %g) s\n", path, beat, beat * cycle,
                (beat + 1) * cycle);
        status = 2;
      } else {
        npick = 8;
        named = r != IBV_PICK_EVEN;
        unfinished = r == IBV_PICK_UNFINISHED;
        if (r == IBV_PICK_EVEN)
          fprintf(stderr, "ibvalve frames: the valve does not open in beat %d of %s: eight evenly spaced frames\n",
                  beat, path);
      }
    }
  }
  if (!status && dir && npick) {
    mkdir(dir, 0777);
    int nc[3] = {0, 0, 0};
    double h = 0, lo[3] = {0, 0, 0};
    hid_t at = H5Aopen(file, "n_cells", H5P_DEFAULT);
    if (at >= 0 && ibv_h5_attr_points(at) == 3) H5Aread(at, H5T_NATIVE_INT, nc);
    if (at >= 0) H5Aclose(at);
    at = H5Aopen(file, "lo_cm", H5P_DEFAULT);
    if (at >= 0 && ibv_h5_attr_points(at) == 3) H5Aread(at, H5T_NATIVE_DOUBLE, lo);
    if (at >= 0) H5Aclose(at);
    h = attr_d(file, "h_cm");
    if (nc[0] < 1 || nc[1] < 1 || nc[2] < 1 || !(h > 0)) {
      fprintf(stderr, "ibvalve frames: %s: no grid (attributes n_cells, three ints, and h_cm)\n", path);
      status = 2;
    }
    hsize_t d[3];
    int *quad = ibv_h5_read_dataset(file, "mesh/leaflet/quads", H5T_NATIVE_INT, sizeof(int), 2, d);
    size_t nq = quad ? d[0] : 0, nv = 0;
    int *layer = ibv_h5_read_dataset(file, "mesh/leaflet/layer", H5T_NATIVE_INT, sizeof(int), 1, d);
    size_t first = 0, last = 0; /* the middle layer's mesh vertices */
    if (layer) {
      nv = d[0];
      while (first < nv && layer[first] < 1) first++;
      last = first;
      while (last < nv && layer[last] == 1) last++;
    }
    size_t per_layer = last - first;
    int N = 0; /* columns of the leaflet grid (attribute N of /mesh/leaflet) */
    hid_t ml =
        H5Oexists_by_name(file, "mesh/leaflet", H5P_DEFAULT) > 0 ? H5Gopen2(file, "mesh/leaflet", H5P_DEFAULT) : -1;
    if (ml >= 0) {
      at = H5Aopen(ml, "N", H5P_DEFAULT);
      if (at >= 0) H5Aread(at, H5T_NATIVE_INT, &N), H5Aclose(at);
      H5Gclose(ml);
    }
    char fn[1200];
    snprintf(fn, sizeof fn, "%s/frames.tsv", dir);
    FILE *tsv = fopen(fn, "w");
    snprintf(fn, sizeof fn, "%s/slices.gp", dir);
    FILE *gp = fopen(fn, "w");
    if (!tsv || !gp) {
      fprintf(stderr, "ibvalve frames: cannot write into %s\n", dir);
      status = 1;
    } else
      fprintf(tsv, "panel\tlabel\tframe\tstep\tt_s\tQ_ml_s\n");
    double wmax = 0;
    for (int p = 0; p < npick && !status; p++) {
      hid_t g = frame_group(&fs, fi, pick[p]);
      hsize_t dx[3] = {0, 0, 0}, dz[3] = {0, 0, 0};
      double *sx = g >= 0 ? read_d(g, "slice_x0/velocity", 3, dx) : NULL;
      double *sz = g >= 0 ? read_d(g, "slice_z0/velocity", 3, dz) : NULL;
      double *X = g >= 0 ? read_d(g, "leaflet/X", 2, d) : NULL;
      if (!sx || !sz) {
        fprintf(stderr, "ibvalve frames: %s: frame %06ld has no slices\n", fs.path[fi[pick[p]].src], fi[pick[p]].name);
        status = 2;
      } else if (dx[0] != (hsize_t)nc[2] || dx[1] != (hsize_t)nc[1] || dx[2] != 3 || dz[0] != (hsize_t)nc[1] ||
                 dz[1] != (hsize_t)nc[0] || dz[2] != 3) {
        fprintf(stderr, "ibvalve frames: %s: frame %06ld: slices of %llux%llu and %llux%llu, expected %dx%d and %dx%d\n",
                fs.path[fi[pick[p]].src], fi[pick[p]].name, (unsigned long long)dx[0], (unsigned long long)dx[1],
                (unsigned long long)dz[0], (unsigned long long)dz[1], nc[2], nc[1], nc[1], nc[0]);
        status = 2;
      }
      const char *names[5] = {"side", "top", "side_cut", "top_cut", "top_edge"};
      FILE *o[5] = {NULL};
      for (int k = 0; k < 5 && !status; k++) {
        snprintf(fn, sizeof fn, "%s/%s_%d.dat", dir, names[k], p);
        o[k] = fopen(fn, "w");
        if (!o[k]) {
          fprintf(stderr, "ibvalve frames: cannot write %s\n", fn);
          status = 1;
        }
      }
      if (!status) {
        int nx = nc[0], ny = nc[1], nz = nc[2];
        for (int k = 0; k < nz; k++) {
          for (int j = 0; j < ny; j++) {
            double w = sx[3 * ((size_t)k * ny + j) + 2];
            wmax = fmax(wmax, fabs(w));
            fprintf(o[0], "%.5f %.5f %.6g\n", lo[1] + (j + 0.5) * h, lo[2] + (k + 0.5) * h, w);
          }
          fprintf(o[0], "\n");
        }
        for (int j = 0; j < ny; j++) {
          for (int i = 0; i < nx; i++) {
            double w = sz[3 * ((size_t)j * nx + i) + 2];
            wmax = fmax(wmax, fabs(w));
            fprintf(o[1], "%.5f %.5f %.6g\n", lo[0] + (i + 0.5) * h, lo[1] + (j + 0.5) * h, w);
          }
          fprintf(o[1], "\n");
        }
        if (X && quad) {
          write_cut(o[2], X, quad, nq, first, last, 0);
          write_cut(o[3], X, quad, nq, first, last, 2);
          if (N > 0 && per_layer % (size_t)N == 0) { /* the free edge: the last row of the middle layer */
            size_t row = first + per_layer - (size_t)N;
            for (int j = 0; j <= N; j++) {
              const double *x = X + 3 * (row + (size_t)(j % N));
              fprintf(o[4], "%.6f %.6f\n", x[0], x[1]);
            }
          }
        }
        char lab[64];
        if (named)
          snprintf(lab, sizeof lab, "%s", p == 7 && unfinished ? "end of beat" : labels[p]);
        else
          snprintf(lab, sizeof lab, "frame %d", pick[p]);
        fprintf(tsv, "%d\t%s\t%d\t%ld\t%.6f\t%.4f\n", p, lab, pick[p], fi[pick[p]].step, fi[pick[p]].t, fi[pick[p]].Q);
        fprintf(gp, "label_%d = \"%s\"; time_%d = %.6f; q_%d = %.3f\n", p, lab, p, fi[pick[p]].t, p, fi[pick[p]].Q);
        double pd, za;
        ibv_err err;
        if (X && N >= 3 && per_layer % (size_t)N == 0 && per_layer / (size_t)N >= 2) {
          if (ibv_prolapse_depth(X + 3 * first, N, (int)(per_layer / (size_t)N), &pd, &za, &err)) {
            fprintf(stderr, "ibvalve frames: %s: frame %06ld: %s\n", fs.path[fi[pick[p]].src], fi[pick[p]].name,
                    err.msg);
            status = 2;
          } else
            fprintf(gp, "annulus_z_%d = %.6f; prolapse_%d = %.5f\n", p, za, p, pd);
        }
      }
      for (int k = 0; k < 5; k++)
        if (o[k]) fclose(o[k]);
      free(sx);
      free(sz);
      free(X);
      if (g >= 0) H5Gclose(g);
    }
    if (!status) {
      double zlo = lo[2], zhi = lo[2] + nc[2] * h;
      fprintf(gp, "panels = %d; wmax = %.6g; half_width = %.6g; z_lo = %.6g; z_hi = %.6g\n", npick, wmax, -lo[0], zlo,
              zhi);
      printf("ibvalve frames: %d panels into %s (|w| <= %.4g cm/s)\n", npick, dir, wmax);
    }
    if (tsv) fclose(tsv);
    if (gp) fclose(gp);
    free(quad);
    free(layer);
  }
  free(fi);
  free(pick);
  series_close(&fs);
  ibv_h5_quiet_end(&qt);
  return status;
}
