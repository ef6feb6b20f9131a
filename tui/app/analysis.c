/* analysis.c — sensitivity, Monte Carlo and the slip band between keys
 * (analysis.h). The numbers come from core/sensitivity.c and
 * core/uncertainty.c; the band's curves from tui/fig/figure.c. */
#include "analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

analysis *analysis_new(void)
{
    analysis *an = calloc(1, sizeof *an);
    return an;
}

void analysis_free(analysis *an)
{
    if (!an)
        return;
    tt_uncertainty_end(&an->run);
    free(an);
}

static bool same_request(const analysis *an, const analysis_request *rq)
{
    return an->valid && an->generation == rq->generation &&
           memcmp(&an->spreads, rq->spreads, sizeof an->spreads) == 0;
}

bool analysis_current(const analysis *an, const analysis_request *rq)
{
    return an && same_request(an, rq);
}

/* A new scenario or new spreads: everything starts again. */
static void reset(analysis *an, const analysis_request *rq)
{
    tt_uncertainty_end(&an->run);
    an->generation = rq->generation;
    an->spreads = *rq->spreads;
    an->valid = true;
    an->sens_begun = an->mc_begun = an->mc_done = false;
    an->sens_next = 0;
    an->band_points = an->band_done = an->band_failed = 0;
}

static bool mc_wanted(const analysis_request *rq)
{
    return tt_spread_count(rq->spreads) > 0;
}

static bool sens_pending(const analysis *an, const analysis_request *rq)
{
    if (!rq->sensitivity)
        return false;
    if (!an->sens_begun)
        return true;
    return (an->sens.status == TT_OK || an->sens.status == TT_ERR_ACCURACY) && an->sens_next < an->sens.count;
}

static bool band_pending(const analysis *an, const analysis_request *rq)
{
    if (rq->band_points == 0 || !mc_wanted(rq))
        return false;
    if (an->mc_begun && an->mc_status != TT_OK)
        return false;
    return an->band_points != rq->band_points || an->band_done < ANALYSIS_BAND_SAMPLES;
}

bool analysis_pending(const analysis *an, const analysis_request *rq)
{
    if (!an || !rq->result)
        return false;
    if (!same_request(an, rq))
        return true;
    return (mc_wanted(rq) && !an->mc_done && !(an->mc_begun && an->mc_status != TT_OK)) || sens_pending(an, rq) ||
           band_pending(an, rq);
}

static double since_ms(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) * 1e3 + (double)(t1.tv_nsec - t0->tv_nsec) / 1e6;
}

/* The next sensitivity row that acts, with its ±10 % effects. */
static void sens_one(analysis *an, const analysis_request *rq)
{
    if (!an->sens_begun) {
        tt_sensitivity_prepare(rq->scenario, rq->result, &an->sens);
        an->sens_begun = true;
        for (size_t i = 0; i < TT_SENSITIVITY_MAX_INPUTS; i++)
            for (int k = 0; k < TT_OUT_COUNT; k++)
                an->minus[i][k] = an->plus[i][k] = NAN;
        return;
    }
    while (an->sens_next < an->sens.count && an->sens.row[an->sens_next].state != TT_SENSITIVITY_PENDING &&
           an->sens.row[an->sens_next].state != TT_SENSITIVITY_OK)
        an->sens_next++;
    if (an->sens_next >= an->sens.count)
        return;
    /* a row in two steps (its derivatives, then its ±10 % effects), so no
     * step holds the keyboard long even with predicted kinematics */
    const size_t i = an->sens_next;
    if (an->sens.row[i].state == TT_SENSITIVITY_PENDING) {
        if (tt_sensitivity_row_compute(&an->sens, i) != TT_OK)
            an->sens_next++;
        return;
    }
    tt_sensitivity_effects(&an->sens, i, 0.1, an->minus[i], an->plus[i]);
    an->sens_next++;
}

static void mc_some(analysis *an, const analysis_request *rq, const struct timespec *t0, double budget_ms)
{
    if (!an->mc_begun) {
        an->mc_begun = true;
        an->mc_status = tt_uncertainty_begin(&an->run, rq->scenario, rq->spreads, ANALYSIS_SAMPLES, ANALYSIS_SEED,
                                             an->mc_error, sizeof an->mc_error);
        return;
    }
    if (an->mc_status != TT_OK)
        return;
    while (an->run.done < an->run.samples && since_ms(t0) < budget_ms)
        tt_uncertainty_step(&an->run, 1);
    if (an->run.done == an->run.samples && !an->mc_done) {
        an->mc_done = tt_uncertainty_summarise(&an->run, NULL, &an->sum) == TT_OK;
        if (!an->mc_done) {
            an->mc_status = TT_ERR_NO_MEMORY;
            tt_errorf(an->mc_error, sizeof an->mc_error, "%s", tt_strerror(TT_ERR_NO_MEMORY));
        }
    }
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The 5 % and 95 % quantiles over the band's samples so far, per point. */
static void band_quantiles(analysis *an)
{
    double v[ANALYSIS_BAND_SAMPLES];
    for (int t = 0; t < 2; t++)
        for (size_t i = 0; i < an->band_points; i++) {
            size_t n = 0;
            for (size_t j = 0; j < an->band_done; j++)
                if (isfinite(an->band_y[j][t][i]))
                    v[n++] = an->band_y[j][t][i];
            qsort(v, n, sizeof v[0], cmp_double);
            an->band_lo[t][i] = n >= 2 ? tt_uncertainty_quantile(v, n, 0.05) : NAN;
            an->band_hi[t][i] = n >= 2 ? tt_uncertainty_quantile(v, n, 0.95) : NAN;
        }
}

/* One more sample of the band: a whole slip figure at sample j's inputs
 * (the results panel's samples, tt_uncertainty_draw). */
static void band_one(analysis *an, const analysis_request *rq)
{
    if (an->band_points != rq->band_points) {
        an->band_points = rq->band_points;
        an->band_done = an->band_failed = 0;
    }
    const size_t j = an->band_done++;
    tt_scenario s;
    tt_uncertainty_draw(&an->run, j, &s);
    const bool ok = figure_build(FIGURE_SLIP, &s, an->band_points, &an->scratch) == TT_OK && an->scratch.nseries >= 2;
    for (int t = 0; t < 2; t++)
        for (size_t i = 0; i < an->band_points; i++)
            an->band_y[j][t][i] = ok && an->scratch.series[t].valid[i] ? an->scratch.series[t].y[i] : NAN;
    an->band_failed += !ok;
    band_quantiles(an);
}

bool analysis_step(analysis *an, const analysis_request *rq, double budget_ms)
{
    if (!an || !rq->result)
        return false;
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    bool changed = false;
    if (!same_request(an, rq)) {
        reset(an, rq);
        changed = true;
    }
    /* the tornado's rows first (a fraction of a millisecond each, ~10 ms
     * with predicted kinematics), then the panel's Monte Carlo, then the band */
    while (since_ms(&t0) < budget_ms) {
        if (sens_pending(an, rq)) {
            sens_one(an, rq);
            changed = true;
        } else if (mc_wanted(rq) && !an->mc_done && !(an->mc_begun && an->mc_status != TT_OK)) {
            mc_some(an, rq, &t0, budget_ms);
            changed |= an->mc_done;
        } else if (band_pending(an, rq)) {
            band_one(an, rq);
            changed = true;
        } else {
            break;
        }
    }
    return changed;
}
