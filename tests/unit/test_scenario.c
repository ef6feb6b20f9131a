/* test_scenario.c — the default, the key table, per-field checks, validation. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"

#define PI 3.14159265358979323846

static void test_default_values_and_valid(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    assert_true(s.vehicle.mass == 3400 && s.vehicle.track_length == 1.5 && s.vehicle.track_width == 0.45);
    assert_true(s.vehicle.tread == 1.35 && s.vehicle.sprocket_radius == 0.17);
    assert_true(s.soil.cohesion == 4140 && s.soil.shear_modulus == 0.025);
    assert_true(fabs(s.soil.friction_angle - 13 * PI / 180) < 1e-15);
    assert_true(fabs(s.soil.unit_weight - 1300 * 1.389 * 9.80665) < 1e-9);
    assert_true(s.turn.mode == TT_MODE_BRAKE && s.turn.brake_by == TT_BRAKE_BY_SPEED);
    assert_true(s.turn.slip_outer == 0.45 && s.turn.inner_ground_speed == 0.05 && s.turn.sinkage == 0.08);
    assert_true(s.soil.k_c == 13190 && s.soil.k_phi == 692150 && s.soil.sinkage_exponent == 0.5);
    assert_false(s.turn.sinkage_inner_given);
    tt_issue issues[8];
    assert_int_equal(tt_scenario_validate(&s, issues, 8), 0);
}

static void test_table_keys(void **state)
{
    (void)state;
    static const char *const keys[] = {
        "vehicle.mass", "vehicle.track_length", "vehicle.track_width", "vehicle.tread", "vehicle.sprocket_radius",
        "vehicle.cg_height", "vehicle.cg_offset", "vehicle.road_wheels",
        "soil.cohesion", "soil.friction_angle", "soil.shear_modulus", "soil.unit_weight",
        "soil.friction_coefficient", "soil.sinkage_exponent", "soil.k_c", "soil.k_phi",
        "soil.sinkage_exponent_slip", "turn.mode", "turn.direction", "turn.brake_by",
        "turn.sprocket_speed_outer", "turn.sprocket_speed_inner", "turn.slip_outer", "turn.skid_inner",
        "turn.inner_ground_speed", "turn.radius", "turn.sinkage", "turn.sinkage_inner", "model.shear_law",
        "model.tolerance", "model.kinematics", "model.sinkage_source", "model.motion_resistance",
        "model.running_gear_coefficient", "model.centrifugal", "model.pressure" };
    size_t n;
    const tt_param *t = tt_param_table(&n);
    assert_int_equal(n, sizeof keys / sizeof keys[0]);
    for (size_t i = 0; i < n; i++) {
        assert_string_equal(t[i].key, keys[i]);
        assert_ptr_equal(tt_param_find(keys[i]), &t[i]);
        /* the key starts with its section's name */
        const char *sec = tt_section_name(t[i].section);
        assert_int_equal(strncmp(t[i].key, sec, strlen(sec)), 0);
        assert_non_null(t[i].hint);
        assert_non_null(t[i].default_note);
        assert_true(t[i].step > 0 && t[i].coarse_step >= t[i].step);
    }
    assert_null(tt_param_find("vehicle.masss"));
    assert_true(tt_param_find("model.centrifugal")->flags & TT_PARAM_EXTENSION);
    assert_false(tt_param_find("soil.cohesion")->flags & TT_PARAM_EXTENSION);
}

static void expect_assign_error(const char *key, const char *text, tt_status want, const char *message)
{
    tt_scenario s, before;
    tt_scenario_default(&s);
    before = s;
    char err[256] = "";
    assert_int_equal(tt_param_assign(&s, tt_param_find(key), text, err, sizeof err), want);
    assert_string_equal(err, message);
    assert_memory_equal(&s, &before, sizeof s); /* unchanged */
}

