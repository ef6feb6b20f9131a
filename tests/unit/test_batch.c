/* test_batch.c — batch mode: command line, --set and --sweep parsing,
 * number formatting, and the CSV/JSON/table writers checked against the
 * core's own numbers. */
#define _GNU_SOURCE   /* fopencookie: an output stream that raises the stop flag */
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

#include "batch.h"
#include "batch_write.h"
#include "cli.h"
#include "model.h"

/* ---- helpers -------------------------------------------------------------- */

static void default_job(batch_job *job, cli_format format)
{
    memset(job, 0, sizeof *job);
    tt_scenario_default(&job->base);
    job->format = format;
}

/* Run a job into a malloc'ed string; *rc gets batch_run's status. */
static char *run_to_string(const batch_job *job, int *rc)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    FILE *err = fopen("/dev/null", "w");
    assert_non_null(out);
    assert_non_null(err);
    *rc = batch_run(job, out, err);
    fclose(out);
    fclose(err);
    return buf;
}

/* Field `col` (0-based) of a CSV line, copied into buf. */
static const char *csv_field(const char *line, int col, char *buf, size_t len)
{
    for (int i = 0; i < col; i++) {
        line = strchr(line, ',');
        assert_non_null(line);
        line++;
    }
    size_t n = strcspn(line, ",\n");
    assert_true(n < len);
    memcpy(buf, line, n);
    buf[n] = '\0';
    return buf;
}

static int parse(cli_options *o, int argc, const char **argv)
{
    char err[256];
    return cli_parse(argc, (char **)argv, o, err, sizeof err);
}

/* ---- command line ---------------------------------------------------------- */

/* Balanced braces and brackets outside strings: a cheap well-formedness
 * check of a JSON document. */
static void assert_balanced(const char *text)
{
    int braces = 0, brackets = 0;
    bool in_string = false;
    for (const char *p = text; *p; p++) {
        if (*p == '"' && (p == text || p[-1] != '\\')) in_string = !in_string;
        if (in_string) continue;
        braces += (*p == '{') - (*p == '}');
        brackets += (*p == '[') - (*p == ']');
        assert_true(braces >= 0 && brackets >= 0);
    }
    assert_int_equal(braces, 0);
    assert_int_equal(brackets, 0);
}

static void test_cli_batch_options(void **state)
{
    (void)state;
    cli_options o;
    const char *argv[] = { "trackturn", "paddy", "--set", "soil.cohesion=4kPa", "--sweep",
                           "turn.slip_outer=0.1:0.5:0.1", "-f", "csv", "-o", "x.csv", NULL };
    assert_int_equal(parse(&o, 10, argv), 0);
    assert_true(o.batch);             /* implied by the batch-only options */
    assert_false(o.batch_explicit);
    assert_string_equal(o.preset, "paddy");
    assert_int_equal(o.nsets, 1);
    assert_string_equal(o.sets[0], "soil.cohesion=4kPa");
    assert_int_equal(o.nsweeps, 1);
    assert_int_equal(o.format, CLI_FORMAT_CSV);
    assert_string_equal(o.output, "x.csv");
}

static void test_cli_plain_preset_is_not_batch(void **state)
{
    (void)state;
    cli_options o;
    const char *argv[] = { "trackturn", "paddy-38-brake", NULL };
    assert_int_equal(parse(&o, 2, argv), 0);
    assert_false(o.batch);
    assert_string_equal(o.preset, "paddy-38-brake");
}

static void test_cli_errors(void **state)
{
    (void)state;
    cli_options o;
    const char *a1[] = { "trackturn", "--format", "xml", NULL };
    assert_int_equal(parse(&o, 3, a1), EX_USAGE);
    const char *a2[] = { "trackturn", "--plot", "slip", NULL };            /* no -o */
    assert_int_equal(parse(&o, 3, a2), EX_USAGE);
    const char *a3[] = { "trackturn", "a", "b", NULL };                    /* two presets */
    assert_int_equal(parse(&o, 3, a3), EX_USAGE);
    const char *a4[] = { "trackturn", "--set", "nokey", NULL };
    assert_int_equal(parse(&o, 3, a4), EX_USAGE);
    const char *a5[] = { "trackturn", "--sweep", "a=1:2:1", "--sweep", "b=1:2:1", "--sweep", "c=1:2:1", NULL };
    assert_int_equal(parse(&o, 7, a5), EX_USAGE);
    const char *a6[] = { "trackturn", "--set", NULL };                     /* missing value */
    assert_int_equal(parse(&o, 2, a6), EX_USAGE);
    const char *a7[] = { "trackturn", "--plot", "field", "-o", "f.svg", NULL };   /* no --field-check */
    assert_int_equal(parse(&o, 5, a7), EX_USAGE);
    const char *a8[] = { "trackturn", "--field-check", "r.csv", "--plot", "slip", "-o", "f.svg", NULL };
    assert_int_equal(parse(&o, 7, a8), EX_USAGE);
    const char *a9[] = { "trackturn", "--field-check", "r.csv", "--plot", "field", "-o", "f.svg", NULL };
    assert_int_equal(parse(&o, 7, a9), 0);
    assert_int_equal(o.plot_kind, FIGURE_FIELD);
}

