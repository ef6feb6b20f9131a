/* svg.c — a figure (figure.h) as a stand-alone SVG for slides and
 * reports, and as PNG through gnuplot.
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
#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <spawn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "outfile.h"

extern char **environ;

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

static const char *colour_of(int style)
{
    int t = FIGURE_STYLE_TRACK(style);
    return track_colour[(t >= 0 ? t : 0) % 3];
}

static const char *dash_of(int style)
{
    int v = FIGURE_STYLE_VARIANT(style);
    return variant_dash[(v >= 0 ? v : 0) % 3];
}

/* ---- axis ticks -------------------------------------------------------- */

typedef struct {
    double lo, hi;     /* axis range, widened to whole steps */
    double step;
    int decimals;      /* for the tick labels */
} svg_axis;

/* 1, 2 or 5 times a power of ten, near span/target. */
static double nice_step(double span, int target)
{
    double raw = span / target;
    double mag = pow(10.0, floor(log10(raw)));
    double f = raw / mag;
    double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return nice * mag;
}

static void axis_make(svg_axis *a, double lo, double hi, int target)
{
    if (!(hi > lo)) {          /* one value, or nothing: give it some room */
        double pad = fabs(lo) > 0 ? 0.1 * fabs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    a->step = nice_step(hi - lo, target);
    /* The small tolerance keeps 0.95 from opening a new step at 1.0. */
    a->lo = floor(lo / a->step + 1e-9) * a->step;
    a->hi = ceil(hi / a->step - 1e-9) * a->step;
    double d = -floor(log10(a->step) + 1e-9);
    a->decimals = d > 0 ? (int)d : 0;
}

static double map(const svg_axis *a, double v, double from, double to)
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

/* ---- data range -------------------------------------------------------- */

static bool figure_range(const figure *fig, double *xlo, double *xhi, double *ylo, double *yhi)
{
    bool any = false;
    *xlo = *ylo = INFINITY;
    *xhi = *yhi = -INFINITY;
    for (size_t s = 0; s < fig->nseries && s < FIGURE_MAX_SERIES; s++) {
        const figure_series *ser = &fig->series[s];
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (!ser->valid[i] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            any = true;
            *xlo = fmin(*xlo, ser->x[i]); *xhi = fmax(*xhi, ser->x[i]);
            *ylo = fmin(*ylo, ser->y[i]); *yhi = fmax(*yhi, ser->y[i]);
        }
    }
    for (size_t m = 0; m < fig->nmarkers && m < FIGURE_MAX_SERIES; m++) {
        if (!isfinite(fig->marker_x[m]) || !isfinite(fig->marker_y[m]))
            continue;
        *xlo = fmin(*xlo, fig->marker_x[m]); *xhi = fmax(*xhi, fig->marker_x[m]);
        *ylo = fmin(*ylo, fig->marker_y[m]); *yhi = fmax(*yhi, fig->marker_y[m]);
    }
    /* Moments and torques are magnitudes: an honest axis starts at zero. */
    if (any && *ylo > 0) *ylo = 0;
    if (any && *yhi < 0) *yhi = 0;
    return any;
}

/* ---- the SVG ----------------------------------------------------------- */

static void render_axes(FILE *f, const figure *fig, const svg_axis *ax, const svg_axis *ay)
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
    const char *c = colour_of(style);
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

static void render_series(FILE *f, const figure_series *ser, const svg_axis *ax, const svg_axis *ay)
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
    const char *dash = dash_of(ser->style);
    fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"2.5\" stroke-linejoin=\"round\"%s%s%s d=\"",
            colour_of(ser->style), *dash ? " stroke-dasharray=\"" : "", dash, *dash ? "\"" : "");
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
        const char *dash = dash_of(ser->style);
        if (ser->points_only)
            render_mark(f, ser->style, LEGEND_X + 18, y);
        else
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"2.5\"%s%s%s/>\n",
                    LEGEND_X, y, LEGEND_X + 36, y, colour_of(ser->style),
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
    double xlo, xhi, ylo, yhi;
    if (!fig || fig->nseries == 0 || !figure_range(fig, &xlo, &xhi, &ylo, &yhi)) {
        snprintf(err, errlen, "the figure has no valid points to draw (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    svg_axis ax, ay;
    axis_make(&ax, xlo, xhi, 8);
    axis_make(&ay, ylo, yhi, 6);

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
                map(&ay, fig->marker_y[m], PLOT_BOTTOM, PLOT_TOP), colour_of(fig->marker_style[m]));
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
    if (tt_outfile_open(&of, path, err, errlen) != TT_OK)
        return TT_ERR_IO;
    tt_status st = svg_render_figure(of.fp, fig, err, errlen);
    if (st != TT_OK) {
        tt_outfile_abort(&of);
        return st;
    }
    return tt_outfile_commit(&of, err, errlen);
}

