/* model.h — one operating point -> everything a user reads: resultants
 * (20), sprocket torques (21)-(22), the consistency gap (E5) and the
 * numerical error of the integrals. */
#ifndef TT_MODEL_H
#define TT_MODEL_H

#include <stdbool.h>
#include <stddef.h>
#include "budget.h"
#include "status.h"
#include "scenario.h"
#include "kinematics.h"
#include "equilibrium.h"
#include "patch.h"
#include "track.h"

typedef struct {
    /* kinematics */
    double belt_speed;      /* U, m/s */
    double ground_speed;    /* V, m/s */
    double slip;            /* slip (outer) / skid (inner) ratio used */
    double normal_load;     /* W_j, N (W/2 in the paper; load transfer, docs/model.md §12) */
    double pressure;        /* mean p = W_j/(b L), Pa */
    tt_track_state state;   /* the load, pressure profile and contact the patch integrals used */
    double sinkage;         /* Z_0 used, m (given, or Bekker E2) */
    /* paper's model */
    double MT;              /* moment of lateral shear resistance (9), N*m, >= 0 */
    double Fp;              /* bulldozing force per length (18), N/m */
    double Md;              /* bulldozing moment (19), N*m */
    double M;               /* resultant (20) M_T + M_d, N*m */
    double T;               /* sprocket torque (21)/(22), N*m (magnitude) */
    double Fx;              /* lateral shear force (9), N */
    double Fy;              /* longitudinal shear force, N (+ thrust, - braking) */
    /* extension E5: the shear thrust against the torque-implied force */
    double force_from_torque; /* T/r, N */
    double gap;             /* |Fy| - T/r, N */
    double gap_relative;    /* gap / (T/r) (0 when T = 0) */
    double torque_from_shear; /* r |F_y|, N*m: the torque the shear force itself gives; with
                                 predicted kinematics (E4) this is the equilibrium torque */
    /* extension E1/E2 */
    double motion_resistance; /* R_j, N (0 unless model.motion_resistance) */
    /* numerics */
    double err_MT, err_Fx, err_Fy; /* absolute error estimates, same units */
    size_t evaluations;
    tt_patch_result patch;  /* raw patch integrals */
} tt_track_result;

typedef struct {
    tt_status status;        /* TT_OK, or TT_ERR_ACCURACY (values kept); TT_ERR_NO_SOLUTION,
                                TT_ERR_BUDGET, TT_ERR_CANCELLED with the message below */
    bool straight;           /* no turning centre: turning_radius is 0 then */
    double turning_radius;   /* R_s, m (16) */
    double yaw_rate;         /* omega_s, rad/s (17), signed (+ left) */
    double centre_speed;     /* V_c, m/s */
    tt_track_result outer, inner;
    double steering_power;   /* P = T_o*omega_o + T_i*omega_i (E1), W, signed */
    double max_relative_error; /* worst estimated relative error of M_T, F_x, F_y */
    /* load transfer and pressure distribution (docs/model.md §12) */
    tt_loads loads;          /* W_o, W_i (= outer/inner.normal_load), the resultants' fore-aft
                                position e and the accelerations that moved them */
    /* extension E4 (model.kinematics = predicted) */
    bool predicted;          /* slip/skid/offset below come from the equilibrium */
    double offset_s0;        /* fore-aft offset of the turning centre, m */
    double residual;         /* relative residual of the equilibrium */
    /* the work */
    size_t evaluations;      /* integrand evaluations spent on this point (all solves) */
    char message[240];       /* why there is no result, in plain words: no steady turn
                                (TT_ERR_NO_SOLUTION, E4: for a front end to put after its
                                own "the vehicle cannot turn here: "), the budget spent
                                (TT_ERR_BUDGET), TT_ERR_CANCELLED, a Bekker sinkage that is
                                not finite (TT_ERR_RANGE); or why a predicted result is only
                                TT_ERR_ACCURACY; "" otherwise */
} tt_result;

/* Evaluate one operating point. Validates first: an invalid scenario gives
 * TT_ERR_INVALID and never reaches the integrals (use tt_scenario_validate
 * for the list of problems). */
tt_status tt_evaluate(const tt_scenario *s, tt_result *r);

/* Same, with a nearby result to start from: with predicted kinematics
 * (E4) the equilibrium is solved from previous's speeds and offset (much
 * faster, and a sweep stays on one branch). previous may be NULL or any
 * earlier result; the answer does not depend on it beyond the solver's
 * tolerance. */
tt_status tt_evaluate_near(const tt_scenario *s, const tt_result *previous, tt_result *r);

/* Same, with the caller's budget (NULL: a default one of TT_BUDGET_POINT
 * evaluations, at most about a quarter of a second here), which every integral
 * and the equilibrium spend from and whose cancel callback they poll.
 * Imposed kinematics: the outer patch may take half of the budget, the
 * inner one the rest; a patch that runs out keeps its value and gives
 * TT_ERR_ACCURACY, as any unreached tolerance does. Predicted (E4):
 * TT_ERR_BUDGET or TT_ERR_CANCELLED, and r->message says so, when the
 * equilibrium could not be found within the budget. */
tt_status tt_evaluate_with(const tt_scenario *s, const tt_result *previous, tt_budget *budget,
                           tt_result *r);

/* Same; the patch integrals start from the final boxes that the last point
 * nearby left in memory (may be NULL) and leave theirs there: with
 * predicted kinematics (E4) the equilibrium's (tt_equilibrium_solve_reusing),
 * with imposed ones the point's own (memory->tight). The answer is the same
 * to within the integrals' tolerance (docs/model.md §8). */
tt_status tt_evaluate_reusing(const tt_scenario *s, const tt_result *previous, tt_budget *budget,
                              tt_equilibrium_memory *memory, tt_result *r);

/* The larger of the two tracks' numbers of revolutions of a belt element's
 * ground path over its patch (tt_patch_result.turns; *inner, may be NULL:
 * it is the inner track's). From TT_PATCH_TURNS_WEAK on, the error
 * estimate may be too small: front ends say so (docs/model.md §9). */
double tt_result_path_turns(const tt_result *r, bool *inner);

/* Same, reusing the patch integrals of `previous` (same scenario except the
 * sinkage): M_T, F_x, F_y do not depend on Z_0 (docs/model.md §4). */
tt_status tt_evaluate_sinkage_only(const tt_scenario *s, const tt_result *previous, tt_result *r);

#endif
