/* test_sensitivity.c — derivatives and elasticities (core/sensitivity.c)
 * against central differences of independent tight evaluations, against
 * closed forms of the bulldozing (18)-(19) and the kinematics (16), the
 * additivity of M = M_T + M_d, inputs that do not act, one-sided rules at
 * range bounds and cross-field limits, the ±10 % effects, and threads. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include <pthread.h>
#include <cmocka.h>

#include "sensitivity.h"

#define DEG (M_PI / 180.0)

static tt_sensitivity S, S2;   /* large: not on the stack */

/* y_k at x, integrals at 1e-11, a cold evaluation shared with nothing. */
static void independent(const tt_scenario *s0, const tt_param *p, double x, double y[TT_OUT_COUNT])
{
    tt_scenario s = *s0;
    s.model.tolerance = 1e-11;
    tt_param_set(&s, p, x);
    tt_result r;
    const tt_status st = tt_evaluate(&s, &r);
    assert_true(st == TT_OK || st == TT_ERR_ACCURACY);
    for (int k = 0; k < TT_OUT_COUNT; k++)
        y[k] = tt_output_value(&r, (tt_output)k);
}

/* Every computed derivative of s against a difference of independent
 * evaluations with another step, h' = 0.4 h: central, or the one-sided
 * 3-point rule on the side the row used. The check's own truncation error
 * is estimated from the step 2h'; both errors together must cover the
 * difference. Returns the worst ratio |difference| / allowed. */
static double check_against_independent(const tt_scenario *s, const char *name, double informative)
{
    assert_int_equal(tt_sensitivity_compute(s, NULL, &S), TT_OK);
    double worst = 0.0, worst_e_err = 0.0;
    const char *worst_e_key = "";
    size_t checked = 0;
    for (size_t i = 0; i < S.count; i++) {
        const tt_sensitivity_row *row = &S.row[i];
        if (row->state != TT_SENSITIVITY_OK)
            continue;
        const double x = row->value, h = 0.4 * row->step;
        const double sg = row->scheme == TT_SENSITIVITY_BACKWARD ? -1.0 : 1.0;
        double y0[TT_OUT_COUNT], y1[TT_OUT_COUNT], y2[TT_OUT_COUNT], y3[TT_OUT_COUNT];
        if (row->scheme == TT_SENSITIVITY_CENTRAL) {           /* x - h, x + h, x - 2h, x + 2h */
            independent(s, row->param, x - h, y0);
            independent(s, row->param, x + h, y1);
            independent(s, row->param, x - 2 * h, y2);
            independent(s, row->param, x + 2 * h, y3);
        } else {                                         /* x, x + h, x + 2h, x + 4h on its side */
            independent(s, row->param, x, y0);
            independent(s, row->param, x + sg * h, y1);
            independent(s, row->param, x + sg * 2 * h, y2);
            independent(s, row->param, x + sg * 4 * h, y3);
        }
        for (int k = 0; k < TT_OUT_COUNT; k++) {
            if (!S.defined[k])
                continue;
            double d1, d2;
            if (row->scheme == TT_SENSITIVITY_CENTRAL) {
                d1 = (y1[k] - y0[k]) / (2 * h);
                d2 = (y3[k] - y2[k]) / (4 * h);
            } else {
                d1 = sg * (-3 * y0[k] + 4 * y1[k] - y2[k]) / (2 * h);
                d2 = sg * (-3 * y0[k] + 4 * y2[k] - y3[k]) / (4 * h);
            }
            /* the check's truncation, plus its integrals' noise (~1e-11 relative) */
            const double check_err = fabs(d1 - d2) / 3 + 8e-11 * fmax(fabs(y0[k]), fabs(y1[k])) / h + 1e-300;
            const tt_sensitivity_value *v = &row->out[k];
            const double allowed = v->derivative_error + check_err;
            const double ratio = fabs(v->derivative - d1) / allowed;
            if (ratio > 1.0)
                printf("%s: %s d %s = %.10g, independent %.10g, allowed %.2e\n", name, row->param->key,
                       tt_output_get((tt_output)k)->name, v->derivative, d1, allowed);
            assert_true(ratio <= 1.0);
            worst = fmax(worst, ratio);
            if (isfinite(v->elasticity_error) && k >= TT_OUT_MT_OUTER && k <= TT_OUT_T_INNER &&
                v->elasticity_error > worst_e_err) {
                worst_e_err = v->elasticity_error;
                worst_e_key = row->param->key;
            }
            checked++;
        }
    }
    printf("%s: %zu derivatives, %zu evaluations, worst |difference|/allowed %.3f, largest stated "
           "elasticity error of a moment or torque %.1e (%s)\n", name, checked, S.evaluations, worst, worst_e_err,
           worst_e_key);
    /* the stated accuracy is informative, not just large (ordinary points) */
    assert_true(checked > 30);
    assert_true(worst_e_err < informative);
    return worst;
}

