/* app.c — the interactive calculator's main loop (app.h): a key in, the
 * action of the current mode, then what its reaction asks for: the line
 * editor started, the results recomputed, the figure rebuilt, one paint.
 * After a change the plot is first drawn from a coarse sweep and refined
 * to one point per column as soon as no key is waiting; then, still only
 * while no key is waiting, the sensitivities, the Monte Carlo of the inputs'
 * spreads and the slip band are computed in slices of ANALYSIS_SLICE_MS
 * (analysis.h), each followed by a repaint.
 *
 * TRACKTURN_TIMING=FILE: for benchmarks (tests/bench), append one line
 * "key_ms=<ms>" per handled key to FILE, measured from the moment the key
 * was read to the end of doupdate (recompute and redraw included). */
#include "app.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>
#include <time.h>
#include <curses.h>   /* key codes only: the painters (ui*.c) make the curses calls */

#include "actions.h"
#include "cmdline.h"
#include "commands.h"
#include "exits.h"
#include "keys.h"
#include "state.h"
#include "term.h"
#include "ui.h"

#define CTRL_KEY(c) ((c) & 0x1f)
#define ANALYSIS_SLICE_MS 4.0   /* idle work between two looks at the keyboard */

/* ---- keys per mode ------------------------------------------------------------- */

/* A line of the line editor was accepted or cancelled. */
static app_reaction key_line(app_state *a, int ch)
{
    cmdline_state st = cmdline_feed(ui_input_window(), ch);
    if (st == CMDLINE_EDITING) return APP_REACT_NONE;
    app_mode was = a->mode;
    a->mode = a->line_return;
    if (st == CMDLINE_CANCELLED) {
        if (was == APP_MODE_EDIT) state_message(a, false, "edit cancelled; %s unchanged", a->editing->key);
        else if (was == APP_MODE_SAVEAS) { state_message(a, false, "save cancelled"); a->quit_after_save = false; }
        else state_message(a, false, "%s", "");
        a->editing = NULL;
        return APP_REACT_NONE;
    }
    char line[1024];
    snprintf(line, sizeof line, "%s", cmdline_result());
    if (was == APP_MODE_EDIT) {
        a->mode = APP_MODE_EDIT;
        return actions_finish_edit(a, line);
    }
    if (was == APP_MODE_SAVEAS) {
        char *s = line;
        while (isspace((unsigned char)*s)) s++;
        char path[PATH_MAX], err[512];
        if (*s && paths_expand_user(s, path, sizeof path, err, sizeof err) != TT_OK) {
            state_message(a, true, "save as %s", err);
            a->quit_after_save = false;
            return APP_REACT_NONE;
        }
        if (*s) return actions_save_as(a, path);
        state_message(a, false, "save cancelled");
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    app_reaction r = commands_execute(a, line);
    a->report_status = a->mode == APP_MODE_REPORT;   /* what the command did, shown over the report */
    return r;
}

static app_reaction key_help(app_state *a, int ch)
{
    int page = a->lay.lines - 2;
    switch (ch) {
    case 'j': case KEY_DOWN: case '\r': a->help_top++; break;
    case 'k': case KEY_UP: a->help_top--; break;
    case ' ': case KEY_NPAGE: a->help_top += page; break;
    case 'b': case KEY_PPAGE: a->help_top -= page; break;
    case 'g': case KEY_HOME: a->help_top = 0; break;
    case 'G': case KEY_END: a->help_top = 1 << 20; break;
    case 27: case 'q': case '?': case KEY_F(1): case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL; break;
    default: break;
    }
    return APP_REACT_NONE;
}

/* the field-check report (E6): like the help screen, plus sideways scrolling */
static app_reaction key_report(app_state *a, int ch)
{
    int page = a->lay.lines - 2;
    a->report_status = false;
    switch (ch) {
    case 'j': case KEY_DOWN: case '\r': a->report_top++; break;
    case 'k': case KEY_UP: a->report_top--; break;
    case ' ': case KEY_NPAGE: a->report_top += page; break;
    case 'b': case KEY_PPAGE: a->report_top -= page; break;
    case 'g': case KEY_HOME: a->report_top = 0; a->report_left = 0; break;
    case 'G': case KEY_END: a->report_top = 1 << 20; break;
    case 'l': case KEY_RIGHT: a->report_left += 8; break;
    case 'p': case KEY_F(4):
        if (a->fc_fig_ok && a->report_kind == APP_REPORT_FIELDCHECK) a->report_plot = !a->report_plot;
        break;
    case 'h': case KEY_LEFT: a->report_left = a->report_left > 8 ? a->report_left - 8 : 0; break;
    case ':': return actions_begin_command(a);   /* :export FILE writes the field-check figure */
    case 27: case 'q': case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL;
        if (a->report_kind == APP_REPORT_FIELDCHECK)
            state_message(a, false, "field check closed; :fieldcheck shows it again");
        else
            state_message(a, false, "%s", "");
        break;
    default: break;
    }
    return APP_REACT_NONE;
}

static app_reaction key_load(app_state *a, int ch)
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
            return actions_request_load(a, path);
        }
        break;
    case 27: case 'q': case KEY_F(3): case KEY_F(10): case CTRL_KEY('c'):
        a->mode = APP_MODE_NORMAL; break;
    default: break;
    }
    return APP_REACT_NONE;
}

