/* commands.c — ':' commands and their completion words (commands.h). */
#include "commands.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "actions.h"
#include "explain.h"
#include "fieldcheck.h"
#include "fieldcheck_report.h"
#include "figure.h"
#include "export.h"
#include "paths.h"
#include "textw.h"
#include "measure.h"

static app_reaction cmd_set(app_state *a, char *args);
static app_reaction cmd_load(app_state *a, char *args);
static app_reaction cmd_save(app_state *a, char *args);
static app_reaction cmd_saveas(app_state *a, char *args);
static app_reaction cmd_mode(app_state *a, char *args);
static app_reaction cmd_plot(app_state *a, char *args);
static app_reaction cmd_export(app_state *a, char *args);
static app_reaction cmd_reset(app_state *a, char *args);
static app_reaction cmd_help(app_state *a, char *args);
static app_reaction cmd_quit(app_state *a, char *args);
static app_reaction cmd_quit_force(app_state *a, char *args);
static app_reaction cmd_measure(app_state *a, char *args);
static app_reaction cmd_fieldcheck(app_state *a, char *args);
static app_reaction cmd_sensitivity(app_state *a, char *args);
static app_reaction cmd_uncertain(app_state *a, char *args);
static app_reaction cmd_band(app_state *a, char *args);
static app_reaction cmd_undo(app_state *a, char *args);
static app_reaction cmd_redo(app_state *a, char *args);
static app_reaction cmd_baseline(app_state *a, char *args);
static app_reaction cmd_explain(app_state *a, char *args);
static app_reaction cmd_messages(app_state *a, char *args);

static const commands_entry commands_list[] = {
    { "set",    "set KEY=VALUE",   "e.g. :set soil.cohesion=12kPa (no unit: SI, not the shown unit)", cmd_set },
    { "load",   "load [NAME|PATH]", "load a preset, yours first (no name: the list)", cmd_load },
    { "save",   "save",            "save to the preset file (asks for a name if none)", cmd_save },
    { "saveas", "saveas NAME|PATH", "save as a new preset (your folder, or PATH; a bare file name gets .ini)", cmd_saveas },
    { "mode",   "mode [MODE]",     "brake, pivot, general, straight (none: next)", cmd_mode },
    { "plot",   "plot [KIND]",     "slip, sinkage, torque, top, pressure, sensitivity (none: next)", cmd_plot },
    { "plot",   "plot Z0=LIST",    "slip plot's sinkages: Z0=5cm,10cm,15cm (at most 5)", cmd_plot },
    { "plot",   "plot Z0=FROM:TO", "sinkage plot's range: :plot sinkage Z0=0cm:20cm", cmd_plot },
    { "plot",   "plot sigma=FROM:TO", "slip range: sigma=0.1:0.8; Z0=default etc. go back", cmd_plot },
    { "sensitivity", "sensitivity [RESULT]", "tornado of the inputs for RESULT (T_outer, M_inner, ...)", cmd_sensitivity },
    { "uncertain", "uncertain KEY=SD[,uniform]", "a spread of an input (0: none); Monte Carlo ± and band", cmd_uncertain },
    { "uncertain", "uncertain [off]", "list the spreads / remove them all", cmd_uncertain },
    { "band",   "band on|off",     "the 90 % band of the slip plot when inputs have spreads", cmd_band },
    { "export", "export FILE",     ".svg, .png (gnuplot); .csv/.json: results + curves", cmd_export },
    { "reset",  "reset [KEY]",     "back to the preset's values (all, or one key)", cmd_reset },
    { "measure", "measure T_o=T T_i=T", "[E6] add a measured run at the current point (no unit: N·m)", cmd_measure },
    { "measure", "measure list|clear", "[E6] show / forget the runs entered", cmd_measure },
    { "measure", "measure save FILE", "[E6] write the entered runs as field-check CSV", cmd_measure },
    { "fieldcheck", "fieldcheck [FILE]", "[E6] predicted vs measured, MAPE, calibration (no FILE: entered runs)", cmd_fieldcheck },
    { "undo",     "undo",            "undo the last change of the scenario (u)", cmd_undo },
    { "redo",     "redo",            "redo what was undone (Ctrl-R)", cmd_redo },
    { "baseline", "baseline",        "pin the current results; the panel shows the change (b)", cmd_baseline },
    { "baseline", "baseline PRESET", "pin a preset's results instead", cmd_baseline },
    { "baseline", "baseline off",    "no baseline", cmd_baseline },
    { "explain",  "explain [RESULT]", "derive MT_outer, Md_outer, T_outer, turning_radius ... (x)", cmd_explain },
    { "messages", "messages",        "the recent status messages in full (M)", cmd_messages },
    { "help",   "help",            "this help", cmd_help },
    { "quit",   "quit",            "quit (asks when there are unsaved changes)", cmd_quit },
    { "quit!",  "quit!",           "quit without saving", cmd_quit_force },
};
#define COMMANDS_N (sizeof commands_list / sizeof commands_list[0])

