/* png.c — a figure (figure.h) as PNG, drawn by gnuplot (png.h): the data
 * and a script in a private temporary folder, gnuplot run without a shell,
 * its output written into the temporary file of an atomic write
 * (outfile.h). The axes, colours and dashes are the SVG's (axis.h,
 * svg.h), so the two exports look alike. */
#include "png.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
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

#include "axis.h"
#include "outfile.h"
#include "svg.h"
#include "textfile.h"
#include "topview.h"

#define PNG_MAX_BYTES (64u << 20)   /* a figure is a few hundred kB */

extern char **environ;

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

/* gnuplot's point type for a style's mark (figure.h): filled shapes for
 * the outer track, open ones for the inner; 0 = no points (the 1:1 line). */
static int gp_point_type(int style)
{
    bool filled;
    switch (figure_style_mark(style, &filled)) {
    case FIGURE_MARK_SQUARE:        return filled ? 5 : 4;
    case FIGURE_MARK_TRIANGLE:      return filled ? 9 : 8;
    case FIGURE_MARK_CIRCLE:        return filled ? 7 : 6;
    case FIGURE_MARK_DIAMOND:       return filled ? 13 : 12;
    case FIGURE_MARK_TRIANGLE_DOWN: return filled ? 11 : 10;
    case FIGURE_MARK_CROSS:         return 2;
    case FIGURE_MARK_SLASH:         return 0;
    }
    return 7;
}

/* The script's start: UTF-8, the PNG terminal (cairo when there is one), the output file. */
static void gp_terminal(FILE *f, const char *png)
{
    fputs("set encoding utf8\n"
          "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
          "  set terminal pngcairo size 1350,840 font 'DejaVu Sans,15' linewidth 1.5 noenhanced\n"
          "} else {\n"
          "  set terminal png size 1350,840 noenhanced\n"
          "}\n", f);
    fputs("set output ", f);
    put_gp_string(f, png);
    fputc('\n', f);
}

static bool write_gp_script(const char *path, const char *data, const char *png, const figure *fig,
                            const axis_scale *ax, const axis_scale *ay)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    gp_terminal(f, png);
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
    /* the runs' names beside their points (field check) */
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        for (size_t i = 0; ser->labelled && i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            if (!ser->valid[i] || !fig->point_label[i][0] || !isfinite(ser->x[i]) || !isfinite(ser->y[i]))
                continue;
            fputs("set label ", f);
            put_gp_string(f, fig->point_label[i]);
            fprintf(f, " at %.17g,%.17g offset 0.8,0.6 font ',10' tc rgb '#333333'\n", ser->x[i], ser->y[i]);
        }
    }
    fputs("plot ", f);
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        int v = FIGURE_STYLE_VARIANT(ser->style);
        int pt = gp_point_type(ser->style);
        char key[160];
        if (ser->coincident && ser->same_as < fig->nseries)
            snprintf(key, sizeof key, "%s = %s (coincide)", ser->label, fig->series[ser->same_as].label);
        else
            snprintf(key, sizeof key, "%s", ser->label);
        put_gp_string(f, data);
        if (ser->points_only)
            fprintf(f, " index %zu using 1:2 with points pt %d ps 1.6 lc rgb '%s' title ",
                    s, pt, svg_track_colour(ser->style));
        else if (pt == 0)
            fprintf(f, " index %zu using 1:2 with lines lw 2.5 dt %d lc rgb '%s' title ",
                    s, ser->coincident ? 2 : (v >= 0 ? v : 0) % 5 + 1, svg_track_colour(ser->style));
        else
            fprintf(f, " index %zu using 1:2 with linespoints lw 2.5 dt %d pt %d ps 1.3 pi %zu lc rgb '%s' title ",
                    s, ser->coincident ? 2 : (v >= 0 ? v : 0) % 5 + 1, pt, ser->n >= 16 ? ser->n / 8 : 2,
                    svg_track_colour(ser->style));
        put_gp_string(f, key);
        fputs(", \\\n     ", f);
    }
    for (size_t m = 0; m < fig->nmarkers; m++) {
        put_gp_string(f, data);
        fprintf(f, " index %zu using 1:2 with points pt 1 ps 3 lw 3 lc rgb '%s' notitle, \\\n     ",
                fig->nseries + m, svg_track_colour(fig->marker_style[m]));
    }
    /* The legend entry of the markers, in a neutral colour; it also ends
     * the list after the trailing comma. */
    fputs("NaN with points pt 1 ps 3 lw 3 lc rgb '#222222' ", f);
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

