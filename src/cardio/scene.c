/* scene.c -- reading and checking scene files with libconfig (see scene.h). */
#include "cardio/scene.h"

#include "cardio/sceneconf.h"
#include "valve/variants.h"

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

/* The key types of sceneconf.h, shortened for the tables below. */
enum { NUM = IBV_CONF_NUM, INT = IBV_CONF_INT, STR = IBV_CONF_STR, PATH = IBV_CONF_PATH };

static int read_group(config_setting_t *group, const ibv_conf_key *keys, size_t nkeys, const char *src, ibv_err *err) {
  char where[64];
  snprintf(where, sizeof where, "group '%s'", config_setting_name(group));
  return ibv_conf_keys(group, where, keys, nkeys, src, err);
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
  const ibv_conf_key keys[] = {
      {"N", INT, &p->N},
      {"radius", NUM, &p->radius},
      {"h1_factor", NUM, &p->h1_factor},
      {"tip_factor", NUM, &p->tip_factor},
      {"pressure_mmHg", NUM, &p->pressure_mmHg},
      {"tension_ratio", NUM, &p->tension_ratio},
      {"alpha_factor", NUM, &p->alpha_factor},
      {"beta_factor", NUM, &p->beta_factor},
      {"a_annulus", NUM, &p->a_annulus},
      {"a_free_edge", NUM, &p->a_free_edge},
      {"b", NUM, &p->b},
      {"tol", NUM, &p->tol},
      {"extra_iterations", INT, &p->extra_iterations},
      {"geometry", STR, sc->geometry},
      {"law", STR, sc->law_variant},
      {"strain_circ", NUM, &lp->strain_circ},
      {"strain_radial", NUM, &lp->strain_radial},
      {"lambda_circ", NUM, &lp->lambda_circ},
      {"lambda_radial", NUM, &lp->lambda_radial},
      {"linear_law", INT, &lp->linear},
      {"thickness", NUM, &lp->thickness},
      {"tune_free_edge", NUM, &sc->tune_free_edge},
      {"tune_height", NUM, &sc->tune_height},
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
  const ibv_conf_key keys[] = {
      {"structure", PATH, sc->fsi_structure},
      {"nx", INT, &p->nx},
      {"z_lo", NUM, &p->z_lo},
      {"dt", NUM, &p->dt},
      {"t_end", NUM, &sc->fsi_t_end},
      {"load", STR, sc->fsi_load},
      {"kernel", STR, p->kernel},
      {"straightener", INT, &p->straightener},
      {"threads", INT, &p->threads},
      {"output", PATH, sc->fsi_output},
      {"output_interval", NUM, &sc->fsi_output_interval},
      {"checkpoint_interval", NUM, &sc->fsi_checkpoint_interval},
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
  if (!(sc->fsi_t_end >= 0) || !isfinite(sc->fsi_t_end))
    return ibv_fail(err, IBV_EINPUT, "t_end = %g, expected t_end >= 0 (s), finite", sc->fsi_t_end);
  if (!(sc->fsi_output_interval > 0) || !isfinite(sc->fsi_output_interval))
    return ibv_fail(err, IBV_EINPUT, "output_interval = %g, expected output_interval > 0 (s), finite",
                    sc->fsi_output_interval);
  if (!(sc->fsi_checkpoint_interval > 0) || !isfinite(sc->fsi_checkpoint_interval))
    return ibv_fail(err, IBV_EINPUT, "checkpoint_interval = %g, expected checkpoint_interval > 0 (s)",
                    sc->fsi_checkpoint_interval);
  return IBV_OK;
}

static int read_config(ibv_scene *sc, config_setting_t *root, const char *src, ibv_err *err) {
  int rc0 = ibv_conf_version(root, src, " (the only scene version)", err);
  if (rc0) return rc0;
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

static int read_root(void *ctx, config_setting_t *root, const char *src, ibv_err *err) {
  return read_config(ctx, root, src, err);
}

static int read_scene(ibv_scene *sc, const char *text, const char *name, ibv_err *err) {
  scene_defaults(sc, name);
  return ibv_conf_read(text, name, read_root, sc, err);
}

int ibv_scene_read_string(ibv_scene *sc, const char *text, const char *name, ibv_err *err) {
  return read_scene(sc, text, name, err);
}

int ibv_scene_read_file(ibv_scene *sc, const char *path, ibv_err *err) { return read_scene(sc, NULL, path, err); }
