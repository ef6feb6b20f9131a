/* render.c — figures and the top view drawn on a canvas (render.h):
 * braille or ASCII, testable without a terminal. The interactive UI copies
 * the canvas into a curses window (tui/app/plots.c); nothing here knows
 * about curses. */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axis.h"
#include "patch.h"
#include "track.h"

/* ---- axes --------------------------------------------------------------- */

/* Axis over [lo, hi] with about `target` ticks and never more than
 * max_ticks (so that every tick gets its own row or label slot). */
static axis_scale make_scale(double lo, double hi, int target, int max_ticks)
{
    axis_scale a;
    if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
    if (max_ticks < 2) max_ticks = 2;
    a.step = axis_nice_step(hi - lo, target);
    for (int guard = 0; guard < 8; guard++) {
        a.lo = floor(lo / a.step + 1e-9) * a.step;
        a.hi = ceil(hi / a.step - 1e-9) * a.step;
        if (a.hi <= a.lo)
            a.hi = a.lo + a.step;
        if ((a.hi - a.lo) / a.step + 1 <= max_ticks + 1e-9)
            break;
        a.step = axis_nice_step(a.step * 1.5, 1);   /* the next coarser 1-2-5 step */
    }
    int d = (int)-floor(log10(a.step) + 1e-9);
    a.decimals = d < 0 ? 0 : d > 6 ? 6 : d;
    return a;
}

static void tick_text(char *buf, size_t len, const axis_scale *a, double v)
{
    if (fabs(v) < a->step * 1e-6)
        v = 0.0;                 /* no "-0" */
    snprintf(buf, len, "%.*f", a->decimals, v);
}

/* Sub-pixel of a value on an axis of n sub-pixels (flip: 0 at the top). */
static int to_px(const axis_scale *a, double v, int n, bool flip)
{
    double t = (v - a->lo) / (a->hi - a->lo);
    double p = t * (n - 1);
    if (flip)
        p = (n - 1) - p;
    if (p < -1e4) p = -1e4;
    if (p > 1e4) p = 1e4;
    return (int)lround(p);
}

/* ---- legend ------------------------------------------------------------- */

typedef struct {
    uint32_t glyph;     /* 0 = text only */
    int color;
    char text[96];
} legend_item;

#define LEGEND_MAX (FIGURE_MAX_SERIES + 4)

static uint32_t series_glyph(int style, bool utf8)
{
    return utf8 ? 0x2501 : (uint32_t)canvas_ascii_mark(style);
}

/* The glyph of a scatter (points_only) series: a disc for the outer
 * track, a triangle for the inner one (o and x in ASCII). */
static uint32_t scatter_glyph(int style, bool utf8)
{
    int t = FIGURE_STYLE_TRACK(style);
    if (utf8)
        return t == 0 ? 0x25CF : t == 1 ? 0x25B2 : 0x25C6;
    return t == 0 ? 'o' : t == 1 ? 'x' : '+';
}

static uint32_t legend_glyph(const figure_series *ser, bool utf8)
{
    return ser->points_only ? scatter_glyph(ser->style, utf8) : series_glyph(ser->style, utf8);
}

/* The text of a label before ", " (compact: "M_o, Z0 = 8 cm" -> "M_o"). */
static void label_head(const char *label, char *out, size_t len)
{
    const char *comma = strstr(label, ", ");
    size_t n = comma ? (size_t)(comma - label) : strlen(label);
    snprintf(out, len, "%.*s", (int)n, label);
}

/* Full legend: one item per series. Compact legend (small plots): the
 * current conditions' series by their quantity only, then the condition
 * and each other variant once ("━M_o ━M_i Z0 = 8 cm ━4 cm ━12 cm"). */
