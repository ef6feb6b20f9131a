/* ui.c — the panel windows, the paint of one frame, the title, hint,
 * status and key bars, and reading keys: with the panels (ui_*.c) and
 * plots.c the only code that calls curses (term.c starts and stops it,
 * cmdline.c draws the line editor). */
#include "ui.h"

#include <stdio.h>
#include <string.h>

#include "cmdline.h"
#include "keys.h"
#include "textw.h"
#include "ui_parts.h"

static WINDOW *w_title, *w_params, *w_results, *w_plot, *w_hint, *w_status, *w_keybar, *w_full;
static WINDOW *w_ask;    /* a long question over the rows above the status line (paint_question) */
static bool covered;     /* w_ask was shown: the windows under it are painted again */
/* Keys are read from a pad: wgetch on a window would refresh it first and
 * paint it over the panels. */
static WINDOW *w_input;

static void del(WINDOW **w)
{
    if (*w) delwin(*w);
    *w = NULL;
}

void ui_destroy(void)
{
    del(&w_title); del(&w_params); del(&w_results); del(&w_plot);
    del(&w_hint); del(&w_status); del(&w_keybar); del(&w_full); del(&w_ask);
}

static void touch(WINDOW *w)
{
    if (w) touchwin(w);
}

static void touch_all(void)
{
    touch(w_title); touch(w_params); touch(w_results); touch(w_plot);
    touch(w_hint); touch(w_status); touch(w_keybar); touch(w_full);
}

static WINDOW *mk(layout_rect r)
{
    if (r.h <= 0 || r.w <= 0) return NULL;
    WINDOW *w = newwin(r.h, r.w, r.y, r.x);
    if (w) leaveok(w, TRUE);
    return w;
}

void ui_rebuild(app_state *a)
{
    ui_destroy();
    layout_compute(LINES, COLS, a->full_plot, &a->lay);
    w_full = newwin(LINES, COLS, 0, 0);
    if (w_full) leaveok(w_full, TRUE);
    if (a->lay.too_small) return;
    w_title = mk(a->lay.title);
    w_params = mk(a->lay.params);
    w_results = mk(a->lay.results);
    w_plot = mk(a->lay.plot);
    w_hint = mk(a->lay.hint);
    w_status = mk(a->lay.status);
    w_keybar = mk(a->lay.keybar);
    if (w_status) leaveok(w_status, FALSE);   /* the command line shows the cursor */
}

WINDOW *ui_input_window(void)
{
    if (!w_input) {
        w_input = newpad(1, 1);
        if (w_input) keypad(w_input, TRUE);
    }
    return w_input ? w_input : stdscr;
}

int ui_read_key(int timeout_ms)
{
    WINDOW *in = ui_input_window();
    wtimeout(in, timeout_ms);
    return wgetch(in);
}

bool ui_key_waiting(void)
{
    WINDOW *in = ui_input_window();
    wtimeout(in, 0);
    int next = wgetch(in);
    if (next == ERR) return false;
    ungetch(next);
    return true;
}

void ui_redraw_all(void) { clearok(curscr, TRUE); }

static void out(WINDOW *w)
{
    if (w) wnoutrefresh(w);
}