/* ---- PNG through gnuplot ----------------------------------------------- */

/* The gnuplot program: $TRACKTURN_GNUPLOT if set, else "gnuplot" on PATH.
 * Returns false when it cannot be found or run. */
static bool find_gnuplot(char *buf, size_t len)
{
    const char *override = getenv("TRACKTURN_GNUPLOT");
    if (override && *override) {
        snprintf(buf, len, "%s", override);
        return access(buf, X_OK) == 0;
    }
    const char *path = getenv("PATH");
    if (!path || !*path)
        path = "/usr/local/bin:/usr/bin:/bin";
    while (*path) {
        size_t n = strcspn(path, ":");
        if (n > 0 && (size_t)snprintf(buf, len, "%.*s/gnuplot", (int)n, path) < len && access(buf, X_OK) == 0)
            return true;
        path += n;
        if (*path == ':')
            path++;
    }
    return false;
}

/* A gnuplot single-quoted string: no escapes inside, '' is a quote. */
static void put_gp_string(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'')
            fputc('\'', f);
        if ((unsigned char)*s >= 0x20)
            fputc(*s, f);
    }
    fputc('\'', f);
}

/* Data: one gnuplot "index" block per curve, a blank line where a point
 * is invalid (gnuplot breaks the line there), then the markers. */
static bool write_gp_data(const char *path, const figure *fig)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (ser->valid[i] && isfinite(ser->x[i]) && isfinite(ser->y[i]))
                fprintf(f, "%.17g %.17g\n", ser->x[i], ser->y[i]);
            else
                fputc('\n', f);
        }
        fputs("\n\n", f);
    }
    for (size_t m = 0; m < fig->nmarkers; m++)
        fprintf(f, "%.17g %.17g\n\n\n", fig->marker_x[m], fig->marker_y[m]);
    return fclose(f) == 0;
}

static bool write_gp_script(const char *path, const char *data, const char *png, const figure *fig,
                            const svg_axis *ax, const svg_axis *ay)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    fputs("set encoding utf8\n"
          "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
          "  set terminal pngcairo size 1350,840 font 'DejaVu Sans,15' linewidth 1.5 noenhanced\n"
          "} else {\n"
          "  set terminal png size 1350,840 noenhanced\n"
          "}\n", f);
    fputs("set output ", f);  put_gp_string(f, png);         fputc('\n', f);
    char title[200];
    if (fig->note[0])
        snprintf(title, sizeof title, "%s; %s", fig->title, fig->note);
    else
        snprintf(title, sizeof title, "%s", fig->title);
    fputs("set title ", f);   put_gp_string(f, title);       fputc('\n', f);
    fputs("set xlabel ", f);  put_gp_string(f, fig->x_label); fputc('\n', f);
    fputs("set ylabel ", f);  put_gp_string(f, fig->y_label); fputc('\n', f);
    fprintf(f, "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\n", ax->lo, ax->hi, ay->lo, ay->hi);
    fprintf(f, "set xtics %.17g\nset ytics %.17g\n", ax->step, ay->step);
    fputs("set grid lc rgb '#e3e3e3'\nset key outside right top\nset border lw 1.2\n", f);
    fputs("plot ", f);
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        int v = FIGURE_STYLE_VARIANT(ser->style);
        put_gp_string(f, data);
        if (ser->points_only)
            fprintf(f, " index %zu using 1:2 with points pt %d ps 1.6 lc rgb '%s' title ",
                    s, FIGURE_STYLE_TRACK(ser->style) == 1 ? 9 : 7, colour_of(ser->style));
        else
            fprintf(f, " index %zu using 1:2 with lines lw 2.5 dt %d lc rgb '%s' title ",
                    s, (v >= 0 ? v : 0) % 3 + 1, colour_of(ser->style));
        put_gp_string(f, ser->label);
        fputs(", \\\n     ", f);
    }
    for (size_t m = 0; m < fig->nmarkers; m++) {
        put_gp_string(f, data);
        fprintf(f, " index %zu using 1:2 with points pt 6 ps 2 lw 2 lc rgb '%s' notitle, \\\n     ",
                fig->nseries + m, colour_of(fig->marker_style[m]));
    }
    /* The legend entry of the markers, in a neutral colour; it also ends
     * the list after the trailing comma. */
    fputs("NaN with points pt 6 ps 2 lw 2 lc rgb '#222222' ", f);
    if (fig->nmarkers) {
        fputs("title ", f);
        put_gp_string(f, fig->marker_label[0] ? fig->marker_label : "operating point");
        fputc('\n', f);
    } else {
        fputs("notitle\n", f);
    }
    return fclose(f) == 0;
}

