/* test_figure.c — the plot curves (figure.c) against the core, and their
 * rendering on a canvas (render.c) without a terminal. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include <time.h>

#include "bulldoze.h"
#include "fieldcheck.h"
#include "figure.h"
#include "model.h"
#include "render.h"

static void assert_close(double got, double want, double rel)
{
    double tol = rel * fmax(1.0, fabs(want));
    if (!(fabs(got - want) <= tol)) {
        fail_msg("got %.12g, want %.12g (tolerance %.3g)", got, want, tol);
    }
}

static void test_kind_names(void **state)
{
    (void)state;
    for (int k = 0; k < FIGURE_KIND_COUNT; k++) {
        figure_kind back;
        assert_true(figure_kind_parse(figure_kind_name((figure_kind)k), &back));
        assert_int_equal(back, k);
    }
    assert_string_equal(figure_kind_name(FIGURE_SINKAGE), "sinkage");
    assert_false(figure_kind_parse("slips", NULL));
    assert_false(figure_kind_parse(NULL, NULL));
}

/* 19 points from 0.05 to 0.95: index 8 is sigma_o = 0.45, the default. */
static void test_slip_figure_default(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    figure f;
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 19, &f), TT_OK);
    assert_int_equal(f.kind, FIGURE_SLIP);
    assert_string_equal(f.x_key, "turn.slip_outer");
    assert_int_equal(f.nseries, 6);            /* M_o, M_i at three depths */
    assert_int_equal(f.series[0].n, 19);
    assert_close(f.series[0].x[0], 0.05, 1e-12);
    assert_close(f.series[0].x[18], 0.95, 1e-12);
    assert_close(f.series[0].x[8], 0.45, 1e-12);
    assert_non_null(strstr(f.series[0].label, "8 cm"));
    assert_non_null(strstr(f.series[2].label, "4 cm"));
    assert_non_null(strstr(f.series[4].label, "12 cm"));
    assert_int_equal(FIGURE_STYLE_TRACK(f.series[1].style), 1);
    assert_int_equal(FIGURE_STYLE_VARIANT(f.series[4].style), 2);

    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    /* markers: the operating point in kN*m */
    assert_int_equal(f.nmarkers, 2);
    assert_close(f.marker_x[0], 0.45, 1e-12);
    assert_close(f.marker_y[0], r.outer.M / 1000, 1e-12);
    assert_close(f.marker_y[1], r.inner.M / 1000, 1e-12);
    /* the curve passes through the operating point */
    assert_true(f.series[0].valid[8]);
    assert_close(f.series[0].y[8], r.outer.M / 1000, 1e-6);
    assert_close(f.series[1].y[8], r.inner.M / 1000, 1e-6);

    /* Figs. 8-9 trends: M_i > M_o, M_o falls with slip, deeper is larger */
    size_t nvalid = 0;
    for (size_t i = 0; i < 19; i++) {
        if (!f.series[0].valid[i])
            continue;
        nvalid++;
        assert_true(f.series[1].y[i] > f.series[0].y[i]);
        assert_true(f.series[4].y[i] > f.series[0].y[i]);
        assert_true(f.series[0].y[i] > f.series[2].y[i]);
        if (i > 0 && f.series[0].valid[i - 1])
            assert_true(f.series[0].y[i] < f.series[0].y[i - 1]);
    }
    assert_true(nvalid >= 17);
    /* the other depths differ by the bulldozing moment only (M_T does not depend on Z_0) */
    double L = s.vehicle.track_length;
    double md4 = tt_bulldoze_moment(tt_bulldoze_force(s.soil.unit_weight, s.soil.cohesion,
                                                      s.soil.friction_angle, 0.04), L);
    assert_close(f.series[2].y[8], (r.outer.MT + md4) / 1000, 1e-6);
    assert_true(f.y_min <= f.series[2].y[18] || !f.series[2].valid[18]);
    assert_true(f.y_max >= f.marker_y[1]);
}

static void test_pivot_symmetry(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_PIVOT;
    figure f;
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 10, &f), TT_OK);
    assert_non_null(strstr(f.x_label, "σ_i"));
    size_t nvalid = 0;
    for (size_t d = 0; d < 3; d++)
        for (size_t i = 0; i < 10; i++) {
            if (!f.series[2 * d].valid[i])
                continue;
            nvalid++;       /* (inner = outer here is the model's copy: not tested) */
            assert_true(f.series[2 * d + 1].valid[i]);
        }
    assert_int_equal(nvalid, 30);
}

/* 17 points from 0 to 16 cm: index 8 is Z_0 = 8 cm, the default. */
static void test_sinkage_figure(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    figure f;
    assert_int_equal(figure_build(FIGURE_SINKAGE, &s, 17, &f), TT_OK);
    assert_string_equal(f.x_key, "turn.sinkage");
    assert_int_equal(f.nseries, 3);
    assert_close(f.series[0].x[8], 8.0, 1e-9);          /* cm */
    assert_close(f.series[0].x[16], 16.0, 1e-9);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_close(f.series[0].y[8], r.outer.M / 1000, 1e-6);
    assert_close(f.series[1].y[8], r.inner.M / 1000, 1e-6);
    assert_close(f.series[2].y[8], r.outer.Md / 1000, 1e-6);
    /* no sinkage, no bulldozing: M = M_T */
    assert_true(f.series[2].valid[0]);
    assert_close(f.series[2].y[0], 0.0, 1e-12);
    assert_close(f.series[0].y[0], r.outer.MT / 1000, 1e-6);
    /* M grows with Z_0 (Figs. 8-9) */
    for (size_t i = 1; i < 17; i++)
        assert_true(f.series[0].y[i] > f.series[0].y[i - 1]);
    double md12 = tt_bulldoze_moment(tt_bulldoze_force(s.soil.unit_weight, s.soil.cohesion,
                                                       s.soil.friction_angle, 0.12),
                                     s.vehicle.track_length);
    assert_close(f.series[2].y[12], md12 / 1000, 1e-9);
    assert_int_equal(f.nmarkers, 3);
    assert_close(f.marker_x[0], 8.0, 1e-9);
}

