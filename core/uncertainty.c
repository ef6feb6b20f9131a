/* uncertainty.c — Monte Carlo over the inputs' spreads (uncertainty.h). */
#include "uncertainty.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rng.h"

#define SQRT3 1.73205080756887729353


/* ---- the inputs' distributions ------------------------------------------------ */

static double std_pdf(double z)
{
    return isinf(z) ? 0.0 : 0.39894228040143267794 * exp(-0.5 * z * z);
}

static double std_cdf(double z)
{
    return 0.5 * erfc(-z * 0.70710678118654752440);
}

/* Mean and sd of N(mu, sigma^2) truncated to [a, b] (Johnson, Kotz and
 * Balakrishnan, Continuous Univariate Distributions 1, §10.1). */
static void truncated_normal(double mu, double sigma, double a, double b, double *mean, double *sd)
{
    const double al = (a - mu) / sigma, be = (b - mu) / sigma;
    const double pa = std_pdf(al), pb = std_pdf(be);
    const double z = std_cdf(be) - std_cdf(al);
    const double apa = isinf(al) ? 0.0 : al * pa, bpb = isinf(be) ? 0.0 : be * pb;
    const double shift = (pa - pb) / z;
    *mean = mu + sigma * shift;
    *sd = sigma * sqrt(fmax(0.0, 1.0 + (apa - bpb) / z - shift * shift));
}

static void plan_input(const tt_scenario *s, const tt_param *p, size_t row, double sd, tt_spread_kind kind,
                       tt_uncertainty_input *in)
{
    memset(in, 0, sizeof *in);
    in->param = p;
    in->row = row;
    in->value = tt_param_get(s, p);
    in->sd = sd;
    in->kind = kind;
    in->active = tt_param_is_active(s, p);
    if (kind == TT_SPREAD_UNIFORM) {
        in->lo = fmax(in->value - SQRT3 * sd, p->min);
        in->hi = fmin(in->value + SQRT3 * sd, p->max);
        in->mean = 0.5 * (in->lo + in->hi);
        in->sd_eff = (in->hi - in->lo) / (2.0 * SQRT3);
    } else {
        in->lo = p->min;
        in->hi = p->max;
        truncated_normal(in->value, sd, p->min, p->max, &in->mean, &in->sd_eff);
    }
}

/* The value of input `in` in sample i: its own stream, redrawn until it
 * is valid (the open bounds too). */
static double draw_value(const tt_uncertainty_run *run, const tt_uncertainty_input *in, size_t i, bool *limited)
{
    tt_rng g;
    tt_rng_seed_stream(&g, run->seed ^ tt_rng_hash(in->param->key), (uint64_t)i);
    for (int t = 0; t < TT_UNCERTAINTY_DRAW_BUDGET; t++) {
        double x;
        if (in->kind == TT_SPREAD_UNIFORM)
            x = in->lo + (in->hi - in->lo) * tt_rng_uniform(&g);
        else
            x = in->value + in->sd * tt_rng_normal(&g);
        if (x >= in->lo && x <= in->hi && tt_param_check(in->param, x, NULL, 0) == TT_OK)
            return x;
    }
    *limited = true;
    return in->value;
}

/* Sample i's scenario; *same when no value differs from the point's. */
static void draw_scenario(const tt_uncertainty_run *run, size_t i, tt_scenario *out, bool *same, bool *limited)
{
    *out = run->scenario;
    *same = true;
    for (size_t k = 0; k < run->inputs; k++) {
        const tt_uncertainty_input *in = &run->input[k];
        if (!in->active)
            continue;
        const double x = draw_value(run, in, i, limited);
        if (x != in->value) {
            tt_param_set(out, in->param, x);
            *same = false;
        }
    }
}

void tt_uncertainty_draw(const tt_uncertainty_run *run, size_t i, tt_scenario *out)
{
    bool same, limited = false;
    draw_scenario(run, i, out, &same, &limited);
}

/* ---- the run ---------------------------------------------------------------------- */

