/* render.c — figures and the top view drawn on a canvas (render.h):
 * braille or ASCII, testable without a terminal. The interactive UI copies
 * the canvas into a curses window (tui/app/plots.c); nothing here knows
 * about curses.
 *
 * A figure reads without colour: every series has its own mark
 * (figure_style_mark), drawn along its curve (braille) or as the curve
 * itself (ASCII) and in front of its legend entry; the other depths are
 * dashed too. Axes have a label at every tick (axis.h axis_ticks). */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axis.h"
#include "textw.h"
#include "topview.h"

/* ---- marks --------------------------------------------------------------- */

uint32_t render_mark_glyph(int style, bool utf8)
{
    bool filled;
    figure_mark m = figure_style_mark(style, &filled);
    /* UTF-8: geometric shapes, filled for the outer track, hollow for the
     * inner one; ASCII: one character each, none of the axis's + | - */
    static const uint32_t solid[] = { 0x25A0, 0x25B2, 0x25CF, 0x25C6, 0x25BC, 0x00D7, 0x2571 };
    static const uint32_t hollow[] = { 0x25A1, 0x25B3, 0x25CB, 0x25C7, 0x25BD, 0x00D7, 0x2571 };
    static const char ascii_solid[] = "#%&$X*/";
    static const char ascii_hollow[] = "ox=~^*/";
    if (utf8)
        return filled ? solid[m] : hollow[m];
    return (uint32_t)(unsigned char)(filled ? ascii_solid[m] : ascii_hollow[m]);
}

uint32_t render_marker_glyph(bool utf8)
{
    return utf8 ? 0x254B : '@';
}

/* ---- legend ------------------------------------------------------------- */

typedef struct {
    uint32_t glyph[2];  /* 0 = none (text only); two for coincident curves */
    int color[2];
    char text[128];
} legend_item;

#define LEGEND_MAX (FIGURE_MAX_SERIES + 4)

/* The text of a label before ", " ("M_o, Z0 = 8 cm" -> "M_o"). */
static void label_head(const char *label, char *out, size_t len)
{
    const char *comma = strstr(label, ", ");
    size_t n = comma ? (size_t)(comma - label) : strlen(label);
    snprintf(out, len, "%.*s", (int)n, label);
}

/* The condition of a label, after ", " ("Z0 = 8 cm"), or "". */
static const char *label_condition(const char *label)
{
    const char *comma = strstr(label, ", ");
    return comma ? comma + 2 : "";
}

/* Compact text: the quantity and the condition's value ("M_o 8 cm";
 * "T_o outer" -> "T_o": the subscript already says which track). */
static void label_compact(const char *label, bool with_condition, char *out, size_t len)
{
    char head[64];
    label_head(label, head, sizeof head);
    char *sp = strchr(head, ' ');
    if (sp) {
        bool word = sp[1] != '\0';
        for (const char *p = sp + 1; *p && word; p++)
            word = (*p >= 'a' && *p <= 'z');
        if (word)
            *sp = '\0';
    }
    const char *cond = label_condition(label);
    const char *eq = strstr(cond, "= ");
    if (with_condition && *cond)
        snprintf(out, len, "%s %s", head, eq ? eq + 2 : cond);
    else
        snprintf(out, len, "%s", head);
}

/* Small plots draw the current depth only, the 90 % band around it, and
 * in predicted mode the paper's curves there beside the E4 ones. */
static bool drawn(const figure_series *ser, bool current_only)
{
    return !current_only || FIGURE_STYLE_VARIANT(ser->style) == 0 || ser->band || ser->comparison;
}

/* Full legend: one item per series, "■M_o, Z0 = 8 cm". Compact (small
 * plots): the quantity and the depth ("■M_o 8 cm"), or, when every series
 * drawn shares its condition, the quantities and the condition once
 * ("■M_o □M_i Z0 = 8 cm"). A series that coincides with an earlier one
 * joins that one's item: "■□T_o outer = T_i inner (coincide)". */
