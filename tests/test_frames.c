/* test_frames.c -- the frames file and its XDMF (cardio/frames.h) on a tiny run: an N = 48
 * valve in the 8 x 8 x 16 box, 12 steps, a frame every 2 steps and a 3-D field every 4.
 *
 * What must hold, and why:
 * - the frames sit at the requested steps (0, 2, ..., 12) with t = step dt, and carry the
 *   state of that step (Q, P_ao bitwise equal to what the run reported);
 * - flux: the z = 0 slice's w is the meter's own linear interpolation between the two
 *   w-face layers around z = 0 (frames.h, fluid.h), and w is already cell-centred in x and
 *   y, so integrating it over the meter disk r < 1.25 cm with the exact area of each cell
 *   inside the disk gives the metered Q; the only differences are the rounding of the
 *   areas (computed here by an independent closed form) and of the sum: |dQ| <= 1e-12
 *   sum |a w| + 1e-12;
 * - the leaflet mesh: frame 0's displacement is exactly 0, the last frame's X are the run's
 *   marker positions, and displacement = X - X0 to round-off;
 * - the 3-D field is the mean of each cell's two faces, rounded to float32 (relative 2^-24);
 * - the XDMF is well-formed (tags balance, checked by a small scanner), every HDF DataItem
 *   names a dataset of the frames file with exactly the shape it states, each temporal
 *   collection has one grid per frame (per field frame for the field), and cell data sit on
 *   meshes with one cell per value (Quadrilateral: NumberOfElements values; 3DCoRectMesh:
 *   nodes - 1 per axis).
 * - bad intervals are refused with a message.
 * A general run (`ibvalve run`, cardio/ibrun.h) writes the same format through
 * ibv_frames_open/_put: on a 2-D ellipse scene, 6 steps, a frame every 2,
 * - /mesh/markers/X0 is the structure's initial positions, segments its springs' ends;
 * - frame 0's displacement is 0, the last frame's X are the run's positions bitwise;
 * - slice_z, the slab's plane (the whole 2-D field), holds at each cell the mean of the cell's
 *   two u faces and two v faces (frames.h's rule; w is 0 in a 2-D run);
 * - the frame attributes are t_s and the trace columns (area_0 is the shoelace area of X);
 * - the XDMF passes the same scanner; a slice outside the box is refused. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5util.h"
#include "cardio/frames.h"
#include "cardio/fsi.h"
#include "cardio/ibrun.h"
#include "cardio/ibscene.h"
#include "check_main.h"
#include "ib/structure.h"
#include "valve/h5io.h"
#include "valve/valve.h"

enum { STEPS = 12, PER_FRAME = 2, PER_FIELD = 4 };

/* Area of [x0,x1] x [y0,y1] inside the disk r < R about the origin: the integral over x of
 * the chord length clipped to [y0, y1], on pieces between the breakpoints where a bound
 * switches between y and +-sqrt(R^2 - x^2) (antiderivative of sqrt: (x s + R^2 asin(x/R))/2). */
static double F_sqrt(double x, double R) {
  double s = sqrt(fmax(0, R * R - x * x));
  return 0.5 * (x * s + R * R * asin(fmax(-1, fmin(1, x / R))));
}
static int cmp_d(const void *a, const void *b) {
  double u = *(const double *)a, v = *(const double *)b;
  return (u > v) - (u < v);
}
static double rect_in_disk(double x0, double x1, double y0, double y1, double R) {
  double lo = fmax(x0, -R), hi = fmin(x1, R);
  if (lo >= hi) return 0;
  double bp[8];
  int nb = 0;
  bp[nb++] = lo;
  bp[nb++] = hi;
  double ys[2] = {y0, y1};
  for (int q = 0; q < 2; q++)
    if (fabs(ys[q]) < R) {
      double xc = sqrt(R * R - ys[q] * ys[q]);
      if (xc > lo && xc < hi) bp[nb++] = xc;
      if (-xc > lo && -xc < hi) bp[nb++] = -xc;
    }
  qsort(bp, (size_t)nb, sizeof bp[0], cmp_d);
  double A = 0;
  for (int p = 0; p + 1 < nb; p++) {
    double a = bp[p], b = bp[p + 1];
    if (b <= a) continue;
    double m = 0.5 * (a + b), s = sqrt(R * R - m * m);
    int up_s = s<y1, lo_s = -s> y0;
    double top = up_s ? s : y1, bot = lo_s ? -s : y0;
    if (top <= bot) continue;
    double I_top = up_s ? F_sqrt(b, R) - F_sqrt(a, R) : y1 * (b - a);
    double I_bot = lo_s ? -(F_sqrt(b, R) - F_sqrt(a, R)) : y0 * (b - a);
    A += I_top - I_bot;
  }
  return A;
}

