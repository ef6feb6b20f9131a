/* svg.c — a figure (figure.h) as a stand-alone SVG for slides and
 * reports (png.c draws the same figure as PNG through gnuplot).
 *
 * The SVG is drawn by hand because it is small and fixed: a title, a
 * framed plot area with "nice" ticks (1, 2, 5 x 10^k) and a light grid,
 * one polyline per curve (broken where a point was invalid) with its
 * series' mark every few points, the operating point as a ringed cross
 * and a legend beside the plot. Curves of the same track share a colour;
 * the marks (filled outer, hollow inner, a shape per depth) tell them
 * apart without it, and the other depths of the slip plot are dashed and
 * dotted, as in the paper's Figs. 8-9. Numbers are written
 * in the C locale whatever LC_NUMERIC says (the UI runs in the user's
 * locale), and "_x" in labels becomes a subscript. */
#include "svg.h"

#include <ctype.h>
#include <locale.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "axis.h"
#include "outfile.h"
#include "topview.h"

/* Canvas and plot area, in SVG user units (px). */
#define SVG_W      900.0
#define SVG_H      560.0
#define PLOT_LEFT   90.0
#define PLOT_RIGHT 650.0
#define PLOT_TOP    60.0
#define PLOT_BOTTOM 480.0
#define LEGEND_X   670.0

static const char *const track_colour[] = { "#1f5fa8", "#c8312c", "#2e8b3a" };
static const char *const variant_dash[FIGURE_STYLE_VARIANTS] = { "", "9 5", "2 4", "9 4 2 4", "14 4" };

const char *svg_track_colour(int style)
{
    int t = FIGURE_STYLE_TRACK(style);
    return track_colour[(t >= 0 ? t : 0) % 3];
}

const char *svg_track_dash(int style)
{
    int v = FIGURE_STYLE_VARIANT(style);
    return variant_dash[(v >= 0 ? v : 0) % FIGURE_STYLE_VARIANTS];
}

/* ---- axis ticks -------------------------------------------------------- */

static double map(const axis_scale *a, double v, double from, double to)
{
    return from + (v - a->lo) / (a->hi - a->lo) * (to - from);
}

/* Tick label with a true minus sign, and never "-0". */
static void tick_label(char *buf, size_t len, double v, int decimals)
{
    if (fabs(v) < 1e-12)
        v = 0.0;
    char num[48];
    snprintf(num, sizeof num, "%.*f", decimals, fabs(v));
    snprintf(buf, len, "%s%s", v < 0 ? "\xe2\x88\x92" : "", num);
}

/* ---- text -------------------------------------------------------------- */

static void put_escaped_char(FILE *f, char c)
{
    switch (c) {
    case '&': fputs("&amp;", f); break;
    case '<': fputs("&lt;", f); break;
    case '>': fputs("&gt;", f); break;
    case '"': fputs("&quot;", f); break;
    case '\'': fputs("&apos;", f); break;
    default:
        /* XML 1.0 forbids most control characters; drop them. */
        if ((unsigned char)c >= 0x20 || c == '\t')
            fputc(c, f);
    }
}

static void put_plain(FILE *f, const char *s)
{
    for (; *s; s++)
        put_escaped_char(f, *s);
}

/* Escaped text in which "_abc" becomes a subscript ("M_o" -> M with a
 * subscript o); the rest of the text returns to the baseline. */
static void put_text(FILE *f, const char *s)
{
    int open = 0;
    for (; *s; s++) {
        if (*s == '_' && s[1] && (isalnum((unsigned char)s[1]))) {
            fputs("<tspan dy=\"0.3em\" font-size=\"75%\">", f);
            for (s++; *s && isalnum((unsigned char)*s); s++)
                fputc(*s, f);
            fputs("</tspan>", f);
            if (!*s)
                break;
            fputs("<tspan dy=\"-0.3em\">", f);
            open++;
            if (*s == ' ') {           /* a space at the start of a tspan is dropped by renderers */
                fputs("&#160;", f);
                continue;
            }
        }
        put_escaped_char(f, *s);
    }
    while (open-- > 0)
        fputs("</tspan>", f);
}

/* ---- the SVG ----------------------------------------------------------- */

