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

void tt_shear_line_init(tt_shear_line *line, double belt_speed, double omega,
                        double yr, double yr_edge);
/* (inline: the integrand's hot path calls it at every point) */
static inline double tt_shear_line_displacement(const tt_shear_line *l, double wx)
{
    const double jx = -(wx * l->ax + l->bx);
    const double jy = wx * l->ay - l->by;
    return sqrt(jx * jx + jy * jy);    /* (8) */
}

/* tt_shear_line_init, prepared for tt_shear_line_displacement_d too. */
void tt_shear_line_init_d(tt_shear_line *line, double belt_speed, double omega,
                          double yr, double yr_edge);

/* The same j, and its derivatives dj[0..2] with respect to the ground
 * speed v of the track centre line, the yaw rate omega and the fore-aft
 * offset s0 of the turning centre, at a fixed point (x, y) of the patch and
 * a fixed belt speed: wx = v + omega x, yr = y - s0 (the contact time
 * (y_e - y)/U does not depend on s0). dj = 0 where j = 0. */
double tt_shear_line_displacement_d(const tt_shear_line *line, double wx, double x, double dj[3]);


#endif
