/* svg.h — export a figure as a stand-alone SVG file (axes, ticks, units,
 * legend). */
#ifndef TT_SVG_H
#define TT_SVG_H

#include <stddef.h>
#include <stdio.h>
#include "figure.h"
#include "model.h"
#include "status.h"

/* Write atomically (temp file + rename). On error fills err. */
tt_status svg_write_figure(const char *path, const figure *fig, char *err, size_t errlen);
/* The SVG document itself, to any stream (svg_write_figure wraps it in
 * an atomic file). TT_ERR_INVALID when the figure has nothing to draw. */
tt_status svg_render_figure(FILE *out, const figure *fig, char *err, size_t errlen);
/* The colour ("#1f5fa8") and stroke-dasharray ("" = solid) of a series
 * style (figure.h FIGURE_STYLE): a track's colour, a variant's dash. */
const char *svg_track_colour(int style);
/* The top view (topview.h) of scenario s at its operating point r: both
 * patches shaded by tau_x on a diverging colour scale in kPa (blue towards
 * O, red away from it; the scale is labelled, arrows give the direction
 * too), C, O and the heading labelled. TT_ERR_INVALID without a valid r. */
tt_status svg_render_topview(FILE *out, const tt_scenario *s, const tt_result *r, char *err, size_t errlen);
/* The same into path, atomically. */
tt_status svg_write_topview(const char *path, const tt_scenario *s, const tt_result *r, char *err, size_t errlen);
const char *svg_track_dash(int style);

#endif