static void render_axes(FILE *f, const figure *fig, const axis_scale *ax, const axis_scale *ay)
{
    char lab[64];
    fputs("<g font-size=\"14\" fill=\"#222\">\n", f);
    for (int i = 0;; i++) {
        double v = ax->lo + i * ax->step;
        if (v > ax->hi + 1e-9 * ax->step)
            break;
        double x = map(ax, v, PLOT_LEFT, PLOT_RIGHT);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#e3e3e3\"/>\n",
                x, PLOT_TOP, x, PLOT_BOTTOM);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#222\"/>\n",
                x, PLOT_BOTTOM, x, PLOT_BOTTOM + 6);
        tick_label(lab, sizeof lab, v, ax->decimals);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n",
                x, PLOT_BOTTOM + 24, lab);
    }
    for (int i = 0;; i++) {
        double v = ay->lo + i * ay->step;
        if (v > ay->hi + 1e-9 * ay->step)
            break;
        double y = map(ay, v, PLOT_BOTTOM, PLOT_TOP);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#e3e3e3\"/>\n",
                PLOT_LEFT, y, PLOT_RIGHT, y);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#222\"/>\n",
                PLOT_LEFT - 6, y, PLOT_LEFT, y);
        tick_label(lab, sizeof lab, v, ay->decimals);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n",
                PLOT_LEFT - 10, y + 5, lab);
    }
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.2\"/>\n",
            PLOT_LEFT, PLOT_TOP, PLOT_RIGHT - PLOT_LEFT, PLOT_BOTTOM - PLOT_TOP);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"16\">",
            (PLOT_LEFT + PLOT_RIGHT) / 2, PLOT_BOTTOM + 52);
    put_text(f, fig->x_label);
    fputs("</text>\n", f);
    fprintf(f, "<text transform=\"translate(%.2f %.2f) rotate(-90)\" text-anchor=\"middle\" font-size=\"16\">",
            28.0, (PLOT_TOP + PLOT_BOTTOM) / 2);
    put_text(f, fig->y_label);
    fputs("</text>\n</g>\n", f);
}

/* The mark of a style (figure.h figure_style_mark) centred at (x, y),
 * size r: filled in the track's colour for the outer track, white with a
 * coloured outline for the inner one, so that no series needs its colour
 * to be told apart. */
static void render_mark(FILE *f, int style, double x, double y, double r)
{
    bool filled;
    figure_mark m = figure_style_mark(style, &filled);
    const char *c = svg_track_colour(style);
    char paint[96];
    if (filled)
        snprintf(paint, sizeof paint, "fill=\"%s\"", c);
    else
        snprintf(paint, sizeof paint, "fill=\"#fff\" stroke=\"%s\" stroke-width=\"1.8\"", c);
    switch (m) {
    case FIGURE_MARK_SQUARE:
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" %s/>\n",
                x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r, paint);
        break;
    case FIGURE_MARK_TRIANGLE:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" %s/>\n",
                x, y - 1.1 * r, x + r, y + 0.75 * r, x - r, y + 0.75 * r, paint);
        break;
    case FIGURE_MARK_TRIANGLE_DOWN:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" %s/>\n",
                x, y + 1.1 * r, x + r, y - 0.75 * r, x - r, y - 0.75 * r, paint);
        break;
    case FIGURE_MARK_CIRCLE:
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" %s/>\n", x, y, 0.9 * r, paint);
        break;
    case FIGURE_MARK_DIAMOND:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" %s/>\n",
                x, y - 1.15 * r, x + r, y, x, y + 1.15 * r, x - r, y, paint);
        break;
    case FIGURE_MARK_CROSS:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f M%.2f %.2f L%.2f %.2f\" stroke=\"%s\" stroke-width=\"2.2\"/>\n",
                x - 0.8 * r, y - 0.8 * r, x + 0.8 * r, y + 0.8 * r, x - 0.8 * r, y + 0.8 * r, x + 0.8 * r,
                y - 0.8 * r, c);
        break;
    case FIGURE_MARK_SLASH:
        break;                 /* the 1:1 line is told by its dots alone */
    }
}

/* The operating point: a ring with a cross, unlike every series mark. */
static void render_operating_point(FILE *f, double x, double y, const char *colour)
{
    fprintf(f, "<g class=\"operating-point\" fill=\"none\" stroke=\"%s\" stroke-width=\"2.2\">"
               "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"7\" fill=\"#fff\" fill-opacity=\"0.6\"/>"
               "<path d=\"M%.2f %.2f L%.2f %.2f M%.2f %.2f L%.2f %.2f\"/></g>\n",
            colour, x, y, x - 10, y, x + 10, y, x, y - 10, x, y + 10);
}

