/* svg.c — a figure (figure.h) as a stand-alone SVG for slides and
 * reports (png.c draws the same figure as PNG through gnuplot).
 *
 * The SVG is drawn by hand because it is small and fixed: a title, a
 * framed plot area with "nice" ticks (1, 2, 5 x 10^k) and a light grid,
 * one polyline per curve (broken where a point was invalid), the
 * operating point as open circles and a legend beside the plot. Curves
 * of the same track share a colour; the other depths of the slip plot
 * are dashed and dotted, as in the paper's Figs. 8-9. Numbers are written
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

/* Canvas and plot area, in SVG user units (px). */
#define SVG_W      900.0
#define SVG_H      560.0
#define PLOT_LEFT   90.0
#define PLOT_RIGHT 650.0
#define PLOT_TOP    60.0
#define PLOT_BOTTOM 480.0
#define LEGEND_X   670.0

static const char *const track_colour[] = { "#1f5fa8", "#c8312c", "#2e8b3a" };
static const char *const variant_dash[] = { "", "9 5", "2 4" };

const char *svg_track_colour(int style)
{
    int t = FIGURE_STYLE_TRACK(style);
    return track_colour[(t >= 0 ? t : 0) % 3];
}

const char *svg_track_dash(int style)
{
    int v = FIGURE_STYLE_VARIANT(style);
    return variant_dash[(v >= 0 ? v : 0) % 3];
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

/* One scatter mark centred at (x, y): a filled disc for the outer track,
 * a filled triangle for the inner one, a diamond otherwise. */
static void render_mark(FILE *f, int style, double x, double y)
{
    const char *c = svg_track_colour(style);
    switch (FIGURE_STYLE_TRACK(style)) {
    case 0:
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"5\" fill=\"%s\" fill-opacity=\"0.85\"/>\n", x, y, c);
        break;
    case 1:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" fill=\"%s\" fill-opacity=\"0.85\"/>\n",
                x, y - 6.0, x + 5.5, y + 4.0, x - 5.5, y + 4.0, c);
        break;
    default:
        fprintf(f, "<path d=\"M%.2f %.2f L%.2f %.2f L%.2f %.2f L%.2f %.2f Z\" fill=\"%s\"/>\n",
                x, y - 6.0, x + 6.0, y, x, y + 6.0, x - 6.0, y, c);
    }
}

static void render_series(FILE *f, const figure_series *ser, const axis_scale *ax, const axis_scale *ay)
{
    if (ser->points_only) {
        fputs("<g class=\"points\">\n", f);
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++)
            if (ser->valid[i] && isfinite(ser->x[i]) && isfinite(ser->y[i]))
                render_mark(f, ser->style, map(ax, ser->x[i], PLOT_LEFT, PLOT_RIGHT),
                            map(ay, ser->y[i], PLOT_BOTTOM, PLOT_TOP));
        fputs("</g>\n", f);
        return;
    }
    const char *dash = svg_track_dash(ser->style);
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
}

static void render_legend(FILE *f, const figure *fig)
{
    double y = PLOT_TOP + 12;
    fputs("<g font-size=\"14\" fill=\"#222\">\n", f);
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++) {
        const figure_series *ser = &fig->series[s];
        const char *dash = svg_track_dash(ser->style);
        if (ser->points_only)
            render_mark(f, ser->style, LEGEND_X + 18, y);
        else
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"2.5\"%s%s%s/>\n",
                    LEGEND_X, y, LEGEND_X + 36, y, svg_track_colour(ser->style),
                    *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
        fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">", LEGEND_X + 44, y + 5);
        put_text(f, ser->label);
        fputs("</text>\n", f);
        y += 24;
    }
    if (fig->nmarkers > 0) {
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"6\" fill=\"#fff\" stroke=\"#222\" stroke-width=\"2\"/>\n",
                LEGEND_X + 18, y);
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
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++)
        render_series(f, &fig->series[s], &ax, &ay);
    for (size_t m = 0; m < fig->nmarkers && m < FIGURE_MAX_SERIES; m++) {
        if (!isfinite(fig->marker_x[m]) || !isfinite(fig->marker_y[m]))
            continue;
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"6\" fill=\"#fff\" stroke=\"%s\" stroke-width=\"2.5\"/>\n",
                map(&ax, fig->marker_x[m], PLOT_LEFT, PLOT_RIGHT),
                map(&ay, fig->marker_y[m], PLOT_BOTTOM, PLOT_TOP), svg_track_colour(fig->marker_style[m]));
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