static app_reaction key_normal(app_state *a, int ch)
{
    keys_action act = keys_lookup(ch);
    if (a->lay.too_small)   /* only quitting makes sense now */
        return act == KEYS_ACT_QUIT || act == KEYS_ACT_INTERRUPT ? actions_request_quit(a) : APP_REACT_NONE;
    a->status_error = false;
    switch (act) {
    case KEYS_ACT_PREV_FIELD: fields_move(&a->form, -1); a->status[0] = '\0'; break;
    case KEYS_ACT_NEXT_FIELD: fields_move(&a->form, 1); a->status[0] = '\0'; break;
    case KEYS_ACT_STEP_UP: return actions_step(a, 1, false);
    case KEYS_ACT_STEP_DOWN: return actions_step(a, -1, false);
    case KEYS_ACT_COARSE_UP: return actions_step(a, 1, true);
    case KEYS_ACT_COARSE_DOWN: return actions_step(a, -1, true);
    case KEYS_ACT_EDIT: return actions_begin_edit(a);
    case KEYS_ACT_RESET_FIELD: return actions_reset_field(a);
    case KEYS_ACT_PLOT_NEXT: return actions_plot_step(a, 1);
    case KEYS_ACT_PLOT_PREV: return actions_plot_step(a, -1);
    case KEYS_ACT_FULL_PLOT: return actions_full_plot(a);
    case KEYS_ACT_COMMAND: return actions_begin_command(a);
    case KEYS_ACT_HELP: a->mode = APP_MODE_HELP; a->help_top = 0; break;
    case KEYS_ACT_SAVE: return actions_save(a);
    case KEYS_ACT_LOAD: return actions_open_load_list(a);
    case KEYS_ACT_MODE: return commands_execute(a, "mode");
    case KEYS_ACT_UNDO: return actions_undo(a);
    case KEYS_ACT_REDO: return actions_redo(a);
    case KEYS_ACT_BASELINE: return actions_baseline_pin(a);
    case KEYS_ACT_EXPLAIN: return a->explain_open ? actions_explain_close(a) : actions_explain(a, NULL);
    case KEYS_ACT_MESSAGES: return commands_execute(a, "messages");
    case KEYS_ACT_REDRAW: return APP_REACT_REDRAW_ALL;
    case KEYS_ACT_QUIT: case KEYS_ACT_INTERRUPT: return actions_request_quit(a);
    case KEYS_ACT_NONE: case KEYS_ACT_COUNT: break;
    }
    return APP_REACT_NONE;
}

/* The explain page over the panels: it scrolls and steps through the
 * results; every other key does what it does on the main screen (+/-
 * step the selected field, Tab selects another, : commands), and the page
 * follows the scenario. */
