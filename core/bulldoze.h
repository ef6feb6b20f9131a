/* bulldoze.h — Rankine passive earth pressure on the track side faces,
 * equations (18)-(19). */
#ifndef TT_BULLDOZE_H
#define TT_BULLDOZE_H

/* N_phi = tan^2(45 deg + phi/2) */
double tt_bulldoze_passive_coefficient(double friction_angle);
/* (18) F_p = 1/2 gamma Z0^2 N_phi + 2 c Z0 sqrt(N_phi), N per metre of side face */
double tt_bulldoze_force(double unit_weight, double cohesion, double friction_angle, double sinkage);
/* (19) M_d = F_p L^2 / 4, N*m per track */
double tt_bulldoze_moment(double force_per_length, double track_length);

#endif
