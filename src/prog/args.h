/* args.h -- the values of command-line options, shared by the ibvalve
 * commands: each is parsed whole (no trailing characters), and a bad one is
 * reported on stderr as
 *   ibvalve CMD: command line: OPT 'VALUE': expected an integer (a number)
 * Both return 0 on success, 1 after the message. */
#ifndef IBV_PROG_ARGS_H
#define IBV_PROG_ARGS_H
int arg_int(const char *cmd, const char *opt, const char *s, int *v);
int arg_number(const char *cmd, const char *opt, const char *s, double *v);
#endif
