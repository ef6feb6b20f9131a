/* output.h — the results that sensitivities and uncertainties are given
 * for: one row per result with its name, unit and accessor, so the core,
 * the batch columns (e_T_outer, d_T_outer, ...) and the UI agree.
 *
 * The names are those of the batch CSV columns. The predicted slips and
 * the offset of the turning centre are results only with predicted
 * kinematics (E4); with imposed kinematics they are inputs. */
#ifndef TT_OUTPUT_H
#define TT_OUTPUT_H

#include <stdbool.h>
#include "model.h"
#include "units.h"

typedef enum {
    TT_OUT_TURNING_RADIUS,  /* R_s (16) */
    TT_OUT_YAW_RATE,        /* omega_s (17) */
    TT_OUT_MT_OUTER,        /* M_T (9) */
    TT_OUT_MT_INNER,
    TT_OUT_MD_OUTER,        /* M_d (19) */
    TT_OUT_MD_INNER,
    TT_OUT_M_OUTER,         /* M = M_T + M_d (20) */
    TT_OUT_M_INNER,
    TT_OUT_T_OUTER,         /* sprocket torques (21)-(22) */
    TT_OUT_T_INNER,
    TT_OUT_SLIP_OUTER,      /* E4: predicted sigma_o */
    TT_OUT_SKID_INNER,      /* E4: predicted sigma_i */
    TT_OUT_OFFSET_S0,       /* E4: fore-aft offset s_0 of the turning centre */
    TT_OUT_COUNT
} tt_output;

typedef struct {
    const char *name;       /* "T_outer" */
    const char *symbol;     /* "T_o" */
    const char *label;      /* "outer sprocket torque" */
    tt_quantity quantity;   /* its SI unit is tt_units_si_name(quantity) */
    const char *unit;       /* display unit of tables and the UI ("kN·m", "" for a ratio) */
    double per;             /* SI per display unit (1e3 for kN·m) */
} tt_output_info;

const tt_output_info *tt_output_get(tt_output k);
/* TT_OUT_COUNT when the name is unknown. */
tt_output tt_output_find(const char *name);
/* Whether the result exists in this scenario: R_s not in straight running,
 * the predicted slips and s_0 only with predicted kinematics (E4). */
bool tt_output_defined(const tt_scenario *s, tt_output k);
double tt_output_value(const tt_result *r, tt_output k);
/* A bound on the numerical error of one evaluation's value, in its SI unit:
 * the integrals' error estimates (which bound the true error, model.md §9)
 * for what depends on M_T, the equilibrium's residual (with a margin of 10)
 * under E4, and round-off for closed forms. Two evaluations of nearby
 * points differ by at most the sum of their bounds beyond the smooth change. */
double tt_output_noise(const tt_scenario *s, const tt_result *r, tt_output k);

#endif
