/* test_units.c — "number unit" parsing and formatting (core/units). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "testlocale.h"
#include "units.h"

#define PI 3.14159265358979323846

/* cmocka 1.1 only has a float-precision compare: this one keeps doubles. */
#define assert_double_equal(a, b, eps) assert_near_impl((a), (b), (eps), #a, __FILE__, __LINE__)
static void assert_near_impl(double a, double b, double eps, const char *what, const char *file, int line)
{
    if (!(fabs(a - b) <= eps)) {
        print_error("%s = %.17g, expected %.17g (tolerance %g)\n", what, a, b, eps);
        _fail(file, line);
    }
}

static double parse_ok(tt_quantity q, const char *text)
{
    double v = -12345;
    char err[200] = "";
    tt_status st = tt_units_parse(q, text, &v, err, sizeof err);
    if (st != TT_OK)
        fail_msg("'%s' refused: %s", text, err);
    return v;
}

static void test_each_unit(void **state)
{
    (void)state;
    assert_double_equal(parse_ok(TT_Q_LENGTH, "2.5 cm"), 0.025, 1e-15);
    assert_double_equal(parse_ok(TT_Q_LENGTH, "450 mm"), 0.45, 1e-15);
    assert_double_equal(parse_ok(TT_Q_LENGTH, "1.5"), 1.5, 0);
    assert_double_equal(parse_ok(TT_Q_LENGTH, "1 km"), 1000, 0);
    assert_double_equal(parse_ok(TT_Q_LENGTH, "10 in"), 0.254, 1e-15);
    assert_double_equal(parse_ok(TT_Q_LENGTH, "1 ft"), 0.3048, 1e-15);
    assert_double_equal(parse_ok(TT_Q_MASS, "3.4 t"), 3400, 1e-9);
    assert_double_equal(parse_ok(TT_Q_MASS, "500 g"), 0.5, 1e-15);
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "4.14 kPa"), 4140, 1e-9);
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "0.1 MPa"), 1e5, 1e-9);
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "1 bar"), 1e5, 0);
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "1 psi"), 6894.757293168361, 1e-9);
    assert_double_equal(parse_ok(TT_Q_ANGLE, "13 deg"), 13 * PI / 180, 1e-15);
    assert_double_equal(parse_ok(TT_Q_ANGLE, "13\xC2\xB0"), 13 * PI / 180, 1e-15);
    assert_double_equal(parse_ok(TT_Q_ANGLE, "0.5 rad"), 0.5, 0);
    assert_double_equal(parse_ok(TT_Q_ANGULAR_SPEED, "56 rpm"), 56 * 2 * PI / 60, 1e-13);
    assert_double_equal(parse_ok(TT_Q_ANGULAR_SPEED, "5.882 rad/s"), 5.882, 0);
    assert_double_equal(parse_ok(TT_Q_ANGULAR_SPEED, "180 deg/s"), PI, 1e-14);
    assert_double_equal(parse_ok(TT_Q_SPEED, "3.6 km/h"), 1.0, 1e-15);
    assert_double_equal(parse_ok(TT_Q_SPEED, "50 mm/s"), 0.05, 1e-15);
    assert_double_equal(parse_ok(TT_Q_UNIT_WEIGHT, "17.7 kN/m3"), 17700, 1e-9);
    assert_double_equal(parse_ok(TT_Q_UNIT_WEIGHT, "17.7 kN/m^3"), 17700, 1e-9);
    assert_double_equal(parse_ok(TT_Q_KC, "13.19 kN/m^(n+1)"), 13190, 1e-9);
    assert_double_equal(parse_ok(TT_Q_KC, "13.19 kN"), 13190, 1e-9);
    assert_double_equal(parse_ok(TT_Q_KPHI, "692.15 kN/m^(n+2)"), 692150, 1e-8);
    assert_double_equal(parse_ok(TT_Q_FORCE, "2 kN"), 2000, 0);
    assert_double_equal(parse_ok(TT_Q_MOMENT, "1.5 kN*m"), 1500, 0);
    assert_double_equal(parse_ok(TT_Q_MOMENT, "7 Nm"), 7, 0);
    assert_double_equal(parse_ok(TT_Q_POWER, "3 kW"), 3000, 0);
    assert_double_equal(parse_ok(TT_Q_RATIO, "45 %"), 0.45, 1e-16);
    assert_double_equal(parse_ok(TT_Q_RATIO, "0.45"), 0.45, 0);
    /* blanks around, none between number and unit, exponents, signs */
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "  12kPa \t"), 12000, 0);
    assert_double_equal(parse_ok(TT_Q_RATIO, "1e-6"), 1e-6, 0);
    assert_double_equal(parse_ok(TT_Q_ANGULAR_SPEED, "-2.5E1 rad/s"), -25, 0);
    assert_double_equal(parse_ok(TT_Q_LENGTH, ".5 m"), 0.5, 0);
}

