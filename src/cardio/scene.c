/* scene.c -- reading and checking scene files with libconfig (see scene.h). */
#include "cardio/scene.h"

#include "valve/variants.h"

#include <errno.h>
#include <libconfig.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char default_scene[] =
    "# ibvalve default scene: the paper's standard aortic valve\n"
    "version = 1;\n"
    "design = {\n"
    "  N = 192;\n"
    "  pressure_mmHg = 60.0;\n"
    "  tension_ratio = 0.00477;\n"
    "  alpha_factor = 1.6;\n"
    "  beta_factor = 0.055;\n"
    "  a_annulus = 36.0;\n"
    "  a_free_edge = 91.6;\n"
    "  b = 24.0;\n"
    "};\n";

const char *ibv_scene_default_text(void) { return default_scene; }

/* One key of a group: its name, and where its value goes. */
typedef struct key {
  const char *name;
  int is_int; /* 0 number, 1 integer, 2 string (dst is char[32]), 3 path (char[512]) */
  void *dst;
} key;

static int read_group(config_setting_t *group, const key *keys, size_t nkeys, const char *src, ibv_err *err) {
  int n = config_setting_length(group);
  for (int i = 0; i < n; i++) {
    config_setting_t *s = config_setting_get_elem(group, (unsigned)i);
    const char *name = config_setting_name(s);
    int line = config_setting_source_line(s);
    const key *k = NULL;
    for (size_t q = 0; q < nkeys; q++)
      if (name && strcmp(name, keys[q].name) == 0) k = &keys[q];
    if (!k) {
      char known[512] = "";
      for (size_t q = 0; q < nkeys; q++) {
        strncat(known, keys[q].name, sizeof known - strlen(known) - 3);
        if (q + 1 < nkeys) strncat(known, ", ", sizeof known - strlen(known) - 1);
      }
      return ibv_fail(err, IBV_EINPUT, "%s:%d: unknown key '%s' in group '%s' (expected one of: %s)", src, line,
                      name ? name : "?", config_setting_name(group), known);
    }
    int type = config_setting_type(s);
    if (k->is_int >= 2) {
      if (type != CONFIG_TYPE_STRING)
        return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects a string", src, line, name);
      const char *str = config_setting_get_string(s);
      size_t cap = k->is_int == 2 ? 32 : 512;
      if (strlen(str) >= cap) return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s': string too long", src, line, name);
      strcpy((char *)k->dst, str);
    } else if (k->is_int) {
      if (type != CONFIG_TYPE_INT)
        return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects an integer", src, line, name);
      *(int *)k->dst = config_setting_get_int(s);
    } else {
      if (type == CONFIG_TYPE_INT)
        *(double *)k->dst = config_setting_get_int(s);
      else if (type == CONFIG_TYPE_FLOAT)
        *(double *)k->dst = config_setting_get_float(s);
      else
        return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects a number", src, line, name);
    }
  }
  return IBV_OK;
}

/* A variant named in the group is applied before the other keys are read. */
static int apply_variants(ibv_scene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  ibv_err e2;
  config_setting_t *s = config_setting_get_member(g, "geometry");
  if (s && config_setting_type(s) == CONFIG_TYPE_STRING &&
      ibv_geometry_variant_apply(&sc->design, config_setting_get_string(s), &sc->tune_free_edge, &sc->tune_height, &e2))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: design: %s", src, config_setting_source_line(s), e2.msg);
  s = config_setting_get_member(g, "law");
  if (s && config_setting_type(s) == CONFIG_TYPE_STRING &&
      ibv_constitutive_variant(&sc->constitutive, config_setting_get_string(s), &e2))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: design: %s", src, config_setting_source_line(s), e2.msg);
  return IBV_OK;
}

