/* topview.c — geometry and stress field of the top view (topview.h). */
#include "topview.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "track.h"

/* The patch integrator's input for one track, as the model built it. */
static void patch_input_for(const tt_scenario *s, const tt_result *r, const tt_track_result *t,
                            tt_patch_input *in)
{
    tt_track_patch_input(s, &t->state, t->belt_speed, t->ground_speed, t->slip, fabs(r->yaw_rate),
                         r->predicted ? r->offset_s0 : 0.0, in);
}

tt_status topview_build(const tt_scenario *s, const tt_result *r, topview *tv)
{
    memset(tv, 0, sizeof *tv);
    if (!s || !r || !(r->status == TT_OK || r->status == TT_ERR_ACCURACY))
        return TT_ERR_INVALID;
    tv->right = s->turn.direction == TT_DIR_RIGHT;
    tv->straight = r->straight;
    tv->L = s->vehicle.track_length;
    tv->b = s->vehicle.track_width;
    tv->B = s->vehicle.tread;
    tv->Rs = fabs(r->turning_radius);
    tv->s0 = r->predicted ? r->offset_s0 : 0.0;
    tv->X_outer = tv->Rs + tv->B / 2;
    tv->X_inner = tv->Rs - tv->B / 2;
    tv->o_near = !tv->straight && tv->Rs <= 3.0 * tv->B;
    patch_input_for(s, r, &r->outer, &tv->in_outer);
    patch_input_for(s, r, &r->inner, &tv->in_inner);
    const tt_patch_input *in[2] = { &tv->in_outer, &tv->in_inner };
    const tt_track_result *t[2] = { &r->outer, &r->inner };
    double *tau[2] = { &tv->tau_max_outer, &tv->tau_max_inner };
    double *p[2] = { &tv->p_outer, &tv->p_inner }, *pk[2] = { &tv->p_peak_outer, &tv->p_peak_inner };
    for (int k = 0; k < 2; k++) {
        const double peak = tt_pressure_peak(&in[k]->pressure);
        *tau[k] = in[k]->tau_max;
        if (!tt_pressure_is_uniform(&in[k]->pressure))
            *tau[k] = in[k]->tau_cohesion + (in[k]->tau_max - in[k]->tau_cohesion) * peak;
        *p[k] = t[k]->pressure;
        *pk[k] = t[k]->pressure * peak;
    }
    return TT_OK;
}

/* Which track (0 outer, 1 inner) has (X, Y) on its patch and in contact,
 * with its local lateral coordinate; -1 if none. */
static int patch_at(const topview *tv, double X, double Y, double *x)
{
    const double Xc[2] = { tv->X_outer, tv->X_inner };
    const tt_patch_input *in[2] = { &tv->in_outer, &tv->in_inner };
    for (int k = 0; k < 2; k++) {
        *x = X - Xc[k];
        if (fabs(*x) > in[k]->width / 2 || fabs(Y) > in[k]->length / 2)
            continue;
        if (!tt_pressure_is_uniform(&in[k]->pressure) && !tt_pressure_in_contact(&in[k]->pressure, Y))
            return -1;                     /* a lifted end: no contact */
        return k;
    }
    return -1;
}

double topview_pressure(const topview *tv, double X, double Y, bool *on)
{
    double x;
    const int k = patch_at(tv, X, Y, &x);
    if (on)
        *on = k >= 0;
    if (k < 0)
        return 0.0;
    const tt_patch_input *in = k == 0 ? &tv->in_outer : &tv->in_inner;
    return (k == 0 ? tv->p_outer : tv->p_inner) * tt_pressure_shape(&in->pressure, Y);
}

double topview_p_max(const topview *tv)
{
    return fmax(tv->p_peak_outer, tv->p_peak_inner);
}

double topview_stress(const topview *tv, double X, double Y, bool *on)
{
    double x;
    const int k = patch_at(tv, X, Y, &x);
    if (on)
        *on = k >= 0;
    if (k < 0)
        return 0.0;
    double tx, ty;
    tt_patch_stress(k == 0 ? &tv->in_outer : &tv->in_inner, x, Y, &tx, &ty);
    return isfinite(tx) ? tx : 0.0;
}

void topview_title(const topview *tv, topview_title_length length, char *buf, size_t len)
{
    const char *stress = length == TOPVIEW_TITLE_FULL ? ": lateral shear stress τ_x" : "";
    if (length == TOPVIEW_TITLE_SHORT)
        snprintf(buf, len, "Top view");
    else if (tv->straight)
        snprintf(buf, len, "Top view, straight running%s", stress);
    else
        snprintf(buf, len, "Top view, %s turn, R_s = %.3g m%s", tv->right ? "right" : "left", tv->Rs, stress);
}

double topview_tau_max(const topview *tv)
{
    return fmax(tv->tau_max_outer, tv->tau_max_inner);
}

void topview_tau_max_text(const topview *tv, char *buf, size_t len)
{
    double o = tv->tau_max_outer / 1e3, i = tv->tau_max_inner / 1e3;
    if (fabs(o - i) <= 5e-3 * fmax(fabs(o), fabs(i)))
        snprintf(buf, len, "τ_max = %.3g kPa", o);
    else
        snprintf(buf, len, "τ_max %.3g / %.3g kPa (outer / inner)", o, i);
}
