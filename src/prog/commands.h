/* commands.h -- the subcommands of the ibvalve program (one file each). */
#ifndef IBV_COMMANDS_H
#define IBV_COMMANDS_H
int cmd_fsi(int argc, char **argv); /* cmd_fsi.c */
int cmd_analyze(int argc, char **argv); /* cmd_analyze.c */
#endif