static void test_torque_figure(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    figure f;
    assert_int_equal(figure_build(FIGURE_TORQUE, &s, 19, &f), TT_OK);
    assert_int_equal(f.nseries, 2);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    /* (21)-(22): T = r (M_o + M_i) / B, the same for both tracks */
    double T = s.vehicle.sprocket_radius * (r.outer.M + r.inner.M) / s.vehicle.tread;
    assert_close(f.series[0].y[8], T / 1000, 1e-6);
    assert_close(f.series[1].y[8], T / 1000, 1e-6);
    assert_close(f.marker_y[0], fabs(r.outer.T) / 1000, 1e-12);
}

static void test_points_clamped_and_invalid(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    figure f;
    assert_int_equal(figure_build(FIGURE_TORQUE, &s, 5000, &f), TT_OK);
    assert_int_equal(f.series[0].n, FIGURE_MAX_POINTS);
    assert_int_equal(figure_build(FIGURE_SINKAGE, &s, 0, &f), TT_OK);
    assert_int_equal(f.series[0].n, 2);

    s.vehicle.track_width = 2.0;       /* wider than the tread: invalid everywhere */
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 11, &f), TT_ERR_INVALID);
    assert_int_equal(f.nmarkers, 0);
    for (size_t i = 0; i < 11; i++)
        assert_false(f.series[0].valid[i]);
    assert_true(f.x_max > f.x_min);    /* a usable range even so */
    assert_true(f.y_max > f.y_min);
    assert_int_equal(figure_build(FIGURE_SLIP, NULL, 11, &f), TT_ERR_INVALID);
}

static bool canvas_contains(const canvas *c, const char *needle)
{
    char row[2048];
    for (int r = 0; r < c->h; r++) {
        canvas_row(c, r, row, sizeof row);
        if (strstr(row, needle))
            return true;
    }
    return false;
}

static bool canvas_all_ascii(const canvas *c)
{
    char row[2048];
    for (int r = 0; r < c->h; r++) {
        canvas_row(c, r, row, sizeof row);
        for (const unsigned char *p = (const unsigned char *)row; *p; p++)
            if (*p >= 0x80)
                return false;
    }
    return true;
}

