/* png.h — export a figure as PNG through gnuplot, when it is installed. */
#ifndef TT_PNG_H
#define TT_PNG_H

#include <stddef.h>
#include "figure.h"
#include "model.h"
#include "status.h"

/* Write path atomically with gnuplot ($TRACKTURN_GNUPLOT, else gnuplot on
 * PATH); TT_ERR_UNSUPPORTED when gnuplot is not installed, TT_ERR_IO when
 * it fails, with the reason in err. */
tt_status png_write_figure(const char *path, const figure *fig, char *err, size_t errlen);
/* The top view (topview.h) as PNG, with the colour scale in kPa. */
tt_status png_write_topview(const char *path, const tt_scenario *s, const tt_result *r, char *err, size_t errlen);

#endif