tt_status tt_uncertainty_begin(tt_uncertainty_run *run, const tt_scenario *s, const tt_spread_set *spreads,
                               size_t samples, uint64_t seed, char *err, size_t errlen)
{
    memset(run, 0, sizeof *run);
    if (samples < 1 || samples > TT_UNCERTAINTY_MAX_SAMPLES) {
        tt_errorf(err, errlen, "samples = %zu: out of range; allowed 1 ≤ N ≤ %d", samples,
                TT_UNCERTAINTY_MAX_SAMPLES);
        return TT_ERR_RANGE;
    }
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t row = 0; spreads && row < n && row < TT_SPREAD_MAX_KEYS; row++) {
        if (spreads->sd[row] == 0.0)
            continue;
        const tt_status st = tt_spread_check(&t[row], spreads->sd[row], err, errlen);
        if (st != TT_OK)
            return st;
        plan_input(s, &t[row], row, spreads->sd[row], (tt_spread_kind)spreads->kind[row], &run->input[run->inputs++]);
    }
    run->scenario = *s;
    run->seed = seed;
    run->samples = samples;
    run->nominal_status = tt_evaluate(s, &run->nominal);
    if (run->nominal_status != TT_OK && run->nominal_status != TT_ERR_ACCURACY) {
        tt_errorf(err, errlen, "the point itself: %s", tt_strerror(run->nominal_status));
        return run->nominal_status;
    }
    run->values = malloc(samples * TT_OUT_COUNT * sizeof *run->values);
    run->outcome = calloc(samples, sizeof *run->outcome);
    if (!run->values || !run->outcome) {
        tt_uncertainty_end(run);
        tt_errorf(err, errlen, "%s", tt_strerror(TT_ERR_NO_MEMORY));
        return TT_ERR_NO_MEMORY;
    }
    return TT_OK;
}

static tt_uncertainty_outcome outcome_of(tt_status st)
{
    switch (st) {
    case TT_OK:              return TT_UNCERTAINTY_SAMPLE_OK;
    case TT_ERR_ACCURACY:    return TT_UNCERTAINTY_SAMPLE_ACCURACY;
    case TT_ERR_INVALID:     return TT_UNCERTAINTY_SAMPLE_INVALID;
    case TT_ERR_NO_SOLUTION: return TT_UNCERTAINTY_SAMPLE_NO_TURN;
    default:                 return TT_UNCERTAINTY_SAMPLE_FAILED;
    }
}

tt_status tt_uncertainty_step(tt_uncertainty_run *run, size_t count)
{
    if (!run->values)
        return TT_ERR_INVALID;
    for (; count > 0 && run->done < run->samples; count--) {
        const size_t i = run->done++;
        tt_scenario sc;
        bool same, limited = false;
        draw_scenario(run, i, &sc, &same, &limited);
        run->draw_limited += limited;
        tt_result r;
        tt_status st = run->nominal_status;
        const tt_result *res = &run->nominal;
        if (!same) {
            st = tt_evaluate_near(&sc, &run->nominal, &r);
            res = &r;
        }
        const tt_uncertainty_outcome oc = outcome_of(st);
        run->outcome[i] = (unsigned char)oc;
        run->count[oc]++;
        double *v = &run->values[i * TT_OUT_COUNT];
        for (int k = 0; k < TT_OUT_COUNT; k++)
            v[k] = (oc == TT_UNCERTAINTY_SAMPLE_OK || oc == TT_UNCERTAINTY_SAMPLE_ACCURACY)
                       ? tt_output_value(res, (tt_output)k)
                       : NAN;
    }
    return TT_OK;
}

tt_status tt_uncertainty_finish(tt_uncertainty_run *run)
{
    return tt_uncertainty_step(run, run->samples);
}

void tt_uncertainty_end(tt_uncertainty_run *run)
{
    free(run->values);
    free(run->outcome);
    run->values = NULL;
    run->outcome = NULL;
}

