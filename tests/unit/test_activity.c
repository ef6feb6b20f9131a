/* test_activity.c — which inputs act, checked against the model itself.
 *
 * tt_param_inactive_reason() is a table of rules; the model is the truth.
 * For a spread of scenarios (every turning mode, both kinematics, every
 * shear law, Bekker sinkage, motion resistance, no sinkage) every
 * parameter is changed in turn:
 *   - one that does not act leaves the scenario valid and every result
 *     bit-identical (so it can never be a reason to refuse a scenario);
 *   - one that acts changes some result (or the validity).
 * A rule that is too broad (hides an input the model uses) or too narrow
 * (calls an unused input active) fails here. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model.h"
#include "scenario.h"

/* Every number a user reads, and the patch integrals behind them. */
static void result_numbers(const tt_result *r, double *v, size_t *n)
{
    size_t k = 0;
    v[k++] = (double)r->status;
    v[k++] = r->turning_radius;
    v[k++] = r->yaw_rate;
    v[k++] = r->centre_speed;
    v[k++] = r->steering_power;
    v[k++] = r->offset_s0;
    v[k++] = r->loads.centre;
    const tt_track_result *t[2] = { &r->outer, &r->inner };
    for (int i = 0; i < 2; i++) {
        v[k++] = t[i]->normal_load;
        v[k++] = t[i]->pressure;
        v[k++] = t[i]->belt_speed;
        v[k++] = t[i]->ground_speed;
        v[k++] = t[i]->slip;
        v[k++] = t[i]->sinkage;
        v[k++] = t[i]->MT;
        v[k++] = t[i]->Fp;
        v[k++] = t[i]->Md;
        v[k++] = t[i]->M;
        v[k++] = t[i]->T;
        v[k++] = t[i]->Fx;
        v[k++] = t[i]->Fy;
        v[k++] = t[i]->motion_resistance;
        v[k++] = t[i]->torque_from_shear;
        v[k++] = (double)t[i]->evaluations;
    }
    *n = k;
}

static bool same_results(const tt_result *a, const tt_result *b)
{
    double va[64], vb[64];
    size_t na, nb;
    result_numbers(a, va, &na);
    result_numbers(b, vb, &nb);
    for (size_t i = 0; i < na; i++)
        if (memcmp(&va[i], &vb[i], sizeof va[i]) != 0)   /* bit for bit, NaN included */
            return false;
    return true;
}

/* The other valid values of p to try: every other choice of a choice,
 * else one clear change inside its range. Returns how many. */
static size_t other_values(const tt_param *p, const tt_scenario *s, double *out, size_t max)
{
    const double v = tt_param_get(s, p);
    size_t n = 0;
    if (p->quantity == TT_Q_CHOICE) {
        size_t count = (size_t)p->max + 1;
        for (size_t k = 1; k < count && n < max; k++) {
            double c = fmod(v + (double)k, (double)count);
            if (p->choices && strcmp(p->choices[(size_t)c], "crosheck") == 0)
                continue;           /* always refused, never a result */
            out[n++] = c;
        }
        return n;
    }
    if (strcmp(p->key, "model.tolerance") == 0) {
        out[0] = v * 10.0;
        return 1;
    }
    double c = v != 0.0 ? v * 1.05 : p->step;
    if (p->flags & TT_PARAM_WHOLE)
        c = v + p->step;            /* a count: the next one */
    if (p->max_open ? c >= p->max : c > p->max)
        c = (p->flags & TT_PARAM_WHOLE) ? v - p->step : v * 0.95;
    out[0] = c;
    return tt_param_check(p, c, NULL, 0) == TT_OK ? 1 : 0;
}

typedef struct {
    const char *name;
    const char *sets[6][2];
} base_case;

