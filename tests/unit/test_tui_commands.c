/* test_tui_commands.c — the curses-free logic of the ':' command line:
 * completion candidates (what follows a :set key, :measure words), the
 * bare-number note of :set, :measure's torque parsing, the CSV of entered
 * runs (read back by the field-check parser), and the report wrapping. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"
#include "fieldcheck.h"
#include "model.h"
#include "textw.h"
#include "measure.h"

static bool has(const char **w, size_t n, const char *word)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(w[i], word) == 0) return true;
    return false;
}

static void test_complete_set_key_appends_eq(void **state)
{
    (void)state;
    const char *w[300];
    size_t n = 0;
    int append = 0;
    const char *line = "set soil.coh";
    assert_int_equal(commands_candidates(NULL, line, 4, w, 300, &n, &append), COMPLETE_WORDS);
    assert_int_equal(append, '=');
    assert_true(has(w, n, "soil.cohesion"));
    /* reset takes a key and a blank */
    assert_int_equal(commands_candidates(NULL, "reset soil.c", 6, w, 300, &n, &append), COMPLETE_WORDS);
    assert_int_equal(append, ' ');
}

static void test_complete_set_value_with_blanks(void **state)
{
    (void)state;
    const char *w[300];
    size_t n = 0;
    int append = 0;
    /* after "KEY=" and after "KEY = ": the key's choice words */
    const char *l1 = "set turn.mode=";
    commands_candidates(NULL, l1, (int)strlen(l1), w, 300, &n, &append);
    assert_true(has(w, n, "pivot"));
    assert_false(has(w, n, "soil.cohesion"));
    const char *l2 = "set turn.mode = ";
    commands_candidates(NULL, l2, (int)strlen(l2), w, 300, &n, &append);
    assert_true(has(w, n, "brake"));
    const char *l3 = ":set model.kinematics =pre";
    commands_candidates(NULL, l3, (int)strlen(l3) - 3, w, 300, &n, &append);
    assert_true(has(w, n, "predicted"));
    /* a numeric key has no words after '=' */
    const char *l4 = "set soil.cohesion = ";
    commands_candidates(NULL, l4, (int)strlen(l4), w, 300, &n, &append);
    assert_int_equal(n, 0);
}

static void test_complete_commands_and_measure(void **state)
{
    (void)state;
    const char *w[300];
    size_t n = 0;
    int append = 0;
    assert_int_equal(commands_candidates(NULL, "", 0, w, 300, &n, &append), COMPLETE_WORDS);
    assert_true(has(w, n, "measure"));
    assert_true(has(w, n, "fieldcheck"));
    size_t measure = 0;
    for (size_t i = 0; i < n; i++) measure += strcmp(w[i], "measure") == 0;
    assert_int_equal(measure, 1);   /* three help rows, one command */
    commands_candidates(NULL, "measure ", 8, w, 300, &n, &append);
    assert_true(has(w, n, "T_o="));
    assert_true(has(w, n, "clear"));
    assert_true(has(w, n, "save"));
    assert_int_equal(append, COMPLETE_APPEND_SMART);
    const char *l = "measure T_o=500 ";
    commands_candidates(NULL, l, (int)strlen(l), w, 300, &n, &append);
    assert_true(has(w, n, "T_i="));
    assert_false(has(w, n, "clear"));
    assert_int_equal(commands_candidates(NULL, "measure save ru", 13, w, 300, &n, &append), COMPLETE_FILES);
    assert_int_equal(commands_candidates(NULL, "fieldcheck do", 11, w, 300, &n, &append), COMPLETE_FILES);
}

static void test_bare_number_note(void **state)
{
    (void)state;
    char note[256];
    const tt_param *c = tt_param_find("soil.cohesion");
    assert_true(commands_bare_number_note(c, "4.14", note, sizeof note));
    assert_string_equal(note, "4.14 Pa (no unit given: read as SI; type 4.14kPa for kilopascal)");
    assert_false(commands_bare_number_note(c, "4.14kPa", note, sizeof note));
    assert_false(commands_bare_number_note(c, " 4.14 kPa ", note, sizeof note));
    assert_false(commands_bare_number_note(c, "0", note, sizeof note));   /* 0 is 0 in every unit */
    /* SI display units and ratios need no note */
    assert_false(commands_bare_number_note(tt_param_find("vehicle.mass"), "3400", note, sizeof note));
    assert_false(commands_bare_number_note(tt_param_find("turn.slip_outer"), "0.4", note, sizeof note));
    assert_false(commands_bare_number_note(tt_param_find("turn.mode"), "pivot", note, sizeof note));
    assert_true(commands_bare_number_note(tt_param_find("turn.sinkage"), "0.08", note, sizeof note));
    assert_non_null(strstr(note, "type 0.08cm"));
}

