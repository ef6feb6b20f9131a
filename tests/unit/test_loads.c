/* test_loads.c — load transfer and the pressure along the tracks
 * (docs/model.md §12): the profiles carry the load and its moment, the two
 * tracks carry m g, the paper's inputs give the paper's model bit for bit,
 * and the symmetries of the turn hold (mirror, pivot) or break the way the
 * physics says. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "model.h"
#include "pressure.h"
#include "scenario.h"
#include "track.h"

/* ---- the profiles ------------------------------------------------------------ */

typedef struct { const tt_pressure *p; int moment; } shape_ctx;

static double shape_fn(double y, void *arg)
{
    const shape_ctx *c = arg;
    const double s = tt_pressure_shape(c->p, y);
    return c->moment ? y * s : s;
}

/* integral of shape (moment = 0) or y shape (1) over the patch, with the
 * profile's own cuts as break points, to 1e-14 */
static double shape_integral(const tt_pressure *p, int moment)
{
    gsl_set_error_handler_off();
    double pts[TT_PRESSURE_MAX_CUTS + 2];
    size_t n = 0;
    pts[n++] = -0.5 * p->length;
    n += (size_t)tt_pressure_cuts(p, pts + 1, TT_PRESSURE_MAX_CUTS);
    pts[n++] = 0.5 * p->length;
    shape_ctx c = {p, moment};
    gsl_function f = {shape_fn, &c};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    double sum = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        if (!(pts[i + 1] > pts[i]))
            continue;
        double r, e;
        gsl_integration_qag(&f, pts[i], pts[i + 1], 1e-15, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &r, &e);
        assert_true(e <= 1e-13 * p->length);
        sum += r;
    }
    gsl_integration_workspace_free(w);
    return sum;
}

static void profiles_carry_the_load_and_its_moment(void **state)
{
    (void)state;
    const double L = 1.5;
    int checked = 0, partial = 0;
    for (int model = TT_PRESSURE_LINEAR; model <= TT_PRESSURE_WHEELS; model++)
        for (int n = 0; n <= (model == TT_PRESSURE_WHEELS ? 9 : 0); n++)
            for (double f = -0.46; f <= 0.4601; f += 0.02) {
                const double e = f * L;
                tt_pressure p;
                assert_int_equal(tt_pressure_solve(model, n, L, e, &p), TT_OK);
                /* integral shape = L (the track carries W_j), integral y shape = L e (its moment) */
                assert_true(fabs(shape_integral(&p, 0) - L) <= 1e-11 * L);
                assert_true(fabs(shape_integral(&p, 1) - L * e) <= 1e-11 * L * L);
                /* never negative, and zero where an end is lifted */
                for (int k = 0; k <= 600; k++) {
                    const double y = -0.5 * L + L * k / 600.0;
                    assert_true(tt_pressure_shape(&p, y) >= -1e-15);
                    if (!tt_pressure_in_contact(&p, y))
                        assert_true(tt_pressure_shape(&p, y) == 0.0);
                }
                assert_true(tt_pressure_peak(&p) >= tt_pressure_shape(&p, 0.0));
                partial += (p.hi - p.lo < L);
                checked++;
            }
    assert_true(checked > 400 && partial > 100);
}

