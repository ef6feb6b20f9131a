/* fieldcheck.h — extension E6: measured runs against the model, and
 * calibration of the shear parameters to measured torques.
 *
 * CSV format (docs/extensions.md, example in docs/field-example.csv):
 * a header line naming the columns, then one run per line; '#' starts a
 * comment line; blank lines are skipped; CRLF and a UTF-8 BOM accepted;
 * fields may be double-quoted. Columns (any order, names case-insensitive):
 *   run                   optional label
 *   mode                  brake | pivot | general   (required)
 *   slip_outer            sigma_o                   (required)
 *   skid_inner            sigma_i                   (general mode)
 *   inner_ground_speed    V_i                       (brake mode; else the base value)
 *   sinkage               Z_0                       (required)
 *   T_outer, T_inner      measured sprocket torques, N*m (at least one per run;
 *                         an empty cell means "not measured")
 * and, optionally, any parameter key "section.name" (e.g. sinkage_inner,
 * sprocket_speed_outer, vehicle.mass, soil.cohesion) to set it for that run.
 * Values are "number [unit]" exactly as in presets ("8 cm", "1.2 kN*m");
 * without a unit they are SI. The comparison uses torque magnitudes. */
#ifndef TT_FIELDCHECK_H
#define TT_FIELDCHECK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "budget.h"
#include "status.h"
#include "scenario.h"
#include "model.h"
#include "spread.h"

#define TT_FIELDCHECK_MAX_COLUMNS 24
#define TT_FIELDCHECK_MAX_RUNS 10000
#define TT_FIELDCHECK_MAX_LINE 4096
#define TT_FIELDCHECK_MAX_FILE (4u << 20)   /* bytes */

/* A measured sprocket torque, N*m: its magnitude is used (the sign only
 * says drive or brake), and it must lie in this range — below it a
 * percentage error means nothing, above it no tracked vehicle turns. */
#define TT_FIELDCHECK_T_MIN 1e-3
#define TT_FIELDCHECK_T_MAX 1e9

/* The one check of a measured torque T named `name` (the CSV column, or
 * T_o/T_i as typed): TT_ERR_RANGE with "T_outer = 1e+308 N·m: out of
 * range; allowed 0.001 N·m ≤ |T| ≤ 1e+09 N·m" in err, else TT_OK. */
tt_status tt_fieldcheck_torque_check(const char *name, double T, char *err, size_t errlen);

typedef struct {
    char label[48];          /* the "run" column, or "line N" */
    int line;                /* line number in the file */
    double value[TT_FIELDCHECK_MAX_COLUMNS]; /* SI, per parameter column */
    bool given[TT_FIELDCHECK_MAX_COLUMNS];
    double T_outer, T_inner; /* measured, N*m (magnitudes used) */
    bool has_T_outer, has_T_inner;
} tt_fieldcheck_run;

/* How the file's values were read where that is not what they show:
 * numbers without a unit (SI) in a column shown in another unit, and
 * negative torques (their magnitude is used). The first of each column
 * is kept, with the count. */
typedef struct {
    size_t count;            /* values of the column read so */
    int line;                /* the first one's line */
    char text[64];           /* as written there */
} tt_fieldcheck_reading;

typedef struct {
    size_t ncolumns;                        /* parameter columns */
    const tt_param *param[TT_FIELDCHECK_MAX_COLUMNS];
    tt_fieldcheck_run *runs;
    size_t nruns, cap;
    tt_fieldcheck_reading bare[TT_FIELDCHECK_MAX_COLUMNS];   /* per parameter column */
    tt_fieldcheck_reading negative[2];                       /* T_outer, T_inner */
} tt_fieldcheck_data;

/* The i-th note on how the file was read (i = 0, 1, ... until false):
 * "turn.sinkage = 1.5 (line 2) is 1.5 m (no unit given: read as SI; type
 * 1.5cm for centimetre); so are 2 more values of the column", "T_outer =
 * -560 (line 4) is negative: its magnitude 560 N·m is used (the sign only
 * says drive or brake); so are ...". */
bool tt_fieldcheck_note(const tt_fieldcheck_data *d, size_t i, char *buf, size_t len);

/* Parse CSV text. On error: TT_ERR_FORMAT / TT_ERR_PARSE / TT_ERR_UNIT /
 * TT_ERR_RANGE / TT_ERR_UNKNOWN_KEY with "line N: message" in err, and
 * *d left empty. */
tt_status tt_fieldcheck_parse(const char *text, size_t len, tt_fieldcheck_data *d, char *err, size_t errlen);
/* Read and parse a file (TT_ERR_IO with the system's reason when it cannot be read). */
tt_status tt_fieldcheck_load(const char *path, tt_fieldcheck_data *d, char *err, size_t errlen);
void tt_fieldcheck_free(tt_fieldcheck_data *d);

/* The scenario of one run: base with the run's columns applied, the
 * paper's imposed kinematics (the run gives the measured slips). Validates:
 * TT_ERR_INVALID with the first problem in err. */
tt_status tt_fieldcheck_run_scenario(const tt_fieldcheck_data *d, size_t run, const tt_scenario *base,
                             tt_scenario *out, char *err, size_t errlen);