static size_t legend_items(const figure *fig, bool compact, bool current_only, bool utf8,
                           legend_item *it)
{
    size_t n = 0;
    const char *cond = NULL;
    bool one_cond = true;
    for (size_t k = 0; k < fig->nseries; k++) {
        const figure_series *ser = &fig->series[k];
        if (!drawn(ser, current_only))
            continue;
        const char *c = label_condition(ser->label);
        if (!cond)
            cond = c;
        else if (strcmp(cond, c) != 0)
            one_cond = false;
    }
    bool cond_once = compact && one_cond && cond && *cond;
    /* the paper's comparison curves (predicted mode) after the E4 ones: a
     * legend cut to its rows keeps the main curves */
    for (size_t pass = 0; pass < 2 * fig->nseries && n < LEGEND_MAX; pass++) {
        const size_t k = pass % fig->nseries;
        const figure_series *ser = &fig->series[k];
        if (ser->comparison != (pass >= fig->nseries))
            continue;
        if (!drawn(ser, current_only) || ser->coincident || !ser->label[0])
            continue;   /* not listed: a band's upper edge has no label of its own */
        legend_item *e = &it[n++];
        memset(e, 0, sizeof *e);
        e->glyph[0] = render_mark_glyph(ser->style, utf8);
        e->color[0] = ser->style;
        char own[96];
        if (compact)
            label_compact(ser->label, !cond_once, own, sizeof own);
        else
            snprintf(own, sizeof own, "%s", ser->label);
        snprintf(e->text, sizeof e->text, "%s", own);
        /* the series that draw the same curve */
        for (size_t j = k + 1; j < fig->nseries; j++) {
            const figure_series *twin = &fig->series[j];
            if (!twin->coincident || twin->same_as != k || !drawn(twin, current_only))
                continue;
            char other[96];
            if (compact)
                label_compact(twin->label, !cond_once, other, sizeof other);
            else
                snprintf(other, sizeof other, "%s", twin->label);
            e->glyph[1] = render_mark_glyph(twin->style, utf8);
            e->color[1] = twin->style;
            /* the same condition once: "M_o = M_i, Z0 = 8 cm (coincide)" */
            const char *c1 = label_condition(ser->label), *c2 = label_condition(twin->label);
            if (!compact && *c1 && strcmp(c1, c2) == 0) {
                char h1[64], h2[64];
                label_head(ser->label, h1, sizeof h1);
                label_head(twin->label, h2, sizeof h2);
                snprintf(e->text, sizeof e->text, "%.40s = %.40s, %.30s (coincide)", h1, h2, c1);
            } else {
                snprintf(e->text, sizeof e->text, "%.60s = %.50s%s", own, other, compact ? "" : " (coincide)");
            }
            break;
        }
    }
    if (cond_once && n < LEGEND_MAX) {
        memset(&it[n], 0, sizeof it[n]);
        snprintf(it[n].text, sizeof it[n].text, "%s", cond);
        n++;
    }
    if (fig->nmarkers && n < LEGEND_MAX) {
        memset(&it[n], 0, sizeof it[n]);
        it[n].glyph[0] = render_marker_glyph(utf8);
        it[n].color[0] = RENDER_COL_MARK;
        snprintf(it[n].text, sizeof it[n].text, "%s",
                 fig->marker_label[0] ? fig->marker_label : compact ? "now" : "operating point");
        n++;
    }
    if (fig->note[0] && n < LEGEND_MAX) {
        memset(&it[n], 0, sizeof it[n]);
        snprintf(it[n].text, sizeof it[n].text, "%s", fig->note);
        n++;
    }
    return n;
}

/* Full legends put a blank between the marks and the text. */
static int item_width(const legend_item *e, bool spaced, bool utf8)
{
    int g = (e->glyph[0] ? 1 : 0) + (e->glyph[1] ? 1 : 0);
    return g + (g && spaced ? 1 : 0) + canvas_text_width(utf8, e->text);
}

/* Lay the items out in rows of width w from row0, two blanks apart; draw
 * only rows below max_rows (when cv != NULL). Returns the rows needed. */
static int legend_layout(canvas *cv, bool utf8, const legend_item *it, size_t n, bool spaced, int row0, int w,
                         int max_rows)
{
    int row = 0, col = 0;
    for (size_t k = 0; k < n; k++) {
        int need = item_width(&it[k], spaced, utf8);
        if (col > 0 && col + 2 + need > w) {
            row++;
            col = 0;
        } else if (col > 0) {
            col += 2;
        }
        if (cv && row < max_rows) {
            int c = col;
            for (int g = 0; g < 2; g++)
                if (it[k].glyph[g])
                    canvas_put(cv, c++, row0 + row, it[k].glyph[g], it[k].color[g]);
            if (spaced && it[k].glyph[0])
                c++;
            char cut[sizeof it[k].text + 8];   /* an item wider than the plot ends in … */
            textw_cut(it[k].text, w - c, utf8, cut, sizeof cut);
            canvas_text(cv, c, row0 + row, cut, -1);
        }
        col += need;
    }
    return n ? row + 1 : 0;
}

