/* actions.c — the actions of keys and commands on the state (actions.h). */
#include "actions.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "batch_write.h"

/* ---- values ------------------------------------------------------------------- */

/* ---- undo ----------------------------------------------------------------------- */

static void doc_get(const app_state *a, history_doc *d)
{
    d->cur = a->cur;
    d->ref = a->ref;
    snprintf(d->preset_name, sizeof d->preset_name, "%s", a->preset_name);
    snprintf(d->preset_path, sizeof d->preset_path, "%s", a->preset_path);
    d->preset_stamp = a->preset_stamp;
    d->preset_shipped = a->preset_shipped;
    d->preset_shadows = a->preset_shadows;
    d->meta = a->meta;
    d->ref_spreads = a->ref_spreads;
}

static void doc_put(app_state *a, const history_doc *d)
{
    a->ref = d->ref;
    snprintf(a->preset_name, sizeof a->preset_name, "%s", d->preset_name);
    snprintf(a->preset_path, sizeof a->preset_path, "%s", d->preset_path);
    a->preset_stamp = d->preset_stamp;
    a->preset_shipped = d->preset_shipped;
    a->preset_shadows = d->preset_shadows;
    a->meta = d->meta;
    a->ref_spreads = d->ref_spreads;
    state_set_scenario(a, &d->cur);
}

/* Make tmp the scenario and remember the change (what: "" for an edit,
 * whose values describe it). */
static void change_scenario(app_state *a, const tt_scenario *tmp, const char *what)
{
    if (!tt_preset_same_scenario(tmp, &a->cur) || tmp->turn.sinkage_inner_given != a->cur.turn.sinkage_inner_given) {
        history_step st = { .before = a->cur, .after = *tmp };
        snprintf(st.what, sizeof st.what, "%s", what);
        history_push(&a->hist, &st);
    }
    state_set_scenario(a, tmp);
}

/* undo (back) or redo (forward) one step */
static app_reaction travel(app_state *a, bool back)
{
    const history_step *st = back ? history_undo(&a->hist) : history_redo(&a->hist);
    if (!st) {
        state_message(a, false, "nothing to %s%s", back ? "undo" : "redo",
                      back && a->hist.count == HISTORY_MAX ? " (the last 200 changes are kept)" : "");
        return APP_REACT_NONE;
    }
    const tt_scenario *from = back ? &st->after : &st->before, *to = back ? &st->before : &st->after;
    char what[400];
    history_describe(from, to, what, sizeof what);
    const history_doc *doc = back ? st->doc_before : st->doc_after;
    const tt_param *one = history_single_change(from, to);
    if (doc) doc_put(a, doc);
    else state_set_scenario(a, to);
    if (one) fields_select(&a->form, one);
    if (st->what[0] && doc && back)
        state_message(a, false, "undid %s; %s is open again: %s", st->what, a->preset_name, what);
    else if (st->what[0])
        state_message(a, false, "%s %s: %s", back ? "undid" : "redid", st->what, what);
    else
        state_message(a, false, "%s %s", back ? "undid" : "redid", what);
    return APP_REACT_RECOMPUTE;
}

app_reaction actions_undo(app_state *a) { return travel(a, true); }
app_reaction actions_redo(app_state *a) { return travel(a, false); }

/* Accept tmp as the new scenario unless it breaks a cross-field rule
 * that the current scenario keeps (b < B, V_o > V_i, ...). */
static app_reaction accept(app_state *a, const tt_scenario *tmp)
{
    tt_issue now[1], next[1];
    size_t n_now = tt_scenario_validate(&a->cur, now, 1);
    size_t n_next = tt_scenario_validate(tmp, next, 1);
    if (n_next > 0 && n_now == 0) {
        state_message(a, true, "refused: %s", next[0].message);
        return APP_REACT_NONE;
    }
    change_scenario(a, tmp, "");
    return APP_REACT_RECOMPUTE;
}

app_reaction actions_assign(app_state *a, const tt_param *p, const char *text)
{
    tt_scenario tmp = a->cur;
    char err[512];
    if (tt_param_assign(&tmp, p, text, err, sizeof err) != TT_OK) {
        state_message(a, true, "%s", err);
        return APP_REACT_NONE;
    }
    return accept(a, &tmp);
}

void actions_say_value(app_state *a, const tt_param *p, const char *shown)
{
    char own[96];
    if (!shown) {
        tt_param_format(p, &a->cur, own, sizeof own);
        shown = own;
    }
    const char *why = tt_param_inactive_reason(&a->cur, p);
    if (why) state_message(a, false, "%s = %s (does not act here: %s)", p->key, shown, why);
    else state_message(a, false, "%s = %s", p->key, shown);
}

app_reaction actions_set_value(app_state *a, const tt_param *p, double value)
{
    char err[512];
    if (tt_param_check(p, value, err, sizeof err) != TT_OK) {
        state_message(a, true, "%s", err);
        return APP_REACT_NONE;
    }
    tt_scenario tmp = a->cur;
    tt_param_set(&tmp, p, value);
    app_reaction r = accept(a, &tmp);
    if (r & APP_REACT_RECOMPUTE) actions_say_value(a, p, NULL);
    return r;
}

