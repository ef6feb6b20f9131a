/* bench.c — `make bench`: time per operating point (both tracks, all
 * outputs) and per 101-point slip sweep at the default tolerance, for the
 * brake, pivot and general turns of the default vehicle, and the accuracy
 * achieved against a tight-tolerance (1e-11) evaluation; the 1001-point
 * brake slip sweep against a crude fixed 6x24 Gauss rule; predicted
 * kinematics (E4): the cost of a point and of a 101-point sweep against
 * the same sweep with imposed kinematics. Median of 7 repetitions; one
 * core. Wall-clock time on a shared virtual machine drifts (up to 1.6x
 * between periods): compare variants by instruction counts
 * (valgrind --tool=callgrind), as docs/model.md §10 does:
 *   valgrind --tool=callgrind --toggle-collect=workload build/bench --workload NAME ARG
 * runs one of the workloads of that table once (points brake|pivot|general:
 * 200 points, slips 0.30-0.60; slipsweep N: an N-point brake slip sweep
 * 0.05-0.9; crude N: the crude rule on the same N points; pred|imp
 * brake|pivot|general: the 101-point cohesion sweep with predicted or
 * imposed kinematics) and prints its evaluations.
 * Then the sensitivity table of the default scenario (elasticities of
 * T_o, M_o, M_i with their stated errors) and the time of a whole table
 * and of 1000 Monte Carlo samples (spreads of c, phi and K), with imposed
 * and with predicted (E4) kinematics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kinematics.h"
#include "model.h"
#include "patch.h"
#include "sensitivity.h"
#include "sweep.h"
#include "track.h"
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

/* ---- the crude rule -------------------------------------------------------- */

/* Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n). */
static void gauss_legendre(int n, double *x, double *w)
{
    for (int i = 0; i < n; i++) {
        double z = cos(M_PI * (i + 0.75) / (n + 0.5)), z1, dp;
        do {
            double p1 = 1.0, p2 = 0.0;
            for (int j = 1; j <= n; j++) {
                const double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
            }
            dp = n * (z * p1 - p2) / (z * z - 1.0);
            z1 = z;
            z = z1 - p1 / dp;
        } while (fabs(z - z1) > 1e-15);
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
}

enum { CRUDE_X = 6, CRUDE_Y = 24 };
static double cx[CRUDE_X], cwx[CRUDE_X], cy[CRUDE_Y], cwy[CRUDE_Y];

/* M_T and F_y of one patch by a fixed 6 x 24 Gauss rule over the whole
 * patch (no partition, no error control). */
static void crude_patch(const tt_patch_input *in, double *MT, double *Fy)
{
    const double hb = 0.5 * in->width, hl = 0.5 * in->length;
    double m = 0.0, f = 0.0;
    for (int j = 0; j < CRUDE_Y; j++)
        for (int i = 0; i < CRUDE_X; i++) {
            double tx, ty;
            const double y = hl * cy[j];
            tt_patch_stress(in, hb * cx[i], y, &tx, &ty);
            const double w = cwx[i] * cwy[j] * hb * hl;
            m += w * y * tx;
            f += w * ty;
        }
    *MT = (in->yaw_rate < 0 ? -1.0 : 1.0) * m;
    *Fy = f;
}

/* The 1001-point brake slip sweep (0.05-0.9) as the program computes it,
 * against the crude rule on both tracks (kinematics and integrals only:
 * it does less than a model point), and the crude rule's error. */
static double crude_comparison(void)
{
    enum { REPS = 7, N = 1001 };
    static tt_sweep_point sweep[N];
    static double crude_MT[N][2];
    gauss_legendre(CRUDE_X, cx, cwx);
    gauss_legendre(CRUDE_Y, cy, cwy);
    tt_scenario s;
    tt_scenario_default(&s);
    double t_model[REPS], t_crude[REPS];
    for (int k = 0; k < REPS; k++) {
        double t0 = now();
        tt_sweep(&s, tt_param_find("turn.slip_outer"), 0.05, 0.9, N, sweep);
        t_model[k] = now() - t0;
        t0 = now();
        tt_scenario c = s;
        for (int i = 0; i < N; i++) {
            c.turn.slip_outer = 0.05 + 0.85 * (double)i / (N - 1);
            tt_kinematics_state ks;
            tt_kinematics_solve(&c, &ks, NULL, 0);
            const tt_track_kinematics *tk[2] = {&ks.outer, &ks.inner};
            tt_track_state paper;           /* the default: W/2, uniform */
            tt_track_state_paper(&c, &paper);
            for (int t = 0; t < 2; t++) {
                tt_patch_input in;
                double Fy;
                tt_track_patch_input(&c, &paper, tk[t]->belt_speed, tk[t]->ground_speed, tk[t]->slip,
                                     ks.yaw_rate, 0.0, &in);
                crude_patch(&in, &crude_MT[i][t], &Fy);
            }
        }
        t_crude[k] = now() - t0;
    }
    double err_model = 0.0, err_crude = 0.0;
    for (int i = 0; i < N; i++) {
        const tt_result *r = &sweep[i].result;
        err_model = fmax(err_model, r->max_relative_error);
        err_crude = fmax(err_crude, fmax(rel(crude_MT[i][0], r->outer.MT), rel(crude_MT[i][1], r->inner.MT)));
    }
    const double tm = median(t_model, REPS), tc = median(t_crude, REPS);
    printf("\n1001-point brake slip sweep 0.05-0.9: %.2f ms (estimated error <= %.1e); "
           "crude fixed 6x24 Gauss rule on both tracks %.2f ms (M_T off by up to %.1e): %.2fx\n",
           1e3 * tm, err_model, 1e3 * tc, err_crude, tm / tc);
    return tm / tc;
}

/* ---- predicted kinematics (E4) ------------------------------------------------ */

/* One predicted point cold and from the previous keystroke (a 2 % change
 * of cohesion), and a 101-point cohesion sweep (3-5 kPa) with predicted
 * kinematics against the same sweep with imposed ones. */
static void predicted_sweeps(double ratio[3])
{
    static const struct { const char *name; int mode; } cases[] = {
        {"brake", TT_MODE_BRAKE}, {"pivot", TT_MODE_PIVOT}, {"general", TT_MODE_GENERAL}};
    enum { REPS = 7 };
    static tt_sweep_point sweep[101];
    printf("\npredicted kinematics (E4), default vehicle; sweep: soil.cohesion 3-5 kPa, 101 points\n");
    printf("%-8s %10s %10s %12s %14s %14s %8s\n", "mode", "cold ms", "near ms", "evals/near",
           "pred. ms/sweep", "imp. ms/sweep", "ratio");
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = cases[c].mode;
        s.model.kinematics = TT_KIN_PREDICTED;
        double t_cold[REPS], t_near[REPS], t_pred[REPS], t_imp[REPS];
        size_t evals = 0;
        for (int k = 0; k < REPS; k++) {
            tt_result base, r;
            double t0 = now();
            tt_evaluate(&s, &base);
            t_cold[k] = now() - t0;
            tt_scenario near = s;
            near.soil.cohesion *= 1.02;
            t0 = now();
            tt_evaluate_near(&near, &base, &r);
            t_near[k] = now() - t0;
            evals = r.evaluations;
            t0 = now();
            tt_sweep(&s, tt_param_find("soil.cohesion"), 3000.0, 5000.0, 101, sweep);
            t_pred[k] = now() - t0;
            tt_scenario imposed = s;
            imposed.model.kinematics = TT_KIN_IMPOSED;
            t0 = now();
            tt_sweep(&imposed, tt_param_find("soil.cohesion"), 3000.0, 5000.0, 101, sweep);
            t_imp[k] = now() - t0;
        }
        const double tp = median(t_pred, REPS), ti = median(t_imp, REPS);
        ratio[c] = tp / ti;
        printf("%-8s %10.2f %10.2f %12zu %14.1f %14.2f %7.0fx\n", cases[c].name,
               1e3 * median(t_cold, REPS), 1e3 * median(t_near, REPS), evals, 1e3 * tp, 1e3 * ti,
               tp / ti);
    }
}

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

/* ---- one workload, for callgrind ---------------------------------------------- */

static int mode_named(const char *m)
{
    return !strcmp(m, "pivot") ? TT_MODE_PIVOT : !strcmp(m, "general") ? TT_MODE_GENERAL : TT_MODE_BRAKE;
}

