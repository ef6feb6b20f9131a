/* bench.c — `make bench`: time per operating point (both tracks, all
 * outputs) and per 101-point slip sweep at the default tolerance, for the
 * brake, pivot and general turns of the default vehicle, and the accuracy
 * achieved against a tight-tolerance (1e-11) evaluation. Median of 7
 * repetitions; one core. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "model.h"
#include "sweep.h"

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

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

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
    return 0;
}