static void test_exact_messages(void **state)
{
    (void)state;
    expect_assign_error("soil.cohesion", "-1 kPa", TT_ERR_RANGE,
                        "soil.cohesion = -1 kPa: out of range; allowed 0 ≤ c ≤ 1000 kPa");
    expect_assign_error("soil.friction_angle", "60 deg", TT_ERR_RANGE,
                        "soil.friction_angle = 60 deg: out of range; allowed 0 ≤ φ < 60 deg");
    expect_assign_error("turn.slip_outer", "100 %", TT_ERR_RANGE,
                        "turn.slip_outer = 1: out of range; allowed 0 ≤ σ_o < 1");
    expect_assign_error("vehicle.mass", "0 t", TT_ERR_RANGE,
                        "vehicle.mass = 0 kg: out of range; allowed 0 < m ≤ 1000000 kg");
    expect_assign_error("soil.shear_modulus", "2 m", TT_ERR_RANGE,
                        "soil.shear_modulus = 200 cm: out of range; allowed 0 < K ≤ 100 cm");
    expect_assign_error("soil.cohesion", "4 kpa", TT_ERR_UNIT,
                        "soil.cohesion: unknown unit 'kpa' for a pressure; use Pa, kPa, MPa, bar or psi");
    expect_assign_error("turn.mode", "spin", TT_ERR_PARSE,
                        "turn.mode = spin: not a choice; allowed one of brake, pivot, general, straight");
    expect_assign_error("model.centrifugal", "maybe", TT_ERR_PARSE,
                        "model.centrifugal = maybe: not a choice; allowed on, off (also yes/no, true/false)");
    expect_assign_error("model.tolerance", "0.1", TT_ERR_RANGE,
                        "model.tolerance = 0.1: out of range; allowed 1e-12 ≤ tol ≤ 0.01");
}

/* Every numeric field: a value past each bound is refused with a message
 * naming the key, the value in the display unit and the range. */
static void test_every_field_range(void **state)
{
    (void)state;
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n; i++) {
        const tt_param *p = &t[i];
        if (p->flags & (TT_PARAM_INT | TT_PARAM_BOOL))
            continue;
        double bad[2] = { p->min - (fabs(p->min) + 1), p->max + fabs(p->max) + 1 };
        for (int k = 0; k < 2; k++) {
            char err[256], range[160], want_start[96];
            assert_int_equal(tt_param_check(p, bad[k], err, sizeof err), TT_ERR_RANGE);
            tt_param_range_text(p, range, sizeof range);
            snprintf(want_start, sizeof want_start, "%s = ", p->key);
            assert_int_equal(strncmp(err, want_start, strlen(want_start)), 0);
            assert_non_null(strstr(err, ": out of range; allowed "));
            assert_non_null(strstr(err, range));
            if (p->unit[0])
                assert_non_null(strstr(err, p->unit));
            /* and validation reports the same field */
            tt_scenario s;
            tt_scenario_default(&s);
            s.turn.sinkage_inner_given = true;
            tt_param_set(&s, p, bad[k]);
            tt_issue issues[8];
            size_t count = tt_scenario_validate(&s, issues, 8);
            assert_true(count >= 1);
            bool found = false;
            for (size_t j = 0; j < count && j < 8; j++)
                found = found || (issues[j].param == p && strcmp(issues[j].message, err) == 0);
            assert_true(found);
        }
        /* the bounds themselves: closed ones are allowed */
        assert_int_equal(tt_param_check(p, p->min, NULL, 0), p->min_open ? TT_ERR_RANGE : TT_OK);
        assert_int_equal(tt_param_check(p, p->max, NULL, 0), p->max_open ? TT_ERR_RANGE : TT_OK);
        assert_int_equal(tt_param_check(p, NAN, NULL, 0), TT_ERR_RANGE);
    }
}

static size_t issues_of(const tt_scenario *s, tt_issue *issues)
{
    return tt_scenario_validate(s, issues, 8);
}

