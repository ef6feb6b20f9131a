/* pressure.c — the normal pressure along a track (pressure.h,
 * docs/model.md §12).
 *
 * The wheel form: n road wheels, each centred in its n-th of the contact
 * length, under a sinusoidal multi-peak distribution (Wong, Theory of
 * Ground Vehicles, the tractive effort of a track with peaks under the
 * road wheels):
 *     f(y) = 1 - cos(2 pi n (y + L/2)/L) = 1 - (-1)^n cos(2 pi n y/L),
 * twice the trend under each wheel, zero midway between wheels and at the
 * contact's ends, mean 1 over the contact. The even form in y is used so
 * that a profile and its mirror image are exact mirror images in floating
 * point too (the pivot turn's point symmetry). */
#include "pressure.h"

#include <math.h>

#define PI 3.14159265358979323846

/* sign (-1)^n and wavenumber 2 pi n/L of the wheel form */
static double wheel_sign(int n) { return (n % 2) ? -1.0 : 1.0; }
static double wheel_omega(int n, double L) { return 2.0 * PI * (double)n / L; }

/* f(y) of the wheel form (1 with no wheels) */
static double wheel_form(int n, double L, double y)
{
    if (n <= 0)
        return 1.0;
    return 1.0 - wheel_sign(n) * cos(wheel_omega(n, L) * fabs(y));
}

/* integral of y^m cos(w y) from a to b, m = 0, 1, 2 */
static double cos_moment(int m, double w, double a, double b)
{
    double F[2];
    const double ys[2] = {a, b};
    for (int i = 0; i < 2; i++) {
        const double y = ys[i], s = sin(w * y), c = cos(w * y);
        if (m == 0)
            F[i] = s / w;
        else if (m == 1)
            F[i] = y * s / w + c / (w * w);
        else
            F[i] = y * y * s / w + 2.0 * y * c / (w * w) - 2.0 * s / (w * w * w);
    }
    return F[1] - F[0];
}

/* The front-loaded partial contact [yl, L/2] of the wheel form with the
 * trend q = (y - yl): A = integral q f, B = integral y q f. */
static void wheel_partial(int n, double L, double yl, double *A, double *B)
{
    const double h = 0.5 * L, w = wheel_omega(n, L), sg = wheel_sign(n);
    const double c0 = cos_moment(0, w, yl, h), c1 = cos_moment(1, w, yl, h),
                 c2 = cos_moment(2, w, yl, h);
    *A = 0.5 * (h - yl) * (h - yl) - sg * (c1 - yl * c0);
    *B = (h * h * h - yl * yl * yl) / 3.0 - 0.5 * yl * (h * h - yl * yl) - sg * (c2 - yl * c1);
}

/* The profile for a load resultant at e >= 0 (front-loaded). */
static tt_status solve_front(int model, int wheels, double L, double e, tt_pressure *p)
{
    const double h = 0.5 * L;
    const int n = (model == TT_PRESSURE_WHEELS) ? wheels : 0;
    *p = (tt_pressure){.model = model, .length = L, .centre = e, .lo = -h, .hi = h,
                       .a = 1.0, .k = 0.0, .y0 = 0.0, .wheels = n};
    if (n == 0) {
        /* linear: 1 + k y with integral y (1 + k y) = k L^3/12 = L e */
        if (e <= L / 6.0) {
            p->k = 12.0 * e / (L * L);
            return TT_OK;
        }
        /* partial contact: a triangle with its centroid at e, zero at the
         * lift-off line (the no-tension footing): length 3 (L/2 - e) */
        const double lc = 3.0 * (h - e);
        p->lo = h - lc;
        p->y0 = p->lo;
        p->a = 0.0;
        p->k = 2.0 * L / (lc * lc);
        return TT_OK;
    }
    /* wheels, full contact: integral y^2 f = L^3 (1/12 - 1/(2 pi^2 n^2)) */
    const double I2 = L * L * L * (1.0 / 12.0 - 1.0 / (2.0 * PI * PI * (double)n * (double)n));
    const double k = L * e / I2;
    if (k * h <= 1.0) {
        p->k = k;
        return TT_OK;
    }
    /* partial contact: q = k (y - yl) on [yl, L/2], yl where the centroid
     * of q f is e. The centroid rises monotonically with yl (the weights
     * (y - yl) are ordered by likelihood ratio), so bisection finds it. */
    double lo = -h, hi = h;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * L; it++) {
        const double mid = 0.5 * (lo + hi);
        double A, B;
        wheel_partial(n, L, mid, &A, &B);
        if (B > e * A)
            hi = mid;
        else
            lo = mid;
    }
    const double yl = 0.5 * (lo + hi);
    double A, B;
    wheel_partial(n, L, yl, &A, &B);
    if (!(A > 0.0) || !isfinite(A))
        return TT_ERR_RANGE;
    p->lo = yl;
    p->y0 = yl;
    p->a = 0.0;
    p->k = L / A;
    return TT_OK;
}