static void linear_profile_closed_forms(void **state)
{
    (void)state;
    const double L = 1.5;
    tt_pressure p;
    /* full contact: 1 + 12 e y/L^2 */
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, 0.1, &p), TT_OK);
    assert_true(p.lo == -0.75 && p.hi == 0.75);
    assert_true(fabs(tt_pressure_shape(&p, 0.75) - (1.0 + 12.0 * 0.1 * 0.75 / (L * L))) < 1e-15);
    /* at e = L/6 the rear pressure just reaches zero, beyond it lifts: contact 3 (L/2 - e) */
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, L / 6.0, &p), TT_OK);
    assert_true(fabs(tt_pressure_shape(&p, -0.75)) < 1e-15 && p.lo == -0.75);
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, 0.4, &p), TT_OK);
    assert_true(fabs((p.hi - p.lo) - 3.0 * (0.75 - 0.4)) < 1e-15 && p.hi == 0.75);
    assert_true(fabs(tt_pressure_shape(&p, 0.75) - 2.0 * L / (3.0 * (0.75 - 0.4))) < 1e-12); /* 2 W/(b l_c) */
    /* continuous across the start of the partial contact */
    tt_pressure a, b;
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, L / 6.0 - 1e-9, &a), TT_OK);
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, L / 6.0 + 1e-9, &b), TT_OK);
    for (double y = -0.7; y <= 0.75; y += 0.05)
        assert_true(fabs(tt_pressure_shape(&a, y) - tt_pressure_shape(&b, y)) < 1e-7);
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 5, L, 0.1620 * L, &a), TT_OK);
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 5, L, 0.1630 * L, &b), TT_OK);
    assert_true(a.lo == -0.75 && b.lo > -0.75);       /* the wheel form lifts at L (1/6 - 1/(pi^2 n^2)) */
    for (double y = -0.7; y <= 0.75; y += 0.05)
        assert_true(fabs(tt_pressure_shape(&a, y) - tt_pressure_shape(&b, y)) < 2e-2);
    /* the wheel form: twice the trend under each wheel, nothing midway and at the ends */
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 5, L, 0.0, &p), TT_OK);
    for (int k = 0; k < 5; k++) {
        const double peak = -0.75 + (k + 0.5) * L / 5.0, trough = -0.75 + k * L / 5.0;
        assert_true(fabs(tt_pressure_shape(&p, peak) - 2.0) < 1e-14);
        assert_true(fabs(tt_pressure_shape(&p, trough)) < 1e-14);
    }
    /* no load moment and no wheels: the uniform profile itself */
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, 0.0, &p), TT_OK);
    assert_true(tt_pressure_is_uniform(&p));
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 0, L, 0.0, &p), TT_OK);
    assert_true(tt_pressure_is_uniform(&p));
    /* the resultant outside the track: no profile */
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_LINEAR, 0, L, 0.75, &p), TT_ERR_RANGE);
    assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 3, L, -0.8, &p), TT_ERR_RANGE);
}

static void mirror_profiles_are_exact(void **state)
{
    (void)state;
    for (int model = TT_PRESSURE_LINEAR; model <= TT_PRESSURE_WHEELS; model++)
        for (double e = 0.05; e < 0.7; e += 0.1) {
            tt_pressure a, b;
            assert_int_equal(tt_pressure_solve(model, 5, 1.5, e, &a), TT_OK);
            assert_int_equal(tt_pressure_solve(model, 5, 1.5, -e, &b), TT_OK);
            assert_true(tt_pressure_is_mirror(&a, &b));
            for (double y = -0.75; y <= 0.75; y += 0.01)
                assert_true(tt_pressure_shape(&a, y) == tt_pressure_shape(&b, -y));
            double ca[TT_PRESSURE_MAX_CUTS], cb[TT_PRESSURE_MAX_CUTS];
            const int na = tt_pressure_cuts(&a, ca, TT_PRESSURE_MAX_CUTS);
            assert_int_equal(tt_pressure_cuts(&b, cb, TT_PRESSURE_MAX_CUTS), na);
            for (int k = 0; k < na; k++)
                assert_true(ca[k] == -cb[na - 1 - k]);
        }
}

/* ---- the loads ---------------------------------------------------------------- */

static tt_scenario scenario_with(const char *const sets[][2])
{
    tt_scenario s;
    tt_scenario_default(&s);
    for (size_t k = 0; sets && sets[k][0]; k++) {
        char err[256];
        if (tt_param_assign(&s, tt_param_find(sets[k][0]), sets[k][1], err, sizeof err) != TT_OK)
            fail_msg("%s", err);
    }
    return s;
}

