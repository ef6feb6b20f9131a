/* app.c — the interactive calculator's event loop and the actions that
 * change its state (tui_app_run of app.h).
 *
 * One key in, one state change, one paint: the figure is recomputed only
 * when the scenario (generation), the plot or the plot size changed, so a
 * keystroke that only moves the selection costs a repaint, not a sweep.
 * After a change the plot is first drawn from a coarse sweep and refined
 * to one point per column as soon as no key is waiting.
 *
 * TRACKTURN_TIMING=FILE: for benchmarks (tests/bench), append one line
 * "key_ms=<ms>" per handled key to FILE, measured from the moment the key
 * was read to the end of doupdate (recompute and redraw included). */
#include "app.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sysexits.h>
#include <time.h>

#include "appstate.h"
#include "cmdline.h"
#include "commands.h"
#include "keys.h"
#include "term.h"
#include "ui.h"
#include "uipresets.h"

#define CTRL_KEY(c) ((c) & 0x1f)
#define APP_COARSE_POINTS 25

/* ---- messages and changes --------------------------------------------------- */

void app_message(app_state *a, bool error, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(a->status, sizeof a->status, fmt, ap);
    va_end(ap);
    a->status_error = error;
}

bool app_modified(const app_state *a) { return !tt_preset_same_scenario(&a->cur, &a->ref); }

/* time spent in the model and in the figure during the current key (TRACKTURN_TIMING) */
static double app_eval_ms, app_fig_ms;
static void app_recompute_now(app_state *a);
static double elapsed_ms(const struct timespec *t0);

/* Set by the main loop while it handles a key: then a predicted-mode (E4)
 * evaluation, a few ms of equilibrium solve, waits until the keys typed
 * ahead are handled (holding '+' solves once, not once per repeat). */
static bool app_defer;

void app_recompute(app_state *a)
{
    a->generation++;
    if (app_defer && a->cur.model.kinematics == TT_KIN_PREDICTED) {
        a->eval_pending = true;
        return;
    }
    app_result_now(a);
}

void app_result_now(app_state *a)
{
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    a->eval_pending = false;
    app_recompute_now(a);
    app_eval_ms += elapsed_ms(&t0);
}

static void app_recompute_now(app_state *a)
{
    a->no_turn = false;
    tt_issue issues[4];
    size_t n = tt_scenario_validate(&a->cur, issues, 4);
    if (n > 0) {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "%s%s", issues[0].message,
                 n > 1 ? " (and more: fix this first)" : "");
        return;
    }
    a->paper_ok = false;
    if (a->cur.model.kinematics == TT_KIN_PREDICTED) {
        /* beside the prediction (E4): the paper's model at the slips the
         * form gives (about 20 µs, against 1-5 ms for the equilibrium) */
        tt_scenario imposed = a->cur;
        imposed.model.kinematics = TT_KIN_IMPOSED;
        tt_status ps = tt_evaluate(&imposed, &a->paper);
        a->paper_ok = ps == TT_OK || ps == TT_ERR_ACCURACY;
    }
    /* the last result starts the equilibrium (E4): one branch as the user edits */
    tt_status st = tt_evaluate_near(&a->cur, a->result_ok ? &a->result : NULL, &a->result);
    if (st == TT_OK || st == TT_ERR_ACCURACY) {
        a->result_ok = true;
        a->result_error[0] = '\0';
    } else if (st == TT_ERR_NO_SOLUTION) {
        /* the panel's heading already says "The vehicle cannot turn here:" */
        a->result_ok = false;
        a->no_turn = true;
        snprintf(a->result_error, sizeof a->result_error, "%s", a->result.reason);
    } else {
        a->result_ok = false;
        snprintf(a->result_error, sizeof a->result_error, "the model could not be evaluated: %s",
                 tt_strerror(st));
    }
}

/* Accept tmp as the new scenario unless it breaks a cross-field rule
 * that the current scenario keeps (b < B, V_o > V_i, ...). */
static bool app_accept(app_state *a, const tt_scenario *tmp)
{
    tt_issue now[1], next[1];
    size_t n_now = tt_scenario_validate(&a->cur, now, 1);
    size_t n_next = tt_scenario_validate(tmp, next, 1);
    if (n_next > 0 && n_now == 0) {
        app_message(a, true, "refused: %s", next[0].message);
        return false;
    }
    a->cur = *tmp;
    app_recompute(a);
    return true;
}

