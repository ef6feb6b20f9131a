/* bench.c — `make bench`: time per operating point (both tracks, all
 * outputs) and per 101-point slip sweep at the default tolerance, for the
 * brake, pivot and general turns of the default vehicle, and the accuracy
 * achieved against a tight-tolerance (1e-11) evaluation. Median of 7
 * repetitions; one core. Then the sensitivity table of the default
 * scenario (elasticities of T_o, M_o, M_i with their stated errors) and
 * the time of a whole table and of 1000 Monte Carlo samples (spreads of
 * c, phi and K), with imposed and with predicted (E4) kinematics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "model.h"
#include "sensitivity.h"
#include "sweep.h"
#include "uncertainty.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return v[n / 2];
}

enum { REPS_STUDY = 7 };

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

static tt_sensitivity sens;
static tt_uncertainty_run run;
static tt_uncertainty_summary usum;

/* The soil spreads of docs/user-guide.md (coefficients of variation of
 * about 20 % for c, 15 % for phi and 20 % for K at the default values). */
static void soil_spreads(tt_spread_set *sp)
{
    tt_spread_clear(sp);
    tt_spread_assign(sp, tt_param_find("soil.cohesion"), "0.8 kPa", NULL, 0);
    tt_spread_assign(sp, tt_param_find("soil.friction_angle"), "2 deg", NULL, 0);
    tt_spread_assign(sp, tt_param_find("soil.shear_modulus"), "0.5 cm", NULL, 0);
}

static void bench_sensitivity_and_uncertainty(void)
{
    tt_scenario s;
    tt_scenario_default(&s);
    tt_sensitivity_compute(&s, NULL, &sens);
    printf("\nsensitivity at the default scenario (elasticity ± stated error; %zu evaluations at tol %g)\n",
           sens.evaluations, sens.tolerance);
    printf("%-28s %21s %21s %21s\n", "input", "e_T_outer", "e_M_outer", "e_M_inner");
    for (size_t i = 0; i < sens.count; i++) {
        const tt_sensitivity_row *r = &sens.row[i];
        if (r->state != TT_SENSITIVITY_OK)
            continue;
        printf("%-28s", r->param->key);
        const tt_output k[3] = { TT_OUT_T_OUTER, TT_OUT_M_OUTER, TT_OUT_M_INNER };
        for (int j = 0; j < 3; j++)
            printf("   %+9.5f ± %7.1e", r->out[k[j]].elasticity, r->out[k[j]].elasticity_error);
        printf("\n");
    }
    tt_spread_set sp;
    soil_spreads(&sp);
    static const struct { const char *name; int kin; int reps; } modes[] = {
        { "imposed", TT_KIN_IMPOSED, REPS_STUDY }, { "predicted (E4)", TT_KIN_PREDICTED, 3 } };
    printf("\n%-16s %16s %14s %24s\n", "kinematics", "table ms", "evaluations", "1000 samples ms (c, φ, K)");
    for (size_t m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        s.model.kinematics = modes[m].kin;
        double t_table[REPS_STUDY], t_mc[REPS_STUDY];
        const int reps = modes[m].reps;
        for (int k = 0; k < reps; k++) {
            double t0 = now();
            tt_sensitivity_compute(&s, NULL, &sens);
            t_table[k] = now() - t0;
            t0 = now();
            if (tt_uncertainty_begin(&run, &s, &sp, 1000, TT_UNCERTAINTY_DEFAULT_SEED, NULL, 0) == TT_OK) {
                tt_uncertainty_finish(&run);
                tt_uncertainty_summarise(&run, NULL, &usum);
                tt_uncertainty_end(&run);
            }
            t_mc[k] = now() - t0;
        }
        printf("%-16s %16.2f %14zu %24.1f\n", modes[m].name, 1e3 * median(t_table, reps), sens.evaluations,
               1e3 * median(t_mc, reps));
        if (m == 0) {
            const tt_uncertainty_stat *st = &usum.stat[TT_OUT_T_OUTER];
            printf("%-16s T_o = %.1f N·m, Monte Carlo mean %.1f, sd %.1f, 90 %% %.1f–%.1f N·m\n", "", st->nominal,
                   st->mean, st->sd, st->q05, st->q95);
        }
    }
}

int main(void)
{
    static const struct { const char *name; int mode; } cases[] = {
        {"brake", TT_MODE_BRAKE}, {"pivot", TT_MODE_PIVOT}, {"general", TT_MODE_GENERAL}};
    enum { REPS = 7, POINTS = 200 };
    static tt_sweep_point sweep[101];
    printf("trackturn bench: default vehicle, tolerance 1e-6, median of %d runs\n", REPS);
    printf("%-8s %12s %12s %12s %14s %14s\n", "mode", "us/point", "evals/point", "ms/sweep101",
           "error (est.)", "error (true)");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = cases[c].mode;
        double t_point[REPS], t_sweep[REPS];
        size_t evals = 0;
        tt_result r;
        for (int k = 0; k < REPS; k++) {
            const double t0 = now();
            evals = 0;
            for (int i = 0; i < POINTS; i++) {
                /* vary the slip a little so nothing can be cached */
                s.turn.slip_outer = 0.30 + 0.3 * (double)i / POINTS;
                tt_evaluate(&s, &r);
                evals += r.outer.evaluations + r.inner.evaluations;
            }
            t_point[k] = (now() - t0) / POINTS;
            const double t1 = now();
            tt_sweep(&s, tt_param_find("turn.slip_outer"), 0.05, 0.9, 101, sweep);
            t_sweep[k] = now() - t1;
        }
        /* accuracy at the default operating point */
        s.turn.slip_outer = 0.45;
        tt_result fast, exact;
        tt_evaluate(&s, &fast);
        tt_scenario tight = s;
        tight.model.tolerance = 1e-11;
        tt_evaluate(&tight, &exact);
        const double err = fmax(fmax(rel(fast.outer.MT, exact.outer.MT), rel(fast.inner.MT, exact.inner.MT)),
                                fmax(rel(fast.outer.Fy, exact.outer.Fy), rel(fast.outer.T, exact.outer.T)));
        printf("%-8s %12.1f %12zu %12.2f %14.1e %14.1e\n", cases[c].name, 1e6 * median(t_point, REPS),
               evals / POINTS, 1e3 * median(t_sweep, REPS), fast.max_relative_error, err);
    }
    /* the sinkage sweep integrates the patches once */
    tt_scenario s;
    tt_scenario_default(&s);
    double t_z[REPS];
    for (int k = 0; k < REPS; k++) {
        const double t0 = now();
        tt_sweep(&s, tt_param_find("turn.sinkage"), 0.0, 0.2, 101, sweep);
        t_z[k] = now() - t0;
    }
    printf("sinkage sweep, 101 points (patches integrated once): %.3f ms\n", 1e3 * median(t_z, REPS));
    bench_sensitivity_and_uncertainty();
    return 0;
}
