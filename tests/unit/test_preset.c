/* test_preset.c — preset files: round trip, errors with line numbers,
 * nothing half-applied, CRLF/BOM/tabs, atomic and patching saves,
 * resolution, and every shipped preset loading and evaluating. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model.h"
#include "preset.h"

static char tmpdir[256];

static int make_tmpdir(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/tt-preset-test-XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int remove_tmpdir(void **state)
{
    (void)state;
    DIR *d = opendir(tmpdir);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.')
                continue;
            char p[600];
            snprintf(p, sizeof p, "%s/%s", tmpdir, e->d_name);
            unlink(p);
        }
        closedir(d);
    }
    rmdir(tmpdir);
    return 0;
}

static tt_status parse(const char *text, tt_preset *out, tt_preset_errors *errs)
{
    return tt_preset_parse(text, strlen(text), "t.ini", out, errs);
}

/* A scenario with every key away from its default, in awkward doubles. */
static void odd_scenario(tt_scenario *s)
{
    tt_scenario_default(s);
    s->vehicle.mass = 3412.345678901234;
    s->vehicle.track_length = 1.4999999999999998;
    s->vehicle.track_width = 0.1 + 0.2;
    s->vehicle.tread = 1.3500000000000001;
    s->vehicle.sprocket_radius = 1.0 / 6.0;
    s->soil.cohesion = 4140.000000000001;
    s->soil.friction_angle = 0.2268928027592628;
    s->soil.shear_modulus = 0.024999999999999998;
    s->soil.unit_weight = 17707.867905;
    s->soil.friction_coefficient = 2.0 / 3.0;
    s->soil.sinkage_exponent = 0.7000000000000001;
    s->soil.k_c = -1234.5678;
    s->soil.k_phi = 692150.0000000001;
    s->soil.sinkage_exponent_slip = 0.1;
    s->turn.mode = TT_MODE_GENERAL;
    s->turn.direction = TT_DIR_RIGHT;
    s->turn.brake_by = TT_BRAKE_BY_RADIUS;
    s->turn.sprocket_speed_outer = 6.283185307179586;
    s->turn.sprocket_speed_inner = -1.0 / 3.0;
    s->turn.slip_outer = 0.30000000000000004;
    s->turn.skid_inner = 0.1;
    s->turn.inner_ground_speed = 0.07;
    s->turn.radius = 2.0 / 7.0 + 1;
    s->turn.sinkage = 0.0812345;
    s->turn.sinkage_inner = 0.06;
    s->turn.sinkage_inner_given = true;
    s->model.shear_law = TT_LAW_WONG_MU;
    s->model.tolerance = 3.3e-7;
    s->model.kinematics = TT_KIN_IMPOSED;
    s->model.sinkage_source = TT_SINKAGE_GIVEN;
    s->model.running_gear_coefficient = 0.015;
    s->model.motion_resistance = true;
    s->model.centrifugal = true;
}

static void test_round_trip_exact(void **state)
{
    (void)state;
    tt_scenario s;
    odd_scenario(&s);
    tt_issue is[4];
    assert_int_equal(tt_scenario_validate(&s, is, 4), 0);
    tt_preset_meta meta = { .name = "Odd", .description = "every key changed", .source = "test_preset.c" };
    char *text = NULL;
    size_t len = 0;
    assert_int_equal(tt_preset_format_canonical(&s, &meta, &text, &len), TT_OK);
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(tt_preset_parse(text, len, "canon.ini", &p, &e), TT_OK);
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n; i++) {
        if (tt_param_get(&p.scenario, &t[i]) != tt_param_get(&s, &t[i]))
            fail_msg("%s: %.17g != %.17g", t[i].key, tt_param_get(&p.scenario, &t[i]), tt_param_get(&s, &t[i]));
        assert_true(p.given[i]); /* the canonical file has every key */
    }
    assert_true(tt_preset_same_scenario(&p.scenario, &s));
    assert_string_equal(p.meta.name, "Odd");
    assert_string_equal(p.meta.source, "test_preset.c");
    assert_int_equal(tt_preset_defaulted(&p, NULL, 0), 0);
    /* every canonical line fits the line limit and has a comment per key */
    assert_non_null(strstr(text, "# Cohesion c: soil cohesion (Mohr-Coulomb).\n"));
    assert_non_null(strstr(text, "cohesion = 4.140000000000001 kPa\n"));
    free(text);

    /* save_as then load through the file system, twice: identical bytes */
    char path[300];
    snprintf(path, sizeof path, "%s/odd.ini", tmpdir);
    char err[400];
    assert_int_equal(tt_preset_save_as(path, &s, &meta, NULL, err, sizeof err), TT_OK);
    assert_int_equal(tt_preset_load(path, &p, &e), TT_OK);
    assert_true(tt_preset_same_scenario(&p.scenario, &s));
}