/* Every how many points a curve carries its mark, and from which point:
 * about eight marks per curve, staggered between the series. */
static void mark_spacing(const figure_series *ser, size_t j, size_t nlines, size_t *every, size_t *first)
{
    *every = ser->n >= 16 ? ser->n / 8 : 2;
    *first = nlines ? (2 * j + 1) * *every / (2 * nlines) : 0;
}

static void render_series(FILE *f, const figure *fig, const figure_series *ser, size_t j, size_t nlines,
                          const axis_scale *ax, const axis_scale *ay)
{
    if (ser->points_only) {
        fputs("<g class=\"points\">\n", f);
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            double x = map(ax, ser->x[i], PLOT_LEFT, PLOT_RIGHT), y = map(ay, ser->y[i], PLOT_BOTTOM, PLOT_TOP);
            render_mark(f, ser->style, x, y, 5.5);
            if (ser->labelled && fig->point_label[i][0]) {
                fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\" fill=\"#333\">", x + 7, y - 5);
                put_plain(f, fig->point_label[i]);
                fputs("</text>\n", f);
            }
        }
        fputs("</g>\n", f);
        return;
    }
    /* a curve that coincides with an earlier one is dashed over it, so
     * both colours show along the line */
    const char *dash = ser->coincident ? "7 7" : svg_track_dash(ser->style);
    fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"2.5\" stroke-linejoin=\"round\"%s%s%s d=\"",
            svg_track_colour(ser->style), *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
    bool pen_down = false;
    for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
        if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i])) {
            pen_down = false;          /* a gap where the scenario was invalid */
            continue;
        }
        fprintf(f, "%s%.2f %.2f ", pen_down ? "L" : "M",
                map(ax, ser->x[i], PLOT_LEFT, PLOT_RIGHT), map(ay, ser->y[i], PLOT_BOTTOM, PLOT_TOP));
        pen_down = true;
    }
    fputs("\"/>\n", f);
    size_t every, first;
    mark_spacing(ser, j, nlines, &every, &first);
    for (size_t i = first; i < ser->n && i < FIGURE_MAX_POINTS; i += every)
        if (ser->valid[i] && isfinite(ser->x[i]) && isfinite(ser->y[i]))
            render_mark(f, ser->style, map(ax, ser->x[i], PLOT_LEFT, PLOT_RIGHT),
                        map(ay, ser->y[i], PLOT_BOTTOM, PLOT_TOP), 4.5);
}

static void render_legend(FILE *f, const figure *fig)
{
    double y = PLOT_TOP + 12;
    fputs("<g font-size=\"14\" fill=\"#222\">\n", f);
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++) {
        const figure_series *ser = &fig->series[s];
        const char *dash = ser->coincident ? "7 7" : svg_track_dash(ser->style);
        if (!ser->points_only)
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"2.5\"%s%s%s/>\n",
                    LEGEND_X, y, LEGEND_X + 36, y, svg_track_colour(ser->style),
                    *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
        render_mark(f, ser->style, LEGEND_X + 18, y, ser->points_only ? 5.5 : 4.5);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">", LEGEND_X + 44, y + 5);
        put_text(f, ser->label);
        fputs("</text>\n", f);
        if (ser->coincident && ser->same_as < fig->nseries) {
            /* the legend says what the figure cannot show: one curve under the other */
            y += 18;
            fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"12\">= ", LEGEND_X + 44, y + 5);
            put_text(f, fig->series[ser->same_as].label);
            fputs(" (the curves coincide)</text>\n", f);
        }
        y += 24;
    }
    if (fig->nmarkers > 0) {
        render_operating_point(f, LEGEND_X + 18, y, "#222");
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">", LEGEND_X + 44, y + 5);
        put_text(f, fig->marker_label[0] ? fig->marker_label : "operating point");
        fputs("</text>\n", f);
    }
    fputs("</g>\n", f);
}

