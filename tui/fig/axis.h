/* axis.h — axes of the drawn figures: the "nice" tick step (1, 2 or 5
 * times a power of ten) that the terminal plot (render.c) and the exported
 * figures (svg.c, png.c) share, and the axes of the exported ones. */
#ifndef TT_AXIS_H
#define TT_AXIS_H

#include <stddef.h>
#include "figure.h"

typedef struct {
    double lo, hi;     /* axis range, a whole number of steps */
    double step;
    int decimals;      /* for the tick labels */
} axis_scale;

/* 1, 2 or 5 times a power of ten, near span/target (target < 1 counts as 1). */
double axis_nice_step(double span, int target);

/* The axes of an exported figure (SVG, PNG): about 8 ticks on x and 6 on
 * y, widened to whole steps (a single value gets 10 % room on each side),
 * over the figure's valid points and markers with the y range stretched
 * to include 0 (moments and torques are magnitudes: an honest axis starts
 * at zero). TT_ERR_INVALID with err when there is no valid point. */
tt_status axis_fit_figure(const figure *fig, axis_scale *ax, axis_scale *ay, char *err, size_t errlen);

#endif