/* The unit inside the last "( )" of an axis label: "moment (kN·m)" -> "kN·m". */
static void label_unit(const char *label, char *out, size_t len)
{
    const char *open = strrchr(label, '(');
    const char *close = open ? strchr(open, ')') : NULL;
    if (!open || !close) {
        out[0] = '\0';
        return;
    }
    snprintf(out, len, "%.*s", (int)(close - open - 1), open + 1);
}

/* ---- the plot area -------------------------------------------------------- */

/* Where the axes are and how values map to sub-pixels. */
typedef struct {
    axis_ticks xt, yt;
    int ax, ay;          /* axis column, axis row */
    int top;             /* first plot row */
    int bottom;          /* last plot row (tick 0 of y) */
    int ppc, ppr;
} plot_frame;

static int px_of(const plot_frame *f, double v)
{
    double c = axis_ticks_cell(&f->xt, v);
    if (c < -1e4) c = -1e4;
    if (c > 1e4) c = 1e4;
    return (int)lround((f->ax + 1 + c) * f->ppc + (f->ppc - 1) * 0.5);
}

static int py_of(const plot_frame *f, double v)
{
    double c = axis_ticks_cell(&f->yt, v);
    if (c < -1e4) c = -1e4;
    if (c > 1e4) c = 1e4;
    return (int)lround((f->bottom - c) * f->ppr + (f->ppr - 1) * 0.5);
}

static bool in_area(const plot_frame *f, int col, int row, int W)
{
    return col > f->ax && col < W && row >= f->top && row <= f->bottom;
}

/* Dash patterns by variant (by point): solid, dashed, dotted, dash-dot,
 * long dashes. */
static bool dash_on(int variant, size_t i)
{
    switch (variant) {
    case 0: return true;
    case 1: return (i / 3) % 2 == 0;
    case 2: return i % 3 == 0;
    case 3: return i % 6 < 3 || i % 6 == 4;
    default: return i % 8 < 6;
    }
}

/* The row of the curve at column col (interpolated), -1 where it has no
 * valid segment there. */
static int curve_row_at(const plot_frame *f, const figure_series *ser, int col)
{
    double v = f->xt.lo + (double)(col - f->ax - 1) / f->xt.per * f->xt.step;
    for (size_t i = 0; i + 1 < ser->n; i++) {
        double x0 = ser->x[i], x1 = ser->x[i + 1];
        if (!(v >= fmin(x0, x1) && v <= fmax(x0, x1)) || !ser->valid[i] || !ser->valid[i + 1])
            continue;
        double t = x1 != x0 ? (v - x0) / (x1 - x0) : 0.0;
        double y = ser->y[i] + t * (ser->y[i + 1] - ser->y[i]);
        if (!isfinite(y))
            return -1;
        return py_of(f, y) / f->ppr;
    }
    return -1;
}

static void draw_line_series(canvas *cv, const plot_frame *f, const figure_series *ser)
{
    int variant = ser->band ? 2 : FIGURE_STYLE_VARIANT(ser->style);   /* a band's edges: dotted */
    char mark = cv->utf8 ? 0 : (char)render_mark_glyph(ser->style, false);
    bool have = false;
    int lx = 0, ly = 0;
    for (size_t i = 0; i < ser->n; i++) {
        if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i])) {
            have = false;
            continue;
        }
        int x = px_of(f, ser->x[i]), y = py_of(f, ser->y[i]);
        /* a curve drawn over an earlier one is dashed in ASCII, so both
         * marks show (braille shows both through the staggered marks) */
        if (ser->coincident && !cv->utf8) {
            if (x % 2 == 0)      /* every second column, whatever the point density */
                canvas_line_mark(cv, x, y, x, y, ser->style, mark);
        } else if (dash_on(variant, i)) {
            canvas_line_mark(cv, have ? lx : x, have ? ly : y, x, y, ser->style, mark);
        }
        lx = x; ly = y; have = true;
    }
}

/* Braille: the series' mark every `gap` columns along its curve, shifted
 * by `offset` so that the marks of different series do not land on the
 * same columns. */
