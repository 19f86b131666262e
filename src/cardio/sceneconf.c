/* sceneconf.c -- strict key tables over libconfig for the scene readers (sceneconf.h). */
#include "cardio/sceneconf.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

int ibv_conf_keys(config_setting_t *group, const char *where, const ibv_conf_key *keys, size_t nkeys, const char *src,
                  ibv_err *err) {
  int n = config_setting_length(group);
  for (int i = 0; i < n; i++) {
    config_setting_t *s = config_setting_get_elem(group, (unsigned)i);
    const char *name = config_setting_name(s);
    int line = config_setting_source_line(s);
    const ibv_conf_key *k = NULL;
    for (size_t q = 0; q < nkeys; q++)
      if (name && strcmp(name, keys[q].name) == 0) k = &keys[q];
    if (!k) {
      char known[512] = "";
      for (size_t q = 0; q < nkeys; q++) {
        strncat(known, keys[q].name, sizeof known - strlen(known) - 3);
        if (q + 1 < nkeys) strncat(known, ", ", sizeof known - strlen(known) - 1);
      }
      return ibv_fail(err, IBV_EINPUT, "%s:%d: unknown key '%s' in %s (expected one of: %s)", src, line,
                      name ? name : "?", where, known);
    }
    int type = config_setting_type(s);
    switch (k->type) {
      case IBV_CONF_RAW: *(config_setting_t **)k->dst = s; break;
      case IBV_CONF_STR:
      case IBV_CONF_PATH: {
        if (type != CONFIG_TYPE_STRING)
          return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects a string", src, line, name);
        const char *str = config_setting_get_string(s);
        size_t cap = k->type == IBV_CONF_STR ? IBV_CONF_STR_LEN : IBV_CONF_PATH_LEN;
        if (strlen(str) >= cap) return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s': string too long", src, line, name);
        strcpy((char *)k->dst, str);
        break;
      }
      case IBV_CONF_INT:
        if (type != CONFIG_TYPE_INT)
          return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects an integer", src, line, name);
        *(int *)k->dst = config_setting_get_int(s);
        break;
      default:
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

int ibv_conf_vec(config_setting_t *s, int len, double *v, const char *src, ibv_err *err) {
  int line = config_setting_source_line(s);
  const char *name = config_setting_name(s);
  int t = config_setting_type(s);
  if ((t != CONFIG_TYPE_ARRAY && t != CONFIG_TYPE_LIST) || config_setting_length(s) != len)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects %d numbers [a, b%s]", src, line, name, len,
                    len == 3 ? ", c" : "");
  for (int i = 0; i < len; i++) {
    config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
    int et = config_setting_type(e);
    if (et == CONFIG_TYPE_INT)
      v[i] = config_setting_get_int(e);
    else if (et == CONFIG_TYPE_FLOAT)
      v[i] = config_setting_get_float(e);
    else
      return ibv_fail(err, IBV_EINPUT, "%s:%d: key '%s' expects numbers", src, line, name);
  }
  return IBV_OK;
}

int ibv_conf_parse(config_t *cfg, const char *text, const char *name, ibv_err *err) {
  if (text) {
    if (config_read_string(cfg, text) != CONFIG_TRUE)
      return ibv_fail(err, IBV_EINPUT, "%s:%d: %s", name, config_error_line(cfg), config_error_text(cfg));
    return IBV_OK;
  }
  FILE *f = fopen(name, "r");
  if (!f) return ibv_fail(err, IBV_EINPUT, "%s: cannot open scene file: %s", name, strerror(errno));
  int rc = IBV_OK;
  if (config_read(cfg, f) != CONFIG_TRUE)
    rc = ibv_fail(err, IBV_EINPUT, "%s:%d: %s", name, config_error_line(cfg), config_error_text(cfg));
  fclose(f);
  return rc;
}

int ibv_conf_read(const char *text, const char *name,
                  int (*read)(void *ctx, config_setting_t *root, const char *src, ibv_err *err), void *ctx,
                  ibv_err *err) {
  config_t cfg;
  config_init(&cfg);
  int rc = ibv_conf_parse(&cfg, text, name, err);
  if (!rc) rc = read(ctx, config_root_setting(&cfg), name, err);
  config_destroy(&cfg);
  return rc;
}

int ibv_conf_version(config_setting_t *root, const char *src, const char *note, ibv_err *err) {
  config_setting_t *v = config_setting_get_member(root, "version");
  if (!v) return ibv_fail(err, IBV_EINPUT, "%s:1: missing 'version = 1;'", src);
  if (config_setting_type(v) != CONFIG_TYPE_INT || config_setting_get_int(v) != 1)
    return ibv_fail(err, IBV_EINPUT, "%s:%d: version: expected the integer 1%s", src, config_setting_source_line(v),
                    note);
  return IBV_OK;
}