app_reaction actions_step(app_state *a, int dir, bool coarse)
{
    const tt_param *p = fields_selected(&a->form);
    if (!p) return APP_REACT_NONE;
    double v = tt_param_get(&a->cur, p);
    if (p->quantity == TT_Q_CHOICE) {
        int n = 0;
        while (p->choices && p->choices[n]) n++;
        if (n == 0) return APP_REACT_NONE;
        int i = ((int)v + dir + n) % n;
        return actions_set_value(a, p, (double)i);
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
        state_message(a, true, "%s is at its limit; allowed %s", p->key, range);
        return APP_REACT_NONE;
    }
    return actions_set_value(a, p, nv);
}

app_reaction actions_reset_field(app_state *a)
{
    const tt_param *p = fields_selected(&a->form);
    return p ? actions_set_value(a, p, tt_param_get(&a->ref, p)) : APP_REACT_NONE;
}

app_reaction actions_reset_all(app_state *a)
{
    tt_scenario ref = a->ref;
    change_scenario(a, &ref, "the reset of every value");
    state_message(a, false, "all values back to the preset '%s'", a->preset_name);
    return APP_REACT_RECOMPUTE;
}

app_reaction actions_plot_show(app_state *a, app_view view)
{
    a->view = view;
    state_message(a, false, "plot: %s", state_view_name(view));
    return APP_REACT_NONE;
}

app_reaction actions_plot_spec(app_state *a, const char *words)
{
    figure_kind kind = state_view_kind(a->view);
    bool kind_given = false;
    figure_options opts = a->plot_opts;
    char err[512], unused[512];
    if (figure_spec_parse(words, &kind, &kind_given, &opts, unused, sizeof unused, err, sizeof err) != TT_OK) {
        state_message(a, true, ":plot %s", err);
        return APP_REACT_NONE;
    }
    app_view view;
    if (kind == FIGURE_FIELD) {
        state_message(a, true, ":plot field: the field-check figure belongs to :fieldcheck FILE "
                      "(p in its report)");
        return APP_REACT_NONE;
    }
    if (!state_view_parse(figure_kind_name(kind), &view))
        view = a->view;
    bool changed = memcmp(&opts, &a->plot_opts, sizeof opts) != 0;
    a->plot_opts = opts;
    a->view = view;
    if (changed)
        a->fig_view = -1;               /* the cached figure has the old options */
    char what[256] = "";
    if (kind != FIGURE_TOP) {
        what[0] = ' ';
        what[1] = '(';
        figure_options_describe(kind, &opts, what + 2, sizeof what - 3);
        strcat(what, ")");
    }
    state_message(a, false, "plot: %s%s%s%s", state_view_name(view), what, unused[0] ? "; " : "", unused);
    return APP_REACT_NONE;
}

app_reaction actions_full_plot(app_state *a)
{
    a->explain_open = false;   /* the whole-window plot takes the explain page's place too */
    a->full_plot = !a->full_plot;
    if (a->full_plot)
        state_message(a, false, "%s plot in the whole window; z returns, every key works",
                      state_view_name(a->view));
    else
        state_message(a, false, "all panels back (z fills the window with the plot)");
    return APP_REACT_LAYOUT;
}

app_reaction actions_plot_step(app_state *a, int dir)
{
    return actions_plot_show(a, (app_view)(((int)a->view + dir + APP_VIEW_COUNT) % APP_VIEW_COUNT));
}

/* ---- presets ------------------------------------------------------------------ */

static void set_name_from_path(app_state *a, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strlen(base);
    if (n > 4 && strcmp(base + n - 4, ".ini") == 0) n -= 4;
    snprintf(a->preset_name, sizeof a->preset_name, "%.*s", (int)n, base);
}

/* The built-in default scenario, as if loaded (the title calls it "default"). */
static void load_default(app_state *a)
{
    tt_scenario_default(&a->cur);
    a->ref = a->cur;
    memset(&a->meta, 0, sizeof a->meta);
    tt_spread_clear(&a->ref_spreads);
    snprintf(a->meta.name, sizeof a->meta.name, "default");
    snprintf(a->preset_name, sizeof a->preset_name, "default");
    a->preset_path[0] = '\0';
    memset(&a->preset_stamp, 0, sizeof a->preset_stamp);
    a->preset_shipped = a->preset_shadows = false;
}

tt_status actions_load_into(app_state *a, const char *ref, char *err, size_t errlen)
{
    if (strcmp(ref, APP_DEFAULT_PRESET) == 0) {
        load_default(a);
        err[0] = '\0';
        return TT_OK;
    }
    char shipped[PATH_MAX], path[PATH_MAX];
    if (paths_resolve_preset(ref, path, sizeof path, err, errlen) != TT_OK)
        return TT_ERR_IO;
    if (paths_shipped_presets(shipped, sizeof shipped) != TT_OK)
        shipped[0] = '\0';
    tt_preset *pr = malloc(sizeof *pr);
    tt_preset_errors *errs = malloc(sizeof *errs);
    if (!pr || !errs) {
        free(pr); free(errs);
        snprintf(err, errlen, "out of memory");
        return TT_ERR_NO_MEMORY;
    }
    errs->count = 0;
    tt_file_stamp stamp;
    tt_file_stamp_of(path, &stamp);   /* before reading: a later edit then shows as a change */
    tt_status st = tt_preset_load(path, pr, errs);
    if (st != TT_OK) {
        if (errs->count > 0)
            snprintf(err, errlen, "%s%s", errs->message[0], errs->count > 1 ? " (and more errors)" : "");
        else snprintf(err, errlen, "%.900s: %s", path, tt_strerror(st));
        free(pr); free(errs);
        return st;
    }
    a->cur = a->ref = pr->scenario;
    a->meta = pr->meta;
    a->ref_spreads = pr->meta.spreads;
    snprintf(a->preset_path, sizeof a->preset_path, "%s", path);
    a->preset_stamp = stamp;
    a->preset_shipped = shipped[0] && strncmp(path, shipped, strlen(shipped)) == 0;
    a->preset_shadows = paths_preset_shadows(ref);
    set_name_from_path(a, path);
    char defaulted[512];
    tt_preset_defaulted_text(pr, defaulted, sizeof defaulted);
    err[0] = '\0';
    if (a->preset_shadows)
        snprintf(err, errlen, "a user preset that shadows the shipped one (%s%s loads that)",
                 TT_PRESET_SHIPPED_PREFIX, a->preset_name);
    /* a number read in another unit than it looks matters more than a default */
    char note[400];
    for (size_t i = 0; tt_preset_bare_note(pr, i, note, sizeof note); i++) {
        size_t used = strlen(err);
        snprintf(err + used, errlen - used, "%s%s", used ? "; " : "", note);
    }
    if (defaulted[0]) {
        size_t used = strlen(err);
        snprintf(err + used, errlen - used, "%sbuilt-in defaults used for: %s", used ? "; " : "", defaulted);
    }
    free(pr); free(errs);
    return TT_OK;
}