static void test_measure_parse(void **state)
{
    (void)state;
    measure_run r;
    char err[256];
    assert_int_equal(measure_parse_torques("T_o=1.2kN*m T_i=480", &r, err, sizeof err), TT_OK);
    assert_true(r.has_T_outer && r.has_T_inner);
    assert_true(fabs(r.T_outer - 1200) < 1e-9);
    assert_true(fabs(r.T_inner - 480) < 1e-9);
    assert_true(r.bare_number);
    assert_int_equal(measure_parse_torques("T_i = 0.5 kN*m", &r, err, sizeof err), TT_OK);
    assert_false(r.has_T_outer);
    assert_true(fabs(r.T_inner - 500) < 1e-9);
    assert_false(r.bare_number);
    assert_int_equal(measure_parse_torques("t_outer=-300 N*m", &r, err, sizeof err), TT_OK);
    assert_true(fabs(r.T_outer - 300) < 1e-9);   /* magnitudes, as the field check compares */
    assert_int_not_equal(measure_parse_torques("", &r, err, sizeof err), TT_OK);
    assert_int_not_equal(measure_parse_torques("T_x=5", &r, err, sizeof err), TT_OK);
    assert_non_null(strstr(err, "T_x"));
    assert_int_not_equal(measure_parse_torques("T_o=5 kPa", &r, err, sizeof err), TT_OK);
    assert_int_not_equal(measure_parse_torques("T_o=", &r, err, sizeof err), TT_OK);
    assert_int_not_equal(measure_parse_torques("T_o=0", &r, err, sizeof err), TT_OK);
    assert_int_not_equal(measure_parse_torques("560", &r, err, sizeof err), TT_OK);
}

/* Runs entered at the default operating point come back from the
 * field-check parser with the model's own torques: 0 % error. */
static void test_measure_csv_round_trip(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    measure_list l = { 0 };
    measure_run run;
    char err[256];
    assert_int_equal(measure_point(&s, &r, &run, err, sizeof err), TT_OK);
    run.T_outer = r.outer.T; run.has_T_outer = true;
    run.T_inner = r.inner.T; run.has_T_inner = true;
    assert_true(measure_add(&l, &run));
    tt_scenario p = s;
    p.turn.mode = TT_MODE_PIVOT;
    tt_result rp;
    assert_int_equal(tt_evaluate(&p, &rp), TT_OK);
    assert_int_equal(measure_point(&p, &rp, &run, err, sizeof err), TT_OK);
    run.T_outer = rp.outer.T; run.has_T_outer = true; run.has_T_inner = false;
    assert_true(measure_add(&l, &run));
    size_t len = 0;
    char *csv = measure_csv(&l, &len);
    assert_non_null(csv);
    tt_fieldcheck_data d;
    assert_int_equal(tt_fieldcheck_parse(csv, len, &d, err, sizeof err), TT_OK);
    assert_int_equal(d.nruns, 2);
    tt_fieldcheck_prediction pred[2];
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict(&d, &s, pred, &sum);
    assert_int_equal(sum.failed, 0);
    assert_true(sum.mape_outer < 1e-6);
    assert_true(sum.mape_inner < 1e-6);
    assert_int_equal(sum.n_inner, 1);
    tt_fieldcheck_free(&d);
    free(csv);
    /* straight running is no field-check run */
    tt_scenario st = s;
    st.turn.mode = TT_MODE_STRAIGHT;
    assert_int_not_equal(measure_point(&st, &r, &run, err, sizeof err), TT_OK);
    measure_clear(&l);
    assert_int_equal(l.n, 0);
}

static void test_measure_save_atomic(void **state)
{
    (void)state;
    measure_list l = { 0 };
    measure_run run = { .mode = TT_MODE_BRAKE, .slip_outer = 0.4, .inner_ground_speed = 0.05,
                          .sinkage = 0.08, .T_outer = 550, .has_T_outer = true };
    assert_true(measure_add(&l, &run));
    char dir[] = "/tmp/tt-measure-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[128], err[512];
    snprintf(path, sizeof path, "%s/runs.csv", dir);
    assert_int_equal(measure_save(&l, path, NULL, err, sizeof err), TT_OK);
    tt_fieldcheck_data d;
    assert_int_equal(tt_fieldcheck_load(path, &d, err, sizeof err), TT_OK);
    assert_int_equal(d.nruns, 1);
    assert_true(d.runs[0].has_T_outer && !d.runs[0].has_T_inner);
    tt_fieldcheck_free(&d);
    /* a folder that does not exist: an error, no file */
    snprintf(path, sizeof path, "%s/no/such/runs.csv", dir);
    assert_int_not_equal(measure_save(&l, path, NULL, err, sizeof err), TT_OK);
    snprintf(path, sizeof path, "%s/runs.csv", dir);
    remove(path);
    rmdir(dir);
    measure_clear(&l);
}

static void test_wrap_prose(void **state)
{
    (void)state;
    const char *text = "run   mode   sigma_o   a table row that is longer than the width and stays whole\n"
                       "  WARNING: the data cannot determine this fit: K is not determined here\n\nend\n";
    size_t len = 0;
    char *w = textw_wrap_prose(text, 30, &len);
    assert_non_null(w);
    assert_int_equal(strlen(w), len);
    assert_non_null(strstr(w, "a table row that is longer than the width and stays whole\n"));
    /* prose lines are at most 30 columns, continuation indented */
    for (const char *p = strstr(w, "  WARNING"); p && *p; ) {
        const char *e = strchr(p, '\n');
        assert_true(e - p <= 30);
        p = e + 1;
    }
    assert_non_null(strstr(w, "\n    "));
    assert_non_null(strstr(w, "\n\nend\n"));
    free(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_complete_set_key_appends_eq),
        cmocka_unit_test(test_complete_set_value_with_blanks),
        cmocka_unit_test(test_complete_commands_and_measure),
        cmocka_unit_test(test_bare_number_note),
        cmocka_unit_test(test_measure_parse),
        cmocka_unit_test(test_measure_csv_round_trip),
        cmocka_unit_test(test_measure_save_atomic),
        cmocka_unit_test(test_wrap_prose),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
