/* screen_tests.c — the interactive calculator driven on a pseudo-terminal
 * (make screen-test). Usage: screen-test ./build/trackturn
 *
 * Each test starts the real binary at 80x24 with a throwaway home, types
 * keys and waits (with a timeout) for what a user would see. Expected
 * numbers come from the core itself (tt_evaluate, the key table's own
 * formatting), so a test fails when the screen disagrees with the model.
 * Prints "screen: N passed, N failed" last; exits 1 on any failure. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fieldnav.h"
#include "harness.h"
#include "model.h"
#include "preset.h"
#include "scenario.h"
#include "sensitivity.h"
#include "uncertainty.h"
#include "../unit/reference.h"

static const char *binary;
static int n_passed, n_failed;
static bool cur_failed;
static scr_session *cur_session;

/* ---- reporting ---------------------------------------------------------- */

static void failf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void failf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("    FAIL: ");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    if (!cur_failed && cur_session) {
        static char dump[64 * 1024];
        scr_dump(cur_session, dump, sizeof dump);
        printf("    screen (%dx%d):\n%s", scr_cols(cur_session), scr_rows(cur_session), dump);
    }
    cur_failed = true;
}

#define CHECK(cond, ...) do { if (!(cond)) { failf(__VA_ARGS__); return; } } while (0)
#define WAIT(s, text) CHECK(scr_wait_text((s), (text), SCR_TIMEOUT_MS), "timed out waiting for \"%s\"", (text))
#define WAIT_GONE(s, text) CHECK(scr_wait_gone((s), (text), SCR_TIMEOUT_MS), "\"%s\" did not go away", (text))

/* ---- helpers ------------------------------------------------------------ */

static scr_session *start(int rows, int cols, const char *home)
{
    scr_session *s = scr_open(binary, NULL, rows, cols, NULL, home);
    cur_session = s;
    return s;
}

/* The results panel's number format (ui_results.c): 3 significant-ish
 * decimals by magnitude. */
static void result_text(char *b, size_t n, double v)
{
    double av = fabs(v);
    if (av != 0.0 && (av < 1e-3 || av >= 1e6)) { snprintf(b, n, "%.3e", v); return; }
    int dec = av >= 1000 ? 0 : av >= 100 ? 1 : av >= 10 ? 2 : 3;
    snprintf(b, n, "%.*f", dec, v);
}

/* The row labelled `label` (e.g. "M_T ") shows the outer and inner values (kN·m). */
static bool result_row_shows(scr_session *s, const char *label, double outer, double inner)
{
    char vo[32], vi[32], row[4096];
    result_text(vo, sizeof vo, outer);
    result_text(vi, sizeof vi, inner);
    for (int r = 0; r < scr_rows(s); r++) {
        scr_row(s, r, row, sizeof row);
        char *at = strstr(row, label);
        if (!at)
            continue;
        char *o = strstr(at, vo);
        if (o && strstr(o + strlen(vo), vi))
            return true;
    }
    return false;
}

static bool wait_result_row(scr_session *s, const char *label, double outer, double inner)
{
    double end = scr_now_ms() + SCR_TIMEOUT_MS;
    while (scr_now_ms() < end) {
        if (result_row_shows(s, label, outer, inner))
            return true;
        scr_pump(s, 30);
    }
    return result_row_shows(s, label, outer, inner);
}

/* The value the parameter panel shows for p in scenario sc ("4.14"). */
static void field_text(const tt_param *p, const tt_scenario *sc, char *buf, size_t len)
{
    tt_param_format_number(p, tt_param_get(sc, p), buf, len);
}

static bool file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* The rows from `from` to the status line (the row above the key bar)
 * as one text, as a question wrapped over them reads: trailing blanks
 * dropped, a row that fills the width run on into the next (a word cut
 * there), the others joined by one blank. */
static void rows_joined(scr_session *s, int from, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    bool run_on = true;
    for (int r = from < 0 ? 0 : from; r <= scr_rows(s) - 2; r++) {
        char row[4096];
        scr_row(s, r, row, sizeof row);
        size_t k = strlen(row);
        while (k > 0 && row[k - 1] == ' ') k--;
        row[k] = '\0';
        int cols = 0;
        for (size_t i = 0; i < k; i++) cols += ((unsigned char)row[i] & 0xC0) != 0x80;
        if (n > 0 && !run_on && n + 1 < len) buf[n++] = ' ';
        n += (size_t)snprintf(buf + n, n < len ? len - n : 0, "%s", row);
        if (n >= len) { buf[len - 1] = '\0'; return; }
        run_on = cols >= scr_cols(s);
    }
}

/* Wait until the question text shows whole, wrapped over the rows above
 * the key bar if need be (the last `rows` of them). */
static bool wait_question(scr_session *s, const char *text, int rows)
{
    static char joined[32 * 1024];
    double end = scr_now_ms() + SCR_TIMEOUT_MS;
    do {
        rows_joined(s, scr_rows(s) - 1 - rows, joined, sizeof joined);
        if (strstr(joined, text)) return true;
        scr_pump(s, 30);
    } while (scr_now_ms() < end);
    return false;
}
#define WAIT_QUESTION(s, text, rows) \
    CHECK(wait_question((s), (text), (rows)), "the question \"%s\" is not shown whole", (text))

static void quit_without_saving(scr_session *s)
{
    scr_send(s, "q");
    if (scr_wait_text(s, "(y/n/c)", 2000))
        scr_send(s, "n");
    scr_wait_exit(s, SCR_TIMEOUT_MS, NULL);
}

/* ---- the tests ---------------------------------------------------------- */

static void save_and_reload_in(const char *home);

static void test_startup(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start %s", binary);
    WAIT(s, "trackturn");
    WAIT(s, "preset: default");
    WAIT(s, "F1Help F2Save F3Load F4Plot F5Mode F10Quit");
    WAIT(s, "brake turn");
    tt_scenario sc;
    tt_scenario_default(&sc);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "default scenario does not evaluate");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), "M_T row does not show the core's values");
    CHECK(wait_result_row(s, "M_d ", r.outer.Md / 1e3, r.inner.Md / 1e3), "M_d row wrong");
    CHECK(wait_result_row(s, "M ", r.outer.M / 1e3, r.inner.M / 1e3), "M row wrong");
    CHECK(wait_result_row(s, "T ", r.outer.T / 1e3, r.inner.T / 1e3), "T row wrong");
    WAIT(s, "F_y");
    char rs[32], want[64];
    result_text(rs, sizeof rs, r.turning_radius);
    snprintf(want, sizeof want, "R_s %s m", rs);
    WAIT(s, want);
    CHECK(!scr_has_text(s, "[modified]"), "fresh start marked modified");
    quit_without_saving(s);
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 0, "q on an unmodified scenario: exit status %d", st);
    scr_close(s);
}

/* Enter on a field, replace the pre-filled value, see the results follow. */
static void test_edit_changes_results(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    CHECK(scr_goto_field(s, "vehicle.mass"), "cannot select vehicle.mass");
    scr_send(s, KEY_S_ENTER);
    WAIT(s, "3400");                        /* readline pre-filled with the value */
    scr_send(s, "\001\013");                /* C-a C-k: clear the line */
    scr_send(s, "4.2 t" KEY_S_ENTER);
    tt_scenario sc;
    tt_scenario_default(&sc);
    char err[256];
    CHECK(tt_param_assign(&sc, tt_param_find("vehicle.mass"), "4.2 t", err, sizeof err) == TT_OK, "%s", err);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "edited scenario does not evaluate");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3),
          "M_T does not show the core's values after mass = 4.2 t");
    CHECK(wait_result_row(s, "M ", r.outer.M / 1e3, r.inner.M / 1e3), "M row wrong after the edit");
    CHECK(wait_result_row(s, "T ", r.outer.T / 1e3, r.inner.T / 1e3), "T row wrong after the edit");
    WAIT(s, "4200");
    WAIT(s, "[modified]");
    /* Esc cancels an edit: the value stays */
    scr_send(s, KEY_S_ENTER);
    WAIT(s, "4200");
    scr_send(s, "\001\0139999");
    scr_send(s, KEY_S_ESC);
    scr_wait_quiet(s, 200, SCR_TIMEOUT_MS);
    CHECK(!scr_has_text(s, "9999"), "Esc did not cancel the edit");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), "results changed by a cancelled edit");
    quit_without_saving(s);
    scr_close(s);
}

static void test_invalid_value_refused(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    CHECK(scr_goto_field(s, "soil.cohesion"), "cannot select soil.cohesion");
    scr_send(s, KEY_S_ENTER);
    WAIT(s, "4.14");
    scr_send(s, "\001\013-5 kPa" KEY_S_ENTER);
    /* the message the key table gives for this value */
    tt_scenario sc;
    tt_scenario_default(&sc);
    char err[256];
    CHECK(tt_param_assign(&sc, tt_param_find("soil.cohesion"), "-5 kPa", err, sizeof err) != TT_OK,
          "core accepted a negative cohesion");
    char head[48];
    snprintf(head, sizeof head, "%.40s", err);   /* ASCII start: "soil.cohesion = -5 kPa: out of range" */
    WAIT(s, head);
    WAIT(s, "allowed");
    /* the old value stays and nothing is marked modified */
    CHECK(!scr_has_text(s, "[modified]"), "refused value marked the scenario modified");
    const tt_param *p = tt_param_find("soil.cohesion");
    char v[32];
    field_text(p, &sc, v, sizeof v);
    WAIT(s, v);
    /* a unit of the wrong kind is refused too */
    scr_send(s, KEY_S_ENTER);
    WAIT(s, "4.14");
    scr_send(s, "\001\0133 m" KEY_S_ENTER);
    WAIT(s, "unit");
    CHECK(!scr_has_text(s, "[modified]"), "wrong unit marked the scenario modified");
    quit_without_saving(s);
    scr_close(s);
}

static void test_step_keys(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    const tt_param *p = tt_param_find("turn.slip_outer");
    CHECK(p, "no turn.slip_outer");
    CHECK(scr_goto_field(s, p->key), "cannot select %s", p->key);
    tt_scenario sc;
    tt_scenario_default(&sc);
    char before[32], after[32], coarse[32];
    field_text(p, &sc, before, sizeof before);
    tt_scenario up = sc;
    tt_param_set(&up, p, tt_param_get(&sc, p) + p->step);
    field_text(p, &up, after, sizeof after);
    tt_scenario cu = sc;
    tt_param_set(&cu, p, tt_param_get(&sc, p) + p->coarse_step);
    field_text(p, &cu, coarse, sizeof coarse);
    CHECK(strcmp(before, after) != 0, "step too small to show (%s)", before);

    tt_result r;
    CHECK(tt_evaluate(&up, &r) == TT_OK, "stepped scenario invalid");
    scr_send(s, "+");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), "'+' did not give the core's M_T");
    WAIT(s, after);
    WAIT(s, "[modified]");
    scr_send(s, "-");
    tt_result r0;
    tt_evaluate(&sc, &r0);
    CHECK(wait_result_row(s, "M_T ", r0.outer.MT / 1e3, r0.inner.MT / 1e3), "'-' did not restore M_T");
    WAIT_GONE(s, "[modified]");
    scr_send(s, ">");
    WAIT(s, coarse);
    scr_send(s, "<");
    WAIT_GONE(s, "[modified]");
    quit_without_saving(s);
    scr_close(s);
}

static void test_plot_cycle(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    /* the six views in order (the two top views told apart by their
     * legends: shear stress, ground pressure); the first one is shown at
     * start-up */
    const char *titles[] = { "resistance M vs slip", "vs sinkage", "Sprocket torque", "|τ_x|", "p/p_max",
                             "Sensitivity of" };
    enum { NV = 6 };
    int first = -1;
    double end = scr_now_ms() + SCR_TIMEOUT_MS;
    while (first < 0 && scr_now_ms() < end) {
        for (int i = 0; i < NV; i++)
            if (scr_has_text(s, titles[i]))
                first = i;
        if (first < 0)
            scr_pump(s, 50);
    }
    CHECK(first >= 0, "no plot title on the start-up screen");
    for (int k = 1; k <= NV; k++) {
        scr_send(s, "p");
        WAIT(s, titles[(first + k) % NV]);
    }
    scr_send(s, "P");
    WAIT(s, titles[(first + NV - 1) % NV]);
    /* the top view: both patches shaded, the turning centre O marked
     * (the default's R_s = 0.81 m puts O inside the locked inner track) */
    for (int i = 0; i < NV && !scr_has_text(s, titles[3]); i++) {
        scr_send(s, "p");
        scr_wait_text(s, titles[3], 2000);
    }
    CHECK(scr_has_text(s, "Top view"), "no top view in the cycle");
    WAIT(s, "inner");
    WAIT(s, "outer");
    WAIT(s, "+O");
    WAIT(s, "████");                        /* the locked inner track: fully mobilised */
    WAIT(s, "τ_x");
    /* then the ground pressure: the paper's uniform W/(2 b L); then the
     * sensitivity view, then the slip plot with the operating point marked */
    scr_send(s, "p");
    WAIT(s, "p_max 24.7 kPa");
    scr_send(s, "p");
    WAIT(s, titles[5]);
    scr_send(s, "p");
    WAIT(s, titles[0]);
    CHECK(scr_wait_text(s, "╋", SCR_TIMEOUT_MS), "no operating-point marker");
    WAIT(s, "M_o");                         /* the legend; the redraw may still be arriving */
    quit_without_saving(s);
    scr_close(s);
}