/* The word after "--sensitivity ": a result (any case), a result column it
 * does not rank (refused as such, never a preset), a misspelt result
 * (refused), or else the PRESET. */
static void test_cli_sensitivity_word(void **state)
{
    (void)state;
    cli_options o;
    char err[600];
    const char *a1[] = { "trackturn", "--sensitivity", "t_OUTER", NULL };
    assert_int_equal(cli_parse(3, (char **)a1, &o, err, sizeof err), 0);
    assert_string_equal(o.sensitivity_result, "T_outer");
    assert_null(o.preset);
    static const char *const unranked[] = { "gap_inner", "Fx_inner", "rel_error", "Fy_outer", "T_eq_outer",
                                            "base_T_outer", "delta_M_inner", "W_outer" };
    for (size_t i = 0; i < sizeof unranked / sizeof unranked[0]; i++) {
        const char *a[] = { "trackturn", "--sensitivity", unranked[i], NULL };
        assert_int_equal(cli_parse(3, (char **)a, &o, err, sizeof err), EX_USAGE);
        assert_non_null(strstr(err, "a result that --sensitivity does not rank; allowed turning_radius, yaw_rate"));
        assert_null(strstr(err, "preset"));
    }
    const char *a2[] = { "trackturn", "--sensitivity", "T_outre", NULL };
    assert_int_equal(cli_parse(3, (char **)a2, &o, err, sizeof err), EX_USAGE);
    assert_non_null(strstr(err, "--sensitivity 'T_outre': unknown result; allowed"));
    const char *a3[] = { "trackturn", "paddy-38-brake", "--sensitivity", "gap_inner", NULL };
    assert_int_equal(cli_parse(4, (char **)a3, &o, err, sizeof err), EX_USAGE);
    assert_non_null(strstr(err, "does not rank"));
    /* a preset's name, a path, an option: not the result */
    const char *a4[] = { "trackturn", "--sensitivity", "paddy-38-brake", NULL };
    assert_int_equal(cli_parse(3, (char **)a4, &o, err, sizeof err), 0);
    assert_null(o.sensitivity_result);
    assert_string_equal(o.preset, "paddy-38-brake");
    assert_true(o.sensitivity_next == o.preset);
    const char *a5[] = { "trackturn", "--sensitivity", "T_outer.ini", NULL };
    assert_int_equal(cli_parse(3, (char **)a5, &o, err, sizeof err), 0);
    assert_string_equal(o.preset, "T_outer.ini");
    const char *a6[] = { "trackturn", "--sensitivity", "--format", "csv", NULL };
    assert_int_equal(cli_parse(4, (char **)a6, &o, err, sizeof err), 0);
    assert_null(o.sensitivity_result);
    assert_null(o.preset);
    const char *a7[] = { "trackturn", "--sensitivity=gap_outer", NULL };
    assert_int_equal(cli_parse(2, (char **)a7, &o, err, sizeof err), EX_USAGE);
    assert_non_null(strstr(err, "does not rank"));
}

/* ---- --set and --sweep -------------------------------------------------------- */

static void test_set_with_units(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_TABLE);
    assert_int_equal(batch_apply_set(&job, "soil.cohesion=12kPa", err, sizeof err), 0);
    assert_true(job.base.soil.cohesion == 12000.0);
    assert_int_equal(batch_apply_set(&job, "turn.sprocket_speed_outer=60rpm", err, sizeof err), 0);
    assert_true(fabs(job.base.turn.sprocket_speed_outer - 2.0 * M_PI) < 1e-12);
    size_t n;
    const tt_param *table = tt_param_table(&n);
    const tt_param *c = tt_param_find("soil.cohesion");
    assert_true(job.set_by_user[c - table]);
    assert_false(job.set_by_user[tt_param_find("vehicle.mass") - table]);
}

static void test_set_errors(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_TABLE);
    double before = job.base.soil.cohesion;
    assert_int_equal(batch_apply_set(&job, "soil.cohesionx=1kPa", err, sizeof err), EX_USAGE);
    assert_non_null(strstr(err, "unknown key 'soil.cohesionx'"));
    assert_int_equal(batch_apply_set(&job, "soil.cohesion=1kpa", err, sizeof err), EX_DATAERR);
    assert_non_null(strstr(err, "kpa"));
    assert_non_null(strstr(err, "allowed"));        /* the range is named */
    assert_int_equal(batch_apply_set(&job, "soil.cohesion=-1kPa", err, sizeof err), EX_DATAERR);
    assert_non_null(strstr(err, "-1 kPa"));
    assert_non_null(strstr(err, "1000 kPa"));
    assert_true(job.base.soil.cohesion == before);  /* nothing half-applied */
}

