/* output.c — the result rows of sensitivity and uncertainty tables. */
#include "output.h"

#include <float.h>
#include <math.h>
#include <string.h>

static const tt_output_info OUTPUTS[TT_OUT_COUNT] = {
    [TT_OUT_TURNING_RADIUS] = { "turning_radius", "R_s", "turning radius", TT_Q_LENGTH, "m", 1.0 },
    [TT_OUT_YAW_RATE] = { "yaw_rate", "ω_s", "yaw rate", TT_Q_ANGULAR_SPEED, "rad/s", 1.0 },
    [TT_OUT_MT_OUTER] = { "MT_outer", "M_T,o", "lateral shear moment, outer", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_MT_INNER] = { "MT_inner", "M_T,i", "lateral shear moment, inner", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_MD_OUTER] = { "Md_outer", "M_d,o", "bulldozing moment, outer", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_MD_INNER] = { "Md_inner", "M_d,i", "bulldozing moment, inner", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_M_OUTER] = { "M_outer", "M_o", "turning resistance moment, outer", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_M_INNER] = { "M_inner", "M_i", "turning resistance moment, inner", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_T_OUTER] = { "T_outer", "T_o", "outer sprocket torque", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_T_INNER] = { "T_inner", "T_i", "inner sprocket torque", TT_Q_MOMENT, "kN·m", 1e3 },
    [TT_OUT_SLIP_OUTER] = { "slip_outer", "σ_o", "predicted outer slip (E4)", TT_Q_RATIO, "", 1.0 },
    [TT_OUT_SKID_INNER] = { "skid_inner", "σ_i", "predicted inner skid (E4)", TT_Q_RATIO, "", 1.0 },
    [TT_OUT_OFFSET_S0] = { "offset_s0", "s_0", "offset of the turning centre (E4)", TT_Q_LENGTH, "cm", 0.01 },
};

const tt_output_info *tt_output_get(tt_output k)
{
    return (unsigned)k < TT_OUT_COUNT ? &OUTPUTS[k] : NULL;
}

tt_output tt_output_find(const char *name)
{
    for (int k = 0; name && k < TT_OUT_COUNT; k++)
        if (strcmp(name, OUTPUTS[k].name) == 0)
            return (tt_output)k;
    return TT_OUT_COUNT;
}

bool tt_output_defined(const tt_scenario *s, tt_output k)
{
    switch (k) {
    case TT_OUT_TURNING_RADIUS:
    case TT_OUT_YAW_RATE:
        return s->turn.mode != TT_MODE_STRAIGHT;
    case TT_OUT_SLIP_OUTER:
    case TT_OUT_SKID_INNER:
    case TT_OUT_OFFSET_S0:
        return s->model.kinematics == TT_KIN_PREDICTED;
    default:
        return (unsigned)k < TT_OUT_COUNT;
    }
}

double tt_output_value(const tt_result *r, tt_output k)
{
    switch (k) {
    case TT_OUT_TURNING_RADIUS: return r->turning_radius;
    case TT_OUT_YAW_RATE:       return r->yaw_rate;
    case TT_OUT_MT_OUTER:       return r->outer.MT;
    case TT_OUT_MT_INNER:       return r->inner.MT;
    case TT_OUT_MD_OUTER:       return r->outer.Md;
    case TT_OUT_MD_INNER:       return r->inner.Md;
    case TT_OUT_M_OUTER:        return r->outer.M;
    case TT_OUT_M_INNER:        return r->inner.M;
    case TT_OUT_T_OUTER:        return r->outer.T;
    case TT_OUT_T_INNER:        return r->inner.T;
    case TT_OUT_SLIP_OUTER:     return r->outer.slip;
    case TT_OUT_SKID_INNER:     return r->inner.slip;
    case TT_OUT_OFFSET_S0:      return r->offset_s0;
    case TT_OUT_COUNT:          break;
    }
    return NAN;
}

/* The equilibrium is accepted at a relative residual of ~1e-10
 * (extensions.md, E4); its unknowns then carry about that relative error.
 * Measured: the predicted slip varies by ~5e-11 relative between nearby
 * points, s_0 by ~2e-12 m. */
#define NOISE_RESIDUAL_FLOOR 1e-10
#define NOISE_RESIDUAL_MARGIN 10.0
#define NOISE_ROUNDOFF (16.0 * DBL_EPSILON)

double tt_output_noise(const tt_scenario *s, const tt_result *r, tt_output k)
{
    const double y = fabs(tt_output_value(r, k));
    double e = NOISE_ROUNDOFF * y;
    const double r_over_B = s->vehicle.sprocket_radius / s->vehicle.tread;
    switch (k) {
    case TT_OUT_MT_OUTER:
    case TT_OUT_M_OUTER:
        e += r->outer.err_MT;
        break;
    case TT_OUT_MT_INNER:
    case TT_OUT_M_INNER:
        e += r->inner.err_MT;
        break;
    case TT_OUT_T_OUTER:
    case TT_OUT_T_INNER:            /* (21)-(22): T = r (M_o + M_i)/B (+ r R_j, closed form) */
        e += r_over_B * (r->outer.err_MT + r->inner.err_MT);
        break;
    default:
        break;
    }
    if (r->predicted) {
        /* everything follows the equilibrium's unknowns; s_0 is often ~0,
         * so its bound is relative to the track length */
        const double rel = NOISE_RESIDUAL_MARGIN * fmax(r->residual, NOISE_RESIDUAL_FLOOR);
        e += rel * (k == TT_OUT_OFFSET_S0 ? s->vehicle.track_length : y);
    }
    return e;
}