app_reaction actions_load(app_state *a, const char *ref)
{
    char err[1024];
    /* what was open, so u can bring it back */
    history_step st = { .doc_before = malloc(sizeof(history_doc)), .doc_after = malloc(sizeof(history_doc)) };
    if (st.doc_before) doc_get(a, st.doc_before);
    if (actions_load_into(a, ref, err, sizeof err) != TT_OK) {
        free(st.doc_before);
        free(st.doc_after);
        state_message(a, true, "load %s: %s", ref, err);
        return APP_REACT_NONE;
    }
    if (st.doc_before && st.doc_after) {
        doc_get(a, st.doc_after);
        st.before = st.doc_before->cur;
        st.after = a->cur;
        snprintf(st.what, sizeof st.what, "the load of %.120s", a->preset_name);
        history_push(&a->hist, &st);
    } else {
        free(st.doc_before);
        free(st.doc_after);
    }
    tt_scenario loaded = a->cur;
    state_set_scenario(a, &loaded);
    if (!a->preset_path[0]) state_message(a, false, "loaded the built-in default scenario");
    else if (err[0]) state_message(a, false, "loaded %s; %s", a->preset_name, err);
    else state_message(a, false, "loaded %s (%s)", a->preset_name, a->preset_path);
    return APP_REACT_RECOMPUTE;
}

/* Ask a question, question first: one of `answers` answers it
 * (actions_answer). detail (a format, may give ""): why it is asked. The
 * question goes into the message list too, as the answer will. */
__attribute__((format(printf, 6, 7)))
static app_reaction ask(app_state *a, app_ask_kind kind, const char *answers, const char *keys,
                        const char *question, const char *detail, ...)
{
    a->ask.kind = kind;
    snprintf(a->ask.answers, sizeof a->ask.answers, "%s", answers);
    snprintf(a->ask.keys, sizeof a->ask.keys, "%s", keys);
    snprintf(a->ask.text, sizeof a->ask.text, "%s", question);
    va_list ap;
    va_start(ap, detail);
    vsnprintf(a->ask.detail, sizeof a->ask.detail, detail, ap);
    va_end(ap);
    a->mode = APP_MODE_ASK;
    char all[sizeof a->messages[0].text];
    state_question_text(a, all, sizeof all);
    state_log(a, false, "%s", all);
    return APP_REACT_NONE;
}

app_reaction actions_request_load(app_state *a, const char *ref)
{
    if (!state_modified(a)) return actions_load(a, ref);
    snprintf(a->ask.path, sizeof a->ask.path, "%s", ref);
    const char *base = strrchr(ref, '/');
    char q[sizeof a->ask.text];
    snprintf(q, sizeof q, "Load %.120s and lose your unsaved changes?", base ? base + 1 : ref);
    return ask(a, APP_ASK_LOAD, "yn", "(y/n)", q, "%s", "");
}

app_reaction actions_open_load_list(app_state *a)
{
    a->npresets = paths_list_presets(a->presets, APP_MAX_PRESETS);
    a->preset_sel = 0;
    a->preset_top = 0;
    for (size_t i = 0; i < a->npresets; i++)
        if (strcmp(a->presets[i].path, a->preset_path) == 0) a->preset_sel = i;
    a->mode = APP_MODE_LOAD;
    return APP_REACT_NONE;
}

static app_reaction begin_line(app_state *a, app_mode mode, const char *prompt, const char *prefill,
                               bool history, app_completion complete)
{
    /* a command typed over a report (":export fig.svg") goes back to it */
    a->line_return = a->mode == APP_MODE_REPORT ? APP_MODE_REPORT : APP_MODE_NORMAL;
    a->mode = mode;
    snprintf(a->line.prompt, sizeof a->line.prompt, "%s", prompt);
    snprintf(a->line.prefill, sizeof a->line.prefill, "%s", prefill ? prefill : "");
    a->line.history = history;
    a->line.complete = complete;
    return APP_REACT_LINE;
}

