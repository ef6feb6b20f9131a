/* plots.c — figures and the top view drawn into an ncurses window
 * (plots.h). Everything is first drawn on a canvas by tui/fig/render.c,
 * then copied cell by cell into the window with the colour pair of each
 * cell. */
#include "plots.h"

#include "canvas.h"
#include "render.h"

/* ---- colours ------------------------------------------------------------ */

/* Colour of each index: outer tracks warm, inner tracks cool, M_d yellow;
 * every other depth of the slip plot a second hue (and its own mark and
 * dash, render.c: colour only helps). */
static short col_fg(int i)
{
    static const short track[2][FIGURE_STYLE_TRACKS] = {
        { COLOR_RED, COLOR_CYAN, COLOR_YELLOW }, { COLOR_MAGENTA, COLOR_BLUE, COLOR_YELLOW }
    };
    if (i < FIGURE_STYLE_COUNT)
        return track[FIGURE_STYLE_VARIANT(i) % 2][FIGURE_STYLE_TRACK(i)];
    switch (i) {
    case RENDER_COL_POS: return COLOR_RED;
    case RENDER_COL_NEG: return COLOR_BLUE;
    default: return COLOR_WHITE;
    }
}

/* The only state of this module: where our colour pairs start (0 = none
 * set up, draw without colour). It is set once at start-up. */
static short pair_base;

short plots_init_colors(short first_pair)
{
    if (first_pair <= 0 || !has_colors())
        return first_pair;
    short bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
    for (short i = 0; i < RENDER_COL_COUNT; i++)
        init_pair((short)(first_pair + i), col_fg(i), bg);
    pair_base = first_pair;
    return (short)(first_pair + RENDER_COL_COUNT);
}

/* Copy the canvas into the window. */
static void blit(WINDOW *win, const canvas *cv, const plots_style *st)
{
    bool color = st->color && pair_base > 0;
    for (int row = 0; row < cv->h; row++) {
        wmove(win, row, 0);
        for (int col = 0; col < cv->w; col++) {
            char cell[5];
            int ci;
            canvas_cell(cv, col, row, cell, &ci);
            /* bold, never dim: a projector washes dim text out */
            attr_t a = A_NORMAL;
            if (ci == RENDER_COL_TITLE || ci == RENDER_COL_MARK || (ci >= 0 && ci < FIGURE_STYLE_COUNT))
                a |= A_BOLD;
            if (color && ci >= 0 && ci < RENDER_COL_COUNT)
                a |= (attr_t)COLOR_PAIR(pair_base + ci);
            wattrset(win, (int)a);
            /* the last cell of the window: waddstr would wrap, which is harmless here */
            waddstr(win, cell);
        }
    }
    wattrset(win, A_NORMAL);
}

void plots_draw_figure(WINDOW *win, const figure *fig, const plots_style *style)
{
    int H, W;
    getmaxyx(win, H, W);
    werase(win);
    if (H < 1 || W < 1 || !fig)
        return;
    canvas cv;
    if (!canvas_init(&cv, W, H, style->utf8))
        return;
    render_figure(&cv, fig);
    blit(win, &cv, style);
    canvas_free(&cv);
}

void plots_draw_topview(WINDOW *win, const tt_scenario *s, const tt_result *r, topview_field field,
                        const plots_style *style)
{
    int H, W;
    getmaxyx(win, H, W);
    werase(win);
    if (H < 1 || W < 1 || !s)
        return;
    canvas cv;
    if (!canvas_init(&cv, W, H, style->utf8))
        return;
    render_topview(&cv, s, r, field);
    blit(win, &cv, style);
    canvas_free(&cv);
}

void plots_draw_tornado(WINDOW *win, const tornado *t, const plots_style *style)
{
    int H, W;
    getmaxyx(win, H, W);
    werase(win);
    if (H < 1 || W < 1 || !t)
        return;
    canvas cv;
    if (!canvas_init(&cv, W, H, style->utf8))
        return;
    tornado_render(&cv, t);
    blit(win, &cv, style);
    canvas_free(&cv);
}