static void elasticities_agree_with_independent_differences(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    check_against_independent(&s, "brake", 1e-3);
    s.turn.mode = TT_MODE_PIVOT;
    check_against_independent(&s, "pivot", 1e-3);
    s.turn.mode = TT_MODE_GENERAL;
    check_against_independent(&s, "general", 1e-3);
    tt_scenario_default(&s);
    s.model.sinkage_source = TT_SINKAGE_BEKKER;
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.02;
    check_against_independent(&s, "Bekker + E1", 1e-3);
}

static void predicted_slips_have_derivatives(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.model.kinematics = TT_KIN_PREDICTED;
    check_against_independent(&s, "brake E4", 1e-3);
    assert_true(S.defined[TT_OUT_SLIP_OUTER] && S.defined[TT_OUT_SKID_INNER] && S.defined[TT_OUT_OFFSET_S0]);
    /* imposed slip does not act under E4; the predicted slip moves with the soil */
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("turn.slip_outer"))->state, TT_SENSITIVITY_INACTIVE);
    const tt_sensitivity_row *c = tt_sensitivity_row_of(&S, tt_param_find("soil.cohesion"));
    assert_int_equal(c->state, TT_SENSITIVITY_OK);
    assert_true(fabs(c->out[TT_OUT_SLIP_OUTER].elasticity) > 1e-3);
    /* a locked inner track stays locked: its skid does not move */
    assert_true(fabs(c->out[TT_OUT_SKID_INNER].derivative) <= c->out[TT_OUT_SKID_INNER].derivative_error);
}

static void inputs_that_do_not_act_have_none(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);           /* brake turn by speed, Janosi-Hanamoto, given sinkage */
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
    const char *inactive[] = { "turn.skid_inner", "turn.sprocket_speed_inner", "turn.radius",
                               "soil.friction_coefficient", "soil.k_c", "soil.k_phi", "soil.sinkage_exponent",
                               "soil.sinkage_exponent_slip", "turn.sinkage_inner", "model.running_gear_coefficient" };
    for (size_t i = 0; i < sizeof inactive / sizeof inactive[0]; i++) {
        const tt_sensitivity_row *r = tt_sensitivity_row_of(&S, tt_param_find(inactive[i]));
        assert_non_null(r);
        assert_int_equal(r->state, TT_SENSITIVITY_INACTIVE);
        assert_int_equal(r->evaluations, 0);
        for (int k = 0; k < TT_OUT_COUNT; k++)
            assert_true(r->out[k].derivative == 0.0 && r->out[k].elasticity == 0.0);
    }
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("turn.mode"))->state, TT_SENSITIVITY_CHOICE);
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("model.centrifugal"))->state, TT_SENSITIVITY_CHOICE);
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("model.tolerance"))->state, TT_SENSITIVITY_NUMERICAL);
    /* every row that acts was computed; nothing else */
    size_t ok = 0, evals = 1;
    for (size_t i = 0; i < S.count; i++) {
        const bool acts = S.row[i].state == TT_SENSITIVITY_OK;
        assert_true(acts == (tt_param_is_active(&s, S.row[i].param) && S.row[i].state != TT_SENSITIVITY_CHOICE &&
                             S.row[i].state != TT_SENSITIVITY_NUMERICAL));
        ok += acts;
        evals += S.row[i].evaluations;
    }
    assert_int_equal(ok, 14);          /* vehicle.cg_height acts in a brake turn */
    assert_int_equal(S.evaluations, evals);
    /* the predicted results do not exist with imposed kinematics */
    assert_false(S.defined[TT_OUT_SLIP_OUTER] || S.defined[TT_OUT_OFFSET_S0]);
    /* a given inner sinkage acts */
    s.turn.sinkage_inner = 0.06;
    s.turn.sinkage_inner_given = true;
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
    const tt_sensitivity_row *zi = tt_sensitivity_row_of(&S, tt_param_find("turn.sinkage_inner"));
    assert_int_equal(zi->state, TT_SENSITIVITY_OK);
    assert_true(zi->out[TT_OUT_MD_INNER].derivative > 0 && zi->out[TT_OUT_MD_OUTER].derivative == 0.0);
}

