/* export.c — a plot to a file in the format of its extension (export.h). */
#include "export.h"

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "batch.h"
#include "batch_write.h"
#include "json.h"
#include "outfile.h"
#include "png.h"
#include "svg.h"
#include "topview.h"

static const char *const accepted = "name the file .svg, .png (drawn by gnuplot), .csv or .json";

bool export_format_of(const char *path, export_format *fmt, char *err, size_t errlen)
{
    static const struct { const char *ext; export_format fmt; } known[] = {
        { ".svg", EXPORT_SVG }, { ".png", EXPORT_PNG }, { ".csv", EXPORT_CSV }, { ".json", EXPORT_JSON },
    };
    const char *base = path ? strrchr(path, '/') : NULL;
    base = base ? base + 1 : path ? path : "";
    const char *dot = strrchr(base, '.');
    if (!path || !*base || !dot || dot == base) {
        tt_errorf(err, errlen, "'%s': no extension to choose the format by; %s", path ? path : "", accepted);
        return false;
    }
    for (size_t k = 0; k < sizeof known / sizeof known[0]; k++) {
        if (strcasecmp(dot, known[k].ext) == 0) {
            if (fmt)
                *fmt = known[k].fmt;
            return true;
        }
    }
    tt_errorf(err, errlen, "'%s': %s is not a format trackturn writes; %s", path, dot, accepted);
    return false;
}

/* ---- CSV and JSON: the results, then the plot ---------------------------------- */

static const char *track_word(int style)
{
    static const char *const words[] = { "outer", "inner", "both" };
    return words[FIGURE_STYLE_TRACK(style)];
}

/* A plotted value: ten digits, more than any figure resolves (the
 * results above carry the round-trip digits). */
static void put_num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.10g", v);
    else
        fputs("null", f);
}

/* The figure's curves: one row per point, in the figure's units (its
 * axis labels name them); an invalid point has no y. */
static void csv_curves(FILE *f, const figure *fig)
{
    fputs("series,point,", f);
    batch_csv_text(f, fig->x_label);
    fputc(',', f);
    batch_csv_text(f, fig->y_label);
    fputc('\n', f);
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            batch_csv_text(f, ser->label);
            fputc(',', f);
            if (ser->labelled && fig->point_label[i][0])
                batch_csv_text(f, fig->point_label[i]);
            else
                fprintf(f, "%zu", i + 1);
            fputc(',', f);
            put_num(f, ser->x[i]);
            fputc(',', f);
            if (ser->valid[i])
                put_num(f, ser->y[i]);
            fputc('\n', f);
        }
    }
    for (size_t m = 0; m < fig->nmarkers; m++) {
        batch_csv_text(f, fig->marker_label[0] ? fig->marker_label : "operating point");
        fprintf(f, ",%s,", track_word(fig->marker_style[m]));
        put_num(f, fig->marker_x[m]);
        fputc(',', f);
        put_num(f, fig->marker_y[m]);
        fputc('\n', f);
    }
}

static void json_curves(FILE *f, const figure *fig)
{
    fputs("{\"kind\": ", f);
    json_string(f, figure_kind_name(fig->kind));
    fputs(", \"title\": ", f);
    json_string(f, fig->title);
    fputs(", \"note\": ", f);
    json_string(f, fig->note);
    fputs(",\n    \"x_label\": ", f);
    json_string(f, fig->x_label);
    fputs(", \"y_label\": ", f);
    json_string(f, fig->y_label);
    fputs(",\n    \"series\": [", f);
    for (size_t s = 0; s < fig->nseries; s++) {
        const figure_series *ser = &fig->series[s];
        fputs(s ? ",\n      {\"label\": " : "\n      {\"label\": ", f);
        json_string(f, ser->label);
        fputs(", \"coincides_with\": ", f);
        if (ser->coincident && ser->same_as < fig->nseries)
            json_string(f, fig->series[ser->same_as].label);
        else
            fputs("null", f);
        fputs(", \"points\": [", f);
        for (size_t i = 0; i < ser->n && i < FIGURE_MAX_POINTS; i++) {
            fputs(i ? ", [" : "[", f);
            put_num(f, ser->x[i]);
            fputs(", ", f);
            if (ser->valid[i])
                put_num(f, ser->y[i]);
            else
                fputs("null", f);
            if (ser->labelled && fig->point_label[i][0]) {
                fputs(", ", f);
                json_string(f, fig->point_label[i]);
            }
            fputc(']', f);
        }
        fputs("]}", f);
    }
    fputs("\n    ],\n    \"markers\": [", f);
    for (size_t m = 0; m < fig->nmarkers; m++) {
        fputs(m ? ", {\"label\": " : "{\"label\": ", f);
        json_string(f, fig->marker_label[0] ? fig->marker_label : "operating point");
        fprintf(f, ", \"track\": \"%s\", \"x\": ", track_word(fig->marker_style[m]));
        put_num(f, fig->marker_x[m]);
        fputs(", \"y\": ", f);
        put_num(f, fig->marker_y[m]);
        fputc('}', f);
    }
    fputs("]}", f);
}

/* The top view's stress field: tau_x (kPa) at the centres of a grid of
 * cells over each patch, in the left-turn frame (topview.h). */
#define TOP_NX 12
static int top_rows(const topview *tv)
{
    int ny = (int)lround(TOP_NX * tv->L / tv->b);
    return ny < 6 ? 6 : ny > 60 ? 60 : ny;
}

static void top_cell(const topview *tv, int t, int i, int j, double *X, double *Y)
{
    double Xc = t == 0 ? tv->X_outer : tv->X_inner;
    *X = Xc - tv->b / 2 + (i + 0.5) * tv->b / TOP_NX;
    *Y = tv->L / 2 - (j + 0.5) * tv->L / top_rows(tv);
}