/* A name no preset has yet: NAME-2, NAME-3, ... */
static void free_name(const char *base, char *out, size_t len)
{
    char path[PATH_MAX], err[256];
    for (int k = 2; k < 1000; k++) {
        snprintf(out, len, "%.*s-%d", (int)(len > 8 ? len - 8 : 0), base, k);
        if (paths_resolve_preset(out, path, sizeof path, err, sizeof err) != TT_OK) return;
    }
}

static app_reaction begin_saveas(app_state *a)
{
    char suggest[TT_PRESET_NAME_MAX];
    if (a->preset_shipped) free_name(a->preset_name, suggest, sizeof suggest);
    else snprintf(suggest, sizeof suggest, "%s", a->preset_path[0] ? a->preset_name : "my-scenario");
    return begin_line(a, APP_MODE_SAVEAS, a->preset_shipped ? "Save your copy of the shipped preset as: "
                                                             : "Save as (name or path): ",
                      suggest, false, APP_COMPLETE_FILES);
}

static app_reaction ask_quit(app_state *a, bool scenario_dropped);

/* A save that succeeded: the file is the preset now; quit when the save
 * was asked for by the quit question. */
static app_reaction saved(app_state *a, const char *path, const char *how)
{
    a->ref = a->cur;
    a->ref_spreads = a->meta.spreads;
    if (path != a->preset_path) snprintf(a->preset_path, sizeof a->preset_path, "%s", path);
    tt_file_stamp_of(a->preset_path, &a->preset_stamp);
    state_message(a, false, "saved %s%s", a->preset_path, how);
    if (a->quit_after_save) return ask_quit(a, false);   /* measured runs may still ask */
    return APP_REACT_NONE;
}

static app_reaction save_failed(app_state *a, const char *what, const char *err)
{
    state_message(a, true, "%s: %s", what, err);
    a->quit_after_save = false;
    return APP_REACT_NONE;
}

/* Why a save could not keep the file's comments, from the save's message
 * ("not saved: the comments and layout of PATH cannot be kept (REASON)"),
 * with the file named once: "PATH:3: text" becomes "line 3: text". */
static void canonical_reason(const char *err, const char *path, char *out, size_t len)
{
    const char *open = strstr(err, "cannot be kept (");
    const char *why = open ? open + strlen("cannot be kept (") : err;
    size_t n = strlen(why);
    if (open && n > 0 && why[n - 1] == ')') n--;
    const size_t np = strlen(path);
    if (strncmp(why, path, np) == 0 && why[np] == ':') {
        why += np + 1;
        n -= np + 1;
        while (n > 0 && *why == ' ') { why++; n--; }
        char *end = NULL;
        long line = strtol(why, &end, 10);
        if (end != why && *end == ':') {
            snprintf(out, len, "line %ld:%.*s", line, (int)(n - (size_t)(end + 1 - why)), end + 1);
            return;
        }
    }
    snprintf(out, len, "%.*s", (int)n, why);
}

/* Save over the current file, expecting it as loaded (expect NULL: as it is now). */
static app_reaction save_current(app_state *a, const tt_file_stamp *expect)
{
    char err[1024];
    bool patched = false;
    tt_status st = tt_preset_save(a->preset_path, &a->cur, &a->meta, expect, &patched, err, sizeof err);
    if (st == TT_OK) return saved(a, a->preset_path, patched ? " (comments and layout kept)" : "");
    snprintf(a->ask.path, sizeof a->ask.path, "%s", a->preset_path);
    tt_file_stamp_of(a->preset_path, &a->ask.stamp);
    if (st == TT_ERR_CONFLICT)
        return ask(a, APP_ASK_CONFLICT, "orsc", "(o)verwrite, (r)eload, (s)ave as, (c)ancel",
                   "Overwrite the newer file on disk?", "%s changed since it was loaded (another editor, or a "
                   "second trackturn)", a->preset_path);
    if (st == TT_ERR_FORMAT) {
        char why[sizeof err];
        canonical_reason(err, a->preset_path, why, sizeof why);
        return ask(a, APP_ASK_CANONICAL, "yn", "(y/n)", "Write it anew without its comments?",
                   "the comments and layout of %s cannot be kept: %s", a->preset_path, why);
    }
    return save_failed(a, "save failed", err);
}

app_reaction actions_save(app_state *a)
{
    if (a->preset_shipped) {
        state_message(a, false, "%s is a shipped preset: save your version under a name of its own",
                      a->preset_name);
        return begin_saveas(a);
    }
    if (!a->preset_path[0]) return begin_saveas(a);
    return save_current(a, &a->preset_stamp);
}

static bool name_ok(const char *s)
{
    if (!s[0] || s[0] == '.') return false;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '-' && *s != '_' && *s != '.') return false;
    return true;
}

/* Write a canonical file to path, expecting it to be as `expect` says. */
static app_reaction write_as(app_state *a, const char *path, const tt_file_stamp *expect)
{
    char err[1024];
    tt_preset_meta meta = a->meta;
    if (a->preset_shipped && state_modified(a)) {
        /* a changed copy must not pass for the shipped preset's source */
        char line[512];
        snprintf(line, sizeof line, "changed from the shipped preset %.60s; that one's source: %s", a->preset_name,
                 meta.source);
        size_t n = strlen(line);
        if (n >= sizeof meta.source) {   /* cut to the field's size, on a character boundary */
            n = sizeof meta.source - 1;
            while (n > 0 && ((unsigned char)line[n] & 0xC0) == 0x80) n--;
        }
        memcpy(meta.source, line, n);
        meta.source[n] = '\0';
    }
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strlen(base);
    snprintf(meta.name, sizeof meta.name, "%.*s", (int)(n > 4 && strcmp(base + n - 4, ".ini") == 0 ? n - 4 : n), base);
    tt_status st = tt_preset_save_as(path, &a->cur, &meta, expect, err, sizeof err);
    if (st != TT_OK) return save_failed(a, "save as failed", err);
    a->meta = meta;
    a->preset_shipped = false;
    a->preset_shadows = paths_preset_shadows(meta.name);
    set_name_from_path(a, path);
    a->npresets = paths_list_presets(a->presets, APP_MAX_PRESETS);
    return saved(a, path, a->preset_shadows ? " (it shadows the shipped preset of that name)" : "");
}

