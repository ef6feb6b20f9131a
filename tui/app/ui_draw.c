/* ui_draw.c — the painters' attributes and drawing primitives
 * (ui_parts.h), below every panel. */
#include "ui_parts.h"

#include "plots.h"
#include "ui.h"
#include "textw.h"

enum { PAIR_BAR = 1, PAIR_BARKEY, PAIR_HEADING, PAIR_MODIFIED, PAIR_ERROR, PAIR_EXT, PAIR_PLOTS };

static attr_t ui_attrs[UI_ATTR_COUNT];

void ui_init(const term_caps *caps)
{
    if (caps->color) {
        init_pair(PAIR_BAR, COLOR_BLACK, COLOR_CYAN);
        init_pair(PAIR_BARKEY, COLOR_WHITE, -1);
        init_pair(PAIR_HEADING, COLOR_CYAN, -1);
        init_pair(PAIR_MODIFIED, COLOR_YELLOW, -1);
        init_pair(PAIR_ERROR, COLOR_RED, -1);
        init_pair(PAIR_EXT, COLOR_MAGENTA, -1);
        plots_init_colors(PAIR_PLOTS);
        ui_attrs[UI_ATTR_BAR] = COLOR_PAIR(PAIR_BAR);
        ui_attrs[UI_ATTR_BARKEY] = COLOR_PAIR(PAIR_BARKEY) | A_BOLD;
        ui_attrs[UI_ATTR_HEADING] = COLOR_PAIR(PAIR_HEADING) | A_BOLD;
        ui_attrs[UI_ATTR_MODIFIED] = COLOR_PAIR(PAIR_MODIFIED) | A_BOLD;
        ui_attrs[UI_ATTR_ERROR] = COLOR_PAIR(PAIR_ERROR) | A_BOLD;
        ui_attrs[UI_ATTR_EXT] = COLOR_PAIR(PAIR_EXT);
    } else {
        /* monochrome / NO_COLOR: attributes only */
        ui_attrs[UI_ATTR_BAR] = A_REVERSE;
        ui_attrs[UI_ATTR_BARKEY] = A_BOLD;
        ui_attrs[UI_ATTR_HEADING] = A_BOLD | A_UNDERLINE;
        ui_attrs[UI_ATTR_MODIFIED] = A_BOLD;
        ui_attrs[UI_ATTR_ERROR] = A_BOLD;
        ui_attrs[UI_ATTR_EXT] = A_NORMAL;
    }
    ui_attrs[UI_ATTR_SELECTED] = A_REVERSE;
    ui_attrs[UI_ATTR_INACTIVE] = A_DIM;
    ui_attrs[UI_ATTR_VALUE] = A_BOLD;
}

attr_t ui_attr(ui_attr_kind k) { return ui_attrs[k]; }

void ui_set(WINDOW *w, attr_t attr)
{
    wattr_set(w, attr & ~A_COLOR, (short)PAIR_NUMBER(attr), NULL);
}

int ui_put(WINDOW *w, int y, int x, const char *s, int maxw, bool utf8)
{
    if (maxw <= 0) return 0;
    /* a text that does not fit ends in "…" ("..."): a cut never passes for the whole */
    char buf[1024];
    int cols = textw_cut(s, maxw, utf8, buf, sizeof buf);
    mvwaddstr(w, y, x, buf);
    return cols;
}

void ui_fill_row(WINDOW *w, int y, int x, int width)
{
    for (int i = 0; i < width; i++) mvwaddch(w, y, x + i, ' ');
}