static void loads_sum_to_the_weight_and_balance_the_moments(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.model.pressure = TT_PRESSURE_LINEAR;
    int n = 0;
    for (double m = 800; m < 60000; m *= 1.37)
        for (double h = 0.0; h < 2.0; h += 0.23)
            for (double w = -1.2; w <= 1.2; w += 0.3)
                for (double vc = -0.5; vc < 3.0; vc += 0.7) {
                    s.vehicle.mass = m;
                    s.vehicle.cg_height = h;
                    s.vehicle.cg_offset = 0.05 * vc;
                    tt_loads l;
                    const double s0 = 0.02 * w;
                    if (tt_track_loads(&s, w, vc, s0, &l) != TT_OK)
                        continue;
                    n++;
                    /* exactly the weight */
                    assert_true(l.outer + l.inner == m * TT_GRAVITY);
                    /* roll about the inner track's centre line: W_o B = m g B/2 + m a h */
                    const double B = s.vehicle.tread;
                    assert_true(fabs(l.outer * B - (0.5 * m * TT_GRAVITY * B + m * l.lateral_accel * h)) <=
                                1e-12 * m * TT_GRAVITY * B);
                    assert_true(fabs(l.lateral_accel - fabs(w) * vc) <= 1e-15 * fabs(w * vc));
                    /* pitch about the track centres: W e = W d + m a_long h */
                    const double W = m * TT_GRAVITY, d = s.vehicle.cg_offset;
                    assert_true(fabs(W * l.centre - (W * d + m * l.longitudinal_accel * h)) <= 1e-12 * W);
                    assert_true(fabs(l.longitudinal_accel - w * w * (d - s0)) <= 1e-15 * (1 + fabs(w * w * d)));
                }
    assert_true(n > 1000);
    /* a track that would carry nothing, and a load off the track's end, are refused */
    s.vehicle.mass = 3400;
    s.vehicle.cg_height = 5.0;
    s.vehicle.cg_offset = 0.0;
    tt_loads l;
    assert_int_equal(tt_track_loads(&s, 2.0, 2.0, 0.0, &l), TT_ERR_RANGE);
    assert_int_equal(l.tip, TT_TIP_ROLL);
    s.vehicle.cg_height = 1.0;
    s.vehicle.cg_offset = 0.7;
    assert_int_equal(tt_track_loads(&s, 1.0, 0.1, 0.0, &l), TT_ERR_RANGE);
    assert_int_equal(l.tip, TT_TIP_PITCH);
}