static app_reaction key_explain(app_state *a, int ch)
{
    int page = a->lay.lines - 7;
    switch (ch) {
    case 'j': case KEY_DOWN: a->explain_top++; return APP_REACT_NONE;
    case 'k': case KEY_UP: a->explain_top--; return APP_REACT_NONE;
    case ' ': case KEY_NPAGE: a->explain_top += page; return APP_REACT_NONE;
    case KEY_PPAGE: a->explain_top -= page; return APP_REACT_NONE;
    case 'g': case KEY_HOME: a->explain_top = 0; a->explain_left = 0; return APP_REACT_NONE;
    case 'G': case KEY_END: a->explain_top = 1 << 20; return APP_REACT_NONE;
    case 'l': case KEY_RIGHT: a->explain_left += 8; return APP_REACT_NONE;
    case 'h': case KEY_LEFT: a->explain_left = a->explain_left > 8 ? a->explain_left - 8 : 0; return APP_REACT_NONE;
    case 'n': return actions_explain_step(a, 1);
    case 'N': return actions_explain_step(a, -1);
    case 27: case 'q': return actions_explain_close(a);
    default: return key_normal(a, ch);
    }
}

static app_reaction handle_key(app_state *a, int ch)
{
    if (ch == KEY_RESIZE) {
        ui_rebuild(a);
        return APP_REACT_NONE;
    }
    switch (a->mode) {
    case APP_MODE_EDIT: case APP_MODE_COMMAND: case APP_MODE_SAVEAS:
        if (ch == CTRL_KEY('c')) {   /* Ctrl-C while typing: drop the line, not the scenario */
            cmdline_cancel();
            return key_line(a, 27);
        }
        return key_line(a, ch);
    case APP_MODE_HELP: return key_help(a, ch);
    case APP_MODE_LOAD: return key_load(a, ch);
    case APP_MODE_ASK: return actions_answer(a, ch);
    case APP_MODE_REPORT: return key_report(a, ch);
    case APP_MODE_NORMAL: return a->explain_open && !a->lay.too_small ? key_explain(a, ch) : key_normal(a, ch);
    }
    return APP_REACT_NONE;
}

/* The line editor an action asked for (APP_REACT_LINE). */
static void begin_line(app_state *a)
{
    const app_line *l = &a->line;
    const char *prefill = l->prefill[0] ? l->prefill : NULL;
    switch (l->complete) {
    case APP_COMPLETE_COMMAND: cmdline_begin(l->prompt, prefill, l->history, commands_candidates, a); break;
    case APP_COMPLETE_VALUE:
        cmdline_begin(l->prompt, prefill, l->history, commands_value_candidates, a->editing);
        break;
    case APP_COMPLETE_FILES: cmdline_begin(l->prompt, prefill, l->history, NULL, NULL); break;
    }
}

/* ---- run ------------------------------------------------------------------------ */

static double elapsed_ms(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) * 1e3 + (double)(t1.tv_nsec - t0->tv_nsec) / 1e6;
}

/* What the cancel callback keeps between its calls. */
typedef struct {
    app_state *a;
    struct timespec last_poll;   /* keys are looked at no more than every 10 ms of work */
    double busy_shown_s;         /* a->busy_s when the status line last showed it */
} cancel_ctx;

#define BUSY_AFTER_S 1.0    /* long work says so once it has taken this long */

/* The cancel callback of every solve (state.h): a signal or a key waiting
 * stops it, so q, Ctrl-C and SIGTERM are answered at once however slow the
 * point. Long work of a command (a->busy) shows on the status line what it
 * is and how long it has taken, every quarter of a second. */
static bool cancel_on_input(void *ctx)
{
    cancel_ctx *c = ctx;
    if (term_signal_pending()) return true;
    if (elapsed_ms(&c->last_poll) < 10.0) return false;
    clock_gettime(CLOCK_MONOTONIC, &c->last_poll);
    app_state *a = c->a;
    if (a->busy[0]) {
        a->busy_s = elapsed_ms(&a->busy_since) / 1e3;
        if (a->busy_s < c->busy_shown_s) c->busy_shown_s = 0.0;   /* new work */
        if (a->busy_s >= BUSY_AFTER_S && a->busy_s - c->busy_shown_s >= 0.25) {
            c->busy_shown_s = a->busy_s;
            ui_paint_busy(a);
        }
    }
    return ui_key_waiting();
}

