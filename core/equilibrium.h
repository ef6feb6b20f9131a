/* equilibrium.h — extension E4: Wong's full steady-state equilibrium
 * ("predicted" kinematics). Given the sprocket speeds, find V_o, V_i and
 * the fore-aft offset s0 of the turning centre from the lateral-force,
 * longitudinal-force and yaw-moment balance. */
#ifndef TT_EQUILIBRIUM_H
#define TT_EQUILIBRIUM_H

#include <stddef.h>
#include "budget.h"
#include "kinematics.h"
#include "patch.h"
#include "scenario.h"

typedef struct {
    tt_kinematics_state kin;  /* predicted speeds, slip, skid, R_s, omega_s */
    double offset_s0;         /* m */
    double residual;          /* max relative residual of the three balances */
    unsigned iterations;
    size_t evaluations;       /* integrand evaluations spent on this solve */
    /* the patch integrals at the root and their inputs (patches = true when
     * kept; the inner input is zeroed when the inner patch is the point
     * reflection of the outer one) */
    bool patches;
    tt_patch_input outer_input, inner_input;
    tt_patch_result outer_patch, inner_patch;
} tt_equilibrium;

/* TT_ERR_NO_SOLUTION when no steady turn exists: err (may be NULL) says
 * why in plain words ("the inner sprocket turns faster than the outer
 * one", "... the soil cannot give the thrust this turn needs"), for a
 * front end to put after its own "the vehicle cannot turn here: ";
 * TT_ERR_BUDGET ("no steady turn found within the work budget ...") or
 * TT_ERR_CANCELLED when the budget stopped the search first;
 * TT_ERR_RANGE when a Bekker sinkage (E2) is not finite. Uses a default
 * budget of TT_BUDGET_POINT evaluations. */
tt_status tt_equilibrium_solve(const tt_scenario *s, tt_equilibrium *eq, char *err, size_t errlen);

/* The same, trying first from a nearby solution (the previous point of a
 * sweep, or the previous keystroke's scenario): a few Newton steps instead
 * of a search, and it keeps a sweep on one branch. guess may be NULL. */
tt_status tt_equilibrium_solve_near(const tt_scenario *s, const tt_equilibrium *guess,
                                    tt_equilibrium *eq, char *err, size_t errlen);

/* Both of the above with the caller's budget (NULL: a default one of
 * TT_BUDGET_POINT evaluations): the solve spends from it, never beyond it,
 * and polls its cancel callback. */
tt_status tt_equilibrium_solve_with(const tt_scenario *s, const tt_equilibrium *guess,
                                    tt_budget *budget, tt_equilibrium *eq, char *err,
                                    size_t errlen);

/* What a solve leaves for the next one nearby (the next point of a
 * sweep): per track (0 outer, 1 inner) the final boxes of its tight patch
 * integrals and of its cheap ones (the 1e-5 integrals whose derivatives give
 * a Newton step's Jacobian; a Jacobian by differences never starts from
 * kept boxes), from which the next solve's integrals at those tolerances
 * start (tt_patch_boxes, patch.h). With imposed kinematics (tt_evaluate_reusing) tight holds the
 * point's own integrals, at the model's tolerance. Any entry may be NULL. */
typedef struct {
    tt_patch_boxes *tight[2], *cheap[2];
} tt_equilibrium_memory;

/* All four boxes, empty (false: no memory; the entries that could not be
 * had are NULL, and the memory still works without them). */
bool tt_equilibrium_memory_init(tt_equilibrium_memory *m);
void tt_equilibrium_memory_free(tt_equilibrium_memory *m);

/* tt_equilibrium_solve_with, the patch integrals starting from the boxes
 * in memory (may be NULL) where they fit, and leaving theirs there. The
 * answer is the same to within the integrals' tolerance. */
tt_status tt_equilibrium_solve_reusing(const tt_scenario *s, const tt_equilibrium *guess,
                                       tt_budget *budget, tt_equilibrium_memory *memory,
                                       tt_equilibrium *eq, char *err, size_t errlen);

#endif
