/* commands.h -- the subcommands of the ibvalve program (one file each). */
#ifndef IBV_COMMANDS_H
#define IBV_COMMANDS_H
/* argv[0] is the command's name; the return value is the exit status. */
int cmd_design(int argc, char **argv);  /* cmd_design.c */
int cmd_fsi(int argc, char **argv);     /* cmd_fsi.c */
int cmd_analyze(int argc, char **argv); /* cmd_analyze.c */
int cmd_run(int argc, char **argv);     /* cmd_run.c */
int cmd_frames(int argc, char **argv);  /* cmd_frames.c */
#endif