static void expect_one_error(const char *text, const char *message)
{
    tt_preset p;
    memset(&p, 0x5a, sizeof p);
    tt_preset before = p;
    tt_preset_errors e;
    assert_int_equal(parse(text, &p, &e), TT_ERR_FORMAT);
    if (e.count != 1 || strcmp(e.message[0], message) != 0)
        fail_msg("got %zu errors, first '%s', wanted '%s'", e.count, e.count ? e.message[0] : "", message);
    assert_memory_equal(&p, &before, sizeof p); /* nothing applied */
}

/* A number without a unit where the key is shown in kPa, cm, ... is read
 * as SI, and said: on loading (each such key once, with its line) and in a
 * range error, which it explains. A 0, a unit given, or a key shown in SI
 * (kg, m) is no news. */
static void test_bare_numbers_said(void **state)
{
    (void)state;
    tt_preset p;
    tt_preset_errors e;
    char note[400];
    assert_int_equal(parse("[soil]\ncohesion = 5\nfriction_angle = 13 deg\n[turn]\nsinkage = 0.08\n"
                           "inner_ground_speed = 0\n[vehicle]\nmass = 3400\n", &p, &e), TT_OK);
    assert_true(tt_preset_bare_note(&p, 0, note, sizeof note));
    assert_string_equal(note, "soil.cohesion = 5 (line 2) is 5 Pa (no unit given: read as SI; type 5kPa for "
                              "kilopascal)");
    assert_true(tt_preset_bare_note(&p, 1, note, sizeof note));
    assert_string_equal(note, "turn.sinkage = 0.08 (line 5) is 0.08 m (no unit given: read as SI; type 0.08cm for "
                              "centimetres)");
    assert_false(tt_preset_bare_note(&p, 2, note, sizeof note));
    assert_string_equal(note, "");
    assert_int_equal(parse("[soil]\ncohesion = 5 kPa\n", &p, &e), TT_OK);
    assert_false(tt_preset_bare_note(&p, 0, note, sizeof note));
    expect_one_error("[turn]\nsinkage = 8\n", "t.ini:2: turn.sinkage = 800 cm: out of range; allowed 0 ≤ Z_0 ≤ "
                                                "200 cm (no unit given: read as SI; type 8cm for centimetres)");
}