bool app_assign(app_state *a, const tt_param *p, const char *text)
{
    tt_scenario tmp = a->cur;
    char err[512];
    if (tt_param_assign(&tmp, p, text, err, sizeof err) != TT_OK) {
        app_message(a, true, "%s", err);
        return false;
    }
    return app_accept(a, &tmp);
}

bool app_set_value(app_state *a, const tt_param *p, double value)
{
    char err[512];
    if (tt_param_check(p, value, err, sizeof err) != TT_OK) {
        app_message(a, true, "%s", err);
        return false;
    }
    tt_scenario tmp = a->cur;
    tt_param_set(&tmp, p, value);
    if (!app_accept(a, &tmp)) return false;
    char shown[96];
    tt_param_format(p, &a->cur, shown, sizeof shown);
    app_message(a, false, "%s = %s", p->key, shown);
    return true;
}

/* +/- and </>: numbers step (clamped to a closed bound), choices cycle. */
static void app_step(app_state *a, int dir, bool coarse)
{
    const tt_param *p = fields_selected(&a->form);
    if (!p) return;
    double v = tt_param_get(&a->cur, p);
    if (p->quantity == TT_Q_CHOICE) {
        int n = 0;
        while (p->choices && p->choices[n]) n++;
        if (n == 0) return;
        int i = ((int)v + dir + n) % n;
        app_set_value(a, p, (double)i);
        return;
    }
    double step = coarse ? p->coarse_step : p->step;
    double nv = v + dir * step;
    /* land on whole steps: 0.45 + 0.01 should show 0.46, not 0.46000000001 */
    double k = nv / step;
    double r = (double)(long long)(k + (k >= 0 ? 0.5 : -0.5));
    if (r - k < 1e-9 && k - r < 1e-9) nv = r * step;
    if (nv < p->min && !p->min_open) nv = p->min;
    if (nv > p->max && !p->max_open) nv = p->max;
    if (nv == v) {
        char range[160];
        tt_param_range_text(p, range, sizeof range);
        app_message(a, true, "%s is at its limit; allowed %s", p->key, range);
        return;
    }
    app_set_value(a, p, nv);
}

/* ---- presets ------------------------------------------------------------------ */

static void app_set_name_from_path(app_state *a, const char *path, const char *meta_name)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strlen(base);
    if (n > 4 && strcmp(base + n - 4, ".ini") == 0) n -= 4;
    if (meta_name && meta_name[0]) snprintf(a->preset_name, sizeof a->preset_name, "%s", meta_name);
    else snprintf(a->preset_name, sizeof a->preset_name, "%.*s", (int)n, base);
}

static bool app_load_into(app_state *a, const char *ref, char *err, size_t errlen)
{
    char user[PATH_MAX], shipped[PATH_MAX], path[PATH_MAX];
    uipresets_user_dir(user, sizeof user);
    uipresets_shipped_dir(shipped, sizeof shipped);
    if (tt_preset_resolve(ref, user[0] ? user : NULL, shipped, path, sizeof path, err, errlen) != TT_OK)
        return false;
    tt_preset *pr = malloc(sizeof *pr);
    tt_preset_errors *errs = malloc(sizeof *errs);
    if (!pr || !errs) {
        free(pr); free(errs);
        snprintf(err, errlen, "out of memory");
        return false;
    }
    errs->count = 0;
    tt_status st = tt_preset_load(path, pr, errs);
    if (st != TT_OK) {
        if (errs->count > 0)
            snprintf(err, errlen, "%s%s", errs->message[0], errs->count > 1 ? " (and more errors)" : "");
        else snprintf(err, errlen, "%.900s: %s", path, tt_strerror(st));
        free(pr); free(errs);
        return false;
    }
    a->cur = a->ref = pr->scenario;
    a->meta = pr->meta;
    snprintf(a->preset_path, sizeof a->preset_path, "%s", path);
    a->preset_shipped = strncmp(path, shipped, strlen(shipped)) == 0 && shipped[0];
    app_set_name_from_path(a, path, NULL);
    char defaulted[512];
    tt_preset_defaulted_text(pr, defaulted, sizeof defaulted);
    if (defaulted[0]) snprintf(err, errlen, "built-in defaults used for: %s", defaulted);
    else err[0] = '\0';
    free(pr); free(errs);
    return true;
}