static size_t legend_items(const figure *fig, bool compact, bool current_only, bool utf8,
                           legend_item *it)
{
    size_t n = 0;
    if (!compact) {
        for (size_t k = 0; k < fig->nseries && n < LEGEND_MAX; k++, n++) {
            it[n].glyph = legend_glyph(&fig->series[k], utf8);
            it[n].color = fig->series[k].style;
            snprintf(it[n].text, sizeof it[n].text, "%s", fig->series[k].label);
        }
    } else {
        const char *cond = NULL;
        for (size_t k = 0; k < fig->nseries && n < LEGEND_MAX; k++) {
            const figure_series *ser = &fig->series[k];
            if (FIGURE_STYLE_VARIANT(ser->style) != 0)
                continue;
            it[n].glyph = legend_glyph(ser, utf8);
            it[n].color = ser->style;
            label_head(ser->label, it[n].text, sizeof it[n].text);
            const char *comma = strstr(ser->label, ", ");
            if (comma && !cond)
                cond = comma + 2;
            n++;
        }
        if (cond && n < LEGEND_MAX) {
            it[n].glyph = 0;
            it[n].color = -1;
            snprintf(it[n].text, sizeof it[n].text, "%s", cond);
            n++;
        }
        for (int v = 1; v < 3 && !current_only; v++) {
            for (size_t k = 0; k < fig->nseries && n < LEGEND_MAX; k++) {
                const figure_series *ser = &fig->series[k];
                if (FIGURE_STYLE_VARIANT(ser->style) != v)
                    continue;
                const char *eq = strstr(ser->label, "= ");
                it[n].glyph = legend_glyph(ser, utf8);
                it[n].color = ser->style;
                snprintf(it[n].text, sizeof it[n].text, "%s", eq ? eq + 2 : ser->label);
                n++;
                break;
            }
        }
    }
    if (fig->nmarkers && n < LEGEND_MAX) {
        it[n].glyph = 0x25CF;
        it[n].color = RENDER_COL_AXIS;
        snprintf(it[n].text, sizeof it[n].text, "%s",
                 fig->marker_label[0] ? fig->marker_label : compact ? "now" : "operating point");
        n++;
    }
    if (fig->note[0] && n < LEGEND_MAX) {
        it[n].glyph = 0;
        it[n].color = -1;
        snprintf(it[n].text, sizeof it[n].text, "%s", fig->note);
        n++;
    }
    return n;
}

/* Lay the items out in rows of width w from row0; draw only rows below
 * max_rows (when cv != NULL). Returns the rows needed. */
