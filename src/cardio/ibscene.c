/* ibscene.c -- reading and checking general IB scene files with libconfig (see ibscene.h). */
#include "cardio/ibscene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cardio/sceneconf.h"
#include "fluid/fluid.h"
#include "ib/kernel.h"

/* The key types of sceneconf.h, shortened for the tables below. */
enum { K_NUM = IBV_CONF_NUM, K_INT = IBV_CONF_INT, K_STR = IBV_CONF_STR, K_PATH = IBV_CONF_PATH, K_RAW = IBV_CONF_RAW };

static int axis_from_name(const char *s) {
  if (!strcmp(s, "x")) return 0;
  if (!strcmp(s, "y")) return 1;
  if (!strcmp(s, "z")) return 2;
  return -1;
}

static int read_box(ibv_ibscene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  config_setting_t *cells = NULL, *size = NULL, *lo = NULL, *bnd = NULL;
  const ibv_conf_key keys[] = {
      {"cells", K_RAW, &cells}, {"size", K_RAW, &size}, {"lo", K_RAW, &lo}, {"boundary", K_RAW, &bnd}};
  int rc = ibv_conf_keys(g, "group 'box'", keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = config_setting_source_line(g);
  if (!cells || !size) return ibv_fail(err, IBV_EINPUT, "%s:%d: box: 'cells' and 'size' are required", src, line);
  int dim = config_setting_length(cells), cl = config_setting_source_line(cells);
  if (config_setting_type(cells) != CONFIG_TYPE_ARRAY || (dim != 2 && dim != 3))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: box: cells expects 2 (a 2-D scene) or 3 integers", src, cl);
  sc->dim = dim;
  sc->cells[2] = 1;
  for (int a = 0; a < dim; a++) {
    config_setting_t *e = config_setting_get_elem(cells, (unsigned)a);
    if (config_setting_type(e) != CONFIG_TYPE_INT || config_setting_get_int(e) < 1)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: box: cells expects integers >= 1", src, cl);
    sc->cells[a] = config_setting_get_int(e);
  }
  if ((rc = ibv_conf_vec(size, dim, sc->size, src, err))) return rc;
  if (lo && (rc = ibv_conf_vec(lo, dim, sc->lo, src, err))) return rc;
  double h = sc->size[0] / sc->cells[0];
  for (int a = 0; a < dim; a++) {
    if (!(sc->size[a] > 0))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: box: size[%d] = %g, expected > 0 (cm)", src, line, a, sc->size[a]);
    double ha = sc->size[a] / sc->cells[a];
    if (fabs(ha - h) > 1e-12 * h)
      return ibv_fail(err, IBV_EINPUT,
                      "%s:%d: box: size/cells gives h = %g on x but %g on axis %d (cells are cubic: one h)", src, line,
                      h, ha, a);
  }
  sc->h = h;
  if (dim == 2) {
    sc->size[2] = h;
    sc->lo[2] = 0;
    sc->periodic[2] = 1;
  }
  for (int a = 0; a < 3; a++)
    if (!isfinite(sc->lo[a])) return ibv_fail(err, IBV_EINPUT, "%s:%d: box: lo must be finite", src, line);
  if (bnd) {
    int bl = config_setting_source_line(bnd);
    if (config_setting_length(bnd) != dim)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: box: boundary expects %d strings \"periodic\" or \"wall\"", src, bl,
                      dim);
    for (int a = 0; a < dim; a++) {
      const char *w = config_setting_get_string_elem(bnd, a);
      if (w && !strcmp(w, "periodic"))
        sc->periodic[a] = 1;
      else if (w && !strcmp(w, "wall"))
        sc->periodic[a] = 0;
      else
        return ibv_fail(err, IBV_EINPUT, "%s:%d: box: boundary[%d]: expected \"periodic\" or \"wall\"", src, bl, a);
    }
  }
  return IBV_OK;
}