static void paper_inputs_are_the_paper(void **state)
{
    (void)state;
    /* the defaults: W/2 on each track, uniform, and the patch input the
     * paper's model builds, field for field */
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(r.outer.normal_load == 0.5 * s.vehicle.mass * TT_GRAVITY);
    assert_true(r.inner.normal_load == 0.5 * s.vehicle.mass * TT_GRAVITY);
    assert_true(r.loads.centre == 0.0);
    assert_true(tt_pressure_is_uniform(&r.outer.state.profile) && tt_pressure_is_uniform(&r.inner.state.profile));
    assert_true(r.outer.pressure == 0.5 * s.vehicle.mass * TT_GRAVITY / (s.vehicle.track_width * s.vehicle.track_length));
    tt_track_state paper;
    tt_track_state_paper(&s, &paper);
    tt_patch_input a, b;
    tt_track_patch_input(&s, &r.outer.state, 1.0, 0.55, 0.45, 0.37, 0.0, &a);
    tt_track_patch_input(&s, &paper, 1.0, 0.55, 0.45, 0.37, 0.0, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_true(a.tau_cohesion == 0.0 && a.pressure.model == TT_PRESSURE_UNIFORM);
    /* a linear or wheel model without a load moment and wheels is the same
     * model: every result bit-identical, in every mode */
    static const char *const modes[][3][2] = {
        {{"turn.mode", "brake"}, {NULL, NULL}},
        {{"turn.mode", "pivot"}, {NULL, NULL}},
        {{"model.kinematics", "predicted"}, {NULL, NULL}},
        {{"model.kinematics", "predicted"}, {"model.centrifugal", "on"}, {NULL, NULL}},
    };
    for (size_t m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        tt_scenario u = scenario_with(modes[m]), l = u;
        l.model.pressure = TT_PRESSURE_LINEAR;
        tt_result ru, rl;
        assert_int_equal(tt_evaluate(&u, &ru), TT_OK);
        assert_int_equal(tt_evaluate(&l, &rl), TT_OK);
        if (!(ru.outer.MT == rl.outer.MT && ru.inner.MT == rl.inner.MT))
            fail_msg("mode %zu: %.17g %.17g / %.17g %.17g", m, ru.outer.MT, rl.outer.MT, ru.inner.MT, rl.inner.MT);
        assert_true(ru.outer.T == rl.outer.T && ru.inner.Fy == rl.inner.Fy && ru.offset_s0 == rl.offset_s0);
    }
}

/* A linear distribution with a vanishing offset tends to the uniform one.
 * A uniform patch takes its fully mobilised part (all of it for the
 * locked inner track) in closed form and a varying one the cubature of
 * all of it (core/patch.c): they agree to the tolerance, inside each
 * other's error estimates. */
static void linear_tends_to_uniform(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result u, l;
    assert_int_equal(tt_evaluate(&s, &u), TT_OK);
    s.model.pressure = TT_PRESSURE_LINEAR;
    s.vehicle.cg_offset = 1.5e-12;
    assert_int_equal(tt_evaluate(&s, &l), TT_OK);
    assert_false(tt_pressure_is_uniform(&l.outer.state.profile));
    assert_true(fabs(l.outer.MT - u.outer.MT) <= l.outer.err_MT + u.outer.err_MT);
    assert_true(fabs(l.outer.Fy - u.outer.Fy) <= l.outer.err_Fy + u.outer.err_Fy);
    assert_true(fabs(l.outer.MT - u.outer.MT) <= 1e-6 * u.outer.MT);
    assert_true(fabs(l.inner.MT - u.inner.MT) <= l.inner.err_MT + u.inner.err_MT + 1e-12 * u.inner.MT);
    assert_true(fabs(l.inner.MT - u.inner.MT) <= 1e-6 * u.inner.MT);
    assert_true(fabs(l.outer.T - u.outer.T) <= 1e-6 * u.outer.T);
}

/* A right turn is the mirror image of the left one: the same loads and
 * moments, the lateral forces and yaw rate reversed. */
static void right_turn_mirrors_the_left(void **state)
{
    (void)state;
    static const char *const sets[][2] = {
        {"vehicle.cg_height", "1.2 m"}, {"vehicle.cg_offset", "0.15 m"}, {"model.pressure", "wheels"},
        {"vehicle.road_wheels", "5"}, {"turn.sprocket_speed_outer", "12"}, {NULL, NULL}};
    tt_scenario left = scenario_with(sets), right = left;
    right.turn.direction = TT_DIR_RIGHT;
    tt_result a, b;
    assert_int_equal(tt_evaluate(&left, &a), TT_OK);
    assert_int_equal(tt_evaluate(&right, &b), TT_OK);
    assert_true(a.outer.normal_load == b.outer.normal_load && a.inner.normal_load == b.inner.normal_load);
    assert_true(a.outer.normal_load > a.inner.normal_load);
    assert_true(a.yaw_rate == -b.yaw_rate);
    const tt_track_result *ta[2] = {&a.outer, &a.inner}, *tb[2] = {&b.outer, &b.inner};
    for (int k = 0; k < 2; k++) {
        assert_true(fabs(ta[k]->MT - tb[k]->MT) <= 2e-6 * ta[k]->MT);
        assert_true(fabs(ta[k]->Fy - tb[k]->Fy) <= 2e-6 * fabs(ta[k]->Fy));
        assert_true(fabs(ta[k]->Fx + tb[k]->Fx) <= 2e-6 * fabs(ta[k]->Fx) + 1e-6 * ta[k]->MT);
    }
}

/* A pivot turn about a centred load is point-symmetric (M_T(o) = M_T(i)).
 * A CG offset d puts both tracks' loads ahead; the inner track, driven
 * backwards, then meets its load at its trailing end, as the outer track
 * would with the load behind: inner(+d) = outer(-d), bit for bit. */
static void pivot_symmetry_broken_only_by_the_offset(void **state)
{
    (void)state;
    static const char *const sets[][2] = {{"turn.mode", "pivot"}, {"model.pressure", "linear"}, {NULL, NULL}};
    tt_scenario s = scenario_with(sets);
    tt_result c, f, r;
    assert_int_equal(tt_evaluate(&s, &c), TT_OK);
    assert_true(c.outer.MT == c.inner.MT);
    s.vehicle.cg_offset = 0.2;
    assert_int_equal(tt_evaluate(&s, &f), TT_OK);
    s.vehicle.cg_offset = -0.2;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(f.inner.MT == r.outer.MT && f.outer.MT == r.inner.MT);
    assert_true(f.inner.Fy == -r.outer.Fy && f.inner.Fx == -r.outer.Fx);
    assert_true(fabs(f.outer.MT - f.inner.MT) > 1e-3 * f.outer.MT);     /* broken */
    /* the torques of +d and -d are the same: the hull sees the same pair */
    assert_true(fabs(f.outer.T - r.outer.T) <= 1e-12 * f.outer.T);
    /* with predicted kinematics the turning centre moves towards the loaded end */
    static const char *const pred[][2] = {
        {"turn.mode", "pivot"}, {"model.pressure", "linear"}, {"model.kinematics", "predicted"},
        {"vehicle.cg_offset", "0.2 m"}, {NULL, NULL}};
    tt_scenario p = scenario_with(pred);
    tt_result q;
    assert_int_equal(tt_evaluate(&p, &q), TT_OK);
    assert_true(q.offset_s0 > 0.0);
    p.vehicle.cg_offset = -0.2;
    tt_result q2;
    assert_int_equal(tt_evaluate(&p, &q2), TT_OK);
    assert_true(fabs(q2.offset_s0 + q.offset_s0) <= 1e-6 * fabs(q.offset_s0));
}

/* The centrifugal force loads the outer track, the more the higher the CG
 * and the faster the turn; with Bekker sinkage the loaded track sinks
 * deeper, so the bulldozing moments differ. */
static void load_transfer_trends(void **state)
{
    (void)state;
    static const char *const sets[][2] = {{"model.sinkage_source", "bekker"}, {"turn.sprocket_speed_outer", "12"},
                                          {NULL, NULL}};
    tt_scenario s = scenario_with(sets);
    double prev = 0.0;
    for (double h = 0.0; h <= 1.5; h += 0.5) {
        s.vehicle.cg_height = h;
        tt_result r;
        assert_int_equal(tt_evaluate(&s, &r), TT_OK);
        const double dW = r.outer.normal_load - 0.5 * s.vehicle.mass * TT_GRAVITY;
        /* m w^2 R_s h / B with w^2 R_s = |w| V_c */
        const double want = s.vehicle.mass * fabs(r.yaw_rate) * r.centre_speed * h / s.vehicle.tread;
        assert_true(fabs(dW - want) <= 1e-9 * s.vehicle.mass * TT_GRAVITY);
        assert_true(h == 0.0 ? dW == 0.0 : dW > prev);
        if (h > 0.0) {
            assert_true(r.outer.sinkage > r.inner.sinkage);
            assert_true(r.outer.Md > r.inner.Md);
        } else {
            assert_true(r.outer.sinkage == r.inner.sinkage);
        }
        prev = dW;
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(profiles_carry_the_load_and_its_moment),
        cmocka_unit_test(linear_profile_closed_forms),
        cmocka_unit_test(mirror_profiles_are_exact),
        cmocka_unit_test(loads_sum_to_the_weight_and_balance_the_moments),
        cmocka_unit_test(paper_inputs_are_the_paper),
        cmocka_unit_test(linear_tends_to_uniform),
        cmocka_unit_test(right_turn_mirrors_the_left),
        cmocka_unit_test(pivot_symmetry_broken_only_by_the_offset),
        cmocka_unit_test(load_transfer_trends),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
