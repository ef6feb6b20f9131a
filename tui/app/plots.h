/* plots.h — a figure or the top view drawn into an ncurses window:
 * rendered on a canvas (tui/fig/render.h), then copied cell by cell with
 * the colour pair of each cell. */
#ifndef TT_PLOTS_H
#define TT_PLOTS_H

#include <stdbool.h>
#include <curses.h>
#include "figure.h"
#include "model.h"
#include "render.h"
#include "tornado.h"

typedef struct {
    bool utf8;   /* braille and box drawing allowed */
    bool color;  /* colour pairs may be used (false for NO_COLOR / monochrome) */
} plots_style;

/* Call once after start_color() (if colour is used): sets up the colour pairs plots use,
 * starting at pair number first_pair; returns the next free pair number. */
short plots_init_colors(short first_pair);

/* Draw a precomputed figure filling the whole window. */
void plots_draw_figure(WINDOW *win, const figure *fig, const plots_style *style);

/* Top view of both tracks and the turning centre with the lateral
 * shear stress or the ground pressure shaded over each contact patch. */
void plots_draw_topview(WINDOW *win, const tt_scenario *s, const tt_result *r, topview_field field,
                        const plots_style *style);

/* The sensitivity view's tornado chart (tornado.h). */
void plots_draw_tornado(WINDOW *win, const tornado *t, const plots_style *style);

#endif
