/* layout.h — where each panel goes for a given terminal size. Pure
 * arithmetic (no curses) so it can be unit tested at every size.
 *
 *   row 0            title bar (preset, modified marker, mode)
 *   rows 1..h-5      parameters | results over plot
 *   rows h-4, h-3    hint of the selected field (meaning; range, default)
 *   row h-2          status line / command line
 *   row h-1          key bar
 *
 * Wide terminals get hints inside the parameter panel and a larger plot.
 * The full-window plot ('z', the projector view) gives the plot every row
 * but the last, which is the status / command line; the other panels are
 * empty rectangles then. */
#ifndef TT_LAYOUT_H
#define TT_LAYOUT_H

#include <stdbool.h>

#define LAYOUT_MIN_COLS 80
#define LAYOUT_MIN_LINES 24

typedef struct { int y, x, h, w; } layout_rect;

typedef struct {
    bool too_small;           /* below LAYOUT_MIN_COLS x LAYOUT_MIN_LINES */
    int lines, cols;
    layout_rect title, params, results, plot, hint, status, keybar;
    bool inline_hints;        /* parameter rows have room for the short hint */
    bool full_plot;           /* the plot fills the window */
} layout;

void layout_compute(int lines, int cols, bool full_plot, layout *out);

#endif