/* One frame into the virtual screen; ui_paint flushes it. */
static void paint_frame(app_state *a)
{
    bool editing = a->mode == APP_MODE_EDIT || a->mode == APP_MODE_COMMAND || a->mode == APP_MODE_SAVEAS;
    if (a->lay.too_small || (!w_params && !a->lay.full_plot)) {
        curs_set(0);
        if (w_full) { ui_paint_too_small(w_full, a); out(w_full); }
        return;
    }
    if (editing && a->line_return == APP_MODE_REPORT) {
        /* a command typed over a report: the report stays, the line below it */
        ui_paint_report(w_full, a);
        ui_paint_status(w_status, a);
        touchwin(w_status);
        out(w_full); out(w_status);
        curs_set(1);
        return;
    }
    if (a->explain_open && !a->lay.full_plot && a->mode != APP_MODE_HELP && a->mode != APP_MODE_LOAD &&
        a->mode != APP_MODE_REPORT) {
        ui_paint_explain(w_full, a);
        ui_paint_title(w_title, a);
        ui_paint_hint(w_hint, a);
        ui_paint_explain_hint(w_hint, a);
        ui_paint_explain_keybar(w_keybar, a);
        ui_paint_status(w_status, a);
        touchwin(w_title); touchwin(w_hint); touchwin(w_keybar); touchwin(w_status);
        out(w_full); out(w_title); out(w_hint); out(w_keybar);
        if (ui_explain_left(a) > 0) {
            ui_paint_params(w_params, a);
            touchwin(w_params);
            out(w_params);
        }
        out(w_status);
        curs_set(editing ? 1 : 0);
        return;
    }
    if (a->mode == APP_MODE_HELP || a->mode == APP_MODE_LOAD || a->mode == APP_MODE_REPORT) {
        curs_set(0);
        if (a->mode == APP_MODE_HELP) ui_paint_help(w_full, a);
        else if (a->mode == APP_MODE_REPORT) ui_paint_report(w_full, a);
        else ui_paint_presets(w_full, a);
        out(w_full);
        return;
    }
    if (a->lay.full_plot) {           /* 'z': the plot and the status line only */
        touchwin(w_plot);
        ui_paint_plot(w_plot, a);
        ui_paint_status(w_status, a);
        out(w_plot);
        out(w_status);
        curs_set(editing ? 1 : 0);
        return;
    }
    ui_paint_title(w_title, a);
    ui_paint_params(w_params, a);
    ui_paint_results(w_results, a);
    ui_paint_plot(w_plot, a);
    ui_paint_hint(w_hint, a);
    ui_paint_keybar(w_keybar, a);
    ui_paint_status(w_status, a);   /* last: it holds the cursor while editing */
    /* w_full may have been the last painted window (help, too small): its
     * stale content must not hide the panels */
    touchwin(w_title);
    out(w_title); out(w_params); out(w_results); out(w_plot); out(w_hint); out(w_keybar);
    out(w_status);
    curs_set(editing ? 1 : 0);
}

/* A question (APP_MODE_ASK) longer than the status line, whole: wrapped
 * over as many rows as it needs, from the status line up over the hint
 * rows and, if need be, the panels' last rows, so the question and its
 * answers are never cut (ui_paint_status shows one that fits). */
static void paint_question(app_state *a)
{
    del(&w_ask);
    if (a->mode != APP_MODE_ASK) return;
    char all[sizeof a->messages[0].text], shown[4096];
    state_question_text(a, all, sizeof all);
    textw_shown(all, a->caps.utf8, shown, sizeof shown);
    const int wd = COLS, last = a->lay.too_small || !w_status ? LINES - 1 : a->lay.status.y;
    if (wd < 1 || last < 0) return;
    size_t at[64];
    int n = 0;
    for (size_t p = 0; shown[p] && n < 64 && n <= last;) {
        at[n++] = p;
        p += textw_line_bytes(shown + p, wd);
        while (shown[p] == ' ') p++;
    }
    if (n <= 1 && !a->lay.too_small) return;
    w_ask = newwin(n, wd, last - n + 1, 0);
    if (!w_ask) return;
    leaveok(w_ask, TRUE);
    ui_set(w_ask, ui_attr(UI_ATTR_ERROR));
    for (int r = 0; r < n; r++) {
        size_t end = r + 1 < n ? at[r + 1] : strlen(shown);
        while (end > at[r] && shown[end - 1] == ' ') end--;
        char line[4096];
        snprintf(line, sizeof line, "%.*s", (int)(end - at[r]), shown + at[r]);
        ui_fill_row(w_ask, r, 0, wd);
        ui_put(w_ask, r, 0, line, wd, a->caps.utf8);
    }
    ui_set(w_ask, A_NORMAL);
    wnoutrefresh(w_ask);
    covered = true;
}

void ui_paint(app_state *a)
{
    if (covered) {   /* the rows a question covered are painted again */
        touch_all();
        covered = false;
    }
    paint_frame(a);
    paint_question(a);
    doupdate();
}

