/* axis.h — axes of the drawn figures: the "nice" tick step (1, 2 or 5
 * times a power of ten) that the terminal plot (render.c) and the exported
 * figures (svg.c, png.c) share, the ticks of a terminal axis, whose every
 * tick sits on its own row or column, and the range a figure's axes span. */
#ifndef TT_AXIS_H
#define TT_AXIS_H

#include <stdbool.h>
#include <stddef.h>
#include "figure.h"
#include "status.h"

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

/* The ticks of a terminal axis `cells` rows or columns long. Tick k
 * (0..n) has the value lo + k*step (step 1, 2 or 5 times a power of ten)
 * and sits exactly k*per cells from the first one, so every tick has a
 * label and the labels are evenly spaced in value and on the screen.
 * Of the steps that cover [vlo, vhi] with at least min_per cells between
 * ticks (and, when label_gap >= 0, the widest label plus label_gap: the
 * labels of an x axis run along it), the one whose data fill most of the
 * cells. n * per <= cells - 1. false when no ticks fit: cells < 2, or
 * 2 for a range across zero (which needs two steps). */
typedef struct {
    double lo, step;
    int n;             /* steps: the ticks are 0..n */
    int per;           /* cells from one tick to the next */
    int decimals;      /* of the labels */
} axis_ticks;

bool axis_ticks_fit(axis_ticks *t, double vlo, double vhi, int cells, int min_per, int label_gap);
/* The value of tick k. */
double axis_ticks_value(const axis_ticks *t, int k);
/* Where v sits, in cells from tick 0 (0 .. n*per for v inside the axis). */
double axis_ticks_cell(const axis_ticks *t, double v);
/* The label of tick k ("0.5", never "-0"); returns its length. */
int axis_ticks_label(const axis_ticks *t, int k, char *buf, size_t len);
/* The widest tick label. */
int axis_ticks_label_width(const axis_ticks *t);

/* The axes of an exported figure (SVG, PNG): axis_fit with about 8 ticks
 * on x and 6 on y over axis_figure_range. TT_ERR_INVALID with err when
 * there is no valid point. */
tt_status axis_fit_figure(const figure *fig, axis_scale *ax, axis_scale *ay, char *err, size_t errlen);

/* The range of the figure's valid points and markers: the y range
 * stretched to include 0 when fig->y_from_zero (moments and torques are
 * magnitudes: an honest axis starts at zero), x and y the same range when
 * fig->same_scale (predicted against measured). false when there is no
 * valid point. */
bool axis_figure_range(const figure *fig, double *xlo, double *xhi, double *ylo, double *yhi);

#endif