static void test_sweep_values_are_clean_decimals(void **state)
{
    (void)state;
    batch_sweep sw;
    char err[512];
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.05:0.95:0.05", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 19);
    assert_true(batch_sweep_value(&sw, 0) == 0.05);
    assert_true(batch_sweep_value(&sw, 2) == 0.15);     /* not 0.15000000000000002 */
    assert_true(batch_sweep_value(&sw, 18) == 0.95);
    assert_int_equal(batch_sweep_parse("turn.sinkage=4cm:12cm:2cm", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 5);
    assert_true(batch_sweep_value(&sw, 0) == 0.04);
    assert_true(batch_sweep_value(&sw, 1) == 0.06);
    assert_true(batch_sweep_value(&sw, 4) == 0.12);
    /* a step that does not land on STOP stops before it */
    assert_int_equal(batch_sweep_parse("soil.cohesion=1kPa:2kPa:0.3kPa", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 4);
    assert_true(batch_sweep_value(&sw, 3) == 1900.0);
    /* downwards, and a single point */
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.3:0.1:-0.1", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 3);
    assert_true(batch_sweep_value(&sw, 2) == 0.1);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.3:0.3:0.1", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 1);
}

static void test_sweep_errors(void **state)
{
    (void)state;
    batch_sweep sw;
    char err[512];
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.5", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.5:0.1:3", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip=0.1:0.5:0.1", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.mode=0:2:1", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.5:0", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.5:0.1:0.1", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0:0.9:1e-9", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(batch_sweep_parse("turn.sinkage=4cm:12furlong:2cm", &sw, err, sizeof err), EX_DATAERR);
    assert_non_null(strstr(err, "furlong"));
    assert_non_null(strstr(err, "200 cm"));     /* the allowed range */
}

/* The unit written once applies to the parts written without one ("2 to
 * 8 kPa in steps of 2 kPa"), and the user is told; two different units
 * leave a bare part SI, also told; a STEP past STOP leaves one point, told. */
static void test_sweep_unit_written_once(void **state)
{
    (void)state;
    batch_sweep sw;
    char err[512];
    assert_int_equal(batch_sweep_parse("soil.cohesion=2:8:2kPa", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 4);
    assert_true(sw.start == 2000.0 && sw.stop == 8000.0 && sw.step == 2000.0);
    assert_int_equal(sw.nnotes, 1);
    assert_string_equal(sw.note[0], "--sweep soil.cohesion=2:8:2kPa: note: START and STOP have no unit: read in "
                        "kPa, the unit of STEP (2 kPa to 8 kPa in steps of 2 kPa)");
    assert_int_equal(batch_sweep_parse("soil.cohesion=2kPa:8kPa:2", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 4);
    assert_true(sw.step == 2000.0);
    assert_non_null(strstr(sw.note[0], "STEP has no unit: read in kPa, the unit of START and STOP"));
    assert_int_equal(batch_sweep_parse("turn.sinkage=4cm:12:2", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 5);
    assert_true(batch_sweep_value(&sw, 4) == 0.12);
    /* every part with its unit, or a ratio without any: nothing to say */
    assert_int_equal(batch_sweep_parse("turn.sinkage=4cm:12cm:2cm", &sw, err, sizeof err), 0);
    assert_int_equal(sw.nnotes, 0);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.9:0.2", &sw, err, sizeof err), 0);
    assert_int_equal(sw.nnotes, 0);
    /* no unit at all: SI, and said in the calculator's words */
    assert_int_equal(batch_sweep_parse("soil.cohesion=2:8:1", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 7);
    assert_true(sw.start == 2.0);
    assert_int_equal(sw.nnotes, 1);
    assert_string_equal(sw.note[0], "--sweep soil.cohesion=2:8:1: note: 2 Pa to 8 Pa in steps of 1 Pa (no unit "
                        "given: read as SI; type 2:8:1kPa for kilopascal)");
    /* two different units: the bare part stays SI, said even when the sweep is refused */
    assert_int_equal(batch_sweep_parse("soil.cohesion=2kPa:8MPa:2", &sw, err, sizeof err), EX_USAGE);
    assert_int_equal(sw.nnotes, 1);
    assert_string_equal(sw.note[0], "--sweep soil.cohesion=2kPa:8MPa:2: note: STEP 2 Pa (no unit given: read as "
                        "SI; type 2kPa for kilopascal)");
    assert_int_equal(batch_sweep_parse("soil.cohesion=2kPa:1MPa:500", &sw, err, sizeof err), 0);
    assert_true(sw.step == 500.0);
    /* a STEP beyond STOP: one point, START, and a note (not a refusal) */
    assert_int_equal(batch_sweep_parse("soil.cohesion=2kPa:3kPa:5kPa", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 1);
    assert_int_equal(sw.nnotes, 1);
    assert_string_equal(sw.note[0], "--sweep soil.cohesion=2kPa:3kPa:5kPa: note: STEP 5 kPa is larger than STOP - "
                        "START (1 kPa): the sweep has one point, START = 2 kPa");
    /* START == STOP is one point by request: nothing to say */
    assert_int_equal(batch_sweep_parse("soil.cohesion=2kPa:2kPa:5kPa", &sw, err, sizeof err), 0);
    assert_int_equal(sw.count, 1);
    assert_int_equal(sw.nnotes, 0);
}

/* --set and --uncertain with a bare number for a key shown in another unit
 * say how it was read, as the calculator's :set does. */
static void test_set_bare_number_note(void **state)
{
    (void)state;
    char note[512];
    assert_true(batch_unit_note("--set", "soil.cohesion=4", note, sizeof note));
    assert_string_equal(note, "--set soil.cohesion=4: note: 4 Pa (no unit given: read as SI; type 4kPa for kilopascal)");
    assert_false(batch_unit_note("--set", "soil.cohesion=4kPa", note, sizeof note));
    assert_false(batch_unit_note("--set", "vehicle.mass=3400", note, sizeof note));
    assert_false(batch_unit_note("--set", "turn.mode=pivot", note, sizeof note));
    assert_false(batch_unit_note("--set", "no.such=4", note, sizeof note));
    assert_true(batch_unit_note("--uncertain", "soil.cohesion=0.8,uniform", note, sizeof note));
    assert_string_equal(note, "--uncertain soil.cohesion=0.8,uniform: note: 0.8 Pa (no unit given: read as SI; "
                        "type 0.8kPa for kilopascal)");
    assert_false(batch_unit_note("--uncertain", "soil.cohesion=0.8kPa, uniform", note, sizeof note));
    assert_true(batch_unit_note("--set", "soil.friction_angle=13", note, sizeof note));
    assert_non_null(strstr(note, "13 rad (no unit given: read as SI; type 13deg for degrees)"));
}

/* ---- numbers ------------------------------------------------------------------ */

static void test_number_round_trip(void **state)
{
    (void)state;
    char buf[40];
    batch_format_number(buf, sizeof buf, 0.1);
    assert_string_equal(buf, "0.1");
    batch_format_number(buf, sizeof buf, -0.0);
    assert_string_equal(buf, "0");
    batch_format_number(buf, sizeof buf, NAN);
    assert_string_equal(buf, "");
    const double hard[] = { 1.0 / 3.0, 0.15000000000000002, 2.0 * M_PI, 5e-324, 1.7976931348623157e308 };
    for (size_t i = 0; i < sizeof hard / sizeof hard[0]; i++) {
        batch_format_number(buf, sizeof buf, hard[i]);
        assert_true(strtod(buf, NULL) == hard[i]);
    }
}

/* ---- writers ------------------------------------------------------------------ */

static void test_csv_single_point_matches_core(void **state)
{
    (void)state;
    batch_job job;
    default_job(&job, CLI_FORMAT_CSV);
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    const char *header = "turning_radius,yaw_rate,MT_outer,MT_inner,Md_outer,Md_inner,M_outer,M_inner,"
                         "T_outer,T_inner,Fx_outer,Fx_inner,Fy_outer,Fy_inner,gap_outer,gap_inner,rel_error,status\n";
    assert_memory_equal(text, header, strlen(header));
    const char *row = text + strlen(header);
    tt_result r;
    assert_true(tt_evaluate(&job.base, &r) == TT_OK);
    char f[64];
    /* exact: the CSV reads back to the very same doubles */
    assert_true(strtod(csv_field(row, 0, f, sizeof f), NULL) == r.turning_radius);
    assert_true(strtod(csv_field(row, 2, f, sizeof f), NULL) == r.outer.MT);
    assert_true(strtod(csv_field(row, 7, f, sizeof f), NULL) == r.inner.M);
    assert_true(strtod(csv_field(row, 8, f, sizeof f), NULL) == r.outer.T);
    assert_string_equal(csv_field(row, 17, f, sizeof f), "ok");
    /* sanity of the physics behind it: brake turn, M_i > M_o (Fig. 8) */
    assert_true(r.inner.M > r.outer.M);
    /* one header and one row, nothing else */
    const char *end = strchr(row, '\n');
    assert_non_null(end);
    assert_int_equal(end[1], '\0');
    free(text);
}

static void test_csv_grid_row_major_and_invalid_points(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_CSV);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.8:1:0.1", &job.sweeps[0], err, sizeof err), 0);
    assert_int_equal(batch_sweep_parse("turn.sinkage=4cm:8cm:4cm", &job.sweeps[1], err, sizeof err), 0);
    job.nsweeps = 2;
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, EX_DATAERR);           /* slip 1 is out of range */
    char f[64];
    const char *line = strchr(text, '\n') + 1;  /* after the header */
    assert_string_equal(csv_field(text, 0, f, sizeof f), "turn.slip_outer");
    assert_string_equal(csv_field(text, 1, f, sizeof f), "turn.sinkage");
    const char *want[6][2] = { { "0.8", "0.04" }, { "0.8", "0.08" }, { "0.9", "0.04" },
                               { "0.9", "0.08" }, { "1", "0.04" }, { "1", "0.08" } };
    for (int i = 0; i < 6; i++) {
        assert_string_equal(csv_field(line, 0, f, sizeof f), want[i][0]);
        assert_string_equal(csv_field(line, 1, f, sizeof f), want[i][1]);
        /* status is the last of 2 + 17 + 1 columns */
        assert_string_equal(csv_field(line, 19, f, sizeof f), i < 4 ? "ok" : "invalid");
        if (i >= 4)
            assert_string_equal(csv_field(line, 2, f, sizeof f), "");
        line = strchr(line, '\n') + 1;
    }
    assert_int_equal(*line, '\0');
    free(text);
}

static void test_straight_has_empty_radius(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_CSV);
    assert_int_equal(batch_apply_set(&job, "turn.mode=straight", err, sizeof err), 0);
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    const char *row = strchr(text, '\n') + 1;
    char f[64];
    assert_string_equal(csv_field(row, 0, f, sizeof f), "");
    assert_string_equal(csv_field(row, 1, f, sizeof f), "0");
    free(text);
    job.format = CLI_FORMAT_JSON;
    text = run_to_string(&job, &rc);
    assert_non_null(strstr(text, "\"straight\": true, \"turning_radius\": null"));
    free(text);
}

static void test_json_labels_paper_and_extensions(void **state)
{
    (void)state;
    batch_job job;
    default_job(&job, CLI_FORMAT_JSON);
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(text, "{\"name\": \"outer.MT\", \"unit\": \"N*m\", \"model\": \"paper\", \"source\": \"paper (9)\"}"));
    assert_non_null(strstr(text, "{\"name\": \"outer.gap\", \"unit\": \"N\", \"model\": \"extension\""));
    assert_non_null(strstr(text, "{\"key\": \"soil.cohesion\", \"value\": 4140, \"unit\": \"Pa\", \"display\": \"4.14 kPa\""));
    assert_non_null(strstr(text, "\"accuracy\": {\"max_relative_error\": "));
    assert_balanced(text);
    free(text);
}

static void test_invalid_base_is_refused_before_output(void **state)
{
    (void)state;
    batch_job job;
    default_job(&job, CLI_FORMAT_CSV);
    job.base.vehicle.track_width = 2.0;     /* wider than the tread */
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, EX_DATAERR);
    assert_string_equal(text, "");           /* nothing written */
    free(text);
}

static void test_output_deterministic(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_TABLE);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.5:0.2", &job.sweeps[0], err, sizeof err), 0);
    job.nsweeps = 1;
    int rc1, rc2;
    char *a = run_to_string(&job, &rc1);
    char *b = run_to_string(&job, &rc2);
    assert_int_equal(rc1, 0);
    assert_string_equal(a, b);
    assert_non_null(strstr(a, "kN·m"));
    assert_non_null(strstr(a, "paper's model"));
    assert_non_null(strstr(a, "extension E5"));
    free(a);
    free(b);
}

/* Predicted kinematics (E4): the CSV keeps the usual columns, then
 * slip_outer, skid_inner, offset_s0 and the equilibrium torques; the
 * table and JSON label them E4. */
static void test_predicted_outputs(void **state)
{
    (void)state;
    batch_job job;
    default_job(&job, CLI_FORMAT_CSV);
    job.base.model.kinematics = TT_KIN_PREDICTED;
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    const char *header = "turning_radius,yaw_rate,MT_outer,MT_inner,Md_outer,Md_inner,M_outer,M_inner,"
                         "T_outer,T_inner,Fx_outer,Fx_inner,Fy_outer,Fy_inner,gap_outer,gap_inner,rel_error,"
                         "slip_outer,skid_inner,offset_s0,T_eq_outer,T_eq_inner,status\n";
    assert_memory_equal(text, header, strlen(header));
    const char *row = text + strlen(header);
    tt_result r;
    assert_true(tt_evaluate(&job.base, &r) == TT_OK);
    assert_true(r.predicted);
    char f[64];
    assert_true(strtod(csv_field(row, 17, f, sizeof f), NULL) == r.outer.slip);
    assert_true(strtod(csv_field(row, 18, f, sizeof f), NULL) == r.inner.slip);
    assert_true(strtod(csv_field(row, 19, f, sizeof f), NULL) == r.offset_s0);
    assert_true(strtod(csv_field(row, 20, f, sizeof f), NULL) == r.outer.torque_from_shear);
    assert_true(strtod(csv_field(row, 21, f, sizeof f), NULL) == r.inner.torque_from_shear);
    assert_string_equal(csv_field(row, 22, f, sizeof f), "ok");
    assert_true(fabs(r.outer.torque_from_shear - job.base.vehicle.sprocket_radius * fabs(r.outer.Fy)) <=
                1e-12 * r.outer.torque_from_shear);
    free(text);

    job.format = CLI_FORMAT_TABLE;
    text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(text, "slip / skid (E4, predicted)"));
    assert_non_null(strstr(text, "turning-centre offset (E4)"));
    assert_non_null(strstr(text, "equilibrium torque r·|F_y| (E4)"));
    assert_non_null(strstr(text, "sprocket torque (21)-(22)"));
    free(text);

    job.format = CLI_FORMAT_JSON;
    text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(text, "\"torque_from_shear\": "));
    assert_non_null(strstr(text, "extension E4 (equilibrium torque r*|F_y|)"));
    assert_non_null(strstr(text, "\"offset_s0\": "));
    free(text);
}