static void resultant_elasticity_is_weighted_sum(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    for (int mode = 0; mode < 2; mode++) {
        s.turn.mode = mode ? TT_MODE_PIVOT : TT_MODE_BRAKE;
        assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
        for (size_t i = 0; i < S.count; i++) {
            const tt_sensitivity_row *r = &S.row[i];
            if (r->state != TT_SENSITIVITY_OK)
                continue;
            for (int side = 0; side < 2; side++) {
                const int kM = side ? TT_OUT_M_INNER : TT_OUT_M_OUTER;
                const int kT = side ? TT_OUT_MT_INNER : TT_OUT_MT_OUTER;
                const int kd = side ? TT_OUT_MD_INNER : TT_OUT_MD_OUTER;
                const double M = S.value[kM], MT = S.value[kT], Md = S.value[kd];
                const double sum = (MT * r->out[kT].elasticity + Md * r->out[kd].elasticity) / M;
                assert_true(fabs(r->out[kM].elasticity - sum) <= 8 * DBL_EPSILON * fabs(r->value) / r->step);
                /* the same rule on y values that add up to round-off, divided by h */
                const double dsum = r->out[kT].derivative + r->out[kd].derivative;
                assert_true(fabs(r->out[kM].derivative - dsum) <= 8 * DBL_EPSILON * M / r->step);
            }
        }
    }
}