bool app_load(app_state *a, const char *ref)
{
    char err[1024];
    if (!app_load_into(a, ref, err, sizeof err)) {
        app_message(a, true, "load %s: %s", ref, err);
        return false;
    }
    app_recompute(a);
    if (err[0]) app_message(a, false, "loaded %s; %s", a->preset_name, err);
    else app_message(a, false, "loaded %s (%s)", a->preset_name, a->preset_path);
    return true;
}

void app_request_load(app_state *a, const char *ref)
{
    if (!app_modified(a)) { app_load(a, ref); return; }
    snprintf(a->pending_load, sizeof a->pending_load, "%s", ref);
    a->mode = APP_MODE_LOAD_ASK;
}

static void app_key_load_ask(app_state *a, int ch)
{
    a->mode = APP_MODE_NORMAL;
    if (ch == 'y' || ch == 'Y') app_load(a, a->pending_load);
    else app_message(a, false, "load cancelled; your changes are still here");
}

static void app_begin_saveas(app_state *a)
{
    a->mode = APP_MODE_SAVEAS;
    const char *suggest = a->preset_path[0] ? a->preset_name : "my-scenario";
    cmdline_begin("Save as (name or path): ", suggest, false, NULL);
}

void app_save(app_state *a)
{
    if (!a->preset_path[0] || a->preset_shipped) {
        app_begin_saveas(a);
        return;
    }
    char err[512];
    bool patched = false;
    tt_status st = tt_preset_save(a->preset_path, &a->cur, &a->meta, &patched, err, sizeof err);
    if (st != TT_OK) {
        app_message(a, true, "save %s failed: %s (nothing changed on disk)", a->preset_path, err);
        a->quit_after_save = false;
        return;
    }
    a->ref = a->cur;
    app_message(a, false, "saved %s%s", a->preset_path, patched ? " (comments and layout kept)" : "");
    if (a->quit_after_save) a->quit = true;
}

static bool name_ok(const char *s)
{
    if (!s[0] || s[0] == '.') return false;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '-' && *s != '_' && *s != '.') return false;
    return true;
}

bool app_save_as(app_state *a, const char *ref)
{
    char path[PATH_MAX], err[512];
    if (tt_preset_is_path(ref)) {
        snprintf(path, sizeof path, "%s", ref);
    } else {
        if (!name_ok(ref)) {
            app_message(a, true, "save as '%s': a preset name uses letters, digits, '-', '_' and '.' "
                        "(or give a path with '/')", ref);
            a->quit_after_save = false;
            return false;
        }
        if (!uipresets_make_user_dir(err, sizeof err)) {
            app_message(a, true, "save as %s: %s", ref, err);
            a->quit_after_save = false;
            return false;
        }
        char dir[PATH_MAX];
        uipresets_user_dir(dir, sizeof dir);
        if (strlen(dir) + strlen(ref) + 6 > sizeof path) {
            app_message(a, true, "save as: the path is too long");
            return false;
        }
        strcpy(path, dir);
        strcat(path, "/");
        strcat(path, ref);
        strcat(path, ".ini");
    }
    tt_preset_meta meta = a->meta;
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(meta.name, sizeof meta.name, "%.*s", (int)(strlen(base) > 4 ? strlen(base) - 4 : strlen(base)), base);
    tt_status st = tt_preset_save_as(path, &a->cur, &meta, err, sizeof err);
    if (st != TT_OK) {
        app_message(a, true, "save as %s failed: %s", path, err);
        a->quit_after_save = false;
        return false;
    }
    a->meta = meta;
    a->ref = a->cur;
    snprintf(a->preset_path, sizeof a->preset_path, "%s", path);
    a->preset_shipped = false;
    app_set_name_from_path(a, path, NULL);
    uipresets_scan(a);
    app_message(a, false, "saved %s", path);
    if (a->quit_after_save) a->quit = true;
    return true;
}

