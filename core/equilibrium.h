/* equilibrium.h — extension E4: Wong's full steady-state equilibrium
 * ("predicted" kinematics). Given the sprocket speeds, find V_o, V_i and
 * the fore-aft offset s0 of the turning centre from the lateral-force,
 * longitudinal-force and yaw-moment balance. */
#ifndef TT_EQUILIBRIUM_H
#define TT_EQUILIBRIUM_H

#include <stddef.h>
#include "kinematics.h"
#include "scenario.h"

typedef struct {
    tt_kinematics_state kin;  /* predicted speeds, slip, skid, R_s, omega_s */
    double offset_s0;         /* m */
    double residual;          /* max relative residual of the three balances */
    unsigned iterations;
} tt_equilibrium;

/* TT_ERR_NO_SOLUTION when no steady turn exists: err (may be NULL) says
 * why in plain words ("the inner sprocket turns faster than the outer
 * one", "... the soil cannot give the thrust this turn needs"), for a
 * front end to put after its own "the vehicle cannot turn here: ". */
tt_status tt_equilibrium_solve(const tt_scenario *s, tt_equilibrium *eq, char *err, size_t errlen);

/* The same, trying first from a nearby solution (the previous point of a
 * sweep, or the previous keystroke's scenario): a few Newton steps instead
 * of a search, and it keeps a sweep on one branch. guess may be NULL. */
tt_status tt_equilibrium_solve_near(const tt_scenario *s, const tt_equilibrium *guess,
                                    tt_equilibrium *eq, char *err, size_t errlen);

#endif