static int read_design(ibv_scene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  ibv_loaded_params *p = &sc->design;
  ibv_constitutive_params *lp = &sc->constitutive;
  int rc0 = apply_variants(sc, g, src, err);
  if (rc0) return rc0;
  const key keys[] = {
      {"N", 1, &p->N},
      {"radius", 0, &p->radius},
      {"h1_factor", 0, &p->h1_factor},
      {"tip_factor", 0, &p->tip_factor},
      {"pressure_mmHg", 0, &p->pressure_mmHg},
      {"tension_ratio", 0, &p->tension_ratio},
      {"alpha_factor", 0, &p->alpha_factor},
      {"beta_factor", 0, &p->beta_factor},
      {"a_annulus", 0, &p->a_annulus},
      {"a_free_edge", 0, &p->a_free_edge},
      {"b", 0, &p->b},
      {"tol", 0, &p->tol},
      {"extra_iterations", 1, &p->extra_iterations},
      {"geometry", 2, sc->geometry},
      {"law", 2, sc->law_variant},
      {"strain_circ", 0, &lp->strain_circ},
      {"strain_radial", 0, &lp->strain_radial},
      {"lambda_circ", 0, &lp->lambda_circ},
      {"lambda_radial", 0, &lp->lambda_radial},
      {"linear_law", 1, &lp->linear},
      {"thickness", 0, &lp->thickness},
      {"tune_free_edge", 0, &sc->tune_free_edge},
      {"tune_height", 0, &sc->tune_height},
  };
  int rc = read_group(g, keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  ibv_err e2;
  if (ibv_loaded_params_check(p, &e2))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: design: %s", src, config_setting_source_line(g), e2.msg);
  if (ibv_constitutive_params_check(lp, &e2))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: design: %s", src, config_setting_source_line(g), e2.msg);
  if ((sc->tune_free_edge > 0) != (sc->tune_height > 0) || sc->tune_free_edge < 0 || sc->tune_height < 0)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: design: tune_free_edge and tune_height must both be > 0 (or both 0)", src,
                    config_setting_source_line(g));
  sc->has_design = 1;
  return IBV_OK;
}

static int read_fsi(ibv_scene *sc, config_setting_t *g, const char *src, ibv_err *err) {
  ibv_fsi_params *p = &sc->fsi;
  const key keys[] = {
      {"structure", 3, sc->fsi_structure},
      {"nx", 1, &p->nx},
      {"z_lo", 0, &p->z_lo},
      {"dt", 0, &p->dt},
      {"t_end", 0, &sc->fsi_t_end},
      {"load", 2, sc->fsi_load},
      {"kernel", 2, p->kernel},
      {"straightener", 1, &p->straightener},
      {"threads", 1, &p->threads},
      {"output", 3, sc->fsi_output},
      {"output_interval", 0, &sc->fsi_output_interval},
      {"checkpoint_interval", 0, &sc->fsi_checkpoint_interval},
  };
  int rc = read_group(g, keys, sizeof keys / sizeof keys[0], src, err);
  if (rc) return rc;
  int line = config_setting_source_line(g);
  ibv_err e2;
  if (ibv_load_from_name(sc->fsi_load, &p->load, &e2))
    return ibv_fail(err, IBV_EINPUT, "%s:%d: fsi: %s", src, line, e2.msg);
  if (ibv_scene_fsi_check(sc, &e2)) return ibv_fail(err, IBV_EINPUT, "%s:%d: fsi: %s", src, line, e2.msg);
  sc->has_fsi = 1;
  return IBV_OK;
}

int ibv_scene_fsi_check(const ibv_scene *sc, ibv_err *err) {
  int rc = ibv_fsi_params_check(&sc->fsi, err);
  if (rc) return rc;
  if (!(sc->fsi_t_end >= 0)) return ibv_fail(err, IBV_EINPUT, "t_end = %g, expected t_end >= 0 (s)", sc->fsi_t_end);
  if (!(sc->fsi_output_interval > 0))
    return ibv_fail(err, IBV_EINPUT, "output_interval = %g, expected output_interval > 0 (s)", sc->fsi_output_interval);
  if (!(sc->fsi_checkpoint_interval > 0) || !isfinite(sc->fsi_checkpoint_interval))
    return ibv_fail(err, IBV_EINPUT, "checkpoint_interval = %g, expected checkpoint_interval > 0 (s)",
                    sc->fsi_checkpoint_interval);
  return IBV_OK;
}