void app_open_load_list(app_state *a)
{
    uipresets_scan(a);
    a->preset_sel = 0;
    a->preset_top = 0;
    for (size_t i = 0; i < a->npresets; i++)
        if (strcmp(a->presets[i].path, a->preset_path) == 0) a->preset_sel = i;
    a->mode = APP_MODE_LOAD;
}

void app_request_quit(app_state *a)
{
    if (app_modified(a)) a->mode = APP_MODE_QUIT_ASK;
    else a->quit = true;
}

/* ---- the figure cache ---------------------------------------------------------- */

/* Points for the plot's width: one per column is as fine as the eye can
 * follow a braille curve. */
static size_t app_full_points(const app_state *a)
{
    size_t np = (size_t)(a->lay.plot.w > 0 ? a->lay.plot.w : 40);
    if (np > FIGURE_MAX_POINTS) np = FIGURE_MAX_POINTS;
    if (np < APP_COARSE_POINTS) np = APP_COARSE_POINTS;
    return np;
}

/* Rebuild the cached figure if the scenario, the plot or its size changed.
 * coarse: after a keystroke, build a quick 25-point figure so the redraw
 * stays within one frame even where the integrals are slow (pivot turns);
 * the main loop refines it to full resolution when no key is waiting. */
static void app_update_figure(app_state *a, bool coarse)
{
    if (a->eval_pending) app_result_now(a);
    if (a->view == PLOT_VIEW_TOPVIEW || a->lay.too_small) return;
    size_t full = app_full_points(a);
    bool same = a->fig_generation == a->generation && a->fig_view == (int)a->view;
    if (same && a->fig_points == full) return;
    if (same && coarse) return;          /* already have at least the coarse one */
    size_t np = coarse ? APP_COARSE_POINTS : full;
    figure_kind k = a->view == PLOT_VIEW_SLIP ? FIGURE_SLIP
                  : a->view == PLOT_VIEW_SINKAGE ? FIGURE_SINKAGE : FIGURE_TORQUE;
    /* with the result in hand: in predicted mode (E4) this skips the
     * equilibrium solve, so a figure costs what it costs in imposed mode */
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    a->fig_ok = a->result_ok && figure_build_with(k, &a->cur, &a->result, np, &a->fig) == TT_OK;
    app_fig_ms += elapsed_ms(&t0);
    a->fig_generation = a->generation;
    a->fig_view = (int)a->view;
    a->fig_points = np;
}

static bool app_figure_needs_refine(const app_state *a)
{
    return a->view != PLOT_VIEW_TOPVIEW && !a->lay.too_small && a->fig_view == (int)a->view &&
           a->fig_generation == a->generation && a->fig_points != app_full_points(a);
}

/* ---- keys per mode ------------------------------------------------------------- */

static bool is_bare_number(const char *s)
{
    char *end;
    while (isspace((unsigned char)*s)) s++;
    if (!*s) return false;
    strtod(s, &end);
    if (end == s) return false;
    while (isspace((unsigned char)*end)) end++;
    return *end == '\0';
}

static void app_begin_edit(app_state *a)
{
    const tt_param *p = fields_selected(&a->form);
    if (!p) return;
    a->editing = p;
    a->mode = APP_MODE_EDIT;
    char prompt[160];
    if (p->quantity == TT_Q_CHOICE) {
        tt_param_format(p, &a->cur, a->edit_prefill, sizeof a->edit_prefill);
        snprintf(prompt, sizeof prompt, "%s (Tab lists choices): ", p->label);
    } else {
        tt_param_format_number(p, tt_param_get(&a->cur, p), a->edit_prefill, sizeof a->edit_prefill);
        snprintf(prompt, sizeof prompt, "%s%s%s [%s]: ", p->label, p->symbol[0] ? " " : "", p->symbol,
                 p->unit && p->unit[0] ? p->unit : "-");
    }
    commands_set_edit_param(p);
    cmdline_begin(prompt, a->edit_prefill, false, commands_complete_value);
    if (!tt_param_is_active(&a->cur, p))
        app_message(a, false, "note: %s does not matter in the current mode", p->key);
}

