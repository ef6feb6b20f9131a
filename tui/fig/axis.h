/* axis.h — axes of the drawn figures: the "nice" tick step (1, 2 or 5
 * times a power of ten) that the terminal plot (render.c) and the exported
 * figures (svg.c, png.c) share, and the axes of the exported ones. */
#ifndef TT_AXIS_H
#define TT_AXIS_H

#include <stdbool.h>
#include "figure.h"

typedef struct {
    double lo, hi;     /* axis range, a whole number of steps */
    double step;
    int decimals;      /* for the tick labels */
} axis_scale;

/* 1, 2 or 5 times a power of ten, near span/target (target < 1 counts as 1). */
double axis_nice_step(double span, int target);

/* The axis of an exported figure over [lo, hi] with about `target` ticks,
 * widened to whole steps; a single value gets 10 % room on each side. */
void axis_fit(axis_scale *a, double lo, double hi, int target);

/* The range of the figure's valid points and markers, the y range
 * stretched to include 0 (moments and torques are magnitudes: an honest
 * axis starts at zero). false when there is no valid point. */
bool axis_figure_range(const figure *fig, double *xlo, double *xhi, double *ylo, double *yhi);

#endif