static void closed_forms(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
    /* (18)-(19): F_p = gamma Z^2 N/2 + 2 c Z sqrt(N), M_d = F_p L^2/4 */
    const double g = s.soil.unit_weight, c = s.soil.cohesion, Z = s.turn.sinkage, L = s.vehicle.track_length;
    const double N = pow(tan(M_PI / 4 + s.soil.friction_angle / 2), 2);
    const double Fp = 0.5 * g * Z * Z * N + 2 * c * Z * sqrt(N);
    const struct { const char *key; double d; } md[] = {
        { "soil.cohesion", 2 * Z * sqrt(N) * L * L / 4 },
        { "soil.unit_weight", 0.5 * Z * Z * N * L * L / 4 },
        { "turn.sinkage", (g * Z * N + 2 * c * sqrt(N)) * L * L / 4 },
        { "vehicle.track_length", Fp * L / 2 },
    };
    for (size_t i = 0; i < sizeof md / sizeof md[0]; i++) {
        const tt_sensitivity_row *r = tt_sensitivity_row_of(&S, tt_param_find(md[i].key));
        const tt_sensitivity_value *v = &r->out[TT_OUT_MD_OUTER];
        assert_true(fabs(v->derivative - md[i].d) <= v->derivative_error);
        assert_true(v->derivative_error <= 1e-6 * fabs(md[i].d));
    }
    /* (16): R_s = (B/2)(V_o + V_i)/(V_o - V_i) is proportional to B */
    const tt_sensitivity_row *rB = tt_sensitivity_row_of(&S, tt_param_find("vehicle.tread"));
    assert_true(fabs(rB->out[TT_OUT_TURNING_RADIUS].elasticity - 1.0) <=
                rB->out[TT_OUT_TURNING_RADIUS].elasticity_error);
    const double Vo = s.vehicle.sprocket_radius * s.turn.sprocket_speed_outer * (1 - s.turn.slip_outer);
    const double Vi = s.turn.inner_ground_speed;
    const tt_sensitivity_row *rV = tt_sensitivity_row_of(&S, tt_param_find("turn.inner_ground_speed"));
    const double dR = s.vehicle.tread / 2 * 2 * Vo / ((Vo - Vi) * (Vo - Vi));
    assert_true(fabs(rV->out[TT_OUT_TURNING_RADIUS].derivative - dR) <=
                rV->out[TT_OUT_TURNING_RADIUS].derivative_error);
    /* M_T does not depend on the sinkage or on gamma: exactly zero */
    assert_true(tt_sensitivity_row_of(&S, tt_param_find("turn.sinkage"))->out[TT_OUT_MT_OUTER].derivative == 0.0);
    /* a pivot turn has R_s = 0: no elasticity, a derivative */
    s.turn.mode = TT_MODE_PIVOT;
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
    assert_true(
        isnan(tt_sensitivity_row_of(&S, tt_param_find("soil.cohesion"))->out[TT_OUT_TURNING_RADIUS].elasticity));
    assert_true(tt_sensitivity_row_of(&S, tt_param_find("soil.cohesion"))->out[TT_OUT_TURNING_RADIUS].derivative ==
                0.0);
}

static void one_sided_at_bounds(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.soil.cohesion = 0.0;            /* at its lower bound: forward */
    s.turn.inner_ground_speed = 0.0;  /* V_i = 0: forward */
    s.turn.sinkage = 2.0;             /* at its closed upper bound: backward */
    check_against_independent(&s, "at bounds", 1e-3);
    const tt_sensitivity_row *c = tt_sensitivity_row_of(&S, tt_param_find("soil.cohesion"));
    assert_int_equal(c->scheme, TT_SENSITIVITY_FORWARD);
    assert_true(c->out[TT_OUT_T_OUTER].elasticity == 0.0);       /* x = 0 */
    assert_true(c->out[TT_OUT_T_OUTER].derivative > 0.0);
    assert_true(c->out[TT_OUT_T_OUTER].derivative_error < 1e-3 * c->out[TT_OUT_T_OUTER].derivative);
    const double Z = s.turn.sinkage, L = s.vehicle.track_length;
    const double N = pow(tan(M_PI / 4 + s.soil.friction_angle / 2), 2);
    assert_true(fabs(c->out[TT_OUT_MD_OUTER].derivative - 2 * Z * sqrt(N) * L * L / 4) <=
                c->out[TT_OUT_MD_OUTER].derivative_error);
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("turn.inner_ground_speed"))->scheme,
                     TT_SENSITIVITY_FORWARD);
    assert_int_equal(tt_sensitivity_row_of(&S, tt_param_find("turn.sinkage"))->scheme, TT_SENSITIVITY_BACKWARD);

    /* sigma_o -> 1 with V_i = 0 is singular (the outer track stalls): the
     * step follows the distance to the open bound, and V_i, which must stay
     * below V_o = 1e-4 U_o, gets a step below that; the inner track's error
     * bound over such small steps is large (stated, not hidden) */
    s.soil.cohesion = 4140;
    s.turn.sinkage = 0.08;
    s.turn.slip_outer = 0.9999;
    check_against_independent(&s, "sigma_o -> 1", 1.0);
    const tt_sensitivity_row *sl = tt_sensitivity_row_of(&S, tt_param_find("turn.slip_outer"));
    assert_int_equal(sl->scheme, TT_SENSITIVITY_CENTRAL);
    assert_true(2 * sl->step < 1 - s.turn.slip_outer);
    const tt_sensitivity_row *vi = tt_sensitivity_row_of(&S, tt_param_find("turn.inner_ground_speed"));
    assert_int_equal(vi->state, TT_SENSITIVITY_OK);
    assert_int_equal(vi->scheme, TT_SENSITIVITY_FORWARD);
    assert_true(4 * vi->step < 1e-4 * s.vehicle.sprocket_radius * s.turn.sprocket_speed_outer);
}