static void app_finish_edit(app_state *a, const char *line)
{
    const tt_param *p = a->editing;
    a->mode = APP_MODE_NORMAL;
    a->editing = NULL;
    char text[1024];
    snprintf(text, sizeof text, "%s", line);
    char *t = text;
    while (isspace((unsigned char)*t)) t++;
    size_t n = strlen(t);
    while (n > 0 && isspace((unsigned char)t[n - 1])) t[--n] = '\0';
    if (!p || t[0] == '\0' || strcmp(t, a->edit_prefill) == 0) {
        app_message(a, false, "%s unchanged", p ? p->key : "value");
        return;
    }
    /* in a field a bare number means the unit shown next to it */
    char with_unit[1100];
    if (p->quantity != TT_Q_CHOICE && p->unit && p->unit[0] && is_bare_number(t)) {
        snprintf(with_unit, sizeof with_unit, "%s %s", t, p->unit);
        t = with_unit;
    }
    if (app_assign(a, p, t)) {
        char shown[96];
        tt_param_format(p, &a->cur, shown, sizeof shown);
        app_message(a, false, "%s = %s", p->key, shown);
    }
}

static void app_key_line(app_state *a, int ch)
{
    cmdline_state st = cmdline_feed(ui_input_window(), ch);
    if (st == CMDLINE_EDITING) return;
    app_mode was = a->mode;
    a->mode = APP_MODE_NORMAL;
    if (st == CMDLINE_CANCELLED) {
        if (was == APP_MODE_EDIT) app_message(a, false, "edit cancelled; %s unchanged", a->editing->key);
        else if (was == APP_MODE_SAVEAS) { app_message(a, false, "save cancelled"); a->quit_after_save = false; }
        else app_message(a, false, "%s", "");
        a->editing = NULL;
        return;
    }
    char line[1024];
    snprintf(line, sizeof line, "%s", cmdline_result());
    if (was == APP_MODE_EDIT) { a->mode = APP_MODE_EDIT; app_finish_edit(a, line); }
    else if (was == APP_MODE_SAVEAS) {
        char *s = line;
        while (isspace((unsigned char)*s)) s++;
        if (!*s) { app_message(a, false, "save cancelled"); a->quit_after_save = false; }
        else app_save_as(a, s);
    } else commands_execute(a, line);
}

static void app_key_help(app_state *a, int ch)
{
    switch (ch) {
    case 'j': case KEY_DOWN: case '\r': a->help_top++; break;
    case 'k': case KEY_UP: a->help_top--; break;
    case ' ': case KEY_NPAGE: a->help_top += LINES - 2; break;
    case 'b': case KEY_PPAGE: a->help_top -= LINES - 2; break;
    case 'g': case KEY_HOME: a->help_top = 0; break;
    case 'G': case KEY_END: a->help_top = 1 << 20; break;
    case 27: case 'q': case '?': case KEY_F(1): case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL; break;
    default: break;
    }
}

/* the field-check report (E6): like the help screen, plus sideways scrolling */
static void app_key_report(app_state *a, int ch)
{
    switch (ch) {
    case 'j': case KEY_DOWN: case '\r': a->report_top++; break;
    case 'k': case KEY_UP: a->report_top--; break;
    case ' ': case KEY_NPAGE: a->report_top += LINES - 2; break;
    case 'b': case KEY_PPAGE: a->report_top -= LINES - 2; break;
    case 'g': case KEY_HOME: a->report_top = 0; a->report_left = 0; break;
    case 'G': case KEY_END: a->report_top = 1 << 20; break;
    case 'l': case KEY_RIGHT: a->report_left += 8; break;
    case 'p': case KEY_F(4):
        if (a->fc_fig_ok) a->report_plot = !a->report_plot;
        break;
    case 'h': case KEY_LEFT: a->report_left = a->report_left > 8 ? a->report_left - 8 : 0; break;
    case 27: case 'q': case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL;
        app_message(a, false, "field check closed; :fieldcheck shows it again");
        break;
    default: break;
    }
}

void app_show_report(app_state *a, const char *title, char *text, size_t len)
{
    free(a->report);
    a->report = text;
    a->report_len = len;
    snprintf(a->report_title, sizeof a->report_title, "%s", title);
    a->report_top = a->report_left = 0;
    a->report_plot = false;
    a->mode = APP_MODE_REPORT;
}