static void test_render_figure(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    figure f;
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 101, &f), TT_OK);
    canvas c;
    assert_true(canvas_init(&c, 60, 18, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Turning resistance M vs slip (brake turn)"));
    assert_true(canvas_contains(&c, "kN·m"));
    assert_true(canvas_contains(&c, "slip ratio σ_o"));
    assert_true(canvas_contains(&c, "╋"));             /* operating point */
    assert_true(canvas_contains(&c, "└"));             /* axes */
    assert_true(canvas_contains(&c, "■M_o 8 cm  □M_i 8 cm")); /* legend, compact at this size */
    assert_true(canvas_contains(&c, "0.4"));           /* a nice x tick */
    /* some braille dots were drawn */
    int braille = 0;
    for (size_t i = 0; i < (size_t)(c.w * c.h); i++)
        braille += c.dots[i] != 0 && c.text[i] == 0;
    assert_true(braille > 40);
    canvas_free(&c);

    assert_true(canvas_init(&c, 60, 18, false));
    render_figure(&c, &f);
    assert_true(canvas_all_ascii(&c));
    assert_true(canvas_contains(&c, "slip ratio sigma_o"));
    assert_true(canvas_contains(&c, "kN*m"));
    canvas_free(&c);

    /* a small plot: title and unit on one row, compact legend with the
     * other depths, each series by its own mark */
    assert_true(canvas_init(&c, 38, 13, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Turning resistance M vs slip (kN·m)"));
    assert_true(canvas_contains(&c, "■M_o 8 cm  □M_i 8 cm  ▲M_o 4 cm"));
    assert_true(canvas_contains(&c, "○M_i 12 cm"));
    canvas_free(&c);

    /* a very small plot (the 80x24 layout): the current depth only, in the
     * curves and in the legend */
    assert_true(canvas_init(&c, 38, 9, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Turning resistance M vs slip (kN·m)"));
    assert_true(canvas_contains(&c, "■M_o  □M_i  Z0 = 8 cm  ╋now"));
    assert_false(canvas_contains(&c, "12 cm"));
    assert_false(canvas_contains(&c, "▲"));
    /* y ticks never share a row: 0, 2, 4 on a 4-row plot */
    assert_true(canvas_contains(&c, "4┤"));
    assert_true(canvas_contains(&c, "2┤"));
    assert_false(canvas_contains(&c, "3┤"));
    canvas_free(&c);

    /* too small: a notice, no crash */
    assert_true(canvas_init(&c, 12, 3, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "(enlarge"));
    canvas_free(&c);
}

static void test_render_topview(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    canvas c;
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, TOPVIEW_SHEAR);
    assert_true(canvas_contains(&c, "Top view, left turn"));
    assert_true(canvas_contains(&c, "inner"));
    assert_true(canvas_contains(&c, "outer"));
    assert_true(canvas_contains(&c, "+O"));            /* turning centre, on screen at R_s = 0.8 m */
    assert_true(canvas_contains(&c, "+O turning centre"));   /* the legend names the mark as drawn */
    /* the locked inner track is fully mobilised over most of its patch */
    assert_true(canvas_contains(&c, "█████"));
    canvas_free(&c);

    /* a right turn is the mirror image: O right of the vehicle */
    s.turn.direction = TT_DIR_RIGHT;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, false));
    render_topview(&c, &s, &r, TOPVIEW_SHEAR);
    assert_true(canvas_all_ascii(&c));
    assert_true(canvas_contains(&c, "O+"));
    assert_true(canvas_contains(&c, "O+ turning centre"));
    assert_true(canvas_contains(&c, "right turn"));
    canvas_free(&c);

    r.status = TT_ERR_INVALID;
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, TOPVIEW_SHEAR);
    assert_true(canvas_contains(&c, "no valid operating point"));
    canvas_free(&c);
}

/* cells of the top view's drawing shaded with glyph cp (the title row
 * and the two legend rows, which show the shades, not counted) */
static int count_glyph(const canvas *c, uint32_t cp)
{
    int n = 0;
    for (int i = c->w; i < c->w * (c->h - 3); i++)   /* not the title, nor the legend (2-3 rows) */
        n += c->text[i] == cp;
    return n;
}

/* The top view of the ground pressure (docs/model.md §12): uniform is one
 * shade at the full scale; a load ahead darkens the fronts; a lifted rear
 * is left blank. */
static void test_render_pressure_view(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    canvas c;
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, TOPVIEW_PRESSURE);
    assert_true(canvas_contains(&c, "ground pressure p(x, y)"));
    assert_true(canvas_contains(&c, "p_max 24.7 kPa"));
    assert_true(canvas_contains(&c, "uniform, W/(2 b L) on each track (the paper)"));
    assert_true(canvas_contains(&c, "C vehicle centre   +O turning centre   ↑ heading"));
    const int full = count_glyph(&c, 0x2588);
    assert_true(full > 20 && count_glyph(&c, 0x2591) == 0 && count_glyph(&c, 0x2593) == 0);
    canvas_free(&c);
    /* a narrow panel's short title still says which top view it is */
    assert_true(canvas_init(&c, 38, 10, true));
    render_topview(&c, &s, &r, TOPVIEW_PRESSURE);
    char row0[256];
    canvas_row(&c, 0, row0, sizeof row0);
    assert_non_null(strstr(row0, "Pressure"));
    canvas_free(&c);

    s.model.pressure = TT_PRESSURE_LINEAR;
    s.vehicle.cg_offset = 0.1;                 /* full contact, heavier at the front */
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, TOPVIEW_PRESSURE);
    assert_true(canvas_contains(&c, "linear from the load moment"));
    const int shaded = count_glyph(&c, 0x2588) + count_glyph(&c, 0x2593) + count_glyph(&c, 0x2592) +
                       count_glyph(&c, 0x2591);
    assert_true(count_glyph(&c, 0x2588) > 0 && count_glyph(&c, 0x2588) < full);
    canvas_free(&c);

    s.vehicle.cg_offset = 0.45;                /* the rear 40 % lifted */
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, false));
    render_topview(&c, &s, &r, TOPVIEW_PRESSURE);
    assert_true(canvas_all_ascii(&c));
    const int lifted = count_glyph(&c, '@') + count_glyph(&c, '#') + count_glyph(&c, ':') + count_glyph(&c, '.');
    assert_true(lifted < 0.75 * shaded && lifted > 0.4 * shaded);
    canvas_free(&c);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static bool series_finite(const figure *f)
{
    size_t valid = 0;
    for (size_t k = 0; k < f->nseries; k++)
        for (size_t i = 0; i < f->series[k].n; i++)
            if (f->series[k].valid[i]) {
                if (!isfinite(f->series[k].x[i]) || !isfinite(f->series[k].y[i]))
                    return false;
                valid++;
            }
    return valid > 0;
}

/* Predicted kinematics (E4): the markers are the predicted result; the
 * predicted curves themselves (the equilibrium over the sinkage, solid,
 * labelled E4) pass through the predicted point; the paper's model at
 * imposed kinematics through it is there for comparison (dashed); the
 * note says which is which. */
