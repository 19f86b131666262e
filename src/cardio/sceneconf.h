/* sceneconf.h -- the strict libconfig reading that every scene reader shares: the valve
 * scenes of scene.h (`ibvalve design`, `ibvalve fsi`) and the general IB scenes of ibscene.h
 * (`ibvalve run`).
 *
 * One rule for every scene file: each key of a group is looked up by name in a table of the
 * keys that group knows; an unknown key, a value of the wrong type or a string too long is an
 * error naming the file, the line and what was expected:
 *
 *   FILE:LINE: unknown key 'NAME' in WHERE (expected one of: A, B, ...)
 *   FILE:LINE: key 'NAME' expects a number | an integer | a string
 *   FILE:LINE: key 'NAME': string too long
 *   FILE:LINE: key 'NAME' expects K numbers [a, b(, c)]     (ibv_conf_vec)
 *   FILE:LINE: MESSAGE OF LIBCONFIG                          (a syntax error)
 *   FILE: cannot open scene file: REASON
 *
 * A key not in the file leaves its destination as it was (the reader's default). */
#ifndef IBV_SCENECONF_H
#define IBV_SCENECONF_H
#include <libconfig.h>
#include <stddef.h>

#include "base/ibv.h"

enum ibv_conf_type {
  IBV_CONF_NUM,  /* double: an integer or a float */
  IBV_CONF_INT,  /* int: an integer */
  IBV_CONF_STR,  /* char[IBV_CONF_STR_LEN]: a string */
  IBV_CONF_PATH, /* char[IBV_CONF_PATH_LEN]: a string (a file name) */
  IBV_CONF_RAW   /* config_setting_t *: the setting itself, for the caller to read */
};
enum { IBV_CONF_STR_LEN = 32, IBV_CONF_PATH_LEN = 512 };

typedef struct ibv_conf_key {
  const char *name;
  int type;  /* enum ibv_conf_type */
  void *dst; /* where the value goes (the type's C type above) */
} ibv_conf_key;

/* Read every member of `group` through the table keys[0 .. nkeys); `where` names the group
 * in the unknown-key message ("group 'fsi'", "a structure entry"); src is the file name. */
int ibv_conf_keys(config_setting_t *group, const char *where, const ibv_conf_key *keys, size_t nkeys, const char *src,
                  ibv_err *err);

/* A vector of exactly len numbers (an array or a list) into v[0 .. len). */
int ibv_conf_vec(config_setting_t *s, int len, double *v, const char *src, ibv_err *err);

/* Parse the scene into cfg (config_init'ed by the caller, who config_destroys it): the file
 * `name` when text is NULL, else the string text, named `name` in messages. */
int ibv_conf_parse(config_t *cfg, const char *text, const char *name, ibv_err *err);

/* ibv_conf_parse, then read(ctx, root, name, err) on the parsed file, then config_destroy:
 * a reader's whole file-or-string entry point. */
int ibv_conf_read(const char *text, const char *name,
                  int (*read)(void *ctx, config_setting_t *root, const char *src, ibv_err *err), void *ctx,
                  ibv_err *err);

/* The root's `version = 1;`: "FILE:1: missing 'version = 1;'" or "FILE:LINE: version:
 * expected the integer 1" followed by `note` (may be ""). */
int ibv_conf_version(config_setting_t *root, const char *src, const char *note, ibv_err *err);
#endif