static void app_key_load(app_state *a, int ch)
{
    switch (ch) {
    case 'j': case KEY_DOWN: case '\t':
        if (a->preset_sel + 1 < a->npresets) a->preset_sel++;
        break;
    case 'k': case KEY_UP: case KEY_BTAB:
        if (a->preset_sel > 0) a->preset_sel--;
        break;
    case '\r': case '\n': case KEY_ENTER:
        a->mode = APP_MODE_NORMAL;
        if (a->preset_sel < a->npresets) {
            char path[PATH_MAX];
            snprintf(path, sizeof path, "%s", a->presets[a->preset_sel].path);
            app_request_load(a, path);
        }
        break;
    case 27: case 'q': case KEY_F(3): case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL; break;
    default: break;
    }
}

static void app_key_quit_ask(app_state *a, int ch)
{
    switch (ch) {
    case 'y': case 'Y':
        a->mode = APP_MODE_NORMAL;
        a->quit_after_save = true;
        app_save(a);
        break;
    case 'n': case 'N':
        a->quit = true;
        break;
    case 'c': case 'C': case 27: case 'q':
        a->mode = APP_MODE_NORMAL;
        app_message(a, false, "quit cancelled");
        break;
    default:
        break;   /* Ctrl-C and others: keep asking */
    }
}

static void app_key_normal(app_state *a, int ch)
{
    if (a->lay.too_small) {   /* only quitting makes sense now */
        key_action q = keys_lookup(ch);
        if (q == KEY_ACT_QUIT || q == KEY_ACT_INTERRUPT) app_request_quit(a);
        return;
    }
    a->status_error = false;
    switch (keys_lookup(ch)) {
    case KEY_ACT_PREV_FIELD: fields_move(&a->form, -1); a->status[0] = '\0'; break;
    case KEY_ACT_NEXT_FIELD: fields_move(&a->form, 1); a->status[0] = '\0'; break;
    case KEY_ACT_STEP_UP: app_step(a, 1, false); break;
    case KEY_ACT_STEP_DOWN: app_step(a, -1, false); break;
    case KEY_ACT_COARSE_UP: app_step(a, 1, true); break;
    case KEY_ACT_COARSE_DOWN: app_step(a, -1, true); break;
    case KEY_ACT_EDIT: app_begin_edit(a); break;
    case KEY_ACT_RESET_FIELD: {
        const tt_param *p = fields_selected(&a->form);
        if (p) app_set_value(a, p, tt_param_get(&a->ref, p));
        break;
    }
    case KEY_ACT_PLOT_NEXT:
        a->view = (plot_view)(((int)a->view + 1) % PLOT_VIEW_COUNT);
        app_message(a, false, "plot: %s", plot_view_name(a->view));
        break;
    case KEY_ACT_PLOT_PREV:
        a->view = (plot_view)(((int)a->view + PLOT_VIEW_COUNT - 1) % PLOT_VIEW_COUNT);
        app_message(a, false, "plot: %s", plot_view_name(a->view));
        break;
    case KEY_ACT_COMMAND:
        a->mode = APP_MODE_COMMAND;
        cmdline_begin(":", NULL, true, commands_complete);
        break;
    case KEY_ACT_HELP: a->mode = APP_MODE_HELP; a->help_top = 0; break;
    case KEY_ACT_SAVE: app_save(a); break;
    case KEY_ACT_LOAD: app_open_load_list(a); break;
    case KEY_ACT_MODE: commands_execute(a, "mode"); break;
    case KEY_ACT_REDRAW: clearok(curscr, TRUE); break;
    case KEY_ACT_QUIT: case KEY_ACT_INTERRUPT: app_request_quit(a); break;
    case KEY_ACT_NONE: case KEY_ACT_COUNT: break;
    }
}