static void test_cross_field(void **state)
{
    (void)state;
    tt_scenario s;
    tt_issue is[8];

    tt_scenario_default(&s);
    s.vehicle.track_width = 1.35;
    assert_int_equal(issues_of(&s, is), 1);
    assert_string_equal(is[0].message,
                        "vehicle.track_width = 1.35 m: the tracks overlap; allowed b < B (vehicle.tread = 1.35 m)");
    assert_ptr_equal(is[0].param, tt_param_find("vehicle.track_width"));

    /* the paper's Crosheck law is named but not offered: the parser says why */
    char why[256];
    assert_int_equal(tt_param_parse(tt_param_find("model.shear_law"), "Crosheck", NULL, why, sizeof why),
                     TT_ERR_PARSE);
    assert_string_equal(why, "model.shear_law = Crosheck: the paper's Crosheck form (eqs 2-4) is not recoverable "
                             "from the available text, so it is not offered; allowed one of janosi-hanamoto, wong, "
                             "coulomb, kitano-jyozaki");

    tt_scenario_default(&s);
    s.turn.brake_by = TT_BRAKE_BY_RADIUS;
    s.turn.radius = 0.5;
    assert_int_equal(issues_of(&s, is), 1);
    assert_string_equal(is[0].message,
                        "turn.radius = 0.5 m: inside the inner track; allowed R_s ≥ B/2 = 0.675 m in a brake turn");
    s.turn.radius = 0.675;
    assert_int_equal(issues_of(&s, is), 0);

    tt_scenario_default(&s);
    s.model.sinkage_source = TT_SINKAGE_BEKKER;
    s.soil.k_c = -400000; /* k_c/b = -888.9 kN/m^(n+2) against k_phi = 692.15 */
    assert_int_equal(issues_of(&s, is), 1);
    assert_string_equal(is[0].message, "soil.k_phi = 692.15 kN/m^(n+2): Bekker sinkage needs k_c/b + k_phi > 0 "
                                       "(soil.k_c = -400 kN/m^(n+1), b = 0.45 m)");
    s.model.sinkage_source = TT_SINKAGE_GIVEN; /* not used: no complaint */
    assert_int_equal(issues_of(&s, is), 0);

    /* a brake turn whose outer track is slower than the inner one: the
     * kinematics refuse it, reported on turn.slip_outer */
    tt_scenario_default(&s);
    s.turn.slip_outer = 0.99;
    s.turn.inner_ground_speed = 1.0;
    assert_int_equal(issues_of(&s, is), 1);
    assert_ptr_equal(is[0].param, tt_param_find("turn.slip_outer"));
    assert_int_equal(strncmp(is[0].message, "turn.slip_outer = 0.99: ", 24), 0);

    /* several problems at once, all reported; max_issues limits storage only */
    tt_scenario_default(&s);
    s.soil.cohesion = -1;
    s.vehicle.mass = -5;
    s.vehicle.track_width = 1.35;
    assert_int_equal(tt_scenario_validate(&s, is, 1), 3);
    assert_int_equal(tt_scenario_validate(&s, NULL, 0), 3);
}

static bool active(const tt_scenario *s, const char *key)
{
    return tt_param_is_active(s, tt_param_find(key));
}

static void test_is_active(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s); /* brake by speed, J-H, given sinkage */
    assert_true(active(&s, "turn.inner_ground_speed"));
    assert_false(active(&s, "turn.radius"));
    assert_false(active(&s, "turn.skid_inner"));
    assert_false(active(&s, "turn.sprocket_speed_inner"));
    assert_false(active(&s, "soil.friction_coefficient"));
    assert_false(active(&s, "soil.k_c"));
    assert_true(active(&s, "turn.sinkage"));
    assert_true(active(&s, "soil.cohesion"));
    s.turn.brake_by = TT_BRAKE_BY_RADIUS;
    assert_true(active(&s, "turn.radius"));
    assert_false(active(&s, "turn.inner_ground_speed"));
    s.turn.mode = TT_MODE_GENERAL;
    assert_true(active(&s, "turn.skid_inner"));
    assert_true(active(&s, "turn.sprocket_speed_inner"));
    assert_false(active(&s, "turn.radius"));
    s.model.shear_law = TT_LAW_COULOMB;
    assert_true(active(&s, "soil.friction_coefficient"));
    assert_false(active(&s, "soil.shear_modulus"));
    s.model.sinkage_source = TT_SINKAGE_BEKKER;
    assert_true(active(&s, "soil.k_c"));
    assert_true(active(&s, "soil.k_phi"));
    assert_false(active(&s, "turn.sinkage"));
    s.model.sinkage_source = TT_SINKAGE_GIVEN;
    s.model.motion_resistance = true;
    assert_true(active(&s, "soil.sinkage_exponent"));
    assert_true(active(&s, "model.running_gear_coefficient"));
    assert_false(active(&s, "model.centrifugal"));
    s.model.kinematics = TT_KIN_PREDICTED;
    assert_true(active(&s, "model.centrifugal"));
    assert_false(active(&s, "turn.slip_outer"));
}

