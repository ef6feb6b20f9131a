/* render.h — a figure (figure.h) or the top view drawn on a canvas
 * (canvas.h) of any size: axes with ticks, units, legend and the current
 * operating point; braille when the canvas is UTF-8, ASCII otherwise. No
 * curses: the interactive UI copies the finished cells into a window
 * (tui/app/plots.h), the tests read them directly. */
#ifndef TT_RENDER_H
#define TT_RENDER_H

#include "canvas.h"
#include "figure.h"
#include "model.h"

/* Colour indices of the canvas cells: 0 .. FIGURE_STYLE_TRACKS * 3 - 1 are
 * the series styles (figure.h FIGURE_STYLE), then fixed roles. A front end
 * maps them to its colours. */
enum {
    RENDER_COL_AXIS = 9,
    RENDER_COL_MARK = 10,     /* operating-point guide line */
    RENDER_COL_POS = 11,      /* top view: tau_x towards +X (away from O) */
    RENDER_COL_NEG = 12,      /* top view: tau_x towards -X (towards O) */
    RENDER_COL_TITLE = 13,
    RENDER_COL_COUNT = 14
};

/* Draw a precomputed figure filling the whole canvas. */
void render_figure(canvas *cv, const figure *fig);

/* What the top view shades over each contact patch. */
typedef enum {
    RENDER_FIELD_SHEAR,      /* the lateral shear stress tau_x, by its direction */
    RENDER_FIELD_PRESSURE    /* the ground pressure p(x, y) (docs/model.md §11) */
} render_field;

/* Top view of both tracks and the turning centre with a field shaded
 * over each contact patch; a lifted end of a track is left blank. */
void render_topview(canvas *cv, const tt_scenario *s, const tt_result *r, render_field field);

#endif