/* Save as path, once the user has agreed to shadow a shipped preset (if
 * that was the question): ask before replacing a preset, refuse to
 * replace anything else. */
static app_reaction save_as_checked(app_state *a, const char *path)
{
    tt_file_stamp now;
    tt_file_stamp_of(path, &now);
    if (!now.exists) return write_as(a, path, &now);
    char err[1024];
    tt_preset *pr = malloc(sizeof *pr);
    tt_preset_errors *errs = malloc(sizeof *errs);
    bool preset = pr && errs && tt_preset_load(path, pr, errs) == TT_OK;
    if (!preset)
        snprintf(err, sizeof err, "%s", !pr || !errs ? "out of memory" : errs->count ? errs->message[0] : "unreadable");
    free(pr);
    free(errs);
    if (!preset) {
        const char *base = strrchr(path, '/');
        state_message(a, true, "not replaced: %s is not a preset; choose another name (%s)", base ? base + 1 : path,
                      err);
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    snprintf(a->ask.path, sizeof a->ask.path, "%s", path);
    a->ask.stamp = now;
    return ask(a, APP_ASK_REPLACE, "yn", "(y/n)", "Replace the preset that is there?", "%s exists", path);
}

app_reaction actions_save_as(app_state *a, const char *ref)
{
    char path[PATH_MAX], err[512];
    if (tt_preset_is_path(ref)) {
        /* a file name without an extension gets .ini: F3 lists *.ini only */
        const char *slash = strrchr(ref, '/'), *file = slash ? slash + 1 : ref;
        const bool bare = file[0] && !strchr(file + 1, '.');
        if ((size_t)snprintf(path, sizeof path, "%s%s", ref, bare ? ".ini" : "") >= sizeof path) {
            state_message(a, true, "save as: the path is too long");
            a->quit_after_save = false;
            return APP_REACT_NONE;
        }
        return save_as_checked(a, path);
    }
    if (!name_ok(ref)) {
        state_message(a, true, "save as '%s': a preset name uses letters, digits, '-', '_' and '.' "
                      "(or give a path with '/')", ref);
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    char dir[PATH_MAX];
    if (paths_make_user_presets(dir, sizeof dir, err, sizeof err) != TT_OK) return save_failed(a, "save as", err);
    if ((size_t)snprintf(path, sizeof path, "%s/%s.ini", dir, ref) >= sizeof path) {
        state_message(a, true, "save as: the path is too long");
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    /* a shipped preset of that name would be hidden by the user's file */
    char shipped[PATH_MAX], there[PATH_MAX];
    tt_file_stamp mine;
    tt_file_stamp_of(path, &mine);
    if (!mine.exists && paths_shipped_presets(shipped, sizeof shipped) == TT_OK &&
        (size_t)snprintf(there, sizeof there, "%s/%s.ini", shipped, ref) < sizeof there && access(there, F_OK) == 0) {
        snprintf(a->ask.path, sizeof a->ask.path, "%s", path);
        char q[sizeof a->ask.text];
        snprintf(q, sizeof q, "Save as %.100s, the name of a shipped preset?", ref);
        return ask(a, APP_ASK_SHADOW, "yn", "(y/n)", q, "your file will shadow it (%s%s still loads the shipped "
                   "one)", TT_PRESET_SHIPPED_PREFIX, ref);
    }
    return save_as_checked(a, path);
}

void actions_runs_changed(app_state *a)
{
    if (!a->runs_journal[0]) return;
    if (!a->runs_unsaved || a->measured.n == 0) {
        unlink(a->runs_journal);
        return;
    }
    char err[600];
    if (measure_save(&a->measured, a->runs_journal, NULL, err, sizeof err) != TT_OK)
        state_message(a, true, "the entered runs could not be kept in %s: %s (:measure save FILE writes them)",
                      a->runs_journal, err);
}

/* runs-PID.csv of a session that is no longer running */
static bool journal_of_ended_session(const char *name, pid_t self)
{
    unsigned long pid = 0;
    char tail[8] = "";
    if (sscanf(name, "runs-%lu%7s", &pid, tail) != 2 || strcmp(tail, ".csv") != 0 || pid == 0) return false;
    if ((pid_t)pid == self) return false;
    return kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

void actions_recover(app_state *a)
{
    char name[64];
    snprintf(name, sizeof name, "runs-%ld.csv", (long)getpid());
    if (paths_state_file(name, a->runs_journal, sizeof a->runs_journal) != TT_OK) a->runs_journal[0] = '\0';
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", a->runs_journal);
    char *slash = strrchr(dir, '/');
    if (!a->runs_journal[0] || !slash) return;
    *slash = '\0';
    size_t before = a->measured.n, sessions = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL) {
        if (!journal_of_ended_session(e->d_name, getpid())) continue;
        char path[PATH_MAX], err[600];
        if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, e->d_name) >= sizeof path) continue;
        if (measure_load(&a->measured, path, err, sizeof err) == TT_OK) {
            unlink(path);      /* they are this session's now (and its journal's) */
            sessions++;
        }
    }
    if (d) closedir(d);
    char kept[PATH_MAX];
    bool recovered = paths_state_file("recovered.ini", kept, sizeof kept) == TT_OK && access(kept, F_OK) == 0;
    char runs[200] = "", changes[PATH_MAX + 120] = "";
    if (a->measured.n > before) {
        a->runs_unsaved = true;
        actions_runs_changed(a);
        snprintf(runs, sizeof runs, "%zu measured run%s kept from %zu earlier session%s that ended unsaved "
                 "(:measure list, :measure save FILE)", a->measured.n - before, a->measured.n - before == 1 ? "" : "s",
                 sessions, sessions == 1 ? "" : "s");
    }
    if (recovered) {
        /* said once: the file stays, under a name that is not announced again */
        char seen[PATH_MAX + 8];
        snprintf(seen, sizeof seen, "%s.seen", kept);
        if (rename(kept, seen) == 0)
            snprintf(changes, sizeof changes, "the unsaved changes of a session that ended on a signal: :load %s",
                     seen);
    }
    if (runs[0] || changes[0])
        state_message(a, false, "%s%s%s", runs, runs[0] && changes[0] ? "; " : "", changes);
}

const char *actions_keep_on_signal(app_state *a, char *path, size_t len)
{
    path[0] = '\0';
    if (!state_modified(a) || paths_state_file("recovered.ini", path, len) != TT_OK) {
        path[0] = '\0';
        return path;
    }
    char err[600];
    tt_preset_meta meta = a->meta;
    snprintf(meta.description, sizeof meta.description, "unsaved changes of %.100s, kept when the session "
             "ended on a signal", a->preset_name);
    if (tt_preset_save_as(path, &a->cur, &meta, NULL, err, sizeof err) != TT_OK) path[0] = '\0';
    return path;
}

app_reaction actions_save_runs(app_state *a, const char *path, bool replace)
{
    tt_file_stamp now;
    tt_file_stamp_of(path, &now);
    struct stat sb;
    const bool regular = stat(path, &sb) == 0 && S_ISREG(sb.st_mode);   /* only a file is "replaced" */
    if (now.exists && regular && !replace) {
        snprintf(a->ask.path, sizeof a->ask.path, "%s", path);
        a->ask.stamp = now;
        char q[sizeof a->ask.text];
        snprintf(q, sizeof q, "Replace the file with the %zu entered run%s?", a->measured.n,
                 a->measured.n == 1 ? "" : "s");
        return ask(a, APP_ASK_REPLACE_RUNS, "yn", "(y/n)", q, "%s exists", path);
    }
    char err[1024];
    const tt_file_stamp *expect = replace ? &a->ask.stamp : now.exists && !regular ? NULL : &now;   /* a device: as it is */
    if (measure_save(&a->measured, path, expect, err, sizeof err) != TT_OK) {
        state_message(a, true, ":measure save: %s", err);
        return APP_REACT_NONE;
    }
    a->runs_unsaved = false;
    actions_runs_changed(a);
    state_message(a, false, "wrote %zu run%s to %s (field-check CSV; :fieldcheck %s checks them)", a->measured.n,
                  a->measured.n == 1 ? "" : "s", path, path);
    return APP_REACT_NONE;
}

/* Quit, asking first about what would be lost: the scenario's changes
 * (unless the user already said to drop them), then unsaved runs. */
static app_reaction ask_quit(app_state *a, bool scenario_dropped)
{
    a->quit_after_save = false;
    if (!scenario_dropped && state_modified(a))
        return ask(a, APP_ASK_QUIT, "ync", "(y/n/c)", "Save your changes before quitting?", "%s",
                   "the scenario has unsaved changes");
    if (a->runs_unsaved && a->measured.n > 0) {
        char q[sizeof a->ask.text];
        snprintf(q, sizeof q, "Quit and lose the %zu measured run%s?", a->measured.n, a->measured.n == 1 ? "" : "s");
        return ask(a, APP_ASK_QUIT_RUNS, "yn", "(y/n)", q, "%s", "not saved yet; :measure save FILE keeps them");
    }
    return APP_REACT_QUIT;
}

app_reaction actions_request_quit(app_state *a)
{
    return ask_quit(a, false);
}

app_reaction actions_answer(app_state *a, int key)
{
    int k = key >= 'A' && key <= 'Z' ? key - 'A' + 'a' : key;
    const bool cancel = key == 27 || key == 3;   /* Esc, Ctrl-C: the safe answer */
    if (!cancel && (k <= 0 || k > 127 || !strchr(a->ask.answers, k))) return APP_REACT_NONE;   /* keep asking */
    a->mode = APP_MODE_NORMAL;
    /* the list keeps what was answered, beside the question */
    static const char *const words[][2] = { { "y", "yes" }, { "n", "no" }, { "c", "cancel" }, { "o", "overwrite" },
                                            { "r", "reload" }, { "s", "save as" } };
    const char *word = "";
    for (size_t i = 0; i < sizeof words / sizeof words[0] && !cancel; i++)
        if (words[i][0][0] == k) word = words[i][1];
    if (cancel)
        state_log(a, false, "answered %s (cancel) to: %s", key == 27 ? "Esc" : "Ctrl-C", a->ask.text);
    else
        state_log(a, false, "answered %c (%s) to: %s", k, word, a->ask.text);
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s", a->ask.path);
    switch (a->ask.kind) {
    case APP_ASK_QUIT:
        if (cancel || k == 'c') { state_message(a, false, "quit cancelled"); return APP_REACT_NONE; }
        if (k == 'n') return ask_quit(a, true);
        a->quit_after_save = true;   /* saved() quits once the save is done, however it goes */
        return actions_save(a);
    case APP_ASK_QUIT_RUNS:
        if (k == 'y') {
            a->runs_unsaved = false;   /* the user let them go: no journal to take back */
            actions_runs_changed(a);
            return APP_REACT_QUIT;
        }
        state_message(a, false, "quit cancelled; :measure save FILE writes the runs");
        return APP_REACT_NONE;
    case APP_ASK_LOAD:
        if (k == 'y') return actions_load(a, path);
        state_message(a, false, "load cancelled; your changes are still here");
        return APP_REACT_NONE;
    case APP_ASK_CONFLICT:
        if (k == 'o') return save_current(a, &a->ask.stamp);   /* over the version seen just now */
        if (k == 'r') return actions_load(a, path);
        if (k == 's') return begin_saveas(a);
        a->quit_after_save = false;
        state_message(a, false, "not saved; %s on disk and your changes are both as they were", a->preset_name);
        return APP_REACT_NONE;
    case APP_ASK_CANONICAL:
        if (k == 'y') return write_as(a, path, &a->ask.stamp);
        a->quit_after_save = false;
        state_message(a, false, "not saved; the file is as it was (:saveas NAME writes a new one)");
        return APP_REACT_NONE;
    case APP_ASK_REPLACE:
        if (k == 'y') return write_as(a, path, &a->ask.stamp);
        a->quit_after_save = false;
        state_message(a, false, "not saved; %s is as it was", path);
        return APP_REACT_NONE;
    case APP_ASK_REPLACE_RUNS:
        if (k == 'y') return actions_save_runs(a, path, true);
        state_message(a, false, "runs not written; %s is as it was", path);
        return APP_REACT_NONE;
    case APP_ASK_SHADOW:
        if (k == 'y') return save_as_checked(a, path);
        a->quit_after_save = false;
        state_message(a, false, "not saved; choose another name with :saveas NAME");
        return APP_REACT_NONE;
    }
    return APP_REACT_NONE;
}

/* ---- the line editor ---------------------------------------------------------- */

app_reaction actions_begin_edit(app_state *a)
{
    const tt_param *p = fields_selected(&a->form);
    if (!p) return APP_REACT_NONE;
    a->editing = p;
    char prompt[160], prefill[128];
    if (p->quantity == TT_Q_CHOICE) {
        tt_param_format(p, &a->cur, prefill, sizeof prefill);
        snprintf(prompt, sizeof prompt, "%s (Tab lists choices): ", p->label);
    } else {
        tt_param_format_number(p, tt_param_get(&a->cur, p), prefill, sizeof prefill);
        snprintf(prompt, sizeof prompt, "%s%s%s [%s]: ", p->label, p->symbol[0] ? " " : "", p->symbol,
                 p->unit && p->unit[0] ? p->unit : "-");
    }
    if (!tt_param_is_active(&a->cur, p)) {   /* the hint rows say why */
        char marked[sizeof prompt + 16];
        snprintf(marked, sizeof marked, "[does not act] %s", prompt);
        return begin_line(a, APP_MODE_EDIT, marked, prefill, false, APP_COMPLETE_VALUE);
    }
    return begin_line(a, APP_MODE_EDIT, prompt, prefill, false, APP_COMPLETE_VALUE);
}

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

app_reaction actions_finish_edit(app_state *a, const char *line)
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
    if (!p || t[0] == '\0' || strcmp(t, a->line.prefill) == 0) {
        state_message(a, false, "%s unchanged", p ? p->key : "value");
        return APP_REACT_NONE;
    }
    /* in a field a bare number means the unit shown next to it */
    char with_unit[1100];
    if (p->quantity != TT_Q_CHOICE && p->unit && p->unit[0] && is_bare_number(t)) {
        snprintf(with_unit, sizeof with_unit, "%s %s", t, p->unit);
        t = with_unit;
    }
    app_reaction r = actions_assign(a, p, t);
    if (r & APP_REACT_RECOMPUTE) actions_say_value(a, p, NULL);
    return r;
}

