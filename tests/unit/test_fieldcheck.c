/* test_fieldcheck.c — extension E6: CSV parsing and its errors, MAPE
 * against exactly known perturbations, calibration recovering a known K
 * from model-made data, the warning when c and phi cannot be told apart,
 * the predicted 90 % band, and the batch report's exit codes. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>
#include <cmocka.h>

#include "fieldcheck.h"
#include "fieldcheck_report.h"

#ifndef TT_SOURCE_DIR
#define TT_SOURCE_DIR "."
#endif
#define EXAMPLE TT_SOURCE_DIR "/tests/data/field-example.csv"

static tt_status parse(const char *text, tt_fieldcheck_data *d, char *err, size_t len)
{
    return tt_fieldcheck_parse(text, strlen(text), d, err, len);
}

static void test_example_file(void **state)
{
    (void)state;
    tt_fieldcheck_data d;
    char err[512];
    assert_int_equal(tt_fieldcheck_load(EXAMPLE, &d, err, sizeof err), TT_OK);
    assert_int_equal(d.nruns, 10);
    assert_string_equal(d.runs[0].label, "R01");
    assert_true(d.runs[0].has_T_outer && d.runs[0].has_T_inner);
    assert_true(d.runs[0].T_outer == 572.5);
    tt_scenario base, s;
    tt_scenario_default(&base);
    assert_int_equal(tt_fieldcheck_run_scenario(&d, 0, &base, &s, err, sizeof err), TT_OK);
    assert_true(fabs(s.turn.sinkage - 0.06) < 1e-15);        /* "6 cm" */
    assert_true(s.turn.slip_outer == 0.25);
    assert_true(s.turn.inner_ground_speed == 0.03);
    assert_int_equal(s.turn.mode, TT_MODE_BRAKE);
    assert_int_equal(tt_fieldcheck_run_scenario(&d, 6, &base, &s, err, sizeof err), TT_OK);
    assert_int_equal(s.turn.mode, TT_MODE_PIVOT);
    assert_true(s.turn.inner_ground_speed == base.turn.inner_ground_speed); /* empty cell: base */
    tt_fieldcheck_free(&d);
}

static void expect_error(const char *text, tt_status want, const char *needle)
{
    tt_fieldcheck_data d;
    char err[512] = "";
    tt_status st = parse(text, &d, err, sizeof err);
    if (st != want || !strstr(err, needle))
        fprintf(stderr, "    got %d '%s', wanted %d '%s'\n", st, err, want, needle);
    assert_int_equal(st, want);
    assert_non_null(strstr(err, needle));
    assert_int_equal(d.nruns, 0);
    assert_null(d.runs);
}

