/* test_bekker.c — extension E2 (Bekker sinkage, compaction resistance)
 * and E3 (slip-sinkage): closed forms, inverse relation, the integral
 * definition of R_c, limits and refusals. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "bekker.h"
#include "track.h"

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* Wong's "Clayey soil (Thailand)" at 38 % water: n = 0.5, k_c = 13.19 kN/m^1.5,
 * k_phi = 692.15 kN/m^2.5 (J. Y. Wong, Theory of Ground Vehicles, Table 2.3). */
static tt_soil thai_clay(void)
{
    tt_soil s = {0};
    s.cohesion = 4140.0;
    s.friction_angle = 13.0 * M_PI / 180.0;
    s.sinkage_exponent = 0.5;
    s.k_c = 13.19e3;
    s.k_phi = 692.15e3;
    return s;
}

static void test_sinkage_closed_form_thai_clay(void **state)
{
    (void)state;
    tt_soil s = thai_clay();
    double p = 3400.0 * TT_GRAVITY / 2.0 / (0.45 * 1.5);   /* 24.70 kPa */
    double z = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 0.0, &z), TT_OK);
    /* n = 0.5: z0 = (p/(k_c/b + k_phi))^2, worked by hand: 1.1718 mm */
    double k = 13.19e3 / 0.45 + 692.15e3;
    assert_true(rel(z, (p / k) * (p / k)) < 1e-14);
    assert_true(fabs(z - 1.1718e-3) < 1e-6);
    /* the inverse: Bekker's pressure at that sinkage is p again */
    assert_true(rel(k * pow(z, s.sinkage_exponent), p) < 1e-13);
}

static void test_sinkage_linear_soil(void **state)
{
    (void)state;
    tt_soil s = {.sinkage_exponent = 1.0, .k_c = 0.0, .k_phi = 1e6};
    double z = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, 5e4, 0.5, 0.0, &z), TT_OK);
    assert_true(rel(z, 0.05) < 1e-15);
    /* zero pressure, zero sinkage */
    assert_int_equal(tt_bekker_sinkage(&s, 0.0, 0.5, 0.0, &z), TT_OK);
    assert_true(z == 0.0);
}

static void test_narrower_track_sinks_deeper(void **state)
{
    (void)state;
    tt_soil s = thai_clay();
    double wide = 0.0, narrow = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, 3e4, 0.60, 0.0, &wide), TT_OK);
    assert_int_equal(tt_bekker_sinkage(&s, 3e4, 0.20, 0.0, &narrow), TT_OK);
    assert_true(narrow < wide); /* k_c/b grows as b shrinks: stiffer, so less sinkage */
    s.k_c = -13.19e3;            /* a negative k_c (some sands) reverses it */
    assert_int_equal(tt_bekker_sinkage(&s, 3e4, 0.60, 0.0, &wide), TT_OK);
    assert_int_equal(tt_bekker_sinkage(&s, 3e4, 0.20, 0.0, &narrow), TT_OK);
    assert_true(narrow > wide);
}

/* R_c is the compaction work per unit travel: b * integral_0^z0 k z^n dz.
 * Check the closed form against composite Simpson on the definition. */
static void test_compaction_resistance_is_the_integral(void **state)
{
    (void)state;
    tt_soil s = thai_clay();
    s.sinkage_exponent = 0.7;
    const double b = 0.45, z0 = 0.06;
    double k = s.k_c / b + s.k_phi;
    const int n = 20000;
    double h = z0 / n, sum = 0.0;
    for (int i = 0; i <= n; i++) {
        double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        sum += w * k * pow(i * h, s.sinkage_exponent);
    }
    double simpson = b * sum * h / 3.0;
    double rc = tt_bekker_compaction_resistance(&s, b, z0, 0.0);
    assert_true(rel(rc, simpson) < 1e-6);
    /* by hand: b k z0^1.7/1.7 */
    assert_true(rel(rc, b * k * pow(z0, 1.7) / 1.7) < 1e-14);
    /* no rut, no resistance */
    assert_true(tt_bekker_compaction_resistance(&s, b, 0.0, 0.0) == 0.0);
}