const commands_entry *commands_table(size_t *count)
{
    *count = COMMANDS_N;
    return commands_list;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s)) s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
    return s;
}

app_reaction commands_execute(app_state *a, const char *line)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", line);
    char *s = trim(buf);
    if (s[0] == ':') s = trim(s + 1);
    if (s[0] == '\0') return APP_REACT_NONE;
    char *args = s;
    while (*args && !isspace((unsigned char)*args)) args++;
    if (*args) *args++ = '\0';
    args = trim(args);
    /* unique prefixes work too (":q", ":w" as in vi are aliases) */
    if (strcmp(s, "q") == 0) s = (char *)"quit";
    else if (strcmp(s, "q!") == 0) s = (char *)"quit!";
    else if (strcmp(s, "w") == 0) s = (char *)"save";
    else if (strcmp(s, "e") == 0) s = (char *)"load";
    size_t match = COMMANDS_N, nmatch = 0;
    for (size_t i = 0; i < COMMANDS_N; i++) {
        if (i > 0 && strcmp(commands_list[i].name, commands_list[i - 1].name) == 0) continue;
        if (strcmp(commands_list[i].name, s) == 0) { match = i; nmatch = 1; break; }
        if (strncmp(commands_list[i].name, s, strlen(s)) == 0) { match = i; nmatch++; }
    }
    if (nmatch != 1) {
        char names[256] = "";
        for (size_t i = 0; i < COMMANDS_N; i++) {
            if (i > 0 && strcmp(commands_list[i].name, commands_list[i - 1].name) == 0) continue;
            size_t used = strlen(names);
            snprintf(names + used, sizeof names - used, "%s%s", used ? " " : "", commands_list[i].name);
        }
        state_message(a, true, "%s command ':%s'; commands: %s (Tab completes)",
                      nmatch ? "ambiguous" : "unknown", s, names);
        return APP_REACT_NONE;
    }
    return commands_list[match].exec(a, args);
}

static app_reaction cmd_set(app_state *a, char *args)
{
    char *eq = strchr(args, '=');
    if (eq == NULL) {
        state_message(a, true, ":set needs KEY=VALUE, e.g. :set soil.cohesion=12kPa");
        return APP_REACT_NONE;
    }
    *eq = '\0';
    char *key = trim(args), *value = trim(eq + 1);
    const tt_param *p = tt_param_find(key);
    if (p == NULL) {
        state_message(a, true, ":set: unknown parameter '%s' (Tab completes the keys)", key);
        return APP_REACT_NONE;
    }
    app_reaction r = actions_assign(a, p, value);
    if (r & APP_REACT_RECOMPUTE) {
        fields_select(&a->form, p);
        char note[256];
        actions_say_value(a, p, commands_bare_number_note(p, value, note, sizeof note) ? note : NULL);
    }
    return r;
}

bool commands_bare_number_note(const tt_param *p, const char *value, char *buf, size_t len)
{
    /* the one note of core/units.c, as --set, presets and field-check files give it */
    return p->quantity != TT_Q_CHOICE && tt_units_bare_number_note(p->quantity, p->unit, value, buf, len);
}

/* A file argument with ~ and ~user expanded, as a shell would; false
 * (with the reason on the status line) when it cannot be. */
static bool file_arg(app_state *a, const char *cmd, const char *args, char *out, size_t len)
{
    char err[512];
    if (paths_expand_user(args, out, len, err, sizeof err) == TT_OK) return true;
    state_message(a, true, ":%s %s", cmd, err);
    return false;
}

static app_reaction cmd_load(app_state *a, char *args)
{
    if (args[0] == '\0') return actions_open_load_list(a);
    char path[PATH_MAX];
    return file_arg(a, "load", args, path, sizeof path) ? actions_request_load(a, path) : APP_REACT_NONE;
}

static app_reaction cmd_save(app_state *a, char *args)
{
    char path[PATH_MAX];
    if (args[0] != '\0')
        return file_arg(a, "save", args, path, sizeof path) ? actions_save_as(a, path) : APP_REACT_NONE;
    return actions_save(a);
}

static app_reaction cmd_saveas(app_state *a, char *args)
{
    if (args[0] == '\0') {
        state_message(a, true, ":saveas needs a preset name or a path, e.g. :saveas my-field-run");
        return APP_REACT_NONE;
    }
    char path[PATH_MAX];
    return file_arg(a, "saveas", args, path, sizeof path) ? actions_save_as(a, path) : APP_REACT_NONE;
}