static void test_predicted_figures(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    const int modes[3] = { TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL };
    for (int m = 0; m < 3; m++) {
        tt_scenario_default(&s);
        s.turn.mode = modes[m];
        if (modes[m] == TT_MODE_GENERAL) {
            s.turn.sprocket_speed_inner = 0.3 * s.turn.sprocket_speed_outer;
            s.turn.skid_inner = 0.3;
        }
        s.model.kinematics = TT_KIN_PREDICTED;
        tt_result r;
        tt_status st = tt_evaluate(&s, &r);
        if (st != TT_OK && st != TT_ERR_ACCURACY) {
            print_message("mode %d: no predicted solution (%s), skipped\n", m, tt_strerror(st));
            continue;
        }
        assert_true(r.predicted);
        for (int k = 0; k < 3; k++) {
            figure f;
            assert_int_equal(figure_build((figure_kind)k, &s, 41, &f), TT_OK);
            assert_true(series_finite(&f));
            assert_non_null(strstr(f.note, "paper's model at imposed slip"));
            assert_non_null(strstr(f.note, "predicted (E4)"));
            /* the last two series are the E4 curves, solid; the rest dashed */
            assert_true(f.nseries >= 4);
            const figure_series *eo = &f.series[f.nseries - 2], *ei = &f.series[f.nseries - 1];
            assert_non_null(strstr(eo->label, "predicted (E4)"));
            assert_non_null(strstr(ei->label, "predicted (E4)"));
            assert_int_equal(FIGURE_STYLE_VARIANT(eo->style), 0);
            for (size_t q = 0; q + 2 < f.nseries; q++)
                if (FIGURE_STYLE_TRACK(f.series[q].style) != 2)
                    assert_int_equal(FIGURE_STYLE_VARIANT(f.series[q].style), 1);
            /* the current depth is the middle point of the E4 curves: the
             * predicted point itself */
            const size_t mid = eo->n / 2;
            assert_true(eo->valid[mid] && ei->valid[mid]);
            assert_close(eo->x[mid], f.marker_x[0], 1e-6);
            assert_close(eo->y[mid], f.marker_y[0], 1e-6);
            assert_close(ei->y[mid], f.marker_y[1], 1e-6);
            size_t valid_points = 0;
            for (size_t i = 0; i < eo->n; i++)
                valid_points += eo->valid[i];
            assert_true(valid_points >= 3);
            assert_string_equal(f.marker_label, "predicted (E4)");
            assert_true(f.nmarkers >= 2);
            if (k == FIGURE_SINKAGE) {
                assert_close(f.marker_x[0], r.outer.sinkage * 1e2, 1e-12);
                assert_close(f.marker_y[0], r.outer.M * 1e-3, 1e-12);
                assert_close(f.marker_y[1], r.inner.M * 1e-3, 1e-12);
            } else {
                assert_close(f.marker_x[0], r.outer.slip, 1e-12);
                assert_close(f.marker_x[1], r.outer.slip, 1e-12);
                double yo = k == FIGURE_TORQUE ? fabs(r.outer.T) : r.outer.M;
                double yi = k == FIGURE_TORQUE ? fabs(r.inner.T) : r.inner.M;
                assert_close(f.marker_y[0], yo * 1e-3, 1e-12);
                assert_close(f.marker_y[1], yi * 1e-3, 1e-12);
            }
            /* the markers sit inside the curves' data range */
            assert_true(f.marker_x[0] >= f.x_min && f.marker_x[0] <= f.x_max);
            /* the imposed curves are the comparison, drawn on a very small
             * plot too (the 80x24 layout), the E4 ones first in its legend */
            for (size_t q = 0; q + 2 < f.nseries; q++)
                assert_true(f.series[q].comparison == (FIGURE_STYLE_TRACK(f.series[q].style) != 2));
            if (k != FIGURE_SINKAGE) {
                canvas c;
                assert_true(canvas_init(&c, 38, 9, true));
                render_figure(&c, &f);
                assert_true(canvas_contains(&c, "▲") && canvas_contains(&c, "△"));
                char row[512];
                canvas_row(&c, c.h - 1, row, sizeof row);
                assert_non_null(strstr(row, "predicted (E4)"));
                assert_null(strstr(row, "imposed"));
                canvas_free(&c);
            }
        }
    }

    /* cost */
    tt_scenario_default(&s);
    figure f;
    double t0 = now_ms();
    for (int k = 0; k < 3; k++)
        assert_int_equal(figure_build((figure_kind)k, &s, 101, &f), TT_OK);
    double t_imp = now_ms() - t0;
    s.model.kinematics = TT_KIN_PREDICTED;
    t0 = now_ms();
    for (int k = 0; k < 3; k++)
        assert_int_equal(figure_build((figure_kind)k, &s, 101, &f), TT_OK);
    double t_pred = now_ms() - t0;
    tt_result cur;
    tt_evaluate(&s, &cur);
    t0 = now_ms();
    for (int k = 0; k < 3; k++)
        assert_int_equal(figure_build_with((figure_kind)k, &s, &cur, NULL, 101, &f), TT_OK);
    double t_with = now_ms() - t0;
    /* timings are printed, not asserted (make bench is where speed is
     * measured): the E4 curves cost 20 predicted points per figure */
    print_message("3 figures x 101 points: imposed %.1f ms, predicted %.1f ms "
                  "(figure_build_with the predicted result: %.1f ms)\n", t_imp, t_pred, t_with);
    assert_int_equal(figure_build_with(FIGURE_SLIP, &s, NULL, NULL, 11, &f), TT_ERR_INVALID);

    /* and it renders with the note in the legend */
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 101, &f), TT_OK);
    canvas c;
    assert_true(canvas_init(&c, 100, 24, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "paper's model at imposed slip"));
    assert_true(canvas_contains(&c, "predicted (E4)"));
    canvas_free(&c);
}

