/* shear.h — shear laws and the shear displacement of a contact element,
 * equations (1), (5)-(8), (11). */
#ifndef TT_SHEAR_H
#define TT_SHEAR_H

#include <math.h>
#include <stdbool.h>
#include "scenario.h"

/* Kitano-Jyozaki constants of (1) [certain]. */
#define TT_KITANO_E1 0.44
#define TT_KITANO_E2 20.0

/* Strength of the interface under normal pressure p for the scenario's law:
 * tau_lat multiplies the lateral component, tau_long the longitudinal one
 * (they differ only for the anisotropic Kitano-Jyozaki law (1), whose
 * longitudinal coefficient depends on the track's slip). Janosi-Hanamoto
 * (11): c + p tan(phi); Wong (5) and Coulomb: p mu. */
void tt_shear_strength(const tt_scenario *s, double pressure, double slip,
                       double *tau_lat, double *tau_long);

/* True when the law mobilises shear gradually with displacement,
 * 1 - e^(-j/K) ((5), (11)); false for the rigid-plastic laws (fully
 * mobilised wherever the element slides). */
bool tt_shear_is_gradual(int shear_law);

/* (6)-(8): magnitude j of the shear displacement of the element that is now
 * at longitudinal position yr (measured from the turning centre's fore-aft
 * position) on a belt line whose ground speed is wx = omega*X, with belt
 * speed U != 0 and leading edge at yr_edge (sign(U)*L/2 - s0).
 * Written with sin/cos of half angles so that omega -> 0 (straight
 * running, X -> infinity) stays exact: j -> |U - wx| t.
 *
 * In two steps: tt_shear_line_init does everything that depends only on
 * the element's longitudinal position (contact time, hull rotation),
 * tt_shear_line_displacement the lateral part. Cubature rules put many
 * points on one line y = const, so the patch integrator prepares each
 * line once. */
typedef struct {
    double t, S, C, sinc, yr, belt_speed;
    double h;          /* omega t/2 */
    /* j_x = -(wx ax + bx), j_y = wx ay - by on this line */
    double ax, bx, ay, by;
    /* their derivatives in omega, and d(j_x, j_y)/ds0: tt_shear_line_init_d only */
    double dax, dbx, day, dby, sx, sy;
} tt_shear_line;

/* sinc h = sin(h)/h and cos h by their Taylor series, for |h| <= 1: the
 * first omitted terms, h^18/19! and h^20/20!, are below 1e-17, and the
 * Horner sums in h^2 (all terms of one sign pattern, falling by at least
 * 1/6 per step) round to within a few units in the last place. About a
 * third of the instructions of sincos plus the division of sinc. */
static inline void tt_shear_sinc_cos_small(double h, double *sinc, double *cosine)
{
    const double z = h * h;
    /* sinc: sum_k (-1)^k z^k/(2k+1)!, k = 0..8 */
    double sn = 1.0 / 355687428096000.0;            /* 1/17! */
    sn = 1.0 / 1307674368000.0 - z * sn;            /* 1/15! */
    sn = 1.0 / 6227020800.0 - z * sn;               /* 1/13! */
    sn = 1.0 / 39916800.0 - z * sn;                 /* 1/11! */
    sn = 1.0 / 362880.0 - z * sn;                   /* 1/9! */
    sn = 1.0 / 5040.0 - z * sn;                     /* 1/7! */
    sn = 1.0 / 120.0 - z * sn;                      /* 1/5! */
    sn = 1.0 / 6.0 - z * sn;                        /* 1/3! */
    *sinc = 1.0 - z * sn;
    /* cos: sum_k (-1)^k z^k/(2k)!, k = 0..9 */
    double cs = 1.0 / 6402373705728000.0;           /* 1/18! */
    cs = 1.0 / 20922789888000.0 - z * cs;           /* 1/16! */
    cs = 1.0 / 87178291200.0 - z * cs;              /* 1/14! */
    cs = 1.0 / 479001600.0 - z * cs;                /* 1/12! */
    cs = 1.0 / 3628800.0 - z * cs;                  /* 1/10! */
    cs = 1.0 / 40320.0 - z * cs;                    /* 1/8! */
    cs = 1.0 / 720.0 - z * cs;                      /* 1/6! */
    cs = 1.0 / 24.0 - z * cs;                       /* 1/4! */
    cs = 0.5 - z * cs;                              /* 1/2! */
    *cosine = 1.0 - z * cs;
}