/* :saveas a name, change a value, :load the name: the saved value is back;
 * a new run started with the name opens it too. */
static void test_save_and_reload(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    save_and_reload_in(home);
    scr_home_remove(home);
}

static void save_and_reload_in(const char *home)
{
    scr_session *s = start(24, 80, home);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":set soil.cohesion=12kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    scr_send(s, ":saveas screentest" KEY_S_ENTER);
    WAIT(s, "preset: screentest");
    WAIT_GONE(s, "[modified]");
    char path[512];
    snprintf(path, sizeof path, "%s/.local/share/trackturn/presets/screentest.ini", home);
    CHECK(file_exists(path), "%s was not written", path);
    scr_send(s, ":set soil.cohesion=20kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    scr_send(s, ":load screentest" KEY_S_ENTER);
    /* loading over unsaved changes asks first; 'y' loads */
    WAIT(s, "and lose your unsaved changes? (y/n)");
    scr_send(s, "y");
    WAIT_GONE(s, "[modified]");
    WAIT(s, "preset: screentest");
    /* the results are those of c = 12 kPa */
    tt_scenario sc;
    tt_scenario_default(&sc);
    char err[256];
    tt_param_assign(&sc, tt_param_find("soil.cohesion"), "12kPa", err, sizeof err);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "c = 12 kPa does not evaluate");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), "reloaded preset gives other results");
    quit_without_saving(s);
    scr_close(s);

    /* a new run opens the saved preset by name */
    const char *args[] = { "screentest", NULL };
    s = scr_open(binary, args, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start with a preset name");
    WAIT(s, "preset: screentest");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), "preset opened by name gives other results");
    quit_without_saving(s);
    scr_close(s);
}

static void test_resize_too_small(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_resize(s, 20, 60);
    WAIT(s, "Terminal too small");
    WAIT(s, "80x24");
    CHECK(!scr_has_text(s, "F1Help"), "panels drawn on a too-small terminal");
    scr_resize(s, 24, 80);
    WAIT_GONE(s, "Terminal too small");
    WAIT(s, "F1Help F2Save F3Load F4Plot F5Mode F10Quit");
    WAIT(s, "M_T");
    /* and larger: still complete */
    scr_resize(s, 40, 120);
    WAIT(s, "F1Help");
    WAIT(s, "M_T");
    quit_without_saving(s);
    scr_close(s);
}

static void test_quit_question(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    CHECK(scr_goto_field(s, "turn.slip_outer"), "cannot select turn.slip_outer");
    scr_send(s, "+");
    WAIT(s, "[modified]");
    scr_send(s, "q");
    WAIT(s, "Save your changes before quitting? (y/n/c) — the scenario has unsaved changes");
    scr_send(s, "c");                       /* cancel: back to work */
    WAIT_GONE(s, "Save your changes before quitting?");
    WAIT(s, "[modified]");                  /* cancel keeps the change */
    scr_send(s, KEY_S_F10);
    WAIT(s, "Save your changes before quitting?");
    scr_send(s, "n");
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st), "did not exit after 'n'");
    CHECK(st == 0, "exit status %d after 'n'", st);
    scr_close(s);
}

static void test_command_completion(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    /* ":se" is set or sensitivity: one more letter decides */
    scr_send(s, ":sen");
    WAIT(s, ":sen");
    scr_send(s, KEY_S_TAB);
    WAIT(s, ":sensitivity ");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, ":sensitivity ");
    scr_send(s, ":set");
    WAIT(s, ":set");
    scr_send(s, KEY_S_TAB);
    WAIT(s, ":set ");
    scr_send(s, "soil.coh");
    WAIT(s, ":set soil.coh");
    scr_send(s, KEY_S_TAB);
    WAIT(s, ":set soil.cohesion");
    scr_send(s, "=6.5kPa" KEY_S_ENTER);
    tt_scenario sc;
    tt_scenario_default(&sc);
    char err[256];
    tt_param_assign(&sc, tt_param_find("soil.cohesion"), "6.5kPa", err, sizeof err);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "c = 6.5 kPa does not evaluate");
    CHECK(wait_result_row(s, "M_T ", r.outer.MT / 1e3, r.inner.MT / 1e3), ":set did not give the core's M_T");
    WAIT(s, "6.5");
    /* :mode and :plot */
    scr_send(s, ":mode pivot" KEY_S_ENTER);
    WAIT(s, "pivot turn");
    scr_send(s, ":plot top" KEY_S_ENTER);
    WAIT(s, "Top view");
    /* an unknown command is refused with a message */
    scr_send(s, ":frobnicate" KEY_S_ENTER);
    WAIT(s, "frobnicate");
    quit_without_saving(s);
    scr_close(s);
}

/* Predicted kinematics (E4) from the command line: the results panel shows
 * the predicted slip from the core's equilibrium and says it is E4, and
 * the plot says its curves are the paper's model through that point. */
static void test_predicted_mode(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":set model.kinematics=predicted" KEY_S_ENTER);
    tt_scenario sc;
    tt_scenario_default(&sc);
    sc.model.kinematics = TT_KIN_PREDICTED;
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK && r.predicted, "the default scenario has no predicted turn");
    WAIT(s, "E4");
    char slip[32];
    result_text(slip, sizeof slip, r.outer.slip);
    CHECK(scr_wait_text(s, slip, SCR_TIMEOUT_MS), "predicted slip %s (core) not shown", slip);
    CHECK(wait_result_row(s, "M ", r.outer.M / 1e3, r.inner.M / 1e3), "M row is not the predicted result");
    WAIT(s, "predicted");
    /* back to the paper's kinematics: the input slip again */
    scr_send(s, ":set model.kinematics=imposed" KEY_S_ENTER);
    tt_scenario_default(&sc);
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "default does not evaluate");
    CHECK(wait_result_row(s, "M ", r.outer.M / 1e3, r.inner.M / 1e3), "imposed M row not back");
    quit_without_saving(s);
    scr_close(s);
}

/* :fieldcheck FILE (E6): the report overlay with the MAPE per track. */
static void test_fieldcheck_overlay(void)
{
    char path[4096];
    if (!realpath("tests/data/field-example.csv", path)) {
        failf("tests/data/field-example.csv not found (run from the repository root)");
        return;
    }
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    char cmd[4200];
    snprintf(cmd, sizeof cmd, ":fieldcheck %s" KEY_S_ENTER, path);
    scr_send(s, cmd);
    WAIT(s, "MAPE");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "MAPE");
    quit_without_saving(s);
    scr_close(s);
}

/* A long :fieldcheck FILE shows on the status line what runs and for how
 * long; a key stops it, and the hint repeats the command with its file (a
 * bare :fieldcheck checks the runs entered with :measure instead). */
static void test_fieldcheck_interrupted(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    char path[600];
    snprintf(path, sizeof path, "%s/many-runs.csv", scr_home(s));
    FILE *f = fopen(path, "w");
    CHECK(f, "cannot write %s", path);
    fprintf(f, "run,mode,slip_outer,inner_ground_speed,sinkage,T_outer,T_inner\n");
    for (int k = 0; k < 2000; k++)   /* ~10 s of field check and calibrations */
        fprintf(f, "R%d,brake,%.3f,0.05,8 cm,%d,%d\n", k, 0.2 + 0.5 * (k % 97) / 97.0, 500 + k % 83, 520 + k % 71);
    fclose(f);
    scr_send(s, ":fieldcheck ~/many-runs.csv" KEY_S_ENTER);   /* the file as typed, ~ and all */
    WAIT(s, ":fieldcheck ~/many-runs.csv: 2000 runs — ");
    WAIT(s, " s; any key stops it");
    scr_send(s, KEY_S_ESC);
    WAIT(s, ":fieldcheck interrupted by a key; :fieldcheck ~/many-runs.csv runs it again");
    CHECK(!scr_has_text(s, "MAPE"), "the report was shown after all");
    quit_without_saving(s);
    scr_close(s);
}

static bool screen_has_braille(scr_session *s)
{
    char row[4096];
    for (int r = 0; r < scr_rows(s); r++) {
        scr_row(s, r, row, sizeof row);
        /* U+2800..U+28FF is E2 A0..A3 xx in UTF-8 */
        for (const unsigned char *p = (const unsigned char *)row; p[0] && p[1]; p++)
            if (p[0] == 0xE2 && p[1] >= 0xA0 && p[1] <= 0xA3)
                return true;
    }
    return false;
}

/* Plots in braille on UTF-8; in the C locale ASCII stand-ins. */
static void test_ascii_fallback(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    WAIT(s, "slip ratio σ_o");
    CHECK(screen_has_braille(s), "no braille plot on a UTF-8 terminal");
    quit_without_saving(s);
    scr_close(s);

    const char *env[] = { "LC_ALL=C", "LANG=C", NULL };
    s = scr_open(binary, NULL, 24, 80, env, NULL);
    cur_session = s;
    CHECK(s, "cannot start in the C locale");
    WAIT(s, "F1Help");
    WAIT(s, "slip ratio sigma_o");
    CHECK(!screen_has_braille(s), "braille on an ASCII terminal");
    /* where M_o (#) and M_i (o) run through the same cells, left of the
     * operating point (@), both show */
    WAIT(s, "#M_o  oM_i");
    scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
    int legend = scr_find_row(s, "#M_o  oM_i");
    bool both = false;
    for (int r = scr_find_row(s, "Turning resistance"); r > 0 && r < legend && !both; r++) {
        char row[4096];
        scr_row(s, r, row, sizeof row);
        char *at = strchr(row + 42, '@');
        if (!at) continue;
        *at = '\0';
        both = strstr(row + 42, "#o#o") != NULL;
    }
    CHECK(both, "M_o (#) hidden under M_i (o) left of the operating point in ASCII");
    quit_without_saving(s);
    scr_close(s);
}

static void test_help(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, KEY_S_F1);
    WAIT(s, "previous field");              /* from the key table */
    scr_send(s, "q");
    WAIT(s, "F1Help");
    CHECK(!scr_has_text(s, "previous field"), "help did not close");
    quit_without_saving(s);
    scr_close(s);
}


/* At 80 columns the help wraps its long lines under their description,
 * nothing cut with "…": the unit rules of :set and :measure read whole. */
static void test_help_wrapped_at_80(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, KEY_S_F1);
    WAIT(s, "previous field");
    enum { MAXL = 400 };
    static char lines[MAXL][256];
    int top = 0, last = -1, n = 0;
    for (int page = 0; page < 40; page++) {
        scr_wait_quiet(s, 60, SCR_TIMEOUT_MS);
        char bar[4096];
        scr_row(s, scr_rows(s) - 1, bar, sizeof bar);
        CHECK(sscanf(bar, " Help %d/%d", &top, &last) == 2, "no help bar: '%s'", bar);
        for (int r = 0; r < scr_rows(s) - 1 && top - 1 + r < MAXL; r++) {
            scr_row(s, r, lines[top - 1 + r], sizeof lines[0]);
            char *l = lines[top - 1 + r];
            size_t k = strlen(l);
            while (k > 0 && l[k - 1] == ' ') k--;
            CHECK(k < strlen("…") || strncmp(l + k - strlen("…"), "…", strlen("…")) != 0, "help row cut: '%s'", l);
            if (top - 1 + r + 1 > n) n = top - 1 + r + 1;
        }
        if (top == last) break;
        scr_send(s, " ");
        char want[64];
        snprintf(want, sizeof want, " Help %d/", top + scr_rows(s) - 2 > last ? last : top + scr_rows(s) - 2);
        WAIT(s, want);
    }
    CHECK(top == last && n > 100, "did not page to the end (%d of %d, %d rows)", top, last, n);
    /* a row goes on under its description: join the rows that do */
    static const char *const whole[] = {
        "   :set KEY=VALUE     e.g. :set soil.cohesion=12kPa (no unit: SI, not the shown unit)",
        "   :measure T_o=T T_i=T [E6] add a measured run at the current point (no unit: N·m)",
        "   :fieldcheck [FILE] [E6] predicted vs measured, MAPE, calibration (no FILE: entered runs)",
        "   z                  plot in the whole window and back (projector view; other keys still work)",
    };
    for (size_t w = 0; w < sizeof whole / sizeof whole[0]; w++) {
        char head[32];
        snprintf(head, sizeof head, "%.22s", whole[w]);
        bool found = false;
        for (int i = 0; i < n && !found; i++) {
            if (strncmp(lines[i], head, strlen(head)) != 0) continue;
            char joined[1024];
            size_t k = strlen(lines[i]);
            while (k > 0 && lines[i][k - 1] == ' ') k--;
            snprintf(joined, sizeof joined, "%.*s", (int)k, lines[i]);
            for (int j = i + 1; j < n && strncmp(lines[j], "                      ", 22) == 0 && lines[j][22] != ' '; j++) {
                k = strlen(lines[j]);
                while (k > 0 && lines[j][k - 1] == ' ') k--;
                snprintf(joined + strlen(joined), sizeof joined - strlen(joined), " %.*s", (int)(k - 22), lines[j] + 22);
            }
            CHECK(strcmp(joined, whole[w]) == 0, "help row reads '%s', not '%s'", joined, whole[w]);
            found = true;
        }
        CHECK(found, "no help row '%s'", head);
    }
    scr_send(s, "q");
    WAIT(s, "F1Help");
    quit_without_saving(s);
    scr_close(s);
}

/* ---- figures at every size: 'z', marks, ticks, the wide layout ----------- */

static bool blank_cell(scr_session *s, int row, int col)
{
    char c[16];
    scr_cell(s, row, col, c);
    return strcmp(c, " ") == 0;
}