tt_status svg_render_figure(FILE *f, const figure *fig, char *err, size_t errlen)
{
    axis_scale ax, ay;
    tt_status fit = axis_fit_figure(fig, &ax, &ay, err, errlen);
    if (fit != TT_OK)
        return fit;

    locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;

    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
            SVG_W, SVG_H, SVG_W, SVG_H);
    fputs("<title>", f);
    put_plain(f, fig->title);  /* <title> holds plain text, no markup */
    fputs("</title>\n", f);
    fprintf(f, "<rect width=\"%.0f\" height=\"%.0f\" fill=\"#fff\"/>\n", SVG_W, SVG_H);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"19\" fill=\"#111\">",
            SVG_W / 2, 34.0);
    put_text(f, fig->title);
    fputs("</text>\n", f);
    if (fig->note[0]) {
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"14\" fill=\"#444\">",
                SVG_W / 2, 52.0);
        put_text(f, fig->note);
        fputs("</text>\n", f);
    }
    render_axes(f, fig, &ax, &ay);
    /* No clip path: the axes always span the data, and simple renderers
     * (ImageMagick, some slide programs) drop clipped groups entirely. */
    fputs("<g>\n", f);
    size_t nlines = 0, j = 0;
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++)
        nlines += !fig->series[s].points_only;
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++) {
        render_series(f, fig, &fig->series[s], j, nlines, &ax, &ay);
        j += !fig->series[s].points_only;
    }
    for (size_t m = 0; m < fig->nmarkers && m < FIGURE_MAX_SERIES; m++) {
        if (!isfinite(fig->marker_x[m]) || !isfinite(fig->marker_y[m]))
            continue;
        render_operating_point(f, map(&ax, fig->marker_x[m], PLOT_LEFT, PLOT_RIGHT),
                               map(&ay, fig->marker_y[m], PLOT_BOTTOM, PLOT_TOP),
                               svg_track_colour(fig->marker_style[m]));
    }
    fputs("</g>\n", f);
    render_legend(f, fig);
    fputs("</svg>\n", f);

    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    return TT_OK;
}

tt_status svg_write_figure(const char *path, const figure *fig, char *err, size_t errlen)
{
    tt_outfile of;
    if (tt_outfile_open(&of, path, NULL, err, errlen) != TT_OK)
        return TT_ERR_IO;
    tt_status st = svg_render_figure(of.fp, fig, err, errlen);
    if (st != TT_OK) {
        tt_outfile_abort(&of);
        return st;
    }
    return tt_outfile_commit(&of, err, errlen);
}

/* ---- the top view ----------------------------------------------------------- */

/* The colour of tau_x / tau_max in [-1, 1]: blue (towards O) through
 * white to red (away from O), a diverging scale that still reads in grey
 * (the sign is also written on the scale). */
static void stress_colour(double t, char out[8])
{
    static const double neg[3] = { 33, 102, 172 }, mid[3] = { 247, 247, 247 }, pos[3] = { 178, 24, 43 };
    if (!(t >= -1)) t = -1;
    if (t > 1) t = 1;
    const double *end = t < 0 ? neg : pos;
    double a = fabs(t);
    int c[3];
    for (int k = 0; k < 3; k++)
        c[k] = (int)lround(mid[k] + (end[k] - mid[k]) * a);
    snprintf(out, 8, "#%02x%02x%02x", c[0] & 0xff, c[1] & 0xff, c[2] & 0xff);
}

/* Drawing area of the top view and the colour scale, SVG user units. */
#define TOP_LEFT    60.0
#define TOP_RIGHT  640.0
#define TOP_TOP     80.0
#define TOP_BOTTOM 500.0
#define SCALE_X    700.0

typedef struct {
    double x0, y0, k;   /* screen = (x0 + k X, y0 - k Y), mirrored for a right turn */
    bool mirror;
    double cx;          /* mirror axis */
} top_map;

static double tx_of(const top_map *m, double X)
{
    double x = m->x0 + m->k * X;
    return m->mirror ? 2 * m->cx - x : x;
}

static double ty_of(const top_map *m, double Y)
{
    return m->y0 - m->k * Y;
}

