/* ui_overlay.c — the plot panel and the two full-screen views: help and
 * the preset list. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "help.h"
#include "plots.h"
#include "textw.h"
#include "ui_parts.h"

/* The sensitivity view: the rows computed so far, ranked (analysis.h). */
static void paint_tornado(WINDOW *w, app_state *a, const plots_style *st)
{
    int h = getmaxy(w), wd = getmaxx(w);
    if (!a->result_ok) {
        ui_put(w, h / 2, 1, a->no_turn ? "no sensitivity: the vehicle cannot turn here (E4)"
                                       : "no sensitivity: the scenario is not valid", wd - 2, a->caps.utf8);
        return;
    }
    analysis_request rq;
    state_analysis_request(a, &rq);
    if (!a->an || !analysis_current(a->an, &rq) || !a->an->sens_begun) {
        ui_put(w, h / 2, 1, a->an ? "sensitivity: computing…" : "sensitivity: out of memory", wd - 2,
               a->caps.utf8);
        return;
    }
    static tornado t;   /* large; painted from one thread */
    tornado_build(&t, &a->an->sens, (const double (*)[TT_OUT_COUNT])a->an->minus,
                  (const double (*)[TT_OUT_COUNT])a->an->plus, a->sens_result);
    plots_draw_tornado(w, &t, st);
}

void ui_paint_plot(WINDOW *w, app_state *a)
{
    if (!w) return;
    werase(w);
    int h = getmaxy(w), wd = getmaxx(w);
    if (h < 3) return;
    plots_style st = { a->caps.utf8, a->caps.color };
    if (!a->result_ok && state_view_is_top(a->view)) {
        ui_put(w, h / 2, 1, "top view: no valid operating point", wd - 2, a->caps.utf8);
        return;
    }
    if (state_view_is_top(a->view)) {
        plots_draw_topview(w, &a->cur, &a->result,
                           a->view == APP_VIEW_PRESSURE ? TOPVIEW_PRESSURE : TOPVIEW_SHEAR, &st);
        return;
    }
    if (a->view == APP_VIEW_SENSITIVITY) {
        paint_tornado(w, a, &st);
        return;
    }
    if (!a->fig_ok) {
        ui_put(w, h / 2, 1, a->no_turn ? "no plot: the vehicle cannot turn here (E4)"
                                       : "plot unavailable for this scenario", wd - 2, a->caps.utf8);
        return;
    }
    const figure *band = state_band_figure(a);
    plots_draw_figure(w, band ? band : &a->fig, &st);
}

void ui_paint_help(WINDOW *w, app_state *a)
{
    static help_text built, text;   /* large; built once, wrapped again when the width changes */
    static int wrapped_at = -1;
    static bool wrapped_utf8;
    werase(w);
    int h = getmaxy(w), wd = getmaxx(w);
    if (wrapped_at < 0) {
        size_t n = 0;
        const commands_entry *cmds = commands_table(&n);
        help_build(&built, cmds, n);
    }
    if (wrapped_at != wd - 2 || wrapped_utf8 != a->caps.utf8) {
        wrapped_at = wd - 2;
        wrapped_utf8 = a->caps.utf8;
        help_wrap(&built, wrapped_at, wrapped_utf8, &text);
    }
    int maxtop = (int)text.n - (h - 1);
    if (maxtop < 0) maxtop = 0;
    if (a->help_top > maxtop) a->help_top = maxtop;
    if (a->help_top < 0) a->help_top = 0;
    for (int row = 0; row < h - 1; row++) {
        size_t i = (size_t)(a->help_top + row);
        if (i >= text.n) break;
        ui_set(w, text.heading[i] ? ui_attr(UI_ATTR_HEADING) : A_NORMAL);
        ui_put(w, row, 1, text.line[i], wd - 2, a->caps.utf8);
    }
    ui_set(w, ui_attr(UI_ATTR_BAR));
    ui_fill_row(w, h - 1, 0, wd);
    char t[128];
    snprintf(t, sizeof t, " Help %d/%d — j/k/PgUp/PgDn scroll, Esc/q/F1 close", a->help_top + 1, maxtop + 1);
    ui_put(w, h - 1, 0, t, wd, a->caps.utf8);
    ui_set(w, A_NORMAL);
}