typedef struct {
    tt_status status;        /* TT_OK (or TT_ERR_ACCURACY, values kept), else not computed */
    char message[256];       /* why it was not computed */
    double T_outer, T_inner; /* predicted |T|, N*m */
    double rel_outer, rel_inner; /* (pred - meas)/meas, when measured */
    double M_outer, M_inner; /* resultant moments (20), N*m */
    double turning_radius;   /* R_s (16), m */
} tt_fieldcheck_prediction;

typedef struct {
    double mape_outer, mape_inner;   /* mean |pred - meas|/meas * 100, %; NaN for no run */
    size_t n_outer, n_inner;         /* runs that entered each mean */
    double rms;                      /* root mean square of pred - meas over all torques, N*m; NaN for none */
    size_t failed;                   /* runs that could not be computed */
} tt_fieldcheck_summary;

/* Predict every run (pred has d->nruns entries) and summarise. */
void tt_fieldcheck_predict(const tt_fieldcheck_data *d, const tt_scenario *base,
                           tt_fieldcheck_prediction *pred, tt_fieldcheck_summary *sum);
/* The same, spending from the caller's budget (NULL: no limit beyond
 * TT_BUDGET_POINT per run, no cancel callback): each run at most
 * TT_BUDGET_POINT evaluations; once the budget has stopped, the remaining
 * runs say TT_ERR_BUDGET or TT_ERR_CANCELLED. */
void tt_fieldcheck_predict_with(const tt_fieldcheck_data *d, const tt_scenario *base, tt_budget *budget,
                        tt_fieldcheck_prediction *pred, tt_fieldcheck_summary *sum);

/* ---- the predicted 90 % band ---------------------------------------------- */

typedef struct {
    tt_status status;          /* TT_OK, else the run itself could not be computed (message in the prediction) */
    size_t n;                  /* samples with a result */
    size_t failed;             /* samples without (invalid, no steady turn): counted, not used */
    double q05_outer, q95_outer, q05_inner, q95_inner;   /* |T|, N*m */
    bool inside_outer, inside_inner;   /* the measured |T| within [q05, q95] (when measured) */
} tt_fieldcheck_band;

typedef struct {
    size_t n_outer, n_inner;           /* runs with a measured torque and a band */
    size_t inside_outer, inside_inner;
} tt_fieldcheck_band_summary;

/* For every run, the 5 % and 95 % quantiles of the predicted torques
 * when the inputs vary by their spreads (Monte Carlo as uncertainty.h,
 * `samples` per run, the same seed for every run), and whether the
 * measured torque is inside. band has d->nruns entries. TT_ERR_RANGE /
 * TT_ERR_INVALID with err when a spread or the sample count does not fit;
 * a run that fails only marks its band. */
/* (budget may be NULL; its cancel callback, polled between samples, stops
 * the work with TT_ERR_CANCELLED.) */
tt_status tt_fieldcheck_bands(const tt_fieldcheck_data *d, const tt_scenario *base, const tt_spread_set *spreads,
                              size_t samples, uint64_t seed, tt_budget *budget, tt_fieldcheck_band *band,
                              tt_fieldcheck_band_summary *sum, char *err, size_t errlen);

/* ---- calibration -------------------------------------------------------- */

enum { TT_FIELDCHECK_FIT_K = 1u << 0, TT_FIELDCHECK_FIT_C = 1u << 1, TT_FIELDCHECK_FIT_PHI = 1u << 2 };

typedef struct {
    unsigned params;          /* TT_FIELDCHECK_FIT_* that were fitted */
    size_t nparams, nresiduals;
    /* index 0 = K (m), 1 = c (Pa), 2 = phi (rad); only fitted ones meaningful */
    double initial[3], value[3], std_error[3]; /* std_error NaN: not determined (at a bound) */
    bool at_bound[3];         /* the fit ran to the edge of the allowed range */
    double rms_before, rms_after;    /* N*m */
    double rcond;             /* reciprocal condition number of the Jacobian at the fit */
    double correlation_c_phi; /* when both fitted */
    size_t iterations;
    bool determined;          /* false: see warning */
    char warning[1024];       /* why the data cannot determine the parameters, or (determined)
                                 what limits the fit's stated errors */
} tt_fieldcheck_calibration;

/* Least-squares fit (gsl_multifit_nlinear, trust region) of the chosen
 * parameters to the measured torques: residuals (T_pred - T_meas)/T_scale
 * with T_scale the mean measured |T|. `fitted` (may be NULL) receives base
 * with the fitted values. TT_ERR_INVALID when there are fewer torques than
 * parameters or a run is invalid; TT_ERR_NO_SOLUTION if the fit fails. */
tt_status tt_fieldcheck_calibrate(const tt_fieldcheck_data *d, const tt_scenario *base, unsigned params,
                          tt_fieldcheck_calibration *cal, tt_scenario *fitted, char *err, size_t errlen);

/* The whole fit's default allowance: 1e8 evaluations, a few seconds here;
 * the 10-run example needs 1e6-3e6 per fit. */
#define TT_BUDGET_FIT 100000000u

/* The same with the caller's budget for the whole fit (NULL: TT_BUDGET_FIT,
 * no callback): TT_ERR_BUDGET or TT_ERR_CANCELLED, with err saying so, when
 * it stops the fit. */
tt_status tt_fieldcheck_calibrate_with(const tt_fieldcheck_data *d, const tt_scenario *base, unsigned params,
                               tt_budget *budget, tt_fieldcheck_calibration *cal, tt_scenario *fitted,
                               char *err, size_t errlen);

#endif