/* The row of the plot's x axis (└ then ─ or ┬), -1 if none. */
static int axis_row(scr_session *s, int *col)
{
    for (int r = 0; r < scr_rows(s); r++)
        for (int c = 0; c + 1 < scr_cols(s); c++) {
            char a[16], b[16];
            scr_cell(s, r, c, a);
            if (strcmp(a, "└") != 0)
                continue;
            scr_cell(s, r, c + 1, b);
            if (strcmp(b, "─") == 0 || strcmp(b, "┬") == 0) {
                *col = c;
                return r;
            }
        }
    return -1;
}

/* The y ticks of the plot whose axis is at column ac: rows and values;
 * false when a tick has no number before it. */
static bool y_ticks(scr_session *s, int ay, int ac, int *rows, double *vals, int *n)
{
    *n = 0;
    for (int r = ay - 1; r >= 0; r--) {
        char c[16];
        scr_cell(s, r, ac, c);
        if (strcmp(c, "│") != 0 && strcmp(c, "┤") != 0)
            break;
        if (strcmp(c, "┤") != 0)
            continue;
        char num[32];
        int k = 0;
        for (int col = 0; col < ac && k < 31; col++) {
            char d[16];
            scr_cell(s, r, col, d);
            if (strchr("0123456789.-", d[0]) && d[1] == '\0')
                num[k++] = d[0];
        }
        num[k] = '\0';
        if (k == 0)
            return false;
        rows[*n] = r;
        vals[(*n)++] = strtod(num, NULL);
    }
    return true;
}

/* 'z' at 80x24: the plot fills every row but the status line, with at
 * least 15 plot rows, every y tick labelled and evenly spaced, readable
 * x ticks and label; z again brings the panels back. */
static void test_full_window_plot(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, "z");
    WAIT_GONE(s, "F1Help");
    WAIT(s, "operating point");
    scr_wait_quiet(s, 300, SCR_TIMEOUT_MS);
    CHECK(!scr_has_text(s, "Vehicle") && !scr_has_text(s, "Results"), "panels left beside the full plot");
    CHECK(scr_find_row(s, "Turning resistance M vs slip") == 0, "the plot does not start at the top row");
    CHECK(scr_find_row(s, "z returns, every key works") == 23, "the status line is not the last row");
    int ac = -1, ay = axis_row(s, &ac);
    CHECK(ay > 0, "no x axis");
    int rows[64], n = 0;
    double vals[64];
    CHECK(y_ticks(s, ay, ac, rows, vals, &n), "a y tick without its number");
    int plot_rows = 0;
    for (int r = ay - 1; r >= 0; r--) {
        char c[16];
        scr_cell(s, r, ac, c);
        if (strcmp(c, "│") != 0 && strcmp(c, "┤") != 0)
            break;
        plot_rows++;
    }
    CHECK(plot_rows >= 15, "%d plot rows at 80x24, want at least 15", plot_rows);
    CHECK(n >= 5, "%d y tick labels", n);
    for (int i = 2; i < n; i++) {
        CHECK(rows[i - 1] - rows[i] == rows[0] - rows[1], "y ticks not evenly spaced in rows");
        CHECK(fabs((vals[i] - vals[i - 1]) - (vals[1] - vals[0])) < 1e-9, "y tick values not evenly spaced");
    }
    char row[4096];
    scr_row(s, ay + 1, row, sizeof row);
    CHECK(strstr(row, "0.0") && strstr(row, "0.5") && strstr(row, "1.0"), "x tick labels: %s", row);
    scr_row(s, ay + 2, row, sizeof row);
    CHECK(strstr(row, "slip ratio σ_o"), "x axis label: %s", row);
    /* every plot in the full window */
    scr_send(s, "p");
    WAIT(s, "vs sinkage");
    WAIT(s, "sinkage Z0 (cm)");
    scr_send(s, "p");
    WAIT(s, "Sprocket torque");
    WAIT(s, "T_o outer = T_i inner (coincide)");   /* the curves coincide: said, not hidden */
    scr_send(s, "p");
    WAIT(s, "Top view");
    WAIT(s, "C vehicle centre");
    WAIT(s, "O turning centre");
    WAIT(s, "heading");
    WAIT(s, "kPa");
    scr_send(s, "z");
    WAIT(s, "F1Help");
    WAIT(s, "Vehicle");
    quit_without_saving(s);
    scr_close(s);
}

/* The label of a tornado row (tornado.c): "symbol value-as-shown". */
static void tornado_label(const tt_sensitivity_row *r, const tt_scenario *s, char *buf, size_t len)
{
    char shown[32];
    tt_param_format(r->param, s, shown, sizeof shown);
    snprintf(buf, len, "%s %s", r->param->symbol, shown);
}

/* The rows of `sens` ranked by |elasticity| of result k, as tornado.c ranks them. */
static size_t ranked_rows(const tt_sensitivity *sens, tt_output k, const tt_sensitivity_row **out)
{
    size_t n = 0;
    for (size_t i = 0; i < sens->count; i++)
        if (sens->row[i].state == TT_SENSITIVITY_OK)
            out[n++] = &sens->row[i];
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && fabs(out[j]->out[k].elasticity) > fabs(out[j - 1]->out[k].elasticity); j--) {
            const tt_sensitivity_row *t = out[j];
            out[j] = out[j - 1];
            out[j - 1] = t;
        }
    return n;
}

/* :sensitivity shows the tornado of T_o with the inputs in the order of
 * the core's elasticities, follows a change of the scenario, and takes
 * another result; at 200x60 and at 80x24. */
static void sensitivity_at(int rows, int cols)
{
    scr_session *s = start(rows, cols, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":sensitivity" KEY_S_ENTER);
    WAIT(s, "Sensitivity of T_o");
    static tt_sensitivity sens;
    tt_scenario sc;
    tt_scenario_default(&sc);
    CHECK(tt_sensitivity_compute(&sc, NULL, &sens) == TT_OK, "the default has no sensitivities");
    const tt_sensitivity_row *rk[TT_SENSITIVITY_MAX_INPUTS];
    size_t n = ranked_rows(&sens, TT_OUT_T_OUTER, rk);
    CHECK(n >= 10, "too few inputs act");
    char a[64], b[64], c[64];
    tornado_label(rk[0], &sc, a, sizeof a);
    tornado_label(rk[1], &sc, b, sizeof b);
    tornado_label(rk[2], &sc, c, sizeof c);
    WAIT(s, a);
    WAIT(s, c);
    scr_wait_quiet(s, 300, SCR_TIMEOUT_MS);   /* every row computed */
    const int ra = scr_find_row(s, a), rb = scr_find_row(s, b), rc = scr_find_row(s, c);
    CHECK(ra >= 0 && rb > ra && rc > rb, "rows not ranked by |elasticity| (%s %d, %s %d, %s %d)", a, ra, b, rb, c, rc);
    /* beside the bar its -/+ 10 % changes (kN·m); on a wide plot its elasticity too, as the core gives them */
    static double lo[TT_OUT_COUNT], hi[TT_OUT_COUNT];
    tt_sensitivity_effects(&sens, (size_t)(rk[0] - sens.row), 0.1, lo, hi);
    char e[64];
    snprintf(e, sizeof e, "%+#.3g %+#.3g", lo[TT_OUT_T_OUTER] / 1e3, hi[TT_OUT_T_OUTER] / 1e3);
    WAIT(s, e);
    if (cols >= 120) {
        snprintf(e, sizeof e, "e %+.3f", rk[0]->out[TT_OUT_T_OUTER].elasticity);
        WAIT(s, e);
    }
    /* live: a longer track moves the torque; the title follows */
    scr_send(s, ":set vehicle.track_length=1.8m" KEY_S_ENTER);
    tt_param_assign(&sc, tt_param_find("vehicle.track_length"), "1.8m", NULL, 0);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "L = 1.8 m does not evaluate");
    char title[64];
    snprintf(title, sizeof title, "T_o = %.4g kN", r.outer.T / 1e3);
    /* the tornado is at tolerance 1e-7, the title 4 digits: the same text */
    WAIT(s, title);
    scr_send(s, ":sensitivity M_inner" KEY_S_ENTER);
    WAIT(s, "Sensitivity of M_i");
    scr_send(s, ":sensitivity slip_outer" KEY_S_ENTER);
    WAIT(s, "only with predicted kinematics");
    quit_without_saving(s);
    scr_close(s);
}

/* The glyph in front of every legend entry is drawn in the plot area. */
static void check_legend_marks(scr_session *s, int top, int ay, int left, int right)
{
    int found = 0;
    for (int r = ay + 3; r < scr_rows(s); r++) {
        for (int c = left; c + 2 < right; c++) {
            char g[16], next[16], a[16], b[16];
            scr_cell(s, r, c, g);
            if (!(g[0] & 0x80) || strcmp(g, "╋") == 0 || strcmp(g, "…") == 0)
                continue;
            if (c > left && !blank_cell(s, r, c - 1))
                continue;
            scr_cell(s, r, c + 1, next);
            int k = c + 1 + (strcmp(next, " ") == 0);
            scr_cell(s, r, k, a);
            scr_cell(s, r, k + 1, b);
            if (!((a[0] == 'M' || a[0] == 'T') && strcmp(b, "_") == 0))
                continue;
            int seen = 0;
            for (int pr = top; pr < ay; pr++)
                for (int pc = left; pc < right; pc++) {
                    char x[16];
                    scr_cell(s, pr, pc, x);
                    seen += strcmp(x, g) == 0;
                }
            CHECK(seen >= 2, "legend mark %s (row %d) is drawn %d times in the plot", g, r, seen);
            found++;
        }
    }
    CHECK(found >= 2, "%d legend marks found", found);
}

static void test_legend_marks_are_curve_marks(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, "z");
    WAIT(s, "operating point");
    scr_wait_quiet(s, 300, SCR_TIMEOUT_MS);
    int ac = -1, ay = axis_row(s, &ac);
    CHECK(ay > 0, "no x axis");
    check_legend_marks(s, 2, ay, 0, 80);
    if (cur_failed) return;
    /* the user's five sinkages: ten curves, ten marks */
    scr_send(s, ":plot slip Z0=4cm,6cm,8cm,10cm,12cm" KEY_S_ENTER);
    WAIT(s, "plot: slip (Z0 = 4, 6, 8, 10, 12 cm)");
    scr_resize(s, 40, 120);
    WAIT(s, "M_i 12 cm");
    scr_wait_quiet(s, 300, SCR_TIMEOUT_MS);
    ay = axis_row(s, &ac);
    CHECK(ay > 0, "no x axis at 120x40");
    check_legend_marks(s, 2, ay, 0, 120);
    quit_without_saving(s);
    scr_close(s);
}

/* No text of one panel touches the text of the panel beside it: on every
 * row, the cells on both sides of the boundary are never both drawn. */
static void check_no_touching(scr_session *s, const char *what)
{
    int rr = scr_find_row(s, "Results —");
    CHECK(rr >= 0, "%s: no results panel", what);
    char row[4096];
    scr_row(s, rr, row, sizeof row);
    int col = -1;
    for (int c = 0; c < scr_cols(s) && col < 0; c++) {
        char x[16];
        scr_cell(s, rr, c, x);
        if (strcmp(x, "R") == 0 && c + 1 < scr_cols(s)) {
            char y[16];
            scr_cell(s, rr, c + 1, y);
            if (strcmp(y, "e") == 0)
                col = c;
        }
    }
    int x = col - 1;            /* the results and plot panels start here (their column 0) */
    CHECK(x > 20, "%s: results panel at column %d", what, x);
    for (int r = 1; r < scr_rows(s) - 4; r++) {
        bool left = !blank_cell(s, r, x - 1), right = !blank_cell(s, r, x);
        if (left && right) {
            scr_row(s, r, row, sizeof row);
            CHECK(false, "%s: row %d touches across the panels at column %d: %s", what, r, x, row);
        }
        /* from 170 columns: a gutter of two blanks (the scroll marker column aside) */
        if (scr_cols(s) >= 170 && !blank_cell(s, r, x - 1))
            CHECK(false, "%s: row %d: no blank before the next panel", what, r);
    }
}

static void test_wide_layout_no_touching(void)
{
    static const int sizes[][2] = { { 60, 200 }, { 50, 170 }, { 40, 120 }, { 24, 80 } };
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        scr_session *s = start(sizes[k][0], sizes[k][1], NULL);
        CHECK(s, "cannot start");
        WAIT(s, "F1Help");
        WAIT(s, "╋");                       /* the plot's legend is drawn */
        scr_wait_quiet(s, 300, SCR_TIMEOUT_MS);
        char what[64];
        snprintf(what, sizeof what, "%dx%d", sizes[k][1], sizes[k][0]);
        check_no_touching(s, what);
        if (cur_failed) return;
        if (sizes[k][1] >= 170) {
            /* the hints are cut with an ellipsis, not silently */
            CHECK(scr_has_text(s, "…"), "%s: no cut hint ends with …", what);
        }
        /* scrolled to the end: both scroll markers, still nothing touching */
        for (int i = 0; i < 40; i++)
            scr_cursor(s, SCR_KEY_UP);
        scr_wait_quiet(s, 200, SCR_TIMEOUT_MS);
        check_no_touching(s, what);
        if (cur_failed) return;
        /* the top view, and a message on the status line */
        scr_send(s, ":plot top" KEY_S_ENTER);
        WAIT(s, "O turning centre");
        scr_wait_quiet(s, 200, SCR_TIMEOUT_MS);
        check_no_touching(s, what);
        if (cur_failed) return;
        quit_without_saving(s);
        scr_close(s);
        cur_session = NULL;
    }
}