int app_run(const char *preset)
{
    app_state *a = malloc(sizeof *a);
    if (!a) { fprintf(stderr, "trackturn: out of memory\n"); return EX_OSERR; }
    state_init(a);
    char note[1024] = "";
    /* load before curses starts, so a bad preset is an ordinary error message */
    tt_status loaded = preset ? actions_load_into(a, preset, note, sizeof note) : TT_OK;
    if (loaded != TT_OK) {
        fprintf(stderr, "trackturn: %s\n", note);
        free(a);
        return exits_of_status(loaded, EXITS_READING);   /* as batch mode would end */
    }
    state_evaluate(a);
    if (note[0]) state_message(a, false, "%s", note);
    else state_message(a, false, "%s: Enter edits, +/- steps, p plots, F1 help",
                       preset ? a->preset_name : "built-in default scenario");

    int rc = term_start(&a->caps);
    if (rc != 0) { state_free(a); free(a); return rc; }
    ui_init(&a->caps);
    cancel_ctx cancel = { .a = a };
    a->cancel = cancel_on_input;   /* from now on a solve can be interrupted */
    a->cancel_ctx = &cancel;
    char hist[PATH_MAX];
    cmdline_init(paths_state_file("history", hist, sizeof hist) == TT_OK ? hist : NULL);
    a->npresets = paths_list_presets(a->presets, APP_MAX_PRESETS);

    FILE *timing = NULL;
    const char *tpath = getenv("TRACKTURN_TIMING");
    if (tpath && tpath[0]) timing = fopen(tpath, "a");

    actions_recover(a);   /* runs and changes that an ended session could not save */
    char kept[PATH_MAX] = "";
    ui_rebuild(a);
    state_update_figure(a, false);
    state_update_field(a);
    ui_paint(a);
    int exit_code = 0;
    for (;;) {
        bool refine = !a->explain_open && state_figure_needs_refine(a);   /* the page hides the plot */
        bool analyse = !refine && a->mode == APP_MODE_NORMAL && state_analysis_pending(a);
        int ch = ui_read_key(refine || analyse ? 0 : 250);   /* wake up to notice signals */
        struct timespec t0;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        int sig = term_take_terminate();
        if (sig) {   /* no question can be asked now: keep what would be lost */
            exit_code = 128 + sig;
            actions_keep_on_signal(a, kept, sizeof kept);
            break;
        }
        if (term_take_interrupt()) ch = CTRL_KEY('c');   /* kill -INT: a quit request too */
        if (ch == ERR) {
            if (refine) {   /* idle: bring the plot to full resolution */
                state_update_figure(a, false);
                ui_paint(a);
            } else if (analyse && state_analysis_step(a, ANALYSIS_SLICE_MS)) {
                ui_paint(a);
            }
            continue;
        }
        a->eval_ms = a->fig_ms = 0;
        app_reaction r = handle_key(a, ch);
        if (r & APP_REACT_QUIT) break;
        if (r & APP_REACT_LAYOUT) ui_rebuild(a);
        if (r & APP_REACT_LINE) begin_line(a);
        if (r & APP_REACT_REDRAW_ALL) ui_redraw_all();
        if (a->eval_pending) {
            /* stale results: APP_REACT_RECOMPUTE, from this key or one typed
             * ahead. Predicted kinematics (E4) cost a few ms of equilibrium
             * solve: keys typed ahead first, then one solve for all of them
             * (holding '+' solves once, not once per repeat) */
            if (a->cur.model.kinematics == TT_KIN_PREDICTED && ui_key_waiting()) continue;
            state_evaluate(a);
        }
        if (a->explain_open) state_update_explain(a);
        else state_update_figure(a, true);
        state_update_field(a);
        ui_paint(a);
        if (timing) {
            fprintf(timing, "key_ms=%.3f eval_ms=%.3f fig_ms=%.3f\n", elapsed_ms(&t0), a->eval_ms,
                    a->fig_ms);
            fflush(timing);
        }
    }
    if (timing) fclose(timing);
    cmdline_shutdown();
    ui_destroy();
    term_stop();
    if (kept[0])
        fprintf(stderr, "trackturn: ended by a signal; the unsaved changes are kept in %s\n", kept);
    if (a->runs_unsaved && a->measured.n > 0 && a->runs_journal[0])
        fprintf(stderr, "trackturn: %zu unsaved measured run%s kept in %s; the next start takes %s back\n",
                a->measured.n, a->measured.n == 1 ? " is" : "s are", a->runs_journal,
                a->measured.n == 1 ? "it" : "them");
    state_free(a);
    free(a);
    return exit_code;
}
