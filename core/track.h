/* track.h — one track's share of the vehicle, as every part of the model
 * uses it: the normal loads with their transfer (docs/model.md §12: the
 * centrifugal force at the CG height over the tread, the CG offset and the
 * fore-aft d'Alembert force), each track's pressure profile along it, its
 * sinkage Z_0 (given, or Bekker E2/E3 at its own load) and the patch
 * integrator's input. Below model.c and equilibrium.c (E4), so the paper's
 * model, the equilibrium and the shear-field plot integrate the same thing.
 * With the paper's inputs (vehicle.cg_height = 0, vehicle.cg_offset = 0,
 * model.pressure = uniform) each track carries W/2 uniformly, bit for bit
 * as in the paper's model. */
#ifndef TT_TRACK_H
#define TT_TRACK_H

#include <stdbool.h>
#include <stddef.h>
#include "patch.h"
#include "pressure.h"
#include "scenario.h"
#include "status.h"

typedef enum {
    TT_TIP_NONE,     /* both tracks carry load, each resultant on its track */
    TT_TIP_ROLL,     /* the inner track would lift off: W_i <= 0 */
    TT_TIP_PITCH     /* a load resultant beyond a track end: |e| >= L/2 */
} tt_tip;

/* The normal loads of both tracks at one operating point. */
typedef struct {
    double outer, inner;       /* W_o, W_i, N: W_o + W_i = m g exactly */
    double centre;             /* e, m: fore-aft position of each track's load resultant (+ forward);
                                  0 with the uniform pressure, which puts it at the track centre */
    double lateral_accel;      /* centrifugal acceleration of the CG towards the outer track, m/s^2 */
    double longitudinal_accel; /* its fore-aft part, m/s^2 (+ forward) */
    tt_tip tip;                /* why the loads are impossible (TT_ERR_RANGE), else TT_TIP_NONE */
} tt_loads;

/* Whether the scenario asks for anything beyond the paper's W/2 uniform
 * per track: a CG height or offset, or a pressure model other than
 * uniform (front ends then show the loads and the pressure). */
bool tt_track_loads_in_play(const tt_scenario *s);

/* Whether the centrifugal force transfers load: always with imposed
 * kinematics (the turn is given, and so is its centrifugal force), with
 * predicted kinematics (E4) only when model.centrifugal puts the force in
 * the equilibrium. */
bool tt_track_centrifugal(const tt_scenario *s);

/* The loads with the hull turning at `yaw_rate` (rad/s, either sign) with
 * its centre moving at `centre_speed` (m/s) about a turning centre
 * `offset` (s_0, m) ahead of the track centres. The CG, at height h and
 * offset d, feels the d'Alembert force m w^2 (R_s, d - s_0); about the
 * contact plane (where the shear acts) the lateral part moves
 *     W_o - W/2 = m w^2 R_s h / B
 * to the outer track and the fore-aft part puts each track's resultant at
 *     e = d + h w^2 (d - s_0)/g.
 * (With model.pressure = uniform, the paper's, e = 0 whatever the CG.)
 * TT_ERR_RANGE (with out->tip saying why, the loads still filled) when a
 * track would lift off or a resultant leaves its track. */
tt_status tt_track_loads(const tt_scenario *s, double yaw_rate, double centre_speed, double offset,
                         tt_loads *out);

/* One track as the model uses it. */
typedef struct {
    double load;            /* W_j, N */
    double pressure;        /* mean p_m = W_j/(b L), Pa (the paper's p) */
    double contact_pressure;/* W_j over the contact actually touching, Pa (= p_m in full contact) */
    tt_pressure profile;    /* p(y) = p_m shape(y) */
} tt_track_state;

/* The state of the outer (inner = false) or inner track under `loads`
 * (model.pressure, vehicle.road_wheels). TT_ERR_RANGE if the profile has
 * no solution (the resultant beyond the track end). */
tt_status tt_track_state_of(const tt_scenario *s, const tt_loads *loads, bool inner, tt_track_state *out);

/* The paper's track: W/2, uniform (what the loads are without any
 * transfer); for scales and callers that need no operating point. */
void tt_track_state_paper(const tt_scenario *s, tt_track_state *out);

/* Sinkage Z_0 of one track as the model uses it: the given turn.sinkage
 * (turn.sinkage_inner for the inner track when given) in the paper's mode,
 * or E2/E3 from n, k_c, k_phi at the track's contact pressure when
 * model.sinkage_source is bekker (so a loaded track sinks deeper). `slip`
 * is that track's slip/skid (E3). */
tt_status tt_track_sinkage(const tt_scenario *s, const tt_track_state *t, bool inner, double slip,
                           double *sinkage);

/* Why tt_track_sinkage failed for scenario s (E2 with an exponent n so
 * small that z0 = (p/(k_c/b + k_phi))^(1/n) overflows), in plain words. */
void tt_track_sinkage_message(const tt_scenario *s, char *buf, size_t len);

/* The patch integrator's input for one track of scenario s: geometry,
 * shear law and its strength ((1), (5), (11)) at the track's mean
 * pressure with its pressure profile, for the given belt speed, ground
 * speed, slip (used by the Kitano-Jyozaki law), yaw rate and fore-aft
 * offset of the centre. */
void tt_track_patch_input(const tt_scenario *s, const tt_track_state *t, double belt_speed,
                          double ground_speed, double slip, double yaw_rate, double offset,
                          tt_patch_input *in);

#endif