/* The field-check figure: one point per run and track, the 1:1 line. */
static void test_fieldcheck_figure(void **state)
{
    (void)state;
    tt_fieldcheck_data d;
    char err[256];
    const char *path = getenv("TT_FIELD_EXAMPLE");
    if (!path)
        path = "tests/data/field-example.csv";
    assert_int_equal(tt_fieldcheck_load(path, &d, err, sizeof err), TT_OK);
    assert_true(d.nruns > 0);
    tt_scenario base;
    tt_scenario_default(&base);
    tt_fieldcheck_prediction pred[TT_FIELDCHECK_MAX_RUNS > 200 ? 200 : TT_FIELDCHECK_MAX_RUNS];
    assert_true(d.nruns <= 200);
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict(&d, &base, pred, &sum);
    figure f;
    assert_int_equal(figure_build_fieldcheck(&d, pred, &sum, &f), TT_OK);
    assert_int_equal(f.kind, FIGURE_FIELD);
    assert_int_equal(f.nseries, 3);
    assert_int_equal(f.series[0].n, d.nruns);
    assert_int_equal(f.series[1].n, d.nruns);
    assert_true(f.series[0].points_only && f.series[1].points_only);
    assert_false(f.series[2].points_only);
    size_t no = 0, ni = 0;
    for (size_t i = 0; i < d.nruns; i++) {
        if (f.series[0].valid[i]) {
            no++;
            assert_close(f.series[0].x[i], fabs(d.runs[i].T_outer) * 1e-3, 1e-12);
            assert_close(f.series[0].y[i], pred[i].T_outer * 1e-3, 1e-12);
        }
        if (f.series[1].valid[i]) {
            ni++;
            assert_close(f.series[1].y[i], pred[i].T_inner * 1e-3, 1e-12);
        }
    }
    assert_int_equal(no, sum.n_outer);
    assert_int_equal(ni, sum.n_inner);
    assert_non_null(strstr(f.series[0].label, "MAPE"));
    /* the 1:1 line covers every point */
    assert_close(f.series[2].x[0], f.series[2].y[0], 0);
    assert_close(f.series[2].x[1], f.series[2].y[1], 0);
    for (size_t k = 0; k < 2; k++)
        for (size_t i = 0; i < d.nruns; i++)
            if (f.series[k].valid[i]) {
                assert_true(f.series[k].x[i] <= f.series[2].x[1] && f.series[k].y[i] <= f.series[2].x[1]);
                assert_true(f.series[k].x[i] >= f.series[2].x[0] && f.series[k].y[i] >= f.series[2].x[0]);
            }

    canvas c;
    assert_true(canvas_init(&c, 80, 24, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Predicted vs measured torque"));
    assert_true(canvas_contains(&c, "1:1"));
    assert_true(canvas_contains(&c, "■ T_o outer"));
    assert_true(canvas_contains(&c, "□ T_i inner"));
    assert_true(canvas_contains(&c, "╱ 1:1"));
    canvas_free(&c);
    assert_true(canvas_init(&c, 80, 24, false));
    render_figure(&c, &f);
    assert_true(canvas_all_ascii(&c));
    canvas_free(&c);

    assert_int_equal(figure_build_fieldcheck(NULL, pred, &sum, &f), TT_ERR_INVALID);
    assert_int_equal(figure_build(FIGURE_FIELD, &base, 11, &f), TT_ERR_INVALID);
    tt_fieldcheck_free(&d);
}


/* The legend's rows of a rendered figure: those below the x axis label. */
static int legend_first_row(const canvas *c)
{
    char row[4096];
    for (int r = c->h - 1; r >= 0; r--) {
        canvas_row(c, r, row, sizeof row);
        if (strstr(row, "slip ratio") || strstr(row, "sinkage Z0") || strstr(row, "measured |T|"))
            return r + 1;
    }
    return c->h;
}

/* The rows of the plot area: from the first axis row down to the one
 * above the corner └ (ASCII +). */
static int axis_corner_row(const canvas *c)
{
    for (int r = 0; r < c->h; r++) {
        char cell[5];
        for (int col = 0; col < 8 && col < c->w; col++) {
            canvas_cell(c, col, r, cell, NULL);
            if (strcmp(cell, c->utf8 ? "└" : "+") == 0 && col + 1 < c->w) {
                char next[5];
                canvas_cell(c, col + 1, r, next, NULL);
                if (strcmp(next, c->utf8 ? "┬" : "+") == 0 || strcmp(next, c->utf8 ? "─" : "-") == 0)
                    return r;
            }
        }
    }
    return -1;
}

/* Every glyph in front of a legend entry appears in the plot area: each
 * series is drawn with the mark its legend shows. */
static void check_legend_glyphs_on_curves(const figure *f, int w, int h, bool utf8)
{
    canvas c;
    assert_true(canvas_init(&c, w, h, utf8));
    render_figure(&c, f);
    int lr = legend_first_row(&c), corner = axis_corner_row(&c);
    assert_true(corner > 0 && lr > corner);
    size_t checked = 0;
    for (int r = lr; r < h; r++) {
        for (int col = 0; col + 1 < w; col++) {
            char g[5], next[5];
            canvas_cell(&c, col, r, g, NULL);
            canvas_cell(&c, col + 1, r, next, NULL);
            /* an entry starts the row or follows two blanks: a mark, then
             * (after a blank, or a twin mark) the quantity "M_o", "T_i" */
            if (col >= 2) {
                char p1[5], p2[5];
                canvas_cell(&c, col - 1, r, p1, NULL);
                canvas_cell(&c, col - 2, r, p2, NULL);
                if (strcmp(p1, " ") != 0 || strcmp(p2, " ") != 0)
                    continue;
            } else if (col == 1) {
                continue;
            }
            int k = col + 1;
            bool twin = strcmp(next, " ") != 0 && ((next[0] & 0x80) || strchr("#%&$Xox=~^*/", next[0]));
            if (strcmp(next, " ") == 0 || twin)
                k++;
            char a[5], b[5];
            canvas_cell(&c, k, r, a, NULL);
            if (twin && strcmp(a, " ") == 0)
                k++;
            canvas_cell(&c, k, r, a, NULL);
            canvas_cell(&c, k + 1, r, b, NULL);
            bool quantity = (a[0] == 'M' || a[0] == 'T') && b[0] == '_';
            if (!quantity || strcmp(g, " ") == 0)
                continue;
            if (!(g[0] & 0x80) && !strchr("#%&$Xox=~^*/", g[0]))
                continue;
            /* the mark (and a twin's) in the plot area, at least twice */
            for (int m = 0; m < (twin ? 2 : 1); m++) {
                const char *mark = m ? next : g;
                int seen = 0;
                for (int pr = 1; pr < corner; pr++)
                    for (int pc = 0; pc < w; pc++) {
                        char cell[5];
                        canvas_cell(&c, pc, pr, cell, NULL);
                        seen += strcmp(cell, mark) == 0;
                    }
                if (seen < 2)
                    print_message("mark '%s' of a legend entry (row %d) is drawn %d times in the plot\n", mark,
                                  r, seen);
                assert_true(seen >= 2);
                checked++;
            }
        }
    }
    if (checked < 2)
        print_message("%dx%d %s: %zu legend marks found\n", w, h, utf8 ? "UTF-8" : "ASCII", checked);
    assert_true(checked >= 2);
    canvas_free(&c);
}

static void test_legend_glyph_is_curve_glyph(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    static figure f;
    for (int k = 0; k < 3; k++) {
        assert_int_equal(figure_build((figure_kind)k, &s, 81, &f), TT_OK);
        for (int utf8 = 0; utf8 < 2; utf8++) {
            check_legend_glyphs_on_curves(&f, 80, 23, utf8);    /* 'z' at 80x24 */
            check_legend_glyphs_on_curves(&f, 120, 40, utf8);
            check_legend_glyphs_on_curves(&f, 38, 13, utf8);    /* the 80x24 panel, compact legend */
        }
    }
    /* every series of a figure has its own mark */
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 41, &f), TT_OK);
    for (int utf8 = 0; utf8 < 2; utf8++)
        for (size_t a = 0; a < f.nseries; a++)
            for (size_t b = a + 1; b < f.nseries; b++)
                assert_true(render_mark_glyph(f.series[a].style, utf8) != render_mark_glyph(f.series[b].style, utf8));
}