static void cross_field_limit_falls_back_to_one_side(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.vehicle.track_width = s.vehicle.tread * (1 - 1e-4);     /* b just below B: b + h is invalid */
    check_against_independent(&s, "b next to B", 1e-3);
    const tt_sensitivity_row *b = tt_sensitivity_row_of(&S, tt_param_find("vehicle.track_width"));
    assert_int_equal(b->state, TT_SENSITIVITY_OK);
    assert_int_equal(b->scheme, TT_SENSITIVITY_BACKWARD);
    assert_true(b->evaluations > 3);   /* the central points were tried first */
}

static void an_invalid_point_has_no_rows(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.vehicle.track_width = 2.0;      /* b > B */
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_ERR_INVALID);
    for (size_t i = 0; i < S.count; i++)
        assert_true(S.row[i].state != TT_SENSITIVITY_OK);
    double lo[TT_OUT_COUNT], hi[TT_OUT_COUNT];
    assert_int_equal(tt_sensitivity_effects(&S, 0, 0.1, lo, hi), TT_ERR_INVALID);
    assert_true(isnan(lo[0]) && isnan(hi[0]));
}

static void effects_of_ten_percent(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    assert_int_equal(tt_sensitivity_prepare(&s, NULL, &S), TT_OK);   /* effects need no derivatives */
    const tt_param *pc = tt_param_find("soil.cohesion");
    const size_t row = (size_t)(pc - tt_param_table(NULL));
    double lo[TT_OUT_COUNT], hi[TT_OUT_COUNT];
    assert_int_equal(tt_sensitivity_effects(&S, row, 0.1, lo, hi), TT_OK);
    /* M_d is linear in c: the effects are -/+ 0.1 c dM_d/dc */
    const double Z = s.turn.sinkage, L = s.vehicle.track_length;
    const double N = pow(tan(M_PI / 4 + s.soil.friction_angle / 2), 2);
    const double e = 0.1 * s.soil.cohesion * 2 * Z * sqrt(N) * L * L / 4;
    assert_true(fabs(hi[TT_OUT_MD_OUTER] - e) < 1e-9 * e && fabs(lo[TT_OUT_MD_OUTER] + e) < 1e-9 * e);
    /* M_T = tau_max G with tau_max = c + p tan(phi) for this law: also linear in c */
    const double p = S.base.outer.pressure,
                 share = s.soil.cohesion / (s.soil.cohesion + p * tan(s.soil.friction_angle));
    assert_true(fabs(hi[TT_OUT_MT_OUTER] / S.value[TT_OUT_MT_OUTER] - 0.1 * share) < 1e-6);
    assert_true(fabs(lo[TT_OUT_MT_OUTER] / S.value[TT_OUT_MT_OUTER] + 0.1 * share) < 1e-6);
    /* 0.93 + 10 % leaves the slip's range: only that side is NaN */
    s.turn.slip_outer = 0.93;
    assert_int_equal(tt_sensitivity_prepare(&s, NULL, &S), TT_OK);
    const size_t rs = (size_t)(tt_param_find("turn.slip_outer") - tt_param_table(NULL));
    assert_int_equal(tt_sensitivity_effects(&S, rs, 0.1, lo, hi), TT_ERR_RANGE);
    assert_true(isnan(hi[TT_OUT_T_OUTER]) && isfinite(lo[TT_OUT_T_OUTER]) && lo[TT_OUT_T_OUTER] != 0.0);
    /* an input at 0: no change either way */
    s.soil.cohesion = 0.0;
    assert_int_equal(tt_sensitivity_prepare(&s, NULL, &S), TT_OK);
    assert_int_equal(tt_sensitivity_effects(&S, row, 0.1, lo, hi), TT_OK);
    assert_true(lo[TT_OUT_T_OUTER] == 0.0 && hi[TT_OUT_T_OUTER] == 0.0);
    /* inactive rows have none */
    const size_t rk = (size_t)(tt_param_find("soil.k_c") - tt_param_table(NULL));
    assert_int_equal(tt_sensitivity_effects(&S, rk, 0.1, lo, hi), TT_ERR_INVALID);
}

