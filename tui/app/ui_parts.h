/* ui_parts.h — internal to the ui_*.c painters: attributes and drawing
 * primitives (ui_draw.c) and the per-panel painting functions (ui.c,
 * ui_params.c, ui_results.c, ui_overlay.c). */
#ifndef TT_UI_PARTS_H
#define TT_UI_PARTS_H

#include <curses.h>
#include "state.h"

typedef enum {
    UI_ATTR_BAR,        /* title bar, key bar labels */
    UI_ATTR_BARKEY,     /* key bar key names */
    UI_ATTR_HEADING,    /* section headings */
    UI_ATTR_SELECTED,   /* selected field */
    UI_ATTR_INACTIVE,   /* field that does not matter in this mode */
    UI_ATTR_MODIFIED,   /* '*' marker */
    UI_ATTR_ERROR,      /* error messages */
    UI_ATTR_EXT,        /* extension labels */
    UI_ATTR_VALUE,      /* result numbers */
    UI_ATTR_COUNT
} ui_attr_kind;

attr_t ui_attr(ui_attr_kind k);
/* wattrset with an attr_t (the curses macro wants an int). */
void ui_set(WINDOW *w, attr_t attr);
/* Draw text (transliterated unless UTF-8) at y,x, cut to maxw columns.
 * Returns the number of columns drawn. */
int ui_put(WINDOW *w, int y, int x, const char *s, int maxw, bool utf8);
/* Fill a row with blanks in the current attribute. */
void ui_fill_row(WINDOW *w, int y, int x, int width);

void ui_paint_params(WINDOW *w, const app_state *a);
void ui_paint_results(WINDOW *w, const app_state *a);
void ui_paint_plot(WINDOW *w, app_state *a);
void ui_paint_title(WINDOW *w, const app_state *a);
void ui_paint_hint(WINDOW *w, const app_state *a);
void ui_paint_status(WINDOW *w, const app_state *a);
void ui_paint_keybar(WINDOW *w, const app_state *a);
void ui_paint_help(WINDOW *w, app_state *a);
void ui_paint_presets(WINDOW *w, app_state *a);
void ui_paint_report(WINDOW *w, app_state *a);
void ui_paint_too_small(WINDOW *w, const app_state *a);
/* The explain page over the panel rows of w (the full window), and its key line. */
void ui_paint_explain(WINDOW *w, app_state *a);
void ui_paint_explain_keybar(WINDOW *w, const app_state *a);
/* The first hint row over the page: which field +/- steps (after ui_paint_hint). */
void ui_paint_explain_hint(WINDOW *w, const app_state *a);
/* The column the page starts at (the parameter form stays left of it when wide). */
int ui_explain_left(const app_state *a);

#endif