static const base_case BASES[] = {
    { "brake by speed (default)", { { NULL, NULL } } },
    { "brake by radius", { { "turn.brake_by", "radius" }, { "turn.radius", "2 m" } } },
    { "pivot", { { "turn.mode", "pivot" } } },
    { "general", { { "turn.mode", "general" }, { "turn.sprocket_speed_inner", "2" } } },
    { "general reverse", { { "turn.mode", "general" }, { "turn.sprocket_speed_inner", "-1" } } },
    { "general, inner at rest", { { "turn.mode", "general" }, { "turn.sprocket_speed_inner", "0" },
                                  { "model.sinkage_source", "bekker" }, { "soil.sinkage_exponent_slip", "0.3" } } },
    { "straight", { { "turn.mode", "straight" }, { "turn.slip_outer", "0.2" } } },
    { "right turn, inner sinkage", { { "turn.direction", "right" }, { "turn.sinkage_inner", "5 cm" } } },
    { "coulomb, no sinkage", { { "model.shear_law", "coulomb" }, { "turn.sinkage", "0" } } },
    { "wong law", { { "model.shear_law", "wong" } } },
    { "kitano-jyozaki", { { "model.shear_law", "kitano-jyozaki" } } },
    { "janosi-hanamoto, no sinkage", { { "turn.sinkage", "0" } } },
    { "bekker sinkage", { { "model.sinkage_source", "bekker" } } },
    { "motion resistance", { { "model.motion_resistance", "on" }, { "model.running_gear_coefficient", "0.05" } } },
    { "predicted brake", { { "model.kinematics", "predicted" } } },
    { "predicted general", { { "model.kinematics", "predicted" }, { "turn.mode", "general" },
                             { "turn.sprocket_speed_inner", "3" } } },
    { "predicted pivot", { { "model.kinematics", "predicted" }, { "turn.mode", "pivot" } } },
    { "predicted coulomb", { { "model.kinematics", "predicted" }, { "model.shear_law", "coulomb" } } },
    { "predicted straight", { { "model.kinematics", "predicted" }, { "turn.mode", "straight" },
                              { "model.motion_resistance", "on" }, { "model.running_gear_coefficient", "0.05" } } },
    { "predicted, centrifugal", { { "model.kinematics", "predicted" }, { "model.centrifugal", "on" },
                                  { "turn.sprocket_speed_outer", "15" } } },
    { "running gear only", { { "turn.sinkage", "0" }, { "model.motion_resistance", "on" },
                             { "model.running_gear_coefficient", "0.05" } } },
    /* load transfer and pressure distribution (docs/model.md §12) */
    { "CG height", { { "vehicle.cg_height", "1 m" } } },
    { "linear, CG ahead", { { "model.pressure", "linear" }, { "vehicle.cg_offset", "0.2 m" } } },
    { "linear, CG behind, high", { { "model.pressure", "linear" }, { "vehicle.cg_offset", "-0.1 m" },
                                   { "vehicle.cg_height", "1.2 m" } } },
    { "wheels", { { "model.pressure", "wheels" }, { "vehicle.road_wheels", "5" } } },
    { "wheels, none given", { { "model.pressure", "wheels" } } },
    { "coulomb, linear, CG ahead", { { "model.shear_law", "coulomb" }, { "model.pressure", "linear" },
                                     { "vehicle.cg_offset", "0.15 m" } } },
    { "wheels, CG ahead, bekker", { { "model.pressure", "wheels" }, { "vehicle.road_wheels", "4" },
                                    { "vehicle.cg_offset", "0.1 m" }, { "model.sinkage_source", "bekker" },
                                    { "vehicle.cg_height", "1 m" } } },
    { "pivot, linear, CG ahead", { { "turn.mode", "pivot" }, { "model.pressure", "linear" },
                                   { "vehicle.cg_offset", "0.1 m" } } },
    { "pivot, CG ahead, high", { { "turn.mode", "pivot" }, { "vehicle.cg_offset", "0.1 m" },
                                 { "vehicle.cg_height", "1 m" } } },
    { "straight, linear, CG ahead", { { "turn.mode", "straight" }, { "turn.slip_outer", "0.2" },
                                      { "model.pressure", "linear" }, { "vehicle.cg_offset", "0.15 m" } } },
    { "predicted, centrifugal, high, linear", { { "model.kinematics", "predicted" }, { "model.centrifugal", "on" },
                                                { "vehicle.cg_height", "1 m" }, { "model.pressure", "linear" },
                                                { "turn.sprocket_speed_outer", "10" } } },
    { "predicted, centrifugal, CG ahead", { { "model.kinematics", "predicted" }, { "model.centrifugal", "on" },
                                            { "vehicle.cg_offset", "0.1 m" } } },
    { "predicted pivot, centrifugal, CG ahead", { { "model.kinematics", "predicted" }, { "turn.mode", "pivot" },
                                                  { "model.centrifugal", "on" }, { "vehicle.cg_offset", "0.1 m" } } },
    { "predicted, no centrifugal, high, wheels", { { "model.kinematics", "predicted" }, { "vehicle.cg_height", "1 m" },
                                                   { "model.pressure", "wheels" }, { "vehicle.road_wheels", "5" } } },
};