static app_reaction cmd_mode(app_state *a, char *args)
{
    const tt_param *p = tt_param_find("turn.mode");
    if (args[0] == '\0') {
        int n = 0;
        while (p->choices[n]) n++;
        int next = ((int)tt_param_get(&a->cur, p) + 1) % n;
        args = (char *)p->choices[next];
    }
    app_reaction r = actions_assign(a, p, args);
    if (r & APP_REACT_RECOMPUTE) state_message(a, false, "turning mode: %s", args);
    return r;
}

static app_reaction cmd_plot(app_state *a, char *args)
{
    if (args[0] == '\0') return actions_plot_step(a, 1);
    app_view v;
    if (state_view_parse(args, &v) && (v == APP_VIEW_SENSITIVITY || v == APP_VIEW_PRESSURE))
        return actions_plot_show(a, v);        /* the tornado, the pressure: views, not figures with options */
    return actions_plot_spec(a, args);
}

static app_reaction cmd_export(app_state *a, char *args)
{
    if (args[0] == '\0') {
        state_message(a, true, ":export needs a file name: .svg, .png (drawn by gnuplot), .csv or .json, "
                      "e.g. :export fig8.svg");
        return APP_REACT_NONE;
    }
    if (a->view == APP_VIEW_SENSITIVITY) {
        state_message(a, true, ":export: the sensitivity view is not a figure to export; --sensitivity "
                      "in batch mode writes its table (CSV, JSON)");
        return APP_REACT_NONE;
    }
    if (a->view == APP_VIEW_PRESSURE) {
        state_message(a, true, ":export: the pressure view is drawn on the terminal only; the top view of "
                      "the shear stress (:plot top) exports");
        return APP_REACT_NONE;
    }
    char path[PATH_MAX], err[1024] = "";
    export_format fmt;
    if (paths_expand_user(args, path, sizeof path, err, sizeof err) != TT_OK ||
        !export_format_of(path, &fmt, err, sizeof err)) {
        state_message(a, true, ":export %s", err);
        return APP_REACT_NONE;
    }
    static const char *const what[] = { "SVG", "PNG", "CSV: the results, then the ", "JSON: the results and the " };
    char how[64];
    if (a->mode == APP_MODE_REPORT && a->report_kind == APP_REPORT_FIELDCHECK) {
        /* typed over the field-check report: its predicted-against-measured figure (E6) */
        if (!a->fc_fig_ok) {
            state_message(a, true, ":export: the field check has no figure (no run could be predicted)");
            return APP_REACT_NONE;
        }
        export_plot plot = { .scenario = &a->cur, .scenario_name = a->preset_name, .result = &a->result,
                             .fig = &a->fc_fig };
        tt_status st = export_write(path, &plot, err, sizeof err);
        snprintf(how, sizeof how, "%s%s", what[fmt], fmt == EXPORT_CSV || fmt == EXPORT_JSON ? "runs" : "");
        if (st != TT_OK) state_message(a, true, ":export %s: %s", args, err[0] ? err : tt_strerror(st));
        else state_message(a, false, "exported the field-check figure (E6) to %s (%s)", path, how);
        return APP_REACT_NONE;
    }
    state_evaluate(a);
    if (!a->result_ok) {
        state_message(a, true, ":export: no plot to export (%s)", a->result_error);
        return APP_REACT_NONE;
    }
    /* the figure at the exports' resolution, with the plot's own options */
    figure *fig = NULL;
    if (a->view != APP_VIEW_TOPVIEW) {
        fig = malloc(sizeof *fig);
        if (!fig) { state_message(a, true, ":export: out of memory"); return APP_REACT_NONE; }
        if (figure_build_with(state_view_kind(a->view), &a->cur, &a->result, &a->plot_opts, FIGURE_MAX_POINTS,
                              fig) != TT_OK) {
            free(fig);
            state_message(a, true, ":export: this scenario gives no %s plot to export", state_view_name(a->view));
            return APP_REACT_NONE;
        }
    }
    export_plot plot = { .scenario = &a->cur, .scenario_name = a->preset_name, .result = &a->result, .fig = fig };
    tt_status st = export_write(path, &plot, err, sizeof err);
    free(fig);
    bool top = a->view == APP_VIEW_TOPVIEW;
    char kind[64];
    if (top) snprintf(kind, sizeof kind, "top view");
    else snprintf(kind, sizeof kind, "%s plot", state_view_name(a->view));
    snprintf(how, sizeof how, "%s%s", what[fmt], fmt == EXPORT_CSV || fmt == EXPORT_JSON ? (top ? "stress field" : "curves") : "");
    if (st != TT_OK) state_message(a, true, ":export %s: %s", args, err[0] ? err : tt_strerror(st));
    else state_message(a, false, "exported the %s to %s (%s)", kind, path, how);
    return APP_REACT_NONE;
}

