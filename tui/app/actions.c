/* actions.c — the actions of keys and commands on the state (actions.h). */
#include "actions.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* ---- values ------------------------------------------------------------------- */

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
    state_set_scenario(a, tmp);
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
    if (!(r & APP_REACT_RECOMPUTE)) return r;
    char shown[96];
    tt_param_format(p, &a->cur, shown, sizeof shown);
    state_message(a, false, "%s = %s", p->key, shown);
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
    state_set_scenario(a, &ref);
    state_message(a, false, "all values back to the preset '%s'", a->preset_name);
    return APP_REACT_RECOMPUTE;
}

app_reaction actions_plot_show(app_state *a, app_view view)
{
    a->view = view;
    state_message(a, false, "plot: %s", state_view_name(view));
    return APP_REACT_NONE;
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

bool actions_load_into(app_state *a, const char *ref, char *err, size_t errlen)
{
    char shipped[PATH_MAX], path[PATH_MAX];
    if (paths_resolve_preset(ref, path, sizeof path, err, errlen) != TT_OK)
        return false;
    if (paths_shipped_presets(shipped, sizeof shipped) != TT_OK)
        shipped[0] = '\0';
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
    set_name_from_path(a, path);
    char defaulted[512];
    tt_preset_defaulted_text(pr, defaulted, sizeof defaulted);
    if (defaulted[0]) snprintf(err, errlen, "built-in defaults used for: %s", defaulted);
    else err[0] = '\0';
    free(pr); free(errs);
    return true;
}

app_reaction actions_load(app_state *a, const char *ref)
{
    char err[1024];
    if (!actions_load_into(a, ref, err, sizeof err)) {
        state_message(a, true, "load %s: %s", ref, err);
        return APP_REACT_NONE;
    }
    tt_scenario loaded = a->cur;
    state_set_scenario(a, &loaded);
    if (err[0]) state_message(a, false, "loaded %s; %s", a->preset_name, err);
    else state_message(a, false, "loaded %s (%s)", a->preset_name, a->preset_path);
    return APP_REACT_RECOMPUTE;
}

app_reaction actions_request_load(app_state *a, const char *ref)
{
    if (!state_modified(a)) return actions_load(a, ref);
    snprintf(a->pending_load, sizeof a->pending_load, "%s", ref);
    a->mode = APP_MODE_LOAD_ASK;
    return APP_REACT_NONE;
}

app_reaction actions_answer_load(app_state *a, bool yes)
{
    a->mode = APP_MODE_NORMAL;
    if (yes) return actions_load(a, a->pending_load);
    state_message(a, false, "load cancelled; your changes are still here");
    return APP_REACT_NONE;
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
    a->mode = mode;
    snprintf(a->line.prompt, sizeof a->line.prompt, "%s", prompt);
    snprintf(a->line.prefill, sizeof a->line.prefill, "%s", prefill ? prefill : "");
    a->line.history = history;
    a->line.complete = complete;
    return APP_REACT_LINE;
}

static app_reaction begin_saveas(app_state *a)
{
    const char *suggest = a->preset_path[0] ? a->preset_name : "my-scenario";
    return begin_line(a, APP_MODE_SAVEAS, "Save as (name or path): ", suggest, false, APP_COMPLETE_FILES);
}

/* A save that succeeded: quit when it was asked for by the quit question. */
static app_reaction saved(app_state *a)
{
    return a->quit_after_save ? APP_REACT_QUIT : APP_REACT_NONE;
}

app_reaction actions_save(app_state *a)
{
    if (!a->preset_path[0] || a->preset_shipped) return begin_saveas(a);
    char err[512];
    bool patched = false;
    tt_status st = tt_preset_save(a->preset_path, &a->cur, &a->meta, &patched, err, sizeof err);
    if (st != TT_OK) {
        state_message(a, true, "save %s failed: %s (nothing changed on disk)", a->preset_path, err);
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    a->ref = a->cur;
    state_message(a, false, "saved %s%s", a->preset_path, patched ? " (comments and layout kept)" : "");
    return saved(a);
}

static bool name_ok(const char *s)
{
    if (!s[0] || s[0] == '.') return false;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '-' && *s != '_' && *s != '.') return false;
    return true;
}

app_reaction actions_save_as(app_state *a, const char *ref)
{
    char path[PATH_MAX], err[512];
    if (tt_preset_is_path(ref)) {
        snprintf(path, sizeof path, "%s", ref);
    } else {
        if (!name_ok(ref)) {
            state_message(a, true, "save as '%s': a preset name uses letters, digits, '-', '_' and '.' "
                          "(or give a path with '/')", ref);
            a->quit_after_save = false;
            return APP_REACT_NONE;
        }
        char dir[PATH_MAX];
        if (paths_make_user_presets(dir, sizeof dir, err, sizeof err) != TT_OK) {
            state_message(a, true, "save as %s: %s", ref, err);
            a->quit_after_save = false;
            return APP_REACT_NONE;
        }
        if (strlen(dir) + strlen(ref) + 6 > sizeof path) {
            state_message(a, true, "save as: the path is too long");
            return APP_REACT_NONE;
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
        state_message(a, true, "save as %s failed: %s", path, err);
        a->quit_after_save = false;
        return APP_REACT_NONE;
    }
    a->meta = meta;
    a->ref = a->cur;
    snprintf(a->preset_path, sizeof a->preset_path, "%s", path);
    a->preset_shipped = false;
    set_name_from_path(a, path);
    a->npresets = paths_list_presets(a->presets, APP_MAX_PRESETS);
    state_message(a, false, "saved %s", path);
    return saved(a);
}

app_reaction actions_request_quit(app_state *a)
{
    if (!state_modified(a)) return APP_REACT_QUIT;
    a->mode = APP_MODE_QUIT_ASK;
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
    if (!tt_param_is_active(&a->cur, p))
        state_message(a, false, "note: %s does not matter in the current mode", p->key);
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
    if (r & APP_REACT_RECOMPUTE) {
        char shown[96];
        tt_param_format(p, &a->cur, shown, sizeof shown);
        state_message(a, false, "%s = %s", p->key, shown);
    }
    return r;
}

app_reaction actions_begin_command(app_state *a)
{
    return begin_line(a, APP_MODE_COMMAND, ":", NULL, true, APP_COMPLETE_COMMAND);
}
