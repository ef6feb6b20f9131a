/* shear.c — shear laws (1), (5), (11) and shear displacement (6)-(8). */
#define _GNU_SOURCE 1   /* sincos(): one call for both */
#include "shear.h"

#include <math.h>

void tt_shear_strength(const tt_scenario *s, double pressure, double slip,
                       double *tau_lat, double *tau_long)
{
    switch (s->model.shear_law) {
    case TT_LAW_WONG_MU:          /* (5) tau = p mu (1 - e^(-j/K)) */
    case TT_LAW_COULOMB:          /* rigid-plastic: tau = p mu */
        *tau_lat = *tau_long = pressure * s->soil.friction_coefficient;
        break;
    case TT_LAW_KITANO_JYOZAKI:
        /* (1): mu_y = E1 (1 - e^(-E2 i_y)) along the track with i_y its
         * slip; laterally the element slides fully, mu_x = E1. */
        *tau_lat = pressure * TT_KITANO_E1;
        *tau_long = pressure * TT_KITANO_E1 * (1.0 - exp(-TT_KITANO_E2 * slip));
        break;
    case TT_LAW_JANOSI_HANAMOTO:
    default:                      /* (11) Mohr-Coulomb strength */
        *tau_lat = *tau_long = s->soil.cohesion + pressure * tan(s->soil.friction_angle);
        break;
    }
}

bool tt_shear_is_gradual(int shear_law)
{
    return shear_law == TT_LAW_JANOSI_HANAMOTO || shear_law == TT_LAW_WONG_MU;
}

/* d sinc(h)/dh = (cos h - sinc h)/h, which cancels for small h: there
 * its series sum_k (-1)^k 2k h^(2k-1)/(2k+1)!, k = 1..7 (the first omitted
 * term is below 1e-17 for |h| <= 1/2). */
static double dsinc_of(double h, double sinc, double cosine)
{
    if (fabs(h) > 0.5)
        return (cosine - sinc) / h;
    const double z = h * h;
    double d = -14.0 / 1307674368000.0;             /* k = 7: -14/15! */
    d = 12.0 / 6227020800.0 + z * d;                /* 12/13! */
    d = -10.0 / 39916800.0 + z * d;                 /* -10/11! */
    d = 8.0 / 362880.0 + z * d;                     /* 8/9! */
    d = -6.0 / 5040.0 + z * d;                      /* -6/7! */
    d = 4.0 / 120.0 + z * d;                        /* 4/5! */
    d = -2.0 / 6.0 + z * d;                         /* -2/3! */
    return h * d;
}

void tt_shear_sincos_wide(double h, double *S, double *C, double *sinc)
{
    sincos(h, S, C);
    *sinc = *S / h;
}

void tt_shear_line_init_d(tt_shear_line *line, const tt_shear_belt *belt, double yr)
{
    tt_shear_line_init(line, belt, yr);
    const double t = line->t, S = line->S, C = line->C, sn = line->sinc;
    /* per unit omega, h = omega t/2 moves by t/2: dS = C t/2, dC = -S t/2,
     * d sinc = sinc'(h) t/2 */
    const double dS = 0.5 * t * C, dC = -0.5 * t * S;
    const double dsn = 0.5 * t * dsinc_of(line->h, sn, C);
    line->dax = t * (dS * sn + S * dsn);
    line->dbx = 2.0 * yr * (dS * C + S * dC);
    line->day = t * (dsn * C + sn * dC);
    line->dby = 4.0 * yr * S * dS;
    line->sx = 2.0 * S * C;             /* d/ds0, where d yr = -1 */
    line->sy = 2.0 * S * S;
}

double tt_shear_line_displacement_d(const tt_shear_line *l, double wx, double x, double dj[3])
{
    const double jx = -(wx * l->ax + l->bx);
    const double jy = wx * l->ay - l->by;
    const double j = sqrt(jx * jx + jy * jy);
    if (j == 0.0) {
        dj[0] = dj[1] = dj[2] = 0.0;
        return 0.0;
    }
    const double inv = 1.0 / j;
    dj[0] = (jy * l->ay - jx * l->ax) * inv;                                    /* d/dv */
    dj[1] = (jy * (x * l->ay + wx * l->day - l->dby) - jx * (x * l->ax + wx * l->dax + l->dbx)) * inv;
    dj[2] = (jx * l->sx + jy * l->sy) * inv;                                    /* d/ds0 */
    return j;
}
