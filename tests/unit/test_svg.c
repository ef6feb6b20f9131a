/* test_svg.c — SVG export of a figure: structure, axis ticks, legend,
 * subscripts, escaping, gaps at invalid points, the C locale, and the
 * atomic file write. xmllint checks real figures in tests/golden. */
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "figure.h"
#include "png.h"
#include "svg.h"
#include "testlocale.h"

static size_t count(const char *hay, const char *needle)
{
    size_t n = 0;
    for (const char *p = strstr(hay, needle); p; p = strstr(p + 1, needle))
        n++;
    return n;
}

/* Two curves over slip 0.05..0.95, the second with an invalid point. */
static void two_curves(figure *fig)
{
    memset(fig, 0, sizeof *fig);
    fig->kind = FIGURE_SLIP;
    snprintf(fig->title, sizeof fig->title, "M vs slip <test> & co");
    snprintf(fig->x_label, sizeof fig->x_label, "slip ratio σ_o");
    snprintf(fig->y_label, sizeof fig->y_label, "moment (kN·m)");
    fig->nseries = 2;
    fig->y_from_zero = true;
    for (int s = 0; s < 2; s++) {
        figure_series *ser = &fig->series[s];
        snprintf(ser->label, sizeof ser->label, s ? "M_i, Z0 = 8 cm" : "M_o, Z0 = 8 cm");
        ser->style = FIGURE_STYLE(s, 0);
        ser->n = 10;
        for (size_t i = 0; i < 10; i++) {
            ser->x[i] = 0.05 + 0.1 * (double)i;
            ser->y[i] = (s ? 2.8 : 2.6) - 0.2 * (double)i;
            ser->valid[i] = !(s == 1 && i == 5);
        }
    }
    fig->nmarkers = 1;
    fig->marker_x[0] = 0.45;
    fig->marker_y[0] = 1.8;
    fig->marker_style[0] = FIGURE_STYLE(0, 0);
}

/* The SVG as a malloc'ed string (through a temporary file: GCC 12's
 * dangling-pointer analysis misreads open_memstream). */
static char *render(const figure *fig, tt_status *st)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    char err[256];
    *st = svg_render_figure(f, fig, err, sizeof err);
    long len = ftell(f);
    assert_true(len >= 0);
    rewind(f);
    char *buf = malloc((size_t)len + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)len, f), (size_t)len);
    buf[len] = '\0';
    fclose(f);
    return buf;
}