/* :plot with the user's sinkages and slip range, and its refusals. */
static void test_plot_options(void)
{
    scr_session *s = start(30, 160, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":plot slip Z0=5cm,10cm,15cm sigma=0.1:0.8" KEY_S_ENTER);
    WAIT(s, "plot: slip (Z0 = 5, 10, 15 cm; σ_o 0.1 to 0.8)");
    WAIT(s, "M_o 15 cm");
    scr_send(s, ":plot slip Z0=" KEY_S_ENTER);
    WAIT(s, ":plot Z0=: an empty sinkage in the list; e.g. Z0=5cm,10cm,15cm");
    scr_send(s, ":plot sigma=0.9:0.2" KEY_S_ENTER);
    WAIT(s, ":plot sigma=0.9:0.2: the range must run upwards (FROM below TO), e.g. sigma=0.1:0.8");
    scr_send(s, ":plot sigma=0.1:1.2" KEY_S_ENTER);
    WAIT(s, ":plot sigma=0.1:1.2: '1.2' is 1.2, outside the allowed 0 ≤ σ_o < 1");
    scr_send(s, ":plot Z0=1cm,2cm,3cm,4cm,5cm,6cm,7cm" KEY_S_ENTER);
    WAIT(s, "7 sinkages given; the slip plot draws at most 5");
    WAIT(s, "M_o 15 cm");                      /* a refusal keeps what was drawn */
    scr_send(s, ":plot sinkage Z0=2cm:30cm" KEY_S_ENTER);
    WAIT(s, "plot: sinkage (Z0 2 to 30 cm)");
    WAIT(s, "30");
    scr_send(s, ":plot slip Z0=default sigma=default" KEY_S_ENTER);
    WAIT(s, "plot: slip (defaults)");
    WAIT(s, "M_o 12 cm");
    quit_without_saving(s);
    scr_close(s);
}

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* :export chooses the format by the name's extension; ~ is the home
 * folder; anything else is refused naming the accepted extensions. */
static void test_export_by_extension(void)
{
    scr_session *s = start(30, 200, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    const char *home = scr_home(s);
    char path[4200], want[4400];
    scr_send(s, ":export ~/res.csv" KEY_S_ENTER);
    snprintf(want, sizeof want, "exported the slip plot to %s/res.csv (CSV: the results, then the curves)", home);
    WAIT(s, want);
    snprintf(path, sizeof path, "%s/res.csv", home);
    const char *text = read_file(path);
    CHECK(text && strncmp(text, "turning_radius,yaw_rate,", 24) == 0, "res.csv does not start with the results");
    CHECK(strstr(text, "\n\nseries,point,slip ratio σ_o,moment (kN·m)\n"), "res.csv has no curves");
    scr_send(s, ":export ~/res.json" KEY_S_ENTER);
    WAIT(s, "res.json (JSON: the results and the curves)");
    snprintf(path, sizeof path, "%s/res.json", home);
    text = read_file(path);
    CHECK(text && strncmp(text, "{\"results\": {", 13) == 0, "res.json is not the results and the plot");
    scr_send(s, ":export ~/fig.svg" KEY_S_ENTER);
    WAIT(s, "fig.svg (SVG)");
    snprintf(path, sizeof path, "%s/fig.svg", home);
    text = read_file(path);
    CHECK(text && strncmp(text, "<?xml", 5) == 0 && strstr(text, "</svg>"), "fig.svg is not an SVG");
    /* refusals, word for word, and nothing written */
    scr_send(s, ":export ~/res.pdf" KEY_S_ENTER);
    snprintf(want, sizeof want, ":export '%s/res.pdf': .pdf is not a format trackturn writes; name the file "
             ".svg, .png (drawn by gnuplot), .csv or .json", home);
    WAIT(s, want);
    snprintf(path, sizeof path, "%s/res.pdf", home);
    CHECK(!file_exists(path), "res.pdf was written");
    scr_send(s, ":export ~/fig" KEY_S_ENTER);
    snprintf(want, sizeof want, ":export '%s/fig': no extension to choose the format by; name the file .svg, "
             ".png (drawn by gnuplot), .csv or .json", home);
    WAIT(s, want);
    scr_send(s, ":export ~nosuchuser-tt/x.svg" KEY_S_ENTER);
    WAIT(s, ":export '~nosuchuser-tt/x.svg': there is no user 'nosuchuser-tt' to expand ~nosuchuser-tt to");
    snprintf(path, sizeof path, "%s/adir.svg", home);
    CHECK(mkdir(path, 0755) == 0, "cannot make %s", path);
    scr_send(s, ":export ~/adir.svg" KEY_S_ENTER);
    WAIT(s, ":export ~/adir.svg: cannot write");
    /* the top view exports too */
    scr_send(s, ":plot top" KEY_S_ENTER);
    WAIT(s, "Top view");
    scr_send(s, ":export ~/top.svg" KEY_S_ENTER);
    WAIT(s, "exported the top view to");
    snprintf(path, sizeof path, "%s/top.svg", home);
    text = read_file(path);
    CHECK(text && strstr(text, "C (vehicle centre)") && strstr(text, "class=\"colour-scale\""), "top.svg");
    quit_without_saving(s);
    scr_close(s);
}

static void test_sensitivity_view(void)
{
    sensitivity_at(24, 80);
    if (!cur_failed)
        sensitivity_at(60, 200);
}

/* The results panel line of a spread result, as ui_results.c writes it. */
static void spread_text(char *buf, size_t len, const char *sym, const tt_uncertainty_stat *st)
{
    char m[32], sd[32], lo[32], hi[32];
    result_text(m, sizeof m, st->mean / 1e3);
    result_text(sd, sizeof sd, st->sd / 1e3);
    result_text(lo, sizeof lo, st->q05 / 1e3);
    result_text(hi, sizeof hi, st->q95 / 1e3);
    snprintf(buf, len, "%s %s ± %s kN·m (90 %%: %s–%s)", sym, m, sd, lo, hi);
}

/* :uncertain gives the results panel "T mean ± sd kN·m (90 %: q05–q95)"
 * from 1000 samples with seed 1 — the core's numbers to the digit — and
 * the slip plot its 90 % band; :band off and :uncertain off take them away. */
static void test_uncertainty_panel(void)
{
    scr_session *s = start(40, 120, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":uncertain soil.cohesion=0.8kPa" KEY_S_ENTER);
    WAIT(s, "spreads: soil.cohesion ± 0.8 kPa");
    tt_scenario sc;
    tt_scenario_default(&sc);
    tt_spread_set sp;
    tt_spread_clear(&sp);
    tt_spread_assign(&sp, tt_param_find("soil.cohesion"), "0.8kPa", NULL, 0);
    static tt_uncertainty_run run;
    static tt_uncertainty_summary sum;
    CHECK(tt_uncertainty_begin(&run, &sc, &sp, TT_UNCERTAINTY_DEFAULT_SAMPLES, TT_UNCERTAINTY_DEFAULT_SEED, NULL, 0) ==
              TT_OK, "no Monte Carlo at the default");
    tt_uncertainty_finish(&run);
    tt_uncertainty_summarise(&run, NULL, &sum);
    tt_uncertainty_end(&run);
    char want[160];
    spread_text(want, sizeof want, "T", &sum.stat[TT_OUT_T_OUTER]);
    WAIT(s, want);
    WAIT(s, "[modified]");                  /* a spread is an unsaved change too */
    /* the slip plot (the first view) draws the band */
    WAIT(s, "M_o 90 % band");
    scr_send(s, ":band off" KEY_S_ENTER);
    WAIT_GONE(s, "M_o 90 % band");
    scr_send(s, ":band on" KEY_S_ENTER);
    WAIT(s, "M_o 90 % band");
    /* an input that does not act keeps its spread, unsampled */
    scr_send(s, ":uncertain turn.skid_inner=0.05" KEY_S_ENTER);
    WAIT(s, "does not act in this scenario");
    scr_send(s, ":uncertain off" KEY_S_ENTER);
    WAIT_GONE(s, want);
    WAIT_GONE(s, "M_o 90 % band");
    scr_send(s, ":uncertain soil.cohesion=-1kPa" KEY_S_ENTER);
    WAIT(s, "out of range; allowed 0");
    quit_without_saving(s);
    scr_close(s);
}

/* :fieldcheck with a spread: each run inside or outside its predicted
 * 90 % band, and the fraction inside beside the MAPE. */
static void test_fieldcheck_band(void)
{
    char path[4096];
    if (!realpath("tests/data/field-example.csv", path)) {
        failf("tests/data/field-example.csv not found (run from the repository root)");
        return;
    }
    scr_session *s = start(60, 200, NULL);   /* tall: the band's table on the first page */
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":uncertain soil.cohesion=0.3kPa" KEY_S_ENTER);
    WAIT(s, "spreads:");
    char cmd[4200];
    snprintf(cmd, sizeof cmd, ":fieldcheck %s" KEY_S_ENTER, path);
    scr_send(s, cmd);
    WAIT(s, "MAPE");
    WAIT(s, "Runs inside the predicted 90 % band");
    WAIT(s, "beside MAPE");
    quit_without_saving(s);
    scr_close(s);
}

/* ---- what-if and teaching: baseline, explain, undo, messages, field check ---- */

/* The results panel's change in % (ui_results.c pct) against a baseline. */
static void pct_text(char *b, size_t n, double now, double base)
{
    if (base == 0.0) { snprintf(b, n, now == 0.0 ? "0.0%%" : "n/a"); return; }
    double p = 100.0 * (now - base) / fabs(base);
    if (fabs(p) < 0.05) snprintf(b, n, "0.0%%");          /* no sign on nothing */
    else if (fabs(p) < 99.95) snprintf(b, n, "%+.1f%%", p);
    else if (fabs(p) < 9999.5) snprintf(b, n, "%+.0f%%", p);
    else snprintf(b, n, "%+.0e%%", p);
}

/* A row that holds every one of parts, in order, left to right. */
static bool row_holds(scr_session *s, const char *const *parts)
{
    char row[4096];
    for (int r = 0; r < scr_rows(s); r++) {
        scr_row(s, r, row, sizeof row);
        const char *at = row;
        size_t k = 0;
        for (; parts[k]; k++) {
            const char *f = strstr(at, parts[k]);
            if (!f) break;
            at = f + strlen(parts[k]);
        }
        if (!parts[k]) return true;
    }
    return false;
}

static bool wait_row_holds(scr_session *s, const char *const *parts)
{
    double end = scr_now_ms() + SCR_TIMEOUT_MS;
    while (scr_now_ms() < end) {
        if (row_holds(s, parts)) return true;
        scr_pump(s, 30);
    }
    return row_holds(s, parts);
}

/* b pins the default brake turn, m makes it a pivot turn: every row
 * shows the pivot value and its change against the brake turn, as the
 * core computes both; from 100 columns the baseline's value too; the E5
 * gap row is there at every size. */
static void test_baseline_compare(void)
{
    tt_scenario brake, pivot;
    tt_scenario_default(&brake);
    pivot = brake;
    pivot.turn.mode = TT_MODE_PIVOT;
    tt_result rb, rp;
    CHECK(tt_evaluate(&brake, &rb) == TT_OK && tt_evaluate(&pivot, &rp) == TT_OK, "core evaluation failed");
    static const int sizes[][2] = { { 24, 80 }, { 30, 100 }, { 40, 120 }, { 40, 150 } };
    for (size_t z = 0; z < sizeof sizes / sizeof sizes[0]; z++) {
        const int nrows = sizes[z][0], ncols = sizes[z][1];
        const bool size = ncols >= 100;   /* the baseline's value shown */
        scr_session *s = start(nrows, ncols, NULL);
        CHECK(s, "cannot start");
        WAIT(s, "F1Help");
        scr_send(s, "b");
        WAIT(s, "baseline pinned");
        WAIT(s, size ? "Results vs baseline: default, brake turn" : "Results vs base: default, brake turn");
        scr_send(s, "m");
        WAIT(s, "pivot turn");
        struct { const char *label; double now_o, now_i, base_o, base_i; } rows[] = {
            { "M_T ", rp.outer.MT, rp.inner.MT, rb.outer.MT, rb.inner.MT },
            { "M_d ", rp.outer.Md, rp.inner.Md, rb.outer.Md, rb.inner.Md },
            { "M ", rp.outer.M, rp.inner.M, rb.outer.M, rb.inner.M },
            { "T ", rp.outer.T, rp.inner.T, rb.outer.T, rb.inner.T },
            { "F_y ", rp.outer.Fy, rp.inner.Fy, rb.outer.Fy, rb.inner.Fy },
        };
        for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
            char no[32], ni[32], bo[32], bi[32], po[32], pi[32];
            result_text(no, sizeof no, rows[k].now_o / 1e3);
            result_text(ni, sizeof ni, rows[k].now_i / 1e3);
            result_text(bo, sizeof bo, rows[k].base_o / 1e3);
            result_text(bi, sizeof bi, rows[k].base_i / 1e3);
            pct_text(po, sizeof po, rows[k].now_o, rows[k].base_o);
            pct_text(pi, sizeof pi, rows[k].now_i, rows[k].base_i);
            const char *narrow[] = { rows[k].label, no, po, ni, pi, NULL };
            const char *wide[] = { rows[k].label, no, bo, po, ni, bi, pi, NULL };
            CHECK(wait_row_holds(s, size ? wide : narrow), "%dx%d: row %s does not show %s %s %s / %s %s %s",
                  ncols, nrows, rows[k].label, no, size ? bo : "", po, ni, size ? bi : "", pi);
        }
        char go[32], gi[32], gbo[32], gbi[32];
        result_text(go, sizeof go, 100 * rp.outer.gap_relative);
        result_text(gi, sizeof gi, 100 * rp.inner.gap_relative);
        result_text(gbo, sizeof gbo, 100 * rb.outer.gap_relative);
        result_text(gbi, sizeof gbi, 100 * rb.inner.gap_relative);
        const char *gap_narrow[] = { "gap ", "%", go, gi, NULL };
        const char *gap_wide[] = { "gap ", "%", go, gbo, gi, gbi, NULL };
        CHECK(wait_row_holds(s, size ? gap_wide : gap_narrow), "%dx%d: the gap row (%s %s / %s %s) is not shown",
              ncols, nrows, go, size ? gbo : "", gi, size ? gbi : "");
        CHECK(!scr_has_text(s, "↓"), "%dx%d: a row is marked as not shown", ncols, nrows);
        /* R_s and ω_s: a pivot turn has R_s = 0, -100 % of the brake turn's */
        char yaw[32], yp[32];
        result_text(yaw, sizeof yaw, rp.yaw_rate);
        pct_text(yp, sizeof yp, rp.yaw_rate, rb.yaw_rate);
        const char *kin[] = { "ω_s", yaw, yp, NULL };
        CHECK(wait_row_holds(s, kin), "ω_s %s %s not shown", yaw, yp);
        const char *rs[] = { "R_s", "-100%", NULL };
        CHECK(wait_row_holds(s, rs), "R_s change not shown");
        scr_send(s, ":baseline off" KEY_S_ENTER);
        WAIT(s, "cleared");
        WAIT_GONE(s, "Results vs");
        WAIT(s, "Results — paper's model");
        quit_without_saving(s);
        scr_close(s);
    }
}

