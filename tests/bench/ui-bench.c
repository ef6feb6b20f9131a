/* ui-bench.c — keystroke-to-redraw time of the interactive calculator
 * (make bench). Usage: ui-bench TRACKTURN-BINARY [KEYS]
 *
 * Drives the real binary on a pseudo-terminal (the screen-test harness) at
 * 80x24 and at 200x60, and at 200x60 with the plot in the whole window
 * ('z', the largest figure). On the slip field it sends KEYS (default 50)
 * keystrokes, alternating '+' and '-' (every one changes a value, so the
 * results and the visible plot are recomputed), each time waiting until
 * the new value is on the screen. It reports two figures per size:
 *   app:  the program's own key_ms lines (TRACKTURN_TIMING file): from
 *         reading the key to the end of doupdate();
 *   seen: from writing the key to the pty until the last byte of the
 *         redraw arrived (output then quiet for 30 ms; adds the pty and
 *         the idle-time refinement of the plot to full resolution).
 * Both sizes also run with a
 * baseline pinned ('b': every result row also shows its change); and with
 * the baseline and the explain page of MT_inner open ('x', the page is
 * rebuilt on every change). At 200x60 also with inputs that have spreads
 * (tests/golden/uncertain.ini): the tornado of the sensitivity view, and
 * the slip plot's 90 % band; that work runs between keys in slices, so a
 * key waits at most for the slice in progress.
 * Target: app median and max <= 16 ms. Exit 0 always unless it cannot run
 * (a bench reports, it does not fail the build). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fieldnav.h"
#include "harness.h"
#include "scenario.h"

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void stats(double *v, size_t n, double *median, double *max)
{
    qsort(v, n, sizeof *v, cmp_double);
    *median = n ? (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2])) : NAN;
    *max = n ? v[n - 1] : NAN;
}

static size_t read_timing(const char *path, double *out, size_t max)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[256];
    size_t n = 0;
    while (n < max && fgets(line, sizeof line, f)) {
        const char *k = strstr(line, "key_ms=");
        if (k)
            out[n++] = strtod(k + 7, NULL);
    }
    fclose(f);
    return n;
}

typedef enum {
    BENCH_PLAIN, BENCH_FULL_PLOT, BENCH_BASELINE, BENCH_EXPLAIN, BENCH_TORNADO, BENCH_BAND, BENCH_SCREENS
} bench_screen;

static int bench_size(const char *binary, int rows, int cols, int keys, bench_screen screen)
{
    char home[256];
    if (!scr_home_new(home, sizeof home))
        return 1;
    char timing[320], env_timing[400];
    snprintf(timing, sizeof timing, "%s/timing.log", home);
    snprintf(env_timing, sizeof env_timing, "TRACKTURN_TIMING=%s", timing);
    const char *env[] = { env_timing, NULL };
    const bool spreads = screen == BENCH_TORNADO || screen == BENCH_BAND;
    const char *args[] = { "tests/golden/uncertain.ini", NULL };
    scr_session *s = scr_open(binary, spreads ? args : NULL, rows, cols, env, home);
    if (!s || !scr_wait_text(s, "F1Help", SCR_TIMEOUT_MS)) {
        fprintf(stderr, "ui-bench: %s did not start at %dx%d\n", binary, cols, rows);
        scr_close(s);
        scr_home_remove(home);
        return 1;
    }
    const tt_param *p = tt_param_find("turn.slip_outer");
    if (!p || !scr_goto_field(s, p->key)) {
        fprintf(stderr, "ui-bench: cannot select %s\n", p ? p->key : "turn.slip_outer");
        scr_close(s);
        scr_home_remove(home);
        return 1;
    }
    if (screen == BENCH_FULL_PLOT) {
        scr_send(s, "z");
        scr_wait_text(s, "z returns", SCR_TIMEOUT_MS);
    }
    if (screen == BENCH_TORNADO)
        scr_send(s, ":sensitivity\r");
    if (screen == BENCH_BASELINE || screen == BENCH_EXPLAIN) {
        scr_send(s, "b");
        scr_wait_text(s, "Results vs base", SCR_TIMEOUT_MS);
    }
    if (screen == BENCH_EXPLAIN) {
        scr_send(s, ":explain MT_inner\r");
        scr_wait_text(s, "Explain MT_inner", SCR_TIMEOUT_MS);
    }
    scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
    /* skip what start-up and navigation logged */
    double skip_buf[4096];
    size_t skip = read_timing(timing, skip_buf, 4096);

    tt_scenario sc;
    tt_scenario_default(&sc);
    double v0 = tt_param_get(&sc, p);
    double *seen = calloc((size_t)keys, sizeof *seen);
    size_t nseen = 0;
    for (int k = 0; k < keys; k++) {
        bool up = k % 2 == 0;
        tt_param_set(&sc, p, up ? v0 + p->step : v0);
        double t0 = scr_now_ms();
        scr_send(s, up ? "+" : "-");
        /* the redraw is over when the output pauses for 30 ms */
        double last = scr_wait_redraw(s, 30, SCR_TIMEOUT_MS);
        if (last >= 0)
            seen[nseen++] = last - t0;
    }
    /* the last value must be on screen: the keys really changed it */
    char want[48];
    tt_param_format_number(p, tt_param_get(&sc, p), want, sizeof want);
    if (!scr_wait_text(s, want, SCR_TIMEOUT_MS))
        fprintf(stderr, "ui-bench: %s never showed %s\n", p->key, want);
    if (screen == BENCH_EXPLAIN) {
        scr_send(s, "\033");   /* q would only close the page */
        scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
    }
    scr_send(s, "q");
    if (scr_wait_text(s, "(y/n/c)", 3000))
        scr_send(s, "n");
    scr_wait_exit(s, SCR_TIMEOUT_MS, NULL);
    scr_close(s);

    double app[8192];
    size_t napp = read_timing(timing, app, 8192);
    double *mine = app + (skip < napp ? skip : napp);
    size_t nmine = napp > skip ? napp - skip : 0;
    double amed, amax, smed, smax;
    stats(mine, nmine, &amed, &amax);
    stats(seen, nseen, &smed, &smax);
    static const char *const what[BENCH_SCREENS] = { "main screen", "z (whole window)", "baseline",
                                                      "baseline+explain", "spreads+tornado", "spreads+band" };
    printf("ui-bench %3dx%-3d %-16s %d keys: app key_ms median %.2f max %.2f (%zu lines)   "
           "seen median %.2f max %.2f ms (%zu)  %s\n",
           cols, rows, what[screen], keys, amed, amax, nmine, smed, smax, nseen,
           nmine == 0 ? "NO TIMING LINES" : amax <= 16.0 ? "app max <= 16 ms: ok" : "app max over 16 ms");
    free(seen);
    scr_home_remove(home);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s TRACKTURN-BINARY [KEYS]\n", argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    int keys = argc > 2 ? atoi(argv[2]) : 50;
    if (keys < 2 || keys > 1000)
        keys = 50;
    int rc = 0;
    for (int screen = BENCH_PLAIN; screen < BENCH_SCREENS; screen++) {
        if (screen == BENCH_PLAIN || screen == BENCH_BASELINE || screen == BENCH_EXPLAIN)
            rc |= bench_size(argv[1], 24, 80, keys, (bench_screen)screen);
        rc |= bench_size(argv[1], 60, 200, keys, (bench_screen)screen);
    }
    return rc ? 1 : 0;
}
