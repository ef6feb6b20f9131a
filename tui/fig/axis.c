/* axis.c — tick steps, terminal ticks and the axes of figures (axis.h). */
#include "axis.h"

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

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

static int step_decimals(double step)
{
    double d = -floor(log10(step) + 1e-9);
    return d <= 0 ? 0 : d > 9 ? 9 : (int)d;
}

void axis_fit(axis_scale *a, double lo, double hi, int target)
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
    a->decimals = step_decimals(a->step);
}

/* ---- terminal ticks ------------------------------------------------------ */

double axis_ticks_value(const axis_ticks *t, int k)
{
    return t->lo + k * t->step;
}

double axis_ticks_cell(const axis_ticks *t, double v)
{
    return (v - t->lo) / t->step * t->per;
}

int axis_ticks_label(const axis_ticks *t, int k, char *buf, size_t len)
{
    double v = axis_ticks_value(t, k);
    if (fabs(v) < t->step * 1e-6)
        v = 0.0;                 /* no "-0" */
    int n = snprintf(buf, len, "%.*f", t->decimals, v);
    return n < 0 ? 0 : n;
}

int axis_ticks_label_width(const axis_ticks *t)
{
    int w = 1;
    char buf[64];
    for (int k = 0; k <= t->n; k++) {
        int n = axis_ticks_label(t, k, buf, sizeof buf);
        if (n > w)
            w = n;
    }
    return w;
}

/* One candidate step: the whole steps that cover [vlo, vhi]. */
static void ticks_for_step(axis_ticks *t, double vlo, double vhi, double step, int cells)
{
    t->step = step;
    t->lo = floor(vlo / step + 1e-9) * step;
    double hi = ceil(vhi / step - 1e-9) * step;
    long n = lround((hi - t->lo) / step);
    t->n = n < 1 ? 1 : n > cells ? cells : (int)n;
    t->per = (cells - 1) / t->n;
    t->decimals = step_decimals(step);
}

bool axis_ticks_fit(axis_ticks *t, double vlo, double vhi, int cells, int min_per, int label_gap)
{
    memset(t, 0, sizeof *t);
    t->step = 1.0;
    t->n = 1;
    t->per = cells > 1 ? cells - 1 : 0;
    if (cells < 2)
        return false;
    if (!isfinite(vlo) || !isfinite(vhi)) {
        vlo = 0.0;
        vhi = 1.0;
    }
    if (!(vhi > vlo)) {          /* one value: give it room on both sides */
        double pad = fabs(vlo) > 0 ? 0.1 * fabs(vlo) : 0.5;
        vlo -= pad;
        vhi += pad;
    }
    if (min_per < 1)
        min_per = 1;
    const double span = vhi - vlo;
    const double base = pow(10.0, floor(log10(span)));
    static const double mult[3] = { 1.0, 2.0, 5.0 };
    axis_ticks best = { 0 }, fallback = { 0 };
    double best_score = -1.0;
    bool have_fallback = false;
    /* From fine to coarse (1/100 of the span's magnitude to 50 times it,
     * where one step covers every range): the finest step whose ticks are
     * far enough apart and whose data use most of the cells; else the one
     * whose data use the most. */
    for (int e = -2; e <= 1; e++) {
        for (int m = 0; m < 3; m++) {
            axis_ticks c;
            ticks_for_step(&c, vlo, vhi, mult[m] * base * pow(10.0, e), cells);
            if (c.per < 1)
                continue;
            if (!have_fallback || c.n < fallback.n) {   /* the coarsest that fits at all */
                fallback = c;
                have_fallback = true;
            }
            if (c.per < min_per)
                continue;
            if (label_gap >= 0 && c.per < axis_ticks_label_width(&c) + label_gap)
                continue;
            /* the share of the cells the data span */
            double used = span / c.step * c.per / (double)(cells - 1);
            if (c.n < 2)
                used *= 0.5;     /* one step says little: only when nothing else fits */
            if (used >= 0.8) {
                *t = c;
                return true;
            }
            if (used > best_score) {
                best_score = used;
                best = c;
            }
        }
    }
    *t = best_score >= 0 ? best : fallback;
    return have_fallback || best_score >= 0;
}

/* ---- the range of a figure ------------------------------------------------ */

bool axis_figure_range(const figure *fig, double *xlo, double *xhi, double *ylo, double *yhi)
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
    if (!any) {
        *xlo = 0; *xhi = 1; *ylo = 0; *yhi = 1;
        return false;
    }
    if (fig->y_from_zero && *ylo > 0) *ylo = 0;
    if (fig->y_from_zero && *yhi < 0) *yhi = 0;
    if (fig->same_scale) {
        double lo = fmin(*xlo, *ylo), hi = fmax(*xhi, *yhi);
        *xlo = *ylo = lo;
        *xhi = *yhi = hi;
    }
    return true;
}

tt_status axis_fit_figure(const figure *fig, axis_scale *ax, axis_scale *ay, char *err, size_t errlen)
{
    double xlo, xhi, ylo, yhi;
    if (!fig || fig->nseries == 0 || !axis_figure_range(fig, &xlo, &xhi, &ylo, &yhi)) {
        snprintf(err, errlen, "the figure has no valid points to draw (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    axis_fit(ax, xlo, xhi, 8);
    axis_fit(ay, ylo, yhi, 6);
    return TT_OK;
}
