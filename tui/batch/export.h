/* export.h — a plot written to a file whose name's extension chooses the
 * format: .svg (svg.h), .png (png.h, drawn by gnuplot), .csv and .json
 * (the scenario's results exactly as batch mode writes them, then the
 * plot's curves or the top view's stress field). The one path of the
 * calculator's :export and of batch mode's --plot KIND -o FILE; every
 * write goes through core/outfile (atomic, the old file kept on error). */
#ifndef TT_EXPORT_H
#define TT_EXPORT_H

#include <stdbool.h>
#include <stddef.h>
#include "figure.h"
#include "model.h"
#include "scenario.h"

typedef enum { EXPORT_SVG, EXPORT_PNG, EXPORT_CSV, EXPORT_JSON } export_format;

/* The format the extension of path asks for (any case). false, with the
 * refusal in err ("'x.pdf': .pdf is not a format trackturn writes; name
 * the file .svg, .png (drawn by gnuplot), .csv or .json"), for any other
 * name. */
bool export_format_of(const char *path, export_format *fmt, char *err, size_t errlen);

typedef struct {
    const tt_scenario *scenario;
    const char *scenario_name;   /* for the CSV/JSON results: the preset's name */
    const tt_result *result;     /* of scenario: the top view's operating point */
    const figure *fig;           /* the curves; NULL: the top view of scenario at result */
} export_plot;

/* Write the plot to path in the format its extension asks for.
 * TT_ERR_INVALID for a name export_format_of refuses or a plot with
 * nothing to draw, TT_ERR_UNSUPPORTED for PNG without gnuplot, TT_ERR_IO
 * when the file cannot be written; the reason in err. */
tt_status export_write(const char *path, const export_plot *p, char *err, size_t errlen);

#endif