static void expect_error(tt_quantity q, const char *text, tt_status want, const char *message)
{
    char err[200] = "";
    double v = 42;
    tt_status st = tt_units_parse(q, text, &v, err, sizeof err);
    assert_int_equal(st, want);
    assert_string_equal(err, message);
    assert_double_equal(v, 42, 0); /* untouched */
}

static void test_rejections(void **state)
{
    (void)state;
    expect_error(TT_Q_PRESSURE, "12 kpa", TT_ERR_UNIT, "unknown unit 'kpa' for a pressure; use Pa, kPa, MPa, bar or psi");
    expect_error(TT_Q_LENGTH, "3 kg", TT_ERR_UNIT, "unknown unit 'kg' for a length; use m, mm, cm, km, in or ft");
    expect_error(TT_Q_RATIO, "0.4 m", TT_ERR_UNIT, "unknown unit 'm' for a ratio; use no unit or %");
    /* a hexadecimal number and a decimal comma are named, not read as units */
    expect_error(TT_Q_MASS, "0x10", TT_ERR_PARSE, "'0x10' is hexadecimal; write the value in decimal");
    expect_error(TT_Q_MASS, "-0X1f kg", TT_ERR_PARSE, "'-0X1f kg' is hexadecimal; write the value in decimal");
    expect_error(TT_Q_LENGTH, "1,5 m", TT_ERR_PARSE,
                 "'1,5 m': write the decimal separator as a point ('.'), not a comma");
    expect_error(TT_Q_LENGTH, "10x", TT_ERR_UNIT, "unknown unit 'x' for a length; use m, mm, cm, km, in or ft");
    expect_error(TT_Q_PRESSURE, "", TT_ERR_PARSE,
                 "empty value; expected a number with an optional unit (Pa, kPa, MPa, bar or psi)");
    expect_error(TT_Q_PRESSURE, "   ", TT_ERR_PARSE,
                 "empty value; expected a number with an optional unit (Pa, kPa, MPa, bar or psi)");
    expect_error(TT_Q_LENGTH, "nan", TT_ERR_PARSE, "'nan' is not a finite number");
    expect_error(TT_Q_LENGTH, "-inf m", TT_ERR_PARSE, "'-inf m' is not a finite number");
    expect_error(TT_Q_LENGTH, "infinity", TT_ERR_PARSE, "'infinity' is not a finite number");
    expect_error(TT_Q_LENGTH, "abc", TT_ERR_PARSE, "'abc' is not a number");
    expect_error(TT_Q_LENGTH, "1.5 m m", TT_ERR_UNIT, "unknown unit 'm m' for a length; use m, mm, cm, km, in or ft");
    expect_error(TT_Q_LENGTH, "1e999", TT_ERR_RANGE, "'1e999' is too large to be a number here");
    expect_error(TT_Q_MASS, "1e308 t", TT_ERR_RANGE, "'1e308 t' is too large to be a number here");
    /* case matters where SI says so */
    double f;
    assert_int_equal(tt_units_factor(TT_Q_LENGTH, "Mm", &f), TT_ERR_UNIT);
    assert_int_equal(tt_units_factor(TT_Q_LENGTH, "mm", &f), TT_OK);
    assert_double_equal(f, 1e-3, 0);
}

/* A comma-decimal locale must not change how numbers read or print. */
static void test_c_locale_always(void **state)
{
    (void)state;
    assert_non_null(test_comma_locale(LC_ALL));
    char probe[16];
    snprintf(probe, sizeof probe, "%.1f", 1.5);
    assert_string_equal(probe, "1,5"); /* the locale is really active */
    assert_double_equal(parse_ok(TT_Q_PRESSURE, "4.14 kPa"), 4140, 1e-9);
    expect_error(TT_Q_PRESSURE, "4,14 kPa", TT_ERR_PARSE,
                 "'4,14 kPa': write the decimal separator as a point ('.'), not a comma");
    char buf[64];
    tt_units_format(buf, sizeof buf, TT_Q_PRESSURE, 4140, "kPa", 4);
    assert_string_equal(buf, "4.14 kPa");
    tt_units_format_exact(buf, sizeof buf, TT_Q_LENGTH, 0.1);
    assert_string_equal(buf, "0.1 m");
    setlocale(LC_ALL, "C");
}

static void test_format(void **state)
{
    (void)state;
    char buf[64];
    tt_units_format(buf, sizeof buf, TT_Q_ANGLE, 13 * PI / 180, "deg", 4);
    assert_string_equal(buf, "13 deg");
    tt_units_format(buf, sizeof buf, TT_Q_ANGLE, 13 * PI / 180, "\xC2\xB0", 4);
    assert_string_equal(buf, "13\xC2\xB0");
    tt_units_format(buf, sizeof buf, TT_Q_RATIO, 0.45, "%", 3);
    assert_string_equal(buf, "45 %");
    tt_units_format(buf, sizeof buf, TT_Q_MASS, 3400, "t", 3);
    assert_string_equal(buf, "3.4 t");
    tt_units_format(buf, sizeof buf, TT_Q_LENGTH, 0.025, "cm", 3);
    assert_string_equal(buf, "2.5 cm");
    tt_units_format(buf, sizeof buf, TT_Q_LENGTH, -0.0, NULL, 3);
    assert_string_equal(buf, "0 m");
    tt_units_format(buf, sizeof buf, TT_Q_LENGTH, NAN, "m", 3);
    assert_string_equal(buf, "n/a");
    assert_string_equal(tt_units_si_name(TT_Q_MOMENT), "N*m");
    assert_string_equal(tt_units_si_name(TT_Q_RATIO), "");
    tt_units_list(TT_Q_MASS, buf, sizeof buf);
    assert_string_equal(buf, "kg, g or t");
}