static app_reaction cmd_reset(app_state *a, char *args)
{
    if (args[0] == '\0') return actions_reset_all(a);
    const tt_param *p = tt_param_find(args);
    if (p == NULL) {
        state_message(a, true, ":reset: unknown parameter '%s'", args);
        return APP_REACT_NONE;
    }
    return actions_set_value(a, p, tt_param_get(&a->ref, p));
}

static app_reaction cmd_help(app_state *a, char *args)
{
    (void)args;
    a->mode = APP_MODE_HELP;
    a->help_top = 0;
    return APP_REACT_NONE;
}

static app_reaction cmd_quit(app_state *a, char *args) { (void)args; return actions_request_quit(a); }
static app_reaction cmd_quit_force(app_state *a, char *args) { (void)args; (void)a; return APP_REACT_QUIT; }

/* ---- extension E6: measured runs and the field check ------------------- */

static void measure_describe(const measure_run *r, char *buf, size_t len)
{
    static const char *const modes[] = { "brake", "pivot", "general" };
    char z[32], extra[64] = "";
    snprintf(z, sizeof z, "%.3g cm", 100 * r->sinkage);
    if (r->mode == TT_MODE_BRAKE) snprintf(extra, sizeof extra, " V_i %.3g m/s", r->inner_ground_speed);
    else if (r->mode == TT_MODE_GENERAL) snprintf(extra, sizeof extra, " σ_i %.3g", r->skid_inner);
    char to[32] = "-", ti[32] = "-";
    if (r->has_T_outer) snprintf(to, sizeof to, "%.4g", r->T_outer);
    if (r->has_T_inner) snprintf(ti, sizeof ti, "%.4g", r->T_inner);
    snprintf(buf, len, "%s σ_o %.3g%s Z_0 %s; measured T_o %s, T_i %s N·m",
             r->mode >= 0 && r->mode < 3 ? modes[r->mode] : "?", r->slip_outer, extra, z, to, ti);
}

static app_reaction cmd_measure(app_state *a, char *args)
{
    if (strcmp(args, "clear") == 0) {
        size_t n = a->measured.n;
        measure_clear(&a->measured);
        a->runs_unsaved = false;
        actions_runs_changed(a);
        state_message(a, false, ":measure: %zu entered run%s forgotten", n, n == 1 ? "" : "s");
        return APP_REACT_NONE;
    }
    if (strncmp(args, "save", 4) == 0 && (args[4] == '\0' || isspace((unsigned char)args[4]))) {
        char *file = trim(args + 4);
        if (!file[0]) {
            state_message(a, true, ":measure save needs a file name, e.g. :measure save runs.csv");
            return APP_REACT_NONE;
        }
        if (a->measured.n == 0) {
            state_message(a, true, ":measure save: no runs entered yet; add one with :measure T_o=... T_i=...");
            return APP_REACT_NONE;
        }
        char path[PATH_MAX];
        return file_arg(a, "measure save", file, path, sizeof path) ? actions_save_runs(a, path, false)
                                                                     : APP_REACT_NONE;
    }
    if (strcmp(args, "list") == 0 || args[0] == '\0') {
        if (a->measured.n == 0) {
            state_message(a, args[0] != '\0', ":measure T_o=TORQUE T_i=TORQUE adds a measured run at the "
                        "current operating point (E6); none entered yet");
            return APP_REACT_NONE;
        }
        size_t len = 0;
        char *csv = measure_csv(&a->measured, &len);
        if (!csv) { state_message(a, true, ":measure: out of memory"); return APP_REACT_NONE; }
        char title[160];
        snprintf(title, sizeof title, "Measured runs entered (extension E6): %zu — as :measure save "
                 "writes them", a->measured.n);
        state_show_report(a, APP_REPORT_TEXT, title, csv, len);
        return APP_REACT_NONE;
    }
    measure_run r;
    char err[512];
    state_evaluate(a);
    if (!a->result_ok) {
        state_message(a, true, ":measure: the current scenario has no results (%s)", a->result_error);
        return APP_REACT_NONE;
    }
    if (measure_parse_torques(args, &r, err, sizeof err) != TT_OK) {
        state_message(a, true, ":measure: %s", err);
        return APP_REACT_NONE;
    }
    if (measure_point(&a->cur, &a->result, &r, err, sizeof err) != TT_OK) {
        state_message(a, true, ":measure: %s", err);
        return APP_REACT_NONE;
    }
    if (!measure_add(&a->measured, &r)) { state_message(a, true, ":measure: out of memory"); return APP_REACT_NONE; }
    a->runs_unsaved = true;
    actions_runs_changed(a);   /* kept in the journal until saved */
    char d[256];
    measure_describe(&r, d, sizeof d);
    state_message(a, false, "run %zu: %s%s%s%s", a->measured.n, d,
                r.bare_number ? " (no unit: N·m)" : "",
                r.negative ? " (a negative torque: its magnitude is used)" : "",
                a->result.predicted ? "; slips are the predicted ones (E4)" : "");
    return APP_REACT_NONE;
}