static void test_inactive_inputs_do_not_act(void **state)
{
    (void)state;
    size_t n;
    const tt_param *table = tt_param_table(&n);
    size_t inactive_seen = 0, active_seen = 0, wrong = 0;
    for (size_t b = 0; b < sizeof BASES / sizeof BASES[0]; b++) {
        tt_scenario base;
        tt_scenario_default(&base);
        for (size_t k = 0; k < 6 && BASES[b].sets[k][0]; k++) {
            char err[256];
            assert_int_equal(tt_param_assign(&base, tt_param_find(BASES[b].sets[k][0]), BASES[b].sets[k][1],
                                             err, sizeof err), TT_OK);
        }
        if (tt_scenario_validate(&base, NULL, 0) != 0)
            fail_msg("base scenario '%s' is invalid", BASES[b].name);
        tt_result r0;
        tt_evaluate(&base, &r0);
        for (size_t i = 0; i < n; i++) {
            const tt_param *p = &table[i];
            const char *why = tt_param_inactive_reason(&base, p);
            assert_true(tt_param_is_active(&base, p) == (why == NULL));
            double values[8];
            const size_t nv = other_values(p, &base, values, 8);
            if (nv == 0)
                continue;
            /* inactive: no other value may change anything; active: some must */
            bool changed_any = false;
            for (size_t k = 0; k < nv; k++) {
                tt_scenario s = base;
                tt_param_set(&s, p, values[k]);
                if (strcmp(p->key, "turn.sinkage_inner") == 0)
                    s.turn.sinkage_inner_given = base.turn.sinkage_inner_given;  /* the value alone */
                tt_result r1;
                tt_evaluate(&s, &r1);
                const bool valid = tt_scenario_validate(&s, NULL, 0) == 0;
                const bool changed = !valid || !same_results(&r0, &r1);
                changed_any = changed_any || changed;
                if (why && !valid && ++wrong)
                    print_error("%s: %s does not act (%s) but makes the scenario invalid\n", BASES[b].name, p->key,
                                why);
                if (why && valid && changed && ++wrong)
                    print_error("%s: %s is called inactive (%s) but changes the results\n", BASES[b].name, p->key,
                                why);
            }
            if (why) {
                inactive_seen++;
            } else {
                active_seen++;
                if (!changed_any && ++wrong)
                    print_error("%s: %s is called active but changing it changes no result\n", BASES[b].name,
                                p->key);
            }
        }
    }
    assert_int_equal(wrong, 0);
    /* the test really looked at both kinds */
    assert_true(inactive_seen > 50);
    assert_true(active_seen > 200);
}

/* The imposed slips do not act with predicted kinematics: a slip/skid pair
 * that could not describe a turn must not refuse the predicted scenario. */
static void test_predicted_ignores_imposed_slips(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_GENERAL;
    s.turn.sprocket_speed_inner = 3.0;    /* imposed: V_i > V_o at sigma_o 0.45, sigma_i 0.2 */
    tt_issue is[4];
    assert_int_equal(tt_scenario_validate(&s, is, 4), 1);
    assert_string_equal(is[0].param->key, "turn.slip_outer");
    s.model.kinematics = TT_KIN_PREDICTED;
    assert_int_equal(tt_scenario_validate(&s, is, 4), 0);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(r.predicted && r.turning_radius > 0);
    assert_non_null(tt_param_inactive_reason(&s, tt_param_find("turn.slip_outer")));
    assert_non_null(tt_param_inactive_reason(&s, tt_param_find("turn.skid_inner")));
    assert_null(tt_param_inactive_reason(&s, tt_param_find("turn.sprocket_speed_inner")));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_inactive_inputs_do_not_act),
        cmocka_unit_test(test_predicted_ignores_imposed_slips),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
