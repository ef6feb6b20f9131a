/* ui_params.c — the parameter panel: section headings, then one row per
 * field: marker, label, value, unit (and the short hint when wide). */
#include <stdio.h>
#include <string.h>

#include "textw.h"
#include "ui_parts.h"

void ui_paint_params(WINDOW *w, const app_state *a)
{
    int h = getmaxy(w), wd = getmaxx(w);
    werase(w);
    fields_form *form = (fields_form *)&a->form;   /* scrolling is view state */
    fields_scroll(form, h);
    const int valw = 10, unitw = 10;
    int labw = wd - 2 - valw - 1 - unitw - 1;   /* one blank column before the next panel */
    if (a->lay.inline_hints) labw = 26;
    for (int row = 0; row < h; row++) {
        size_t i = form->top + (size_t)row;
        if (i >= form->nrows) break;
        const fields_row *r = &form->rows[i];
        if (r->param == NULL) {
            ui_set(w, ui_attr(UI_ATTR_HEADING));
            ui_put(w, row, 0, fields_section_title(r->section), wd, a->caps.utf8);
            ui_set(w, A_NORMAL);
            if (row == 0 && form->top == 0) {
                ui_set(w, A_DIM);
                const char *legend = "* = changed";
                ui_put(w, row, wd - (int)strlen(legend), legend, (int)strlen(legend), a->caps.utf8);
                ui_set(w, A_NORMAL);
            }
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
        ui_fill_row(w, row, 1, wd - 1);
        char label[128];
        snprintf(label, sizeof label, "%s", p->label);
        int lw = textw_width(label);
        if (lw > labw) {   /* cut with an ellipsis rather than mid-word silence */
            size_t cut = textw_prefix_bytes(label, labw - 1);
            snprintf(label + cut, sizeof label - cut, "%s", a->caps.utf8 ? "…" : "~");
        }
        ui_put(w, row, 1, label, labw, a->caps.utf8);
        char value[96], unit[48];
        if (p->quantity == TT_Q_CHOICE) {
            tt_param_format(p, &a->cur, value, sizeof value);
            unit[0] = '\0';
        } else {
            tt_param_format_number(p, tt_param_get(&a->cur, p), value, sizeof value);
            snprintf(unit, sizeof unit, "%s", p->unit ? p->unit : "");
        }
        int vx = 1 + labw + 1;
        int vw = textw_width(value);
        if (p->quantity == TT_Q_CHOICE) {
            ui_put(w, row, vx, value, wd - vx, a->caps.utf8);
        } else {
            int pad = valw - vw > 0 ? valw - vw : 0;   /* numbers right-aligned */
            ui_put(w, row, vx + pad, value, valw, a->caps.utf8);
            ui_put(w, row, vx + valw + 1, unit, unitw, a->caps.utf8);
        }
        if (a->lay.inline_hints) {
            int hx = vx + valw + 1 + unitw + 1;
            wattron(w, A_DIM);
            char hint[256];
            snprintf(hint, sizeof hint, "%s%s", p->hint, (p->flags & TT_PARAM_EXTENSION) ? " [ext]" : "");
            ui_put(w, row, hx, hint, wd - hx, a->caps.utf8);
            wattroff(w, A_DIM);
        }
        ui_set(w, A_NORMAL);
    }
    /* scroll indicators */
    if (form->top > 0) mvwaddstr(w, 0, wd - 1, "^");
    if (form->top + (size_t)h < form->nrows) mvwaddstr(w, h - 1, wd - 1, "v");
}