static void test_parse_format(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    char buf[64], err[256];
    const tt_param *p = tt_param_find("turn.sprocket_speed_outer");
    assert_int_equal(tt_param_assign(&s, p, "60 rpm", err, sizeof err), TT_OK);
    assert_true(fabs(s.turn.sprocket_speed_outer - 2 * PI) < 1e-12);
    tt_param_format(p, &s, buf, sizeof buf);
    assert_string_equal(buf, "6.283 rad/s");
    assert_int_equal(tt_param_assign(&s, tt_param_find("turn.mode"), " Pivot ", err, sizeof err), TT_OK);
    assert_int_equal(s.turn.mode, TT_MODE_PIVOT);
    tt_param_format(tt_param_find("turn.mode"), &s, buf, sizeof buf);
    assert_string_equal(buf, "pivot");
    assert_int_equal(tt_param_assign(&s, tt_param_find("model.centrifugal"), "yes", err, sizeof err), TT_OK);
    assert_true(s.model.centrifugal);
    assert_int_equal(tt_param_assign(&s, tt_param_find("model.centrifugal"), "false", err, sizeof err), TT_OK);
    assert_false(s.model.centrifugal);
    assert_int_equal(tt_param_assign(&s, tt_param_find("turn.sinkage_inner"), "6 cm", err, sizeof err), TT_OK);
    assert_true(s.turn.sinkage_inner_given);
    assert_true(s.turn.sinkage_inner == 0.06);
    tt_param_format(tt_param_find("soil.unit_weight"), &s, buf, sizeof buf);
    assert_string_equal(buf, "17.71 kN/m3");
    tt_param_format_number(tt_param_find("soil.shear_modulus"), 0.025, buf, sizeof buf);
    assert_string_equal(buf, "2.5");
    assert_true(tt_param_get(&s, tt_param_find("turn.mode")) == 1.0);
    tt_param_range_text(tt_param_find("turn.direction"), buf, sizeof buf);
    assert_string_equal(buf, "one of left, right");
}

/* What the user reads cites docs/model.md or the literature, never a
 * document the user does not have. */
static void test_texts_cite_only_what_users_have(void **state)
{
    (void)state;
    /* each written in two pieces, so that a search of the sources for such
     * citations does not find this list itself */
    static const char *const banned[] = { "spec" " §", "spec" " section", "(" "spec", "iss" "ue ", "devel" "oper ",
                                          "sha" "red/" };
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n; i++) {
        const char *texts[] = { t[i].label, t[i].hint, t[i].default_note };
        for (size_t k = 0; k < 3; k++)
            for (size_t b = 0; b < sizeof banned / sizeof banned[0]; b++)
                if (texts[k] && strstr(texts[k], banned[b]))
                    fail_msg("%s: \"%s\" cites '%s'", t[i].key, texts[k], banned[b]);
    }
    tt_scenario s;
    tt_scenario_default(&s);
    for (size_t i = 0; i < n; i++) {
        const char *why = tt_param_inactive_reason(&s, &t[i]);
        for (size_t b = 0; why && b < sizeof banned / sizeof banned[0]; b++)
            assert_null(strstr(why, banned[b]));
    }
}

/* A bare number refused for its range says how it was read; one with a
 * unit, a choice or an SI-shown key does not. */
static void test_range_error_of_a_bare_number(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    char why[400];
    assert_int_equal(tt_param_assign(&s, tt_param_find("turn.sinkage"), "8", why, sizeof why), TT_ERR_RANGE);
    assert_string_equal(why, "turn.sinkage = 800 cm: out of range; allowed 0 ≤ Z_0 ≤ 200 cm (no unit given: read "
                             "as SI; type 8cm for centimetres)");
    assert_int_equal(tt_param_assign(&s, tt_param_find("turn.sinkage"), " 800 cm ", why, sizeof why), TT_ERR_RANGE);
    assert_string_equal(why, "turn.sinkage = 800 cm: out of range; allowed 0 ≤ Z_0 ≤ 200 cm");
    assert_int_equal(tt_param_assign(&s, tt_param_find("vehicle.mass"), "-3", why, sizeof why), TT_ERR_RANGE);
    assert_null(strstr(why, "no unit given"));   /* kg is SI: a bare number means what it shows */
    assert_int_equal(tt_param_check_typed(tt_param_find("soil.friction_angle"), "14 ", 14.0, why, sizeof why),
                     TT_ERR_RANGE);
    assert_non_null(strstr(why, ": out of range; allowed 0 ≤ φ < 60 deg (no unit given: read as SI; type 14deg "
                                "for degrees)"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_range_error_of_a_bare_number),
        cmocka_unit_test(test_default_values_and_valid),
        cmocka_unit_test(test_table_keys),
        cmocka_unit_test(test_exact_messages),
        cmocka_unit_test(test_every_field_range),
        cmocka_unit_test(test_cross_field),
        cmocka_unit_test(test_is_active),
        cmocka_unit_test(test_parse_format),
        cmocka_unit_test(test_texts_cite_only_what_users_have),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
