/* reference.h — a slow, independent high-accuracy path for the patch
 * integrals, used only by the tests: equations (6)-(11) of docs/model.md §3 written
 * literally (explicit X, cos and sin of the full angle) and integrated with
 * GSL's adaptive QAGP nested in x and y, with break points at the
 * singular lines. Nothing is shared with core/patch.c but the inputs. */
#ifndef TT_TEST_REFERENCE_H
#define TT_TEST_REFERENCE_H

#include <math.h>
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
} ref_ctx;

static void ref_stress(const tt_patch_input *in, double x, double y, double *tx, double *ty)
{
    const double U = in->belt_speed, w = in->yaw_rate, s0 = in->offset;
    const double X = in->ground_speed / w + x;            /* omega != 0 here */
    const double vsx = -w * (y - s0), vsy = w * X - U;
    const double vs = hypot(vsx, vsy);
    if (vs == 0.0) {
        *tx = *ty = 0.0;
        return;
    }
    double mob = 1.0;
    if (U != 0.0 && tt_shear_is_gradual(in->shear_law)) {
        const double ye = (U > 0 ? 0.5 : -0.5) * in->length;
        const double theta = w * (ye - y) / U;            /* (6): contact time times yaw rate */
        const double yr = y - s0, yer = ye - s0;
        const double jx = X * (cos(theta) - 1.0) - yr * sin(theta);   /* (6) */
        const double jy = X * sin(theta) + yr * cos(theta) - yer;     /* (7) */
        mob = 1.0 - exp(-hypot(jx, jy) / in->shear_modulus);          /* (8), (11) */
    }
    *tx = in->tau_max * mob * w * (y - s0) / vs;                      /* (10) cos delta */
    *ty = in->tau_max_long * mob * (U - w * X) / vs;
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

static double ref_outer(double y, void *p)
{
    ref_ctx *c = p;
    c->y = y;
    gsl_function f = {ref_inner, c};
    double r, e;
    double pts[8];
    memcpy(pts, c->xb, sizeof pts);
    gsl_integration_qagp(&f, pts, c->nxb, 1e-13 * c->in->tau_max * c->in->width, 1e-11, 2000,
                         c->w_inner, &r, &e);
    return r;
}

/* Fx, Fy, M_T (resisting, >= 0 for the paper's case) of one patch, and
 * with ncomp = 4 also the longitudinal moment (integral of x tau_y). */
static void reference_patch_n(const tt_patch_input *in, double *out, int ncomp)
{
    gsl_set_error_handler_off();
    const double hb = 0.5 * in->width, hl = 0.5 * in->length;
    const double U = in->belt_speed, w = in->yaw_rate, v = in->ground_speed, s0 = in->offset;
    /* singular lines: V_s = 0 at x* (and y = s0); j = 0 at y = 2 s0 - y_e, X0 = (y_e - s0) cot(theta/2) */
    double xc[2] = {(U - v) / w, NAN}, yc[16];
    size_t nyc = 0;
    yc[nyc++] = s0;
    if (U != 0.0) {
        const double ye = (U > 0 ? 0.5 : -0.5) * in->length;
        const double theta = 2.0 * w * (ye - s0) / U;
        xc[1] = (ye - s0) / tan(0.5 * theta) - v / w;
        yc[nyc++] = 2.0 * s0 - ye;
        /* shear build-up behind the leading edge */
        for (double d = in->shear_modulus * 0.25; d < in->length && nyc < 14; d *= 3.0)
            yc[nyc++] = ye - (U > 0 ? d : -d);
    }
    ref_ctx c = {.in = in, .w_inner = gsl_integration_workspace_alloc(2000)};
    c.nxb = ref_points(-hb, hb, xc, 2, c.xb);
    gsl_integration_workspace *wo = gsl_integration_workspace_alloc(2000);
    double ypts[18];
    const size_t nyp = ref_points(-hl, hl, yc, nyc, ypts);
    for (int k = 0; k < ncomp; k++) {
        c.comp = k;
        gsl_function f = {ref_outer, &c};
        double r, e;
        gsl_integration_qagp(&f, ypts, nyp, 1e-12 * in->tau_max * in->width * in->length, 1e-10,
                             2000, wo, &r, &e);
        out[k] = r;
    }
    out[2] *= (w < 0 ? -1.0 : 1.0);
    gsl_integration_workspace_free(wo);
    gsl_integration_workspace_free(c.w_inner);
}

static void reference_patch(const tt_patch_input *in, double out[3])
{
    reference_patch_n(in, out, 3);
}

#endif