/* What one PNG needs written before gnuplot runs: the data and the
 * script that draws it into png. */
typedef bool (*png_input_fn)(const char *data, const char *script, const char *png, const void *ctx);

/* gnuplot in a private temporary folder; its PNG then goes to path
 * through the one writer. */
static tt_status run_png(const char *path, png_input_fn write_input, const void *ctx, char *err, size_t errlen)
{
    char gnuplot[PATH_MAX];
    if (!find_gnuplot(gnuplot, sizeof gnuplot)) {
        snprintf(err, errlen, "PNG export needs gnuplot, which is not installed "
                 "(apt-get install gnuplot-nox); use a .svg file name for SVG, which needs nothing");
        return TT_ERR_UNSUPPORTED;
    }
    const char *tmp = getenv("TMPDIR");
    char dir[PATH_MAX];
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

    /* gnuplot writes into our private folder; the finished PNG then goes
     * to path through the one writer (atomic, links and devices kept) */
    char png[4200];
    snprintf(png, sizeof png, "%s/figure.png", dir);
    tt_status st = TT_OK;
    if (!write_input(data, script, png, ctx)) {
        snprintf(err, errlen, "cannot write gnuplot input in %s: %s", dir, strerror(errno));
        st = TT_ERR_IO;
    } else if (!run_gnuplot(gnuplot, script, log, err, errlen)) {
        st = TT_ERR_IO;
    } else {
        char *bytes = NULL, why[600];
        size_t n = 0;
        if (tt_textfile_read(png, PNG_MAX_BYTES, &bytes, &n, why, sizeof why) != TT_OK || n == 0) {
            snprintf(err, errlen, "gnuplot wrote no PNG (no png terminal?)");
            st = TT_ERR_IO;
        } else {
            st = tt_outfile_write(path, bytes, n, NULL, err, errlen);
        }
        free(bytes);
    }
    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    unlink(data);
    unlink(script);
    unlink(log);
    unlink(png);
    rmdir(dir);
    return st;
}

typedef struct {
    const figure *fig;
    axis_scale ax, ay;
} figure_input;

static bool write_figure_input(const char *data, const char *script, const char *png, const void *ctx)
{
    const figure_input *in = ctx;
    return write_gp_data(data, in->fig) && write_gp_script(script, data, png, in->fig, &in->ax, &in->ay);
}

tt_status png_write_figure(const char *path, const figure *fig, char *err, size_t errlen)
{
    figure_input in = { .fig = fig };
    tt_status fit = axis_fit_figure(fig, &in.ax, &in.ay, err, errlen);
    if (fit != TT_OK)
        return fit;
    return run_png(path, write_figure_input, &in, err, errlen);
}

/* ---- the top view ------------------------------------------------------------ */

/* Each patch a grid of tau_x (kPa), one gnuplot index each; X mirrored
 * for a right turn, as on screen. */