/* The mirrored turn against the baseline: the numbers differ in their
 * last bits, and no change reads "-0.0" (nor a change of 1e-16). */
static void test_baseline_mirror_no_negative_zero(void)
{
    static const int sizes[][2] = { { 24, 80 }, { 40, 120 } };
    for (size_t z = 0; z < 2; z++) {
        scr_session *s = start(sizes[z][0], sizes[z][1], NULL);
        CHECK(s, "cannot start");
        WAIT(s, "F1Help");
        scr_send(s, "b");
        WAIT(s, "baseline pinned");
        scr_send(s, ":set turn.direction=right" KEY_S_ENTER);
        WAIT(s, "brake turn, right");
        scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
        const char *mt[] = { "M_T ", " 0.0%", " 0.0%", NULL };
        CHECK(wait_row_holds(s, mt), "%dx%d: M_T does not show 0.0%% twice", sizes[z][1], sizes[z][0]);
        CHECK(!scr_has_text(s, "-0.0") && !scr_has_text(s, "+0.0") && !scr_has_text(s, "e-1"),
              "%dx%d: a change of nothing shown with a sign or as 1e-16", sizes[z][1], sizes[z][0]);
        quit_without_saving(s);
        scr_close(s);
    }
}

/* Rows the results panel has no room for are marked with ↓ at its foot;
 * a taller window shows them, unmarked. */
static void test_results_rows_dropped_marked(void)
{
    static const int sizes[][2] = { { 24, 80 }, { 60, 80 } };
    for (size_t z = 0; z < 2; z++) {
        scr_session *s = start(sizes[z][0], sizes[z][1], NULL);
        CHECK(s, "cannot start");
        WAIT(s, "F1Help");
        scr_send(s, ":set model.kinematics=predicted" KEY_S_ENTER);
        WAIT(s, "T_eq");
        scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
        const bool tall = z == 1;
        CHECK(scr_has_text(s, "equilibrium residual") == tall, "%dx%d: the residual row %s", sizes[z][1],
              sizes[z][0], tall ? "is not shown" : "is shown");
        const int foot = scr_find_row(s, "Turning resistance") - 1;
        char row[4096];
        scr_row(s, foot, row, sizeof row);
        CHECK((strstr(row, "↓") != NULL) == !tall, "%dx%d: the panel's foot '%s' %s", sizes[z][1], sizes[z][0], row,
              tall ? "is marked" : "is not marked");
        quit_without_saving(s);
        scr_close(s);
    }
}

/* :baseline PRESET pins that preset's results; one that does not load
 * leaves the baseline as it was and says why. */
static void test_baseline_preset(void)
{
    char bad[4096], teach[4096];
    CHECK(realpath("tests/golden/bad.ini", bad) && realpath("tests/golden/teaching.ini", teach),
          "tests/golden presets not found (run from the repository root)");
    tt_preset pr;
    CHECK(tt_preset_load(teach, &pr, NULL) == TT_OK, "teaching.ini does not load");
    tt_result rt, rd;
    tt_scenario d;
    tt_scenario_default(&d);
    CHECK(tt_evaluate(&pr.scenario, &rt) == TT_OK && tt_evaluate(&d, &rd) == TT_OK, "core evaluation failed");
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    char cmd[4200];
    snprintf(cmd, sizeof cmd, ":baseline %s" KEY_S_ENTER, teach);
    scr_send(s, cmd);
    WAIT(s, "vs base: preset teaching");
    char no[32], po[32];
    result_text(no, sizeof no, rd.outer.T / 1e3);
    pct_text(po, sizeof po, rd.outer.T, rt.outer.T);
    const char *row[] = { "T ", no, po, NULL };
    CHECK(wait_row_holds(s, row), "T against the preset's baseline: %s %s not shown", no, po);
    snprintf(cmd, sizeof cmd, ":baseline %s" KEY_S_ENTER, bad);
    scr_send(s, cmd);
    WAIT(s, "baseline unchanged: ");
    WAIT(s, "vs base: preset teaching");
    CHECK(wait_row_holds(s, row), "a preset that failed to load moved the baseline");
    scr_send(s, ":baseline no-such-preset" KEY_S_ENTER);
    WAIT(s, "baseline unchanged: ");
    WAIT(s, "no-such-preset");
    quit_without_saving(s);
    scr_close(s);
}

/* 4 significant digits as the explain page writes computed values. */
static void v4_text(char *b, size_t n, double v)
{
    double av = fabs(v);
    if (av < 1e-3 || av >= 1e5) { snprintf(b, n, "%.3e", v); return; }
    int dec = 3 - (int)floor(log10(av));
    if (dec < 0) dec = 0;
    snprintf(b, n, "%.*f", dec, v);
}

/* :explain on a projector-size terminal: every intermediate of Md_outer,
 * T_outer, turning_radius and MT_outer recomputed here from the scenario
 * (the integral from the GSL reference); the page follows an edit; and
 * in the C locale it is ASCII. */
static void test_explain_page(void)
{
    tt_scenario sc;
    tt_scenario_default(&sc);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "default does not evaluate");
    const tt_soil *so = &sc.soil;
    const double L = sc.vehicle.track_length, B = sc.vehicle.tread, rr = sc.vehicle.sprocket_radius;
    const double tq = tan(M_PI / 4 + so->friction_angle / 2), nphi = tq * tq, z = sc.turn.sinkage;
    const double Fp = 0.5 * so->unit_weight * z * z * nphi + 2 * so->cohesion * z * sqrt(nphi);
    const double Md = Fp * L * L / 4;
    const double p = sc.vehicle.mass * 9.80665 / 2 / (sc.vehicle.track_width * L);
    const double tau = so->cohesion + p * tan(so->friction_angle);
    const double Uo = rr * sc.turn.sprocket_speed_outer, Vo = Uo * (1 - sc.turn.slip_outer);
    const double Vi = sc.turn.inner_ground_speed, w = (Vo - Vi) / B, Rs = 0.5 * B * (Vo + Vi) / (Vo - Vi);
    tt_patch_input pin[2];
    double ref[2][3];
    for (int k = 0; k < 2; k++) {
        pin[k] = (tt_patch_input){ .length = L, .width = sc.vehicle.track_width, .belt_speed = k ? 0.0 : Uo,
                                   .ground_speed = k ? Vi : Vo, .yaw_rate = w, .shear_law = TT_LAW_JANOSI_HANAMOTO,
                                   .tau_max = tau, .tau_max_long = tau, .shear_modulus = so->shear_modulus };
        reference_patch(&pin[k], ref[k]);
    }
    const double Mo = ref[0][2] + Md, Mi = ref[1][2] + Md, T = rr * (Mo + Mi) / B;
    char v1[32], v2[32], v3[32], want[256];

    scr_session *s = start(60, 200, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":explain Md_outer" KEY_S_ENTER);
    WAIT(s, "Explain Md_outer");
    v4_text(v1, sizeof v1, nphi);
    snprintf(want, sizeof want, "N_φ = tan²(45° + φ/2) = tan²(%.4g°) = %s", 45 + 90 * so->friction_angle / M_PI, v1);
    WAIT(s, want);
    v4_text(v1, sizeof v1, Fp);
    snprintf(want, sizeof want, "= %s N/m", v1);
    WAIT(s, want);
    v4_text(v2, sizeof v2, Md);
    snprintf(want, sizeof want, "M_d = F_p L²/4 = %s N/m · (%.4g m)²/4 = %s N·m", v1, L, v2);
    WAIT(s, want);
    /* the parameter form stays beside the page at 200 columns */
    WAIT(s, "Cohesion");
    /* the page follows an edit: c = 6 kPa */
    scr_send(s, ":set soil.cohesion=6kPa" KEY_S_ENTER);
    const double Fp6 = 0.5 * so->unit_weight * z * z * nphi + 2 * 6000.0 * z * sqrt(nphi);
    v4_text(v1, sizeof v1, Fp6 * L * L / 4);
    snprintf(want, sizeof want, "= %s N·m", v1);
    WAIT(s, want);
    scr_send(s, "u");
    WAIT(s, "undid soil.cohesion 6 kPa");
    v4_text(v2, sizeof v2, Md);
    snprintf(want, sizeof want, "= %s N·m", v2);
    WAIT(s, want);

    scr_send(s, ":explain T_outer" KEY_S_ENTER);
    WAIT(s, "Explain T_outer");
    v4_text(v1, sizeof v1, ref[0][2]);
    v4_text(v2, sizeof v2, Md);
    v4_text(v3, sizeof v3, Mo);
    snprintf(want, sizeof want, "M_o = M_T(o) + M_d(o) = %s N·m + %s N·m = %s N·m", v1, v2, v3);
    WAIT(s, want);
    v4_text(v1, sizeof v1, Mi);
    snprintf(want, sizeof want, "= %s N·m", v1);
    WAIT(s, want);
    v4_text(v1, sizeof v1, (Mo + Mi) / B);
    v4_text(v2, sizeof v2, T);
    snprintf(want, sizeof want, "T_o = r (M_o + M_i)/B = %.4g m · %s N = %s N·m", rr, v1, v2);
    WAIT(s, want);

    scr_send(s, ":explain turning_radius" KEY_S_ENTER);
    WAIT(s, "Explain turning_radius");
    v4_text(v1, sizeof v1, Uo);
    snprintf(want, sizeof want, "U_o = r ω_o = %.4g m · %.4g rad/s = %s m/s", rr, sc.turn.sprocket_speed_outer, v1);
    WAIT(s, want);
    v4_text(v2, sizeof v2, Vo);
    snprintf(want, sizeof want, "V_o = U_o (1 − σ_o) = %s m/s · (1 − %.4g) = %s m/s", v1, sc.turn.slip_outer, v2);
    WAIT(s, want);
    v4_text(v1, sizeof v1, w);
    snprintf(want, sizeof want, "= %s rad/s", v1);
    WAIT(s, want);
    v4_text(v1, sizeof v1, Rs);
    snprintf(want, sizeof want, "R_s = (B/2)(V_o + V_i)/(V_o − V_i) = %.4g m · ", B / 2);
    WAIT(s, want);
    snprintf(want, sizeof want, "= %s m", v1);
    WAIT(s, want);

    scr_send(s, ":explain MT_outer" KEY_S_ENTER);
    WAIT(s, "Explain MT_outer");
    v4_text(v1, sizeof v1, p / 1e3);
    snprintf(want, sizeof want, "p = W_j/(b L) = ");
    WAIT(s, want);
    snprintf(want, sizeof want, "= %s kPa", v1);
    WAIT(s, want);
    v4_text(v2, sizeof v2, tau / 1e3);
    snprintf(want, sizeof want, "τ_max = c + p tan φ = %.4g kPa + %s kPa · tan %.4g° = %s kPa", so->cohesion / 1e3, v1,
             180 * so->friction_angle / M_PI, v2);
    WAIT(s, want);
    v4_text(v1, sizeof v1, Vo / w);
    snprintf(want, sizeof want, "X_c = V_o/ω_s = ");
    WAIT(s, want);
    v4_text(v1, sizeof v1, (Uo - Vo) / w);
    snprintf(want, sizeof want, "x* = (U − V)/ω_s = ");
    WAIT(s, want);
    snprintf(want, sizeof want, "= %s m", v1);
    WAIT(s, want);
    v4_text(v1, sizeof v1, ref[0][2]);
    snprintf(want, sizeof want, "M_T(o) = %s N·m", v1);
    WAIT(s, want);
    snprintf(want, sizeof want, "%zu integrand evaluations", r.outer.evaluations);
    WAIT(s, want);
    /* n steps on to the next result, Esc closes */
    scr_send(s, "n");
    WAIT(s, "Explain MT_inner");
    WAIT(s, "inside the patch");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "Explain MT_inner");
    WAIT(s, "Results — paper's model");
    quit_without_saving(s);
    scr_close(s);

    /* ASCII in the C locale, at 80x24 */
    const char *env[] = { "LC_ALL=C", "LANG=C", NULL };
    s = scr_open(binary, NULL, 24, 80, env, NULL);
    cur_session = s;
    CHECK(s, "cannot start in the C locale");
    WAIT(s, "F1Help");
    scr_send(s, "x");
    WAIT(s, "Explain MT_outer");
    scr_send(s, ":explain Md_outer" KEY_S_ENTER);
    v4_text(v1, sizeof v1, nphi);
    snprintf(want, sizeof want, "N_phi = tan^2(45deg + phi/2) = tan^2(%.4gdeg) = %s", 45 + 90 * so->friction_angle / M_PI, v1);
    WAIT(s, want);
    WAIT(s, "2 c Z_0 sqrt(N_phi) = 2 * ");
    /* the prose written over two lines is one paragraph at 80 columns: no
     * orphan "and the rear" row (j scrolls down to it) */
    scr_send(s, "jjjjjjjjjj");
    WAIT(s, "and the rear half away from it");
    scr_send(s, "q");   /* q closes the page, as it closes help; a second q quits */
    WAIT_GONE(s, "Explain Md_outer");
    quit_without_saving(s);
    scr_close(s);
}