void ui_paint_too_small(WINDOW *w, const app_state *a)
{
    werase(w);
    int h = getmaxy(w), wd = getmaxx(w);
    char l1[128], l2[128], l3[128];
    snprintf(l1, sizeof l1, "Terminal too small");
    snprintf(l2, sizeof l2, "need %dx%d, have %dx%d", LAYOUT_MIN_COLS, LAYOUT_MIN_LINES, a->lay.cols, a->lay.lines);
    snprintf(l3, sizeof l3, "enlarge the window; q quits");
    const char *ls[3] = { l1, l2, l3 };
    for (int i = 0; i < 3; i++) {
        int len = (int)strlen(ls[i]);
        int x = (wd - len) / 2;
        if (x < 0) x = 0;
        int y = h / 2 - 1 + i;
        if (y < 0 || y >= h) continue;
        if (i == 0) wattron(w, A_BOLD);
        ui_put(w, y, x, ls[i], wd - x, a->caps.utf8);
        if (i == 0) wattroff(w, A_BOLD);
    }
}

/* ---- bars ----------------------------------------------------------------- */

static const char *mode_word(const app_state *a)
{
    const tt_param *p = tt_param_find("turn.mode");
    if (!p) return "";
    int m = (int)tt_param_get(&a->cur, p);
    return m >= 0 && p->choices[m] ? p->choices[m] : "";
}

void ui_paint_title(WINDOW *w, const app_state *a)
{
    int wd = getmaxx(w);
    ui_set(w, ui_attr(UI_ATTR_BAR));
    ui_fill_row(w, 0, 0, wd);
    char t[512];
    const tt_param *dir = tt_param_find("turn.direction");
    int d = dir ? (int)tt_param_get(&a->cur, dir) : 0;
    bool straight = a->cur.turn.mode == TT_MODE_STRAIGHT;
    snprintf(t, sizeof t, " trackturn %s — preset: %s%s%s — %s%s%s%s", TT_VERSION, a->preset_name,
             a->preset_shadows ? " (yours, shadows shipped)" : "", state_modified(a) ? " [modified]" : "",
             mode_word(a), straight ? " running" : " turn",
             dir && a->cur.turn.mode != TT_MODE_STRAIGHT ? ", " : "",
             dir && a->cur.turn.mode != TT_MODE_STRAIGHT ? dir->choices[d] : "");
    ui_put(w, 0, 0, t, wd, a->caps.utf8);
    const char *kin = a->cur.model.kinematics == TT_KIN_PREDICTED ? "predicted slips [ext E4] "
                                                                  : "paper's model ";
    int kw = textw_width(kin);
    if (textw_width(t) + kw + 2 < wd) ui_put(w, 0, wd - kw, kin, kw, a->caps.utf8);
    ui_set(w, A_NORMAL);
}

void ui_paint_hint(WINDOW *w, const app_state *a)
{
    int wd = getmaxx(w);
    werase(w);
    char t[1024];
    const char *matches = cmdline_matches_text();
    if ((a->mode == APP_MODE_COMMAND || a->mode == APP_MODE_EDIT || a->mode == APP_MODE_SAVEAS) && matches[0]) {
        snprintf(t, sizeof t, "Tab: %s", matches);
        /* the candidates may fill both hint rows; cut the first at a blank */
        size_t n = textw_prefix_bytes(t, wd);
        if (t[n]) {
            size_t sp = n;
            while (sp > 0 && t[sp] != ' ') sp--;
            if (sp > 0) n = sp;
        }
        char first[1024];
        snprintf(first, sizeof first, "%.*s", (int)n, t);
        ui_put(w, 0, 0, first, wd, a->caps.utf8);
        ui_put(w, 1, 5, t + n + (t[n] == ' '), wd - 5, a->caps.utf8);
        return;
    }
    const tt_param *p = a->mode == APP_MODE_EDIT && a->editing ? a->editing : fields_selected(&a->form);
    if (!p) return;
    char range[160];
    tt_param_range_text(p, range, sizeof range);
    snprintf(t, sizeof t, "%s%s%s: %s%s", p->label, p->symbol[0] ? " " : "", p->symbol, p->hint,
             (p->flags & TT_PARAM_EXTENSION) ? " [extension, not in the paper]" : "");
    ui_put(w, 0, 0, t, wd, a->caps.utf8);
    const char *sep = a->caps.utf8 ? " · " : " | ";
    const char *why = tt_param_inactive_reason(&a->cur, p);
    if (why) {
        /* dim alone says nothing: say that it does not act here, and why */
        snprintf(t, sizeof t, "does not act here: %s%s%s", why, sep, p->key);
        ui_put(w, 1, 0, t, wd, a->caps.utf8);
        return;
    }
    snprintf(t, sizeof t, "%s%sdefault: %s%s%s", range, sep, p->default_note, sep, p->key);
    ui_set(w, A_DIM);
    ui_put(w, 1, 0, t, wd, a->caps.utf8);
    ui_set(w, A_NORMAL);
}

