/* track.h — one track's share of the vehicle, as every part of the model
 * uses it: the normal load W_j = W/2 (the paper has no load transfer), the
 * mean ground pressure p = W_j/(b L), the sinkage Z_0 (given, or Bekker
 * E2/E3) and the patch integrator's input. Below model.c and
 * equilibrium.c (E4), so the paper's model, the equilibrium and the
 * shear-field plot integrate the same thing. */
#ifndef TT_TRACK_H
#define TT_TRACK_H

#include <stdbool.h>
#include "patch.h"
#include "scenario.h"
#include "status.h"

/* Normal load on one track, N: W/2 = m g / 2 (no load transfer). */
double tt_track_load(const tt_scenario *s);

/* Mean ground pressure under one track, Pa: p = W_j/(b L) (11). */
double tt_track_pressure(const tt_scenario *s);

/* Sinkage Z_0 of one track as the model uses it: the given turn.sinkage
 * (turn.sinkage_inner for the inner track when given) in the paper's mode,
 * or E2/E3 from n, k_c, k_phi at p = W_j/(b L) when model.sinkage_source
 * is bekker. `slip` is that track's slip/skid (E3). */
tt_status tt_track_sinkage(const tt_scenario *s, bool inner, double slip, double *sinkage);

/* The patch integrator's input for one track of scenario s: geometry,
 * shear law and its strength ((1), (5), (11)) at the pressure p of the
 * track, for the given belt speed, ground speed, slip (used by the
 * Kitano-Jyozaki law), yaw rate and fore-aft offset of the centre. */
void tt_track_patch_input(const tt_scenario *s, double belt_speed, double ground_speed,
                          double slip, double yaw_rate, double offset, tt_patch_input *in);

#endif