/* The explain page of a scenario without a steady turn says why, and
 * one in predicted mode derives the predicted kinematics. */
static void test_explain_no_turn(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":set model.kinematics=predicted" KEY_S_ENTER);
    WAIT(s, "E4");
    scr_send(s, ":explain slip_outer" KEY_S_ENTER);
    WAIT(s, "Explain slip_outer");
    WAIT(s, "(predicted)");
    scr_send(s, ":set model.motion_resistance=on" KEY_S_ENTER);
    scr_send(s, ":set model.running_gear_coefficient=0.9" KEY_S_ENTER);
    WAIT(s, "The vehicle cannot turn here:");
    scr_send(s, ":set model.kinematics=imposed" KEY_S_ENTER);
    /* an E4 result with imposed kinematics: the page says it does not exist */
    WAIT(s, "predicted only with model.kinematics = predicted");
    scr_send(s, ":explain nonsense" KEY_S_ENTER);
    WAIT(s, "'nonsense' is not a result");
    scr_send(s, KEY_S_ESC);
    WAIT(s, "explain closed");
    quit_without_saving(s);
    scr_close(s);
}

/* Read a preset file the program saved: its scenario, exactly. */
static bool saved_scenario(const char *home, const char *name, tt_scenario *out)
{
    char path[600];
    snprintf(path, sizeof path, "%s/.local/share/trackturn/presets/%s.ini", home, name);
    tt_preset pr;
    if (tt_preset_load(path, &pr, NULL) != TT_OK) return false;
    *out = pr.scenario;
    return true;
}

/* Bit for bit over the key table (and the inner sinkage's flag). */
static bool same_bits(const tt_scenario *a, const tt_scenario *b, const char **which)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n; i++) {
        double x = tt_param_get(a, &t[i]), y = tt_param_get(b, &t[i]);
        if (memcmp(&x, &y, sizeof x) != 0) { *which = t[i].key; return false; }
    }
    *which = "turn.sinkage_inner (given)";
    return a->turn.sinkage_inner_given == b->turn.sinkage_inner_given;
}

/* 20 mixed edits (:set with units, a choice, m, :mode, +, U, :reset, a
 * load, a load that fails), then u 20 times and Ctrl-R 20 times: the
 * scenario is exactly each earlier one again (saved and read back). */
static void test_undo_redo(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "no throwaway home");
    char bad[4096], teach[4096];
    CHECK(realpath("tests/golden/bad.ini", bad) && realpath("tests/golden/teaching.ini", teach), "presets not found");
    scr_session *s = start(24, 80, home);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    tt_scenario st[32];
    int n = 0;
    tt_scenario_default(&st[0]);
    char err[256], cmd[4200];
    /* one edit: keys to send, the text that says it was done, how the scenario changes */
    #define SETV(key, val) do { \
        st[n + 1] = st[n]; \
        CHECK(tt_param_assign(&st[n + 1], tt_param_find(key), val, err, sizeof err) == TT_OK, "%s", err); \
        snprintf(cmd, sizeof cmd, ":set %s=%s" KEY_S_ENTER, key, val); \
        scr_send(s, cmd); \
        WAIT(s, key " = "); \
        n++; \
        scr_send(s, ":redo" KEY_S_ENTER); WAIT(s, "nothing to redo"); \
    } while (0)
    SETV("soil.cohesion", "5kPa");
    SETV("vehicle.mass", "4.2t");
    SETV("turn.slip_outer", "0.3");
    SETV("soil.friction_angle", "18deg");
    SETV("turn.sinkage", "6cm");
    /* m: the next mode */
    st[n + 1] = st[n]; st[n + 1].turn.mode = (st[n].turn.mode + 1) % TT_MODE_COUNT; n++;
    scr_send(s, "m"); WAIT(s, "turning mode: pivot");
    SETV("model.shear_law", "wong");
    SETV("soil.friction_coefficient", "0.6");
    /* :mode general, then + on the outer slip */
    st[n + 1] = st[n]; st[n + 1].turn.mode = TT_MODE_GENERAL; n++;
    scr_send(s, ":mode general" KEY_S_ENTER); WAIT(s, "turning mode: general");
    const tt_param *slip = tt_param_find("turn.slip_outer");
    CHECK(scr_goto_field(s, slip->key), "cannot select turn.slip_outer");
    st[n + 1] = st[n];
    double v = tt_param_get(&st[n], slip) + slip->step, k = v / slip->step;
    double rk = (double)(long long)(k + 0.5);
    if (fabs(rk - k) < 1e-9) v = rk * slip->step;
    tt_param_set(&st[n + 1], slip, v);
    n++;
    scr_send(s, "+"); WAIT(s, "turn.slip_outer = 0.31");
    /* U: the field back to the preset's value */
    st[n + 1] = st[n]; st[n + 1].turn.slip_outer = 0.45; n++;
    scr_send(s, "U"); WAIT(s, "turn.slip_outer = 0.45");
    SETV("turn.sprocket_speed_inner", "1.5");
    SETV("turn.skid_inner", "0.25");
    /* :reset KEY */
    st[n + 1] = st[n]; st[n + 1].soil.cohesion = 4140; n++;
    scr_send(s, ":reset soil.cohesion" KEY_S_ENTER); WAIT(s, "soil.cohesion = 4.14 kPa");
    /* a load, then one that fails (nothing to undo for it) */
    tt_preset pr;
    CHECK(tt_preset_load(teach, &pr, NULL) == TT_OK, "teaching.ini");
    st[n + 1] = pr.scenario; n++;
    snprintf(cmd, sizeof cmd, ":load %s" KEY_S_ENTER, teach);
    scr_send(s, cmd);
    WAIT(s, "and lose your unsaved changes? (y/n)");
    scr_send(s, "y");
    WAIT(s, "preset: teaching");
    snprintf(cmd, sizeof cmd, ":load %s" KEY_S_ENTER, bad);
    scr_send(s, cmd);
    WAIT(s, "load ");
    SETV("vehicle.track_length", "1.6m");
    SETV("vehicle.track_width", "0.4m");
    SETV("model.tolerance", "1e-7");
    SETV("turn.sinkage", "10cm");
    SETV("soil.shear_modulus", "3cm");
    CHECK(n == 20, "%d edits, meant 20", n);
    #undef SETV
    const char *which;
    tt_scenario got;
    /* back through all of them, checking on the way */
    for (int u = 1; u <= 20; u++) {
        scr_send(s, "u");
        WAIT(s, "undid ");
        scr_wait_quiet(s, 60, SCR_TIMEOUT_MS);
        {   /* every one of them, exactly */
            char name[32];
            snprintf(name, sizeof name, "undo%d", u);
            snprintf(cmd, sizeof cmd, ":saveas %s" KEY_S_ENTER, name);
            scr_send(s, cmd);
            snprintf(cmd, sizeof cmd, "saved %s/.local/share/trackturn/presets/%s.ini", home, name);
            WAIT(s, "saved ");
            CHECK(saved_scenario(home, name, &got), "%s not saved", name);
            CHECK(same_bits(&got, &st[20 - u], &which), "after %d undos: %s differs from the scenario before edit %d",
                  u, which, 20 - u + 1);
        }
    }
    scr_send(s, "u");
    WAIT(s, "nothing to undo");
    for (int u = 1; u <= 20; u++) {
        scr_send(s, "\022");   /* Ctrl-R */
        WAIT(s, "redid ");
        scr_wait_quiet(s, 60, SCR_TIMEOUT_MS);
    }
    scr_send(s, "\022");
    WAIT(s, "nothing to redo");
    scr_send(s, ":saveas redone" KEY_S_ENTER);
    WAIT(s, "redone.ini");
    CHECK(saved_scenario(home, "redone", &got), "redone not saved");
    CHECK(same_bits(&got, &st[20], &which), "after 20 redos: %s differs from the last scenario", which);
    /* 1000 undos in a row: the history runs out, nothing breaks */
    char many[1001];
    memset(many, 'u', 1000);
    many[1000] = '\0';
    scr_send(s, many);
    WAIT(s, "nothing to undo");
    scr_send(s, ":saveas thousand" KEY_S_ENTER);
    WAIT(s, "thousand.ini");
    CHECK(saved_scenario(home, "thousand", &got), "thousand not saved");
    CHECK(same_bits(&got, &st[0], &which), "after 1000 undos: %s is not the default's", which);
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* :measure, then the results panel: the measured torques of the run at
 * this point and the model's error, following edits of the soil. */
static void test_field_point(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":measure T_o=560 T_i=0.55kN*m" KEY_S_ENTER);
    WAIT(s, "run 1:");
    tt_scenario sc;
    tt_scenario_default(&sc);
    tt_result r;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "default");
    char eo[32], ei[32];
    result_text(eo, sizeof eo, 100 * (r.outer.T - 560) / 560);
    result_text(ei, sizeof ei, 100 * (r.inner.T - 550) / 550);
    const char *meas[] = { "T_m", "0.560", "0.550", NULL };
    const char *errs[] = { "err", eo, ei, NULL };
    CHECK(wait_row_holds(s, meas), "no measured row");
    CHECK(wait_row_holds(s, errs), "error row does not show %s %s", eo, ei);
    /* c = 5 kPa: the same point, another prediction */
    scr_send(s, ":set soil.cohesion=5kPa" KEY_S_ENTER);
    sc.soil.cohesion = 5000;
    CHECK(tt_evaluate(&sc, &r) == TT_OK, "c = 5 kPa");
    result_text(eo, sizeof eo, 100 * (r.outer.T - 560) / 560);
    result_text(ei, sizeof ei, 100 * (r.inner.T - 550) / 550);
    CHECK(wait_row_holds(s, errs), "error row after c = 5 kPa does not show %s %s", eo, ei);
    /* another slip is another point */
    scr_send(s, ":set turn.slip_outer=0.5" KEY_S_ENTER);
    WAIT(s, "none at this point");
    scr_send(s, "u");
    CHECK(wait_row_holds(s, errs), "undo did not bring the run's point back");
    /* :export from the field-check report */
    char out[300];
    snprintf(out, sizeof out, "%s/fc.svg", scr_home(s));
    scr_send(s, ":fieldcheck" KEY_S_ENTER);
    WAIT(s, "MAPE");
    char cmd[400];
    snprintf(cmd, sizeof cmd, ":export %s" KEY_S_ENTER, out);
    scr_send(s, cmd);
    WAIT(s, "exported the field-check figure");
    WAIT(s, "MAPE");   /* the report is still there */
    CHECK(file_exists(out), "%s not written", out);
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "MAPE");
    scr_send(s, ":measure clear" KEY_S_ENTER);   /* else quitting asks about the unsaved run */
    WAIT(s, "forgotten");
    quit_without_saving(s);
    scr_close(s);
}

/* A message too long for the status line says so, and M shows it whole. */
static void test_messages(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":load /no/such/folder/with/a/rather/long/name/for/the/status/line/preset.ini" KEY_S_ENTER);
    WAIT(s, "… M shows all");
    CHECK(!scr_has_text(s, "… …"), "the cut is marked twice");
    CHECK(!scr_has_text(s, "No such file"), "the end of the message fits after all");
    scr_send(s, "M");
    WAIT(s, "Recent messages");
    WAIT(s, "No such file");   /* the end of the message, cut on the status line */
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "Recent messages");
    /* many messages later, M still opens at the newest one (the list is "newest last") */
    for (int k = 0; k < 40; k++) {
        char cmd[64];
        snprintf(cmd, sizeof cmd, ":set vehicle.mass=%dkg" KEY_S_ENTER, 3000 + k);
        scr_send(s, cmd);
    }
    WAIT(s, "vehicle.mass = 3039 kg");
    scr_send(s, ":load /no/such/folder/with/a/rather/long/name/for/the/status/line/newest.ini" KEY_S_ENTER);
    WAIT(s, "(y/n)");   /* the changes would be lost: asked first */
    scr_send(s, "y");
    WAIT(s, "… M shows all");
    scr_send(s, "M");
    WAIT(s, "Recent messages");
    WAIT(s, "such file or directory");   /* the end of the newest message */
    CHECK(!scr_has_text(s, "preset.ini"), "the list opened at the oldest messages");
    scr_send(s, "k");   /* and scrolls back from there */
    scr_send(s, "g");
    WAIT(s, "preset.ini");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "Recent messages");
    quit_without_saving(s);
    scr_close(s);
}

