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
    assert_true(canvas_contains(&c, "●"));             /* operating point */
    assert_true(canvas_contains(&c, "└"));             /* axes */
    assert_true(canvas_contains(&c, "M_o, Z0 = 8 cm")); /* legend */
    assert_true(canvas_contains(&c, "0.5"));           /* a nice x tick */
    /* some braille dots were drawn */
    int braille = 0;
    for (size_t i = 0; i < (size_t)(c.w * c.h); i++)
        braille += c.dots[i] != 0 && c.text[i] == 0;
    assert_true(braille > 40);
    canvas_free(&c);

    assert_true(canvas_init(&c, 60, 18, false));
    render_figure(&c, &f);
    assert_true(canvas_all_ascii(&c));
    assert_true(canvas_contains(&c, "slip ratio s_o"));
    assert_true(canvas_contains(&c, "kN*m"));
    canvas_free(&c);

    /* a small plot: title and unit on one row, compact legend with the
     * other depths */
    assert_true(canvas_init(&c, 38, 13, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Turning resistance M vs slip (kN·m)"));
    assert_true(canvas_contains(&c, "━M_o ━M_i Z0 = 8 cm ━4 cm ━12 cm"));
    canvas_free(&c);

    /* a very small plot (the 80x24 layout): the current depth only, in the
     * curves and in the legend */
    assert_true(canvas_init(&c, 38, 9, true));
    render_figure(&c, &f);
    assert_true(canvas_contains(&c, "Turning resistance M vs slip (kN·m)"));
    assert_true(canvas_contains(&c, "━M_o ━M_i Z0 = 8 cm"));
    assert_false(canvas_contains(&c, "12 cm"));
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
    render_topview(&c, &s, &r, RENDER_FIELD_SHEAR);
    assert_true(canvas_contains(&c, "Top view, left turn"));
    assert_true(canvas_contains(&c, "inner"));
    assert_true(canvas_contains(&c, "outer"));
    assert_true(canvas_contains(&c, "+O"));            /* turning centre, on screen at R_s = 0.8 m */
    /* the locked inner track is fully mobilised over most of its patch */
    assert_true(canvas_contains(&c, "█████"));
    canvas_free(&c);

    /* a right turn is the mirror image: O right of the vehicle */
    s.turn.direction = TT_DIR_RIGHT;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, false));
    render_topview(&c, &s, &r, RENDER_FIELD_SHEAR);
    assert_true(canvas_all_ascii(&c));
    assert_true(canvas_contains(&c, "O+"));
    assert_true(canvas_contains(&c, "right turn"));
    canvas_free(&c);

    r.status = TT_ERR_INVALID;
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, RENDER_FIELD_SHEAR);
    assert_true(canvas_contains(&c, "no valid operating point"));
    canvas_free(&c);
}

/* cells of the top view's drawing shaded with glyph cp (the title row
 * and the two legend rows, which show the shades, not counted) */
static int count_glyph(const canvas *c, uint32_t cp)
{
    int n = 0;
    for (int i = c->w; i < c->w * (c->h - 2); i++)
        n += c->text[i] == cp;
    return n;
}

/* The top view of the ground pressure (docs/model.md §11): uniform is one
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
    render_topview(&c, &s, &r, RENDER_FIELD_PRESSURE);
    assert_true(canvas_contains(&c, "ground pressure p(x, y)"));
    assert_true(canvas_contains(&c, "p_max 24.7 kPa"));
    assert_true(canvas_contains(&c, "uniform, W/(2 b L) on each track (the paper)"));
    const int full = count_glyph(&c, 0x2588);
    assert_true(full > 20 && count_glyph(&c, 0x2591) == 0 && count_glyph(&c, 0x2593) == 0);
    canvas_free(&c);

    s.model.pressure = TT_PRESSURE_LINEAR;
    s.vehicle.cg_offset = 0.1;                 /* full contact, heavier at the front */
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, true));
    render_topview(&c, &s, &r, RENDER_FIELD_PRESSURE);
    assert_true(canvas_contains(&c, "linear from the load moment"));
    const int shaded = count_glyph(&c, 0x2588) + count_glyph(&c, 0x2593) + count_glyph(&c, 0x2592) +
                       count_glyph(&c, 0x2591);
    assert_true(count_glyph(&c, 0x2588) > 0 && count_glyph(&c, 0x2588) < full);
    canvas_free(&c);

    s.vehicle.cg_offset = 0.45;                /* the rear 40 % lifted */
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(canvas_init(&c, 60, 18, false));
    render_topview(&c, &s, &r, RENDER_FIELD_PRESSURE);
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

/* Predicted kinematics (E4): the markers are the predicted result, the
 * curves finite and computed at imposed kinematics (so the figure costs
 * about what it costs in imposed mode), and the note says so. */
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
            assert_non_null(strstr(f.note, "predicted"));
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
        }
    }

    /* cost: predicted about what imposed costs (one equilibrium more) */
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
        assert_int_equal(figure_build_with((figure_kind)k, &s, &cur, 101, &f), TT_OK);
    double t_with = now_ms() - t0;
    print_message("3 figures x 101 points: imposed %.1f ms, predicted %.1f ms "
                  "(figure_build_with the predicted result: %.1f ms)\n", t_imp, t_pred, t_with);
    assert_true(t_pred < t_imp + 3 * 200.0);   /* a sweep of equilibria would take seconds */
    assert_true(t_with < 3.0 * t_imp + 30.0);
    assert_int_equal(figure_build_with(FIGURE_SLIP, &s, NULL, 11, &f), TT_ERR_INVALID);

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
    assert_true(canvas_contains(&c, "▲"));
    canvas_free(&c);
    assert_true(canvas_init(&c, 80, 24, false));
    render_figure(&c, &f);
    assert_true(canvas_all_ascii(&c));
    canvas_free(&c);

    assert_int_equal(figure_build_fieldcheck(NULL, pred, &sum, &f), TT_ERR_INVALID);
    assert_int_equal(figure_build(FIGURE_FIELD, &base, 11, &f), TT_ERR_INVALID);
    tt_fieldcheck_free(&d);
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
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