/* parse(format_exact(x)) == x bit for bit, over awkward values of every kind. */
static void test_round_trip(void **state)
{
    (void)state;
    const double values[] = { 0.1, 1.0 / 3.0, 2.0 / 3.0 * PI, 4140.000000000001, 1e-300, 5e-324, 1.7976931348623157e308,
                              -0.45, 17707.867905, 13 * PI / 180, 123456789.123456789 };
    for (int q = 0; q < TT_Q_CHOICE; q++) {
        for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
            char buf[96];
            tt_units_format_exact(buf, sizeof buf, (tt_quantity)q, values[i]);
            double back = 0;
            assert_int_equal(tt_units_parse((tt_quantity)q, buf, &back, NULL, 0), TT_OK);
            assert_true(back == values[i]);
            /* and through a display unit */
            tt_units_format_roundtrip(buf, sizeof buf, TT_Q_PRESSURE, values[i], "kPa");
            assert_int_equal(tt_units_parse(TT_Q_PRESSURE, buf, &back, NULL, 0), TT_OK);
            assert_true(back == values[i]);
        }
    }
    char buf[64];
    tt_units_format_exact(buf, sizeof buf, TT_Q_RATIO, 0.45);
    assert_string_equal(buf, "0.45"); /* shortest form, not 0.45000000000000001 */
    tt_units_format_roundtrip(buf, sizeof buf, TT_Q_PRESSURE, 4140, "kPa");
    assert_string_equal(buf, "4.14 kPa");
}

/* A bare number is SI; where the shown unit is another, the note says how
 * it was read (the calculator's :set, batch --set, --sweep, --uncertain,
 * presets and field-check CSV all use these words). */
static void test_bare_number_note(void **state)
{
    (void)state;
    char note[256], unit[32];
    assert_true(tt_units_bare_number_note(TT_Q_PRESSURE, "kPa", "4.14", note, sizeof note));
    assert_string_equal(note, "4.14 Pa (no unit given: read as SI; type 4.14kPa for kilopascal)");
    assert_true(tt_units_bare_number_note(TT_Q_LENGTH, "cm", " 1.5 ", note, sizeof note));
    assert_string_equal(note, "1.5 m (no unit given: read as SI; type 1.5cm for centimetres)");
    assert_true(tt_units_bare_number_note(TT_Q_ANGLE, "deg", "13", note, sizeof note));
    assert_string_equal(note, "13 rad (no unit given: read as SI; type 13deg for degrees)");
    /* a unit given, a unit that is SI, a ratio, a choice, not a number: nothing to say */
    assert_false(tt_units_bare_number_note(TT_Q_PRESSURE, "kPa", "4.14kPa", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_PRESSURE, "kPa", " 4.14 Pa ", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_MASS, "kg", "3400", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_MOMENT, "N·m", "560", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_RATIO, "", "0.45", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_CHOICE, "", "pivot", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_PRESSURE, "kPa", "inf", note, sizeof note));
    assert_false(tt_units_bare_number_note(TT_Q_PRESSURE, "kPa", "-0.0", note, sizeof note));   /* 0 is 0 */
    assert_string_equal(note, "");
    /* the hint alone, with what to type before the unit */
    assert_true(tt_units_no_unit_hint(TT_Q_PRESSURE, "kPa", "2:8:1", note, sizeof note));
    assert_string_equal(note, "no unit given: read as SI; type 2:8:1kPa for kilopascal");
    assert_true(tt_units_no_unit_hint(TT_Q_KC, "kN/m^(n+1)", "13", note, sizeof note));
    assert_string_equal(note, "no unit given: read as SI; type 13kN/m^(n+1)");
    assert_false(tt_units_no_unit_hint(TT_Q_SPEED, "m/s", "1", note, sizeof note));
    /* the unit as written */
    assert_true(tt_units_written("2kPa", unit, sizeof unit));
    assert_string_equal(unit, "kPa");
    assert_true(tt_units_written(" 8 cm ", unit, sizeof unit));
    assert_string_equal(unit, "cm");
    assert_true(tt_units_written("-1e-3", unit, sizeof unit));
    assert_string_equal(unit, "");
    assert_false(tt_units_written("kPa", unit, sizeof unit));
    assert_false(tt_units_written("", unit, sizeof unit));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_unit),
        cmocka_unit_test(test_rejections),
        cmocka_unit_test(test_c_locale_always),
        cmocka_unit_test(test_format),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_bare_number_note),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
