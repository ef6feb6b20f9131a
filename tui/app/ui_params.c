/* ui_params.c — the parameter panel: section headings, then one row per
 * field: marker, label, value, unit (and the short hint when wide).
 *
 * Columns, from the left: the changed marker '*', the label, the value
 * (numbers right-aligned), the unit; from 170 columns the hint. The last
 * two columns are kept for the scroll markers (^ v) and one blank, so
 * nothing of this panel ever touches the text of the panel beside it, and
 * every text that does not fit is cut with "…", never silently. */
#include <stdio.h>
#include <string.h>

#include "textw.h"
#include "ui_parts.h"

enum {
    PARAMS_VALW = 7,      /* numbers: "1000000", "-94.25", "692.15" */
    PARAMS_UNITW = 10,    /* "kN/m^(n+1)" */
    PARAMS_RIGHT = 2      /* scroll marker column and the blank before the next panel */
};

void ui_paint_params(WINDOW *w, const app_state *a)
{
    int h = getmaxy(w), wd = getmaxx(w);
    werase(w);
    fields_form *form = (fields_form *)&a->form;   /* scrolling is view state */
    fields_scroll(form, h);
    const bool u = a->caps.utf8;
    const int end = wd - PARAMS_RIGHT;              /* text stays left of this column */
    int labw = end - 1 - 1 - PARAMS_VALW - 1 - PARAMS_UNITW;
    if (a->lay.inline_hints) labw = 26;
    const int vx = 1 + labw + 1;                    /* value column */
    const int ux = vx + PARAMS_VALW + 1;            /* unit column */
    for (int row = 0; row < h; row++) {
        size_t i = form->top + (size_t)row;
        if (i >= form->nrows) break;
        const fields_row *r = &form->rows[i];
        char text[512];
        if (r->param == NULL) {
            ui_set(w, ui_attr(UI_ATTR_HEADING));
            int used = textw_cut(fields_section_title(r->section), end, u, text, sizeof text);
            ui_put(w, row, 0, text, end, u);
            ui_set(w, A_NORMAL);
            const char *legend = "* = changed";
            int lw = (int)strlen(legend);
            if (row == 0 && form->top == 0 && used + 2 + lw <= end)
                ui_put(w, row, end - lw, legend, lw, u);
            continue;
        }
        const tt_param *p = r->param;
        bool sel = i == form->selected;
        bool active = tt_param_is_active(&a->cur, p);
        bool changed = fields_differs(p, &a->cur, &a->ref);
        attr_t base = active ? A_NORMAL : ui_attr(UI_ATTR_INACTIVE);
        if (sel) base |= ui_attr(UI_ATTR_SELECTED);
        ui_set(w, changed ? ui_attr(UI_ATTR_MODIFIED) : A_NORMAL);
        mvwaddch(w, row, 0, changed ? '*' : ' ');
        ui_set(w, base);
        ui_fill_row(w, row, 1, end - 1);
        char value[96], unit[48];
        if (p->quantity == TT_Q_CHOICE) {
            tt_param_format(p, &a->cur, value, sizeof value);
            unit[0] = '\0';
        } else {
            tt_param_format_number(p, tt_param_get(&a->cur, p), value, sizeof value);
            snprintf(unit, sizeof unit, "%s", p->unit ? p->unit : "");
        }
        /* the label may use the blanks left of a short right-aligned number */
        int vw = textw_width(value);
        int vstart = p->quantity == TT_Q_CHOICE ? vx : vx + (PARAMS_VALW - vw > 0 ? PARAMS_VALW - vw : 0);
        if (vstart + vw > ux - 1 && p->quantity != TT_Q_CHOICE) vstart = ux - 1 - vw;   /* a long number moves left */
        if (vstart < 2) vstart = 2;
        fields_label_fit(p, vstart - 1 - 1, u, text, sizeof text);
        ui_put(w, row, 1, text, vstart - 2, u);
        if (p->quantity == TT_Q_CHOICE) {
            textw_cut(value, end - vx, u, text, sizeof text);
            ui_put(w, row, vx, text, end - vx, u);
        } else {
            ui_put(w, row, vstart, value, end - vstart, u);
            textw_cut(unit, end - ux, u, text, sizeof text);
            ui_put(w, row, ux, text, end - ux, u);
        }
        if (a->lay.inline_hints) {
            int hx = ux + PARAMS_UNITW + 1;
            char hint[256];
            snprintf(hint, sizeof hint, "%s%s", p->hint, (p->flags & TT_PARAM_EXTENSION) ? " [ext]" : "");
            if (!sel) wattron(w, A_DIM);
            textw_cut(hint, end - hx, u, text, sizeof text);
            ui_put(w, row, hx, text, end - hx, u);
            if (!sel) wattroff(w, A_DIM);
        }
        ui_set(w, A_NORMAL);
    }
    /* scroll indicators, in their own column: never against the next panel */
    if (form->top > 0) mvwaddstr(w, 0, wd - 2, "^");
    if (form->top + (size_t)h < form->nrows) mvwaddstr(w, h - 1, wd - 2, "v");
}