static void test_parse_errors(void **state)
{
    (void)state;
    expect_error("", TT_ERR_FORMAT, "no header");
    expect_error("run,mode,slip_outer,sinkage,T_outer\n\x1b]0;x\x07a,brake,0.4,0.08,500\n", TT_ERR_FORMAT,
                 "line 2: control character (byte 0x1B at column 1); the file must be UTF-8 text");
    expect_error("run,mode,slip_outer,sinkage,T_outer\nn\xf6rdlich,brake,0.4,0.08,500\n", TT_ERR_FORMAT,
                 "line 2: invalid UTF-8 (byte 0xF6 at column 2); the file must be UTF-8 text");
    /* a binary file: the NUL byte is named with its column, like any other byte refused */
    const char nul[] = "run,mode,slip_outer,sinkage,T_outer\nR1,brake,0\0.4,0.08,500\n";
    tt_fieldcheck_data d;
    char err[512];
    assert_int_equal(tt_fieldcheck_parse(nul, sizeof nul - 1, &d, err, sizeof err), TT_ERR_FORMAT);
    assert_string_equal(err, "line 2: NUL byte (byte 0x00 at column 11); the file must be UTF-8 text");
    assert_null(d.runs);
    expect_error("# only a comment\n", TT_ERR_FORMAT, "no header");
    expect_error("mode,slip_outer,sinkage,T_outer\n", TT_ERR_FORMAT, "no runs");
    expect_error("mode,slip_outr,sinkage,T_outer\nbrake,0.3,0.08,500\n", TT_ERR_UNKNOWN_KEY,
                 "line 1: unknown column 'slip_outr'");
    expect_error("mode,sinkage,T_outer\nbrake,0.08,500\n", TT_ERR_FORMAT, "line 1: the header has no column slip_outer");
    expect_error("mode,slip_outer,sinkage\nbrake,0.3,0.08\n", TT_ERR_FORMAT, "no column T_outer or T_inner");
    expect_error("mode,slip_outer,sinkage,T_outer,T_outer\n", TT_ERR_FORMAT, "appears twice");
    expect_error("mode,slip_outer,sinkage,T_outer\n\nbrake,0.3,8 furlong,500\n", TT_ERR_UNIT, "line 3:");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,1.3,0.08,500\n", TT_ERR_RANGE,
                 "line 2: turn.slip_outer = 1.3");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08\n", TT_ERR_FORMAT,
                 "line 2: 3 fields where the header has 4");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08,abc\n", TT_ERR_PARSE, "line 2: T_outer");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08,0\n", TT_ERR_RANGE,
                 "line 2: T_outer = 0 N·m: out of range; allowed 0.001 N·m ≤ |T| ≤ 1e+09 N·m (a measured magnitude; "
                 "0 gives no percentage error)");
    /* no torque so large that the errors overflow (the JSON had "rms": inf), none so small that
     * the error in % has 300 digits */
    expect_error("mode,slip_outer,sinkage,T_outer\nstraight,0.3,0.08,500\n", TT_ERR_RANGE,
                 "line 2: mode = straight: a field-check run is a turn (brake, pivot or general)");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08,1e308\n", TT_ERR_RANGE,
                 "line 2: T_outer = 1e+308 N·m: out of range");
    expect_error("mode,slip_outer,sinkage,T_inner\nbrake,0.3,0.08,1e-300\n", TT_ERR_RANGE,
                 "line 2: T_inner = 1e-300 N·m: out of range");
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08,\n", TT_ERR_FORMAT, "no measured torque");
    expect_error("mode,slip_outer,sinkage,T_outer\n,0.3,0.08,500\n", TT_ERR_FORMAT, "mode is empty");
    expect_error("mode,slip_outer,sinkage,T_outer\nsideways,0.3,0.08,500\n", TT_ERR_PARSE, "line 2:");
}

static void test_parse_tolerant(void **state)
{
    (void)state;
    /* BOM, CRLF, comments, blanks, quotes, units, case-insensitive names,
     * a full key column, torque units and a negative (braking) torque */
    const char *text = "\xEF\xBB\xBF# measured 2026\r\n"
                       "Run,MODE,slip_outer,skid_inner,sprocket_speed_inner,sinkage,soil.cohesion,T_outer,T_inner\r\n"
                       "\r\n"
                       "\"a, b\",general,0.2,0.1,30 rpm,8 cm,5 kPa,1.2 kN*m,-900\r\n";
    tt_fieldcheck_data d;
    char err[512] = "";
    assert_int_equal(parse(text, &d, err, sizeof err), TT_OK);
    assert_int_equal(d.nruns, 1);
    assert_string_equal(d.runs[0].label, "a, b");
    assert_int_equal(d.runs[0].line, 4);
    assert_true(d.runs[0].T_outer == 1200.0);
    assert_true(d.runs[0].T_inner == 900.0);
    tt_scenario base, s;
    tt_scenario_default(&base);
    assert_int_equal(tt_fieldcheck_run_scenario(&d, 0, &base, &s, err, sizeof err), TT_OK);
    assert_int_equal(s.turn.mode, TT_MODE_GENERAL);
    assert_true(fabs(s.turn.sprocket_speed_inner - M_PI) < 1e-12);    /* 30 rpm */
    assert_true(s.soil.cohesion == 5000.0);
    assert_true(s.model.kinematics == TT_KIN_IMPOSED);
    tt_fieldcheck_free(&d);
}

/* Model-made measurements: T_meas = factor * T_model, so the percentage
 * error of every run is exactly 1/factor - 1. */