/* ---- main --------------------------------------------------------------- */

typedef struct {
    const char *name;
    void (*fn)(void);
} screen_test;

/* ---- saving never loses or hides work -------------------------------------- */

static bool file_has(const char *path, const char *needle)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return false;
    char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return strstr(buf, needle) != NULL;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* F2 on a shipped preset proposes a new name; saving under the shipped
 * name asks and says it will shadow; then the UI says it shadows, and the
 * shipped one stays loadable as shipped:NAME. */
static void test_shipped_preset_not_shadowed_silently(void)
{
    const char *args[] = { "paddy-38-brake", NULL };
    scr_session *s = scr_open(binary, args, 24, 80, NULL, NULL);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "preset: paddy-38-brake");
    scr_send(s, ":set soil.cohesion=5kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    scr_send(s, KEY_S_F2);
    WAIT(s, "Save your copy of the shipped preset as: paddy-38-brake-2");
    scr_send(s, KEY_S_ESC);
    WAIT(s, "save cancelled");
    scr_send(s, ":saveas paddy-38-brake" KEY_S_ENTER);
    WAIT_QUESTION(s, "Save as paddy-38-brake, the name of a shipped preset? (y/n) — your file will shadow it "
                  "(shipped:paddy-38-brake still loads the shipped one)", 2);
    char user[512];
    snprintf(user, sizeof user, "%s/.local/share/trackturn/presets/paddy-38-brake.ini", scr_home(s));
    CHECK(!file_exists(user), "written before the answer");
    scr_send(s, "y");
    WAIT(s, "(yours, shadows shipped)");
    CHECK(file_has(user, "cohesion = 5 kPa"), "%s not written with the new cohesion", user);
    scr_send(s, KEY_S_F3);
    WAIT(s, "shipped:paddy-38-brake");
    WAIT(s, "yours, shadows");
    scr_send(s, KEY_S_ESC);
    scr_send(s, ":load shipped:paddy-38-brake" KEY_S_ENTER);
    WAIT(s, "loaded paddy-38-brake (");
    WAIT_GONE(s, "(yours, shadows shipped)");
    quit_without_saving(s);
    scr_close(s);
}

/* F3 lists the presets that load: a name with a control character or a
 * byte that is not UTF-8 is shown escaped in its column, the rows under
 * it untouched; a folder, a FIFO or a dangling link named *.ini is not
 * offered. */
static void test_preset_list_shows_names_escaped(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    char dir[512], path[700];
    snprintf(dir, sizeof dir, "%s/.local/share/trackturn/presets", home);
    const char *const made[] = { ".local", ".local/share", ".local/share/trackturn", ".local/share/trackturn/presets" };
    for (size_t i = 0; i < sizeof made / sizeof made[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", home, made[i]);
        mkdir(path, 0700);
    }
    const char *const files[] = { "evil\x1b[2Jname.ini", "bad\xff" "byte.ini", "binp.ini", "fine.ini" };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        write_file(path, "[soil]\ncohesion = 5 kPa\n");
    }
    snprintf(path, sizeof path, "%s/fifo.ini", dir);
    CHECK(mkfifo(path, 0600) == 0, "mkfifo %s", path);
    snprintf(path, sizeof path, "%s/dirp.ini", dir);
    CHECK(mkdir(path, 0700) == 0, "mkdir %s", path);
    snprintf(path, sizeof path, "%s/dangling.ini", dir);
    CHECK(symlink("/nonexistent/x.ini", path) == 0, "symlink %s", path);
    scr_session *s = scr_open(binary, NULL, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "built-in default");
    scr_send(s, KEY_S_F3);
    WAIT(s, "Load a preset");
    WAIT(s, "j/k move  Enter load");   /* the bar under the list: drawn last */
    scr_wait_quiet(s, 100, SCR_TIMEOUT_MS);
    int evil = scr_find_row(s, "evil^[[2Jname"), bad = scr_find_row(s, "bad\\xffbyte");
    int binp = scr_find_row(s, "  binp ");
    CHECK(evil > 0 && bad > 0 && binp > 0, "rows: evil %d, bad %d, binp %d", evil, bad, binp);
    char row[4096], want[200];
    snprintf(want, sizeof want, "  %-32s %-16s ", "evil^[[2Jname", "yours");
    scr_row(s, evil, row, sizeof row);
    CHECK(strncmp(row, want, strlen(want)) == 0, "the escaped name is not in its column: '%s'", row);
    CHECK(strstr(row, "/evil^[[2Jname.ini"), "its file is not shown whole: '%s'", row);
    snprintf(want, sizeof want, "  %-32s %-16s ", "bad\\xffbyte", "yours");
    scr_row(s, bad, row, sizeof row);
    CHECK(strncmp(row, want, strlen(want)) == 0, "the escaped name is not in its column: '%s'", row);
    for (int r = 2; r < 22; r++) {   /* nothing wrapped onto the next row's first column */
        scr_row(s, r, row, sizeof row);
        CHECK(row[0] == ' ', "row %d starts with '%c': '%s'", r, row[0], row);
    }
    CHECK(!scr_has_text(s, "fifo") && !scr_has_text(s, "dirp") && !scr_has_text(s, "dangling"),
          "a FIFO, a folder or a dangling link is offered as a preset");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "Load a preset");
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* Someone else's edit since the load is not overwritten unasked; :saveas
 * asks before replacing a preset and refuses a file that is not one. */