/* No steady turn, no sweep: a plain message and EX_DATAERR. */
static void test_no_turn_is_said_plainly(void **state)
{
    (void)state;
    batch_job job;
    default_job(&job, CLI_FORMAT_TABLE);
    job.base.model.kinematics = TT_KIN_PREDICTED;
    job.base.model.motion_resistance = true;
    job.base.model.running_gear_coefficient = 0.9;
    tt_result r;
    assert_int_equal(tt_evaluate(&job.base, &r), TT_ERR_NO_SOLUTION);
    char *out = NULL, *err = NULL;
    size_t lo = 0, le = 0;
    FILE *fo = open_memstream(&out, &lo), *fe = open_memstream(&err, &le);
    assert_int_equal(batch_run(&job, fo, fe), EX_DATAERR);
    fclose(fo);
    fclose(fe);
    assert_non_null(strstr(err, "trackturn: the vehicle cannot turn here: "));
    assert_null(strstr(err, "here: the vehicle cannot turn"));   /* said once */
    assert_non_null(strstr(out, "no_turn"));
    free(out);
    free(err);
}

/* Column index of name in a CSV header line. */
static int csv_column(const char *header, const char *name)
{
    int col = 0;
    size_t n = strlen(name);
    for (const char *p = header; *p && *p != '\n'; col++) {
        size_t len = strcspn(p, ",\n");
        if (len == n && strncmp(p, name, n) == 0) return col;
        p += len;
        if (*p == ',') p++;
    }
    fail_msg("no column %s", name);
    return -1;
}

