/* sensitivity.h — how much each input moves each result (output.h): the
 * derivative dy/dx and the elasticity (dy/y)/(dx/x) at one operating point.
 *
 * Method (measured in docs/model.md §11): Richardson-extrapolated central
 * differences, the 5-point rule (8(y(x+h) - y(x-h)) - (y(x+2h) - y(x-2h)))/(12h),
 * from evaluations whose integrals are tightened to TT_SENSITIVITY_TOLERANCE. The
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
 * derivative and are marked TT_SENSITIVITY_INACTIVE; choices and on/off switches
 * TT_SENSITIVITY_CHOICE; model.tolerance TT_SENSITIVITY_NUMERICAL.
 *
 * Pure and thread-safe: everything lives in the caller's tt_sensitivity. */
#ifndef TT_SENSITIVITY_H
#define TT_SENSITIVITY_H

#include <stdbool.h>
#include <stddef.h>
#include "model.h"
#include "output.h"

#define TT_SENSITIVITY_MAX_INPUTS 64
#define TT_SENSITIVITY_TOLERANCE 1e-7   /* integrals of the evaluations (or the scenario's, if tighter) */

typedef enum {
    TT_SENSITIVITY_PENDING,    /* acts, not computed yet (tt_sensitivity_prepare without tt_sensitivity_row_compute) */
    TT_SENSITIVITY_OK,
    TT_SENSITIVITY_INACTIVE,   /* does not act in this scenario */
    TT_SENSITIVITY_CHOICE,     /* a choice, an on/off switch or a count: no derivative */
    TT_SENSITIVITY_NUMERICAL,  /* model.tolerance: a numerical setting */
    TT_SENSITIVITY_FAILED      /* no valid point near x on either side (status says why) */
} tt_sensitivity_state;

typedef enum { TT_SENSITIVITY_CENTRAL, TT_SENSITIVITY_FORWARD, TT_SENSITIVITY_BACKWARD } tt_sensitivity_scheme;

typedef struct {
    double derivative;        /* dy/dx: SI unit of y per SI unit of x */
    double derivative_error;  /* estimated absolute error of the derivative */
    double elasticity;        /* (x/y) dy/dx; 0 when x = 0; NaN when y = 0 within its error */
    double elasticity_error;  /* |x/y| derivative_error (0 when x = 0, NaN with the elasticity) */
} tt_sensitivity_value;

typedef struct {
    const tt_param *param;
    tt_sensitivity_state state;
    tt_status status;         /* TT_SENSITIVITY_FAILED: status of the evaluation that failed */
    double value;             /* x, SI */
    double step;              /* h, SI */
    tt_sensitivity_scheme scheme;
    size_t evaluations;
    tt_sensitivity_value out[TT_OUT_COUNT];   /* valid where the tt_sensitivity says defined */
} tt_sensitivity_row;

typedef struct {
    tt_status status;                  /* the point itself: TT_OK or TT_ERR_ACCURACY, else no rows */
    tt_scenario scenario;              /* the point, with model.tolerance = tolerance */
    double tolerance;
    tt_result base;                    /* the point at that tolerance */
    bool defined[TT_OUT_COUNT];        /* tt_output_defined */
    double value[TT_OUT_COUNT];        /* y at the point */
    double noise[TT_OUT_COUNT];        /* its error bound (tt_output_noise) */
    size_t count;                      /* rows: one per key-table row */
    tt_sensitivity_row row[TT_SENSITIVITY_MAX_INPUTS];
    size_t evaluations;                /* model evaluations so far */
} tt_sensitivity;

/* Evaluate the point and classify every input; rows that act are left
 * TT_SENSITIVITY_PENDING. near (may be NULL) starts the equilibrium (E4). Returns
 * the point's status (TT_ERR_INVALID, TT_ERR_NO_SOLUTION, ...: no rows). */
tt_status tt_sensitivity_prepare(const tt_scenario *s, const tt_result *near, tt_sensitivity *sens);
/* Compute one pending row (an index into the key table): 4 evaluations,
 * more if a side is not valid. Returns TT_OK, or the failing status (the
 * row is then TT_SENSITIVITY_FAILED). Rows that are not pending are left alone. */
tt_status tt_sensitivity_row_compute(tt_sensitivity *sens, size_t row);
/* Prepare and compute every row. */
tt_status tt_sensitivity_compute(const tt_scenario *s, const tt_result *near, tt_sensitivity *sens);
/* The row of a parameter (NULL if p is not in the key table). */
tt_sensitivity_row *tt_sensitivity_row_of(tt_sensitivity *sens, const tt_param *p);

/* What a change of the input by -fraction and +fraction of its value
 * (0.1 = ±10 %) does to every result, evaluated (not linearised), at the
 * tt_sensitivity tolerance: y(x(1 -/+ fraction)) - y(x). NaN where the changed
 * value is outside the input's range or its point fails; 0 when x = 0. */
tt_status tt_sensitivity_effects(const tt_sensitivity *sens, size_t row, double fraction, double minus[TT_OUT_COUNT],
                          double plus[TT_OUT_COUNT]);

#endif
