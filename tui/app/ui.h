/* ui.h — painting the calculator's screen from the app state. The
 * painters only read the state; app.c owns every change. One window per
 * panel (layout.h), painted with wnoutrefresh and flushed with a single
 * doupdate so a keystroke costs one terminal write. */
#ifndef TT_UI_H
#define TT_UI_H

#include <stdbool.h>
#include <curses.h>
#include "state.h"

/* Colour pairs and attributes (monochrome: attributes only). */
void ui_init(const term_caps *caps);
/* (Re)create the panel windows for a->lay (after start and KEY_RESIZE). */
void ui_rebuild(app_state *a);
void ui_destroy(void);
/* Paint everything and doupdate. */
void ui_paint(app_state *a);
/* Paint the status line alone, showing a->busy, and doupdate: the
 * progress of long work, between two looks at the keyboard. */
void ui_paint_busy(const app_state *a);
/* The window keys are read from (keypad on). */
WINDOW *ui_input_window(void);
/* The next key, waiting at most timeout_ms (ERR when none came). */
int ui_read_key(int timeout_ms);
/* Whether a key is already waiting (typed ahead); it stays waiting. */
bool ui_key_waiting(void);
/* Repaint every cell at the next paint (Ctrl-L). */
void ui_redraw_all(void);

#endif