app_reaction actions_begin_command(app_state *a)
{
    return begin_line(a, APP_MODE_COMMAND, ":", NULL, true, APP_COMPLETE_COMMAND);
}

/* ---- baseline ------------------------------------------------------------------ */

static void mode_phrase(const tt_scenario *s, char *buf, size_t len)
{
    const tt_param *p = tt_param_find("turn.mode");
    int m = (int)tt_param_get(s, p);
    snprintf(buf, len, "%s %s%s", p->choices[m], m == TT_MODE_STRAIGHT ? "running" : "turn",
             s->model.kinematics == TT_KIN_PREDICTED ? ", predicted (E4)" : "");
}

app_reaction actions_baseline_pin(app_state *a)
{
    state_evaluate(a);
    if (a->eval_pending) {   /* the solve gave way to keys typed ahead */
        state_message(a, true, "baseline: the results are still being computed; press b again");
        return APP_REACT_NONE;
    }
    if (!a->result_ok) {
        state_message(a, true, "baseline: the current scenario has no results to pin (%s)", a->result_error);
        return APP_REACT_NONE;
    }
    bool again = a->base_ok;
    a->base = a->result;
    a->base_ok = true;
    char mode[64];
    mode_phrase(&a->cur, mode, sizeof mode);
    snprintf(a->base_label, sizeof a->base_label, "%.120s%s, %s", a->preset_name, state_modified(a) ? " as edited" : "",
             mode);
    state_message(a, false, "baseline %s: %s (:baseline off clears)", again ? "moved here" : "pinned", a->base_label);
    return APP_REACT_NONE;
}

