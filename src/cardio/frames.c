/* frames.c -- the frames file and its XDMF description (frames.h). */
#include "cardio/frames.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/h5util.h"
#include "ib/forces.h"
#include "valve/valve_structure.h"

typedef struct frame_rec {
  long step;
  double t;
  int field;
} frame_rec;

struct ibv_frames {
  ibv_frames_params p;
  char h5_path[600], xdmf_path[600], h5_name[600]; /* h5_name: as the XDMF names it */
  hid_t file;
  ibv_grid g;
  double dt;
  char program[32];          /* who wrote the file, for the XDMF comment */
  long per_frame, per_field; /* steps; per_field 0: no fields */
  int nslices;
  int slice_axis[IBV_FRAMES_MAXSLICES];
  double slice_at[IBV_FRAMES_MAXSLICES];
  char slice_name[IBV_FRAMES_MAXSLICES][IBV_FRAMES_NAMELEN];
  int nattr;
  char attr_name[IBV_FRAMES_MAXATTR][IBV_FRAMES_NAMELEN];
  /* general markers (nm = 0: none, or the valve's leaflet mesh instead) */
  size_t nm, nseg, ntri;
  double *mX0; /* nm x 3 */
  int *seg;    /* nseg x 2 */
  int *tri;    /* ntri x 3 */
  int *mshape; /* nm, or NULL */
  /* leaflet mesh (nv = 0: no structure) */
  int N, K;
  size_t nv, nq, nscaf;
  int *vertex;     /* nv structure vertices */
  int *mesh_of;    /* n structure vertices -> mesh vertex or -1 */
  int *scaf;       /* nscaf structure vertices */
  ibv_structure s; /* springs and initial positions, from the design file */
  int *kind;       /* s.ns spring kinds */
  double *buf;     /* work: the largest frame array */
  float *fbuf;     /* work: the 3-D field */
  frame_rec *rec;
  long nrec, caprec;
};

void ibv_frames_params_default(ibv_frames_params *p) {
  memset(p, 0, sizeof *p);
  p->frame_interval = 0.01;
}

long ibv_frames_count(const ibv_frames *fr) { return fr->nrec; }

void ibv_frames_free(ibv_frames *fr) {
  if (!fr) return;
  if (fr->file >= 0) {
    ibv_h5_quiet q;
    ibv_h5_quiet_begin(&q);
    H5Fclose(fr->file);
    ibv_h5_quiet_end(&q);
  }
  free(fr->vertex);
  free(fr->mesh_of);
  free(fr->scaf);
  free(fr->kind);
  free(fr->buf);
  free(fr->fbuf);
  free(fr->rec);
  free(fr->mX0);
  free(fr->seg);
  free(fr->tri);
  free(fr->mshape);
  ibv_structure_free(&fr->s);
  free(fr);
}

/* ---- sampling the staggered fields ------------------------------------------------- */

static double at(const ibv_fluid *fl, int c, int i, int j, int k) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  int idx[3] = {i, j, k};
  for (int a = 0; a < 3; a++) {
    int m = ibv_grid_count(g, c, a);
    if (g->periodic[a])
      idx[a] = ((idx[a] % m) + m) % m;
    else if (idx[a] < 0)
      idx[a] = 0;
    else if (idx[a] >= m)
      idx[a] = m - 1;
  }
  const double *u = c == IBV_CELL ? ibv_fluid_pressure((ibv_fluid *)fl) : ibv_fluid_velocity((ibv_fluid *)fl, c);
  return u[ibv_grid_index(g, c, idx[0], idx[1], idx[2])];
}

/* The value at the cell centre idx of the axes b != a, before interpolation along a: a
 * face-centred component is the mean of the cell's two faces. */
static double centred(const ibv_fluid *fl, int c, int a, const int idx[3]) {
  int b = c != IBV_CELL && c != a ? c : -1;
  if (b < 0) return at(fl, c, idx[0], idx[1], idx[2]);
  int up[3] = {idx[0], idx[1], idx[2]};
  up[b]++;
  return 0.5 * (at(fl, c, idx[0], idx[1], idx[2]) + at(fl, c, up[0], up[1], up[2]));
}

double ibv_frames_sample(const ibv_fluid *fl, int c, int a, double s, const int idx[3]) {
  const ibv_grid *g = ibv_fluid_grid(fl);
  int m = ibv_grid_count(g, c, a);
  double f = (s - g->lo[a]) / g->h; /* the meter's arithmetic for w along z (fluid.c) */
  if (c != a) f -= 0.5;
  int i0 = (int)floor(f);
  if (!g->periodic[a]) { /* clamp to the stored points (the planes we use lie inside) */
    if (i0 < 0) i0 = 0;
    if (i0 > m - 2) i0 = m - 2;
  }
  double th = f - i0;
  if (!g->periodic[a]) th = th < 0 ? 0 : th > 1 ? 1 : th;
  int p0[3] = {idx[0], idx[1], idx[2]}, p1[3] = {idx[0], idx[1], idx[2]};
  p0[a] = i0;
  p1[a] = i0 + 1;
  return (1 - th) * centred(fl, c, a, p0) + th * centred(fl, c, a, p1);
}

/* ---- the design file: leaflet mesh and scaffold ------------------------------------- */