static void lazy_rows_equal_full_table(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    assert_int_equal(tt_sensitivity_compute(&s, NULL, &S), TT_OK);
    assert_int_equal(tt_sensitivity_prepare(&s, NULL, &S2), TT_OK);
    for (size_t i = S2.count; i-- > 0;)       /* any order */
        tt_sensitivity_row_compute(&S2, i);
    for (size_t i = 0; i < S.count; i++)
        assert_memory_equal(&S.row[i], &S2.row[i], sizeof S.row[i]);
}

typedef struct {
    tt_scenario s;
    tt_sensitivity *out;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    tt_sensitivity_compute(&j->s, NULL, j->out);
    return NULL;
}

static void two_threads_do_not_interfere(void **state)
{
    (void)state;
    job a, b;
    tt_scenario_default(&a.s);
    tt_scenario_default(&b.s);
    b.s.turn.mode = TT_MODE_PIVOT;
    a.out = &S;
    b.out = &S2;
    pthread_t ta, tb;
    assert_int_equal(pthread_create(&ta, NULL, run_job, &a), 0);
    assert_int_equal(pthread_create(&tb, NULL, run_job, &b), 0);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    static tt_sensitivity serial;
    tt_sensitivity_compute(&a.s, NULL, &serial);
    for (size_t i = 0; i < serial.count; i++)
        assert_memory_equal(&serial.row[i], &S.row[i], sizeof serial.row[i]);
    tt_sensitivity_compute(&b.s, NULL, &serial);
    for (size_t i = 0; i < serial.count; i++)
        assert_memory_equal(&serial.row[i], &S2.row[i], sizeof serial.row[i]);
}

static void output_table(void **state)
{
    (void)state;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        const tt_output_info *o = tt_output_get((tt_output)k);
        assert_non_null(o);
        assert_int_equal(tt_output_find(o->name), k);
    }
    assert_int_equal(tt_output_find("T_outer"), TT_OUT_T_OUTER);
    assert_int_equal(tt_output_find("torque"), TT_OUT_COUNT);
    assert_null(tt_output_get(TT_OUT_COUNT));
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_STRAIGHT;
    assert_false(tt_output_defined(&s, TT_OUT_TURNING_RADIUS));
    assert_true(tt_output_defined(&s, TT_OUT_T_OUTER));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(elasticities_agree_with_independent_differences),
        cmocka_unit_test(predicted_slips_have_derivatives),
        cmocka_unit_test(inputs_that_do_not_act_have_none),
        cmocka_unit_test(resultant_elasticity_is_weighted_sum),
        cmocka_unit_test(closed_forms),
        cmocka_unit_test(one_sided_at_bounds),
        cmocka_unit_test(cross_field_limit_falls_back_to_one_side),
        cmocka_unit_test(an_invalid_point_has_no_rows),
        cmocka_unit_test(effects_of_ten_percent),
        cmocka_unit_test(lazy_rows_equal_full_table),
        cmocka_unit_test(two_threads_do_not_interfere),
        cmocka_unit_test(output_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