void ui_paint_presets(WINDOW *w, app_state *a)
{
    werase(w);
    int h = getmaxy(w), wd = getmaxx(w);
    ui_set(w, ui_attr(UI_ATTR_HEADING));
    ui_put(w, 0, 1, "Load a preset — Enter loads, Esc cancels (your presets first, then the shipped ones)",
           wd - 2, a->caps.utf8);
    ui_set(w, A_NORMAL);
    int rows = h - 3;
    if (a->npresets == 0) {
        char dir[PATH_MAX + 64];
        ui_put(w, 2, 2, "No presets found. Save one with F2 or :saveas NAME.", wd - 4, a->caps.utf8);
        snprintf(dir, sizeof dir, "(looked in your preset folder and the shipped one)");
        ui_put(w, 3, 2, dir, wd - 4, a->caps.utf8);
        return;
    }
    if (a->preset_sel < a->preset_top) a->preset_top = a->preset_sel;
    if (rows > 0 && a->preset_sel >= a->preset_top + (size_t)rows) a->preset_top = a->preset_sel - (size_t)rows + 1;
    for (int row = 0; row < rows; row++) {
        size_t i = a->preset_top + (size_t)row;
        if (i >= a->npresets) break;
        const paths_preset *e = &a->presets[i];
        /* measured as shown: a name or path in caret notation (a control
         * character in the file name) takes the columns it is shown in */
        char name[4 * TT_PRESET_NAME_MAX], path[4 * PATH_MAX];
        const int namew = textw_cut(e->name, 32, a->caps.utf8, name, sizeof name);   /* its file shows whole */
        textw_shown(e->path, a->caps.utf8, path, sizeof path);
        /* a path too long for its column keeps its end (the file name) and
         * starts with "…", so the files can still be told apart */
        const int room = wd - 2 - 1 - 32 - 1 - 16 - 1;
        const char *shown = path;
        char tail[sizeof path + 8];
        const char *mark = a->caps.utf8 ? "…" : "...";
        if (room > 4 && textw_width(path) > room) {
            const char *p = path;
            while (*p && textw_width(p) > room - textw_width(mark)) p++;
            while (*p && ((unsigned char)*p & 0xC0) == 0x80) p++;
            snprintf(tail, sizeof tail, "%s%s", mark, p);
            shown = tail;
        }
        const int pad = 32 - namew;
        char t[sizeof name + sizeof tail + 64];
        snprintf(t, sizeof t, " %s%*s %-16s %s", name, pad > 0 ? pad : 0, "",
                 e->shipped ? "shipped" : e->shadows ? "yours, shadows" : "yours", shown);
        ui_set(w, i == a->preset_sel ? ui_attr(UI_ATTR_SELECTED) : A_NORMAL);
        ui_fill_row(w, row + 2, 1, wd - 2);
        ui_put(w, row + 2, 1, t, wd - 2, a->caps.utf8);
        ui_set(w, A_NORMAL);
    }
    ui_set(w, ui_attr(UI_ATTR_BAR));
    ui_fill_row(w, h - 1, 0, wd);
    ui_put(w, h - 1, 0, " j/k move  Enter load  Esc cancel", wd, a->caps.utf8);
    ui_set(w, A_NORMAL);
}

/* A text report (the field check, E6) full screen: scrolls both ways, so
 * its wide table stays readable at 80 columns. */
