/* uncertainty.h — Monte Carlo propagation of the inputs' spreads
 * (spread.h) to every result (output.h), with the linearised estimate
 * from the sensitivities (sensitivity.h) beside it.
 *
 * Sampling. Sample i of an input with key KEY is drawn from its own
 * xoshiro256** stream, tt_rng_seed_stream(seed XOR FNV-1a(KEY), i) (rng.h):
 * a normal spread as x + sd z with z = Phi^-1(u) (AS 241), redrawn until
 * the value is inside the input's range (truncation); a uniform spread as
 * x + sd sqrt(3) (2u - 1), intersected with the range the same way. So
 * sample i does not depend on the order of the inputs, on other inputs
 * carrying spreads, on how many samples are drawn or in which order they
 * are evaluated, and the drawn values are bit-identical on every machine
 * (rng.h says why). An input that does not act is not sampled.
 *
 * Evaluation. Each sample is one tt_evaluate_near from the point's own
 * result (E4 starts from the point's equilibrium), with its own budget; a
 * sample whose inputs equal the point's reuses the point's result. Samples
 * that fail are counted by reason (invalid scenario, no steady turn under
 * E4, other) and left out of the statistics, never dropped silently;
 * samples whose integrals missed the tolerance are kept and counted.
 *
 * Statistics. Mean, sample standard deviation (n - 1), the 5 % and 95 %
 * quantiles (linear interpolation between order statistics: Hyndman and
 * Fan's type 7, the default of R and NumPy), the sampling error of the
 * mean; linearised: mean_lin = y0 + sum d_k (E[x_k] - x_k) and
 * sd_lin = sqrt(sum (d_k sd_k)^2), with E[x_k] and sd_k the mean and
 * standard deviation of input k's truncated distribution, and each input's
 * share of the linearised variance. */
#ifndef TT_UNCERTAINTY_H
#define TT_UNCERTAINTY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "model.h"
#include "output.h"
#include "sensitivity.h"
#include "spread.h"

#define TT_UNCERTAINTY_DEFAULT_SAMPLES 1000
#define TT_UNCERTAINTY_MAX_SAMPLES 100000
#define TT_UNCERTAINTY_DEFAULT_SEED 1
#define TT_UNCERTAINTY_DRAW_BUDGET 1000   /* redraws of one truncated value before giving up */

typedef enum {
    TT_UNCERTAINTY_SAMPLE_PENDING,
    TT_UNCERTAINTY_SAMPLE_OK,
    TT_UNCERTAINTY_SAMPLE_ACCURACY,
    TT_UNCERTAINTY_SAMPLE_INVALID,
    TT_UNCERTAINTY_SAMPLE_NO_TURN,
    TT_UNCERTAINTY_SAMPLE_FAILED
} tt_uncertainty_outcome;

typedef struct {
    const tt_param *param;
    size_t row;              /* key-table row */
    double value;            /* x at the point, SI */
    double sd;               /* the given spread, SI */
    tt_spread_kind kind;
    bool active;             /* acts in the scenario; inputs that do not are listed, not sampled */
    double lo, hi;           /* interval sampled: the range (normal), x -/+ sd sqrt(3) within it (uniform) */
    double mean, sd_eff;     /* mean and sd of the truncated distribution */
} tt_uncertainty_input;

typedef struct {
    /* the plan */
    tt_scenario scenario;
    tt_status nominal_status;
    tt_result nominal;
    uint64_t seed;
    size_t samples;
    size_t inputs;                          /* inputs with sd > 0 */
    tt_uncertainty_input input[TT_SPREAD_MAX_KEYS];
    /* progress */
    size_t done;                            /* samples 0 .. done-1 are evaluated */
    size_t count[TT_UNCERTAINTY_SAMPLE_FAILED + 1]; /* per outcome, over the done samples */
    size_t draw_limited;                    /* draws that hit TT_UNCERTAINTY_DRAW_BUDGET (value left at x) */
    double *values;                         /* samples x TT_OUT_COUNT, NaN where a sample failed */
    unsigned char *outcome;                 /* per sample, tt_uncertainty_outcome */
} tt_uncertainty_run;

typedef struct {
    bool defined;            /* the result exists in this scenario */
    size_t n;                /* samples with a value */
    double nominal;          /* y at the point */
    double mean, sd, q05, q95;
    double se_mean;          /* sd / sqrt(n) */
    bool linearised;         /* the derivatives of every active uncertain input were available */
    double mean_lin, sd_lin;
    double share[TT_SPREAD_MAX_KEYS];   /* per key-table row: (d_k sd_k)^2 / sd_lin^2 */
} tt_uncertainty_stat;

typedef struct {
    size_t samples, done;
    size_t count[TT_UNCERTAINTY_SAMPLE_FAILED + 1];
    size_t draw_limited;
    tt_uncertainty_stat stat[TT_OUT_COUNT];
} tt_uncertainty_summary;

/* Plan a run: checks the spreads (tt_spread_check) and the sample count
 * (1 .. TT_UNCERTAINTY_MAX_SAMPLES), evaluates the point, allocates the sample
 * table. On error (err says what) nothing is allocated; the point's own
 * failure is TT_ERR_INVALID / TT_ERR_NO_SOLUTION like tt_evaluate. */
tt_status tt_uncertainty_begin(tt_uncertainty_run *run, const tt_scenario *s, const tt_spread_set *spreads,
                               size_t samples, uint64_t seed, char *err, size_t errlen);
/* Evaluate the next `count` samples (fewer at the end); returns TT_OK. */
tt_status tt_uncertainty_step(tt_uncertainty_run *run, size_t count);
/* All remaining samples. */
tt_status tt_uncertainty_finish(tt_uncertainty_run *run);
/* The scenario of sample i (any i, evaluated or not). */
void tt_uncertainty_draw(const tt_uncertainty_run *run, size_t i, tt_scenario *out);
/* The sensitivities the linearised estimate needs: the point's, with only
 * the rows of the active uncertain inputs computed. */
tt_status tt_uncertainty_sensitivities(const tt_uncertainty_run *run, tt_sensitivity *sens);
/* Statistics of the samples done so far; sens (may be NULL: no linearised
 * estimate) is the point's sensitivities. TT_ERR_NO_MEMORY possible. */
tt_status tt_uncertainty_summarise(const tt_uncertainty_run *run, const tt_sensitivity *sens,
                                   tt_uncertainty_summary *out);
/* Free the sample table (the run can be begun again). */
void tt_uncertainty_end(tt_uncertainty_run *run);

/* Quantile of sorted values (type 7). Public for the tests and the UI's bands. */
double tt_uncertainty_quantile(const double *sorted, size_t n, double p);

#endif