/* Run gnuplot on the script; false with its first error line in err. */
static bool run_gnuplot(const char *gnuplot, const char *script, const char *log, char *err, size_t errlen)
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    char *argv[] = { (char *)"gnuplot", (char *)script, NULL };
    pid_t pid;
    int rc = posix_spawn(&pid, gnuplot, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        snprintf(err, errlen, "cannot run %s: %s", gnuplot, strerror(rc));
        return false;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            snprintf(err, errlen, "waiting for gnuplot: %s", strerror(errno));
            return false;
        }
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return true;
    char line[200] = "";
    FILE *f = fopen(log, "r");
    if (f) {
        /* gnuplot echoes the failing line first; the reason follows it. */
        char buf[200];
        while (fgets(buf, sizeof buf, f))
            if (strstr(buf, "rror") || strstr(buf, "arning")) { snprintf(line, sizeof line, "%s", buf); break; }
        fclose(f);
    }
    line[strcspn(line, "\n")] = '\0';
    snprintf(err, errlen, "gnuplot failed making the PNG%s%s", *line ? ": " : "", line);
    return false;
}

tt_status svg_write_png(const char *path, const figure *fig, char *err, size_t errlen)
{
    char gnuplot[4096];
    if (!find_gnuplot(gnuplot, sizeof gnuplot)) {
        snprintf(err, errlen, "PNG export needs gnuplot, which is not installed "
                 "(apt-get install gnuplot-nox); use a .svg file name for SVG, which needs nothing");
        return TT_ERR_UNSUPPORTED;
    }
    double xlo, xhi, ylo, yhi;
    if (!fig || fig->nseries == 0 || !figure_range(fig, &xlo, &xhi, &ylo, &yhi)) {
        snprintf(err, errlen, "the figure has no valid points to draw (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    svg_axis ax, ay;
    axis_make(&ax, xlo, xhi, 8);
    axis_make(&ay, ylo, yhi, 6);

    const char *tmp = getenv("TMPDIR");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/trackturn-png-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        snprintf(err, errlen, "cannot create a temporary directory in %s: %s",
                 tmp && *tmp ? tmp : "/tmp", strerror(errno));
        return TT_ERR_IO;
    }
    char data[4200], script[4200], log[4200];
    snprintf(data, sizeof data, "%s/figure.dat", dir);
    snprintf(script, sizeof script, "%s/figure.gp", dir);
    snprintf(log, sizeof log, "%s/gnuplot.log", dir);

    locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;

    tt_status st = TT_OK;
    tt_outfile of;   /* gnuplot writes into our temporary file, which is then renamed */
    if (tt_outfile_open(&of, path, err, errlen) != TT_OK) {
        st = TT_ERR_IO;
    } else if (!write_gp_data(data, fig) || !write_gp_script(script, data, of.temp_path, fig, &ax, &ay)) {
        snprintf(err, errlen, "cannot write gnuplot input in %s: %s", dir, strerror(errno));
        tt_outfile_abort(&of);
        st = TT_ERR_IO;
    } else if (!run_gnuplot(gnuplot, script, log, err, errlen)) {
        tt_outfile_abort(&of);
        st = TT_ERR_IO;
    } else {
        struct stat sb;
        if (stat(of.temp_path, &sb) != 0 || sb.st_size == 0) {
            snprintf(err, errlen, "gnuplot wrote no PNG (no png terminal?)");
            tt_outfile_abort(&of);
            st = TT_ERR_IO;
        } else if (tt_outfile_commit(&of, err, errlen) != TT_OK) {
            st = TT_ERR_IO;
        }
    }
    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    unlink(data);
    unlink(script);
    unlink(log);
    rmdir(dir);
    return st;
}