static char *synthetic_csv(const tt_scenario *truth, double factor_o, double factor_i)
{
    static const double slips[6] = {0.2, 0.3, 0.4, 0.5, 0.35, 0.45};
    static const double sink[6] = {0.05, 0.06, 0.08, 0.10, 0.07, 0.09};
    static const int modes[6] = {TT_MODE_BRAKE, TT_MODE_BRAKE, TT_MODE_BRAKE, TT_MODE_BRAKE,
                                 TT_MODE_PIVOT, TT_MODE_PIVOT};
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    assert_non_null(buf);
    n += (size_t)snprintf(buf + n, cap - n, "run,mode,slip_outer,sinkage,T_outer,T_inner\n");
    for (int k = 0; k < 6; k++) {
        tt_scenario s = *truth;
        s.turn.mode = modes[k];
        s.turn.slip_outer = slips[k];
        s.turn.sinkage = sink[k];
        s.model.tolerance = 1e-10;
        tt_result r;
        assert_int_equal(tt_evaluate(&s, &r), TT_OK);
        n += (size_t)snprintf(buf + n, cap - n, "S%d,%s,%.17g,%.17g,%.17g,%.17g\n", k,
                              modes[k] == TT_MODE_BRAKE ? "brake" : "pivot", slips[k], sink[k],
                              factor_o * fabs(r.outer.T), factor_i * fabs(r.inner.T));
    }
    return buf;
}

static void test_mape_exact(void **state)
{
    (void)state;
    tt_scenario base;
    tt_scenario_default(&base);
    char *csv = synthetic_csv(&base, 1.1, 0.8);
    tt_fieldcheck_data d;
    char err[256];
    assert_int_equal(parse(csv, &d, err, sizeof err), TT_OK);
    tt_fieldcheck_prediction pred[6];
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict(&d, &base, pred, &sum);
    assert_int_equal(sum.failed, 0);
    assert_int_equal(sum.n_outer, 6);
    /* |1/1.1 - 1| = 9.0909 %, |1/0.8 - 1| = 25 % (to the integrals' 1e-6) */
    printf("    MAPE outer %.6f %% (exact 9.090909), inner %.6f %% (exact 25)\n", sum.mape_outer,
           sum.mape_inner);
    assert_true(fabs(sum.mape_outer - 100.0 / 11.0) < 1e-3);
    assert_true(fabs(sum.mape_inner - 25.0) < 1e-3);
    for (int k = 0; k < 6; k++)
        assert_true(fabs(pred[k].rel_outer - (1.0 / 1.1 - 1.0)) < 1e-5);
    tt_fieldcheck_free(&d);
    free(csv);
}

/* Exact data made with K = 1.2 cm and c = 3 kPa: fitting from the defaults
 * (2.5 cm, 4.14 kPa) recovers them, with small standard errors. */
static void test_calibration_recovers_truth(void **state)
{
    (void)state;
    tt_scenario truth, base;
    tt_scenario_default(&truth);
    tt_scenario_default(&base);
    truth.soil.shear_modulus = 0.012;
    char *csv = synthetic_csv(&truth, 1.0, 1.0);
    tt_fieldcheck_data d;
    char err[256];
    assert_int_equal(parse(csv, &d, err, sizeof err), TT_OK);
    tt_fieldcheck_calibration cal;
    tt_scenario fitted;
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K, &cal, &fitted, err, sizeof err), TT_OK);
    printf("    K fit: %.8g m (truth 0.012), rms %.3g -> %.3g N*m, %zu iterations, rcond %.2g\n",
           cal.value[0], cal.rms_before, cal.rms_after, cal.iterations, cal.rcond);
    assert_true(fabs(cal.value[0] - 0.012) < 1e-4 * 0.012);
    assert_true(fitted.soil.shear_modulus == cal.value[0]);
    assert_true(cal.rms_after < 1e-3 * cal.rms_before);
    assert_true(cal.determined);
    assert_string_equal(cal.warning, "");

    truth.soil.cohesion = 3000.0;
    free(csv);
    tt_fieldcheck_free(&d);
    csv = synthetic_csv(&truth, 1.0, 1.0);
    assert_int_equal(parse(csv, &d, err, sizeof err), TT_OK);
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K | TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err),
                     TT_OK);
    printf("    K, c fit: K %.8g m (0.012), c %.8g Pa (3000)\n", cal.value[0], cal.value[1]);
    assert_true(fabs(cal.value[0] - 0.012) < 1e-3 * 0.012);
    assert_true(fabs(cal.value[1] - 3000.0) < 1e-4 * 3000.0);
    free(csv);
    tt_fieldcheck_free(&d);
}

/* All runs at one load: c and phi enter almost only through c + p tan(phi),
 * so fitting both must come with the warning. */