static int read_config(ibv_scene *sc, config_t *cfg, const char *src, ibv_err *err) {
  config_setting_t *root = config_root_setting(cfg);
  config_setting_t *v = config_setting_get_member(root, "version");
  if (!v) return ibv_fail(err, IBV_EINPUT, "%s:1: missing 'version = 1;'", src);
  if (config_setting_type(v) != CONFIG_TYPE_INT || config_setting_get_int(v) != 1)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: version: expected the integer 1 (the only scene version)", src,
                    config_setting_source_line(v));
  sc->version = 1;
  int n = config_setting_length(root);
  for (int i = 0; i < n; i++) {
    config_setting_t *s = config_setting_get_elem(root, (unsigned)i);
    const char *name = config_setting_name(s);
    int line = config_setting_source_line(s);
    if (strcmp(name, "version") == 0) continue;
    if (strcmp(name, "design") == 0) {
      if (config_setting_type(s) != CONFIG_TYPE_GROUP)
        return ibv_fail(err, IBV_EINPUT, "%s:%d: 'design' must be a group: design = { ... };", src, line);
      int rc = read_design(sc, s, src, err);
      if (rc) return rc;
      continue;
    }
    if (strcmp(name, "fsi") == 0) {
      if (config_setting_type(s) != CONFIG_TYPE_GROUP)
        return ibv_fail(err, IBV_EINPUT, "%s:%d: 'fsi' must be a group: fsi = { ... };", src, line);
      int rc = read_fsi(sc, s, src, err);
      if (rc) return rc;
      continue;
    }
    return ibv_fail(err, IBV_EINPUT, "%s:%d: unknown top-level key '%s' (expected version, design or fsi)", src, line,
                    name);
  }
  return IBV_OK;
}

static void scene_defaults(ibv_scene *sc, const char *name) {
  memset(sc, 0, sizeof *sc);
  ibv_loaded_params_default(&sc->design);
  ibv_constitutive_params_default(&sc->constitutive);
  strcpy(sc->geometry, "standard");
  strcpy(sc->law_variant, "standard");
  ibv_fsi_params_default(&sc->fsi);
  strcpy(sc->fsi_load, "normal");
  strcpy(sc->fsi_output, "fsi");
  sc->fsi_t_end = 0.8;
  sc->fsi_output_interval = 0.01;
  sc->fsi_checkpoint_interval = 0.01;
  snprintf(sc->source, sizeof sc->source, "%s", name);
}

int ibv_scene_read_string(ibv_scene *sc, const char *text, const char *name, ibv_err *err) {
  scene_defaults(sc, name);
  config_t cfg;
  config_init(&cfg);
  int rc = IBV_OK;
  if (config_read_string(&cfg, text) != CONFIG_TRUE)
    rc = ibv_fail(err, IBV_EINPUT, "%s:%d: %s", name, config_error_line(&cfg), config_error_text(&cfg));
  else
    rc = read_config(sc, &cfg, name, err);
  config_destroy(&cfg);
  return rc;
}

int ibv_scene_read_file(ibv_scene *sc, const char *path, ibv_err *err) {
  scene_defaults(sc, path);
  FILE *f = fopen(path, "r");
  if (!f) return ibv_fail(err, IBV_EINPUT, "%s: cannot open scene file: %s", path, strerror(errno));
  config_t cfg;
  config_init(&cfg);
  int rc = IBV_OK;
  if (config_read(&cfg, f) != CONFIG_TRUE)
    rc = ibv_fail(err, IBV_EINPUT, "%s:%d: %s", path, config_error_line(&cfg), config_error_text(&cfg));
  else
    rc = read_config(sc, &cfg, path, err);
  config_destroy(&cfg);
  fclose(f);
  return rc;
}