static int legend_layout(canvas *cv, const legend_item *it, size_t n, int row0, int w, int max_rows)
{
    int row = 0, col = 0;
    for (size_t k = 0; k < n; k++) {
        int need = (it[k].glyph ? 1 : 0) + canvas_text_width(it[k].text);
        if (col > 0 && col + 1 + need > w) {
            row++;
            col = 0;
        } else if (col > 0) {
            col += 1;
        }
        if (cv && row < max_rows) {
            int c = col;
            if (it[k].glyph)
                canvas_put(cv, c++, row0 + row, it[k].glyph, it[k].color);
            canvas_text(cv, c, row0 + row, it[k].text, -1);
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

/* Draw a dash pattern: variant 0 solid, 1 dashed, 2 dotted (by point). */
static bool dash_on(int variant, size_t i)
{
    switch (variant) {
    case 0: return true;
    case 1: return (i / 3) % 2 == 0;
    default: return i % 3 == 0;
    }
}

void render_figure(canvas *cv, const figure *fig)
{
    const int W = cv->w, H = cv->h;
    bool utf8 = cv->utf8;

    /* Rows from the top: title, y label (one combined row on small
     * plots); from the bottom: legend, x label, x tick labels, x axis.
     * What is left is the plot area, at least 4 rows when possible. */
    bool small = H < 16;
    /* In a very small plot (the 80x24 layout) six braille curves merge
     * into one smear: draw the current conditions only. */
    const bool current_only = H < 12;
    int top = small ? 1 : 2;
    legend_item items[LEGEND_MAX];
    size_t nitems = legend_items(fig, false, false, utf8, items);
    int legend_rows = legend_layout(NULL, items, nitems, 0, W, 0);
    if (small || H - top - 3 - legend_rows < 4) {
        nitems = legend_items(fig, true, current_only, utf8, items);
        legend_rows = legend_layout(NULL, items, nitems, 0, W, 0);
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
        if (!unit[0] || canvas_text_width(line) > W)
            snprintf(line, sizeof line, "%s", head);
        canvas_text(cv, 0, 0, line, RENDER_COL_TITLE);
    }

    axis_scale ys = make_scale(fig->y_min, fig->y_max, ph / 2 > 1 ? ph / 2 : 2, ph);
    /* Margin: the widest y tick label. */
    int ml = 1;
    char buf[32];
    for (double v = ys.lo; v <= ys.hi + ys.step * 0.5; v += ys.step) {
        tick_text(buf, sizeof buf, &ys, v);
        int lw = (int)strlen(buf);
        if (lw > ml) ml = lw;
    }
    int pw = W - ml - 2;              /* plot cells right of the axis column */
    if (pw < 8) {
        canvas_text(cv, 0, top, "(enlarge for the plot)", RENDER_COL_TITLE);
        return;
    }
    axis_scale xs = make_scale(fig->x_min, fig->x_max, pw / 8 > 1 ? pw / 8 : 2, pw / 4);
    int ax = ml;                      /* axis column */
    int ay = top + ph;                /* axis row */
    int ppc = canvas_px_per_col(cv), ppr = canvas_px_per_row(cv);
    int PW = pw * ppc, PH = ph * ppr;
    int px0 = (ax + 1) * ppc, py0 = top * ppr;

    /* axes and ticks */
    for (int r = top; r < ay; r++)
        canvas_put(cv, ax, r, 0x2502, RENDER_COL_AXIS);
    canvas_put(cv, ax, ay, 0x2514, RENDER_COL_AXIS);
    for (int col = ax + 1; col < W; col++)
        canvas_put(cv, col, ay, 0x2500, RENDER_COL_AXIS);
    int last_row = -10;
    for (double v = ys.lo; v <= ys.hi + ys.step * 0.5; v += ys.step) {
        int r = top + to_px(&ys, v, PH, true) / ppr;
        if (r == last_row || r >= ay)
            continue;
        last_row = r;
        tick_text(buf, sizeof buf, &ys, v);
        canvas_text(cv, ml - (int)strlen(buf), r, buf, -1);
        canvas_put(cv, ax, r, 0x2524, RENDER_COL_AXIS);
    }
    int next_free = 0;
    for (double v = xs.lo; v <= xs.hi + xs.step * 0.5; v += xs.step) {
        int col = ax + 1 + to_px(&xs, v, PW, false) / ppc;
        tick_text(buf, sizeof buf, &xs, v);
        int lw = (int)strlen(buf);
        int start = col - lw / 2;
        if (start + lw > W) start = W - lw;
        if (start < next_free)
            continue;
        canvas_put(cv, col, ay, 0x252C, RENDER_COL_AXIS);
        canvas_text(cv, start, ay + 1, buf, -1);
        next_free = start + lw + 1;
    }
    int xl = canvas_text_width(fig->x_label);
    canvas_text(cv, ax + 1 + (pw - xl > 0 ? (pw - xl) / 2 : 0), ay + 2, fig->x_label, -1);

    /* operating point guide: a dotted vertical line under the markers */
    if (fig->nmarkers) {
        int gx = px0 + to_px(&xs, fig->marker_x[0], PW, false);
        for (int y = 0; y < PH; y += 2)
            canvas_dot(cv, gx, py0 + y, RENDER_COL_MARK);
    }

    /* curves, current conditions last so they stay on top */
    for (size_t pass = 0; pass < 2; pass++) {
        for (size_t s = 0; s < fig->nseries; s++) {
            const figure_series *ser = &fig->series[s];
            int variant = FIGURE_STYLE_VARIANT(ser->style);
            if ((variant == 0) != (pass == 1) || (current_only && variant != 0))
                continue;
            if (ser->points_only) {
                uint32_t g = scatter_glyph(ser->style, utf8);
                for (size_t i = 0; i < ser->n; i++) {
                    if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                        continue;
                    int col = (px0 + to_px(&xs, ser->x[i], PW, false)) / ppc;
                    int row = (py0 + to_px(&ys, ser->y[i], PH, true)) / ppr;
                    if (col > ax && col < W && row >= top && row < ay)
                        canvas_put(cv, col, row, g, ser->style);
                }
                continue;
            }
            bool have = false;
            int lx = 0, ly = 0;
            for (size_t i = 0; i < ser->n; i++) {
                if (!ser->valid[i] || !isfinite(ser->y[i])) {
                    have = false;
                    continue;
                }
                int x = px0 + to_px(&xs, ser->x[i], PW, false);
                int y = py0 + to_px(&ys, ser->y[i], PH, true);
                if (have && dash_on(variant, i))
                    canvas_line(cv, lx, ly, x, y, ser->style);
                else if (!have && dash_on(variant, i))
                    canvas_dot(cv, x, y, ser->style);
                lx = x; ly = y; have = true;
            }
        }
    }

    /* markers on top of everything in the plot area */
    for (size_t m = 0; m < fig->nmarkers; m++) {
        int col = (px0 + to_px(&xs, fig->marker_x[m], PW, false)) / ppc;
        int row = (py0 + to_px(&ys, fig->marker_y[m], PH, true)) / ppr;
        if (col > ax && col < W && row >= top && row < ay)
            canvas_put(cv, col, row, 0x25CF, fig->marker_style[m]);
    }

    if (legend_rows > 0)
        legend_layout(cv, items, nitems, ay + 3, W, legend_rows);
}

/* ---- top view ----------------------------------------------------------- */

/* The patch integrator's input for one track, as the model built it. */
static void patch_input_for(const tt_scenario *s, const tt_result *r, const tt_track_result *t,
                            tt_patch_input *in)
{
    /* drawn in the left-turn frame, mirrored on screen */
    tt_track_patch_input(s, &t->state, t->belt_speed, t->ground_speed, t->slip, fabs(r->yaw_rate),
                         r->predicted ? r->offset_s0 : 0.0, in);
}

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

/* Shade one track's patch: each cell gets the mean of 2x2 samples — of
 * the lateral shear stress as a fraction of the lateral strength, or of
 * the pressure as a fraction of `p_top` (shape times the track's mean
 * pressure p_mean). Samples where the track is lifted are not drawn. */
static void shade_patch(canvas *cv, const view_map *m, const tt_patch_input *in, double Xc,
                        render_field field, double p_mean, double p_top)
{
    static const uint32_t shades_utf8[4] = { 0x2591, 0x2592, 0x2593, 0x2588 };
    static const char shades_ascii[4] = { '.', ':', '#', '@' };
    double hb = in->width / 2, hl = in->length / 2;
    for (int row = m->row0; row < m->row0 + m->h; row++) {
        for (int k = 0; k < m->w; k++) {
            int col = m->col0 + k;
            int kk = m->mirror ? m->w - 1 - k : k;
            double Xl = m->x0 + kk * m->sx, Yt = m->y1 - (row - m->row0) * m->sy;
            double sum = 0;
            int n = 0;
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) {
                    double x = Xl + (a + 0.5) * m->sx / 2 - Xc;
                    double y = Yt - (b + 0.5) * m->sy / 2;
                    if (fabs(x) > hb || fabs(y) > hl)
                        continue;
                    if (!tt_pressure_is_uniform(&in->pressure) && !tt_pressure_in_contact(&in->pressure, y))
                        continue;                   /* lifted: no contact */
                    double tx, ty;
                    if (field == RENDER_FIELD_PRESSURE)
                        tx = p_mean * tt_pressure_shape(&in->pressure, y);
                    else
                        tt_patch_stress(in, x, y, &tx, &ty);
                    if (isfinite(tx)) {
                        sum += tx;
                        n++;
                    }
                }
            if (n == 0)
                continue;
            const double full = field == RENDER_FIELD_PRESSURE ? p_top : in->tau_max;
            double frac = full > 0 ? fabs(sum / n) / full : 0;
            int lev = (int)floor(frac * 4);
            lev = lev < 0 ? 0 : lev > 3 ? 3 : lev;
            /* stress along +X pushes away from O; mirrored with the screen */
            int colour = (sum >= 0) != m->mirror ? RENDER_COL_POS : RENDER_COL_NEG;
            if (field == RENDER_FIELD_PRESSURE)
                colour = RENDER_COL_TITLE;
            uint32_t g = cv->utf8 ? shades_utf8[lev] : (uint32_t)shades_ascii[lev];
            canvas_put(cv, col, row, g, colour);
        }
    }
}

void render_topview(canvas *cv, const tt_scenario *s, const tt_result *r, render_field field)
{
    const int W = cv->w, H = cv->h;
    char buf[160];
    if (!r || !(r->status == TT_OK || r->status == TT_ERR_ACCURACY)) {
        canvas_text(cv, 0, 0, "Top view: no valid operating point", RENDER_COL_TITLE);
        return;
    }
    bool right = s->turn.direction == TT_DIR_RIGHT;
    double L = s->vehicle.track_length, b = s->vehicle.track_width, B = s->vehicle.tread;
    double Rs = fabs(r->turning_radius);
    bool straight = r->straight;
    /* the longest title that fits */
    char titles[3][160];
    const bool pressure = field == RENDER_FIELD_PRESSURE;
    const char *what = pressure ? "ground pressure p(x, y)" : "lateral shear stress τ_x";
    if (straight) {
        snprintf(titles[0], sizeof titles[0], "Top view, straight running: %s", what);
        snprintf(titles[1], sizeof titles[1], "Top view, straight running");
    } else {
        snprintf(titles[0], sizeof titles[0], "Top view, %s turn, R_s = %.3g m: %s",
                 right ? "right" : "left", Rs, what);
        snprintf(titles[1], sizeof titles[1], "Top view, %s turn, R_s = %.3g m", right ? "right" : "left", Rs);
    }
    snprintf(titles[2], sizeof titles[2], "Top view");
    int ti = 0;
    while (ti < 2 && canvas_text_width(titles[ti]) > W)
        ti++;
    canvas_text(cv, 0, 0, titles[ti], RENDER_COL_TITLE);
    int legend_rows = H >= 12 ? 2 : 1;
    int top = 1, h = H - top - legend_rows;
    if (h < 4 || W < 24) {
        canvas_text(cv, 0, 1, "(enlarge for the top view)", -1);
        return;
    }

    /* World box: both patches, and O unless it is far away. */
    double Xo = Rs + B / 2, Xi = Rs - B / 2;
    double xa = Xi - b / 2, xb = Xo + b / 2;
    bool o_visible = !straight && Rs <= 3.0 * B;
    double s0 = r->predicted ? r->offset_s0 : 0.0;
    if (o_visible) {
        xa = fmin(xa, 0.0);
        xb = fmax(xb, 0.0);
    }
    double pad = 0.15 * b;
    xa -= pad; xb += pad;
    double ya = -L / 2 - pad, yb = L / 2 + pad;
    if (o_visible) { ya = fmin(ya, s0 - pad); yb = fmax(yb, s0 + pad); }
    /* cells are about twice as tall as wide: one row = two columns */
    double sx = fmax((xb - xa) / W, (yb - ya) / (2.0 * h));
    view_map m = { .sx = sx, .sy = 2 * sx, .col0 = 0, .row0 = top, .w = W, .h = h, .mirror = right };
    m.x0 = (xa + xb) / 2 - sx * W / 2;
    m.y1 = (ya + yb) / 2 + m.sy * h / 2;

    tt_patch_input in_o, in_i;
    patch_input_for(s, r, &r->outer, &in_o);
    patch_input_for(s, r, &r->inner, &in_i);
    /* the pressure of both tracks on one scale: the higher peak */
    const double pk_o = r->outer.pressure * tt_pressure_peak(&r->outer.state.profile);
    const double pk_i = r->inner.pressure * tt_pressure_peak(&r->inner.state.profile);
    const double p_top = fmax(pk_o, pk_i);
    shade_patch(cv, &m, &in_o, Xo, field, r->outer.pressure, p_top);
    shade_patch(cv, &m, &in_i, Xi, field, r->inner.pressure, p_top);

    /* track names above the patches */
    int rtop = map_row(&m, L / 2) - 1;
    if (rtop < top) rtop = top;
    const char *on = "outer", *inn = "inner";
    canvas_text(cv, map_col(&m, Xo) - 2, rtop, on, -1);
    canvas_text(cv, map_col(&m, Xi) - 2, rtop, inn, -1);

    /* vehicle centre and heading */
    int cc = map_col(&m, Rs), cr = map_row(&m, 0.0);
    canvas_put(cv, cc, cr, 'C', -1);
    canvas_put(cv, cc, rtop, 0x2191, -1);
    /* turning centre */
    if (o_visible) {
        int oc = map_col(&m, 0.0), orow = map_row(&m, s0);
        canvas_put(cv, oc, orow, '+', RENDER_COL_TITLE);
        canvas_put(cv, oc + (right ? -1 : 1), orow, 'O', RENDER_COL_TITLE);
    } else if (!straight) {
        snprintf(buf, sizeof buf, right ? "O %.3g m →" : "← O %.3g m", Rs);
        int len = canvas_text_width(buf);
        canvas_text(cv, right ? W - len : 0, cr, buf, RENDER_COL_TITLE);
    }

    /* legend: shades, then what the colours mean (own row when there is one) */
    int lr = top + h;
    const char *shade = cv->utf8 ? "░▒▓█" : ".:#@";
    if (pressure) {
        /* the scale, and where the pressure comes from */
        snprintf(buf, sizeof buf, "%s p/p_max 0..1, p_max %.3g kPa", shade, p_top / 1e3);
        canvas_text(cv, 0, lr, buf, -1);
        if (legend_rows > 1) {
            const tt_pressure *po = &r->outer.state.profile;
            if (tt_pressure_is_uniform(po))
                snprintf(buf, sizeof buf, "uniform, W/(2 b L) on each track (the paper)");
            else
                snprintf(buf, sizeof buf, "%s; load %.3g / %.3g kN, resultant %+.3g cm",
                         po->wheels > 0 ? "peaks under the road wheels" : "linear from the load moment",
                         r->outer.normal_load / 1e3, r->inner.normal_load / 1e3, 100 * r->loads.centre);
            canvas_text(cv, 0, lr + 1, buf, -1);
        }
        return;
    }
    snprintf(buf, sizeof buf, legend_rows > 1 ? "%s |τ_x|/τ_max 0..1" : "%s |τ_x|/τ_max", shade);
    int used = canvas_text(cv, 0, lr, buf, -1);
    static const char *const away[] = { ": away from O  ", ": away from O, ", " out, " };
    static const char *const to[] = { ": towards O", ": to O", " in" };
    int col = legend_rows > 1 ? 0 : used + 2, row = legend_rows > 1 ? lr + 1 : lr;
    for (int k = 0; k < 3; k++) {
        int need = 3 + canvas_text_width(away[k]) + 4 + canvas_text_width(to[k]);
        if (col + need > W)
            continue;
        col += canvas_text(cv, col, row, "red", RENDER_COL_POS);
        col += canvas_text(cv, col, row, away[k], -1);
        col += canvas_text(cv, col, row, "blue", RENDER_COL_NEG);
        canvas_text(cv, col, row, to[k], -1);
        break;
    }
}