static void test_calibration_warns_when_undetermined(void **state)
{
    (void)state;
    tt_fieldcheck_data d;
    char err[512];
    assert_int_equal(tt_fieldcheck_load(EXAMPLE, &d, err, sizeof err), TT_OK);
    tt_scenario base;
    tt_scenario_default(&base);
    tt_fieldcheck_calibration cal;
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K | TT_FIELDCHECK_FIT_C | TT_FIELDCHECK_FIT_PHI, &cal,
                                     NULL, err, sizeof err), TT_OK);
    printf("    c-phi correlation %.4f, rcond %.2g\n    warning: %s\n", cal.correlation_c_phi,
           cal.rcond, cal.warning);
    assert_false(cal.determined);
    assert_true(fabs(cal.correlation_c_phi) > 0.98);
    assert_non_null(strstr(cal.warning, "c and phi are almost interchangeable"));
    /* the noisy example cannot pin K down either: its torques change by ~1 %
     * over the plausible K range */
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K | TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err),
                     TT_OK);
    assert_false(cal.determined);
    assert_non_null(strstr(cal.warning, "K is not determined"));
    /* but c alone comes back near the 3.5 kPa the example was made with */
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err), TT_OK);
    assert_true(cal.determined);
    assert_true(fabs(cal.value[1] - 3500.0) < 3.0 * cal.std_error[1] + 100.0);
    tt_fieldcheck_free(&d);

    /* one torque, two parameters: refused */
    assert_int_equal(parse("mode,slip_outer,sinkage,T_outer\nbrake,0.3,0.08,500\n", &d, err, sizeof err),
                     TT_OK);
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K | TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err),
                     TT_ERR_INVALID);
    assert_non_null(strstr(err, "cannot determine"));
    tt_fieldcheck_free(&d);

    /* one run, two torques, one parameter: a fit, with a note that its ±
     * rests on one residual; the example's twenty torques need none */
    assert_int_equal(parse("mode,slip_outer,sinkage,T_outer,T_inner\nbrake,0.45,0.08,560,540\n", &d, err, sizeof err),
                     TT_OK);
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err), TT_OK);
    assert_true(cal.determined);
    assert_string_equal(cal.warning, "only 2 measured torques for 1 parameter (1 degree of freedom): the ± rests on so "
                                     "few residuals that it says little.");
    tt_fieldcheck_free(&d);
    assert_int_equal(tt_fieldcheck_load(EXAMPLE, &d, err, sizeof err), TT_OK);
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err), TT_OK);
    assert_null(strstr(cal.warning, "degree"));
    tt_fieldcheck_free(&d);

    /* one torque, one parameter: no residual, so the error is unknown; c
     * does change the torque, and the reason given must not say it does not */
    assert_int_equal(parse("mode,slip_outer,sinkage,T_outer\nbrake,0.45,0.08,560\n", &d, err, sizeof err), TT_OK);
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err), TT_OK);
    assert_false(cal.determined);
    assert_string_equal(cal.warning, "only 1 measured torque for 1 parameter: the fit has no redundancy and its errors "
                                     "are unknown.");
    tt_fieldcheck_free(&d);
}

/* Torques the model cannot reach by K (they fall as the slip rises, where
 * every K gives rising ones): K runs to the end of its range, and the fit
 * must say so rather than report a vanishing standard error. */
static void test_calibration_at_a_bound(void **state)
{
    (void)state;
    tt_fieldcheck_data d;
    char err[512];
    assert_int_equal(parse("run,mode,slip_outer,inner_ground_speed,sinkage,T_outer,T_inner\n"
                           "R1,brake,0.45,0.05,8 cm,600,600\n"
                           "R2,brake,0.30,0.05,8 cm,640,620\n"
                           "R3,brake,0.6,0.05,8 cm,560,570\n", &d, err, sizeof err), TT_OK);
    tt_scenario base;
    tt_scenario_default(&base);
    tt_fieldcheck_calibration cal;
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_K, &cal, NULL, err, sizeof err), TT_OK);
    printf("    K %.3g m, warning: %s\n", cal.value[0], cal.warning);
    assert_true(cal.at_bound[0]);
    assert_false(cal.determined);
    assert_true(isnan(cal.std_error[0]));
    assert_non_null(strstr(cal.warning, "K ran to the lower end of its range: not determined."));
    /* c alone can match them, inside its range: no warning */
    assert_int_equal(tt_fieldcheck_calibrate(&d, &base, TT_FIELDCHECK_FIT_C, &cal, NULL, err, sizeof err), TT_OK);
    assert_false(cal.at_bound[1]);
    assert_true(cal.determined);
    assert_true(cal.std_error[1] > 0.0 && cal.std_error[1] < 0.1 * cal.value[1]);
    tt_fieldcheck_free(&d);
}