static void draw_curve_marks(canvas *cv, const plot_frame *f, const figure_series *ser, int gap, int offset)
{
    uint32_t g = render_mark_glyph(ser->style, true);
    int last = f->ax + 1 + f->xt.n * f->xt.per;
    for (int col = f->ax + 1 + offset; col <= last && col < cv->w; col += gap) {
        int row = curve_row_at(f, ser, col);
        if (row >= f->top && row <= f->bottom)
            canvas_put(cv, col, row, g, ser->style);
    }
}

/* A run's label beside its point, where the cells are still blank:
 * right of it, else left of it. */
static void draw_point_label(canvas *cv, const plot_frame *f, int col, int row, const char *label)
{
    int n = canvas_text_width(cv->utf8, label);
    if (n == 0)
        return;
    for (int side = 0; side < 2; side++) {
        int c0 = side == 0 ? col + 1 : col - n;
        bool free_cells = true;
        for (int c = c0 - (side == 0 ? 0 : 1); c < c0 + n + (side == 0 ? 1 : 0) && free_cells; c++)
            free_cells = (c == col) || (in_area(f, c, row, cv->w) && canvas_blank(cv, c, row));
        if (free_cells) {
            canvas_text(cv, c0, row, label, -1);
            return;
        }
    }
}

void render_figure(canvas *cv, const figure *fig)
{
    const int W = cv->w, H = cv->h;
    bool utf8 = cv->utf8;
    cv->share_colors = FIGURE_STYLE_COUNT;   /* ASCII: curves through the same cells all show */

    /* Rows from the top: title, y label (one combined row on small
     * plots); from the bottom: legend, x label, x tick labels, x axis.
     * What is left is the plot area, at least 4 rows when possible. */
    bool small = H < 16;
    /* In a very small plot (the 80x24 layout) six braille curves merge
     * into one smear: draw the current conditions only ('z' shows all). */
    const bool current_only = H < 12;
    int top = small ? 1 : 2;
    legend_item items[LEGEND_MAX];
    bool compact = false;
    size_t nitems = legend_items(fig, false, current_only, utf8, items);
    int legend_rows = legend_layout(NULL, cv->utf8, items, nitems, true, 0, W, 0);
    if (small || legend_rows > 2 || H - top - 3 - legend_rows < 4) {
        compact = true;
        nitems = legend_items(fig, true, current_only, utf8, items);
        legend_rows = legend_layout(NULL, cv->utf8, items, nitems, false, 0, W, 0);
    }
    while (legend_rows > 0 && H - top - 3 - legend_rows < 4)
        legend_rows--;
    int ph = H - top - 3 - legend_rows;
    if (ph < 2 || W < 20) {
        canvas_text(cv, 0, 0, "(enlarge for the plot)", RENDER_COL_TITLE);
        return;
    }

    if (!small) {
        canvas_text(cv, 0, 0, fig->title, RENDER_COL_TITLE);
        canvas_text(cv, 0, 1, fig->y_label, -1);
    } else {
        /* "Turning resistance M vs slip (kN·m)": the title without its
         * parenthesis, then the y unit if there is room */
        char head[128], unit[32], line[192];
        const char *paren = strstr(fig->title, " (");
        snprintf(head, sizeof head, "%.*s", paren ? (int)(paren - fig->title) : (int)strlen(fig->title),
                 fig->title);
        label_unit(fig->y_label, unit, sizeof unit);
        snprintf(line, sizeof line, "%s (%s)", head, unit);
        if (!unit[0] || canvas_text_width(cv->utf8, line) > W)
            snprintf(line, sizeof line, "%s", head);
        canvas_text(cv, 0, 0, line, RENDER_COL_TITLE);
    }

    double xlo, xhi, ylo, yhi;
    axis_figure_range(fig, &xlo, &xhi, &ylo, &yhi);
    plot_frame f;
    f.top = top;
    f.bottom = top + ph - 1;
    f.ay = top + ph;
    f.ppc = canvas_px_per_col(cv);
    f.ppr = canvas_px_per_row(cv);
    /* a label at least every second row where there is room, every row
     * on the smallest plots, every third on tall ones */
    if (!axis_ticks_fit(&f.yt, ylo, yhi, ph, ph >= 30 ? 3 : ph >= 7 ? 2 : 1, -1)) {
        canvas_text(cv, 0, top, "(enlarge for the plot)", RENDER_COL_TITLE);
        return;
    }
    int ml = axis_ticks_label_width(&f.yt);
    f.ax = ml;
    int pw = W - ml - 2;              /* plot cells right of the axis column, one spare */
    if (pw < 8) {
        canvas_text(cv, 0, top, "(enlarge for the plot)", RENDER_COL_TITLE);
        return;
    }
    /* x labels at least three blanks apart; the last one may stick out by
     * half its width, so leave that room on the right */
    if (!axis_ticks_fit(&f.xt, xlo, xhi, pw - 2, 4, 3)) {
        canvas_text(cv, 0, top, "(enlarge for the plot)", RENDER_COL_TITLE);
        return;
    }
    const int ax = f.ax, ay = f.ay;
    char buf[32];

    /* axes and ticks */
    for (int r = top; r < ay; r++)
        canvas_put(cv, ax, r, 0x2502, RENDER_COL_AXIS);
    canvas_put(cv, ax, ay, 0x2514, RENDER_COL_AXIS);
    for (int col = ax + 1; col < W; col++)
        canvas_put(cv, col, ay, 0x2500, RENDER_COL_AXIS);
    for (int k = 0; k <= f.yt.n; k++) {
        int r = f.bottom - k * f.yt.per;
        int lw = axis_ticks_label(&f.yt, k, buf, sizeof buf);
        canvas_text(cv, ml - lw, r, buf, -1);
        canvas_put(cv, ax, r, 0x2524, RENDER_COL_AXIS);
    }
    for (int k = 0; k <= f.xt.n; k++) {
        int col = ax + 1 + k * f.xt.per;
        int lw = axis_ticks_label(&f.xt, k, buf, sizeof buf);
        int start = col - lw / 2;
        if (start + lw > W) start = W - lw;
        canvas_put(cv, col, ay, 0x252C, RENDER_COL_AXIS);
        canvas_text(cv, start, ay + 1, buf, -1);
    }
    int xl = canvas_text_width(cv->utf8, fig->x_label);
    canvas_text(cv, ax + 1 + (pw - xl > 0 ? (pw - xl) / 2 : 0), ay + 2, fig->x_label, -1);

    /* operating point guide: a dotted vertical line under the markers */
    if (fig->nmarkers) {
        int gx = px_of(&f, fig->marker_x[0]);
        for (int y = top * f.ppr; y <= f.bottom * f.ppr + f.ppr - 1; y += 2)   /* ASCII: ':', no series' mark */
            canvas_line_mark(cv, gx, y, gx, y, RENDER_COL_MARK, ':');
    }

    /* curves, the first depth last so it stays on top */
    size_t nlines = 0;
    for (size_t s = 0; s < fig->nseries; s++)
        nlines += !fig->series[s].points_only && drawn(&fig->series[s], current_only);
    for (size_t pass = 0; pass < 2; pass++) {
        for (size_t s = 0; s < fig->nseries; s++) {
            const figure_series *ser = &fig->series[s];
            int variant = FIGURE_STYLE_VARIANT(ser->style);
            if ((variant == 0) != (pass == 1) || !drawn(ser, current_only) || ser->points_only)
                continue;
            draw_line_series(cv, &f, ser);
        }
    }
    /* the marks along the curves (braille; ASCII curves are their marks) */
    if (utf8 && nlines > 0) {
        int gap = f.xt.n * f.xt.per / 5;
        gap = gap < 6 ? 6 : gap > 14 ? 14 : gap;
        size_t j = 0;
        for (size_t s = 0; s < fig->nseries; s++) {
            const figure_series *ser = &fig->series[s];
            if (ser->points_only || !drawn(ser, current_only))
                continue;
            int offset = (int)((2 * j + 1) * (size_t)gap / (2 * nlines));
            draw_curve_marks(cv, &f, ser, gap, offset);
            j++;
        }
    }
    /* scatter points */
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        if (!ser->points_only)
            continue;
        uint32_t g = render_mark_glyph(ser->style, utf8);
        for (size_t i = 0; i < ser->n; i++) {
            if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            int col = px_of(&f, ser->x[i]) / f.ppc, row = py_of(&f, ser->y[i]) / f.ppr;
            if (in_area(&f, col, row, W))
                canvas_put(cv, col, row, g, ser->style);
        }
    }
    /* markers on top of everything in the plot area */
    for (size_t m = 0; m < fig->nmarkers; m++) {
        int col = px_of(&f, fig->marker_x[m]) / f.ppc, row = py_of(&f, fig->marker_y[m]) / f.ppr;
        if (in_area(&f, col, row, W))
            canvas_put(cv, col, row, render_marker_glyph(utf8), RENDER_COL_MARK);
    }
    /* the runs' names beside their points, where there is room */
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        if (!ser->labelled)
            continue;
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            int col = px_of(&f, ser->x[i]) / f.ppc, row = py_of(&f, ser->y[i]) / f.ppr;
            if (in_area(&f, col, row, W))
                draw_point_label(cv, &f, col, row, fig->point_label[i]);
        }
    }

    if (legend_rows > 0)
        legend_layout(cv, cv->utf8, items, nitems, !compact, ay + 3, W, legend_rows);
}