/* T_o = T_i in a brake turn: the second curve is marked as coinciding,
 * and the legend says so rather than hiding one under the other. */
static void test_coincident_curves_legend(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    static figure f;
    assert_int_equal(figure_build(FIGURE_TORQUE, &s, 41, &f), TT_OK);
    assert_false(f.series[0].coincident);
    assert_true(f.series[1].coincident);
    assert_int_equal(f.series[1].same_as, 0);
    canvas c;
    assert_true(canvas_init(&c, 80, 23, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "■□ T_o outer = T_i inner (coincide)"));
    canvas_free(&c);
    assert_true(canvas_init(&c, 38, 9, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "■□T_o = T_i"));
    canvas_free(&c);
    assert_true(canvas_init(&c, 80, 23, false));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "#o T_o outer = T_i inner (coincide)"));
    canvas_free(&c);
    /* curves that differ are not merged */
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 41, &f), TT_OK);
    for (size_t k = 0; k < f.nseries; k++)
        assert_false(f.series[k].coincident);
    /* a pivot turn: M_o = M_i at every depth, the depth said once */
    s.turn.mode = TT_MODE_PIVOT;
    assert_int_equal(figure_build(FIGURE_SLIP, &s, 21, &f), TT_OK);
    for (size_t k = 1; k < f.nseries; k += 2) {
        assert_true(f.series[k].coincident);
        assert_int_equal(f.series[k].same_as, k - 1);
    }
    assert_true(canvas_init(&c, 120, 40, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "■□ M_o = M_i, Z0 = 8 cm (coincide)"));
    assert_true(canvas_contains(&c, "▲△ M_o = M_i, Z0 = 4 cm (coincide)"));
    canvas_free(&c);
}

/* The user's own depths: each curve is computed at the depth its label
 * names, the first one too (it is not the current depth), against an
 * independent evaluation of the scenario at that depth and slip. */
static void test_user_depths_are_their_own(void **state)
{
    (void)state;
    static const double lists[][3] = { { 0.05, 0.10, 0.15 }, { 0.10, 0.05, 0 }, { 0.12, 0.04, 0 } };
    static const size_t counts[] = { 3, 2, 2 };
    for (size_t l = 0; l < 3; l++) {
        tt_scenario s;
        tt_scenario_default(&s);
        figure_options o = { 0 };
        o.ndepths = counts[l];
        for (size_t k = 0; k < counts[l]; k++)
            o.depth[k] = lists[l][k];
        static figure f;
        tt_result cur;
        assert_int_equal(tt_evaluate(&s, &cur), TT_OK);
        assert_int_equal(figure_build_with(FIGURE_SLIP, &s, &cur, &o, 21, &f), TT_OK);
        assert_int_equal(f.nseries, 2 * counts[l]);
        for (size_t d = 0; d < counts[l]; d++) {
            const figure_series *so = &f.series[2 * d], *si = &f.series[2 * d + 1];
            const size_t i = 8;                          /* some slip of the sweep */
            assert_true(so->valid[i]);
            tt_scenario at = s;
            at.turn.slip_outer = so->x[i];
            at.turn.sinkage = lists[l][d];
            tt_result r;
            assert_int_equal(tt_evaluate(&at, &r), TT_OK);
            assert_close(so->y[i], r.outer.M * 1e-3, 1e-6 * fabs(r.outer.M * 1e-3));
            assert_close(si->y[i], r.inner.M * 1e-3, 1e-6 * fabs(r.inner.M * 1e-3));
            char want[32];
            snprintf(want, sizeof want, "Z0 = %.3g cm", lists[l][d] * 100.0);
            assert_non_null(strstr(so->label, want));
        }
    }
}

