/* cmdline.h — one line of GNU readline, in callback mode, inside the
 * ncurses screen. Used for the ':' command line and for editing a field.
 *
 * Readline never touches the terminal here: its terminal preparation is
 * disabled, it reads keys that curses already decoded (cmdline_feed), and
 * its redisplay only marks the line dirty — cmdline_draw paints it into a
 * curses window during the normal redraw. rl_readline_name is "trackturn"
 * so ~/.inputrc conditionals ($if trackturn) apply. */
#ifndef TT_CMDLINE_H
#define TT_CMDLINE_H

#include <stdbool.h>
#include <curses.h>
#include "complete.h"

typedef enum { CMDLINE_EDITING, CMDLINE_ACCEPTED, CMDLINE_CANCELLED } cmdline_state;

/* Set readline up; history_path may be NULL (no history file). */
void cmdline_init(const char *history_path);
/* Write the history file and release readline. */
void cmdline_shutdown(void);

/* Start editing: prompt, pre-filled text (may be NULL), whether accepted
 * lines go to the history, the completion words (complete.h) with their
 * context; complete NULL: file names. */
void cmdline_begin(const char *prompt, const char *prefill, bool history,
                   complete_fn complete, const void *ctx);
/* Feed one key from getch. Returns the state after it; when ACCEPTED the
 * line is in cmdline_result() until the next cmdline_begin. */
cmdline_state cmdline_feed(WINDOW *input, int key);
const char *cmdline_result(void);
/* Stop editing without a result (e.g. a dialog took over). */
void cmdline_cancel(void);

/* Paint prompt and line into win (one row), cursor placed; utf8 as in term_caps. */
void cmdline_draw(WINDOW *win, bool utf8);
/* Completion candidates readline wanted to list, as one line ("" if none). */
const char *cmdline_matches_text(void);

#endif