/* --baseline: base_X is the baseline's X and delta_X the change, to the
 * bit, for a pivot turn against the brake turn; the table gives the
 * change in % of the baseline's value. */
static void test_baseline_columns(void **state)
{
    (void)state;
    static batch_job job;
    default_job(&job, CLI_FORMAT_CSV);
    tt_scenario brake = job.base;
    job.base.turn.mode = TT_MODE_PIVOT;
    assert_true(tt_evaluate(&brake, &job.baseline) == TT_OK);
    job.has_baseline = true;
    job.baseline_name = "brake";
    tt_result r;
    assert_true(tt_evaluate(&job.base, &r) == TT_OK);
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    const char *row = strchr(text, '\n') + 1;
    char f[64];
    const struct { const char *name; double now, base; } cols[] = {
        { "turning_radius", r.turning_radius, job.baseline.turning_radius },
        { "yaw_rate", r.yaw_rate, job.baseline.yaw_rate },
        { "MT_outer", r.outer.MT, job.baseline.outer.MT },
        { "Md_inner", r.inner.Md, job.baseline.inner.Md },
        { "T_outer", r.outer.T, job.baseline.outer.T },
        { "gap_inner", r.inner.gap, job.baseline.inner.gap },
    };
    for (size_t k = 0; k < sizeof cols / sizeof cols[0]; k++) {
        char bn[64], dn[64];
        snprintf(bn, sizeof bn, "base_%s", cols[k].name);
        snprintf(dn, sizeof dn, "delta_%s", cols[k].name);
        assert_true(strtod(csv_field(row, csv_column(text, bn), f, sizeof f), NULL) == cols[k].base);
        assert_true(strtod(csv_field(row, csv_column(text, dn), f, sizeof f), NULL) == cols[k].now - cols[k].base);
    }
    assert_string_equal(csv_field(row, csv_column(text, "status"), f, sizeof f), "ok");
    free(text);
    /* the table: T's change in % of the brake turn's */
    job.format = CLI_FORMAT_TABLE;
    text = run_to_string(&job, &rc);
    char want[64];
    snprintf(want, sizeof want, "%+.1f %%", 100 * (r.outer.T - job.baseline.outer.T) / fabs(job.baseline.outer.T));
    const char *trow = strstr(text, "  T    sprocket torque");
    assert_non_null(trow);
    const char *eol = strchr(trow, '\n');
    const char *hit = strstr(trow, want);
    assert_true(hit && hit < eol);
    assert_non_null(strstr(text, "Baseline: brake"));
    free(text);
    assert_true(batch_change_percent(1.0, 0.0) != batch_change_percent(1.0, 0.0));   /* NAN: no % of 0 */
    assert_true(batch_change_percent(-3.0, -2.0) == -50.0);   /* a more negative value: its change is negative */
}