tt_status tt_uncertainty_sensitivities(const tt_uncertainty_run *run, tt_sensitivity *sens)
{
    const tt_status st = tt_sensitivity_prepare(&run->scenario, &run->nominal, sens);
    if (st != TT_OK && st != TT_ERR_ACCURACY)
        return st;
    tt_status worst = TT_OK;
    for (size_t k = 0; k < run->inputs; k++) {
        if (!run->input[k].active)
            continue;
        const tt_status rs = tt_sensitivity_row_compute(sens, run->input[k].row);
        if (rs != TT_OK)
            worst = rs;
    }
    return worst;
}

/* ---- statistics --------------------------------------------------------------------- */

double tt_uncertainty_quantile(const double *sorted, size_t n, double p)
{
    if (n == 0)
        return NAN;
    const double h = (double)(n - 1) * p;
    const size_t lo = (size_t)floor(h);
    if (lo + 1 >= n)
        return sorted[n - 1];
    return sorted[lo] + (h - (double)lo) * (sorted[lo + 1] - sorted[lo]);
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void linearise(const tt_uncertainty_run *run, const tt_sensitivity *sens, int k, tt_uncertainty_stat *st)
{
    st->linearised = false;
    if (!sens || sens->count == 0)
        return;
    double var = 0.0, shift = 0.0;
    for (size_t j = 0; j < run->inputs; j++) {
        const tt_uncertainty_input *in = &run->input[j];
        if (!in->active)
            continue;
        if (in->row >= sens->count || sens->row[in->row].state != TT_SENSITIVITY_OK)
            return;
        const double d = sens->row[in->row].out[k].derivative;
        var += (d * in->sd_eff) * (d * in->sd_eff);
        shift += d * (in->mean - in->value);
    }
    st->linearised = true;
    st->mean_lin = st->nominal + shift;
    st->sd_lin = sqrt(var);
    for (size_t j = 0; j < run->inputs; j++) {
        const tt_uncertainty_input *in = &run->input[j];
        if (!in->active)
            continue;
        const double c = sens->row[in->row].out[k].derivative * in->sd_eff;
        st->share[in->row] = var > 0.0 ? c * c / var : 0.0;
    }
}

tt_status tt_uncertainty_summarise(const tt_uncertainty_run *run, const tt_sensitivity *sens,
                                   tt_uncertainty_summary *out)
{
    memset(out, 0, sizeof *out);
    out->samples = run->samples;
    out->done = run->done;
    memcpy(out->count, run->count, sizeof out->count);
    out->draw_limited = run->draw_limited;
    double *v = malloc((run->done ? run->done : 1) * sizeof *v);
    if (!v)
        return TT_ERR_NO_MEMORY;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        tt_uncertainty_stat *st = &out->stat[k];
        st->defined = tt_output_defined(&run->scenario, (tt_output)k);
        st->nominal = tt_output_value(&run->nominal, (tt_output)k);
        size_t n = 0;
        for (size_t i = 0; i < run->done; i++) {
            const double y = run->values[i * TT_OUT_COUNT + (size_t)k];
            if (!isnan(y))
                v[n++] = y;
        }
        st->n = n;
        st->mean = st->sd = st->q05 = st->q95 = st->se_mean = NAN;
        if (n > 0) {
            /* shifted by the first value: exact when all values are equal */
            double sum = 0.0;
            for (size_t i = 0; i < n; i++)
                sum += v[i] - v[0];
            st->mean = v[0] + sum / (double)n;
            double ss = 0.0;
            for (size_t i = 0; i < n; i++)
                ss += (v[i] - st->mean) * (v[i] - st->mean);
            /* one value has a mean but no spread: its sd and quantiles are
             * unknown (NaN, shown as such), not 0 */
            if (n > 1) {
                st->sd = sqrt(ss / (double)(n - 1));
                st->se_mean = st->sd / sqrt((double)n);
                qsort(v, n, sizeof *v, cmp_double);
                st->q05 = tt_uncertainty_quantile(v, n, 0.05);
                st->q95 = tt_uncertainty_quantile(v, n, 0.95);
            }
        }
        linearise(run, sens, k, st);
    }
    free(v);
    return TT_OK;
}