static void spec_error(const char *words, const char *message)
{
    figure_kind k = FIGURE_SLIP;
    bool given = false;
    figure_options o = { 0 }, before;
    o.ndepths = 1;
    o.depth[0] = 0.07;
    before = o;
    char err[512] = "", unused[256];
    assert_true(figure_spec_parse(words, &k, &given, &o, unused, sizeof unused, err, sizeof err) != TT_OK);
    if (strcmp(err, message) != 0)
        print_message("plot words '%s':\n  got  '%s'\n  want '%s'\n", words, err, message);
    assert_string_equal(err, message);
    assert_memory_equal(&o, &before, sizeof o);          /* unchanged on error */
}

static void test_plot_spec_parse(void **state)
{
    (void)state;
    figure_kind k = FIGURE_TORQUE;
    bool given = true;
    figure_options o = { 0 };
    char err[512], unused[256];
    assert_int_equal(figure_spec_parse("slip Z0=5cm,10cm,15cm sigma=0.1:0.8", &k, &given, &o, unused,
                                       sizeof unused, err, sizeof err), TT_OK);
    assert_int_equal(k, FIGURE_SLIP);
    assert_true(given);
    assert_int_equal(o.ndepths, 3);
    assert_close(o.depth[0], 0.05, 1e-12);
    assert_close(o.depth[2], 0.15, 1e-12);
    assert_true(o.slip_given);
    assert_close(o.slip_from, 0.1, 1e-12);
    assert_close(o.slip_to, 0.8, 1e-12);
    assert_string_equal(unused, "");
    char d[128];
    figure_options_describe(FIGURE_SLIP, &o, d, sizeof d);
    assert_string_equal(d, "Z0 = 5, 10, 15 cm; σ_o 0.1 to 0.8");
    /* no kind: the current one stays; the sinkage range; units */
    k = FIGURE_SINKAGE;
    assert_int_equal(figure_spec_parse("Z0=20mm:0.3m", &k, &given, &o, unused, sizeof unused, err, sizeof err), TT_OK);
    assert_false(given);
    assert_int_equal(k, FIGURE_SINKAGE);
    assert_true(o.sinkage_given);
    assert_close(o.sinkage_from, 0.02, 1e-12);
    assert_close(o.sinkage_to, 0.3, 1e-12);
    assert_int_equal(o.ndepths, 3);                      /* the slip plot's depths kept */
    /* options another plot uses are kept, and said not to act */
    k = FIGURE_TORQUE;
    assert_int_equal(figure_spec_parse("torque Z0=4cm,6cm", &k, &given, &o, unused, sizeof unused, err, sizeof err),
                     TT_OK);
    assert_string_equal(unused, "Z0=LIST does not act on the torque plot (it sets the slip plot's sinkages)");
    assert_int_equal(o.ndepths, 2);
    assert_int_equal(figure_spec_parse("top sigma=0.2:0.4", &k, &given, &o, unused, sizeof unused, err, sizeof err),
                     TT_OK);
    assert_int_equal(k, FIGURE_TOP);
    assert_string_equal(unused, "sigma does not act on the top plot (it sets the slip range of the slip and "
                                "torque plots)");
    /* back to the defaults */
    k = FIGURE_SLIP;
    assert_int_equal(figure_spec_parse("Z0=default sigma=default", &k, &given, &o, unused, sizeof unused, err,
                                       sizeof err), TT_OK);
    assert_int_equal(o.ndepths, 0);
    assert_false(o.slip_given);
    figure_options_describe(FIGURE_SLIP, &o, d, sizeof d);
    assert_string_equal(d, "defaults");

    /* refusals, byte for byte */
    spec_error("slip Z0=", "Z0=: an empty sinkage in the list; e.g. Z0=5cm,10cm,15cm");
    spec_error("slip Z0=abc", "Z0=abc: 'abc' is not a number");
    spec_error("slip Z0=5", "Z0=5: '5' is 500 cm, outside the allowed 0 ≤ Z_0 ≤ 200 cm "
                            "(a bare number is metres: write 5cm)");
    spec_error("slip Z0=5kg", "Z0=5kg: unknown unit 'kg' for a length; use m, mm, cm, km, in or ft");
    spec_error("slip Z0=-2cm", "Z0=-2cm: '-2cm' is -2 cm, outside the allowed 0 ≤ Z_0 ≤ 200 cm "
                               "(a bare number is metres: write 5cm)");
    spec_error("slip Z0=5cm,,6cm", "Z0=5cm,,6cm: an empty sinkage in the list; e.g. Z0=5cm,10cm,15cm");
    spec_error("slip Z0=5cm,5cm", "Z0=5cm,5cm: the sinkage '5cm' is given twice");
    spec_error("slip Z0=1cm,2cm,3cm,4cm,5cm,6cm", "Z0=1cm,2cm,3cm,4cm,5cm,6cm: 6 sinkages given; the slip plot "
                                                  "draws at most 5");
    spec_error("slip Z0=2cm:8cm", "Z0=2cm:8cm: the slip plot takes a list of sinkages, e.g. Z0=5cm,10cm,15cm "
                                  "(a range FROM:TO is the sinkage plot's)");
    spec_error("sinkage Z0=2cm", "Z0=2cm: the sinkage plot takes a range, e.g. Z0=0cm:20cm "
                                 "(a list is the slip plot's sinkages)");
    spec_error("sinkage Z0=8cm:2cm", "Z0=8cm:2cm: the range must run upwards (FROM below TO), e.g. Z0=0cm:20cm");
    spec_error("sigma=0.8:0.1", "sigma=0.8:0.1: the range must run upwards (FROM below TO), e.g. sigma=0.1:0.8");
    spec_error("sigma=0.1:1", "sigma=0.1:1: '1' is 1, outside the allowed 0 ≤ σ_o < 1");
    spec_error("sigma=0.1:1.5", "sigma=0.1:1.5: '1.5' is 1.5, outside the allowed 0 ≤ σ_o < 1");
    spec_error("sigma=0.5", "sigma=0.5: expected a range FROM:TO, e.g. sigma=0.1:0.8");
    spec_error("sigma=0.1:0.2:0.3", "sigma=0.1:0.2:0.3: expected a range FROM:TO, e.g. sigma=0.1:0.8");
    spec_error("slip foo=1", "'foo=1': unknown plot option 'foo'; allowed Z0=LIST (slip plot, e.g. "
                             "Z0=5cm,10cm,15cm), Z0=FROM:TO (sinkage plot), sigma=FROM:TO (slip and torque plots)");
    spec_error("slips", "'slips': unknown plot; a plot is slip, sinkage, torque, field or top, then "
                        "Z0=LIST (slip), Z0=FROM:TO (sinkage), sigma=FROM:TO (slip, torque)");
    spec_error("slip Z0=\033[2J", "the plot specification holds a control character at byte 9; a plot is slip, "
                                 "sinkage, torque, field or top, then Z0=..., sigma=...");
    spec_error("slip Z0=\xff", "the plot specification holds invalid UTF-8 at byte 9; a plot is slip, sinkage, "
                              "torque, field or top, then Z0=..., sigma=...");
    spec_error("slip Z0=1e999", "Z0=1e999: '1e999' is too large to be a number here");
    spec_error("sigma=nan:0.5", "sigma=nan:0.5: 'nan' is not a finite number");
    spec_error("slip torque", "'torque': expected NAME=VALUE; a plot is slip, sinkage, torque, field or top, then "
                              "Z0=LIST (slip), Z0=FROM:TO (sinkage), sigma=FROM:TO (slip, torque)");
}

