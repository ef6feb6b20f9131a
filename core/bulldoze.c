/* bulldoze.c — Rankine passive earth pressure on the side faces of the
 * sunken track, equations (18)-(19). */
#include "bulldoze.h"

#include <math.h>

double tt_bulldoze_passive_coefficient(double friction_angle)
{
    /* N_phi = tan^2(45 deg + phi/2) */
    const double t = tan(M_PI / 4.0 + 0.5 * friction_angle);
    return t * t;
}

double tt_bulldoze_force(double unit_weight, double cohesion, double friction_angle, double sinkage)
{
    /* (18) smooth vertical face, plane strain (L >> Z_0) */
    const double n_phi = tt_bulldoze_passive_coefficient(friction_angle);
    return 0.5 * unit_weight * sinkage * sinkage * n_phi + 2.0 * cohesion * sinkage * sqrt(n_phi);
}

double tt_bulldoze_moment(double force_per_length, double track_length)
{
    /* (19) with s0 = 0 the front half pushes towards O, the rear half away:
     * M_d = 2 * integral_0^{L/2} F_p y dy = F_p L^2 / 4 */
    return 0.25 * force_per_length * track_length * track_length;
}
