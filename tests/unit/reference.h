/* reference.h — a slow, independent high-accuracy path for the patch
 * integrals, used only by the tests: equations (6)-(11) of docs/model.md §3 written
 * literally (explicit X, cos and sin of the full angle) and integrated with
 * GSL's adaptive QAGP nested in x and y, with break points at the
 * singular lines. Nothing is shared with core/patch.c but the inputs.
 *
 * A pressure varying along the track (docs/model.md §12) is read from the
 * input's profile parameters and written out literally too: the trend
 * a + k (y - y0) on the contact [lo, hi] times the wheel form
 * 1 - cos(2 pi n (y + L/2)/L) as in the docs (not the even form the core
 * evaluates), the strength c + (tau_max - c) p/p_m, nothing outside the
 * contact, and the belt starting to shear at the contact's front. */
#ifndef TT_TEST_REFERENCE_H
#define TT_TEST_REFERENCE_H

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "patch.h"
#include "shear.h"

typedef struct {
    const tt_patch_input *in;
    int comp;            /* 0 Fx, 1 Fy, 2 y*tau_x, 3 x*tau_y */
    double y;            /* current outer variable */
    gsl_integration_workspace *w_inner;
    double xb[8];
    size_t nxb;
    int failed;          /* an integration that did not reach its tolerance */
} ref_ctx;

#define REF_PI 3.14159265358979323846

static int ref_varying(const tt_patch_input *in)
{
    return in->pressure.model != TT_PRESSURE_UNIFORM;
}

/* the contact along the track */
static void ref_contact(const tt_patch_input *in, double *lo, double *hi)
{
    *lo = ref_varying(in) ? in->pressure.lo : -0.5 * in->length;
    *hi = ref_varying(in) ? in->pressure.hi : 0.5 * in->length;
}

/* p(y)/p_m, docs/model.md §12 */
static double ref_shape(const tt_patch_input *in, double y)
{
    const tt_pressure *p = &in->pressure;
    if (!ref_varying(in))
        return 1.0;
    double q = p->a + p->k * (y - p->y0);
    if (p->wheels > 0)
        q *= 1.0 - cos(2.0 * REF_PI * p->wheels * (y + 0.5 * in->length) / in->length);
    return q;
}

static void ref_stress(const tt_patch_input *in, double x, double y, double *tx, double *ty)
{
    const double U = in->belt_speed, w = in->yaw_rate, s0 = in->offset;
    double lo, hi;
    ref_contact(in, &lo, &hi);
    const double X = in->ground_speed / w + x;            /* omega != 0 here */
    const double vsx = -w * (y - s0), vsy = w * X - U;
    const double vs = hypot(vsx, vsy);
    if (vs == 0.0) {
        *tx = *ty = 0.0;
        return;
    }
    double mob = 1.0;
    if (U != 0.0 && tt_shear_is_gradual(in->shear_law)) {
        const double ye = U > 0 ? hi : lo;                 /* the contact's front */
        const double theta = w * (ye - y) / U;            /* (6): contact time times yaw rate */
        const double yr = y - s0, yer = ye - s0;
        const double jx = X * (cos(theta) - 1.0) - yr * sin(theta);   /* (6) */
        const double jy = X * sin(theta) + yr * cos(theta) - yer;     /* (7) */
        mob = 1.0 - exp(-hypot(jx, jy) / in->shear_modulus);          /* (8), (11) */
    }
    double tau = in->tau_max, tau_long = in->tau_max_long;
    if (ref_varying(in)) {
        const double sh = ref_shape(in, y), c = in->tau_cohesion;
        tau = c + (tau - c) * sh;
        tau_long = c + (tau_long - c) * sh;
    }
    *tx = tau * mob * w * (y - s0) / vs;                              /* (10) cos delta */
    *ty = tau_long * mob * (U - w * X) / vs;
}

static double ref_inner(double x, void *p)
{
    const ref_ctx *c = p;
    double tx, ty;
    ref_stress(c->in, x, c->y, &tx, &ty);
    return c->comp == 0 ? tx : c->comp == 1 ? ty : c->comp == 2 ? c->y * tx : x * ty;
}