/* E3: n = n0 + n1*slip. With n1 = 0 slip is ignored; with n1 > 0 and
 * p/k < 1 (always, for a sinkage below 1 m) a larger n means a deeper rut. */
static void test_slip_sinkage(void **state)
{
    (void)state;
    tt_soil s = thai_clay();
    double p = 2.5e4, z0 = 0, z5 = 0, z1 = 0, zclip = 0;
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 0.0, &z0), TT_OK);
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 0.5, &z5), TT_OK);
    assert_true(z5 == z0);
    s.sinkage_exponent_slip = 0.4;
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 0.5, &z5), TT_OK);
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 1.0, &z1), TT_OK);
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, 3.0, &zclip), TT_OK);
    double k = s.k_c / 0.45 + s.k_phi;
    assert_true(rel(z5, pow(p / k, 1.0 / 0.7)) < 1e-14);
    assert_true(z0 < z5 && z5 < z1);
    assert_true(zclip == z1);      /* slip is clipped into [0, 1] */
    /* a skid of -0.5 (reverse-driven track) uses |slip| */
    double zneg = 0;
    assert_int_equal(tt_bekker_sinkage(&s, p, 0.45, -0.5, &zneg), TT_OK);
    assert_true(zneg == z5);
    /* compaction resistance uses the same exponent */
    double rc = tt_bekker_compaction_resistance(&s, 0.45, z5, 0.5);
    assert_true(rel(rc, 0.45 * k * pow(z5, 1.7) / 1.7) < 1e-14);
}

static void test_refusals(void **state)
{
    (void)state;
    tt_soil s = thai_clay();
    double z = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, 1e4, 0.0, 0.0, &z), TT_ERR_INVALID);
    assert_int_equal(tt_bekker_sinkage(&s, -1.0, 0.45, 0.0, &z), TT_ERR_INVALID);
    assert_int_equal(tt_bekker_sinkage(&s, NAN, 0.45, 0.0, &z), TT_ERR_INVALID);
    s.sinkage_exponent = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, 1e4, 0.45, 0.0, &z), TT_ERR_INVALID);
    s = thai_clay();
    s.k_c = -1e6;
    s.k_phi = 0.0;
    assert_int_equal(tt_bekker_sinkage(&s, 1e4, 0.45, 0.0, &z), TT_ERR_INVALID);
}

static void test_track_sinkage_source(void **state)
{
    (void)state;
    tt_scenario s = {0};
    s.vehicle.mass = 3400;
    s.vehicle.track_length = 1.5;
    s.vehicle.track_width = 0.45;
    s.soil = thai_clay();
    s.turn.sinkage = 0.08;
    s.turn.sinkage_inner = 0.05;
    double z = 0.0;
    tt_track_state even;
    tt_track_state_paper(&s, &even);
    s.model.sinkage_source = TT_SINKAGE_GIVEN;
    assert_int_equal(tt_track_sinkage(&s, &even, false, 0.4, &z), TT_OK);
    assert_true(z == 0.08);
    assert_int_equal(tt_track_sinkage(&s, &even, true, 1.0, &z), TT_OK);
    assert_true(z == 0.08);          /* inner sinks like the outer unless given */
    s.turn.sinkage_inner_given = true;
    assert_int_equal(tt_track_sinkage(&s, &even, true, 1.0, &z), TT_OK);
    assert_true(z == 0.05);
    s.model.sinkage_source = TT_SINKAGE_BEKKER;
    assert_int_equal(tt_track_sinkage(&s, &even, false, 0.4, &z), TT_OK);
    assert_true(fabs(z - 1.1718e-3) < 1e-6);
    /* textbook clay under a harvester: millimetres, and the program says so */
    char note[256];
    assert_true(tt_bekker_sinkage_note(z, note, sizeof note) > 0);
    assert_non_null(strstr(note, "1.2 mm"));
    assert_int_equal(tt_bekker_sinkage_note(0.08, note, sizeof note), 0);
    assert_string_equal(note, "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sinkage_closed_form_thai_clay),
        cmocka_unit_test(test_sinkage_linear_soil),
        cmocka_unit_test(test_narrower_track_sinks_deeper),
        cmocka_unit_test(test_compaction_resistance_is_the_integral),
        cmocka_unit_test(test_slip_sinkage),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_track_sinkage_source),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