/* sin h, cos h and sinc h for |h| > 1 (sincos and a division). */
void tt_shear_sincos_wide(double h, double *S, double *C, double *sinc);

/* What a patch's lines share: the belt speed U != 0, its reciprocal (a
 * line multiplies: a division costs as much as the rest of the contact
 * time and angle), the yaw rate omega and the leading edge yr_edge
 * (sign(U)*L/2 - s0). */
typedef struct {
    double U, inv_U, omega, yr_edge;
} tt_shear_belt;

static inline void tt_shear_belt_init(tt_shear_belt *belt, double belt_speed, double omega,
                                      double yr_edge)
{
    *belt = (tt_shear_belt){belt_speed, belt_speed != 0.0 ? 1.0 / belt_speed : 0.0, omega, yr_edge};
}

/* (inline: the cubature prepares a line for every few points) */
static inline void tt_shear_line_init(tt_shear_line *line, const tt_shear_belt *belt, double yr)
{
    /* (6)-(7): in contact for t = (y_e - y)/U, the hull turned theta = omega t. */
    const double belt_speed = belt->U;
    const double t = (belt->yr_edge - yr) * belt->inv_U;
    const double h = 0.5 * belt->omega * t;
    double S, C, sn;
    if (fabs(h) <= 1.0) {               /* the usual case, and the hot path */
        tt_shear_sinc_cos_small(h, &sn, &C);
        S = h * sn;
    } else {
        tt_shear_sincos_wide(h, &S, &C, &sn);
    }
    line->S = S;
    line->C = C;
    line->sinc = sn;
    line->h = h;
    line->t = t;
    line->yr = yr;
    line->belt_speed = belt_speed;
    /*   j_x = X (cos theta - 1) - y sin theta
     *   j_y = X sin theta + y cos theta - y_e
     * With X = wx/omega, h = theta/2, S = sin h, C = cos h, sinc h = S/h:
     *   X (cos theta - 1) = -2 wx t S^2/theta = -wx t S sinc(h)
     *   X sin theta       = wx t sinc(h) C
     *   y cos theta - y_e = -U t - 2 y S^2          (y - y_e = -U t)
     * so j_x and j_y are affine in wx on a line */
    line->ax = t * S * sn;
    line->bx = 2.0 * yr * S * C;
    line->ay = t * sn * C;
    line->by = belt_speed * t + 2.0 * yr * S * S;
}

/* (inline: the integrand's hot path calls it at every point) */
static inline double tt_shear_line_displacement(const tt_shear_line *l, double wx)
{
    const double jx = -(wx * l->ax + l->bx);
    const double jy = wx * l->ay - l->by;
    return sqrt(jx * jx + jy * jy);    /* (8) */
}

/* tt_shear_line_init, prepared for tt_shear_line_displacement_d too. */
void tt_shear_line_init_d(tt_shear_line *line, const tt_shear_belt *belt, double yr);

/* The same j, and its derivatives dj[0..2] with respect to the ground
 * speed v of the track centre line, the yaw rate omega and the fore-aft
 * offset s0 of the turning centre, at a fixed point (x, y) of the patch and
 * a fixed belt speed: wx = v + omega x, yr = y - s0 (the contact time
 * (y_e - y)/U does not depend on s0). dj = 0 where j = 0. */
double tt_shear_line_displacement_d(const tt_shear_line *line, double wx, double x, double dj[3]);


#endif