void ui_paint_busy(const app_state *a)
{
    if (!w_status) return;
    ui_paint_status(w_status, a);
    curs_set(0);
    wnoutrefresh(w_status);
    doupdate();
}

void ui_paint_status(WINDOW *w, const app_state *a)
{
    int wd = getmaxx(w);
    if (a->busy[0]) {
        /* the work cut to what is left of the line, the time and the way out whole */
        char t[80];
        snprintf(t, sizeof t, " — %d s; any key stops it", (int)a->busy_s);
        werase(w);
        int x = ui_put(w, 0, 0, a->busy, wd - textw_width(t), a->caps.utf8);
        ui_put(w, 0, x, t, wd - x, a->caps.utf8);
        return;
    }
    if (a->mode == APP_MODE_EDIT || a->mode == APP_MODE_COMMAND || a->mode == APP_MODE_SAVEAS) {
        cmdline_draw(w, a->caps.utf8);
        return;
    }
    werase(w);
    if (a->mode == APP_MODE_ASK) {
        /* a question longer than this line is shown whole over the rows
         * above it too (paint_question) */
        char q[sizeof a->messages[0].text];
        state_question_text(a, q, sizeof q);
        ui_set(w, ui_attr(UI_ATTR_ERROR));
        ui_put(w, 0, 0, q, wd, a->caps.utf8);
        ui_set(w, A_NORMAL);
        return;
    }
    if (a->status_error) ui_set(w, ui_attr(UI_ATTR_ERROR));
    char shown[1024];
    textw_shown(a->status, a->caps.utf8, shown, sizeof shown);
    if (textw_width(shown) <= wd) {
        ui_put(w, 0, 0, a->status, wd, a->caps.utf8);
        ui_set(w, A_NORMAL);
        return;
    }
    /* a message that does not fit says where the rest is (:messages);
     * ui_put ends the cut text in its own "…", so the note needs none */
    const char *more = "M shows all";
    int mw = textw_width(more);
    ui_put(w, 0, 0, a->status, wd - mw - 1, a->caps.utf8);
    ui_set(w, A_BOLD);
    ui_put(w, 0, wd - mw, more, mw, a->caps.utf8);
    ui_set(w, A_NORMAL);
}

/* htop-style: key name plain, its label on the bar colour, from keys.c's table */
void ui_paint_keybar(WINDOW *w, const app_state *a)
{
    int wd = getmaxx(w);
    werase(w);
    size_t n = 0;
    const keys_binding *t = keys_table(&n);
    int x = 0;
    for (int f = 1; f <= 12; f++) {
        for (size_t i = 0; i < n; i++) {
            if (t[i].key != KEY_F(f) || !t[i].bar) continue;
            int need = (int)(strlen(t[i].name) + strlen(t[i].bar)) + 1;
            if (x + need > wd) break;
            ui_set(w, ui_attr(UI_ATTR_BARKEY));
            x += ui_put(w, 0, x, t[i].name, wd - x, a->caps.utf8);
            ui_set(w, ui_attr(UI_ATTR_BAR));
            x += ui_put(w, 0, x, t[i].bar, wd - x, a->caps.utf8);
            ui_set(w, A_NORMAL);
            x += ui_put(w, 0, x, " ", wd - x, a->caps.utf8);
        }
    }
    const char *more = " Enter edit  +/- step  p plot  z full plot  : command  ? help";
    if (x + textw_width(more) < wd) {
        ui_set(w, A_DIM);
        ui_put(w, 0, x, more, wd - x, a->caps.utf8);
        ui_set(w, A_NORMAL);
    }
}