static size_t sweep_evaluations(const tt_sweep_point *pts, size_t n)
{
    size_t e = 0;
    for (size_t i = 0; i < n; i++)
        e += pts[i].result.evaluations;
    return e;
}

/* One workload of docs/model.md §10 (see the top of this file); returns
 * the evaluations, or (size_t)-1 for an unknown one. */
__attribute__((noinline)) size_t workload(const char *name, const char *arg);
__attribute__((noinline)) size_t workload(const char *name, const char *arg)
{
    static tt_sweep_point pts[1001];
    tt_scenario s;
    tt_scenario_default(&s);
    size_t evals = 0;
    if (!strcmp(name, "points")) {
        s.turn.mode = mode_named(arg);
        tt_result r;
        for (int i = 0; i < 200; i++) {
            s.turn.slip_outer = 0.30 + 0.3 * (double)i / 200;
            tt_evaluate(&s, &r);
            evals += r.evaluations;
        }
    } else if (!strcmp(name, "slipsweep") || !strcmp(name, "crude")) {
        const long n = strtol(arg, NULL, 10);
        if (n < 2 || n > 1001)
            return (size_t)-1;
        if (name[0] == 's') {
            tt_sweep(&s, tt_param_find("turn.slip_outer"), 0.05, 0.9, (size_t)n, pts);
            return sweep_evaluations(pts, (size_t)n);
        }
        gauss_legendre(CRUDE_X, cx, cwx);
        gauss_legendre(CRUDE_Y, cy, cwy);
        for (long i = 0; i < n; i++) {
            s.turn.slip_outer = 0.05 + 0.85 * (double)i / (double)(n - 1);
            tt_kinematics_state ks;
            tt_kinematics_solve(&s, &ks, NULL, 0);
            const tt_track_kinematics *tk[2] = {&ks.outer, &ks.inner};
            tt_track_state paper;           /* the default: W/2, uniform */
            tt_track_state_paper(&s, &paper);
            for (int t = 0; t < 2; t++) {
                tt_patch_input in;
                double MT, Fy;
                tt_track_patch_input(&s, &paper, tk[t]->belt_speed, tk[t]->ground_speed, tk[t]->slip,
                                     ks.yaw_rate, 0.0, &in);
                crude_patch(&in, &MT, &Fy);
                evals += CRUDE_X * CRUDE_Y;
            }
        }
    } else if (!strcmp(name, "pred") || !strcmp(name, "imp")) {
        s.turn.mode = mode_named(arg);
        s.model.kinematics = name[0] == 'p' ? TT_KIN_PREDICTED : TT_KIN_IMPOSED;
        tt_sweep(&s, tt_param_find("soil.cohesion"), 3000.0, 5000.0, 101, pts);
        return sweep_evaluations(pts, 101);
    } else {
        return (size_t)-1;
    }
    return evals;
}

int main(int argc, char **argv)
{
    if (argc == 4 && !strcmp(argv[1], "--workload")) {
        const size_t e = workload(argv[2], argv[3]);
        if (e == (size_t)-1) {
            fprintf(stderr, "bench: unknown workload '%s %s'\n", argv[2], argv[3]);
            return 64;
        }
        printf("%s %s: %zu evaluations\n", argv[2], argv[3], e);
        return 0;
    }
    static const struct { const char *name; int mode; } cases[] = {
        {"brake", TT_MODE_BRAKE}, {"pivot", TT_MODE_PIVOT}, {"general", TT_MODE_GENERAL}};
    enum { REPS = 7, POINTS = 200 };
    double us_point[3];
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
        us_point[c] = 1e6 * median(t_point, REPS);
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
    const double crude = crude_comparison();
    double e4[3];
    predicted_sweeps(e4);
    /* the figures of the speed goals (docs/model.md §10) */
    printf("\ngoals: a point <= 10 us: brake %.1f, pivot %.1f, general %.1f us; pivot/brake %.2f (<= 1.2); "
           "1001-point sweep / crude rule %.2f (<= 1.0); predicted/imposed sweep %.0f / %.0f / %.0f (<= 8)\n",
           us_point[0], us_point[1], us_point[2], us_point[1] / us_point[0], crude, e4[0], e4[1], e4[2]);
    bench_sensitivity_and_uncertainty();
    return 0;
}