tt_status svg_render_topview(FILE *f, const tt_scenario *s, const tt_result *r, char *err, size_t errlen)
{
    topview tv;
    if (topview_build(s, r, &tv) != TT_OK) {
        snprintf(err, errlen, "the top view needs a valid operating point (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    double tmax = topview_tau_max(&tv);
    if (!(tmax > 0))
        tmax = 1.0;
    /* World box: both patches, and O when it is near. */
    double xa = tv.X_inner - tv.b / 2, xb = tv.X_outer + tv.b / 2;
    double ya = -tv.L / 2, yb = tv.L / 2;
    if (tv.o_near) {
        xa = fmin(xa, 0.0); xb = fmax(xb, 0.0);
        ya = fmin(ya, tv.s0); yb = fmax(yb, tv.s0);
    }
    double pad = 0.35 * tv.b;
    xa -= pad; xb += pad; ya -= pad; yb += pad;
    top_map m;
    m.k = fmin((TOP_RIGHT - TOP_LEFT) / (xb - xa), (TOP_BOTTOM - TOP_TOP) / (yb - ya));
    m.x0 = (TOP_LEFT + TOP_RIGHT) / 2 - m.k * (xa + xb) / 2;
    m.y0 = (TOP_TOP + TOP_BOTTOM) / 2 + m.k * (ya + yb) / 2;
    m.mirror = tv.right;
    m.cx = (TOP_LEFT + TOP_RIGHT) / 2;

    locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;

    char title[200], tau[96];
    topview_tau_max_text(&tv, tau, sizeof tau);
    topview_title(&tv, TOPVIEW_TITLE_FULL, title, sizeof title);
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
            SVG_W, SVG_H, SVG_W, SVG_H);
    fputs("<title>", f);
    put_plain(f, title);
    fputs("</title>\n", f);
    fprintf(f, "<rect width=\"%.0f\" height=\"%.0f\" fill=\"#fff\"/>\n", SVG_W, SVG_H);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"19\" fill=\"#111\">", SVG_W / 2, 34.0);
    put_text(f, title);
    fputs("</text>\n", f);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"14\" fill=\"#444\">", SVG_W / 2, 56.0);
    put_text(f, tau);
    fputs(" (lateral strength); arrows: the direction of τ_x on the track</text>\n", f);

    /* the patches, cell by cell */
    const double Xc[2] = { tv.X_outer, tv.X_inner };
    const char *names[2] = { "outer", "inner" };
    const int nx = 16;
    for (int t = 0; t < 2; t++) {
        int ny = (int)lround(nx * tv.L / tv.b);
        if (ny < 8) ny = 8;
        if (ny > 80) ny = 80;
        double dx = tv.b / nx, dy = tv.L / ny;
        fprintf(f, "<g class=\"patch\" id=\"%s\" stroke=\"none\" shape-rendering=\"crispEdges\">\n", names[t]);
        for (int j = 0; j < ny; j++) {
            double Y = tv.L / 2 - (j + 0.5) * dy;
            for (int i = 0; i < nx; i++) {
                double X = Xc[t] - tv.b / 2 + (i + 0.5) * dx;
                bool on;
                double v = topview_stress(&tv, X, Y, &on);
                char col[8];
                stress_colour(v / tmax, col);
                double x1 = tx_of(&m, X - dx / 2), x2 = tx_of(&m, X + dx / 2);
                fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n",
                        fmin(x1, x2), ty_of(&m, Y + dy / 2), fabs(x2 - x1) + 0.3, m.k * dy + 0.3, col);
            }
        }
        fputs("</g>\n", f);
        double x1 = tx_of(&m, Xc[t] - tv.b / 2), x2 = tx_of(&m, Xc[t] + tv.b / 2);
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#222\" "
                   "stroke-width=\"1.5\"/>\n", fmin(x1, x2), ty_of(&m, tv.L / 2), fabs(x2 - x1), m.k * tv.L);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"14\">%s</text>\n",
                (x1 + x2) / 2, ty_of(&m, tv.L / 2) - 8, names[t]);
        /* arrows for the direction of tau_x, beside the patch, every few rows */
        bool outside_right = (tx_of(&m, Xc[t]) > tx_of(&m, Xc[1 - t]));
        double ax = outside_right ? fmax(x1, x2) + 14 : fmin(x1, x2) - 14;
        for (int j = 0; j < 7; j++) {
            double Y = tv.L / 2 - (j + 0.5) * tv.L / 7;
            double sum = 0;
            for (int i = 0; i < nx; i++) {
                bool on;
                sum += topview_stress(&tv, Xc[t] - tv.b / 2 + (i + 0.5) * tv.b / nx, Y, &on);
            }
            if (sum == 0)
                continue;
            double dir = (sum > 0) != tv.right ? 1 : -1;   /* on screen */
            double y = ty_of(&m, Y);
            fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f M%.2f %.2f L%.2f %.2f L%.2f %.2f\" fill=\"none\" "
                       "stroke=\"#222\" stroke-width=\"1.8\"/>\n",
                    ax - 9 * dir, y, ax + 9 * dir, y, ax + 4 * dir, y - 4, ax + 9 * dir, y, ax + 4 * dir, y + 4);
        }
    }

    /* C, the heading, O */
    double cxp = tx_of(&m, tv.Rs), cyp = ty_of(&m, 0.0);
    fprintf(f, "<g class=\"vehicle-centre\"><circle cx=\"%.2f\" cy=\"%.2f\" r=\"4\" fill=\"#111\"/>"
               "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\">C (vehicle centre)</text></g>\n",
            cxp, cyp, cxp + 8, cyp + 18);
    double hy = ty_of(&m, tv.L / 2) + 4;
    fprintf(f, "<g class=\"heading\" stroke=\"#111\" stroke-width=\"2\" fill=\"none\">"
               "<path d=\"M%.2f %.2f L%.2f %.2f M%.2f %.2f L%.2f %.2f L%.2f %.2f\"/></g>\n",
            cxp, cyp - 10, cxp, hy, cxp - 6, hy + 9, cxp, hy, cxp + 6, hy + 9);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\">heading</text>\n", cxp + 8, hy + 12);
    if (tv.o_near) {
        double ox = tx_of(&m, 0.0), oy = ty_of(&m, tv.s0);
        fprintf(f, "<g class=\"turning-centre\" stroke=\"#111\" stroke-width=\"2\"><path d=\"M%.2f %.2f L%.2f %.2f "
                   "M%.2f %.2f L%.2f %.2f\"/></g>\n", ox - 8, oy, ox + 8, oy, ox, oy - 8, ox, oy + 8);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\"%s>O (turning centre)</text>\n",
                tv.right ? ox - 10 : ox + 10, oy - 10, tv.right ? " text-anchor=\"end\"" : "");
    } else if (!tv.straight) {
        double y = cyp;
        double xe = tv.right ? TOP_RIGHT : TOP_LEFT;
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\"%s>%s O (turning centre) %.3g m %s</text>\n",
                xe, y - 6, tv.right ? " text-anchor=\"end\"" : "", tv.right ? "" : "←", tv.Rs, tv.right ? "→" : "");
    }

    /* the colour scale, in kPa */
    axis_scale sc;
    axis_fit(&sc, -tmax / 1e3, tmax / 1e3, 6);
    const double s_top = TOP_TOP + 20, s_bot = TOP_BOTTOM - 40, s_w = 22;
    const int steps = 48;
    fputs("<g class=\"colour-scale\" stroke=\"none\" shape-rendering=\"crispEdges\">\n", f);
    for (int k = 0; k < steps; k++) {
        double t1 = 1.0 - 2.0 * k / steps, t2 = 1.0 - 2.0 * (k + 1) / steps;
        char col[8];
        stress_colour((t1 + t2) / 2, col);
        double y1 = s_top + (s_bot - s_top) * k / steps;
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n", SCALE_X, y1, s_w,
                (s_bot - s_top) / steps + 0.3, col);
    }
    fputs("</g>\n", f);
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#222\"/>\n",
            SCALE_X, s_top, s_w, s_bot - s_top);
    fputs("<g font-size=\"13\" fill=\"#222\">\n", f);
    for (int i = 0;; i++) {
        double v = sc.lo + i * sc.step;
        if (v > sc.hi + 1e-9 * sc.step)
            break;
        if (fabs(v) > tmax / 1e3 * (1 + 1e-9))
            continue;
        double y = s_top + (s_bot - s_top) * (1.0 - (v * 1e3 / tmax + 1.0) / 2.0);
        char lab[64];
        tick_label(lab, sizeof lab, v, sc.decimals);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#222\"/>\n", SCALE_X + s_w, y,
                SCALE_X + s_w + 5, y);
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">%s</text>\n", SCALE_X + s_w + 9, y + 4, lab);
    }
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\">τ<tspan dy=\"0.3em\" font-size=\"75%%\">x</tspan>"
               "<tspan dy=\"-0.3em\"> (kPa)</tspan></text>\n", SCALE_X - 4, s_top - 12);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">away from O</text>\n", SCALE_X - 10, s_top - 30);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">towards O</text>\n", SCALE_X - 10, s_bot + 22);
    fputs("</g>\n</svg>\n", f);

    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    return TT_OK;
}

tt_status svg_write_topview(const char *path, const tt_scenario *s, const tt_result *r, char *err, size_t errlen)
{
    tt_outfile of;
    if (tt_outfile_open(&of, path, NULL, err, errlen) != TT_OK)
        return TT_ERR_IO;
    tt_status st = svg_render_topview(of.fp, s, r, err, errlen);
    if (st != TT_OK) {
        tt_outfile_abort(&of);
        return st;
    }
    return tt_outfile_commit(&of, err, errlen);
}