START_TEST(test_rect_in_disk) { /* the closed form itself: whole disk, quarter, a square inside */
  ck_assert_double_eq_tol(rect_in_disk(-2, 2, -2, 2, 1.25), IBV_PI * 1.25 * 1.25, 1e-13);
  ck_assert_double_eq_tol(rect_in_disk(0, 2, 0, 2, 1.0), IBV_PI / 4, 1e-14);
  ck_assert_double_eq_tol(rect_in_disk(-0.3, 0.2, 0.1, 0.5, 1.0), 0.5 * 0.4, 1e-15);
  /* the strip 0 < y < 0.5 of the unit disk: 2 [ (y s + asin y)/2 ]_0^0.5 */
  double s = sqrt(0.75);
  ck_assert_double_eq_tol(rect_in_disk(-3, 3, 0, 0.5, 1.0), 0.5 * s + asin(0.5), 1e-14);
}
END_TEST

static double attr_d(hid_t g, const char *name) {
  double v = NAN;
  hid_t a = H5Aopen(g, name, H5P_DEFAULT);
  ck_assert_msg(a >= 0, "attribute %s missing", name);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

static double *read_d(hid_t loc, const char *name, int rank, hsize_t *dims) {
  double *v = ibv_h5_read_dataset(loc, name, H5T_NATIVE_DOUBLE, sizeof(double), rank, dims);
  ck_assert_msg(v != NULL, "dataset %s missing or of another rank", name);
  return v;
}

/* ---- a small XML scanner: balanced tags, attributes of the current element ---- */
static int get_attr(const char *tag, const char *name, char *out, size_t n) {
  char key[64];
  snprintf(key, sizeof key, " %s=\"", name);
  const char *p = strstr(tag, key);
  if (!p) return 0;
  p += strlen(key);
  const char *e = strchr(p, '"');
  size_t len = (size_t)(e - p) < n - 1 ? (size_t)(e - p) : n - 1;
  memcpy(out, p, len);
  out[len] = 0;
  return 1;
}

static int parse_dims(const char *s, hsize_t *d) {
  int r = 0;
  char *end;
  for (;;) {
    unsigned long long v = strtoull(s, &end, 10);
    if (end == s) break;
    d[r++] = (hsize_t)v;
    s = end;
  }
  return r;
}

typedef struct xml_state {
  int depth;
  char stack[32][32];
  char tag[32][512]; /* the start tag text of each open element */
  long grids_in[32]; /* Uniform grids seen inside a temporal collection at that depth */
  long topo_cells;   /* cells of the current grid's topology */
  hsize_t corect[3]; /* 3DCoRectMesh node dims, or 0 */
  long temporal[8];  /* Uniform grids per temporal collection */
  char tname[8][32];
  int ntemporal;
  long items;
} xml_state;

static void check_xdmf(const char *xdmf, const char *h5path, long frames, long fields, int min_parts) {
  FILE *in = fopen(xdmf, "r");
  ck_assert_ptr_nonnull(in);
  fseek(in, 0, SEEK_END);
  long len = ftell(in);
  rewind(in);
  char *txt = malloc((size_t)len + 1);
  ck_assert_uint_eq(fread(txt, 1, (size_t)len, in), (size_t)len);
  txt[len] = 0;
  fclose(in);
  hid_t h5 = H5Fopen(h5path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(h5 >= 0);
  xml_state *x = calloc(1, sizeof *x);
  const char *p = txt;
  while ((p = strchr(p, '<'))) {
    const char *e = strchr(p, '>');
    ck_assert_msg(e != NULL, "unterminated tag");
    if (p[1] == '?' || p[1] == '!') {
      p = e + 1;
      continue;
    }
    char t[512];
    size_t n = (size_t)(e - p + 1) < sizeof t - 1 ? (size_t)(e - p + 1) : sizeof t - 1;
    memcpy(t, p, n);
    t[n] = 0;
    char name[32];
    int closing = t[1] == '/', empty = t[n - 2] == '/';
    sscanf(t + 1 + closing, "%31[A-Za-z0-9_]", name);
    if (closing) {
      ck_assert_msg(x->depth > 0 && !strcmp(x->stack[x->depth - 1], name), "</%s> closes <%s>", name,
                    x->depth ? x->stack[x->depth - 1] : "nothing");
      x->depth--;
    } else {
      char v[256];
      if (!strcmp(name, "Grid") && get_attr(t, "CollectionType", v, sizeof v) && !strcmp(v, "Temporal")) {
        ck_assert_int_lt(x->ntemporal, 8);
        get_attr(t, "Name", x->tname[x->ntemporal], sizeof x->tname[0]);
        x->ntemporal++;
      }
      if (!strcmp(name, "Grid") && get_attr(t, "GridType", v, sizeof v) && !strcmp(v, "Uniform")) {
        x->temporal[x->ntemporal - 1]++;
        x->topo_cells = -1;
        x->corect[0] = 0;
      }
      if (!strcmp(name, "Topology")) {
        get_attr(t, "TopologyType", v, sizeof v);
        if (!strcmp(v, "3DCoRectMesh")) {
          get_attr(t, "Dimensions", v, sizeof v);
          ck_assert_int_eq(parse_dims(v, x->corect), 3);
          x->topo_cells = (long)((x->corect[0] - 1) * (x->corect[1] - 1) * (x->corect[2] - 1));
        } else {
          ck_assert(get_attr(t, "NumberOfElements", v, sizeof v));
          x->topo_cells = atol(v);
        }
      }
      if (!strcmp(name, "DataItem") && get_attr(t, "Format", v, sizeof v) && !strcmp(v, "HDF")) {
        const char *b = e + 1, *c = strchr(b, '<');
        char ref[300];
        snprintf(ref, sizeof ref, "%.*s", (int)(c - b), b);
        char *colon = strchr(ref, ':');
        ck_assert_msg(colon != NULL, "DataItem '%s' is not FILE:/PATH", ref);
        const char *slash = strrchr(h5path, '/');
        *colon = 0;
        ck_assert_str_eq(ref, slash ? slash + 1 : h5path);
        hsize_t want[8], got[8];
        get_attr(t, "Dimensions", v, sizeof v);
        int rank = parse_dims(v, want);
        hid_t ds = H5Dopen2(h5, colon + 1, H5P_DEFAULT);
        ck_assert_msg(ds >= 0, "XDMF names %s, not in the file", colon + 1);
        hid_t sp = H5Dget_space(ds);
        ck_assert_int_eq(H5Sget_simple_extent_ndims(sp), rank);
        H5Sget_simple_extent_dims(sp, got, NULL);
        for (int r = 0; r < rank; r++) ck_assert_msg(got[r] == want[r], "%s: shape differs on axis %d", colon + 1, r);
        /* the number type and precision match the stored type */
        hid_t ft = H5Dget_type(ds);
        char nt[32], pr[8];
        get_attr(t, "NumberType", nt, sizeof nt);
        get_attr(t, "Precision", pr, sizeof pr);
        ck_assert_int_eq((int)H5Tget_size(ft), atoi(pr));
        ck_assert_int_eq(H5Tget_class(ft) == H5T_FLOAT, !strcmp(nt, "Float"));
        H5Tclose(ft);
        H5Sclose(sp);
        H5Dclose(ds);
        /* cell data: one value (or 3-vector) per cell of this grid's topology */
        const char *parent = x->depth ? x->tag[x->depth - 1] : "";
        char centre[16];
        if (!strncmp(parent, "<Attribute", 10) && get_attr(parent, "Center", centre, sizeof centre) &&
            !strcmp(centre, "Cell")) {
          char kind[16];
          get_attr(parent, "AttributeType", kind, sizeof kind);
          hsize_t count = 1;
          for (int r = 0; r < rank; r++) count *= want[r];
          ck_assert_int_eq((long)count, x->topo_cells * (!strcmp(kind, "Vector") ? 3 : 1));
          if (x->corect[0])
            for (int a = 0; a < 3; a++) ck_assert_uint_eq(want[a], x->corect[a] - 1);
        }
        x->items++;
      }
      if (!empty) {
        ck_assert_int_lt(x->depth, 32);
        snprintf(x->stack[x->depth], sizeof x->stack[0], "%s", name);
        snprintf(x->tag[x->depth], sizeof x->tag[0], "%s", t);
        x->depth++;
      }
    }
    p = e + 1;
  }
  ck_assert_int_eq(x->depth, 0);
  ck_assert_int_ge(x->ntemporal, min_parts);
  for (int q = 0; q < x->ntemporal; q++)
    ck_assert_msg(x->temporal[q] == (!strcmp(x->tname[q], "field") ? fields : frames), "%s has %ld grids", x->tname[q],
                  x->temporal[q]);
  ck_assert_int_gt(x->items, 0);
  H5Fclose(h5);
  free(x);
  free(txt);
}

START_TEST(test_frames_run) {
  char dir[400], design[500], prefix[500], h5path[600], xdmf[600];
  snprintf(dir, sizeof dir, "%s", ibv_test_tmpdir());
  snprintf(design, sizeof design, "%s/frames_valve48.h5", dir);
  snprintf(prefix, sizeof prefix, "%s/frames_run", dir);
  snprintf(h5path, sizeof h5path, "%s_frames.h5", prefix);
  snprintf(xdmf, sizeof xdmf, "%s.xdmf", prefix);
  ibv_err e;
  ibv_valve_params vp;
  ibv_valve_params_default(&vp);
  vp.loaded.N = 48;
  ibv_valve v;
  ck_assert_msg(ibv_valve_design(&v, &vp, &e) == IBV_OK, "%s", e.msg);
  ck_assert_msg(ibv_h5_write_valve(design, &v, &e) == IBV_OK, "%s", e.msg);
  ibv_valve_free(&v);
  ibv_structure s;
  ck_assert_msg(ibv_structure_read(design, &s, &e) == IBV_OK, "%s", e.msg);

  ibv_fsi_params p;
  ibv_fsi_params_default(&p);
  p.nx = 8;
  p.threads = 1;
  p.fft_estimate = 1;
  ibv_fsi *f;
  ck_assert_msg(ibv_fsi_create(&f, &p, &s, &e) == IBV_OK, "%s", e.msg);
  ibv_frames_params fp;
  ibv_frames_params_default(&fp);
  fp.frame_interval = PER_FRAME * p.dt;
  fp.field_interval = 1 * p.dt; /* below the frame interval: refused */
  fp.design_path = design;
  ibv_frames *fr = NULL;
  ck_assert_int_eq(ibv_frames_create(&fr, prefix, &fp, f, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "expected >= frame_interval") != NULL, "%s", e.msg);
  fp.frame_interval = -1;
  ck_assert_int_eq(ibv_frames_create(&fr, prefix, &fp, f, &e), IBV_EINPUT);
  fp.frame_interval = PER_FRAME * p.dt;
  fp.field_interval = (PER_FIELD + 0.9) * p.dt; /* rounded to 2 frames */
  fp.scaffold = 1;
  ck_assert_msg(ibv_frames_create(&fr, prefix, &fp, f, &e) == IBV_OK, "%s", e.msg);

  double Q[STEPS + 1] = {0}, Pao[STEPS + 1] = {0};
  ibv_fsi_state st;
  ck_assert_int_eq(ibv_frames_write(fr, f, &e), IBV_OK);
  ibv_fsi_state_get(f, &st);
  Q[0] = st.Q, Pao[0] = st.P_ao;
  for (int n = 1; n <= STEPS; n++) {
    ck_assert_msg(ibv_fsi_step(f, &e) == IBV_OK, "%s", e.msg);
    ck_assert_int_eq(ibv_frames_write(fr, f, &e), IBV_OK);
    ibv_fsi_state_get(f, &st);
    Q[n] = st.Q, Pao[n] = st.P_ao;
  }
  ck_assert_int_eq(ibv_frames_count(fr), STEPS / PER_FRAME + 1);
  ibv_frames_free(fr);
  const ibv_fluid *fl = ibv_fsi_fluid(f);
  const ibv_grid *g = ibv_fluid_grid(fl);
  int nx = g->n[0], ny = g->n[1], nz = g->n[2];
  double h = g->h;

  hid_t file = H5Fopen(h5path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(file >= 0);
  hsize_t d[4];
  double *X0 = read_d(file, "mesh/leaflet/X0", 2, d);
  size_t nv = d[0];
  ck_assert_uint_eq(nv, 3 * 48 * 9);
  int *vert = ibv_h5_read_dataset(file, "mesh/leaflet/vertex", H5T_NATIVE_INT, sizeof(int), 1, d);
  ck_assert_ptr_nonnull(vert);
  for (size_t q = 0; q < nv; q++)
    for (int c = 0; c < 3; c++) ck_assert(X0[3 * q + c] == s.X[3 * (size_t)vert[q] + c]);
  hid_t frames = H5Gopen2(file, "frames", H5P_DEFAULT);
  hsize_t nframes = 0;
  H5Gget_num_objs(frames, &nframes);
  ck_assert_uint_eq(nframes, STEPS / PER_FRAME + 1);
  for (int m = 0; m <= STEPS / PER_FRAME; m++) {
    char name[32];
    snprintf(name, sizeof name, "%06d", m);
    hid_t fg = H5Gopen2(frames, name, H5P_DEFAULT);
    ck_assert(fg >= 0);
    int step = m * PER_FRAME;
    ck_assert(attr_d(fg, "step") == step);
    ck_assert_double_eq_tol(attr_d(fg, "t_s"), step * p.dt, 1e-15);
    ck_assert(attr_d(fg, "Q_ml_s") == Q[step]);
    ck_assert(attr_d(fg, "P_ao_mmHg") == Pao[step] / IBV_MMHG);
    ck_assert_int_eq(H5Lexists(fg, "field", H5P_DEFAULT) > 0, step % PER_FIELD == 0);
    /* the flux through the meter disk from the z = 0 slice */
    double *vel = read_d(fg, "slice_z0/velocity", 3, d);
    ck_assert(d[0] == (hsize_t)ny && d[1] == (hsize_t)nx && d[2] == 3);
    double q = 0, qabs = 0;
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++) {
        double x0 = g->lo[0] + i * h, y0 = g->lo[1] + j * h;
        double a = rect_in_disk(x0, x0 + h, y0, y0 + h, p.meter_radius);
        q += a * vel[3 * (j * nx + i) + 2];
        qabs += fabs(a * vel[3 * (j * nx + i) + 2]);
      }
    ck_assert_msg(fabs(q - Q[step]) <= 1e-12 * qabs + 1e-12, "step %d: slice flux %.17g, metered %.17g", step, q,
                  Q[step]);
    if (step > 0) ck_assert(qabs > 0);
    free(vel);
    double *X = read_d(fg, "leaflet/X", 2, d), *D = read_d(fg, "leaflet/displacement", 2, d);
    ck_assert_uint_eq(d[0], nv);
    for (size_t k = 0; k < 3 * nv; k++) {
      if (m == 0) ck_assert(D[k] == 0);
      ck_assert_double_eq_tol(D[k], X[k] - X0[k], 1e-15);
    }
    if (step == STEPS) {
      const double *Xr = ibv_fsi_positions(f);
      for (size_t k = 0; k < nv; k++)
        for (int c = 0; c < 3; c++) ck_assert(X[3 * k + c] == Xr[3 * (size_t)vert[k] + c]);
      /* the 3-D field: cell means of the faces, float32 */
      float *fv = ibv_h5_read_dataset(fg, "field/velocity", H5T_NATIVE_FLOAT, sizeof(float), 4, d);
      ck_assert_ptr_nonnull(fv);
      ck_assert(d[0] == (hsize_t)nz && d[1] == (hsize_t)ny && d[2] == (hsize_t)nx && d[3] == 3);
      const double *w = ibv_fluid_velocity((ibv_fluid *)fl, 2);
      double wmax = 0;
      for (int k = 0; k < nz; k++)
        for (int j = 0; j < ny; j++)
          for (int i = 0; i < nx; i++) {
            double want = 0.5 * (w[ibv_grid_index(g, 2, i, j, k)] + w[ibv_grid_index(g, 2, i, j, (k + 1) % nz)]);
            float got = fv[3 * ((size_t)i + (size_t)nx * ((size_t)j + (size_t)ny * (size_t)k)) + 2];
            ck_assert_double_eq_tol(got, want, fabs(want) * 0x1p-24 + 1e-300);
            wmax = fmax(wmax, fabs(want));
          }
      ck_assert(wmax > 0);
      free(fv);
    }
    free(X);
    free(D);
    H5Gclose(fg);
  }
  H5Gclose(frames);
  H5Fclose(file);
  check_xdmf(xdmf, h5path, STEPS / PER_FRAME + 1, STEPS / PER_FIELD + 1, 4);
  free(X0);
  free(vert);
  ibv_fsi_free(f);
  ibv_structure_free(&s);
}
END_TEST

START_TEST(test_frames_general_run) {
  char prefix[500], h5path[600], xdmf[600];
  snprintf(prefix, sizeof prefix, "%s/frames_scene", ibv_test_tmpdir());
  snprintf(h5path, sizeof h5path, "%s_frames.h5", prefix);
  snprintf(xdmf, sizeof xdmf, "%s.xdmf", prefix);
  const char *text =
      "version = 1;\n"
      "box = { cells = [16, 16]; size = [1.0, 1.0]; };\n"
      "time = { dt = 1e-3; t_end = 0.006; };\n"
      "structure = ( { shape = \"ellipse\"; centre = [0.5, 0.5]; a = 0.3; b = 0.2; tension = 1.0; } );\n"
      "output = { trace = [\"area\", \"umax\"]; frames = 0.002; };\n";
  ibv_ibscene sc;
  ibv_err e;
  ck_assert_msg(ibv_ibscene_read_string(&sc, text, "t.cfg", &e) == IBV_OK, "%s", e.msg);
  ck_assert(sc.frames_interval == 0.002);
  ibv_ibrun *r;
  ck_assert_msg(ibv_ibrun_create(&r, &sc, &e) == IBV_OK, "%s", e.msg);
  const ibv_structure *s = ibv_ibrun_structure(r);
  ibv_frames_params fp;
  ibv_frames_params_default(&fp);
  fp.frame_interval = sc.frames_interval;
  /* a slice outside the box is refused */
  ibv_frames_source bad;
  memset(&bad, 0, sizeof bad);
  bad.fluid = ibv_ibrun_fluid(r);
  bad.dt = sc.dt;
  bad.nslices = 1;
  bad.slice_axis[0] = 0;
  bad.slice_at[0] = 2.0;
  ibv_frames *fr = NULL;
  ck_assert_int_eq(ibv_frames_open(&fr, prefix, &fp, &bad, &e), IBV_EINPUT);
  ck_assert_msg(strstr(e.msg, "slice 0") != NULL, "%s", e.msg);
  ck_assert_msg(ibv_ibrun_frames_open(r, &fr, prefix, &fp, &e) == IBV_OK, "%s", e.msg);
  ck_assert_int_eq(ibv_ibrun_frames_write(r, fr, &e), IBV_OK);
  for (int n = 1; n <= 6; n++) {
    ck_assert_msg(ibv_ibrun_step(r, &e) == IBV_OK, "%s", e.msg);
    ck_assert_int_eq(ibv_ibrun_frames_write(r, fr, &e), IBV_OK);
    ck_assert_int_eq(ibv_ibrun_frames_write(r, fr, &e), IBV_OK); /* twice: written once */
  }
  ck_assert_int_eq(ibv_frames_count(fr), 4);
  ibv_frames_free(fr);

  hid_t file = H5Fopen(h5path, H5F_ACC_RDONLY, H5P_DEFAULT);
  ck_assert(file >= 0);
  hsize_t d[4];
  double *X0 = read_d(file, "mesh/markers/X0", 2, d);
  ck_assert(d[0] == s->n && d[1] == 3);
  for (size_t k = 0; k < 3 * s->n; k++) ck_assert(X0[k] == s->X[k]);
  int *seg = ibv_h5_read_dataset(file, "mesh/markers/segments", H5T_NATIVE_INT, sizeof(int), 2, d);
  ck_assert_ptr_nonnull(seg);
  ck_assert(d[0] == s->ns && d[1] == 2);
  for (size_t k = 0; k < 2 * s->ns; k++) ck_assert_int_eq(seg[k], s->ends[k]);
  ck_assert_int_eq(H5Lexists(file, "mesh/markers/triangles", H5P_DEFAULT), 0);
  const ibv_fluid *fl = ibv_ibrun_fluid(r);
  const ibv_grid *g = ibv_fluid_grid(fl);
  for (int m = 0; m < 4; m++) {
    char name[32];
    snprintf(name, sizeof name, "frames/%06d", m);
    hid_t fg = H5Gopen2(file, name, H5P_DEFAULT);
    ck_assert(fg >= 0);
    ck_assert(attr_d(fg, "step") == 2 * m);
    ck_assert_double_eq_tol(attr_d(fg, "t_s"), 2e-3 * m, 1e-15);
    double *X = read_d(fg, "markers/X", 2, d), *D = read_d(fg, "markers/displacement", 2, d);
    double A = 0;
    for (size_t q = 0; q < s->n; q++) {
      const double *a = X + 3 * q, *b = X + 3 * ((q + 1) % s->n);
      A += 0.5 * (a[0] * b[1] - b[0] * a[1]);
    }
    ck_assert_double_eq_tol(attr_d(fg, "area_0"), A, 1e-14);
    (void)attr_d(fg, "umax");
    for (size_t k = 0; k < 3 * s->n; k++) {
      if (m == 0) ck_assert(D[k] == 0);
      ck_assert_double_eq_tol(D[k], X[k] - X0[k], 1e-15);
    }
    if (m == 3) {
      const double *Xr = ibv_ibrun_positions(r);
      for (size_t k = 0; k < 3 * s->n; k++) ck_assert(X[k] == Xr[k]);
      double *vel = read_d(fg, "slice_z/velocity", 3, d);
      ck_assert(d[0] == 16 && d[1] == 16 && d[2] == 3);
      const double *u = ibv_fluid_velocity((ibv_fluid *)fl, 0), *v = ibv_fluid_velocity((ibv_fluid *)fl, 1);
      double umax = 0;
      for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
          double uc = 0.5 * (u[ibv_grid_index(g, 0, i, j, 0)] + u[ibv_grid_index(g, 0, (i + 1) % 16, j, 0)]);
          double vc = 0.5 * (v[ibv_grid_index(g, 1, i, j, 0)] + v[ibv_grid_index(g, 1, i, (j + 1) % 16, 0)]);
          ck_assert_double_eq_tol(vel[3 * (j * 16 + i)], uc, 1e-15);
          ck_assert_double_eq_tol(vel[3 * (j * 16 + i) + 1], vc, 1e-15);
          ck_assert(vel[3 * (j * 16 + i) + 2] == 0);
          umax = fmax(umax, fabs(uc));
        }
      ck_assert(umax > 0);
      free(vel);
    }
    free(X);
    free(D);
    H5Gclose(fg);
  }
  H5Fclose(file);
  check_xdmf(xdmf, h5path, 4, 0, 3);
  free(X0);
  free(seg);
  ibv_ibrun_free(r);
}
END_TEST

static Suite *frames_suite(void) {
  Suite *s = suite_create("frames");
  TCase *tc = tcase_create("frames");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_rect_in_disk);
  tcase_add_test(tc, test_frames_run);
  tcase_add_test(tc, test_frames_general_run);
  suite_add_tcase(s, tc);
  return s;
}

IBV_TEST_MAIN(frames_suite)