static int report(const char *path, const char *format, char *out, size_t outlen, char *errs,
                  size_t errlen)
{
    FILE *o = fmemopen(out, outlen, "w"), *e = fmemopen(errs, errlen, "w");
    assert_non_null(o);
    assert_non_null(e);
    tt_scenario base;
    tt_scenario_default(&base);
    int rc = fieldcheck_report_run(path, &base, NULL, format, NULL, o, e);
    fclose(o);
    fclose(e);
    return rc;
}

/* The predicted 90 % band (E6 with uncertainty): runs measured exactly as
 * predicted are inside, runs 50 % off are outside; the counts add up. */
static void test_band_inside_outside(void **state)
{
    (void)state;
    tt_scenario base;
    tt_scenario_default(&base);
    tt_spread_set sp;
    tt_spread_clear(&sp);
    char err[256];
    assert_int_equal(tt_spread_assign(&sp, tt_param_find("soil.cohesion"), "0.4 kPa", err, sizeof err), TT_OK);
    for (int off = 0; off < 2; off++) {
        char *csv = synthetic_csv(&base, off ? 1.5 : 1.0, off ? 0.5 : 1.0);
        tt_fieldcheck_data d;
        assert_int_equal(parse(csv, &d, err, sizeof err), TT_OK);
        tt_fieldcheck_prediction pred[6];
        tt_fieldcheck_summary sum;
        tt_fieldcheck_predict(&d, &base, pred, &sum);
        tt_fieldcheck_band band[6];
        tt_fieldcheck_band_summary bs;
        assert_int_equal(tt_fieldcheck_bands(&d, &base, &sp, 200, 5, NULL, band, &bs, err, sizeof err), TT_OK);
        assert_int_equal(bs.n_outer, 6);
        assert_int_equal(bs.n_inner, 6);
        assert_int_equal(bs.inside_outer, off ? 0 : 6);
        assert_int_equal(bs.inside_inner, off ? 0 : 6);
        for (int k = 0; k < 6; k++) {
            assert_int_equal(band[k].n, 200);
            assert_true(band[k].q05_outer < pred[k].T_outer && pred[k].T_outer < band[k].q95_outer);
            /* c's elasticity of T is ~0.5: a 0.4/4.14 = 10 % sd gives a band of about -/+ 8 % */
            assert_true(band[k].q95_outer - band[k].q05_outer > 0.08 * pred[k].T_outer);
            assert_true(band[k].q95_outer - band[k].q05_outer < 0.25 * pred[k].T_outer);
        }
        tt_fieldcheck_free(&d);
        free(csv);
    }
    /* a spread that does not fit is refused for every run */
    sp.sd[tt_spread_row(tt_param_find("soil.cohesion"))] = -1.0;
    char *csv = synthetic_csv(&base, 1.0, 1.0);
    tt_fieldcheck_data d;
    assert_int_equal(parse(csv, &d, err, sizeof err), TT_OK);
    tt_fieldcheck_band band[6];
    tt_fieldcheck_band_summary bs;
    assert_int_equal(tt_fieldcheck_bands(&d, &base, &sp, 200, 5, NULL, band, &bs, err, sizeof err), TT_ERR_RANGE);
    assert_string_equal(err, "soil.cohesion: spread -0.001 kPa out of range; allowed 0 ≤ sd ≤ 1000 kPa (the width "
                             "of its range)");
    tt_fieldcheck_free(&d);
    free(csv);
}