static int read_fluid(ibv_ibscene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  char conv[32] = "upwind3";
  const ibv_conf_key keys[] = {
      {"rho", K_NUM, &sc->rho}, {"mu", K_NUM, &sc->mu}, {"convection", K_STR, conv}, {"threads", K_INT, &sc->threads}};
  int rc = ibv_conf_keys(g, "group 'fluid'", keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = config_setting_source_line(g);
  if (!strcmp(conv, "upwind3"))
    sc->convection = IBV_CONV_UPWIND3;
  else if (!strcmp(conv, "centred"))
    sc->convection = IBV_CONV_CENTRED;
  else if (!strcmp(conv, "none"))
    sc->convection = IBV_CONV_NONE;
  else
    return ibv_fail(err, IBV_EINPUT, "%s:%d: fluid: convection '%s', expected upwind3, centred or none", src, line,
                    conv);
  if (!(sc->rho > 0) || !(sc->mu > 0) || sc->threads < 1)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: fluid: expected rho > 0 (g/cm^3), mu > 0 (poise), threads >= 1", src,
                    line);
  return IBV_OK;
}

static int read_shape(ibv_ibscene *sc, config_setting_t *g, ibv_ibshape *p, const char *src, ibv_err *err) {
  char kind[32] = "";
  config_setting_t *centre = NULL, *from = NULL, *to = NULL;
  memset(p, 0, sizeof *p);
  p->spacing = 0.5;
  p->rest_fraction = 1;
  p->layers = 1;
  p->layer_spacing = 0.5;
  p->level = 3;
  p->line = config_setting_source_line(g);
  const ibv_conf_key keys[] = {
      {"shape", K_STR, kind},
      {"centre", K_RAW, &centre},
      {"a", K_NUM, &p->a},
      {"b", K_NUM, &p->b},
      {"radius", K_NUM, &p->radius},
      {"from", K_RAW, &from},
      {"to", K_RAW, &to},
      {"n", K_INT, &p->n},
      {"spacing", K_NUM, &p->spacing},
      {"tension", K_NUM, &p->tension},
      {"modulus", K_NUM, &p->modulus},
      {"rest_fraction", K_NUM, &p->rest_fraction},
      {"stiffness", K_NUM, &p->stiffness},
      {"bend", K_NUM, &p->bend},
      {"clamp", K_INT, &p->clamp},
      {"target_stiffness", K_NUM, &p->target_stiffness},
      {"layers", K_INT, &p->layers},
      {"layer_spacing", K_NUM, &p->layer_spacing},
      {"level", K_INT, &p->level},
      {"length", K_NUM, &p->length},
      {"rings", K_INT, &p->rings},
      {"axial_modulus", K_NUM, &p->axial_modulus},
      {"path", K_PATH, p->path},
  };
  int rc = ibv_conf_keys(g, "a structure entry", keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = p->line, d = sc->dim;
  if (centre && (rc = ibv_conf_vec(centre, d, p->centre, src, err))) return rc;
  if (from && (rc = ibv_conf_vec(from, d, p->from, src, err))) return rc;
  if (to && (rc = ibv_conf_vec(to, d, p->to, src, err))) return rc;
  if (d == 2) p->centre[2] = p->from[2] = p->to[2] = sc->lo[2] + 0.5 * sc->h;
  if (p->n < 0 || !(p->spacing > 0) || p->tension < 0 || p->modulus < 0 || p->stiffness < 0 || p->bend < 0 ||
      p->target_stiffness < 0)
    return ibv_fail(err, IBV_EINPUT,
                    "%s:%d: structure: expected n >= 0, spacing > 0 and stiffnesses, tension, modulus >= 0", src, line);
  if (!strcmp(kind, "ellipse")) {
    p->kind = IBV_IBSHAPE_ELLIPSE;
    if (d != 2) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: an ellipse needs a 2-D box", src, line);
    if (p->radius > 0 && p->a == 0 && p->b == 0) p->a = p->b = p->radius;
    if (!(p->a > 0) || !(p->b > 0))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: ellipse needs a > 0 and b > 0 (or radius > 0), cm", src,
                      line);
    if (p->tension == 0 && p->modulus == 0)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: ellipse needs tension > 0 or modulus > 0 (dyn/cm)", src,
                      line);
    if (!(p->rest_fraction > 0 && p->rest_fraction <= 1))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: rest_fraction = %g, expected in (0, 1]", src, line,
                      p->rest_fraction);
  } else if (!strcmp(kind, "line")) {
    p->kind = IBV_IBSHAPE_LINE;
    if (d != 2) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: a line needs a 2-D box", src, line);
    if (!from || !to) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: line needs 'from' and 'to'", src, line);
    if (p->layers < 1 || p->clamp < -1 || !(p->layer_spacing > 0))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: line needs layers >= 1, clamp >= -1, layer_spacing > 0", src,
                      line);
    if (p->clamp != 0 && !(p->target_stiffness > 0))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: a clamped line needs target_stiffness > 0", src, line);
  } else if (!strcmp(kind, "cylinder")) {
    p->kind = IBV_IBSHAPE_CYLINDER;
    if (d != 3) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: a cylinder needs a 3-D box", src, line);
    if (p->radius > 0 && p->a == 0 && p->b == 0) p->a = p->b = p->radius;
    if (!(p->a > 0) || !(p->b > 0))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: cylinder needs a > 0 and b > 0 (or radius > 0), cm", src,
                      line);
    if (p->tension == 0 && p->modulus == 0)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: cylinder needs tension > 0 or modulus > 0 (dyn/cm)", src,
                      line);
    if (!(p->rest_fraction > 0 && p->rest_fraction <= 1))
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: rest_fraction = %g, expected in (0, 1]", src, line,
                      p->rest_fraction);
    if (p->length == 0) p->length = sc->size[2];
    if (!(p->length > 0) || p->rings < 0 || !(p->axial_modulus >= 0))
      return ibv_fail(err, IBV_EINPUT,
                      "%s:%d: structure: cylinder needs length > 0 (cm), rings >= 0, axial_modulus >= 0 (dyn/cm)", src,
                      line);
  } else if (!strcmp(kind, "sphere")) {
    p->kind = IBV_IBSHAPE_SPHERE;
    if (d != 3) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: a sphere needs a 3-D box", src, line);
    if (!(p->radius > 0) || !(p->stiffness > 0) || p->level < 0 || p->level > 6)
      return ibv_fail(err, IBV_EINPUT,
                      "%s:%d: structure: sphere needs radius > 0 (cm), stiffness > 0 (dyn/cm), level in 0..6", src,
                      line);
  } else if (!strcmp(kind, "file")) {
    p->kind = IBV_IBSHAPE_FILE;
    if (!p->path[0]) return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: shape \"file\" needs a path", src, line);
  } else
    return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: shape '%s', expected ellipse, line, cylinder, sphere or file",
                    src, line, kind);
  return IBV_OK;
}