/* A mirrored turn against the same turn: the numbers differ at most in
 * their last bits, and no change reads "-0.0 %". */
static void test_baseline_mirror_no_negative_zero(void **state)
{
    (void)state;
    static batch_job job;
    default_job(&job, CLI_FORMAT_TABLE);
    tt_scenario left = job.base;
    job.base.turn.direction = left.turn.direction == TT_DIR_LEFT ? TT_DIR_RIGHT : TT_DIR_LEFT;
    assert_true(tt_evaluate(&left, &job.baseline) == TT_OK);
    job.has_baseline = true;
    job.baseline_name = "left";
    int rc;
    char *text = run_to_string(&job, &rc);
    assert_int_equal(rc, 0);
    const char *m = strstr(text, "  M_T  lateral shear moment");
    assert_non_null(m);
    const char *eol = strchr(m, '\n');
    const char *zero = strstr(m, " 0.0 %");     /* no sign on nothing */
    assert_true(zero && zero < eol);
    if (strstr(text, "+0.0 %")) fail_msg("a change of nothing shown as +0.0 %%:\n%s", text);
    if (strstr(text, "-0.0 %")) fail_msg("a change of nothing shown as -0.0 %%:\n%s", text);
    free(text);
}

/* ---- an interrupted run: the file says it is partial ------------------------- */