void ui_paint_report(WINDOW *w, app_state *a)
{
    werase(w);
    int h = getmaxy(w), wd = getmaxx(w);
    const char *text = a->report ? a->report : "";
    size_t nlines = 0;
    for (const char *p = text; *p; p++) if (*p == '\n') nlines++;
    if (a->report_len && text[a->report_len - 1] != '\n') nlines++;
    int rows = h - 2;
    int maxtop = (int)nlines - rows;
    if (maxtop < 0) maxtop = 0;
    if (a->report_top > maxtop) a->report_top = maxtop;
    if (a->report_top < 0) a->report_top = 0;
    ui_set(w, ui_attr(UI_ATTR_HEADING));
    ui_put(w, 0, 1, a->report_title, wd - 2, a->caps.utf8);
    ui_set(w, A_NORMAL);
    if (a->report_plot && a->fc_fig_ok && a->report_kind == APP_REPORT_FIELDCHECK && h > 6) {
        WINDOW *sub = derwin(w, h - 2, wd, 1, 0);
        if (sub) {
            plots_style st = { a->caps.utf8, a->caps.color };
            plots_draw_figure(sub, &a->fc_fig, &st);
            delwin(sub);
        }
        ui_set(w, ui_attr(UI_ATTR_BAR));
        ui_fill_row(w, h - 1, 0, wd);
        char bar[600];
        if (a->report_status && a->status[0]) snprintf(bar, sizeof bar, " %s", a->status);
        else snprintf(bar, sizeof bar, " predicted against measured, 1:1 line (E6) — p table, :export FILE, Esc/q close");
        ui_put(w, h - 1, 0, bar, wd, a->caps.utf8);
        ui_set(w, A_NORMAL);
        return;
    }
    const char *p = text;
    bool in_warn = false;
    for (int i = 0; *p && i < a->report_top + rows; i++) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (i >= a->report_top) {
            char buf[1024];
            snprintf(buf, sizeof buf, "%.*s", (int)(n < sizeof buf ? n : sizeof buf - 1), p);
            const char *from = buf + textw_prefix_bytes(buf, a->report_left);
            bool cont = strncmp(buf, "     ", 5) == 0 && buf[5] != ' ';
            bool warn = strstr(buf, "WARNING") != NULL || strstr(buf, "not computed") != NULL ||
                        (in_warn && cont);
            bool head = buf[0] && buf[0] != ' ' && strchr(buf, ':') && !warn &&
                        (strncmp(buf, "Calibration", 11) == 0 || strncmp(buf, "Mean", 4) == 0 ||
                         strncmp(buf, "Field check", 11) == 0 || strncmp(buf, "Predicted", 9) == 0);
            ui_set(w, warn ? ui_attr(UI_ATTR_ERROR) : head ? ui_attr(UI_ATTR_HEADING) : A_NORMAL);
            ui_put(w, 1 + i - a->report_top, 1, from, wd - 2, a->caps.utf8);
            ui_set(w, A_NORMAL);
        }
        {
            bool cont = n > 5 && strncmp(p, "     ", 5) == 0 && p[5] != ' ';
            bool w_here = false;
            for (size_t k = 0; k + 7 <= n && !w_here; k++) w_here = strncmp(p + k, "WARNING", 7) == 0;
            in_warn = w_here || (in_warn && cont);
        }
        p = e ? e + 1 : p + n;
    }
    ui_set(w, ui_attr(UI_ATTR_BAR));
    ui_fill_row(w, h - 1, 0, wd);
    char t[600];
    bool fc = a->report_kind == APP_REPORT_FIELDCHECK && a->fc_fig_ok;
    if (a->report_status && a->status[0])   /* what a command typed here did (:export) */
        snprintf(t, sizeof t, " %s", a->status);
    else
        snprintf(t, sizeof t, " %d/%d — j/k PgUp/PgDn scroll, h/l sideways,%s : command, Esc/q close",
                 a->report_top + 1, maxtop + 1, fc ? " p plot, :export FILE," : "");
    if (a->report_status && a->status_error) ui_set(w, ui_attr(UI_ATTR_ERROR) | A_REVERSE);
    ui_put(w, h - 1, 0, t, wd, a->caps.utf8);
    ui_set(w, A_NORMAL);
}