static void test_structure_ticks_legend(void **state)
{
    (void)state;
    figure fig;
    two_curves(&fig);
    tt_status st;
    char *svg = render(&fig, &st);
    assert_int_equal(st, TT_OK);
    assert_non_null(strstr(svg, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
    assert_non_null(strstr(svg, "xmlns=\"http://www.w3.org/2000/svg\""));
    assert_int_equal(count(svg, "<path fill=\"none\""), 2);   /* one per curve */
    /* each curve carries its mark (outer: filled square, inner: hollow),
     * the same one drawn in its legend entry */
    /* every second point of the 10 (staggered; point 5 of the inner curve
     * is invalid), one in each legend entry, and the plot frame */
    assert_int_equal(count(svg, "<rect x="), 5 + 4 + 2 + 1);
    /* the x axis 0.05..0.95 gets ticks 0.0, 0.1, ... 1.0 */
    assert_non_null(strstr(svg, ">0.0</text>"));
    assert_non_null(strstr(svg, ">1.0</text>"));
    assert_null(strstr(svg, ">1.1</text>"));
    /* y from 0 (moments are magnitudes: the axis starts at zero) */
    assert_non_null(strstr(svg, ">0.0</text>"));
    assert_non_null(strstr(svg, ">3.0</text>"));
    /* legend: both curves with subscripts, and the operating point */
    assert_non_null(strstr(svg, "M<tspan dy=\"0.3em\" font-size=\"75%\">o</tspan>"));
    assert_non_null(strstr(svg, "M<tspan dy=\"0.3em\" font-size=\"75%\">i</tspan>"));
    assert_non_null(strstr(svg, "operating point"));
    assert_int_equal(count(svg, "class=\"operating-point\""), 2);   /* marker + legend symbol */
    assert_int_equal(count(svg, "fill=\"#fff\" stroke=\"#c8312c\""), 4 + 1);      /* hollow inner marks */
    /* escaping */
    assert_non_null(strstr(svg, "M vs slip &lt;test&gt; &amp; co"));
    assert_null(strstr(svg, "<test>"));
    /* closes */
    assert_non_null(strstr(svg, "</svg>\n"));
    free(svg);
}

static void test_gap_at_invalid_point(void **state)
{
    (void)state;
    figure fig;
    two_curves(&fig);
    tt_status st;
    char *svg = render(&fig, &st);
    assert_int_equal(st, TT_OK);
    /* the first curve is one stroke (one M), the second breaks at point 5 */
    const char *second = strstr(strstr(svg, "<path fill=\"none\"") + 1, "<path fill=\"none\"");
    assert_non_null(second);
    const char *d = strstr(second, " d=\"");
    const char *end = strchr(d + 4, '"');
    size_t moves = 0;
    for (const char *p = d + 4; p < end; p++)
        moves += *p == 'M';
    assert_int_equal(moves, 2);
    free(svg);
}

static void test_numbers_in_c_locale(void **state)
{
    (void)state;
    /* A decimal comma would break every coordinate. */
    assert_non_null(test_comma_locale(LC_NUMERIC));
    char probe[16];
    snprintf(probe, sizeof probe, "%.1f", 0.1);
    assert_string_equal(probe, "0,1");      /* the locale is really active */
    figure fig;
    two_curves(&fig);
    tt_status st;
    char *svg = render(&fig, &st);
    setlocale(LC_NUMERIC, "C");
    assert_int_equal(st, TT_OK);
    assert_null(strstr(svg, ">0,1</text>"));
    assert_non_null(strstr(svg, ">0.1</text>"));
    free(svg);
}

static void test_empty_figure_refused(void **state)
{
    (void)state;
    figure fig;
    two_curves(&fig);
    for (size_t s = 0; s < 2; s++)
        for (size_t i = 0; i < 10; i++)
            fig.series[s].valid[i] = false;
    fig.nmarkers = 0;
    tt_status st;
    char *svg = render(&fig, &st);
    assert_int_equal(st, TT_ERR_INVALID);
    assert_string_equal(svg, "");
    free(svg);
}

static void test_atomic_write(void **state)
{
    (void)state;
    char dir[] = "/tmp/tt-svg-test-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256], err[512];
    snprintf(path, sizeof path, "%s/fig.svg", dir);
    figure fig;
    two_curves(&fig);
    assert_int_equal(svg_write_figure(path, &fig, err, sizeof err), TT_OK);
    struct stat sb;
    assert_int_equal(stat(path, &sb), 0);
    assert_true(sb.st_size > 1000);
    /* a figure that cannot be drawn leaves the old file as it was */
    figure empty;
    memset(&empty, 0, sizeof empty);
    assert_int_equal(svg_write_figure(path, &empty, err, sizeof err), TT_ERR_INVALID);
    struct stat sb2;
    assert_int_equal(stat(path, &sb2), 0);
    assert_int_equal(sb2.st_size, sb.st_size);
    /* a folder that does not exist is an I/O error naming the path */
    char bad[300];
    snprintf(bad, sizeof bad, "%s/no/such/dir/fig.svg", dir);
    assert_int_equal(svg_write_figure(bad, &fig, err, sizeof err), TT_ERR_IO);
    assert_non_null(strstr(err, "no/such/dir/fig.svg"));
    unlink(path);
    assert_int_equal(rmdir(dir), 0);   /* no temporary left behind */
}

static void test_png_without_gnuplot(void **state)
{
    (void)state;
    setenv("TRACKTURN_GNUPLOT", "/nonexistent/gnuplot", 1);
    figure fig;
    two_curves(&fig);
    char err[512];
    assert_int_equal(png_write_figure("/tmp/tt-never-written.png", &fig, err, sizeof err), TT_ERR_UNSUPPORTED);
    assert_non_null(strstr(err, "gnuplot"));
    assert_int_equal(access("/tmp/tt-never-written.png", F_OK), -1);
    unsetenv("TRACKTURN_GNUPLOT");
}

/* Scatter series (the field-check figure): one mark per valid point, none
 * for an invalid one, no polyline; the note and the marker label shown. */
static void test_scatter_note_and_marker_label(void **state)
{
    (void)state;
    figure fig;
    two_curves(&fig);
    fig.series[0].points_only = true;     /* 10 filled squares */
    fig.series[1].points_only = true;     /* 9 hollow ones: point 5 invalid */
    snprintf(fig.note, sizeof fig.note, "curves: paper's model at imposed slip; ● predicted");
    snprintf(fig.marker_label, sizeof fig.marker_label, "predicted (E4)");
    tt_status st;
    char *svg = render(&fig, &st);
    assert_int_equal(st, TT_OK);
    /* filled squares: 10 points + 1 legend; hollow squares 9 + 1 (point 5
     * invalid); the operating point and its legend symbol */
    assert_int_equal(count(svg, "\" fill=\"#1f5fa8\"/>"), 10 + 1);
    assert_int_equal(count(svg, "fill=\"#fff\" stroke=\"#c8312c\""), 9 + 1);
    assert_int_equal(count(svg, "class=\"operating-point\""), 2);
    assert_int_equal(count(svg, "stroke-linejoin"), 0);     /* no curve drawn */
    assert_non_null(strstr(svg, "paper&apos;s model at imposed slip; ● predicted"));
    assert_non_null(strstr(svg, ">predicted (E4)</text>"));
    assert_null(strstr(svg, "operating point"));
    free(svg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_structure_ticks_legend),
        cmocka_unit_test(test_gap_at_invalid_point),
        cmocka_unit_test(test_numbers_in_c_locale),
        cmocka_unit_test(test_empty_figure_refused),
        cmocka_unit_test(test_atomic_write),
        cmocka_unit_test(test_png_without_gnuplot),
        cmocka_unit_test(test_scatter_note_and_marker_label),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
