/* tornado.h — the sensitivity view: a tornado chart of the inputs ranked
 * by the size of their elasticity for one result, each bar the change of
 * the result when the input goes 10 % down (left end) and 10 % up (right
 * end), with the changes and the elasticity written beside it. Built from
 * the core's sensitivities (sensitivity.h) and drawn on a canvas like the
 * figures, so the UI and the tests share it. */
#ifndef TT_TORNADO_H
#define TT_TORNADO_H

#include <stdbool.h>
#include <stddef.h>
#include "canvas.h"
#include "output.h"
#include "sensitivity.h"

#define TORNADO_MAX_ROWS TT_SENSITIVITY_MAX_INPUTS

typedef struct {
    char label[48];         /* "c 4.14 kPa" */
    char key[40];           /* "soil.cohesion" */
    bool done;              /* computed (rows fill in while the UI is idle) */
    bool failed;            /* no valid point near the value */
    double elasticity;      /* NaN when the result is 0 */
    double minus, plus;     /* change of the result at -10 % / +10 %, display unit; NaN outside the range */
    bool zero_input;        /* x = 0: 10 % of it is no change */
} tornado_row;

typedef struct {
    tt_output result;
    char title[128];        /* "T_o outer sprocket torque = 0.5264 kN·m: ±10 % of each input" */
    char unit[16];          /* the result's display unit */
    char note[256];         /* inputs that do not act, progress */
    size_t nrows, ndone;
    tornado_row row[TORNADO_MAX_ROWS];   /* ranked: largest |elasticity| first, pending rows last */
} tornado;

/* Rows of every input that acts, from a (possibly partly computed) table;
 * minus/plus[row][k] are tt_sensitivity_effects' changes per key-table row
 * (NaN where not computed). */
void tornado_build(tornado *t, const tt_sensitivity *sens, const double (*minus)[TT_OUT_COUNT],
                   const double (*plus)[TT_OUT_COUNT], tt_output result);

/* Draw it filling the canvas: title, one row per input as far as they
 * fit (the largest first), a zero line, the note. */
void tornado_render(canvas *cv, const tornado *t);

#endif