/* The user's sinkages and ranges reach the curves. */
static void test_user_options_in_figure(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    figure_options o = { 0 };
    o.ndepths = 4;
    o.depth[0] = 0.05; o.depth[1] = 0.10; o.depth[2] = 0.15; o.depth[3] = 0.0;
    o.slip_given = true;
    o.slip_from = 0.1;
    o.slip_to = 0.8;
    static figure f;
    assert_int_equal(figure_build_with(FIGURE_SLIP, &s, &r, &o, 15, &f), TT_OK);
    assert_int_equal(f.nseries, 8);
    assert_string_equal(f.series[0].label, "M_o, Z0 = 5 cm");
    assert_string_equal(f.series[3].label, "M_i, Z0 = 10 cm");
    assert_string_equal(f.series[6].label, "M_o, Z0 = 0 cm");
    assert_close(f.series[0].x[0], 0.1, 1e-12);
    assert_close(f.series[0].x[14], 0.8, 1e-12);
    /* the depth enters only the bulldozing moment: M(Z) - M_T = M_d(Z),
     * and no sinkage means no bulldozing */
    tt_scenario sz = s;
    sz.turn.slip_outer = f.series[0].x[7];
    sz.turn.sinkage = 0.0;
    tt_result r0;
    assert_int_equal(tt_evaluate(&sz, &r0), TT_OK);
    assert_close(f.series[6].y[7], r0.outer.MT / 1000, 1e-6);
    sz.turn.sinkage = 0.15;
    tt_result r15;
    assert_int_equal(tt_evaluate(&sz, &r15), TT_OK);
    assert_close(f.series[4].y[7], r15.outer.M / 1000, 1e-6);
    assert_close(f.series[5].y[7], r15.inner.M / 1000, 1e-6);
    /* the operating point (Z0 = 8 cm) is on none of these curves: the legend says where it is */
    assert_string_equal(f.marker_label, "operating point, Z0 = 8 cm");
    /* the sinkage plot's range */
    o.sinkage_given = true;
    o.sinkage_from = 0.02;
    o.sinkage_to = 0.2;
    assert_int_equal(figure_build_with(FIGURE_SINKAGE, &s, &r, &o, 10, &f), TT_OK);
    assert_close(f.series[0].x[0], 2.0, 1e-12);
    assert_close(f.series[0].x[9], 20.0, 1e-12);
    /* torque: the slip range */
    assert_int_equal(figure_build_with(FIGURE_TORQUE, &s, &r, &o, 8, &f), TT_OK);
    assert_close(f.series[0].x[0], 0.1, 1e-12);
    assert_close(f.series[0].x[7], 0.8, 1e-12);
    /* five depths: ten curves, every one drawn with its own mark */
    o.ndepths = 5;
    o.depth[4] = 0.2;
    assert_int_equal(figure_build_with(FIGURE_SLIP, &s, &r, &o, 41, &f), TT_OK);
    assert_int_equal(f.nseries, 10);
    check_legend_glyphs_on_curves(&f, 120, 40, true);
    check_legend_glyphs_on_curves(&f, 120, 40, false);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kind_names),
        cmocka_unit_test(test_slip_figure_default),
        cmocka_unit_test(test_pivot_symmetry),
        cmocka_unit_test(test_sinkage_figure),
        cmocka_unit_test(test_torque_figure),
        cmocka_unit_test(test_points_clamped_and_invalid),
        cmocka_unit_test(test_render_figure),
        cmocka_unit_test(test_render_topview),
        cmocka_unit_test(test_render_pressure_view),
        cmocka_unit_test(test_predicted_figures),
        cmocka_unit_test(test_fieldcheck_figure),
        cmocka_unit_test(test_legend_glyph_is_curve_glyph),
        cmocka_unit_test(test_coincident_curves_legend),
        cmocka_unit_test(test_user_depths_are_their_own),
        cmocka_unit_test(test_plot_spec_parse),
        cmocka_unit_test(test_user_options_in_figure),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