static void app_handle_key(app_state *a, int ch)
{
    if (ch == KEY_RESIZE) {
        ui_rebuild(a);
        return;
    }
    switch (a->mode) {
    case APP_MODE_EDIT: case APP_MODE_COMMAND: case APP_MODE_SAVEAS:
        if (ch == CTRL_KEY('c')) {   /* Ctrl-C while typing: drop the line, not the scenario */
            cmdline_cancel();
            app_key_line(a, 27);
            return;
        }
        app_key_line(a, ch);
        break;
    case APP_MODE_HELP: app_key_help(a, ch); break;
    case APP_MODE_LOAD: app_key_load(a, ch); break;
    case APP_MODE_QUIT_ASK: app_key_quit_ask(a, ch); break;
    case APP_MODE_LOAD_ASK: app_key_load_ask(a, ch); break;
    case APP_MODE_REPORT: app_key_report(a, ch); break;
    case APP_MODE_NORMAL: app_key_normal(a, ch); break;
    }
}

/* ---- run ------------------------------------------------------------------------ */

static double elapsed_ms(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) * 1e3 + (double)(t1.tv_nsec - t0->tv_nsec) / 1e6;
}

int tui_app_run(const char *preset)
{
    app_state *a = calloc(1, sizeof *a);
    if (!a) { fprintf(stderr, "trackturn: out of memory\n"); return EX_OSERR; }
    tt_scenario_default(&a->cur);
    a->ref = a->cur;
    snprintf(a->preset_name, sizeof a->preset_name, "default");
    snprintf(a->meta.name, sizeof a->meta.name, "default");
    a->fig_view = -1;
    a->view = PLOT_VIEW_SLIP;
    fields_init(&a->form);
    char note[1024] = "";
    /* load before curses starts, so a bad preset is an ordinary error message */
    if (preset && !app_load_into(a, preset, note, sizeof note)) {
        fprintf(stderr, "trackturn: %s\n", note);
        free(a);
        return tt_preset_is_path(preset) ? EX_NOINPUT : EX_DATAERR;
    }
    app_recompute(a);
    if (note[0]) app_message(a, false, "%s", note);
    else app_message(a, false, "%s: Enter edits, +/- steps, p plots, F1 help",
                     preset ? a->preset_name : "built-in default scenario");

    int rc = term_start(&a->caps);
    if (rc != 0) { free(a); return rc; }
    ui_init(&a->caps);
    char hist[PATH_MAX];
    cmdline_init(uipresets_history_path(hist, sizeof hist) ? hist : NULL);
    commands_set_app(a);
    uipresets_scan(a);

    FILE *timing = NULL;
    const char *tpath = getenv("TRACKTURN_TIMING");
    if (tpath && tpath[0]) timing = fopen(tpath, "a");

    ui_rebuild(a);
    app_update_figure(a, false);
    ui_paint(a);
    int exit_code = 0;
    while (!a->quit) {
        WINDOW *in = ui_input_window();
        bool refine = app_figure_needs_refine(a);
        wtimeout(in, refine ? 0 : 250);   /* wake up to notice signals */
        int ch = wgetch(in);
        struct timespec t0;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        int sig = term_take_terminate();
        if (sig) { exit_code = 128 + sig; break; }
        if (term_take_interrupt()) ch = CTRL_KEY('c');   /* kill -INT: a quit request too */
        if (ch == ERR) {
            if (refine) {   /* idle: bring the plot to full resolution */
                app_update_figure(a, false);
                ui_paint(a);
            }
            continue;
        }
        app_eval_ms = app_fig_ms = 0;
        app_defer = true;
        app_handle_key(a, ch);
        app_defer = false;
        if (a->quit) break;
        if (a->eval_pending) {
            /* keys typed ahead first: one solve for all of them */
            wtimeout(in, 0);
            int next = wgetch(in);
            if (next != ERR) { ungetch(next); continue; }
            app_result_now(a);
        }
        app_update_figure(a, true);
        ui_paint(a);
        if (timing) {
            fprintf(timing, "key_ms=%.3f eval_ms=%.3f fig_ms=%.3f\n", elapsed_ms(&t0), app_eval_ms,
                    app_fig_ms);
            fflush(timing);
        }
    }
    if (timing) fclose(timing);
    cmdline_shutdown();
    ui_destroy();
    term_stop();
    uimeasure_clear(&a->measured);
    free(a->report);
    free(a);
    return exit_code;
}