app_reaction actions_baseline_off(app_state *a)
{
    if (!a->base_ok) {
        state_message(a, false, "no baseline pinned (b pins the current results)");
        return APP_REACT_NONE;
    }
    a->base_ok = false;
    state_message(a, false, "baseline %s cleared", a->base_label);
    return APP_REACT_NONE;
}

app_reaction actions_baseline_preset(app_state *a, const char *ref)
{
    char path[PATH_MAX], err[1024];
    tt_preset *pr = malloc(sizeof *pr);
    tt_preset_errors *errs = malloc(sizeof *errs);
    tt_result *r = malloc(sizeof *r);
    app_reaction out = APP_REACT_NONE;
    if (!pr || !errs || !r) {
        state_message(a, true, "baseline %s: out of memory", ref);
        goto done;
    }
    if (strcmp(ref, APP_DEFAULT_PRESET) == 0) {   /* the built-in default, as :load takes it */
        tt_scenario_default(&pr->scenario);
        snprintf(path, sizeof path, "%s", APP_DEFAULT_PRESET);
    } else if (paths_resolve_preset(ref, path, sizeof path, err, sizeof err) != TT_OK) {
        state_message(a, true, "baseline unchanged: %s", err);
        goto done;
    }
    errs->count = 0;
    tt_status st = strcmp(ref, APP_DEFAULT_PRESET) == 0 ? TT_OK : tt_preset_load(path, pr, errs);
    if (st != TT_OK) {
        state_message(a, true, "baseline unchanged: %s%s", errs->count ? errs->message[0] : tt_strerror(st),
                      errs->count > 1 ? " (and more errors)" : "");
        goto done;
    }
    tt_issue issue[1];
    if (tt_scenario_validate(&pr->scenario, issue, 1) > 0) {
        state_message(a, true, "baseline unchanged: %s is not a valid scenario: %s", ref, issue[0].message);
        goto done;
    }
    st = tt_evaluate(&pr->scenario, r);
    if (st == TT_ERR_NO_SOLUTION) {
        state_message(a, true, "baseline unchanged: in %s the vehicle cannot turn: %s", ref, r->message);
        goto done;
    }
    if (st != TT_OK && st != TT_ERR_ACCURACY) {
        state_message(a, true, "baseline unchanged: %s has no results: %s", ref, r->message[0] ? r->message : tt_strerror(st));
        goto done;
    }
    a->base = *r;
    a->base_ok = true;
    char mode[64];
    mode_phrase(&pr->scenario, mode, sizeof mode);
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strlen(base);
    if (n > 4 && strcmp(base + n - 4, ".ini") == 0) n -= 4;
    snprintf(a->base_label, sizeof a->base_label, "preset %.*s, %s", (int)(n > 120 ? 120 : n), base, mode);
    if (strcmp(ref, APP_DEFAULT_PRESET) == 0) state_message(a, false, "baseline pinned: %s", a->base_label);
    else state_message(a, false, "baseline pinned: %s (%s)", a->base_label, path);
done:
    free(pr);
    free(errs);
    free(r);
    return out;
}