/* ---- top view ----------------------------------------------------------- */

typedef struct {
    double x0, y1;      /* world X of the left cell edge, world Y of the top edge (m) */
    double sx, sy;      /* metres per column and per row */
    int col0, row0, w, h;
    bool mirror;        /* right turn: O to the right of the vehicle */
} view_map;

static int map_col(const view_map *m, double X)
{
    double c = (X - m->x0) / m->sx;
    if (c < -1e4) c = -1e4;
    if (c > 1e4) c = 1e4;
    int col = (int)floor(c);
    return m->col0 + (m->mirror ? m->w - 1 - col : col);
}

static int map_row(const view_map *m, double Y)
{
    double r = (m->y1 - Y) / m->sy;
    if (r < -1e4) r = -1e4;
    if (r > 1e4) r = 1e4;
    return m->row0 + (int)floor(r);
}

/* Shade the patches: each cell gets the mean of 2x2 samples of the field
 * as a fraction of its largest value — the lateral shear stress, with an
 * arrow outside its patch per row for the direction it takes on screen,
 * or the ground pressure. Lifted ends are left blank. */
static void shade_patches(canvas *cv, const view_map *m, const topview *tv, topview_field field)
{
    static const uint32_t shades_utf8[4] = { 0x2591, 0x2592, 0x2593, 0x2588 };
    static const char shades_ascii[4] = { '.', ':', '#', '@' };
    const bool pressure = field == TOPVIEW_PRESSURE;
    const double tmax = pressure ? topview_p_max(tv) : topview_tau_max(tv);
    double row_sum[2][256] = { { 0 } };
    int row_min[2] = { 1 << 20, 1 << 20 }, row_max[2] = { -1, -1 }, col_min[2] = { 1 << 20, 1 << 20 },
        col_max[2] = { -1, -1 };
    for (int row = m->row0; row < m->row0 + m->h; row++) {
        for (int k = 0; k < m->w; k++) {
            int col = m->col0 + k;
            int kk = m->mirror ? m->w - 1 - k : k;
            double Xl = m->x0 + kk * m->sx, Yt = m->y1 - (row - m->row0) * m->sy;
            double sum = 0;
            int n = 0;
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) {
                    bool on;
                    const double X = Xl + (a + 0.5) * m->sx / 2, Y = Yt - (b + 0.5) * m->sy / 2;
                    double tx = pressure ? topview_pressure(tv, X, Y, &on) : topview_stress(tv, X, Y, &on);
                    if (on) {
                        sum += tx;
                        n++;
                    }
                }
            if (n == 0)
                continue;
            int track = fabs(Xl + m->sx / 2 - tv->X_outer) < fabs(Xl + m->sx / 2 - tv->X_inner) ? 0 : 1;
            double frac = tmax > 0 ? fabs(sum / n) / tmax : 0;
            int lev = (int)floor(frac * 4);
            lev = lev < 0 ? 0 : lev > 3 ? 3 : lev;
            /* stress along +X pushes away from O; mirrored with the screen */
            int colour = (sum >= 0) != m->mirror ? RENDER_COL_POS : RENDER_COL_NEG;
            if (pressure)
                colour = RENDER_COL_TITLE;
            uint32_t g = cv->utf8 ? shades_utf8[lev] : (uint32_t)shades_ascii[lev];
            canvas_put(cv, col, row, g, colour);
            if (row - m->row0 < 256)
                row_sum[track][row - m->row0] += sum / n;
            if (row < row_min[track]) row_min[track] = row;
            if (row > row_max[track]) row_max[track] = row;
            if (col < col_min[track]) col_min[track] = col;
            if (col > col_max[track]) col_max[track] = col;
        }
    }
    /* the arrows: outside each patch, on the side away from the other one */
    for (int t = 0; t < 2 && !pressure; t++) {
        if (row_max[t] < 0)
            continue;
        bool other_right = (col_min[1 - t] > col_max[t]) && row_max[1 - t] >= 0;
        int col = other_right ? col_min[t] - 1 : col_max[t] + 1;
        for (int row = row_min[t]; row <= row_max[t]; row++) {
            double v = row - m->row0 < 256 ? row_sum[t][row - m->row0] : 0;
            if (v == 0 || !canvas_blank(cv, col, row))
                continue;
            bool screen_right = (v > 0) != m->mirror;
            canvas_put(cv, col, row, cv->utf8 ? (screen_right ? 0x2192 : 0x2190) : (screen_right ? '>' : '<'),
                       screen_right != m->mirror ? RENDER_COL_POS : RENDER_COL_NEG);
        }
    }
}

