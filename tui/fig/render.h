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
#include "topview.h"

/* Colour indices of the canvas cells: 0 .. FIGURE_STYLE_COUNT - 1 are
 * the series styles (figure.h FIGURE_STYLE), then fixed roles. A front end
 * maps them to its colours; nothing depends on colour alone. */
enum {
    RENDER_COL_AXIS = FIGURE_STYLE_COUNT,
    RENDER_COL_MARK,          /* the operating point and its guide line */
    RENDER_COL_POS,           /* top view: tau_x towards +X (away from O) */
    RENDER_COL_NEG,           /* top view: tau_x towards -X (towards O) */
    RENDER_COL_TITLE,
    RENDER_COL_COUNT
};

/* The mark of a series style (figure.h figure_style_mark) as a glyph:
 * ■ □ ▲ △ ... in UTF-8, # o % x ... in ASCII; the same one along the
 * curve and in the legend. */
uint32_t render_mark_glyph(int style, bool utf8);
/* The glyph of the operating point (╋, ASCII @). */
uint32_t render_marker_glyph(bool utf8);

/* Draw a precomputed figure filling the whole canvas. */
void render_figure(canvas *cv, const figure *fig);

/* Top view of both tracks and the turning centre with a field shaded
 * over each contact patch (topview.h: the shear stress or the ground
 * pressure); a lifted end of a track is left blank. */
void render_topview(canvas *cv, const tt_scenario *s, const tt_result *r, topview_field field);

#endif