/* An output stream that raises the stop flag (as the signal handler does)
 * once `marker` has been written `after` times: the run then stops before
 * its next point, at a point known in advance. */
typedef struct {
    char *text;
    size_t len;
    const char *marker;
    int after;
    volatile sig_atomic_t *stop;
} stop_sink;

static ssize_t stop_sink_write(void *cookie, const char *buf, size_t n)
{
    stop_sink *s = cookie;
    char *t = realloc(s->text, s->len + n + 1);
    assert_non_null(t);
    memcpy(t + s->len, buf, n);
    s->len += n;
    t[s->len] = '\0';
    s->text = t;
    int seen = 0;
    for (const char *p = t; (p = strstr(p, s->marker)) != NULL; p++)
        seen++;
    if (seen >= s->after)
        *s->stop = 1;
    return (ssize_t)n;
}

/* Run the job with `job.stop` raised after `after` markers; the text written. */
static char *run_stopped(batch_job *job, const char *marker, int after, int *rc)
{
    static volatile sig_atomic_t stop;
    stop = 0;
    job->stop = &stop;
    stop_sink s = { .marker = marker, .after = after, .stop = &stop };
    FILE *out = fopencookie(&s, "w", (cookie_io_functions_t){ .write = stop_sink_write });
    FILE *err = fopen("/dev/null", "w");
    assert_non_null(out);
    assert_non_null(err);
    setvbuf(out, NULL, _IONBF, 0);
    *rc = batch_run(job, out, err);
    fclose(out);
    fclose(err);
    job->stop = NULL;
    return s.text;
}