static void csv_topview(FILE *f, const topview *tv)
{
    fputs("track,X from O (m),Y forward (m),tau_x (kPa)\n", f);
    for (int t = 0; t < 2; t++)
        for (int j = 0; j < top_rows(tv); j++)
            for (int i = 0; i < TOP_NX; i++) {
                double X, Y;
                bool on;
                top_cell(tv, t, i, j, &X, &Y);
                fprintf(f, "%s,", t == 0 ? "outer" : "inner");
                put_num(f, X);
                fputc(',', f);
                put_num(f, Y);
                fputc(',', f);
                put_num(f, topview_stress(tv, X, Y, &on) / 1e3);
                fputc('\n', f);
            }
}

static void json_topview(FILE *f, const topview *tv)
{
    fprintf(f, "{\"kind\": \"top\", \"direction\": \"%s\", \"frame\": \"X from O towards the vehicle, "
               "Y forward, m; tau_x > 0 away from O\",\n    \"C\": [", tv->right ? "right" : "left");
    put_num(f, tv->Rs);
    fputs(", 0], \"O\": ", f);
    if (tv->straight) {
        fputs("null", f);
    } else {
        fputs("[0, ", f);
        put_num(f, tv->s0);
        fputc(']', f);
    }
    fputs(",\n    \"tracks\": [", f);
    for (int t = 0; t < 2; t++) {
        fprintf(f, "%s{\"track\": \"%s\", \"tau_max_kPa\": ", t ? ", " : "", t == 0 ? "outer" : "inner");
        put_num(f, (t == 0 ? tv->tau_max_outer : tv->tau_max_inner) / 1e3);
        fputs(", \"cells\": [", f);
        for (int j = 0; j < top_rows(tv); j++)
            for (int i = 0; i < TOP_NX; i++) {
                double X, Y;
                bool on;
                top_cell(tv, t, i, j, &X, &Y);
                fputs(i || j ? ", [" : "[", f);
                put_num(f, X);
                fputs(", ", f);
                put_num(f, Y);
                fputs(", ", f);
                put_num(f, topview_stress(tv, X, Y, &on) / 1e3);
                fputc(']', f);
            }
        fputs("]}", f);
    }
    fputs("]}", f);
}

/* The results of the scenario as `trackturn --batch --format csv|json`
 * writes them; its messages (an invalid scenario) into err. */
static bool write_results(FILE *out, const export_plot *p, cli_format format, char *err, size_t errlen)
{
    static batch_job job;             /* large; the UI and batch call this from one thread */
    memset(&job, 0, sizeof job);
    job.base = *p->scenario;
    job.scenario_name = p->scenario_name ? p->scenario_name : "scenario";
    job.format = format;
    FILE *msgs = tmpfile();
    int rc = batch_run(&job, out, msgs ? msgs : stderr);
    if (rc != 0 && msgs) {
        char line[512] = "";
        rewind(msgs);
        if (fgets(line, sizeof line, msgs)) {
            line[strcspn(line, "\n")] = '\0';
            const char *why = strncmp(line, "trackturn: ", 11) == 0 ? line + 11 : line;
            tt_errorf(err, errlen, "no results to write: %s", why);
        } else {
            tt_errorf(err, errlen, "no results to write");
        }
    }
    if (msgs)
        fclose(msgs);
    return rc == 0;
}

static tt_status write_table(const char *path, const export_plot *p, export_format fmt, char *err, size_t errlen)
{
    topview tv;
    if (!p->fig && topview_build(p->scenario, p->result, &tv) != TT_OK) {
        tt_errorf(err, errlen, "the top view needs a valid operating point (is the scenario valid?)");
        return TT_ERR_INVALID;
    }
    tt_outfile of;
    if (tt_outfile_open(&of, path, NULL, err, errlen) != TT_OK)
        return TT_ERR_IO;
    locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;
    bool ok;
    if (fmt == EXPORT_CSV) {
        /* two tables, a blank line apart: the results, then the plot */
        ok = write_results(of.fp, p, CLI_FORMAT_CSV, err, errlen);
        if (ok) {
            fputc('\n', of.fp);
            if (p->fig)
                csv_curves(of.fp, p->fig);
            else
                csv_topview(of.fp, &tv);
        }
    } else {
        fputs("{\"results\": ", of.fp);
        ok = write_results(of.fp, p, CLI_FORMAT_JSON, err, errlen);
        if (ok) {
            fputs(",\n  \"plot\": ", of.fp);
            if (p->fig)
                json_curves(of.fp, p->fig);
            else
                json_topview(of.fp, &tv);
            fputs("\n}\n", of.fp);
        }
    }
    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    if (!ok) {
        tt_outfile_abort(&of);
        return TT_ERR_INVALID;
    }
    return tt_outfile_commit(&of, err, errlen);
}

tt_status export_write(const char *path, const export_plot *p, char *err, size_t errlen)
{
    export_format fmt;
    if (!export_format_of(path, &fmt, err, errlen))
        return TT_ERR_INVALID;
    if (!p || !p->scenario) {
        tt_errorf(err, errlen, "nothing to export");
        return TT_ERR_INVALID;
    }
    switch (fmt) {
    case EXPORT_SVG:
        return p->fig ? svg_write_figure(path, p->fig, err, errlen)
                      : svg_write_topview(path, p->scenario, p->result, err, errlen);
    case EXPORT_PNG:
        return p->fig ? png_write_figure(path, p->fig, err, errlen)
                      : png_write_topview(path, p->scenario, p->result, err, errlen);
    case EXPORT_CSV:
    case EXPORT_JSON:
        return write_table(path, p, fmt, err, errlen);
    }
    return TT_ERR_INVALID;
}