static void test_save_conflicts(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    char path[512], notes[512];
    snprintf(path, sizeof path, "%s/mine.ini", home);
    snprintf(notes, sizeof notes, "%s/notes.txt", home);
    write_file(path, "[soil]\ncohesion = 6 kPa ; measured in May\n");
    write_file(notes, "my notes\n");
    const char *args[] = { path, NULL };
    scr_session *s = scr_open(binary, args, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "preset: mine");
    scr_send(s, ":set soil.cohesion=7kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    write_file(path, "[soil]\ncohesion = 9 kPa ; edited by a colleague\n");
    scr_send(s, KEY_S_F2);
    WAIT(s, "Overwrite the newer file on disk? (o)verwrite, (r)eload, (s)ave as, (c)ancel —");
    WAIT(s, "changed since it was loaded");
    scr_send(s, "c");
    WAIT(s, "not saved");
    WAIT_GONE(s, "(o)verwrite");
    CHECK(file_has(path, "9 kPa ; edited by a colleague"), "the colleague's edit was touched");
    scr_send(s, KEY_S_F2);
    WAIT(s, "(o)verwrite");
    scr_send(s, "o");
    WAIT(s, "saved /");
    CHECK(file_has(path, "cohesion = 7 kPa ; edited by a colleague"), "overwrite did not write our value "
          "into their file");
    /* :saveas onto a file that is not a preset: refused, no question */
    char cmd[700];
    snprintf(cmd, sizeof cmd, ":saveas %s" KEY_S_ENTER, notes);
    scr_send(s, cmd);
    WAIT(s, "not a preset");
    CHECK(file_has(notes, "my notes"), "notes.txt was replaced");
    /* onto another preset: asks */
    char other[512];
    snprintf(other, sizeof other, "%s/other.ini", home);
    write_file(other, "[vehicle]\nmass = 3 t\n");
    snprintf(cmd, sizeof cmd, ":saveas %s" KEY_S_ENTER, other);
    scr_send(s, cmd);
    WAIT(s, "Replace the preset that is there? (y/n) — ");
    scr_send(s, "n");
    WAIT(s, "not saved");
    CHECK(file_has(other, "mass = 3 t"), "other.ini replaced after 'n'");
    /* :load default is the built-in scenario */
    scr_send(s, ":load default" KEY_S_ENTER);
    WAIT(s, "preset: default");
    WAIT(s, "loaded the built-in default scenario");
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* :saveas PATH whose file name has no extension writes PATH.ini (F3 lists
 * *.ini); a name with an extension is written as given. */
static void test_saveas_adds_ini(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    scr_session *s = start(24, 80, home);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    char cmd[700], path[600], want[700];
    snprintf(path, sizeof path, "%s/field-day", home);
    snprintf(cmd, sizeof cmd, ":saveas %s" KEY_S_ENTER, path);
    scr_send(s, cmd);
    snprintf(want, sizeof want, "saved %s.ini", path);
    WAIT(s, want);
    CHECK(!file_exists(path), "%s written without .ini", path);
    snprintf(want, sizeof want, "%s.ini", path);
    CHECK(file_exists(want), "%s not written", want);
    WAIT(s, "preset: field-day");
    snprintf(path, sizeof path, "%s/day.v2.conf", home);
    snprintf(cmd, sizeof cmd, ":saveas %s" KEY_S_ENTER, path);
    scr_send(s, cmd);
    snprintf(want, sizeof want, "saved %s", path);
    WAIT(s, want);
    CHECK(file_exists(path), "%s not written as given", path);
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* A question longer than the status line shows whole at 80x24, question
 * first and the file named once, over as many rows as it needs; the
 * panels under it come back after the answer, and the message list keeps
 * the question and the answer given. */
static void test_question_shown_whole(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    char dir[512], path[600];
    snprintf(dir, sizeof dir, "%s/a-rather-long-folder-name-for-presets", home);
    mkdir(dir, 0700);
    snprintf(dir + strlen(dir), sizeof dir - strlen(dir), "/and-one-more-level-of-folders-below-it");
    mkdir(dir, 0700);
    snprintf(path, sizeof path, "%s/mine.ini", dir);
    write_file(path, "[soil]\ncohesion = 6 kPa ; measured in May\n");
    const char *args[] = { path, NULL };
    scr_session *s = scr_open(binary, args, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "preset: mine");
    scr_send(s, ":set soil.cohesion=7kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    FILE *f = fopen(path, "a");   /* someone breaks the file meanwhile */
    CHECK(f, "cannot append to %s", path);
    fputs("[soil\n", f);
    fclose(f);
    scr_send(s, KEY_S_F2);
    WAIT(s, "(o)verwrite");
    scr_send(s, "o");
    char want[2048];
    snprintf(want, sizeof want, "Write it anew without its comments? (y/n) — the comments and layout of %s cannot be "
             "kept: line 3: section header without ']'", path);
    WAIT_QUESTION(s, want, 6);
    static char joined[32 * 1024];
    rows_joined(s, 0, joined, sizeof joined);
    CHECK(strstr(strstr(joined, path) + 1, path) == NULL, "the file is named twice");
    CHECK(file_has(path, "measured in May"), "written before the answer");
    scr_send(s, "y");
    WAIT(s, "saved /");
    CHECK(file_has(path, "cohesion = 7 kPa") && !file_has(path, "measured in May"), "not written anew");
    WAIT(s, "Z0 = 8 cm");   /* the plot's legend, under the question, is back */
    scr_send(s, "M");
    WAIT(s, "Recent messages");
    WAIT(s, "Write it anew without its comments? (y/n) — the comments");
    WAIT(s, "answered y (yes) to: Write it anew without its comments?");
    WAIT(s, "answered o (overwrite) to: Overwrite the newer file on disk?");
    scr_send(s, KEY_S_ESC);
    WAIT_GONE(s, "Recent messages");
    /* :measure save over a file: asked, the file named after the question */
    scr_send(s, ":measure T_o=500 T_i=480" KEY_S_ENTER);
    WAIT(s, "run 1:");
    char runs[700], cmd[800];
    snprintf(runs, sizeof runs, "%s/runs.csv", dir);
    write_file(runs, "old\n");
    snprintf(cmd, sizeof cmd, ":measure save %s" KEY_S_ENTER, runs);
    scr_send(s, cmd);
    snprintf(want, sizeof want, "Replace the file with the 1 entered run? (y/n) — %s exists", runs);
    WAIT_QUESTION(s, want, 3);
    scr_send(s, KEY_S_ESC);   /* the safe answer */
    WAIT(s, "runs not written");
    CHECK(file_has(runs, "old"), "runs.csv replaced after Esc");
    scr_send(s, ":measure clear" KEY_S_ENTER);
    WAIT(s, "forgotten");
    scr_send(s, ":load default" KEY_S_ENTER);   /* nothing unsaved now: no question */
    WAIT(s, "preset: default");
    scr_send(s, ":set soil.cohesion=8kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    scr_send(s, ":load paddy-38-brake" KEY_S_ENTER);
    WAIT(s, "Load paddy-38-brake and lose your unsaved changes? (y/n)");
    scr_send(s, "n");
    WAIT(s, "load cancelled");
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* Runs entered with :measure are unsaved work: quitting asks. */
static void test_measured_runs_not_lost(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":measure T_o=500 T_i=480" KEY_S_ENTER);
    WAIT(s, "run 1:");
    scr_send(s, "q");
    WAIT_QUESTION(s, "Quit and lose the 1 measured run? (y/n) — not saved yet; :measure save FILE keeps them", 2);
    scr_send(s, "n");
    WAIT(s, "quit cancelled");
    char cmd[600], path[512];
    snprintf(path, sizeof path, "%s/runs.csv", scr_home(s));
    snprintf(cmd, sizeof cmd, ":measure save %s" KEY_S_ENTER, path);
    scr_send(s, cmd);
    WAIT(s, "wrote 1 run");
    scr_send(s, "q");
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 0, "q after saving the runs: status %d", st);
    scr_close(s);
}

/* A session that ends on a signal (the terminal closed: SIGHUP) cannot ask:
 * the entered runs and the unsaved changes are kept, and the next session
 * takes the runs back and says where the changes are. */
static void test_signal_keeps_work(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    scr_session *s = scr_open(binary, NULL, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    scr_send(s, ":measure T_o=560 T_i=550" KEY_S_ENTER);
    WAIT(s, "run 1:");
    scr_send(s, ":set soil.cohesion=7kPa" KEY_S_ENTER);
    WAIT(s, "[modified]");
    kill(scr_pid(s), SIGHUP);
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 128 + SIGHUP, "SIGHUP: exit status %d", st);
    scr_close(s);
    char kept[600];
    snprintf(kept, sizeof kept, "%s/.local/state/trackturn/recovered.ini", home);
    CHECK(file_has(kept, "cohesion = 7 kPa"), "the unsaved change was not kept in %s", kept);
    s = scr_open(binary, NULL, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start again");
    WAIT(s, "1 measured run kept");
    scr_send(s, ":messages" KEY_S_ENTER);
    WAIT(s, "recovered.ini.seen");
    scr_send(s, KEY_S_ESC);
    scr_send(s, ":measure list" KEY_S_ENTER);
    WAIT(s, "560");
    scr_send(s, KEY_S_ESC);
    scr_send(s, "q");                       /* the runs are unsaved work again */
    WAIT(s, "Quit and lose the 1 measured run?");
    scr_send(s, "y");
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 0, "quit: status %d", st);
    scr_close(s);
    /* let go: nothing is taken back by a third session */
    s = scr_open(binary, NULL, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start a third time");
    WAIT(s, "F1Help");
    CHECK(!scr_has_text(s, "measured run kept"), "runs the user let go came back");
    quit_without_saving(s);
    scr_close(s);
    scr_home_remove(home);
}

/* Undoing a load brings the old preset back as it was: a preset with
 * spreads is not "[modified]" after it (its spreads are compared too). */
static void test_undo_load_not_modified(void)
{
    char home[256], path[512];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    snprintf(path, sizeof path, "%s/unc.ini", home);
    write_file(path, "[soil]\ncohesion = 5 kPa\n[uncertainty]\nsoil.cohesion = 0.5 kPa\n");
    const char *args[] = { path, NULL };
    scr_session *s = scr_open(binary, args, 24, 80, NULL, home);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "preset: unc");
    scr_send(s, ":load paddy-28-pivot" KEY_S_ENTER);
    WAIT(s, "preset: paddy-28-pivot");
    scr_send(s, "u");
    WAIT(s, "preset: unc");
    scr_pump(s, 100);
    CHECK(!scr_has_text(s, "[modified]"), "undoing the load left the preset [modified]");
    scr_send(s, "q");
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 0, "q asked or failed: status %d", st);
    scr_close(s);
    scr_home_remove(home);
}

/* The exit status of `trackturn --batch ARG` (no terminal), for comparison. */
static int batch_exit_status(const char *arg)
{
    pid_t pid = fork();
    if (pid == 0) {
        int devnull = open("/dev/null", O_WRONLY);
        dup2(devnull, 1);
        dup2(devnull, 2);
        execl(binary, binary, "--batch", arg, (char *)NULL);
        _exit(127);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* A preset that cannot be found or read, or is not valid: the calculator
 * ends with the same status as batch mode (66 and 65, sysexits.h). */
static void test_startup_exit_codes(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    char dup[512];
    snprintf(dup, sizeof dup, "%s/dup.ini", home);
    write_file(dup, "[vehicle]\nmass = 3 t\nmass = 4 t\n");
    const char *refs[] = { "nonexistent", dup, "/nonexistent/x.ini" };
    const int want[] = { 66, 65, 66 };
    for (size_t i = 0; i < 3; i++) {
        const char *args[] = { refs[i], NULL };
        scr_session *s = scr_open(binary, args, 24, 80, NULL, home);
        cur_session = s;
        CHECK(s, "cannot start");
        int st = -1;
        CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st), "%s: did not end", refs[i]);
        CHECK(st == want[i], "trackturn %s: exit status %d, wanted %d", refs[i], st, want[i]);
        int batch = batch_exit_status(refs[i]);
        CHECK(st == batch, "trackturn %s: exit status %d, batch mode %d", refs[i], st, batch);
        scr_close(s);
        cur_session = NULL;
    }
    scr_home_remove(home);
}

/* A field that does not act says so and why, in its hint and when edited
 * (dim alone says nothing). */
static void test_inactive_field_says_why(void)
{
    scr_session *s = start(24, 80, NULL);
    CHECK(s, "cannot start");
    WAIT(s, "F1Help");
    CHECK(scr_goto_field(s, "turn.skid_inner"), "cannot select turn.skid_inner");
    WAIT(s, "does not act here: only a general turn has an inner skid");
    scr_send(s, KEY_S_ENTER);
    WAIT(s, "[does not act]");
    scr_send(s, "\025" "0.3" KEY_S_ENTER);              /* Ctrl-U, a new value */
    WAIT(s, "turn.skid_inner = 0.3 (does not act here: only a general turn");
    scr_send(s, "+");
    WAIT(s, "turn.skid_inner = 0.31 (does not act here");
    quit_without_saving(s);
    scr_close(s);
}

/* TERM=dumb cannot show a form: refused like an unknown terminal type. */
static void test_dumb_terminal_refused(void)
{
    const char *env[] = { "TERM=dumb", NULL };
    scr_session *s = scr_open(binary, NULL, 24, 80, env, NULL);
    cur_session = s;
    CHECK(s, "cannot start");
    WAIT(s, "cannot move the cursor");
    int st = -1;
    CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st) && st == 69, "TERM=dumb: exit status %d, wanted 69", st);
    scr_close(s);
}

/* A long batch run stops on SIGINT with what was done written: the file
 * is complete (every line whole), ends with a line that says it holds only
 * those points, the exit status 130, no temporary left. */
static void test_batch_interrupt_keeps_work(void)
{
    char home[256];
    CHECK(scr_home_new(home, sizeof home), "cannot make a throwaway home");
    char out[512], errf[512];
    snprintf(out, sizeof out, "%s/grid.csv", home);
    snprintf(errf, sizeof errf, "%s/err.txt", home);
    pid_t pid = fork();
    if (pid == 0) {
        signal(SIGINT, SIG_DFL);   /* as from a shell's foreground */
        int fd = open(errf, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(fd, 2);
        execl(binary, binary, "--batch", "--format", "csv", "--set", "model.kinematics=predicted", "--set",
              "model.tolerance=1e-9", "--sweep", "turn.sprocket_speed_outer=1:60:0.2", "--sweep",
              "soil.cohesion=1kPa:20kPa:0.06kPa", "-o", out, (char *)NULL);
        _exit(127);
    }
    usleep(500000);
    kill(pid, SIGINT);
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 130, "exit status %d (signal %d), wanted 130",
          WIFEXITED(st) ? WEXITSTATUS(st) : -1, WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    FILE *f = fopen(out, "r");
    CHECK(f, "%s not written", out);
    char line[8192], last[8192] = "";
    size_t rows = 0, commas0 = 0, marked = 0;
    bool whole = true;
    while (fgets(line, sizeof line, f)) {
        if (last[0]) {   /* the line before: a row of the table */
            size_t c = 0;
            for (char *p = last; *p; p++) c += *p == ',';
            if (rows == 0) commas0 = c;
            else if (c != commas0 || last[strlen(last) - 1] != '\n') whole = false;
            rows++;
        }
        snprintf(last, sizeof last, "%s", line);
    }
    fclose(f);
    CHECK(rows > 1 && whole, "%zu rows, every one whole: %d", rows, whole);
    size_t planned = 0;
    CHECK(sscanf(last, "# interrupted after %zu of %zu points: this file holds only those\n", &marked, &planned) == 2,
          "the file's last line does not say it is partial: '%s'", last);
    CHECK(marked == rows - 1 && planned == 296 * 317, "the last line says %zu of %zu points; the file holds %zu",
          marked, planned, rows - 1);
    CHECK(file_has(errf, "trackturn: interrupted after"), "no word of the interruption on stderr");
    CHECK(file_has(errf, "the output holds those"), "stderr does not say what the file holds");
    DIR *d = opendir(home);
    struct dirent *e;
    bool temp = false;
    while (d && (e = readdir(d)) != NULL)
        temp |= strncmp(e->d_name, ".trackturn-", 11) == 0;
    if (d) closedir(d);
    CHECK(!temp, "a temporary file is left in %s", home);
    scr_home_remove(home);
}

/* Every signal whose default action ends the process leaves the terminal
 * as the shell needs it: line mode with echo, the normal screen. */
static void test_signals_restore_terminal(void)
{
    static const int sigs[] = { SIGHUP, SIGTERM, SIGQUIT, SIGABRT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE, SIGXCPU,
                                SIGXFSZ, SIGVTALRM, SIGPROF, SIGTRAP, SIGSYS, SIGSEGV,
#ifdef SIGSTKFLT
                                SIGSTKFLT,
#endif
#ifdef SIGPWR
                                SIGPWR,
#endif
    };
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        scr_session *s = start(24, 80, NULL);
        CHECK(s, "cannot start %s", binary);
        WAIT(s, "F1Help");
        CHECK(scr_altscreen(s), "the calculator does not use the alternate screen");
        kill(scr_pid(s), sigs[i]);
        int st = -1;
        CHECK(scr_wait_exit(s, SCR_TIMEOUT_MS, &st), "signal %d: the program did not end", sigs[i]);
        scr_pump(s, 50);
        CHECK(!scr_altscreen(s), "signal %d (%s): the alternate screen stays", sigs[i], strsignal(sigs[i]));
        CHECK(scr_tty_restored(s), "signal %d (%s): the terminal is left without line mode and echo", sigs[i],
              strsignal(sigs[i]));
        scr_close(s);
        cur_session = NULL;
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s TRACKTURN-BINARY [TEST-NAME...]\n", argv[0]);
        return 2;
    }
    binary = argv[1];
    setvbuf(stdout, NULL, _IOLBF, 0);
    const screen_test tests[] = {
        { "startup", test_startup },
        { "edit_changes_results", test_edit_changes_results },
        { "invalid_value_refused", test_invalid_value_refused },
        { "step_keys", test_step_keys },
        { "plot_cycle", test_plot_cycle },
        { "save_and_reload", test_save_and_reload },
        { "resize_too_small", test_resize_too_small },
        { "quit_question", test_quit_question },
        { "command_completion", test_command_completion },
        { "help", test_help },
        { "help_wrapped_at_80", test_help_wrapped_at_80 },
        { "ascii_fallback", test_ascii_fallback },
        { "predicted_mode", test_predicted_mode },
        { "fieldcheck_overlay", test_fieldcheck_overlay },
        { "fieldcheck_interrupted", test_fieldcheck_interrupted },
        { "sensitivity_view", test_sensitivity_view },
        { "uncertainty_panel", test_uncertainty_panel },
        { "fieldcheck_band", test_fieldcheck_band },
        { "baseline_compare", test_baseline_compare },
        { "baseline_preset", test_baseline_preset },
        { "results_rows_dropped_marked", test_results_rows_dropped_marked },
        { "baseline_mirror_no_negative_zero", test_baseline_mirror_no_negative_zero },
        { "explain_page", test_explain_page },
        { "explain_no_turn", test_explain_no_turn },
        { "undo_redo", test_undo_redo },
        { "field_point", test_field_point },
        { "messages", test_messages },
        { "signals_restore_terminal", test_signals_restore_terminal },
        { "full_window_plot", test_full_window_plot },
        { "legend_marks_are_curve_marks", test_legend_marks_are_curve_marks },
        { "wide_layout_no_touching", test_wide_layout_no_touching },
        { "plot_options", test_plot_options },
        { "export_by_extension", test_export_by_extension },
        { "shipped_preset_not_shadowed_silently", test_shipped_preset_not_shadowed_silently },
        { "save_conflicts", test_save_conflicts },
        { "preset_list_shows_names_escaped", test_preset_list_shows_names_escaped },
        { "measured_runs_not_lost", test_measured_runs_not_lost },
        { "question_shown_whole", test_question_shown_whole },
        { "saveas_adds_ini", test_saveas_adds_ini },
        { "startup_exit_codes", test_startup_exit_codes },
        { "signal_keeps_work", test_signal_keeps_work },
        { "undo_load_not_modified", test_undo_load_not_modified },
        { "inactive_field_says_why", test_inactive_field_says_why },
        { "dumb_terminal_refused", test_dumb_terminal_refused },
        { "batch_interrupt_keeps_work", test_batch_interrupt_keeps_work },
    };
    for (size_t i = 0; i < sizeof tests / sizeof tests[0]; i++) {
        bool wanted = argc == 2;
        for (int a = 2; a < argc; a++)
            wanted |= strcmp(argv[a], tests[i].name) == 0;
        if (!wanted)
            continue;
        cur_failed = false;
        cur_session = NULL;
        double t0 = scr_now_ms();
        tests[i].fn();
        if (cur_failed && cur_session)
            scr_close(cur_session);   /* a failed test returns early without closing */
        cur_session = NULL;
        printf("%s %s (%.0f ms)\n", cur_failed ? "FAIL" : "ok  ", tests[i].name, scr_now_ms() - t0);
        if (cur_failed) n_failed++;
        else n_passed++;
    }
    printf("screen: %d passed, %d failed\n", n_passed, n_failed);
    return n_failed ? 1 : 0;
}