static int cmpd(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static size_t ref_points(double lo, double hi, const double *cand, size_t n, double *out)
{
    size_t k = 0;
    out[k++] = lo;
    for (size_t i = 0; i < n; i++)
        if (isfinite(cand[i]) && cand[i] > lo + 1e-9 * (hi - lo) && cand[i] < hi - 1e-9 * (hi - lo))
            out[k++] = cand[i];
    out[k++] = hi;
    qsort(out, k, sizeof *out, cmpd);
    return k;
}

/* The integral of f over [pts[0], pts[n-1]] with break points: QAGP, and
 * where its extrapolation gives up (it declares round-off on the near-kinks
 * of the shear displacement's narrow valleys, e.g. behind a lifted front),
 * each interval again with the non-extrapolating 61-point rule. A result
 * whose error estimate is within REF_SLACK of the tolerance is kept (GSL
 * also says "round-off" a little above it, far below what the tests need);
 * beyond that *failed is set. */
#define REF_SLACK 100.0

static bool ref_good(int status, double r, double e, double epsabs, double epsrel)
{
    return status == GSL_SUCCESS || e <= REF_SLACK * fmax(epsabs, epsrel * fabs(r));
}

static double ref_qagp(gsl_function *f, double *pts, size_t n, double epsabs, double epsrel,
                       gsl_integration_workspace *w, int *failed)
{
    double r, e;
    const int before = *failed;
    int st = gsl_integration_qagp(f, pts, n, epsabs, epsrel, 2000, w, &r, &e);
    if (ref_good(st, r, e, epsabs, epsrel))
        return r;
    *failed = before;       /* what the discarded attempt met does not count */
    double sum = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        st = gsl_integration_qag(f, pts[i], pts[i + 1], epsabs / (double)n, epsrel, 2000, GSL_INTEG_GAUSS61, w,
                                 &r, &e);
        if (!ref_good(st, r, e, epsabs / (double)n, epsrel))
            *failed = 1;
        sum += r;
    }
    return sum;
}

static double ref_outer(double y, void *p)
{
    ref_ctx *c = p;
    c->y = y;
    gsl_function f = {ref_inner, c};
    double pts[8];
    memcpy(pts, c->xb, sizeof pts);
    return ref_qagp(&f, pts, c->nxb, 1e-13 * c->in->tau_max * c->in->width, 1e-11, c->w_inner, &c->failed);
}

/* Fx, Fy, M_T (resisting, >= 0 for the paper's case) of one patch, and
 * with ncomp = 4 also the longitudinal moment (integral of x tau_y).
 * Returns 0, or -1 if an integration missed its tolerance (the values are
 * then not a reference: the tests fail on it). */
static int reference_patch_n(const tt_patch_input *in, double *out, int ncomp)
{
    gsl_set_error_handler_off();
    const double hb = 0.5 * in->width;
    const double U = in->belt_speed, w = in->yaw_rate, v = in->ground_speed, s0 = in->offset;
    double ylo, yhi;
    ref_contact(in, &ylo, &yhi);
    /* singular lines: V_s = 0 at x* (and y = s0); j = 0 at y = 2 s0 - y_e, X0 = (y_e - s0) cot(theta/2) */
    double xc[2] = {(U - v) / w, NAN}, yc[64];
    size_t nyc = 0;
    yc[nyc++] = s0;
    if (ref_varying(in) && in->pressure.wheels > 0) {
        /* the wheel form's peaks and troughs */
        const int n = in->pressure.wheels;
        for (int m = 1; m < 2 * n && nyc < 40; m++)
            yc[nyc++] = -0.5 * in->length + m * in->length / (2.0 * n);
    }
    if (U != 0.0) {
        const double ye = U > 0 ? yhi : ylo;
        const double theta = 2.0 * w * (ye - s0) / U;
        xc[1] = (ye - s0) / tan(0.5 * theta) - v / w;
        yc[nyc++] = 2.0 * s0 - ye;
        /* shear build-up behind the leading edge */
        for (double d = in->shear_modulus * 0.25; d < in->length && nyc < 62; d *= 3.0)
            yc[nyc++] = ye - (U > 0 ? d : -d);
    }
    ref_ctx c = {.in = in, .w_inner = gsl_integration_workspace_alloc(2000)};
    c.nxb = ref_points(-hb, hb, xc, 2, c.xb);
    gsl_integration_workspace *wo = gsl_integration_workspace_alloc(2000);
    double ypts[66];
    const size_t nyp = ref_points(ylo, yhi, yc, nyc, ypts);
    for (int k = 0; k < ncomp; k++) {
        c.comp = k;
        gsl_function f = {ref_outer, &c};
        out[k] = ref_qagp(&f, ypts, nyp, 1e-12 * in->tau_max * in->width * in->length, 1e-10, wo, &c.failed);
    }
    out[2] *= (w < 0 ? -1.0 : 1.0);
    gsl_integration_workspace_free(wo);
    gsl_integration_workspace_free(c.w_inner);
    return c.failed ? -1 : 0;
}

static int reference_patch(const tt_patch_input *in, double out[3])
{
    return reference_patch_n(in, out, 3);
}

#endif
