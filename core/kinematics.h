/* kinematics.h — slip/skid <-> speeds, turning radius and yaw rate,
 * equations (12)-(17), for every turning mode of docs/model.md §2.
 *
 * Each track is described by its belt speed U = r*omega (14)-(15) and the
 * ground speed V of its centre line; the hull by its yaw rate omega_s.
 * Nothing here divides by omega_s, so straight running (omega_s = 0) is an
 * ordinary case, not a singularity. */
#ifndef TT_KINEMATICS_H
#define TT_KINEMATICS_H

#include <stdbool.h>
#include "scenario.h"

typedef struct {
    double belt_speed;    /* U = r*omega, m/s, signed (+ drives forward) */
    double ground_speed;  /* V, m/s, signed, along the hull axis */
    double slip;          /* sigma as used: slip (12) outer, skid (13) inner (1 = locked) */
} tt_track_kinematics;

typedef struct {
    tt_track_kinematics outer, inner;
    double yaw_rate;       /* omega_s, rad/s, signed: + left turn (17) */
    double centre_speed;   /* V_c = (V_o + V_i)/2, ground speed of the vehicle centre */
    double turning_radius; /* R_s = B/2 (V_o+V_i)/(V_o-V_i) (16), m; 0 when straight */
    bool straight;         /* omega_s == 0: no turning centre */
} tt_kinematics_state;

/* Solve the kinematics of s->turn for its mode. TT_ERR_INVALID (with a
 * message in err) when the inputs cannot describe such a turn, e.g.
 * V_o <= V_i in a turn. Right turns get a negative yaw rate. */
tt_status tt_kinematics_solve(const tt_scenario *s, tt_kinematics_state *k,
                              char *err, size_t errlen);

#endif