static int read_int_attr(hid_t loc, const char *obj, const char *name, int *v) {
  hid_t a = H5Aopen_by_name(loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return -1;
  herr_t st = H5Aread(a, H5T_NATIVE_INT, v);
  H5Aclose(a);
  return st < 0 ? -1 : 0;
}

static int read_design(ibv_frames *fr, size_t n_run, ibv_err *err) {
  const char *path = fr->p.design_path;
  int rc = ibv_structure_read(path, &fr->s, err);
  if (rc) return rc;
  if (fr->s.n != n_run)
    return ibv_fail(err, IBV_EINPUT, "frames: %s: /structure has %zu vertices, the run has %zu", path, fr->s.n, n_run);
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  int *group = NULL;
  hsize_t dims[1] = {0}, kd[1] = {0};
  int bad = file < 0;
  if (!bad) bad = read_int_attr(file, "loaded", "N", &fr->N) || read_int_attr(file, "loaded", "K", &fr->K);
  if (!bad) group = ibv_h5_read_dataset(file, "structure/group", H5T_NATIVE_INT, sizeof(int), 1, dims);
  if (!bad && group) fr->kind = ibv_h5_read_dataset(file, "structure/springs/kind", H5T_NATIVE_INT, sizeof(int), 1, kd);
  if (file >= 0) H5Fclose(file);
  ibv_h5_quiet_end(&q);
  if (bad || !group || !fr->kind || dims[0] != fr->s.n || kd[0] != fr->s.ns) {
    free(group);
    return ibv_fail(err, IBV_EINPUT,
                    "frames: %s: expected a valve design file (/loaded attributes N, K; /structure/group (%zu) and "
                    "/structure/springs/kind (%zu), h5io.h)",
                    path, fr->s.n, fr->s.ns);
  }
  size_t nk = (size_t)fr->N * (size_t)fr->K;
  fr->nv = 3 * nk;
  fr->nq = 3 * (size_t)fr->N * (size_t)(fr->K - 1);
  fr->vertex = malloc(fr->nv * sizeof *fr->vertex);
  fr->mesh_of = malloc(fr->s.n * sizeof *fr->mesh_of);
  fr->scaf = malloc((fr->s.n ? fr->s.n : 1) * sizeof *fr->scaf);
  if (!fr->vertex || !fr->mesh_of || !fr->scaf) {
    free(group);
    return ibv_fail(err, IBV_ENOMEM, "frames: out of memory");
  }
  size_t cnt[3] = {0, 0, 0};
  for (size_t v = 0; v < fr->s.n; v++) {
    fr->mesh_of[v] = -1;
    int gid = group[v];
    if (gid >= IBV_GROUP_LEAFLET && gid < IBV_GROUP_LEAFLET + 3) {
      int c = gid - IBV_GROUP_LEAFLET;
      if (cnt[c] < nk) {
        size_t m = (size_t)c * nk + cnt[c];
        fr->vertex[m] = (int)v;
        fr->mesh_of[v] = (int)m;
      }
      cnt[c]++;
    }
    if ((gid >= IBV_GROUP_POLAR && gid < IBV_GROUP_POLAR + 3) ||
        (gid >= IBV_GROUP_CARTESIAN && gid < IBV_GROUP_CARTESIAN + 3) || gid == IBV_GROUP_CYLINDER)
      fr->scaf[fr->nscaf++] = (int)v;
  }
  free(group);
  for (int c = 0; c < 3; c++)
    if (cnt[c] != nk)
      return ibv_fail(err, IBV_EINPUT, "frames: %s: layer %d has %zu leaflet grid points, expected N K = %zu", path, c,
                      cnt[c], nk);
  if (!fr->p.scaffold) fr->nscaf = 0;
  return IBV_OK;
}

/* ---- /mesh -------------------------------------------------------------------------- */

static int write_ints(hid_t g, const char *name, int rank, hsize_t d0, hsize_t d1, const int *v) {
  hsize_t dims[2] = {d0, d1};
  return ibv_h5_write_dataset(g, name, H5T_NATIVE_INT, rank, dims, v);
}

/* The cell corners and quadrilaterals of the plane slicing axis a at coordinate at: the two
 * other axes b0 < b1, n1 outer. */
static int write_slice_mesh(hid_t m, const char *name, const ibv_grid *g, int a, double at) {
  int b0 = a == 0 ? 1 : 0, b1 = a == 2 ? 1 : 2;
  int n0 = g->n[b0], n1 = g->n[b1];
  size_t np = (size_t)(n0 + 1) * (size_t)(n1 + 1), nc = (size_t)n0 * (size_t)n1;
  double *xyz = malloc(np * 3 * sizeof *xyz);
  int *quad = malloc(nc * 4 * sizeof *quad);
  int fail = !xyz || !quad;
  if (!fail) {
    for (int q = 0; q <= n1; q++)
      for (int p = 0; p <= n0; p++) {
        double *x = xyz + 3 * ((size_t)q * (size_t)(n0 + 1) + (size_t)p);
        x[a] = at;
        x[b0] = g->lo[b0] + p * g->h;
        x[b1] = g->lo[b1] + q * g->h;
      }
    for (int q = 0; q < n1; q++)
      for (int p = 0; p < n0; p++) {
        int *c = quad + 4 * ((size_t)q * (size_t)n0 + (size_t)p), w = n0 + 1;
        c[0] = q * w + p;
        c[1] = q * w + p + 1;
        c[2] = (q + 1) * w + p + 1;
        c[3] = (q + 1) * w + p;
      }
    hid_t s = H5Gcreate2(m, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    fail = s < 0;
    if (!fail) {
      hsize_t d[2] = {np, 3};
      fail |= ibv_h5_write_dataset(s, "XYZ", H5T_NATIVE_DOUBLE, 2, d, xyz);
      fail |= write_ints(s, "quads", 2, nc, 4, quad);
      H5Gclose(s);
    }
  }
  free(xyz);
  free(quad);
  return fail ? -1 : 0;
}

static int write_mesh(ibv_frames *fr) {
  hid_t m = H5Gcreate2(fr->file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (m < 0) return -1;
  int fail = 0;
  for (int q = 0; q < fr->nslices && !fail; q++)
    fail = write_slice_mesh(m, fr->slice_name[q], &fr->g, fr->slice_axis[q], fr->slice_at[q]);
  if (!fail && fr->nm) {
    hid_t l = H5Gcreate2(m, "markers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int *pts = malloc(fr->nm * sizeof *pts);
    fail = l < 0 || !pts;
    if (!fail) {
      for (size_t v = 0; v < fr->nm; v++) pts[v] = (int)v;
      hsize_t d[2] = {fr->nm, 3};
      fail |= ibv_h5_write_dataset(l, "X0", H5T_NATIVE_DOUBLE, 2, d, fr->mX0);
      fail |= write_ints(l, "points", 1, fr->nm, 0, pts);
      if (fr->mshape) fail |= write_ints(l, "shape", 1, fr->nm, 0, fr->mshape);
      if (fr->nseg) fail |= write_ints(l, "segments", 2, fr->nseg, 2, fr->seg);
      if (fr->ntri) fail |= write_ints(l, "triangles", 2, fr->ntri, 3, fr->tri);
    }
    free(pts);
    if (l >= 0) H5Gclose(l);
  }
  if (!fail && fr->nv) {
    hid_t l = H5Gcreate2(m, "leaflet", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int *iv = malloc(4 * fr->nq * sizeof *iv + fr->nv * sizeof *iv);
    fail = l < 0 || !iv;
    if (!fail) {
      size_t nk = (size_t)fr->N * (size_t)fr->K;
      for (size_t v = 0; v < fr->nv; v++) iv[v] = (int)(v / nk);
      fail |= ibv_h5_write_attr(l, "N", H5T_NATIVE_INT, 1, &fr->N);
      fail |= ibv_h5_write_attr(l, "K", H5T_NATIVE_INT, 1, &fr->K);
      fail |= write_ints(l, "vertex", 1, fr->nv, 0, fr->vertex);
      fail |= write_ints(l, "layer", 1, fr->nv, 0, iv);
      int N = fr->N, K = fr->K, *c = iv;
      for (int layer = 0; layer < 3; layer++)
        for (int k = 0; k + 1 < K; k++)
          for (int j = 0; j < N; j++, c += 4) {
            int base = layer * N * K, j1 = (j + 1) % N;
            c[0] = base + k * N + j;
            c[1] = base + k * N + j1;
            c[2] = base + (k + 1) * N + j1;
            c[3] = base + (k + 1) * N + j;
          }
      fail |= write_ints(l, "quads", 2, fr->nq, 4, iv);
      for (size_t v = 0; v < fr->nv; v++)
        for (int d = 0; d < 3; d++) fr->buf[3 * v + d] = fr->s.X[3 * (size_t)fr->vertex[v] + (size_t)d];
      hsize_t d[2] = {fr->nv, 3};
      fail |= ibv_h5_write_dataset(l, "X0", H5T_NATIVE_DOUBLE, 2, d, fr->buf);
    }
    free(iv);
    if (l >= 0) H5Gclose(l);
  }
  if (!fail && fr->nscaf) {
    hid_t sc = H5Gcreate2(m, "scaffold", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int *pts = malloc(fr->nscaf * sizeof *pts);
    fail = sc < 0 || !pts;
    if (!fail) {
      for (size_t v = 0; v < fr->nscaf; v++) pts[v] = (int)v;
      fail |= write_ints(sc, "vertex", 1, fr->nscaf, 0, fr->scaf);
      fail |= write_ints(sc, "points", 1, fr->nscaf, 0, pts);
    }
    free(pts);
    if (sc >= 0) H5Gclose(sc);
  }
  H5Gclose(m);
  return fail ? -1 : 0;
}

/* ---- the XDMF ------------------------------------------------------------------------ */

static void item(FILE *o, const char *h5, const char *dims, const char *type, int prec, const char *path) {
  fprintf(o,
          "          <DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">%s:%s</DataItem>\n",
          dims, type, prec, h5, path);
}

static void attr(FILE *o, const char *h5, const char *name, const char *kind, const char *centre, const char *dims,
                 int prec, const char *path) {
  fprintf(o, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"%s\">\n", name, kind, centre);
  item(o, h5, dims, "Float", prec, path);
  fprintf(o, "        </Attribute>\n");
}

/* The parts of the file, one temporal collection each, in this order: the leaflets, the
 * slices, the scaffold, the markers, their springs, their surface, the 3-D field (field
 * frames only). */
enum { PART_LEAFLETS, PART_SLICE, PART_SCAFFOLD, PART_MARKERS, PART_SPRINGS, PART_SURFACE, PART_FIELD };

/* The markers' geometry and displacement of frame group fg (markers, springs, surface). */
static void xdmf_markers(FILE *o, const ibv_frames *fr, const char *fg) {
  const char *h5 = fr->h5_name;
  char d[128], path[200];
  fprintf(o, "        <Geometry GeometryType=\"XYZ\">\n");
  snprintf(d, sizeof d, "%zu 3", fr->nm);
  snprintf(path, sizeof path, "%s/markers/X", fg);
  item(o, h5, d, "Float", 8, path);
  fprintf(o, "        </Geometry>\n");
  snprintf(path, sizeof path, "%s/markers/displacement", fg);
  attr(o, h5, "displacement", "Vector", "Node", d, 8, path);
  if (fr->mshape) {
    snprintf(d, sizeof d, "%zu", fr->nm);
    fprintf(o, "        <Attribute Name=\"shape\" AttributeType=\"Scalar\" Center=\"Node\">\n");
    item(o, h5, d, "Int", 4, "/mesh/markers/shape");
    fprintf(o, "        </Attribute>\n");
  }
}

static void xdmf_part(FILE *o, const ibv_frames *fr, int part, int q) {
  static const char *names[7] = {"leaflets", "", "scaffold", "markers", "springs", "surface", "field"};
  const char *h5 = fr->h5_name, *pname = part == PART_SLICE ? fr->slice_name[q] : names[part];
  const ibv_grid *g = &fr->g;
  int nx = g->n[0], ny = g->n[1], nz = g->n[2];
  char d[128], path[200];
  fprintf(o, "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", pname);
  for (long r = 0; r < fr->nrec; r++) {
    const frame_rec *fm = &fr->rec[r];
    if (part == PART_FIELD && !fm->field) continue;
    char fg[64];
    snprintf(fg, sizeof fg, "/frames/%06ld", r);
    fprintf(o, "      <Grid Name=\"%s_%06ld\" GridType=\"Uniform\">\n", pname, r);
    fprintf(o, "        <Time Value=\"%.9g\"/>\n", fm->t);
    if (part == PART_LEAFLETS) {
      fprintf(o, "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"%zu\">\n", fr->nq);
      snprintf(d, sizeof d, "%zu 4", fr->nq);
      item(o, h5, d, "Int", 4, "/mesh/leaflet/quads");
      fprintf(o, "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n");
      snprintf(d, sizeof d, "%zu 3", fr->nv);
      snprintf(path, sizeof path, "%s/leaflet/X", fg);
      item(o, h5, d, "Float", 8, path);
      fprintf(o, "        </Geometry>\n");
      snprintf(path, sizeof path, "%s/leaflet/displacement", fg);
      attr(o, h5, "displacement", "Vector", "Node", d, 8, path);
      snprintf(d, sizeof d, "%zu", fr->nv);
      static const char *sc[4] = {"strain_circ", "strain_radial", "tension_circ", "tension_radial"};
      for (int q = 0; q < 4; q++) {
        snprintf(path, sizeof path, "%s/leaflet/%s", fg, sc[q]);
        attr(o, h5, sc[q], "Scalar", "Node", d, 8, path);
      }
      fprintf(o, "        <Attribute Name=\"layer\" AttributeType=\"Scalar\" Center=\"Node\">\n");
      item(o, h5, d, "Int", 4, "/mesh/leaflet/layer");
      fprintf(o, "        </Attribute>\n");
    } else if (part == PART_SLICE) {
      const char *sl = fr->slice_name[q];
      int a = fr->slice_axis[q], b0 = a == 0 ? 1 : 0, b1 = a == 2 ? 1 : 2;
      int n0 = g->n[b0], n1 = g->n[b1];
      size_t nc = (size_t)n0 * (size_t)n1, np = (size_t)(n0 + 1) * (size_t)(n1 + 1);
      fprintf(o, "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"%zu\">\n", nc);
      snprintf(d, sizeof d, "%zu 4", nc);
      snprintf(path, sizeof path, "/mesh/%s/quads", sl);
      item(o, h5, d, "Int", 4, path);
      fprintf(o, "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n");
      snprintf(d, sizeof d, "%zu 3", np);
      snprintf(path, sizeof path, "/mesh/%s/XYZ", sl);
      item(o, h5, d, "Float", 8, path);
      fprintf(o, "        </Geometry>\n");
      snprintf(d, sizeof d, "%d %d 3", n1, n0);
      snprintf(path, sizeof path, "%s/%s/velocity", fg, sl);
      attr(o, h5, "velocity", "Vector", "Cell", d, 8, path);
      snprintf(d, sizeof d, "%d %d", n1, n0);
      snprintf(path, sizeof path, "%s/%s/pressure", fg, sl);
      attr(o, h5, "pressure", "Scalar", "Cell", d, 8, path);
    } else if (part == PART_SCAFFOLD) {
      fprintf(o, "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\" NodesPerElement=\"1\">\n",
              fr->nscaf);
      snprintf(d, sizeof d, "%zu", fr->nscaf);
      item(o, h5, d, "Int", 4, "/mesh/scaffold/points");
      fprintf(o, "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n");
      snprintf(d, sizeof d, "%zu 3", fr->nscaf);
      snprintf(path, sizeof path, "%s/scaffold/X", fg);
      item(o, h5, d, "Float", 8, path);
      fprintf(o, "        </Geometry>\n");
    } else if (part == PART_MARKERS) {
      fprintf(o, "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\" NodesPerElement=\"1\">\n",
              fr->nm);
      snprintf(d, sizeof d, "%zu", fr->nm);
      item(o, h5, d, "Int", 4, "/mesh/markers/points");
      fprintf(o, "        </Topology>\n");
      xdmf_markers(o, fr, fg);
    } else if (part == PART_SPRINGS || part == PART_SURFACE) {
      int tri = part == PART_SURFACE;
      size_t ne = tri ? fr->ntri : fr->nseg;
      fprintf(o, "        <Topology TopologyType=\"%s\" NumberOfElements=\"%zu\"%s>\n", tri ? "Triangle" : "Polyline",
              ne, tri ? "" : " NodesPerElement=\"2\"");
      snprintf(d, sizeof d, "%zu %d", ne, tri ? 3 : 2);
      item(o, h5, d, "Int", 4, tri ? "/mesh/markers/triangles" : "/mesh/markers/segments");
      fprintf(o, "        </Topology>\n");
      xdmf_markers(o, fr, fg);
    } else {
      /* nodes at the cell corners, data on the cells; XDMF orders z, y, x */
      fprintf(o, "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"%d %d %d\"/>\n", nz + 1, ny + 1, nx + 1);
      fprintf(o, "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n");
      fprintf(o,
              "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">%.17g %.17g "
              "%.17g</DataItem>\n",
              g->lo[2], g->lo[1], g->lo[0]);
      fprintf(o,
              "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">%.17g %.17g "
              "%.17g</DataItem>\n",
              g->h, g->h, g->h);
      fprintf(o, "        </Geometry>\n");
      snprintf(d, sizeof d, "%d %d %d 3", nz, ny, nx);
      snprintf(path, sizeof path, "%s/field/velocity", fg);
      attr(o, h5, "velocity", "Vector", "Cell", d, 4, path);
      snprintf(d, sizeof d, "%d %d %d", nz, ny, nx);
      snprintf(path, sizeof path, "%s/field/pressure", fg);
      attr(o, h5, "pressure", "Scalar", "Cell", d, 4, path);
    }
    fprintf(o, "      </Grid>\n");
  }
  fprintf(o, "    </Grid>\n");
}

static int write_xdmf(const ibv_frames *fr, ibv_err *err) {
  char tmp[640];
  snprintf(tmp, sizeof tmp, "%s.tmp", fr->xdmf_path);
  FILE *o = fopen(tmp, "w");
  if (!o) return ibv_fail(err, IBV_EIO, "frames: cannot write %s: %s", tmp, strerror(errno));
  fprintf(o, "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n");
  fprintf(o, "<!-- %s frames: the data are in %s (layout: src/cardio/frames.h, README) -->\n", fr->program,
          fr->h5_name);
  fprintf(o, "<Xdmf Version=\"2.0\">\n  <Domain>\n");
  if (fr->nv) xdmf_part(o, fr, PART_LEAFLETS, 0);
  for (int q = 0; q < fr->nslices; q++) xdmf_part(o, fr, PART_SLICE, q);
  if (fr->nscaf) xdmf_part(o, fr, PART_SCAFFOLD, 0);
  if (fr->nm) xdmf_part(o, fr, PART_MARKERS, 0);
  if (fr->nseg) xdmf_part(o, fr, PART_SPRINGS, 0);
  if (fr->ntri) xdmf_part(o, fr, PART_SURFACE, 0);
  if (fr->per_field) xdmf_part(o, fr, PART_FIELD, 0);
  fprintf(o, "  </Domain>\n</Xdmf>\n");
  int bad = ferror(o);
  bad |= fclose(o) != 0;
  if (bad || rename(tmp, fr->xdmf_path) != 0) {
    remove(tmp);
    return ibv_fail(err, IBV_EIO, "frames: cannot write %s", fr->xdmf_path);
  }
  return IBV_OK;
}

/* ---- create ------------------------------------------------------------------------- */

static int copy_ints(int **dst, const int *src, size_t n) {
  if (!n) return 0;
  *dst = malloc(n * sizeof **dst);
  if (!*dst) return -1;
  memcpy(*dst, src, n * sizeof **dst);
  return 0;
}

int ibv_frames_open(ibv_frames **out, const char *prefix, const ibv_frames_params *p, const ibv_frames_source *src,
                    ibv_err *err) {
  *out = NULL;
  if (!(p->frame_interval > 0) || !isfinite(p->frame_interval))
    return ibv_fail(err, IBV_EINPUT, "frames: frame_interval = %g, expected > 0 (s)", p->frame_interval);
  if (!(p->field_interval >= 0) || !isfinite(p->field_interval))
    return ibv_fail(err, IBV_EINPUT, "frames: field_interval = %g, expected >= 0 (s; 0: none)", p->field_interval);
  if (!(src->dt > 0)) return ibv_fail(err, IBV_EINPUT, "frames: dt = %g, expected > 0 (s)", src->dt);
  long per_frame = (long)fmax(1, floor(p->frame_interval / src->dt + 0.5));
  /* a field every r frames, r = round(field_interval / frame_interval) */
  double ratio = p->field_interval / p->frame_interval;
  if (p->field_interval > 0 && ratio < 1 - 1e-9)
    return ibv_fail(err, IBV_EINPUT, "frames: field_interval = %g s, expected >= frame_interval = %g s (or 0: none)",
                    p->field_interval, p->frame_interval);
  long per_field = p->field_interval > 0 ? per_frame * (long)floor(ratio + 0.5) : 0;
  if (!p->design_path && src->n && !src->X0)
    return ibv_fail(err, IBV_EINPUT, "frames: the run has a structure: give its design file");
  if (src->nslices < 0 || src->nslices > IBV_FRAMES_MAXSLICES || src->nattr < 0 || src->nattr > IBV_FRAMES_MAXATTR)
    return ibv_fail(err, IBV_EINPUT, "frames: %d slices and %d frame attributes, expected at most %d and %d",
                    src->nslices, src->nattr, IBV_FRAMES_MAXSLICES, IBV_FRAMES_MAXATTR);
  const ibv_grid *g = ibv_fluid_grid(src->fluid);
  for (int q = 0; q < src->nslices; q++) {
    int a = src->slice_axis[q];
    if (a < 0 || a > 2 || !(src->slice_at[q] >= g->lo[a] && src->slice_at[q] <= g->lo[a] + g->n[a] * g->h))
      return ibv_fail(err, IBV_EINPUT,
                      "frames: slice %d: axis %d at %g cm, expected an axis 0..2 and a plane in the box", q, a,
                      src->slice_at[q]);
  }
  for (size_t e = 0; e < 2 * src->nseg + 3 * src->ntri; e++) {
    int v = e < 2 * src->nseg ? src->segments[e] : src->triangles[e - 2 * src->nseg];
    if (v < 0 || (size_t)v >= src->n)
      return ibv_fail(err, IBV_EINPUT, "frames: a segment or triangle names marker %d of %zu", v, src->n);
  }
  ibv_frames *fr = calloc(1, sizeof *fr);
  if (!fr) return ibv_fail(err, IBV_ENOMEM, "frames: out of memory");
  fr->file = -1;
  fr->p = *p;
  fr->per_frame = per_frame;
  fr->per_field = per_field;
  fr->g = *g;
  fr->dt = src->dt;
  snprintf(fr->program, sizeof fr->program, "%s", src->program ? src->program : "ibvalve");
  fr->nslices = src->nslices;
  for (int q = 0; q < src->nslices; q++) {
    fr->slice_axis[q] = src->slice_axis[q];
    fr->slice_at[q] = src->slice_at[q];
    snprintf(fr->slice_name[q], sizeof fr->slice_name[q], "%s", src->slice_name[q]);
  }
  fr->nattr = src->nattr;
  for (int q = 0; q < src->nattr; q++) snprintf(fr->attr_name[q], sizeof fr->attr_name[q], "%s", src->attr_name[q]);
  snprintf(fr->h5_path, sizeof fr->h5_path, "%s_frames.h5", prefix);
  snprintf(fr->xdmf_path, sizeof fr->xdmf_path, "%s.xdmf", prefix);
  const char *slash = strrchr(fr->h5_path, '/'); /* the XDMF sits beside the HDF5 file */
  snprintf(fr->h5_name, sizeof fr->h5_name, "%s", slash ? slash + 1 : fr->h5_path);
  int rc = p->design_path ? read_design(fr, src->n, err) : IBV_OK;
  if (rc) {
    ibv_frames_free(fr);
    return rc;
  }
  if (!p->design_path && src->n) {
    fr->nm = src->n;
    fr->nseg = src->nseg;
    fr->ntri = src->ntri;
    fr->mX0 = malloc(3 * fr->nm * sizeof *fr->mX0);
    int bad = !fr->mX0 || copy_ints(&fr->seg, src->segments, 2 * fr->nseg) ||
              copy_ints(&fr->tri, src->triangles, 3 * fr->ntri) ||
              (src->shape && copy_ints(&fr->mshape, src->shape, fr->nm));
    if (bad) {
      ibv_frames_free(fr);
      return ibv_fail(err, IBV_ENOMEM, "frames: out of memory");
    }
    memcpy(fr->mX0, src->X0, 3 * fr->nm * sizeof *fr->mX0);
  }
  size_t nx = (size_t)fr->g.n[0], ny = (size_t)fr->g.n[1], nz = (size_t)fr->g.n[2];
  size_t big = 3 * nz * ny;
  if (3 * ny * nx > big) big = 3 * ny * nx;
  if (3 * nz * nx > big) big = 3 * nz * nx;
  if (3 * fr->nv > big) big = 3 * fr->nv;
  if (3 * fr->nscaf > big) big = 3 * fr->nscaf;
  if (3 * fr->nm > big) big = 3 * fr->nm;
  fr->buf = malloc(big * sizeof *fr->buf);
  fr->fbuf = per_field ? malloc(3 * nx * ny * nz * sizeof *fr->fbuf) : NULL;
  if (!fr->buf || (per_field && !fr->fbuf)) {
    ibv_frames_free(fr);
    return ibv_fail(err, IBV_ENOMEM, "frames: out of memory");
  }
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  fr->file = H5Fcreate(fr->h5_path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  int fail = fr->file < 0;
  if (!fail) {
    int version = 1, n[3] = {fr->g.n[0], fr->g.n[1], fr->g.n[2]}, spf = (int)per_frame;
    fail |= ibv_h5_write_attr(fr->file, "layout_version", H5T_NATIVE_INT, 1, &version);
    fail |= ibv_h5_write_attr(fr->file, "n_cells", H5T_NATIVE_INT, 3, n);
    fail |= ibv_h5_write_attr(fr->file, "h_cm", H5T_NATIVE_DOUBLE, 1, &fr->g.h);
    fail |= ibv_h5_write_attr(fr->file, "lo_cm", H5T_NATIVE_DOUBLE, 3, fr->g.lo);
    fail |= ibv_h5_write_attr(fr->file, "dt_s", H5T_NATIVE_DOUBLE, 1, &fr->dt);
    fail |= ibv_h5_write_attr(fr->file, "frame_interval_s", H5T_NATIVE_DOUBLE, 1, &p->frame_interval);
    fail |= ibv_h5_write_attr(fr->file, "field_interval_s", H5T_NATIVE_DOUBLE, 1, &p->field_interval);
    fail |= ibv_h5_write_attr(fr->file, "steps_per_frame", H5T_NATIVE_INT, 1, &spf);
    fail |= write_mesh(fr);
    if (!fail) {
      hid_t gr = H5Gcreate2(fr->file, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      fail = gr < 0;
      if (gr >= 0) H5Gclose(gr);
    }
    fail |= H5Fflush(fr->file, H5F_SCOPE_GLOBAL) < 0;
  }
  ibv_h5_quiet_end(&q);
  if (fail) {
    rc = ibv_fail(err, IBV_EIO, "frames: cannot write %s", fr->h5_path);
    ibv_frames_free(fr);
    return rc;
  }
  rc = write_xdmf(fr, err);
  if (rc) {
    ibv_frames_free(fr);
    return rc;
  }
  *out = fr;
  return IBV_OK;
}

/* The valve run's frames: the planes x = 0 and z = 0 and the _bc.dat values of the step. */
static const char *fsi_attr[4] = {"P_lv_mmHg", "P_ao_mmHg", "P_wk_mmHg", "Q_ml_s"};

int ibv_frames_create(ibv_frames **out, const char *prefix, const ibv_frames_params *p, const ibv_fsi *f,
                      ibv_err *err) {
  ibv_frames_source src;
  memset(&src, 0, sizeof src);
  src.fluid = ibv_fsi_fluid(f);
  src.dt = ibv_fsi_params_get(f)->dt;
  src.n = ibv_fsi_markers(f);
  src.nslices = 2;
  src.slice_axis[0] = 0;
  src.slice_axis[1] = 2;
  snprintf(src.slice_name[0], sizeof src.slice_name[0], "slice_x0");
  snprintf(src.slice_name[1], sizeof src.slice_name[1], "slice_z0");
  src.nattr = 4;
  for (int q = 0; q < 4; q++) snprintf(src.attr_name[q], sizeof src.attr_name[q], "%s", fsi_attr[q]);
  src.program = "ibvalve fsi";
  return ibv_frames_open(out, prefix, p, &src, err);
}

/* ---- one frame ---------------------------------------------------------------------- */

static int write_leaflet(ibv_frames *fr, hid_t fg, const double *X) {
  hid_t l = H5Gcreate2(fg, "leaflet", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (l < 0) return -1;
  size_t nv = fr->nv;
  double *b = fr->buf;
  hsize_t d2[2] = {nv, 3}, d1[1] = {nv};
  int fail = 0;
  for (size_t v = 0; v < nv; v++)
    for (int d = 0; d < 3; d++) b[3 * v + d] = X[3 * (size_t)fr->vertex[v] + (size_t)d];
  fail |= ibv_h5_write_dataset(l, "X", H5T_NATIVE_DOUBLE, 2, d2, b);
  for (size_t v = 0; v < nv; v++)
    for (int d = 0; d < 3; d++) b[3 * v + d] -= fr->s.X[3 * (size_t)fr->vertex[v] + (size_t)d];
  fail |= ibv_h5_write_dataset(l, "displacement", H5T_NATIVE_DOUBLE, 2, d2, b);
  /* b[4 q + 0/1] sums of strain, tension; the counts in b[4 q + 2/3] per direction q, written
   * as nv arrays: strain_circ, strain_radial, tension_circ, tension_radial */
  double *acc = calloc(8 * nv, sizeof *acc);
  if (!acc) {
    H5Gclose(l);
    return -1;
  }
  const ibv_structure *s = &fr->s;
  for (size_t e = 0; e < s->ns; e++) {
    int q = fr->kind[e];
    if (q != IBV_KIND_LEAFLET_CIRC && q != IBV_KIND_LEAFLET_RADIAL) continue;
    int a = s->ends[2 * e], c = s->ends[2 * e + 1];
    if (fr->mesh_of[a] < 0 && fr->mesh_of[c] < 0) continue;
    double D[3], L2 = 0;
    for (int d = 0; d < 3; d++) {
      D[d] = X[3 * (size_t)c + (size_t)d] - X[3 * (size_t)a + (size_t)d];
      L2 += D[d] * D[d];
    }
    double L = sqrt(L2);
    double lambda = s->law[e] == IBV_SPRING_EXP_CIRC ? s->lambda_circ : s->lambda_radial;
    double strain = L / s->rest[e] - 1, T = ibv_spring_tension_rate(s->law[e], s->kappa[e], s->rest[e], lambda, L);
    int ends[2] = {fr->mesh_of[a], fr->mesh_of[c]};
    for (int w = 0; w < 2; w++) {
      if (ends[w] < 0) continue;
      double *r = acc + 8 * (size_t)ends[w] + 4 * (size_t)q;
      r[0] += strain;
      r[1] += T;
      r[2] += 1;
    }
  }
  static const char *names[4] = {"strain_circ", "strain_radial", "tension_circ", "tension_radial"};
  for (int o = 0; o < 4; o++) {
    int q = o % 2, which = o / 2;
    for (size_t v = 0; v < nv; v++) {
      const double *r = acc + 8 * v + 4 * (size_t)q;
      b[v] = r[2] > 0 ? r[which] / r[2] : NAN;
    }
    fail |= ibv_h5_write_dataset(l, names[o], H5T_NATIVE_DOUBLE, 1, d1, b);
  }
  free(acc);
  H5Gclose(l);
  return fail ? -1 : 0;
}

/* Slice s of the frame: the plane normal to its axis a at its coordinate, n1 outer, n0 inner
 * (the other axes). */
static int write_slice(ibv_frames *fr, hid_t fg, int s, const ibv_fluid *fl) {
  int a = fr->slice_axis[s], b0 = a == 0 ? 1 : 0, b1 = a == 2 ? 1 : 2;
  double at_ = fr->slice_at[s];
  int n0 = fr->g.n[b0], n1 = fr->g.n[b1];
  hid_t sg = H5Gcreate2(fg, fr->slice_name[s], H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (sg < 0) return -1;
  double *b = fr->buf;
  int fail = 0;
  for (int q = 0; q < n1; q++)
    for (int p = 0; p < n0; p++) {
      int idx[3] = {0, 0, 0};
      idx[b0] = p;
      idx[b1] = q;
      for (int c = 0; c < 3; c++)
        b[3 * ((size_t)q * (size_t)n0 + (size_t)p) + (size_t)c] = ibv_frames_sample(fl, c, a, at_, idx);
    }
  hsize_t d3[3] = {(hsize_t)n1, (hsize_t)n0, 3};
  fail |= ibv_h5_write_dataset(sg, "velocity", H5T_NATIVE_DOUBLE, 3, d3, b);
  for (int q = 0; q < n1; q++)
    for (int p = 0; p < n0; p++) {
      int idx[3] = {0, 0, 0};
      idx[b0] = p;
      idx[b1] = q;
      b[(size_t)q * (size_t)n0 + (size_t)p] = ibv_frames_sample(fl, IBV_CELL, a, at_, idx);
    }
  fail |= ibv_h5_write_dataset(sg, "pressure", H5T_NATIVE_DOUBLE, 2, d3, b);
  H5Gclose(sg);
  return fail ? -1 : 0;
}

static int write_field(ibv_frames *fr, hid_t fg, const ibv_fluid *fl) {
  hid_t s = H5Gcreate2(fg, "field", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (s < 0) return -1;
  int nx = fr->g.n[0], ny = fr->g.n[1], nz = fr->g.n[2];
  float *b = fr->fbuf;
  for (int k = 0; k < nz; k++)
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++) {
        size_t cell = (size_t)i + (size_t)nx * ((size_t)j + (size_t)ny * (size_t)k);
        int idx[3] = {i, j, k};
        for (int c = 0; c < 3; c++) b[3 * cell + (size_t)c] = (float)centred(fl, c, -1, idx);
      }
  hsize_t d4[4] = {(hsize_t)nz, (hsize_t)ny, (hsize_t)nx, 3};
  int fail = ibv_h5_write_dataset(s, "velocity", H5T_NATIVE_FLOAT, 4, d4, b);
  for (int k = 0; k < nz; k++)
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++)
        b[(size_t)i + (size_t)nx * ((size_t)j + (size_t)ny * (size_t)k)] = (float)at(fl, IBV_CELL, i, j, k);
  fail |= ibv_h5_write_dataset(s, "pressure", H5T_NATIVE_FLOAT, 3, d4, b);
  H5Gclose(s);
  return fail ? -1 : 0;
}

int ibv_frames_due(const ibv_frames *fr, long step) {
  return step % fr->per_frame == 0 && !(fr->nrec && fr->rec[fr->nrec - 1].step >= step);
}

int ibv_frames_put(ibv_frames *fr, const ibv_frames_now *now, ibv_err *err) {
  if (!ibv_frames_due(fr, now->step)) return IBV_OK;
  if (fr->nrec == fr->caprec) {
    long cap = fr->caprec ? 2 * fr->caprec : 64;
    frame_rec *r = realloc(fr->rec, (size_t)cap * sizeof *r);
    if (!r) return ibv_fail(err, IBV_ENOMEM, "frames: out of memory");
    fr->rec = r;
    fr->caprec = cap;
  }
  int field = fr->per_field && now->step % fr->per_field == 0;
  const ibv_fluid *fl = now->fluid;
  const double *X = now->X;
  char name[64];
  snprintf(name, sizeof name, "frames/%06ld", fr->nrec);
  ibv_h5_quiet q;
  ibv_h5_quiet_begin(&q);
  hid_t g = H5Gcreate2(fr->file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int fail = g < 0;
  if (!fail) {
    double stepd = (double)now->step;
    fail |= ibv_h5_write_attr(g, "step", H5T_NATIVE_DOUBLE, 1, &stepd);
    fail |= ibv_h5_write_attr(g, "t_s", H5T_NATIVE_DOUBLE, 1, &now->t);
    for (int a = 0; a < fr->nattr; a++)
      fail |= ibv_h5_write_attr(g, fr->attr_name[a], H5T_NATIVE_DOUBLE, 1, &now->attr[a]);
    fail |= ibv_h5_write_attr(g, "field", H5T_NATIVE_INT, 1, &field);
    if (fr->nv && X) fail |= write_leaflet(fr, g, X);
    if (fr->nscaf && X) {
      hid_t sc = H5Gcreate2(g, "scaffold", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      fail |= sc < 0;
      if (sc >= 0) {
        for (size_t p = 0; p < fr->nscaf; p++)
          for (int d = 0; d < 3; d++) fr->buf[3 * p + d] = X[3 * (size_t)fr->scaf[p] + (size_t)d];
        hsize_t d2[2] = {fr->nscaf, 3};
        fail |= ibv_h5_write_dataset(sc, "X", H5T_NATIVE_DOUBLE, 2, d2, fr->buf);
        H5Gclose(sc);
      }
    }
    if (fr->nm && X) {
      hid_t mk = H5Gcreate2(g, "markers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      fail |= mk < 0;
      if (mk >= 0) {
        hsize_t d2[2] = {fr->nm, 3};
        fail |= ibv_h5_write_dataset(mk, "X", H5T_NATIVE_DOUBLE, 2, d2, X);
        for (size_t k = 0; k < 3 * fr->nm; k++) fr->buf[k] = X[k] - fr->mX0[k];
        fail |= ibv_h5_write_dataset(mk, "displacement", H5T_NATIVE_DOUBLE, 2, d2, fr->buf);
        H5Gclose(mk);
      }
    }
    for (int s = 0; s < fr->nslices; s++) fail |= write_slice(fr, g, s, fl);
    if (field) fail |= write_field(fr, g, fl);
    H5Gclose(g);
    fail |= H5Fflush(fr->file, H5F_SCOPE_GLOBAL) < 0;
  }
  ibv_h5_quiet_end(&q);
  if (fail)
    return ibv_fail(err, IBV_EIO, "frames: %s: cannot write frame %ld (step %ld)", fr->h5_path, fr->nrec, now->step);
  fr->rec[fr->nrec].step = now->step;
  fr->rec[fr->nrec].t = now->t;
  fr->rec[fr->nrec].field = field;
  fr->nrec++;
  return write_xdmf(fr, err);
}

int ibv_frames_write(ibv_frames *fr, const ibv_fsi *f, ibv_err *err) {
  ibv_fsi_state st;
  ibv_fsi_state_get(f, &st);
  if (!ibv_frames_due(fr, st.step)) return IBV_OK;
  ibv_frames_now now = {st.step, st.t, ibv_fsi_fluid(f), ibv_fsi_positions(f), {0}};
  now.attr[0] = st.P_lv / IBV_MMHG;
  now.attr[1] = st.P_ao / IBV_MMHG;
  now.attr[2] = st.P_wk / IBV_MMHG;
  now.attr[3] = st.Q;
  return ibv_frames_put(fr, &now, err);
}