static int read_structure(ibv_ibscene *sc, config_setting_t *l, const char *src, ibv_err *err) {
  int line = config_setting_source_line(l), n = config_setting_length(l);
  if (config_setting_type(l) != CONFIG_TYPE_LIST)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: 'structure' must be a list: structure = ( { shape = ...; } );", src, line);
  if (n > IBV_IBSCENE_MAXSHAPES)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: %d shapes, at most %d", src, line, n, IBV_IBSCENE_MAXSHAPES);
  for (int i = 0; i < n; i++) {
    config_setting_t *e = config_setting_get_elem(l, (unsigned)i);
    if (config_setting_type(e) != CONFIG_TYPE_GROUP)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: structure: entry %d must be a group { shape = ...; }", src,
                      config_setting_source_line(e), i);
    int rc = read_shape(sc, e, &sc->shape[i], src, err);
    if (rc) return rc;
  }
  sc->nshapes = n;
  return IBV_OK;
}

static int read_drive(ibv_ibscene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  config_setting_t *body = NULL;
  char axis[32] = "";
  const ibv_conf_key keys[] = {
      {"body_force", K_RAW, &body}, {"pressure_jump", K_NUM, &sc->pjump}, {"axis", K_STR, axis}};
  int rc = ibv_conf_keys(g, "group 'drive'", keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = config_setting_source_line(g);
  if (body && (rc = ibv_conf_vec(body, sc->dim, sc->body, src, err))) return rc;
  if (sc->pjump != 0) {
    if (body) return ibv_fail(err, IBV_EINPUT, "%s:%d: drive: body_force or pressure_jump, not both", src, line);
    sc->pjump_axis = axis_from_name(axis);
    if (sc->pjump_axis < 0 || sc->pjump_axis >= sc->dim || !sc->periodic[sc->pjump_axis])
      return ibv_fail(err, IBV_EINPUT, "%s:%d: drive: pressure_jump needs axis = a periodic axis of the box", src,
                      line);
  } else if (axis[0])
    return ibv_fail(err, IBV_EINPUT, "%s:%d: drive: 'axis' belongs to pressure_jump", src, line);
  return IBV_OK;
}

static int read_output(ibv_ibscene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  config_setting_t *trace = NULL;
  char profile[32] = "", flux[32] = "";
  const ibv_conf_key keys[] = {{"prefix", K_PATH, sc->prefix},
                               {"trace", K_RAW, &trace},
                               {"trace_every", K_INT, &sc->trace_every},
                               {"markers_interval", K_NUM, &sc->markers_interval},
                               {"profile", K_STR, profile},
                               {"flux_axis", K_STR, flux},
                               {"frames", K_NUM, &sc->frames_interval},
                               {"fields", K_NUM, &sc->fields_interval}};
  int rc = ibv_conf_keys(g, "group 'output'", keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = config_setting_source_line(g);
  if (sc->trace_every < 1 || !(sc->markers_interval >= 0))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: output: expected trace_every >= 1, markers_interval >= 0 (s)", src, line);
  if (!(sc->frames_interval >= 0) || !(sc->fields_interval >= 0) ||
      (sc->fields_interval > 0 && !(sc->frames_interval > 0)))
    return ibv_fail(err, IBV_EINPUT,
                    "%s:%d: output: expected frames >= 0 (s; 0: none) and fields >= 0 (s; fields need frames)", src,
                    line);
  if (profile[0] && ((sc->profile_axis = axis_from_name(profile)) < 0 || sc->profile_axis >= sc->dim))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: output: profile '%s', expected an axis of the box (x, y%s)", src, line,
                    profile, sc->dim == 3 ? ", z" : "");
  if (flux[0] && ((sc->flux_axis = axis_from_name(flux)) < 0 || sc->flux_axis >= sc->dim))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: output: flux_axis '%s', expected an axis of the box", src, line, flux);
  if (trace) {
    static const char *names[] = {"area", "extent", "energy", "umax", "flux", "pressure_jump", "tip", "displacement"};
    int tl = config_setting_source_line(trace), nt = config_setting_length(trace);
    if (config_setting_type(trace) != CONFIG_TYPE_ARRAY && config_setting_type(trace) != CONFIG_TYPE_LIST)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: output: trace expects a list of names [\"area\", ...]", src, tl);
    for (int i = 0; i < nt; i++) {
      const char *w = config_setting_get_string_elem(trace, i);
      int q = -1;
      for (int j = 0; j < 8; j++)
        if (w && !strcmp(w, names[j])) q = j;
      if (q < 0)
        return ibv_fail(err, IBV_EINPUT,
                        "%s:%d: output: trace '%s', expected area, extent, energy, umax, flux, pressure_jump, tip or "
                        "displacement",
                        src, tl, w ? w : "(not a string)");
      sc->trace |= 1u << q;
    }
  }
  return IBV_OK;
}

static int read_config(ibv_ibscene *sc, config_setting_t *root, const char *src, ibv_err *err) {
  int rc = ibv_conf_version(root, src, "", err);
  if (rc) return rc;
  config_setting_t *box = config_setting_get_member(root, "box");
  if (!box || config_setting_type(box) != CONFIG_TYPE_GROUP)
    return ibv_fail(err, IBV_EINPUT, "%s:1: missing group 'box = { cells = [...]; size = [...]; };'", src);
  rc = read_box(sc, box, src, err); /* first: the dimension shapes the other groups */
  if (rc) return rc;
  int n = config_setting_length(root);
  for (int i = 0; i < n; i++) {
    config_setting_t *s = config_setting_get_elem(root, (unsigned)i);
    const char *name = config_setting_name(s);
    int line = config_setting_source_line(s);
    if (!strcmp(name, "version") || !strcmp(name, "box")) continue;
    if (!strcmp(name, "structure")) {
      if ((rc = read_structure(sc, s, src, err))) return rc;
      continue;
    }
    if (config_setting_type(s) != CONFIG_TYPE_GROUP)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: '%s' must be a group: %s = { ... };", src, line, name, name);
    if (!strcmp(name, "fluid"))
      rc = read_fluid(sc, s, src, err);
    else if (!strcmp(name, "time")) {
      const ibv_conf_key keys[] = {{"dt", K_NUM, &sc->dt}, {"t_end", K_NUM, &sc->t_end}};
      rc = ibv_conf_keys(s, "group 'time'", keys, 2, src, err);
    } else if (!strcmp(name, "ib")) {
      const ibv_conf_key keys[] = {{"kernel", K_STR, sc->kernel}};
      rc = ibv_conf_keys(s, "group 'ib'", keys, 1, src, err);
    } else if (!strcmp(name, "drive"))
      rc = read_drive(sc, s, src, err);
    else if (!strcmp(name, "output"))
      rc = read_output(sc, s, src, err);
    else
      return ibv_fail(err, IBV_EINPUT,
                      "%s:%d: unknown top-level key '%s' (expected version, box, fluid, time, ib, structure, drive, "
                      "output)",
                      src, line, name);
    if (rc) return rc;
  }
  if ((sc->trace & IBV_TRACE_FLUX) && sc->flux_axis < 0) sc->flux_axis = sc->pjump != 0 ? sc->pjump_axis : -1;
  if ((sc->trace & IBV_TRACE_FLUX) && sc->flux_axis < 0)
    return ibv_fail(err, IBV_EINPUT, "%s:1: output: trace \"flux\" needs flux_axis (or a pressure_jump axis)", src);
  ibv_err e2;
  if (ibv_ibscene_check(sc, &e2)) return ibv_fail(err, IBV_EINPUT, "%s: %s", src, e2.msg);
  return IBV_OK;
}

int ibv_ibscene_check(const ibv_ibscene *sc, ibv_err *err) {
  if (!(sc->dt > 0)) return ibv_fail(err, IBV_EINPUT, "time: dt = %g, expected dt > 0 (s)", sc->dt);
  if (!(sc->t_end >= 0) || !isfinite(sc->t_end))
    return ibv_fail(err, IBV_EINPUT, "time: t_end = %g, expected t_end >= 0 (s), finite", sc->t_end);
  if (!(sc->stiffness_factor > 0))
    return ibv_fail(err, IBV_EINPUT, "stiffness factor %g, expected > 0", sc->stiffness_factor);
  ibv_kernel k;
  ibv_err e2;
  if (ibv_kernel_from_name(sc->kernel, &k, &e2)) return ibv_fail(err, IBV_EINPUT, "ib: %s", e2.msg);
  for (int a = 0; a < 3; a++)
    if (!isfinite(sc->body[a])) return ibv_fail(err, IBV_EINPUT, "drive: body_force must be finite");
  return IBV_OK;
}

static void defaults(ibv_ibscene *sc, const char *name) {
  memset(sc, 0, sizeof *sc);
  snprintf(sc->source, sizeof sc->source, "%s", name);
  sc->rho = 1;
  sc->mu = 0.01;
  sc->convection = IBV_CONV_UPWIND3;
  sc->threads = 1;
  sc->dt = 1e-3;
  sc->t_end = 0.1;
  strcpy(sc->kernel, "IB_4");
  for (int a = 0; a < 3; a++) sc->periodic[a] = 1;
  strcpy(sc->prefix, "scene");
  sc->trace_every = 1;
  sc->profile_axis = -1;
  sc->flux_axis = -1;
  sc->pjump_axis = -1;
  sc->stiffness_factor = 1;
}

static int read_root(void *ctx, config_setting_t *root, const char *src, ibv_err *err) {
  return read_config(ctx, root, src, err);
}

static int read_scene(ibv_ibscene *sc, const char *text, const char *name, ibv_err *err) {
  defaults(sc, name);
  return ibv_conf_read(text, name, read_root, sc, err);
}

int ibv_ibscene_read_string(ibv_ibscene *sc, const char *text, const char *name, ibv_err *err) {
  return read_scene(sc, text, name, err);
}

int ibv_ibscene_read_file(ibv_ibscene *sc, const char *path, ibv_err *err) { return read_scene(sc, NULL, path, err); }