static void test_report_exit_codes(void **state)
{
    (void)state;
    static char out[65536], errs[4096];
    assert_int_equal(report(EXAMPLE, "table", out, sizeof out, errs, sizeof errs), EX_OK);
    assert_non_null(strstr(out, "Mean absolute percentage error: outer"));
    assert_non_null(strstr(out, "1:1 line"));
    assert_non_null(strstr(out, "WARNING: the data cannot determine"));
    assert_int_equal(report(EXAMPLE, "json", out, sizeof out, errs, sizeof errs), EX_OK);
    assert_non_null(strstr(out, "\"mape_inner\""));
    assert_int_equal(report(EXAMPLE, "csv", out, sizeof out, errs, sizeof errs), EX_OK);
    assert_true(strncmp(out, "run,line,mode,", 14) == 0);
    assert_int_equal(report("/nonexistent/runs.csv", "table", out, sizeof out, errs, sizeof errs),
                     EX_NOINPUT);
    assert_non_null(strstr(errs, "/nonexistent/runs.csv"));
    /* the figure is figure_build_fieldcheck's (test_figure), not a format */
    assert_int_equal(report(EXAMPLE, "svg", out, sizeof out, errs, sizeof errs), EX_USAGE);
    assert_non_null(strstr(errs, "use table, csv or json"));
    assert_int_equal(report(EXAMPLE, "xml", out, sizeof out, errs, sizeof errs), EX_USAGE);

    char path[] = "/tmp/tt-fc-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs("mode,slip_outer,sinkage,T_outer\nbrake,0.3,8 cm,500\nbrake,0.3,8 km,500\n", f);
    fclose(f);
    assert_int_equal(report(path, "table", out, sizeof out, errs, sizeof errs), EX_DATAERR);
    assert_non_null(strstr(errs, ":3: turn.sinkage"));
    remove(path);
}

/* How the values were read is said: a bare number in a column shown in
 * another unit is SI, a negative torque counts by its magnitude. */
static void test_reading_notes(void **state)
{
    (void)state;
    tt_fieldcheck_data d;
    char err[512], note[600];
    assert_int_equal(parse("run,mode,slip_outer,inner_ground_speed,sinkage,T_outer,T_inner\n"
                           "R1,brake,0.45,0.05,1.5,560,550\n"
                           "R2,brake,0.45,0.05,0.08,-560,550\n"
                           "R3,brake,0.45,0.05,8cm,-540,-550 N*m\n"
                           "R4,brake,0.45,0.05,0.07,-1kN*m,550\n", &d, err, sizeof err), TT_OK);
    /* the magnitudes, as before */
    assert_true(d.runs[1].T_outer == 560.0 && d.runs[2].T_inner == 550.0 && d.runs[3].T_outer == 1000.0);
    assert_true(d.runs[0].value[3] == 1.5);   /* sinkage: SI, 1.5 m */
    assert_true(tt_fieldcheck_note(&d, 0, note, sizeof note));
    assert_string_equal(note, "turn.sinkage = 1.5 (line 2) is 1.5 m (no unit given: read as SI; type 1.5cm for "
                              "centimetres); so are 2 more values of the column");
    assert_true(tt_fieldcheck_note(&d, 1, note, sizeof note));
    assert_string_equal(note, "T_outer = -560 (line 3) is negative: its magnitude 560 N*m is used (the sign only "
                              "says drive or brake); so are 2 more values of the column");
    assert_true(tt_fieldcheck_note(&d, 2, note, sizeof note));
    assert_string_equal(note, "T_inner = -550 N*m (line 4) is negative: its magnitude 550 N*m is used (the sign "
                              "only says drive or brake)");
    assert_false(tt_fieldcheck_note(&d, 3, note, sizeof note));
    assert_string_equal(note, "");
    tt_fieldcheck_free(&d);
    /* units given, or 0 (the same in every unit), or a ratio: nothing to say */
    assert_int_equal(parse("mode,slip_outer,sinkage,T_outer,inner_ground_speed\nbrake,0.3,8 cm,500,0\n", &d, err,
                           sizeof err), TT_OK);
    assert_false(tt_fieldcheck_note(&d, 0, note, sizeof note));
    tt_fieldcheck_free(&d);
    /* a bare number out of range: the refusal says how it was read */
    expect_error("mode,slip_outer,sinkage,T_outer\nbrake,0.3,8,500\n", TT_ERR_RANGE,
                 "line 2: turn.sinkage = 800 cm: out of range; allowed 0 ≤ Z_0 ≤ 200 cm (no unit given: read as SI; "
                 "type 8cm for centimetres)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_example_file),
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_parse_tolerant),
        cmocka_unit_test(test_reading_notes),
        cmocka_unit_test(test_mape_exact),
        cmocka_unit_test(test_calibration_recovers_truth),
        cmocka_unit_test(test_calibration_warns_when_undetermined),
        cmocka_unit_test(test_calibration_at_a_bound),
        cmocka_unit_test(test_band_inside_outside),
        cmocka_unit_test(test_report_exit_codes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
