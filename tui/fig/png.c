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

static bool write_gp_script(const char *path, const char *data, const char *png, const figure *fig,
                            const axis_scale *ax, const axis_scale *ay)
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
                    s, FIGURE_STYLE_TRACK(ser->style) == 1 ? 9 : 7, svg_track_colour(ser->style));
        else
            fprintf(f, " index %zu using 1:2 with lines lw 2.5 dt %d lc rgb '%s' title ",
                    s, (v >= 0 ? v : 0) % 3 + 1, svg_track_colour(ser->style));
        put_gp_string(f, ser->label);
        fputs(", \\\n     ", f);
    }
    for (size_t m = 0; m < fig->nmarkers; m++) {
        put_gp_string(f, data);
        fprintf(f, " index %zu using 1:2 with points pt 6 ps 2 lw 2 lc rgb '%s' notitle, \\\n     ",
                fig->nseries + m, svg_track_colour(fig->marker_style[m]));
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

tt_status png_write_figure(const char *path, const figure *fig, char *err, size_t errlen)
{
    char gnuplot[PATH_MAX];
    if (!find_gnuplot(gnuplot, sizeof gnuplot)) {
        snprintf(err, errlen, "PNG export needs gnuplot, which is not installed "
                 "(apt-get install gnuplot-nox); use a .svg file name for SVG, which needs nothing");
        return TT_ERR_UNSUPPORTED;
    }
    axis_scale ax, ay;
    tt_status fit = axis_fit_figure(fig, &ax, &ay, err, errlen);
    if (fit != TT_OK)
        return fit;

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
    if (!write_gp_data(data, fig) || !write_gp_script(script, data, png, fig, &ax, &ay)) {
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