static bool write_topview_input(const char *data, const char *script, const char *png, const void *ctx)
{
    const topview *tv = ctx;
    FILE *f = fopen(data, "w");
    if (!f)
        return false;
    const double Xc[2] = { tv->X_outer, tv->X_inner };
    const double sign = tv->right ? -1.0 : 1.0;
    const int nx = 16;
    int ny = (int)lround(nx * tv->L / tv->b);
    ny = ny < 8 ? 8 : ny > 80 ? 80 : ny;
    for (int t = 0; t < 2; t++) {
        for (int j = 0; j < ny; j++) {
            double Y = -tv->L / 2 + (j + 0.5) * tv->L / ny;
            for (int i = 0; i < nx; i++) {
                /* a right turn runs the columns the other way, so X stays ascending */
                int ii = tv->right ? nx - 1 - i : i;
                double X = Xc[t] - tv->b / 2 + (ii + 0.5) * tv->b / nx;
                bool on;
                double v = topview_stress(tv, X, Y, &on);
                fprintf(f, "%.9g %.9g %.9g\n", sign * X, Y, v / 1e3);
            }
            fputc('\n', f);
        }
        fputs("\n\n", f);
    }
    if (fclose(f) != 0)
        return false;
    f = fopen(script, "w");
    if (!f)
        return false;
    double tmax = topview_tau_max(tv) / 1e3;
    if (!(tmax > 0))
        tmax = 1;
    char title[300], head[160], tau[96];
    topview_title(tv, TOPVIEW_TITLE_FULL, head, sizeof head);
    topview_tau_max_text(tv, tau, sizeof tau);
    snprintf(title, sizeof title, "%s; %s", head, tau);
    gp_terminal(f, png);
    fputs("set title ", f);   put_gp_string(f, title); fputc('\n', f);
    fputs("set size ratio -1\nunset key\nset grid lc rgb '#e3e3e3'\n", f);
    fputs("set xlabel 'lateral distance from O (m)'\nset ylabel 'forward (m)'\n", f);
    fputs("set palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n", f);
    fprintf(f, "set cbrange [%.9g:%.9g]\n", -tmax, tmax);
    fputs("set cblabel 'τ_x (kPa): − towards O, + away from O'\n", f);
    fprintf(f, "set label 1 'C (vehicle centre)' at %.9g,0 point pt 7 ps 1.5 offset 1,-1 front\n", sign * tv->Rs);
    fprintf(f, "set arrow 1 from %.9g,0 to %.9g,%.9g lw 2 lc rgb '#111111' front\n", sign * tv->Rs, sign * tv->Rs,
            tv->L / 2);
    fprintf(f, "set label 2 'heading' at %.9g,%.9g offset 1,0 front\n", sign * tv->Rs, tv->L / 2);
    if (tv->o_near)
        fprintf(f, "set label 3 'O (turning centre)' at 0,%.9g %s point pt 1 ps 3 lw 2 offset %s,1 front\n",
                tv->s0, tv->right ? "right" : "left", tv->right ? "-1" : "1");
    else if (!tv->straight)
        fprintf(f, "set label 3 'O (turning centre) %.3g m %s' at graph %s, graph 0.5%s\n", tv->Rs,
                tv->right ? "→" : "←", tv->right ? "0.98" : "0.02", tv->right ? " right" : "");
    fprintf(f, "set label 4 'outer' at %.9g,%.9g center offset 0,1\n", sign * tv->X_outer, tv->L / 2);
    fprintf(f, "set label 5 'inner' at %.9g,%.9g center offset 0,1\n", sign * tv->X_inner, tv->L / 2);
    fputs("plot ", f);
    put_gp_string(f, data);
    fputs(" index 0 using 1:2:3 with image, ", f);
    put_gp_string(f, data);
    fputs(" index 1 using 1:2:3 with image\n", f);
    return fclose(f) == 0;
}

tt_status png_write_topview(const char *path, const tt_scenario *s, const tt_result *r, char *err, size_t errlen)
{
    topview tv;
    if (topview_build(s, r, &tv) != TT_OK) {
        snprintf(err, errlen, "the top view needs a valid operating point (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    return run_png(path, write_topview_input, &tv, err, errlen);
}
