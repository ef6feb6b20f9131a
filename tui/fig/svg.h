/* svg.h — export a figure as a stand-alone SVG file (axes, ticks, units,
 * legend), and as PNG through gnuplot when it is installed. */
#ifndef TT_SVG_H
#define TT_SVG_H

#include <stddef.h>
#include <stdio.h>
#include "figure.h"
#include "status.h"

/* Write atomically (temp file + rename). On error fills err. */
tt_status svg_write_figure(const char *path, const figure *fig, char *err, size_t errlen);
/* The SVG document itself, to any stream (svg_write_figure wraps it in
 * an atomic file). TT_ERR_INVALID when the figure has nothing to draw. */
tt_status svg_render_figure(FILE *out, const figure *fig, char *err, size_t errlen);
/* PNG via gnuplot ($TRACKTURN_GNUPLOT, else gnuplot on PATH), also atomic; TT_ERR_UNSUPPORTED when gnuplot is not installed. */
tt_status svg_write_png(const char *path, const figure *fig, char *err, size_t errlen);

#endif
