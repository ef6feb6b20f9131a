/* fuzz_model.c — libFuzzer harness for the model: arbitrary bytes become a
 * scenario (a turning mode, the kinematics, then any number of (parameter,
 * value) pairs over the key table's ranges, applied to the built-in
 * default). Every valid scenario must come back within its work budget
 * (budget.h) with finite numbers, or with a status that says why not:
 * TT_ERR_NO_SOLUTION / TT_ERR_BUDGET / TT_ERR_RANGE (a Bekker sinkage that
 * overflows) with a message. The slowest point so
 * far is printed when it changes, so a run shows the worst time. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static double worst_seconds;
static size_t worst_evaluations, runs, valid;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A value in the parameter's range from 16 bits: logarithmic over ranges
 * of positive values that span decades (so small speeds and moduli are
 * reached), linear otherwise; the two end values exactly as often. */
static double value_of(const tt_param *p, unsigned u)
{
    if (p->quantity == TT_Q_CHOICE || (p->flags & (TT_PARAM_BOOL | TT_PARAM_INT))) {
        size_t n = 0;
        while (p->choices && p->choices[n])
            n++;
        return (double)(u % (n ? n : 2));
    }
    const double f = (double)u / 65535.0;
    double lo = p->min, hi = p->max;
    if (lo <= 0.0 && hi > 0.0 && (u & 1)) {     /* odd: log-spread towards 0 from above */
        lo = 1e-9 * hi;
        if (p->min > lo) lo = p->min;
    }
    if (lo > 0.0 && hi / lo > 100.0)
        return lo * pow(hi / lo, f);
    return lo + (hi - lo) * f;
}

static bool finite_track(const tt_track_result *t)
{
    const double v[] = {t->belt_speed, t->ground_speed, t->slip, t->sinkage, t->MT, t->Fp,
                        t->Md, t->M, t->T, t->Fx, t->Fy, t->force_from_torque, t->gap,
                        t->gap_relative, t->torque_from_shear, t->motion_resistance,
                        t->err_MT, t->err_Fx, t->err_Fy};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        if (!isfinite(v[k]))
            return false;
    return true;
}

/* The scenario as the --set options that give it. */
static void print_changes(const tt_scenario *s)
{
    tt_scenario d;
    tt_scenario_default(&d);
    size_t count;
    const tt_param *table = tt_param_table(&count);
    for (size_t k = 0; k < count; k++) {
        if (tt_param_get(s, &table[k]) == tt_param_get(&d, &table[k]))
            continue;
        char text[64];
        tt_param_format(&table[k], s, text, sizeof text);
        fprintf(stderr, " --set '%s=%s'", table[k].key, text);
    }
    fputc('\n', stderr);
}

static void report(void)
{
    fprintf(stderr, "fuzz_model: %zu inputs, %zu valid scenarios, slowest %.3f s "
            "(%zu evaluations)\n", runs, valid, worst_seconds, worst_evaluations);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (runs++ == 0)
        atexit(report);
    if (size < 2)
        return 0;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = data[0] % TT_MODE_COUNT;
    s.model.kinematics = (data[1] & 1) ? TT_KIN_PREDICTED : TT_KIN_IMPOSED;
    size_t count;
    const tt_param *table = tt_param_table(&count);
    for (size_t i = 2; i + 2 < size; i += 3) {
        const tt_param *p = &table[data[i] % count];
        const double v = value_of(p, (unsigned)data[i + 1] << 8 | data[i + 2]);
        if (tt_param_check(p, v, NULL, 0) == TT_OK)
            tt_param_set(&s, p, v);
    }
    if (tt_scenario_validate(&s, NULL, 0) != 0)
        return 0;
    valid++;

    tt_budget b;
    tt_budget_init(&b, TT_BUDGET_POINT, NULL, NULL);
    tt_result r;
    const double t0 = now();
    const tt_status st = tt_evaluate_with(&s, NULL, &b, &r);
    const double dt = now() - t0;
    if (dt > worst_seconds) {
        worst_seconds = dt;
        worst_evaluations = b.used;
        fprintf(stderr, "fuzz_model: slowest so far %.3f s, %zu evaluations, %s:", dt, b.used,
                tt_strerror(st));
        print_changes(&s);
    }
    if (b.used > b.limit || r.evaluations != b.used || st != r.status)
        abort();
    switch (st) {
    case TT_OK:
    case TT_ERR_ACCURACY:
        if (!finite_track(&r.outer) || !finite_track(&r.inner) || !isfinite(r.turning_radius) ||
            !isfinite(r.yaw_rate) || !isfinite(r.centre_speed) || !isfinite(r.steering_power) ||
            !isfinite(r.max_relative_error) || !isfinite(r.offset_s0) || !isfinite(r.residual))
            abort();
        if (r.predicted && st == TT_OK && !(r.residual <= 1e-8))
            abort();
        break;
    case TT_ERR_NO_SOLUTION:        /* only the equilibrium (E4) may find no steady turn */
        if (s.model.kinematics != TT_KIN_PREDICTED)
            abort();
        /* fall through */
    case TT_ERR_BUDGET:             /* and either says why */
    case TT_ERR_RANGE:              /* a derived value (E2's sinkage) not finite: says so */
        if (strlen(r.message) < 10)
            abort();
        break;
    default:
        abort();                    /* a valid scenario: nothing else may happen */
    }
    return 0;
}
