/* analysis.h — what the calculator computes while the keyboard is idle
 * for the scenario on screen: the sensitivity of every result to every
 * input that acts (the tornado view, with the ±10 % effects), the Monte
 * Carlo of the results panel when inputs have spreads (1000 samples), and
 * the 90 % band of the slip plot (100 samples, each a whole slip figure).
 *
 * A keystroke only marks it stale (a new generation): the work is done in
 * slices of a few milliseconds between keys (analysis_step), so every
 * keystroke still redraws within a frame; the panels show the progress.
 * No curses. */
#ifndef TT_ANALYSIS_H
#define TT_ANALYSIS_H

#include <stdbool.h>
#include <stddef.h>
#include "figure.h"
#include "sensitivity.h"
#include "spread.h"
#include "uncertainty.h"

#define ANALYSIS_SAMPLES TT_UNCERTAINTY_DEFAULT_SAMPLES   /* the results panel's Monte Carlo */
#define ANALYSIS_BAND_SAMPLES 100                        /* the slip plot's band: 100 whole figures */
#define ANALYSIS_SEED TT_UNCERTAINTY_DEFAULT_SEED

/* What the screen needs now. */
typedef struct {
    const tt_scenario *scenario;
    const tt_result *result;         /* its result (starts the equilibrium, E4) */
    unsigned generation;             /* bumped on every change of the scenario */
    const tt_spread_set *spreads;
    bool sensitivity;                /* the tornado is shown */
    size_t band_points;              /* the slip figure's points when its band is shown, else 0 */
} analysis_request;

typedef struct {
    unsigned generation;
    tt_spread_set spreads;           /* the spreads the Monte Carlo was planned with */
    bool valid;                      /* generation and spreads match the last request */
    /* sensitivity */
    bool sens_begun;
    size_t sens_next;                /* next key-table row */
    tt_sensitivity sens;
    double minus[TT_SENSITIVITY_MAX_INPUTS][TT_OUT_COUNT];
    double plus[TT_SENSITIVITY_MAX_INPUTS][TT_OUT_COUNT];
    /* Monte Carlo */
    bool mc_begun, mc_done;
    tt_status mc_status;             /* of tt_uncertainty_begin */
    char mc_error[300];
    tt_uncertainty_run run;
    tt_uncertainty_summary sum;      /* when mc_done */
    /* the slip plot's band */
    size_t band_points, band_done, band_failed;
    double band_y[ANALYSIS_BAND_SAMPLES][2][FIGURE_MAX_POINTS];   /* M_o, M_i per sample (NaN: none) */
    double band_lo[2][FIGURE_MAX_POINTS], band_hi[2][FIGURE_MAX_POINTS];
    figure scratch;
} analysis;

/* NULL when out of memory (the calculator then works without these). */
analysis *analysis_new(void);
void analysis_free(analysis *an);
/* Whether a request still needs work. */
bool analysis_pending(const analysis *an, const analysis_request *rq);
/* Work on the request for about budget_ms; true when something the screen
 * shows changed (a row, the finished Monte Carlo, a band sample). */
bool analysis_step(analysis *an, const analysis_request *rq, double budget_ms);
/* Whether the data belong to the request (else the panels say "computing"). */
bool analysis_current(const analysis *an, const analysis_request *rq);

#endif