static app_reaction cmd_fieldcheck(app_state *a, char *args)
{
    state_evaluate(a);
    tt_fieldcheck_data d;
    char err[512];
    const char *label = args;
    char own[64], path[PATH_MAX];
    tt_status st;
    if (args[0]) {
        if (!file_arg(a, "fieldcheck", args, path, sizeof path)) return APP_REACT_NONE;
        st = tt_fieldcheck_load(path, &d, err, sizeof err);
    } else {
        if (a->measured.n == 0) {
            state_message(a, true, ":fieldcheck needs a CSV file (docs/extensions.md), or runs entered "
                        "with :measure T_o=... T_i=...");
            return APP_REACT_NONE;
        }
        size_t len = 0;
        char *csv = measure_csv(&a->measured, &len);
        if (!csv) { state_message(a, true, ":fieldcheck: out of memory"); return APP_REACT_NONE; }
        st = tt_fieldcheck_parse(csv, len, &d, err, sizeof err);
        free(csv);
        snprintf(own, sizeof own, "%zu run%s entered with :measure", a->measured.n,
                 a->measured.n == 1 ? "" : "s");
        label = own;
    }
    if (st != TT_OK) {
        state_message(a, true, ":fieldcheck: %s", err);
        return APP_REACT_NONE;
    }
    char *text = NULL, *errs = NULL;
    size_t len = 0, elen = 0;
    FILE *out = open_memstream(&text, &len);
    FILE *es = open_memstream(&errs, &elen);
    if (!out || !es) {
        if (out) fclose(out);
        if (es) fclose(es);
        free(text); free(errs);
        tt_fieldcheck_free(&d);
        state_message(a, true, ":fieldcheck: out of memory");
        return APP_REACT_NONE;
    }
    tt_scenario base = a->cur;
    /* with spreads: each run's predicted 90 % band, 1000 samples per run
     * (imposed kinematics, ~20 ms per 1000 samples and run) */
    const fieldcheck_bands bands = { &a->meta.spreads, ANALYSIS_SAMPLES, ANALYSIS_SEED };
    tt_budget budget;   /* a key or a signal waiting stops it (the calibrations take seconds) */
    tt_budget_init(&budget, TT_BUDGET_UNLIMITED, a->cancel, a->cancel_ctx);
    /* the status line says what runs, and for how long, until it is done */
    snprintf(a->busy, sizeof a->busy, ":fieldcheck%s%.200s: %zu run%s", args[0] ? " " : "", args, d.nruns,
             d.nruns == 1 ? "" : "s");
    clock_gettime(CLOCK_MONOTONIC, &a->busy_since);
    a->busy_s = 0.0;
    int rc = fieldcheck_report_data(&d, label, &base, &bands, "table", &budget, out, es);
    a->busy[0] = '\0';
    if (rc == FIELDCHECK_REPORT_INTERRUPTED) {
        fclose(out);
        fclose(es);
        free(text);
        free(errs);
        tt_fieldcheck_free(&d);
        /* the command that repeats it: a bare :fieldcheck checks the entered runs, not the file */
        if (args[0])
            state_message(a, false, ":fieldcheck interrupted by a key; :fieldcheck %s runs it again", args);
        else
            state_message(a, false, ":fieldcheck interrupted by a key; :fieldcheck runs it again on the %s", own);
        return APP_REACT_NONE;
    }
    /* the predicted-against-measured figure with the 1:1 line ('p' in the report) */
    tt_fieldcheck_prediction *pred = calloc(d.nruns ? d.nruns : 1, sizeof *pred);
    bool fig_ok = false;
    if (pred) {
        tt_fieldcheck_summary sum;
        tt_fieldcheck_predict(&d, &base, pred, &sum);
        fig_ok = figure_build_fieldcheck(&d, pred, &sum, &a->fc_fig) == TT_OK;
        free(pred);
    }
    fclose(out);
    fclose(es);
    size_t nruns = d.nruns;
    tt_fieldcheck_free(&d);
    char title[512];
    snprintf(title, sizeof title, "Field check (extension E6) against %s%s — %s", a->preset_name,
             state_modified(a) ? " as edited" : "", label);
    size_t wlen = 0;
    char *wrapped = text ? textw_wrap_prose(text, a->lay.cols > 63 ? a->lay.cols - 3 : 60, &wlen) : NULL;
    if (wrapped) { free(text); text = wrapped; len = wlen; }
    state_show_report(a, APP_REPORT_FIELDCHECK, title, text, len);
    a->fc_fig_ok = fig_ok;
    if (rc != 0 && errs && errs[0]) {
        char *nl = strchr(errs, '\n');
        if (nl) *nl = '\0';
        state_message(a, true, "field check: some runs could not be computed: %s", errs);
    } else {
        state_message(a, false, "field check of %zu run%s (E6)%s", nruns, nruns == 1 ? "" : "s",
                    fig_ok ? "; p in the report plots predicted against measured" : "");
    }
    free(errs);
    return APP_REACT_NONE;
}