/* The first of the texts that fits in w cells. */
static const char *first_fitting(const char *const *texts, size_t n, int w, bool utf8)
{
    for (size_t k = 0; k < n; k++)
        if (canvas_text_width(utf8, texts[k]) <= w)
            return texts[k];
    return texts[n - 1];
}

void render_topview(canvas *cv, const tt_scenario *s, const tt_result *r, topview_field field)
{
    const int W = cv->w, H = cv->h;
    topview tv;
    if (topview_build(s, r, &tv) != TT_OK) {
        canvas_text(cv, 0, 0, "Top view: no valid operating point", RENDER_COL_TITLE);
        return;
    }
    char buf[160];
    const bool right = tv.right, straight = tv.straight;
    const double L = tv.L, b = tv.b, Rs = tv.Rs;
    /* the longest title that fits */
    char titles[3][160];
    for (int k = 0; k < 3; k++)
        topview_title(&tv, (topview_title_length)k, titles[k], sizeof titles[k]);
    if (field == TOPVIEW_PRESSURE) {
        topview_title(&tv, TOPVIEW_TITLE_RADIUS, titles[0], sizeof titles[0]);
        strncat(titles[0], ": ground pressure p(x, y)", sizeof titles[0] - strlen(titles[0]) - 1);
        /* the shorter titles name the view too: not the same as the shear's */
        for (int k = 1; k < 3; k++)
            if (strncmp(titles[k], "Top view", 8) == 0) {
                char rest[sizeof titles[k] - 8];   /* "Pressure" is as long as "Top view" */
                snprintf(rest, sizeof rest, "%s", titles[k] + 8);
                snprintf(titles[k], sizeof titles[k], "Pressure%s", rest);
            }
    }
    const char *tp[3] = { titles[0], titles[1], titles[2] };
    canvas_text(cv, 0, 0, first_fitting(tp, 3, W, cv->utf8), RENDER_COL_TITLE);
    /* the pressure view has a row more when there is room: its model, and
     * the marks C, O and the heading that the shear view's second row has */
    int legend_rows = H >= 9 ? 2 : 1;
    if (field == TOPVIEW_PRESSURE && H >= 16)
        legend_rows = 3;
    int top = 1, h = H - top - legend_rows;
    if (h < 4 || W < 24) {
        canvas_text(cv, 0, 1, "(enlarge for the top view)", -1);
        return;
    }

    /* World box: both patches, and O unless it is far away. */
    double xa = tv.X_inner - b / 2, xb = tv.X_outer + b / 2;
    if (tv.o_near) {
        xa = fmin(xa, 0.0);
        xb = fmax(xb, 0.0);
    }
    double pad = 0.25 * b;
    xa -= pad; xb += pad;
    double ya = -L / 2 - pad, yb = L / 2 + pad;
    if (tv.o_near) { ya = fmin(ya, tv.s0 - pad); yb = fmax(yb, tv.s0 + pad); }
    /* cells are about twice as tall as wide: one row = two columns */
    double sx = fmax((xb - xa) / W, (yb - ya) / (2.0 * h));
    view_map m = { .sx = sx, .sy = 2 * sx, .col0 = 0, .row0 = top, .w = W, .h = h, .mirror = right };
    m.x0 = (xa + xb) / 2 - sx * W / 2;
    m.y1 = (ya + yb) / 2 + m.sy * h / 2;

    shade_patches(cv, &m, &tv, field);

    /* track names above the patches */
    int rtop = map_row(&m, L / 2) - 1;
    if (rtop < top) rtop = top;
    canvas_text(cv, map_col(&m, tv.X_outer) - 2, rtop, "outer", -1);
    canvas_text(cv, map_col(&m, tv.X_inner) - 2, rtop, "inner", -1);

    /* vehicle centre C and the heading */
    int cc = map_col(&m, Rs), cr = map_row(&m, 0.0);
    canvas_put(cv, cc, cr, 'C', RENDER_COL_TITLE);
    canvas_put(cv, cc, rtop, 0x2191, RENDER_COL_TITLE);
    if (rtop + 1 < cr && W >= 60 && canvas_blank(cv, cc + 1, rtop + 1))
        canvas_text(cv, cc + 1, rtop, "heading", -1);
    /* turning centre O */
    if (tv.o_near) {
        int oc = map_col(&m, 0.0), orow = map_row(&m, tv.s0);
        canvas_put(cv, oc, orow, '+', RENDER_COL_TITLE);
        canvas_put(cv, oc + (right ? -1 : 1), orow, 'O', RENDER_COL_TITLE);
    } else if (!straight) {
        snprintf(buf, sizeof buf, right ? "O %.3g m →" : "← O %.3g m", Rs);
        int len = canvas_text_width(cv->utf8, buf);
        canvas_text(cv, right ? W - len : 0, cr, buf, RENDER_COL_TITLE);
    }

    /* legend: the shades in kPa, the arrows, the labels; the turning
     * centre's mark as drawn: the + at the point, O beside it */
    int lr = top + h;
    const char *om = right ? "O+" : "+O", *up = cv->utf8 ? "↑" : "^";
    char l2[3][128];
    snprintf(l2[0], sizeof l2[0], "C vehicle centre   %s turning centre   %s heading", om, up);
    snprintf(l2[1], sizeof l2[1], "C centre  %s turning centre  %s heading", om, up);
    snprintf(l2[2], sizeof l2[2], "C centre  %s turn  %s heading", om, up);
    const char *p2[3] = { l2[0], l2[1], l2[2] };
    if (field == TOPVIEW_PRESSURE) {
        /* the scale, and where the pressure comes from */
        const tt_pressure *po = &r->outer.state.profile;
        snprintf(buf, sizeof buf, "%s p/p_max 0..1, p_max %.3g kPa", cv->utf8 ? "░▒▓█" : ".:#@",
                 topview_p_max(&tv) / 1e3);
        canvas_text(cv, 0, lr, buf, -1);
        if (legend_rows > 1) {
            if (tt_pressure_is_uniform(po))
                snprintf(buf, sizeof buf, "uniform, W/(2 b L) on each track (the paper)");
            else
                snprintf(buf, sizeof buf, "%s; load %.3g / %.3g kN, resultant %+.3g cm",
                         po->wheels > 0 ? "peaks under the road wheels" : "linear from the load moment",
                         r->outer.normal_load / 1e3, r->inner.normal_load / 1e3, 100 * r->loads.centre);
            canvas_text(cv, 0, lr + 1, buf, -1);
        }
        if (legend_rows > 2)
            canvas_text(cv, 0, lr + 2, first_fitting(p2, 3, W, cv->utf8), -1);
        return;
    }
    char tau[64];
    topview_tau_max_text(&tv, tau, sizeof tau);
    const char *shade = cv->utf8 ? "░▒▓█" : ".:#@";
    const char *arrows = cv->utf8 ? "→←" : "><";
    char l1[3][192];
    snprintf(l1[0], sizeof l1[0], "%s |τ_x| from 0 to %s, %s its direction on the track", shade, tau, arrows);
    snprintf(l1[1], sizeof l1[1], "%s |τ_x| 0 to %s  %s direction", shade, tau, arrows);
    snprintf(l1[2], sizeof l1[2], "%s |τ_x| to %s", shade, tau);
    const char *p1[3] = { l1[0], l1[1], l1[2] };
    canvas_text(cv, 0, lr, first_fitting(p1, 3, W, cv->utf8), -1);
    if (legend_rows > 1)
        canvas_text(cv, 0, lr + 1, first_fitting(p2, 3, W, cv->utf8), -1);
}
