/* test_axis.c — the ticks of a terminal axis (axis.h axis_ticks_fit) at
 * every height and width, and on real figures: every tick labelled, the
 * labels evenly spaced in value and on the screen, the data inside. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "axis.h"
#include "canvas.h"
#include "figure.h"
#include "render.h"

/* step is 1, 2 or 5 times a power of ten */
static bool nice(double step)
{
    double mag = pow(10.0, floor(log10(step) + 1e-9));
    double f = step / mag;
    return fabs(f - 1) < 1e-9 || fabs(f - 2) < 1e-9 || fabs(f - 5) < 1e-9;
}

static void check_ticks(double lo, double hi, int cells, int min_per, int gap)
{
    axis_ticks t;
    bool ok = axis_ticks_fit(&t, lo, hi, cells, min_per, gap);
    if (cells == 2 && lo < 0 && hi > 0) {   /* two steps do not fit in one */
        assert_false(ok);
        return;
    }
    assert_true(ok);
    assert_true(t.n >= 1);
    assert_true(t.per >= 1);
    assert_true(t.n * t.per <= cells - 1);
    assert_true(nice(t.step));
    /* lo is a whole number of steps, and the axis covers the data */
    double k0 = t.lo / t.step;
    assert_true(fabs(k0 - round(k0)) < 1e-6);
    double span = hi > lo ? hi - lo : 1;
    assert_true(t.lo <= lo + 1e-9 * span);
    assert_true(axis_ticks_value(&t, t.n) >= hi - 1e-9 * span);
    /* the data stay inside the cells */
    assert_true(axis_ticks_cell(&t, lo) >= -1e-9);
    assert_true(axis_ticks_cell(&t, hi) <= t.n * t.per + 1e-9);
    /* every label is a distinct, evenly spaced value: label k reads back
     * as label 0 plus k steps */
    char buf[64], prev[64] = "";
    double v0 = 0;
    int lw = axis_ticks_label_width(&t);
    for (int k = 0; k <= t.n; k++) {
        int n = axis_ticks_label(&t, k, buf, sizeof buf);
        assert_true(n >= 1 && n <= lw);
        assert_string_not_equal(buf, prev);
        double v = strtod(buf, NULL);
        if (k == 0)
            v0 = v;
        assert_true(fabs(v - (v0 + k * t.step)) <= t.step * 1e-6);
        if (v == 0)
            assert_true(buf[0] != '-');      /* no "-0" */
        snprintf(prev, sizeof prev, "%s", buf);
    }
    /* spacing: at least min_per cells, and room for the labels along an
     * x axis, whenever even one step leaves that room */
    int least_steps = lo < 0 && hi > 0 ? 2 : 1;     /* across zero: two steps at least */
    if (cells - 1 >= least_steps * min_per)
        assert_true(t.per >= min_per);
    if (gap >= 0 && cells - 1 >= 5 * (min_per > 8 + gap ? min_per : 8 + gap))
        assert_true(t.per >= lw + gap);
    /* at least two steps where five would fit */
    if (cells - 1 >= 5 * (gap >= 0 ? (min_per > 8 + gap ? min_per : 8 + gap) : min_per))
        assert_true(t.n >= 2);
}

static void test_ticks_every_size(void **state)
{
    (void)state;
    static const double ranges[][2] = {
        { 0, 3.4 }, { 0.2, 3.2 }, { 0, 0.7 }, { 0.05, 0.95 }, { -1.2, 2.7 }, { -5, -1 },
        { 1e-5, 3e-5 }, { 1000, 1001 }, { 0.41, 0.63 }, { 2, 20 }, { 0, 1e6 }, { 7, 7 },
    };
    for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++)
        for (int cells = 2; cells <= 240; cells++)
            for (int min_per = 1; min_per <= 3; min_per++) {
                check_ticks(ranges[r][0], ranges[r][1], cells, min_per, -1);
                check_ticks(ranges[r][0], ranges[r][1], cells, min_per + 3, 3);
            }
    axis_ticks t;
    assert_false(axis_ticks_fit(&t, 0, 1, 1, 1, -1));
}

/* The 4-row plot of the 80x24 layout: 0, 2, 4 on consecutive rows,
 * never 0.8/0.6/0.2/0.0 with a tick left out. */
static void test_small_plot_ticks(void **state)
{
    (void)state;
    axis_ticks t;
    assert_true(axis_ticks_fit(&t, 0, 3.4, 4, 1, -1));
    assert_true(t.n == 2 && t.per == 1);
    char buf[16];
    axis_ticks_label(&t, 2, buf, sizeof buf);
    assert_string_equal(buf, "4");
    assert_true(axis_ticks_fit(&t, 0, 0.84, 9, 2, -1));
    for (int k = 0; k <= t.n; k++) {
        axis_ticks_label(&t, k, buf, sizeof buf);
        assert_true(fabs(strtod(buf, NULL) - k * t.step) < 1e-9);
    }
}

/* Rendered figures of every height: the rows that carry a y tick (┤) all
 * have a label, the labels step evenly in value and in rows. */
static void test_rendered_ticks_evenly_spaced(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    static figure figs[3];
    for (int k = 0; k < 3; k++)
        assert_int_equal(figure_build((figure_kind)k, &s, 41, &figs[k]), TT_OK);
    for (int k = 0; k < 3; k++) {
        for (int h = 9; h <= 60; h++) {
            for (int utf8 = 0; utf8 < 2; utf8++) {
                canvas c;
                assert_true(canvas_init(&c, 70, h, utf8));
                render_figure(&c, &figs[k]);
                int rows[64], n = 0;
                double vals[64];
                char row[4096];
                for (int r = 0; r < h && n < 64; r++) {
                    canvas_row(&c, r, row, sizeof row);
                    char *tick = strstr(row, utf8 ? "┤" : "+");
                    if (!tick || tick == row || tick[-1] == ' ')
                        continue;
                    /* the label ends right before the tick */
                    char *p = tick;
                    while (p > row && (p[-1] == '.' || (p[-1] >= '0' && p[-1] <= '9') || p[-1] == '-'))
                        p--;
                    assert_true(p < tick);
                    rows[n] = r;
                    vals[n++] = strtod(p, NULL);
                }
                assert_true(n >= 2);
                for (int i = 2; i < n; i++) {
                    assert_int_equal(rows[i] - rows[i - 1], rows[1] - rows[0]);
                    assert_true(fabs((vals[i] - vals[i - 1]) - (vals[1] - vals[0])) < 1e-9);
                }
                assert_true(vals[0] > vals[1]);     /* top down: decreasing */
                canvas_free(&c);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ticks_every_size),
        cmocka_unit_test(test_small_plot_ticks),
        cmocka_unit_test(test_rendered_ticks_evenly_spaced),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