/* ---- sensitivity and uncertainty ---------------------------------------- */

static app_reaction cmd_sensitivity(app_state *a, char *args)
{
    char *name = trim(args);
    if (name[0]) {
        tt_output k = tt_output_find(name);
        if (k == TT_OUT_COUNT) {
            state_message(a, true, ":sensitivity '%s': unknown result; allowed T_outer, T_inner, M_outer, M_inner, "
                          "MT_outer, MT_inner, Md_outer, Md_inner, turning_radius, yaw_rate, slip_outer, "
                          "skid_inner, offset_s0", name);
            return APP_REACT_NONE;
        }
        if (!tt_output_defined(&a->cur, k)) {
            state_message(a, true, ":sensitivity %s: %s", name,
                          k == TT_OUT_TURNING_RADIUS || k == TT_OUT_YAW_RATE
                              ? "straight running has no turning centre"
                              : "a result only with predicted kinematics (E4); here it is an input");
            return APP_REACT_NONE;
        }
        a->sens_result = k;
    }
    state_message(a, false, "sensitivity of %s: each input -/+ 10 %%, ranked by |elasticity| (computed between "
                  "keys)", tt_output_get(a->sens_result)->symbol);
    return actions_plot_show(a, APP_VIEW_SENSITIVITY);
}