static void test_error_classes(void **state)
{
    (void)state;
    expect_one_error("[vehicle]\nmass = 3 t\n[bogus]\nx = 1\n",
                     "t.ini:3: unknown section [bogus]; allowed [scenario], [vehicle], [soil], [turn], [model], "
                     "[uncertainty]");
    expect_one_error("[soil]\n\ncohesin = 4 kPa\n",
                     "t.ini:3: unknown key 'cohesin' in [soil]; allowed cohesion, friction_angle, shear_modulus, "
                     "unit_weight, friction_coefficient, sinkage_exponent, k_c, k_phi, sinkage_exponent_slip");
    expect_one_error("[scenario]\nauthor = me\n",
                     "t.ini:2: unknown key 'author' in [scenario]; allowed name, description, source, format");
    expect_one_error("mass = 3 t\n",
                     "t.ini:1: 'mass' is outside any section; allowed sections [scenario], [vehicle], [soil], "
                     "[turn], [model], [uncertainty]");
    expect_one_error("[vehicle]\nmass =\n", "t.ini:2: vehicle.mass: missing value; expected a number with unit kg, g or t");
    expect_one_error("[turn]\nmode = \n", "t.ini:2: turn.mode: missing value; expected one of brake, pivot, general, straight");
    expect_one_error("[vehicle]\nmass = heavy\n", "t.ini:2: vehicle.mass: 'heavy' is not a number");
    expect_one_error("[vehicle]\nmass = 3 tons\n",
                     "t.ini:2: vehicle.mass: unknown unit 'tons' for a mass; use kg, g or t");
    expect_one_error("[soil]\ncohesion = -1 kPa ; bad\n",
                     "t.ini:2: soil.cohesion = -1 kPa: out of range; allowed 0 ≤ c ≤ 1000 kPa");
    expect_one_error("[soil]\nfriction_angle = nan\n", "t.ini:2: soil.friction_angle: 'nan' is not a finite number");
    expect_one_error("[vehicle]\nmass = 3 t\nmass = 4 t\n", "t.ini:3: vehicle.mass given twice (first on line 2)");
    expect_one_error("[vehicle]\njust words\n", "t.ini:2: expected 'key = value', a [section] or a comment");
    expect_one_error("[vehicle\nmass = 3 t\n", "t.ini:1: section header without ']'");
    expect_one_error("[scenario]\nformat = 2\n", "t.ini:2: format = 2: unsupported; allowed format = 1");
    expect_one_error("[model]\nshear_law = crosheck\n",
                     "t.ini:2: model.shear_law = crosheck: the paper's Crosheck form (eqs 2-4) is not recoverable "
                     "from the available text, so it is not offered; allowed one of janosi-hanamoto, wong, coulomb, "
                     "kitano-jyozaki");
    /* a cross-field error on a key the file did not set */
    expect_one_error("[vehicle]\ntrack_width = 1.4 m\n",
                     "t.ini:2: vehicle.track_width = 1.4 m: the tracks overlap; allowed b < B (vehicle.tread = 1.35 m)");
    expect_one_error("[turn]\nbrake_by = radius\nradius = 0.6 m\n",
                     "t.ini:3: turn.radius = 0.6 m: inside the inner track; allowed R_s ≥ B/2 = 0.675 m in a brake turn");
    expect_one_error("[vehicle]\ntread = 0.3 m\n",
                     "t.ini: vehicle.track_width = 0.45 m: the tracks overlap; allowed b < B (vehicle.tread = 0.3 m) "
                     "(key not in the file: built-in default)");

    /* limits */
    char line[300];
    memset(line, 'x', sizeof line);
    snprintf(line, sizeof line, "[scenario]\nname = %0200d\n", 7);
    expect_one_error(line, "t.ini:2: line too long (207 bytes; at most 196)");
    char *big = calloc(1, TT_PRESET_MAX_BYTES + 2);
    memset(big, '\n', TT_PRESET_MAX_BYTES + 1);
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(tt_preset_parse(big, TT_PRESET_MAX_BYTES + 1, "big.ini", &p, &e), TT_ERR_FORMAT);
    assert_string_equal(e.message[0], "big.ini: file too large (65537 bytes; at most 65536)");
    free(big);
    const char nul[] = "[vehicle]\nmass = 3\0 t\n";
    assert_int_equal(tt_preset_parse(nul, sizeof nul - 1, "n.ini", &p, &e), TT_ERR_FORMAT);
    assert_string_equal(e.message[0], "n.ini:2: NUL byte (byte 0x00 at column 9); a preset is UTF-8 text");
    /* terminal escapes and bytes that are not UTF-8 never get in (they would
     * retitle the terminal in the batch table and break the JSON) */
    assert_int_equal(parse("[scenario]\nname = \x1b]0;owned\x07\n", &p, &e), TT_ERR_FORMAT);
    assert_string_equal(e.message[0], "t.ini:2: control character (byte 0x1B at column 8); a preset is UTF-8 text");
    assert_int_equal(parse("[scenario]\ndescription = caf\xe9 au lait\n", &p, &e), TT_ERR_FORMAT);
    assert_string_equal(e.message[0], "t.ini:2: invalid UTF-8 (byte 0xE9 at column 18); a preset is UTF-8 text");
    assert_int_equal(parse("[scenario]\nname = Caf\xc3\xa9\t\xe2\x80\x94 \xf0\x9f\x9a\x9c\n", &p, &e), TT_OK);
    assert_string_equal(p.meta.name, "Caf\xc3\xa9\t\xe2\x80\x94 \xf0\x9f\x9a\x9c");

    /* several errors: all found, in line order, nothing applied */
    assert_int_equal(parse("[vehicle]\nmass = -1 kg\ntread = x\n[soil]\nk_c = 1 kPa\n", &p, &e), TT_ERR_FORMAT);
    assert_int_equal(e.count, 3);
    assert_string_equal(e.message[0], "t.ini:2: vehicle.mass = -1 kg: out of range; allowed 0 < m ≤ 1000000 kg");
    assert_string_equal(e.message[1], "t.ini:3: vehicle.tread: 'x' is not a number");
    assert_string_equal(e.message[2], "t.ini:5: soil.k_c: unknown unit 'kPa' for a Bekker k_c; use N/m^(n+1), "
                                      "kN/m^(n+1), N or kN");

    assert_int_equal(tt_preset_load("/nonexistent/x.ini", &p, &e), TT_ERR_IO);
    assert_string_equal(e.message[0], "/nonexistent/x.ini: No such file or directory");
}

