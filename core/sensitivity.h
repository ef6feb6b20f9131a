/* sensitivity.h — how much each input moves each result (outputs.h): the
 * derivative dy/dx and the elasticity (dy/y)/(dx/x) at one operating point.
 *
 * Method (measured in docs/model.md §11): Richardson-extrapolated central
 * differences, the 5-point rule (8(y(x+h) - y(x-h)) - (y(x+2h) - y(x-2h)))/(12h),
 * from evaluations whose integrals are tightened to TT_SENS_TOLERANCE. The
 * step balances truncation against the integrals' noise: h = x_s (3 eps)^(1/3)
 * with eps the largest relative error bound of the results (tt_output_noise)
 * and x_s = max(|x|, the input's coarse UI step), or the distance to an open bound. Next to a bound of the input's
 * range (or where a perturbed point is not valid) the rule is one-sided on
 * x, x+h, x+2h, x+4h. The stated error of each derivative is the truncation
 * error of the 3-point rule |D(h) - D(2h)|/3 plus the integrals' error bounds
 * propagated through the rule — an upper estimate for the 5-point value
 * returned (the same choice as GSL's gsl_deriv_central).
 *
 * Inputs that do not act in the scenario (tt_param_is_active) get no
 * derivative and are marked TT_SENS_INACTIVE; choices and on/off switches
 * TT_SENS_CHOICE; model.tolerance TT_SENS_NUMERICAL.
 *
 * Pure and thread-safe: everything lives in the caller's tt_sens. */
#ifndef TT_SENSITIVITY_H
#define TT_SENSITIVITY_H

#include <stdbool.h>
#include <stddef.h>
#include "model.h"
#include "outputs.h"

#define TT_SENS_MAX_INPUTS 64
#define TT_SENS_TOLERANCE 1e-7   /* integrals of the evaluations (or the scenario's, if tighter) */

typedef enum {
    TT_SENS_PENDING,    /* acts, not computed yet (tt_sens_prepare without tt_sens_row_compute) */
    TT_SENS_OK,
    TT_SENS_INACTIVE,   /* does not act in this scenario */
    TT_SENS_CHOICE,     /* a choice or on/off switch: no derivative */
    TT_SENS_NUMERICAL,  /* model.tolerance: a numerical setting */
    TT_SENS_FAILED      /* no valid point near x on either side (status says why) */
} tt_sens_state;

typedef enum { TT_SENS_CENTRAL, TT_SENS_FORWARD, TT_SENS_BACKWARD } tt_sens_scheme;

typedef struct {
    double derivative;        /* dy/dx: SI unit of y per SI unit of x */
    double derivative_error;  /* estimated absolute error of the derivative */
    double elasticity;        /* (x/y) dy/dx; 0 when x = 0; NaN when y = 0 within its error */
    double elasticity_error;  /* |x/y| derivative_error (0 when x = 0, NaN with the elasticity) */
} tt_sens_value;

typedef struct {
    const tt_param *param;
    tt_sens_state state;
    tt_status status;         /* TT_SENS_FAILED: status of the evaluation that failed */
    double value;             /* x, SI */
    double step;              /* h, SI */
    tt_sens_scheme scheme;
    size_t evaluations;
    tt_sens_value out[TT_OUT_COUNT];   /* valid where the tt_sens says defined */
} tt_sens_row;

typedef struct {
    tt_status status;                  /* the point itself: TT_OK or TT_ERR_ACCURACY, else no rows */
    tt_scenario scenario;              /* the point, with model.tolerance = tolerance */
    double tolerance;
    tt_result base;                    /* the point at that tolerance */
    bool defined[TT_OUT_COUNT];        /* tt_output_defined */
    double value[TT_OUT_COUNT];        /* y at the point */
    double noise[TT_OUT_COUNT];        /* its error bound (tt_output_noise) */
    size_t count;                      /* rows: one per key-table row */
    tt_sens_row row[TT_SENS_MAX_INPUTS];
    size_t evaluations;                /* model evaluations so far */
} tt_sens;

/* Evaluate the point and classify every input; rows that act are left
 * TT_SENS_PENDING. near (may be NULL) starts the equilibrium (E4). Returns
 * the point's status (TT_ERR_INVALID, TT_ERR_NO_SOLUTION, ...: no rows). */
tt_status tt_sens_prepare(const tt_scenario *s, const tt_result *near, tt_sens *sens);
/* Compute one pending row (an index into the key table): 4 evaluations,
 * more if a side is not valid. Returns TT_OK, or the failing status (the
 * row is then TT_SENS_FAILED). Rows that are not pending are left alone. */
tt_status tt_sens_row_compute(tt_sens *sens, size_t row);
/* Prepare and compute every row. */
tt_status tt_sens_compute(const tt_scenario *s, const tt_result *near, tt_sens *sens);
/* The row of a parameter (NULL if p is not in the key table). */
tt_sens_row *tt_sens_row_of(tt_sens *sens, const tt_param *p);

/* What a change of the input by -fraction and +fraction of its value
 * (0.1 = ±10 %) does to every result, evaluated (not linearised), at the
 * tt_sens tolerance: y(x(1 -/+ fraction)) - y(x). NaN where the changed
 * value is outside the input's range or its point fails; 0 when x = 0. */
tt_status tt_sens_effects(const tt_sens *sens, size_t row, double fraction, double minus[TT_OUT_COUNT],
                          double plus[TT_OUT_COUNT]);

#endif