tt_status tt_pressure_solve(int model, int wheels, double length, double centre, tt_pressure *out)
{
    if (!out || !(length > 0.0) || !isfinite(length) || !isfinite(centre) || wheels < 0 ||
        wheels > TT_MAX_ROAD_WHEELS || model < 0 || model >= TT_PRESSURE_COUNT)
        return TT_ERR_INVALID;
    const double h = 0.5 * length;
    if (!(fabs(centre) < h))
        return TT_ERR_RANGE;         /* the resultant outside the track: it tips over an end */
    const bool peaks = (model == TT_PRESSURE_WHEELS && wheels > 0);
    if (model == TT_PRESSURE_UNIFORM || (!peaks && centre == 0.0)) {
        *out = (tt_pressure){.model = TT_PRESSURE_UNIFORM, .length = length, .centre = 0.0,
                             .lo = -h, .hi = h, .a = 1.0};
        return TT_OK;
    }
    const tt_status st = solve_front(peaks ? TT_PRESSURE_WHEELS : TT_PRESSURE_LINEAR, wheels,
                                     length, fabs(centre), out);
    if (st != TT_OK || centre >= 0.0)
        return st;
    /* rear-loaded: the mirror image, exactly */
    const double lo = out->lo;
    out->lo = -out->hi;
    out->hi = -lo;
    out->k = -out->k;
    out->y0 = -out->y0;
    out->centre = centre;
    return TT_OK;
}

bool tt_pressure_in_contact(const tt_pressure *p, double y)
{
    return y >= p->lo && y <= p->hi;
}

double tt_pressure_shape(const tt_pressure *p, double y)
{
    if (p->model == TT_PRESSURE_UNIFORM)
        return 1.0;
    if (!tt_pressure_in_contact(p, y))
        return 0.0;
    const double q = p->a + p->k * (y - p->y0);
    return p->wheels > 0 ? q * wheel_form(p->wheels, p->length, y) : q;
}

bool tt_pressure_is_uniform(const tt_pressure *p)
{
    return p->model == TT_PRESSURE_UNIFORM;
}

bool tt_pressure_same(const tt_pressure *a, const tt_pressure *b)
{
    if (a->model != b->model)
        return false;
    if (a->model == TT_PRESSURE_UNIFORM)
        return true;
    return a->length == b->length && a->centre == b->centre && a->lo == b->lo && a->hi == b->hi &&
           a->a == b->a && a->k == b->k && a->y0 == b->y0 && a->wheels == b->wheels;
}

bool tt_pressure_is_mirror(const tt_pressure *a, const tt_pressure *b)
{
    if (a->model != b->model || a->length != b->length)
        return false;
    if (a->model == TT_PRESSURE_UNIFORM)
        return true;
    return a->wheels == b->wheels && a->centre == -b->centre;
}

int tt_pressure_cuts(const tt_pressure *p, double *cuts, int max)
{
    int n = 0;
    if (p->model == TT_PRESSURE_UNIFORM)
        return 0;
    const double h = 0.5 * p->length;
    if (p->lo > -h && n < max)
        cuts[n++] = p->lo;
    if (p->wheels > 0) {
        /* peaks and troughs at y = -L/2 + m L/(2n), written as (m - n) L/(2n) so that
         * the mirror image's cuts are the exact negatives */
        const int nw = p->wheels;
        for (int m = 1; m < 2 * nw && n < max; m++) {
            const double y = (double)(m - nw) * p->length / (2.0 * (double)nw);
            if (y > p->lo && y < p->hi)
                cuts[n++] = y;
        }
    }
    if (p->hi < h && n < max)
        cuts[n++] = p->hi;
    return n;
}

double tt_pressure_peak(const tt_pressure *p)
{
    if (p->model == TT_PRESSURE_UNIFORM)
        return 1.0;
    double peak = fmax(tt_pressure_shape(p, p->lo), tt_pressure_shape(p, p->hi));
    if (p->wheels > 0) {
        /* the maximum lies within a fraction of a half period of a peak of
         * the wheel form; sample each half period finely */
        const int samples = 16 * 2 * p->wheels;
        for (int i = 0; i <= samples; i++) {
            const double y = p->lo + (p->hi - p->lo) * (double)i / samples;
            peak = fmax(peak, tt_pressure_shape(p, y));
        }
    }
    return peak;
}