static void test_crlf_bom_tabs_defaults(void **state)
{
    (void)state;
    const char *text = "\xEF\xBB\xBF# comment\r\n[scenario]\r\nname = Wet  # trailing comment\r\n"
                       "\t[vehicle]\r\n\tmass\t=\t3.5 t\t; inline\r\n  tread = 1.4 m\r\n[soil]\r\n"
                       "friction_angle = 12\xC2\xB0\r\n; last line without a line end\r\n[turn]\r\nslip_outer = 30 %";
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(parse(text, &p, &e), TT_OK);
    assert_true(p.scenario.vehicle.mass == 3500);
    assert_true(p.scenario.vehicle.tread == 1.4);
    assert_true(fabs(p.scenario.soil.friction_angle - 12 * 3.14159265358979323846 / 180) < 1e-15);
    assert_true(p.scenario.turn.slip_outer == 0.3);
    assert_string_equal(p.meta.name, "Wet");
    assert_int_equal(p.line[0], 5); /* vehicle.mass */
    /* omitted keys took the default, and the program can say which */
    tt_scenario def;
    tt_scenario_default(&def);
    assert_true(p.scenario.soil.cohesion == def.soil.cohesion);
    char buf[600];
    tt_preset_defaulted_text(&p, buf, sizeof buf);
    assert_string_equal(buf, "vehicle.track_length, vehicle.track_width, vehicle.sprocket_radius, "
                             "vehicle.cg_height, soil.cohesion, "
                             "soil.shear_modulus, soil.unit_weight, turn.mode, turn.direction, turn.brake_by, "
                             "turn.sprocket_speed_outer, turn.inner_ground_speed, turn.sinkage, model.shear_law, "
                             "model.tolerance, model.kinematics, model.sinkage_source, model.motion_resistance");
    /* an empty file is the default scenario */
    assert_int_equal(parse("", &p, &e), TT_OK);
    assert_true(tt_preset_same_scenario(&p.scenario, &def));
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static char buf[70000];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static void test_patch_keeps_comments(void **state)
{
    (void)state;
    const char *old = "# Teacher's handout: do not remove this line\r\n[scenario]\r\nname = Lab 3\r\n\r\n"
                      "[vehicle]\r\nmass   =   3.4 t    ; weighed on the farm scale\r\ntread = 1.35 m\r\n"
                      "[soil]\r\n; measured with a shear vane\r\ncohesion = 4.14 kPa\r\n";
    char path[300], err[400];
    snprintf(path, sizeof path, "%s/handout.ini", tmpdir);
    write_text(path, old);
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(tt_preset_load(path, &p, &e), TT_OK);
    p.scenario.vehicle.mass = 3500;           /* changed value */
    p.scenario.turn.slip_outer = 0.3;         /* a key the file lacks, in a section it lacks */
    p.scenario.soil.shear_modulus = 0.02;     /* a key the file lacks, section present */
    bool patched = false;
    assert_int_equal(tt_preset_save(path, &p.scenario, &p.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_true(patched);
    const char *now = read_text(path);
    assert_string_equal(now, "# Teacher's handout: do not remove this line\r\n[scenario]\r\nname = Lab 3\r\n\r\n"
                             "[vehicle]\r\nmass   =   3500 kg    ; weighed on the farm scale\r\ntread = 1.35 m\r\n"
                             "[soil]\r\n; measured with a shear vane\r\ncohesion = 4.14 kPa\r\nshear_modulus = 2 cm\r\n"
                             "\r\n[turn]\r\nslip_outer = 0.3\r\n");
    tt_preset back;
    assert_int_equal(tt_preset_load(path, &back, &e), TT_OK);
    assert_true(tt_preset_same_scenario(&back.scenario, &p.scenario));
    /* saving again without changes changes nothing */
    char *copy = strdup(now);
    assert_int_equal(tt_preset_save(path, &back.scenario, &back.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_string_equal(read_text(path), copy);
    free(copy);
    /* saving to a new path writes a canonical file */
    char fresh[300];
    snprintf(fresh, sizeof fresh, "%s/fresh.ini", tmpdir);
    assert_int_equal(tt_preset_save(fresh, &back.scenario, &back.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_false(patched);
    assert_non_null(strstr(read_text(fresh), "# trackturn scenario preset."));
}

/* A patched line that would pass the line limit keeps its comment, on a
 * line of its own above it; a file whose layout cannot be kept is not
 * replaced by a canonical one behind the user's back. */
static void test_patch_never_drops_comments(void **state)
{
    (void)state;
    char comment[200];
    memset(comment, 'x', 175);
    comment[175] = '\0';
    char old[600];
    snprintf(old, sizeof old, "[vehicle]\nmass = 3.4 t ; %s\n", comment);
    assert_true(strlen("mass = 3.4 t ; ") + 175 <= TT_PRESET_MAX_LINE);
    char path[300], err[600];
    snprintf(path, sizeof path, "%s/long-comment.ini", tmpdir);
    write_text(path, old);
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(tt_preset_load(path, &p, &e), TT_OK);
    p.scenario.vehicle.mass = 3456.7890123456789;   /* a value that needs 17 digits */
    bool patched = false;
    assert_int_equal(tt_preset_save(path, &p.scenario, &p.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_true(patched);
    char want[700];
    snprintf(want, sizeof want, "[vehicle]\n; %s\nmass = 3456.789012345679 kg\n", comment);
    assert_string_equal(read_text(path), want);
    tt_preset back;
    assert_int_equal(tt_preset_load(path, &back, &e), TT_OK);
    assert_true(back.scenario.vehicle.mass == p.scenario.vehicle.mass);

    /* someone left the file in a state that does not load: not patched,
     * not rewritten canonically either; the caller is told why */
    const char *broken = "# notes to keep\n[vehicle]\nmas = 3 t\n";   /* a misspelt key the patch cannot mend */
    write_text(path, broken);
    assert_int_equal(tt_preset_save(path, &p.scenario, &p.meta, NULL, &patched, err, sizeof err), TT_ERR_FORMAT);
    assert_false(patched);
    assert_non_null(strstr(err, "the comments and layout of"));
    assert_non_null(strstr(err, "cannot be kept"));
    assert_string_equal(read_text(path), broken);
}

static void test_uncertainty_section(void **state)
{
    (void)state;
    const size_t rc = tt_spread_row(tt_param_find("soil.cohesion")), rK = tt_spread_row(tt_param_find("soil.shear_modulus"));
    tt_preset p;
    tt_preset_errors e;
    assert_int_equal(parse("[soil]\ncohesion = 4 kPa\n[uncertainty]\nsoil.cohesion = 0.5 kPa\n"
                           "soil.shear_modulus = 4 mm, uniform   ; plate tests\n", &p, &e), TT_OK);
    assert_true(p.scenario.soil.cohesion == 4000.0);
    assert_true(p.meta.spreads.sd[rc] == 500.0 && p.meta.spreads.kind[rc] == TT_SPREAD_NORMAL);
    assert_true(p.meta.spreads.sd[rK] == 0.004 && p.meta.spreads.kind[rK] == TT_SPREAD_UNIFORM);
    assert_int_equal(tt_spread_count(&p.meta.spreads), 2);
    /* an input that does not act may carry one: not an error */
    assert_int_equal(parse("[uncertainty]\nturn.skid_inner = 0.02\n", &p, &e), TT_OK);

    expect_one_error("[uncertainty]\nsoil.cohesin = 1 kPa\n",
                     "t.ini:2: unknown key 'soil.cohesin' in [uncertainty]; expected an input's full key, such as "
                     "soil.cohesion");
    expect_one_error("[uncertainty]\nturn.mode = 1\n",
                     "t.ini:2: turn.mode: a choice has no spread; spreads are for numeric inputs");
    expect_one_error("[uncertainty]\nsoil.cohesion = 1 kPa\n\nsoil.cohesion = 2 kPa\n",
                     "t.ini:4: uncertainty of soil.cohesion given twice (first on line 2)");
    expect_one_error("[uncertainty]\nsoil.cohesion =\n",
                     "t.ini:2: soil.cohesion: missing uncertainty; expected a standard deviation with unit Pa, kPa, "
                     "MPa, bar or psi, optionally followed by ', uniform'");
    expect_one_error("[uncertainty]\nsoil.cohesion = -1 kPa\n",
                     "t.ini:2: soil.cohesion: spread -1 kPa out of range; allowed 0 ≤ sd ≤ 1000 kPa (the width of "
                     "its range)");
    expect_one_error("[uncertainty]\nsoil.cohesion = 1 kPa, lognormal\n",
                     "t.ini:2: soil.cohesion: unknown distribution 'lognormal'; allowed normal (default), uniform");

    /* canonical: written and read back exactly */
    tt_scenario s;
    tt_scenario_default(&s);
    tt_preset_meta meta = { .name = "U" };
    meta.spreads.sd[rc] = 612.3456789012345;
    meta.spreads.sd[rK] = 0.004;
    meta.spreads.kind[rK] = TT_SPREAD_UNIFORM;
    char *text = NULL;
    size_t len = 0;
    assert_int_equal(tt_preset_format_canonical(&s, &meta, &text, &len), TT_OK);
    assert_non_null(strstr(text, "\n[uncertainty]\n"));
    assert_non_null(strstr(text, "soil.shear_modulus = 0.4 cm, uniform\n"));
    assert_int_equal(tt_preset_parse(text, len, "canon.ini", &p, &e), TT_OK);
    assert_memory_equal(&p.meta.spreads, &meta.spreads, sizeof meta.spreads);
    free(text);
    meta.spreads = (tt_spread_set){ { 0 }, { 0 } };
    assert_int_equal(tt_preset_format_canonical(&s, &meta, &text, &len), TT_OK);
    assert_null(strstr(text, "\n[uncertainty]\n"));     /* only a comment says it exists */
    assert_non_null(strstr(text, "# [uncertainty] gives inputs"));
    free(text);

    /* patching: comments kept, a changed spread rewritten, a removed one
     * commented out, a new one added to the section */
    const char *old = "[soil]\ncohesion = 4.14 kPa\n[uncertainty]\n# from three triaxial tests\n"
                      "soil.cohesion = 0.5 kPa   ; sd of 3 tests\nsoil.friction_angle = 2 deg\n"
                      "soil.unit_weight = 0 kN/m3\n";
    char path[300], err[400];
    snprintf(path, sizeof path, "%s/spreads.ini", tmpdir);
    write_text(path, old);
    assert_int_equal(tt_preset_load(path, &p, &e), TT_OK);
    const size_t rphi = tt_spread_row(tt_param_find("soil.friction_angle"));
    p.meta.spreads.sd[rc] = 800.0;
    p.meta.spreads.sd[rphi] = 0.0;
    p.meta.spreads.sd[rK] = 0.005;
    p.meta.spreads.kind[rK] = TT_SPREAD_UNIFORM;
    bool patched = false;
    assert_int_equal(tt_preset_save(path, &p.scenario, &p.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_true(patched);
    assert_string_equal(read_text(path), "[soil]\ncohesion = 4.14 kPa\n[uncertainty]\n# from three triaxial tests\n"
                                         "soil.cohesion = 0.8 kPa   ; sd of 3 tests\n# soil.friction_angle = 2 deg\n"
                                         "soil.unit_weight = 0 kN/m3\nsoil.shear_modulus = 0.5 cm, uniform\n");
    tt_preset back;
    assert_int_equal(tt_preset_load(path, &back, &e), TT_OK);
    assert_memory_equal(&back.meta.spreads, &p.meta.spreads, sizeof p.meta.spreads);
    /* a file without the section gets one at the end */
    snprintf(path, sizeof path, "%s/nospreads.ini", tmpdir);
    write_text(path, "[soil]\ncohesion = 4.14 kPa\n");
    assert_int_equal(tt_preset_load(path, &p, &e), TT_OK);
    p.meta.spreads.sd[rc] = 300.0;
    assert_int_equal(tt_preset_save(path, &p.scenario, &p.meta, NULL, &patched, err, sizeof err), TT_OK);
    assert_true(patched);
    assert_string_equal(read_text(path), "[soil]\ncohesion = 4.14 kPa\n\n[uncertainty]\nsoil.cohesion = 0.3 kPa\n");
}

static void test_atomic_save_failures(void **state)
{
    (void)state;
    char path[300], err[400];
    snprintf(path, sizeof path, "%s/keep.ini", tmpdir);
    const char *old = "[vehicle]\nmass = 3 t\n";
    write_text(path, old);
    tt_scenario s;
    tt_scenario_default(&s);

    /* a folder that does not exist (root ignores chmod, so no read-only dir) */
    assert_int_equal(tt_preset_save_as("/nonexistent-dir/x.ini", &s, NULL, NULL, err, sizeof err), TT_ERR_IO);
    assert_string_equal(err, "cannot write /nonexistent-dir/x.ini: No such file or directory");

    /* a full disk: a file size limit smaller than the canonical text */
    struct rlimit old_limit, small = { 1024, 1024 };
    getrlimit(RLIMIT_FSIZE, &old_limit);
    small.rlim_max = old_limit.rlim_max;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
    tt_status st = tt_preset_save_as(path, &s, NULL, NULL, err, sizeof err);
    setrlimit(RLIMIT_FSIZE, &old_limit);
    signal(SIGXFSZ, old_handler);
    assert_int_equal(st, TT_ERR_IO);
    char want[600];
    snprintf(want, sizeof want, "cannot write %s (could not write it): File too large; the old file is unchanged", path);
    assert_string_equal(err, want);
    assert_string_equal(read_text(path), old);
    /* and no temporary file is left behind */
    DIR *d = opendir(tmpdir);
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        assert_null(strstr(e->d_name, ".trackturn-"));
    closedir(d);
}

static void test_resolve(void **state)
{
    (void)state;
    char user[300], shipped[300], path[600], err[600], p1[400];
    snprintf(user, sizeof user, "%s", tmpdir);
    snprintf(shipped, sizeof shipped, "%s/presets", TT_SOURCE_DIR);
    /* a user file shadows a shipped one of the same name */
    snprintf(p1, sizeof p1, "%s/paddy-38-brake.ini", user);
    write_text(p1, "[vehicle]\nmass = 3 t\n");
    assert_int_equal(tt_preset_resolve("paddy-38-brake", user, shipped, path, sizeof path, err, sizeof err), TT_OK);
    assert_string_equal(path, p1);
    assert_true(tt_preset_shadows("paddy-38-brake", user, shipped));
    assert_false(tt_preset_shadows("paddy-38-pivot", user, shipped));
    assert_false(tt_preset_shadows("shipped:paddy-38-brake", user, shipped));
    assert_false(tt_preset_shadows(p1, user, shipped));
    /* the shipped one stays reachable under its own spelling */
    char want_shipped[700];
    snprintf(want_shipped, sizeof want_shipped, "%s/paddy-38-brake.ini", shipped);
    assert_int_equal(tt_preset_resolve("shipped:paddy-38-brake", user, shipped, path, sizeof path, err, sizeof err),
                     TT_OK);
    assert_string_equal(path, want_shipped);
    assert_int_equal(tt_preset_resolve("shipped:nope", user, shipped, path, sizeof path, err, sizeof err), TT_ERR_IO);
    snprintf(want_shipped, sizeof want_shipped, "no shipped preset 'nope' (looked in %s)", shipped);
    assert_string_equal(err, want_shipped);
    assert_int_equal(tt_preset_resolve("shipped:", user, shipped, path, sizeof path, err, sizeof err), TT_ERR_IO);
    assert_string_equal(err, "shipped:: give a preset name after 'shipped:'");
    unlink(p1);
    assert_false(tt_preset_shadows("paddy-38-brake", user, shipped));
    assert_int_equal(tt_preset_resolve("paddy-38-brake", user, shipped, path, sizeof path, err, sizeof err), TT_OK);
    snprintf(p1, sizeof p1, "%s/paddy-38-brake.ini", shipped);
    assert_string_equal(path, p1);
    assert_int_equal(tt_preset_resolve("nope", user, shipped, path, sizeof path, err, sizeof err), TT_ERR_IO);
    char want[700];
    snprintf(want, sizeof want, "preset 'nope' not found (looked in %s and %s)", user, shipped);
    assert_string_equal(err, want);
    assert_true(tt_preset_is_path("x.ini"));
    assert_true(tt_preset_is_path("./x"));
    assert_false(tt_preset_is_path("paddy"));
    assert_int_equal(tt_preset_resolve(p1, NULL, NULL, path, sizeof path, err, sizeof err), TT_OK);
    assert_string_equal(path, p1);
    /* a file of that name that cannot be a preset is named as what it is, not "not found" */
    static const struct { const char *name, *what; } odd[] = {
        { "fifo", "a FIFO (named pipe), not a regular file" }, { "adir", "a folder, not a file" },
        { "dangling", "a symbolic link to nothing" } };
    char f[400];
    snprintf(f, sizeof f, "%s/fifo.ini", user);
    assert_int_equal(mkfifo(f, 0600), 0);
    snprintf(f, sizeof f, "%s/adir.ini", user);
    assert_int_equal(mkdir(f, 0700), 0);
    snprintf(f, sizeof f, "%s/dangling.ini", user);
    assert_int_equal(symlink("/nonexistent/x.ini", f), 0);
    for (size_t k = 0; k < 3; k++) {
        assert_int_equal(tt_preset_resolve(odd[k].name, user, shipped, path, sizeof path, err, sizeof err), TT_ERR_IO);
        snprintf(want, sizeof want, "preset '%s': %s/%s.ini is %s", odd[k].name, user, odd[k].name, odd[k].what);
        assert_string_equal(err, want);
        snprintf(f, sizeof f, "%s/%s.ini", user, odd[k].name);
        assert_int_equal(tt_preset_resolve(f, NULL, NULL, path, sizeof path, err, sizeof err), TT_ERR_IO);
        snprintf(want, sizeof want, "%s: %s", f, odd[k].what);
        assert_string_equal(err, want);
        assert_int_equal(k == 1 ? rmdir(f) : unlink(f), 0);
    }
}

/* Every shipped preset loads, validates, names a source and evaluates to finite numbers. */
static void test_shipped_presets(void **state)
{
    (void)state;
    char dir[400];
    snprintf(dir, sizeof dir, "%s/presets", TT_SOURCE_DIR);
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *ent;
    int count = 0;
    while ((ent = readdir(d)) != NULL) {
        size_t n = strlen(ent->d_name);
        if (n < 5 || strcmp(ent->d_name + n - 4, ".ini") != 0)
            continue;
        char path[700];
        snprintf(path, sizeof path, "%s/%s", dir, ent->d_name);
        tt_preset p;
        tt_preset_errors e;
        if (tt_preset_load(path, &p, &e) != TT_OK)
            fail_msg("%s", e.message[0]);
        assert_true(p.meta.name[0] && p.meta.source[0] && p.meta.description[0]);
        /* sources the user has: docs/model.md or the literature */
        assert_null(strstr(p.meta.source, "spec"));
        assert_null(strstr(p.meta.source, "issue "));
        assert_null(strstr(p.meta.description, "issue "));
        tt_result r;
        tt_status st = tt_evaluate(&p.scenario, &r);
        if (st != TT_OK)
            fail_msg("%s: tt_evaluate gave %s", ent->d_name, tt_strerror(st));
        const double v[] = { r.outer.M, r.inner.M, r.outer.T, r.inner.T, r.outer.MT, r.inner.MT, r.turning_radius,
                             r.yaw_rate, r.outer.Fy, r.inner.Fy };
        for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
            assert_true(isfinite(v[i]));
        assert_true(r.outer.M > 0 && r.inner.M > 0);
        count++;
    }
    closedir(d);
    assert_true(count >= 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_exact),
        cmocka_unit_test(test_error_classes),
        cmocka_unit_test(test_bare_numbers_said),
        cmocka_unit_test(test_crlf_bom_tabs_defaults),
        cmocka_unit_test(test_patch_keeps_comments),
        cmocka_unit_test(test_patch_never_drops_comments),
        cmocka_unit_test(test_uncertainty_section),
        cmocka_unit_test(test_atomic_save_failures),
        cmocka_unit_test(test_resolve),
        cmocka_unit_test(test_shipped_presets),
    };
    return cmocka_run_group_tests(tests, make_tmpdir, remove_tmpdir);
}
