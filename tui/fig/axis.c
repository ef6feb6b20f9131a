/* axis.c — tick steps and the axes of exported figures (axis.h). */
#include "axis.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>

double axis_nice_step(double span, int target)
{
    if (target < 1)
        target = 1;
    double raw = span / target;
    double mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return nice * mag;
}

static void axis_fit(axis_scale *a, double lo, double hi, int target)
{
    if (!(hi > lo)) {          /* one value, or nothing: give it some room */
        double pad = fabs(lo) > 0 ? 0.1 * fabs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    a->step = axis_nice_step(hi - lo, target);
    /* The small tolerance keeps 0.95 from opening a new step at 1.0. */
    a->lo = floor(lo / a->step + 1e-9) * a->step;
    a->hi = ceil(hi / a->step - 1e-9) * a->step;
    double d = -floor(log10(a->step) + 1e-9);
    a->decimals = d > 0 ? (int)d : 0;
}

static bool figure_range(const figure *fig, double *xlo, double *xhi, double *ylo, double *yhi)
{
    bool any = false;
    *xlo = *ylo = INFINITY;
    *xhi = *yhi = -INFINITY;
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++) {
        const figure_series *ser = &fig->series[s];
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            any = true;
            *xlo = fmin(*xlo, ser->x[i]); *xhi = fmax(*xhi, ser->x[i]);
            *ylo = fmin(*ylo, ser->y[i]); *yhi = fmax(*yhi, ser->y[i]);
        }
    }
    for (size_t m = 0; m < fig->nmarkers && m < FIGURE_MAX_SERIES; m++) {
        if (!isfinite(fig->marker_x[m]) || !isfinite(fig->marker_y[m]))
            continue;
        *xlo = fmin(*xlo, fig->marker_x[m]); *xhi = fmax(*xhi, fig->marker_x[m]);
        *ylo = fmin(*ylo, fig->marker_y[m]); *yhi = fmax(*yhi, fig->marker_y[m]);
    }
    /* moments and torques are magnitudes: an honest axis starts at zero */
    if (any && *ylo > 0) *ylo = 0;
    if (any && *yhi < 0) *yhi = 0;
    return any;
}

tt_status axis_fit_figure(const figure *fig, axis_scale *ax, axis_scale *ay, char *err, size_t errlen)
{
    double xlo, xhi, ylo, yhi;
    if (!fig || fig->nseries == 0 || !figure_range(fig, &xlo, &xhi, &ylo, &yhi)) {
        snprintf(err, errlen, "the figure has no valid points to draw (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    axis_fit(ax, xlo, xhi, 8);
    axis_fit(ay, ylo, yhi, 6);
    return TT_OK;
}
