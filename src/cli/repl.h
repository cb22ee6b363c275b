/* repl.h — the interactive session on a terminal: GNU readline with line
 * editing, history kept between sessions, tab completion from the command
 * and parameter tables, and Ctrl-C that cancels the line being typed. */
#ifndef DT_REPL_H
#define DT_REPL_H

#include <stddef.h>

struct dt_session;

/* Read and run commands from the terminal until quit/exit or end of input
 * (Ctrl-D).  banner: print the greeting first.  Returns the exit status:
 * 0 (a failed command does not end an interactive session). */
int dt_repl(struct dt_session *s, int banner);

/* The history file: $XDG_STATE_HOME/detune/history, else
 * ~/.local/state/detune/history.  Writes it into buf and returns 0, or
 * returns 1 when neither variable is set, 2 when the path does not fit in
 * len bytes (buf then holds no usable path). */
int dt_history_path(char *buf, size_t len);

#endif