/* "soil.cohesion ± 0.8 kPa, soil.shear_modulus ± 0.5 cm uniform" */
static void list_spreads(const tt_spread_set *sp, const tt_scenario *s, char *buf, size_t len)
{
    size_t n, used = 0;
    const tt_param *t = tt_param_table(&n);
    buf[0] = '\0';
    for (size_t r = 0; r < n && r < TT_SPREAD_MAX_KEYS && used < len; r++) {
        if (sp->sd[r] <= 0.0)
            continue;
        char d[96];
        tt_spread_describe(&t[r], sp->sd[r], (tt_spread_kind)sp->kind[r], d, sizeof d);
        int w = snprintf(buf + used, len - used, "%s%s %s%s", used ? ", " : "", t[r].key, d,
                         tt_param_is_active(s, &t[r]) ? "" : " (does not act here)");
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

static app_reaction cmd_uncertain(app_state *a, char *args)
{
    char *arg = trim(args);
    char list[400];
    if (arg[0] == '\0') {
        list_spreads(&a->meta.spreads, &a->cur, list, sizeof list);
        state_message(a, false, "%s", list[0] ? list : "no input has a spread; :uncertain soil.cohesion=0.8kPa "
                                                      "gives one");
        return APP_REACT_NONE;
    }
    if (strcmp(arg, "off") == 0) {
        tt_spread_clear(&a->meta.spreads);
        state_message(a, false, "spreads removed: the results are point values again");
        return APP_REACT_NONE;
    }
    char *eq = strchr(arg, '=');
    if (!eq) {
        state_message(a, true, ":uncertain needs KEY=SD, e.g. :uncertain soil.cohesion=0.8kPa (add ,uniform)");
        return APP_REACT_NONE;
    }
    *eq = '\0';
    char *key = trim(arg), *value = trim(eq + 1);
    const tt_param *p = tt_param_find(key);
    if (!p) {
        state_message(a, true, ":uncertain: unknown parameter '%s' (Tab completes the keys)", key);
        return APP_REACT_NONE;
    }
    char err[320];
    if (tt_spread_assign(&a->meta.spreads, p, value, err, sizeof err) != TT_OK) {
        state_message(a, true, ":uncertain: %s", err);
        return APP_REACT_NONE;
    }
    list_spreads(&a->meta.spreads, &a->cur, list, sizeof list);
    state_message(a, false, "%s%s", list[0] ? "spreads: " : "no spreads left", list);
    if (!tt_param_is_active(&a->cur, p) && a->meta.spreads.sd[tt_spread_row(p)] > 0)
        state_message(a, false, "%s does not act in this scenario: its spread is kept but not sampled", p->key);
    return APP_REACT_NONE;
}

static app_reaction cmd_band(app_state *a, char *args)
{
    char *arg = trim(args);
    if (strcmp(arg, "on") == 0 || strcmp(arg, "off") == 0 || arg[0] == '\0') {
        a->band = arg[0] ? strcmp(arg, "on") == 0 : !a->band;
        state_message(a, false, "slip plot band %s%s", a->band ? "on" : "off",
                      a->band && tt_spread_count(&a->meta.spreads) == 0
                          ? " (no input has a spread yet: :uncertain KEY=SD)" : "");
        return APP_REACT_NONE;
    }
    state_message(a, true, ":band '%s': allowed on, off", arg);
    return APP_REACT_NONE;
}

/* ---- what-if and teaching ---------------------------------------------------- */

static app_reaction cmd_undo(app_state *a, char *args) { (void)args; return actions_undo(a); }
static app_reaction cmd_redo(app_state *a, char *args) { (void)args; return actions_redo(a); }

static app_reaction cmd_baseline(app_state *a, char *args)
{
    if (args[0] == '\0') return actions_baseline_pin(a);
    if (strcmp(args, "off") == 0) return actions_baseline_off(a);
    return actions_baseline_preset(a, args);
}

static app_reaction cmd_explain(app_state *a, char *args) { return actions_explain(a, args); }

static app_reaction cmd_messages(app_state *a, char *args)
{
    (void)args;
    if (a->msg_count == 0) {
        state_message(a, false, "no messages yet");
        return APP_REACT_NONE;
    }
    char *text = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&text, &len);
    if (!out) { state_message(a, true, ":messages: out of memory"); return APP_REACT_NONE; }
    for (size_t k = 0; k < a->msg_count; k++) {
        const app_message *m = &a->messages[(a->msg_first + k) % APP_MESSAGES];
        fprintf(out, "%3zu. %s%s\n", k + 1, m->error ? "error: " : "", m->text);
    }
    fclose(out);
    size_t wlen = 0;
    char *wrapped = text ? textw_wrap_prose(text, a->lay.cols > 23 ? a->lay.cols - 3 : 20, &wlen) : NULL;
    if (wrapped) { free(text); text = wrapped; len = wlen; }
    if (!text) { state_message(a, true, ":messages: out of memory"); return APP_REACT_NONE; }
    char title[96];
    snprintf(title, sizeof title, "Recent messages, newest last (%zu of the last 64)", a->msg_count);
    state_show_report(a, APP_REPORT_TEXT, title, text, len);
    /* opened at the newest: the message a cut status line pointed to ("M shows all") */
    a->report_top = 1 << 20;   /* as G: the painter stops at the last page */
    return APP_REACT_NONE;
}

/* ---- completion ---------------------------------------------------------- */

static const char *const measure_words[] = { "T_o=", "T_i=", "clear", "save", "list" };
static const char *const plot_words[] = { "Z0=", "sigma=" };

static size_t add_word(const char **out, size_t n, size_t max, const char *w)
{
    if (n < max) out[n++] = w;
    return n;
}

/* The key of "set KEY [=] ..." and whether the word at `start` comes
 * after its '=' (blanks around '=' allowed). */
static bool set_value_position(const char *line, size_t after_cmd, int start, char *key, size_t keylen)
{
    size_t i = after_cmd;
    while (line[i] == ' ' || line[i] == '\t') i++;
    size_t k0 = i;
    while (line[i] && line[i] != ' ' && line[i] != '\t' && line[i] != '=') i++;
    size_t kl = i - k0 < keylen ? i - k0 : keylen - 1;
    memcpy(key, line + k0, kl);
    key[kl] = '\0';
    while (line[i] == ' ' || line[i] == '\t') i++;
    return line[i] == '=' && (int)i < start;
}

complete_kind commands_candidates(const void *ctx, const char *line, int start, const char **out,
                                  size_t max, size_t *count, int *append)
{
    const app_state *a = ctx;
    size_t n = 0;
    *append = ' ';
    size_t i = 0;
    while (line[i] == ' ' || line[i] == '\t') i++;
    if (line[i] == ':') i++;
    if ((int)i >= start) {
        for (size_t k = 0; k < COMMANDS_N; k++)
            if (k == 0 || strcmp(commands_list[k].name, commands_list[k - 1].name) != 0)
                n = add_word(out, n, max, commands_list[k].name);
        *count = n;
        return COMPLETE_WORDS;
    }
    char cmd[32];
    size_t c = 0;
    while (line[i] && line[i] != ' ' && line[i] != '\t' && c + 1 < sizeof cmd) cmd[c++] = line[i++];
    cmd[c] = '\0';
    if (strcmp(cmd, "sensitivity") == 0) {
        for (int k = 0; k < TT_OUT_COUNT; k++) n = add_word(out, n, max, tt_output_get((tt_output)k)->name);
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "band") == 0) {
        n = add_word(out, n, max, "on");
        n = add_word(out, n, max, "off");
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "uncertain") == 0) {
        size_t np = 0;
        const tt_param *t = tt_param_table(&np);
        n = add_word(out, n, max, "off");
        for (size_t k = 0; k < np; k++)
            if (tt_spread_allowed(&t[k], NULL, 0)) n = add_word(out, n, max, t[k].key);
        *append = '=';
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "set") == 0 || strcmp(cmd, "reset") == 0) {
        char key[96];
        if (strcmp(cmd, "set") == 0 && set_value_position(line, i, start, key, sizeof key)) {
            const tt_param *p = tt_param_find(key);
            if (p && p->choices)
                for (size_t k = 0; p->choices[k]; k++) n = add_word(out, n, max, p->choices[k]);
            *count = n;
            return COMPLETE_WORDS;
        }
        size_t np = 0;
        const tt_param *t = tt_param_table(&np);
        for (size_t k = 0; k < np; k++) n = add_word(out, n, max, t[k].key);
        *append = strcmp(cmd, "set") == 0 ? '=' : ' ';
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "mode") == 0) {
        const tt_param *p = tt_param_find("turn.mode");
        for (size_t k = 0; p && p->choices[k]; k++) n = add_word(out, n, max, p->choices[k]);
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "explain") == 0) {
        size_t ne = 0;
        const char *const *names = explain_names(&ne);
        for (size_t k = 0; k < ne; k++) n = add_word(out, n, max, names[k]);
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "baseline") == 0 && strchr(line + start, '/') == NULL) {
        n = add_word(out, n, max, "off");
        for (size_t k = 0; a && k < a->npresets; k++) n = add_word(out, n, max, a->presets[k].name);
        *count = n;
        return COMPLETE_WORDS_OR_FILES;
    }
    if (strcmp(cmd, "plot") == 0) {
        /* the plot first, then its options ("Z0=" takes its value at once) */
        size_t j = i;
        while (line[j] == ' ' || line[j] == '\t') j++;
        if ((int)j >= start)
            for (int v = 0; v < APP_VIEW_COUNT; v++) n = add_word(out, n, max, state_view_name((app_view)v));
        for (size_t k = 0; k < sizeof plot_words / sizeof plot_words[0]; k++) n = add_word(out, n, max, plot_words[k]);
        *append = COMPLETE_APPEND_SMART;
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "measure") == 0) {
        /* first argument: a sub-command or a torque; "save FILE": files */
        size_t j = i;
        while (line[j] == ' ' || line[j] == '\t') j++;
        size_t w0 = j;
        while (line[j] && line[j] != ' ' && line[j] != '\t') j++;
        bool first = (int)w0 >= start;
        if (!first && j - w0 == 4 && strncmp(line + w0, "save", 4) == 0) { *count = 0; return COMPLETE_FILES; }
        bool torques = strchr(line + i, '=') != NULL;
        for (size_t k = 0; k < sizeof measure_words / sizeof measure_words[0]; k++) {
            bool is_torque = measure_words[k][0] == 'T';
            if (first || (torques && is_torque)) n = add_word(out, n, max, measure_words[k]);
        }
        *append = COMPLETE_APPEND_SMART;   /* "T_o=" takes its value at once, "clear" a blank */
        *count = n;
        return COMPLETE_WORDS;
    }
    if (strcmp(cmd, "load") == 0 && a && strchr(line + start, '/') == NULL) {
        for (size_t k = 0; k < a->npresets; k++)
            n = add_word(out, n, max, a->presets[k].name);
        *count = n;
        return COMPLETE_WORDS_OR_FILES;
    }
    /* save, saveas, export, fieldcheck, load PATH: file names */
    *count = 0;
    return COMPLETE_FILES;
}

complete_kind commands_value_candidates(const void *ctx, const char *line, int start, const char **out,
                                        size_t max, size_t *count, int *append)
{
    (void)line; (void)start;
    const tt_param *p = ctx;
    size_t n = 0;
    if (p && p->choices)
        for (size_t k = 0; p->choices[k] && n < max; k++) out[n++] = p->choices[k];
    *count = n;
    *append = '\0';
    return COMPLETE_WORDS;
}