static void test_interrupted_file_says_partial(void **state)
{
    (void)state;
    batch_job job;
    char err[512];
    default_job(&job, CLI_FORMAT_CSV);
    assert_int_equal(batch_sweep_parse("turn.slip_outer=0.1:0.9:0.2", &job.sweeps[0], err, sizeof err), 0);
    job.nsweeps = 1;
    int rc;
    /* CSV: the two rows done, then one comment line, the last */
    char *text = run_stopped(&job, ",ok\n", 2, &rc);
    assert_int_equal(rc, BATCH_INTERRUPTED);
    const char *tail = "\n# interrupted after 2 of 5 points: this file holds only those\n";
    assert_true(strlen(text) > strlen(tail));
    assert_string_equal(text + strlen(text) - strlen(tail), tail);
    int lines = 0;
    for (const char *p = text; *p; p++)
        lines += *p == '\n';
    assert_int_equal(lines, 1 + 2 + 1);   /* header, 2 points, the comment */
    free(text);

    /* a run not stopped has no such line */
    int rc0;
    text = run_to_string(&job, &rc0);
    assert_int_equal(rc0, 0);
    assert_null(strstr(text, "interrupted"));
    free(text);

    /* table: the same words after the notes */
    job.format = CLI_FORMAT_TABLE;
    text = run_stopped(&job, "\n0.3 ", 1, &rc);
    assert_int_equal(rc, BATCH_INTERRUPTED);
    assert_string_equal(text + strlen(text) - strlen(tail), tail);
    assert_null(strstr(text, "\n0.5 "));
    free(text);

    /* JSON: still one well-formed object, with a note and "interrupted" */
    job.format = CLI_FORMAT_JSON;
    text = run_stopped(&job, "\"reached\": ", 2, &rc);
    assert_int_equal(rc, BATCH_INTERRUPTED);
    const char *jtail = "  \"notes\": [\n    \"interrupted after 2 of 5 points: this file holds only those\"],\n"
                        "  \"interrupted\": {\"done\": 2, \"planned\": 5}\n}\n";
    assert_true(strlen(text) > strlen(jtail));
    assert_string_equal(text + strlen(text) - strlen(jtail), jtail);
    int points = 0;
    for (const char *p = text; (p = strstr(p, "\"reached\": ")) != NULL; p++)
        points++;
    assert_int_equal(points, 2);
    assert_balanced(text);
    free(text);

    /* not stopped: "interrupted": null, the notes empty */
    text = run_to_string(&job, &rc0);
    assert_non_null(strstr(text, "  \"notes\": [],\n  \"interrupted\": null\n}\n"));
    free(text);
}

/* A study (sensitivity and uncertainty) that a signal stops says so in its
 * file too: stopped before its first sample, each format ends with what
 * was done; the JSON stays one object. */
static void test_interrupted_study_says_partial(void **state)
{
    (void)state;
    static const cli_format formats[] = {CLI_FORMAT_CSV, CLI_FORMAT_TABLE, CLI_FORMAT_JSON};
    for (size_t k = 0; k < 3; k++) {
        static batch_job job;
        default_job(&job, formats[k]);
        job.sensitivity = true;
        job.sensitivity_result = TT_OUT_COUNT;
        job.samples = 1000;
        job.seed = 1;
        char err[300];
        assert_int_equal(batch_apply_uncertain(&job, "soil.cohesion=0.5kPa", err, sizeof err), 0);
        static volatile sig_atomic_t stop;
        stop = 1;
        job.stop = &stop;
        int rc;
        char *text = run_to_string(&job, &rc);
        assert_int_equal(rc, BATCH_INTERRUPTED);
        const char *note = strstr(text, "interrupted after 0 of 1000 samples and 0 of ");
        assert_non_null(note);
        assert_non_null(strstr(note, " sensitivity rows: this file holds only those"));
        if (formats[k] == CLI_FORMAT_JSON) {
            assert_non_null(strstr(text, "  \"interrupted\": \"interrupted after 0 of 1000 samples"));
            assert_true(text[strlen(text) - 2] == '}');
        } else {
            /* the last line */
            assert_true(note > text + 2 && note[-2] == '#' && note[-3] == '\n');
            assert_non_null(strchr(note, '\n'));
            assert_true(strchr(note, '\n')[1] == '\0');
        }
        free(text);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cli_batch_options),
        cmocka_unit_test(test_cli_plain_preset_is_not_batch),
        cmocka_unit_test(test_cli_errors),
        cmocka_unit_test(test_cli_sensitivity_word),
        cmocka_unit_test(test_set_with_units),
        cmocka_unit_test(test_set_errors),
        cmocka_unit_test(test_sweep_values_are_clean_decimals),
        cmocka_unit_test(test_sweep_errors),
        cmocka_unit_test(test_sweep_unit_written_once),
        cmocka_unit_test(test_set_bare_number_note),
        cmocka_unit_test(test_number_round_trip),
        cmocka_unit_test(test_csv_single_point_matches_core),
        cmocka_unit_test(test_csv_grid_row_major_and_invalid_points),
        cmocka_unit_test(test_straight_has_empty_radius),
        cmocka_unit_test(test_json_labels_paper_and_extensions),
        cmocka_unit_test(test_invalid_base_is_refused_before_output),
        cmocka_unit_test(test_output_deterministic),
        cmocka_unit_test(test_predicted_outputs),
        cmocka_unit_test(test_no_turn_is_said_plainly),
        cmocka_unit_test(test_baseline_columns),
        cmocka_unit_test(test_baseline_mirror_no_negative_zero),
        cmocka_unit_test(test_interrupted_file_says_partial),
        cmocka_unit_test(test_interrupted_study_says_partial),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