/* ---- explain ------------------------------------------------------------------- */

app_reaction actions_explain(app_state *a, const char *name)
{
    if (name && name[0]) {
        const char *known = explain_find(name);
        if (!known) {
            char err[600];
            explain_page probe;
            explain_build(&a->cur, NULL, name, ":explain", &probe, err, sizeof err);
            state_message(a, true, ":explain: %s", err);
            return APP_REACT_NONE;
        }
        snprintf(a->explain_name, sizeof a->explain_name, "%s", known);
    }
    a->explain_open = true;
    a->explain_built = false;
    a->explain_top = a->explain_left = 0;
    state_message(a, false, "explain %s (n/N: the next result; x or Esc closes)", a->explain_name);
    if (a->full_plot) {   /* the page needs the panels' layout back */
        a->full_plot = false;
        return APP_REACT_LAYOUT;
    }
    return APP_REACT_NONE;
}

app_reaction actions_explain_step(app_state *a, int dir)
{
    size_t n = 0, i = 0;
    const char *const *names = explain_names(&n);
    while (i < n && strcmp(names[i], a->explain_name) != 0) i++;
    /* skip the predicted-only results when they do not exist */
    for (size_t k = 0; k < n; k++) {
        i = (i + n + (size_t)(dir > 0 ? 1 : (int)n - 1)) % n;
        if (a->cur.model.kinematics == TT_KIN_PREDICTED || i + BATCH_E4_COLUMNS < n) break;
    }
    return actions_explain(a, names[i]);
}

app_reaction actions_explain_close(app_state *a)
{
    a->explain_open = false;
    state_message(a, false, "explain closed (x opens it again)");
    return APP_REACT_NONE;
}
