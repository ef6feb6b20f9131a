/* batch_write.c — table, CSV and JSON output of batch mode.
 *
 * Which results are the paper's and which are extensions is stated in
 * every format: table headings, the JSON "fields" list, and for CSV in
 * the man page. CSV and JSON are SI with every digit needed to read the
 * double back exactly; the table is rounded, in display units. */
#include "batch_write.h"
#include "textw.h"
#include "bekker.h"
#include "json.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* ---- numbers and text ------------------------------------------------------ */

int batch_format_number(char *buf, size_t len, double v)
{
    if (!isfinite(v))
        return snprintf(buf, len, "%s", "");
    if (v == 0.0)
        v = 0.0;   /* no "-0" in files */
    for (int prec = 15; prec < 17; prec++) {
        int n = snprintf(buf, len, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return n;
    }
    return snprintf(buf, len, "%.17g", v);
}

void batch_csv_text(FILE *out, const char *s)
{
    if (strpbrk(s, ",\"\n")) {
        fputc('"', out);
        for (; *s; s++) {
            if (*s == '"')
                fputc('"', out);
            fputc(*s, out);
        }
        fputc('"', out);
    } else {
        fputs(s, out);
    }
}

void batch_put_number(FILE *f, double v)
{
    char buf[40];
    batch_format_number(buf, sizeof buf, v);
    fputs(buf, f);
}

void batch_json_number(FILE *f, double v)
{
    if (isfinite(v)) batch_put_number(f, v);
    else             fputs("null", f);
}

/* Characters on screen of UTF-8 text (continuation bytes do not count). */
/* s padded with blanks to width columns, left or right aligned. On a
 * terminal that is not UTF-8 (ascii) the table goes out in ASCII
 * (textout.h): the padding then counts the ASCII spelling ("phi",
 * "gamma_s"), so the columns stay straight. */
void batch_put_padded(FILE *f, const char *s, int width, bool right, bool ascii)
{
    char shown[512];
    if (ascii)
        s = textw_render(s, false, shown, sizeof shown);
    int pad = width - textw_width(s);
    if (right)
        for (int i = 0; i < pad; i++) fputc(' ', f);
    fputs(s, f);
    if (!right)
        for (int i = 0; i < pad; i++) fputc(' ', f);
}

static void put_padded(const batch_writer *w, const char *s, int width, bool right)
{
    batch_put_padded(w->out, s, width, right, w->ascii);
}

/* A number for people: 4 significant digits in a display unit. */
static void human(char *buf, size_t len, double si, double per_unit)
{
    double v = si / per_unit;
    if (!isfinite(v)) { snprintf(buf, len, "-"); return; }
    if (fabs(v) < 5e-13) v = 0.0;
    snprintf(buf, len, "%.4g", v);
}

double batch_change_percent(double now, double base)
{
    if (!isfinite(now) || !isfinite(base)) return NAN;
    if (base == 0.0) return now == 0.0 ? 0.0 : NAN;
    return 100.0 * (now - base) / fabs(base);
}

/* "+54.0 %", "n/a" where the baseline value is 0; a change that rounds to
 * nothing is "0.0 %", never "-0.0 %" (a mirror turn differs in the last bit) */
static void change_text(char *buf, size_t len, double now, double base)
{
    double pc = batch_change_percent(now, base);
    if (!isfinite(pc)) snprintf(buf, len, "n/a");
    else if (fabs(pc) < 0.05) snprintf(buf, len, "0.0 %%");
    else if (fabs(pc) < 999.95) snprintf(buf, len, "%+.1f %%", pc);
    else if (fabs(pc) < 999999.5) snprintf(buf, len, "%+.0f %%", pc);   /* at most 9 columns */
    else snprintf(buf, len, "%+.0e %%", pc);
}

static const char *point_status_word(const batch_point *pt)
{
    switch (pt->kind) {
    case BATCH_POINT_OK:      return pt->status == TT_ERR_ACCURACY ? "accuracy" : "ok";
    case BATCH_POINT_INVALID: return "invalid";
    case BATCH_POINT_NO_TURN: return "no_turn";
    default:                  return "failed";
    }
}

/* ---- where each result comes from ---------------------------------------------- */

typedef struct {
    const char *name;     /* JSON member and CSV column stem */
    size_t offset;        /* in tt_track_result */
    const char *unit;     /* SI */
    const char *source;   /* "paper (9)" / "extension E5" / "numerics" */
} track_field;

#define TF(n, u, s) { #n, offsetof(tt_track_result, n), u, s }
static const track_field track_fields[] = {
    TF(belt_speed,        "m/s", "paper (14)-(15)"),
    TF(ground_speed,      "m/s", "paper (12)-(13)"),
    TF(slip,              "",    "paper input (12)-(13)"),
    TF(normal_load,       "N",   "paper (W/2 per track)"),
    TF(pressure,          "Pa",  "paper (11), mean W_j/(b L)"),
    TF(sinkage,           "m",   "paper input Z_0"),
    TF(MT,                "N*m", "paper (9)"),
    TF(Fp,                "N/m", "paper (18)"),
    TF(Md,                "N*m", "paper (19)"),
    TF(M,                 "N*m", "paper (20)"),
    TF(T,                 "N*m", "paper (21)-(22)"),
    TF(Fx,                "N",   "paper (9)"),
    TF(Fy,                "N",   "extension: longitudinal companion of (9)"),
    TF(force_from_torque, "N",   "extension E5"),
    TF(gap,               "N",   "extension E5"),
    TF(gap_relative,      "",    "extension E5"),
    TF(torque_from_shear, "N*m", "extension E5 (r*|F_y|)"),
    TF(motion_resistance, "N",   "extension E1"),
    TF(err_MT,            "N*m", "numerics"),
    TF(err_Fx,            "N",   "numerics"),
    TF(err_Fy,            "N",   "numerics"),
};
#define NTRACK_FIELDS (sizeof track_fields / sizeof track_fields[0])

static double track_value(const tt_track_result *t, const track_field *f)
{
    double v;
    memcpy(&v, (const char *)t + f->offset, sizeof v);
    return v;
}

/* The source of a track field in this job: options that bring in an
 * extension change where slip, sinkage and torque come from. */
static const char *track_source(const batch_job *job, const track_field *f)
{
    const tt_model_options *m = &job->base.model;
    if (batch_loads_in_play(job) && (!strcmp(f->name, "normal_load") || !strcmp(f->name, "pressure")))
        return "extension: load transfer (docs/model.md §12)";
    if (m->kinematics == TT_KIN_PREDICTED &&
        (!strcmp(f->name, "slip") || !strcmp(f->name, "ground_speed")))
        return "extension E4 (predicted from the equilibrium)";
    if (m->sinkage_source == TT_SINKAGE_BEKKER && !strcmp(f->name, "sinkage"))
        return "extension E2 (Bekker sinkage)";
    if (m->kinematics == TT_KIN_PREDICTED && !strcmp(f->name, "torque_from_shear"))
        return "extension E4 (equilibrium torque r*|F_y|)";
    if (m->motion_resistance && !strcmp(f->name, "T"))
        return "extension E1 (paper (21)-(22) plus motion resistance)";
    return f->source;
}

static const char *kinematics_source(const batch_job *job, const char *paper)
{
    return job->base.model.kinematics == TT_KIN_PREDICTED ? "extension E4 (predicted from the equilibrium)" : paper;
}

bool batch_loads_in_play(const batch_job *job)
{
    if (tt_track_loads_in_play(&job->base))
        return true;
    for (size_t k = 0; k < job->nsweeps; k++) {
        const char *key = job->sweeps[k].param->key;
        if (!strcmp(key, "vehicle.cg_height") || !strcmp(key, "vehicle.cg_offset") ||
            !strcmp(key, "vehicle.road_wheels") || !strcmp(key, "model.pressure"))
            return true;
    }
    return false;
}

/* The word of a point's pressure model ("uniform", "linear", "wheels"). */
static void pressure_word(const tt_scenario *s, char *buf, size_t len)
{
    const tt_param *p = tt_param_find("model.pressure");
    tt_param_format_number(p, tt_param_get(s, p), buf, len);
}

/* ---- CSV ------------------------------------------------------------------------ */

static const char *const csv_columns[] = {
    "turning_radius", "yaw_rate", "MT_outer", "MT_inner", "Md_outer", "Md_inner",
    "M_outer", "M_inner", "T_outer", "T_inner", "Fx_outer", "Fx_inner", "Fy_outer", "Fy_inner",
    "gap_outer", "gap_inner", "rel_error",
    /* predicted kinematics (E4) only */
    "slip_outer", "skid_inner", "offset_s0", "T_eq_outer", "T_eq_inner",
};
#define NCSV_COLUMNS (sizeof csv_columns / sizeof csv_columns[0] - BATCH_E4_COLUMNS)

const char *const *batch_result_columns(size_t *count)
{
    *count = sizeof csv_columns / sizeof csv_columns[0];
    return csv_columns;
}

/* The value of result column c (csv_columns) of r, SI; NAN where it has
 * none (straight running has no turning centre). */
static double result_column(const tt_result *r, size_t c)
{
    const double v[] = {
        r->straight ? NAN : r->turning_radius, r->yaw_rate,
        r->outer.MT, r->inner.MT, r->outer.Md, r->inner.Md, r->outer.M, r->inner.M,
        r->outer.T, r->inner.T, r->outer.Fx, r->inner.Fx, r->outer.Fy, r->inner.Fy,
        r->outer.gap, r->inner.gap, r->max_relative_error,
        r->outer.slip, r->inner.slip, r->offset_s0, r->outer.torque_from_shear, r->inner.torque_from_shear,
    };
    _Static_assert(sizeof v / sizeof v[0] == sizeof csv_columns / sizeof csv_columns[0], "one value per column");
    return c < sizeof v / sizeof v[0] ? v[c] : NAN;
}

/* The columns compared with a baseline: the physical results (not the
 * numerical rel_error, not the E4 ones). */
#define NBASE_COLUMNS (NCSV_COLUMNS - 1)

static void csv_begin(batch_writer *w)
{
    for (size_t k = 0; k < w->job->nsweeps; k++)
        fprintf(w->out, "%s,", w->job->sweeps[k].param->key);
    for (size_t c = 0; c < NCSV_COLUMNS; c++)
        fprintf(w->out, "%s%s", c ? "," : "", csv_columns[c]);
    if (w->predicted)
        for (size_t c = NCSV_COLUMNS; c < NCSV_COLUMNS + BATCH_E4_COLUMNS; c++)
            fprintf(w->out, ",%s", csv_columns[c]);
    if (w->job->has_baseline) {
        for (size_t c = 0; c < NBASE_COLUMNS; c++) fprintf(w->out, ",base_%s", csv_columns[c]);
        for (size_t c = 0; c < NBASE_COLUMNS; c++) fprintf(w->out, ",delta_%s", csv_columns[c]);
    }
    if (w->loads)
        fputs(",W_outer,W_inner,load_centre,pressure_model", w->out);
    fputs(",status\n", w->out);
}

static void csv_point(batch_writer *w, const batch_point *pt)
{
    FILE *f = w->out;
    for (size_t k = 0; k < w->job->nsweeps; k++) {
        batch_put_number(f, pt->swept[k]);
        fputc(',', f);
    }
    const size_t ncols = NCSV_COLUMNS + (w->predicted ? BATCH_E4_COLUMNS : 0);
    const tt_result *base = w->job->has_baseline ? &w->job->baseline : NULL;
    if (pt->kind == BATCH_POINT_OK) {
        /* Straight running has no turning centre: the field stays empty. */
        const tt_result *r = &pt->result;
        for (size_t c = 0; c < ncols; c++) {
            if (c) fputc(',', f);
            batch_put_number(f, result_column(r, c));
        }
        for (size_t c = 0; base && c < NBASE_COLUMNS; c++) {
            fputc(',', f);
            batch_put_number(f, result_column(base, c));
        }
        for (size_t c = 0; base && c < NBASE_COLUMNS; c++) {
            fputc(',', f);
            batch_put_number(f, result_column(r, c) - result_column(base, c));
        }
        if (w->loads) {
            char word[32];
            pressure_word(&pt->scenario, word, sizeof word);
            fputc(',', f); batch_put_number(f, r->outer.normal_load);
            fputc(',', f); batch_put_number(f, r->inner.normal_load);
            fputc(',', f); batch_put_number(f, r->loads.centre);
            fprintf(f, ",%s", word);
        }
    } else {
        for (size_t c = 1; c < ncols + (base ? 2 * NBASE_COLUMNS : 0) + (w->loads ? 4 : 0); c++)
            fputc(',', f);
    }
    fprintf(f, ",%s\n", point_status_word(pt));
}

/* ---- notes on the inputs ------------------------------------------------------- */

bool batch_input_note(const batch_job *job, size_t i, char *buf, size_t len)
{
    size_t n;
    const tt_param *table = tt_param_table(&n);
    size_t k = 0;
    for (size_t row = 0; row < n; row++) {
        const tt_param *p = &table[row];
        bool swept = false;
        for (size_t j = 0; j < job->nsweeps; j++)
            swept |= job->sweeps[j].param == p;
        if (!swept && !(row < BATCH_MAX_KEYS && job->set_by_user[row]))
            continue;
        const char *why = tt_param_inactive_reason(&job->base, p);
        if (!why || k++ != i)
            continue;
        snprintf(buf, len, "%s does not act in this scenario: %s%s", p->key, why,
                 swept ? " (so the sweep gives the same results at every point)" : "");
        return true;
    }
    return false;
}

/* ---- JSON ----------------------------------------------------------------------- */

static void json_inputs(batch_writer *w)
{
    FILE *f = w->out;
    const tt_scenario *s = &w->job->base;
    size_t n;
    const tt_param *table = tt_param_table(&n);
    fputs("  \"inputs\": [\n", f);
    for (size_t i = 0; i < n; i++) {
        const tt_param *p = &table[i];
        char shown[128];
        tt_param_format(p, s, shown, sizeof shown);
        fputs("    {\"key\": ", f);
        json_string(f, p->key);
        fputs(", \"value\": ", f);
        if (p->quantity == TT_Q_CHOICE) {
            char word[64];
            tt_param_format_number(p, tt_param_get(s, p), word, sizeof word);
            json_string(f, word);
        } else {
            batch_json_number(f, tt_param_get(s, p));
        }
        fputs(", \"unit\": ", f);
        json_string(f, p->quantity == TT_Q_CHOICE ? "" : tt_units_si_name(p->quantity));
        fputs(", \"display\": ", f);
        json_string(f, shown);
        const char *why = tt_param_inactive_reason(s, p);
        fprintf(f, ", \"set\": %s, \"active\": %s, \"inactive_reason\": ",
                i < BATCH_MAX_KEYS && w->job->set_by_user[i] ? "true" : "false", why ? "false" : "true");
        if (why) json_string(f, why); else fputs("null", f);
        fprintf(f, ", \"extension\": %s}%s\n", (p->flags & TT_PARAM_EXTENSION) ? "true" : "false",
                i + 1 < n ? "," : "");
    }
    fputs("  ],\n", f);
}

static void json_field(FILE *f, const char *name, const char *unit, const char *source, bool last)
{
    fputs("    {\"name\": ", f);
    json_string(f, name);
    fputs(", \"unit\": ", f);
    json_string(f, unit);
    fputs(", \"model\": ", f);
    json_string(f, !strncmp(source, "paper", 5) ? "paper" : !strncmp(source, "numerics", 8) ? "numerics"
                 : !strncmp(source, "baseline", 8) ? "baseline" : "extension");
    fputs(", \"source\": ", f);
    json_string(f, source);
    fprintf(f, "}%s\n", last ? "" : ",");
}

/* The track results compared with a baseline (base_X, delta_X in JSON). */
static const char *const json_base_track[] = { "MT", "Md", "M", "T", "Fx", "Fy", "gap" };
#define NJSON_BASE_TRACK (sizeof json_base_track / sizeof json_base_track[0])

static const track_field *track_field_named(const char *name)
{
    for (size_t i = 0; i < NTRACK_FIELDS; i++)
        if (!strcmp(track_fields[i].name, name)) return &track_fields[i];
    return NULL;
}

static void json_base_fields(batch_writer *w)
{
    FILE *f = w->out;
    static const char *const top[][2] = { { "turning_radius", "m" }, { "yaw_rate", "rad/s" } };
    for (int d = 0; d < 2; d++)
        for (size_t i = 0; i < 2; i++) {
            char name[64];
            snprintf(name, sizeof name, "%s_%s", d ? "delta" : "base", top[i][0]);
            json_field(f, name, top[i][1], d ? "baseline: this point minus the baseline" : "baseline", false);
        }
    for (int side = 0; side < 2; side++)
        for (int d = 0; d < 2; d++)
            for (size_t i = 0; i < NJSON_BASE_TRACK; i++) {
                char name[64];
                snprintf(name, sizeof name, "%s.%s_%s", side ? "inner" : "outer", d ? "delta" : "base",
                         json_base_track[i]);
                const track_field *tf = track_field_named(json_base_track[i]);
                json_field(f, name, tf ? tf->unit : "", d ? "baseline: this point minus the baseline" : "baseline",
                           false);
            }
}

static void json_fields(batch_writer *w)
{
    FILE *f = w->out;
    const batch_job *job = w->job;
    fputs("  \"fields\": [\n", f);
    if (job->has_baseline)
        json_base_fields(w);
    json_field(f, "turning_radius", "m", kinematics_source(job, "paper (16)"), false);
    json_field(f, "yaw_rate", "rad/s", kinematics_source(job, "paper (17)"), false);
    json_field(f, "centre_speed", "m/s", kinematics_source(job, "paper (16)-(17)"), false);
    json_field(f, "steering_power", "W", "extension E1", false);
    json_field(f, "max_relative_error", "", "numerics", false);
    if (w->predicted) {
        json_field(f, "offset_s0", "m", "extension E4", false);
        json_field(f, "residual", "", "extension E4 (numerics)", false);
    }
    const char *load_source = w->loads ? "extension: load transfer (docs/model.md §12)" : "paper (W/2 per track)";
    json_field(f, "W_outer", "N", load_source, false);
    json_field(f, "W_inner", "N", load_source, false);
    json_field(f, "load_centre", "m", w->loads ? load_source : "paper (uniform pressure)", false);
    json_field(f, "pressure_model", "", w->loads ? load_source : "paper (uniform pressure)", false);
    for (int side = 0; side < 2; side++) {
        for (size_t i = 0; i < NTRACK_FIELDS; i++) {
            char name[64];
            snprintf(name, sizeof name, "%s.%s", side ? "inner" : "outer", track_fields[i].name);
            json_field(f, name, track_fields[i].unit, track_source(job, &track_fields[i]),
                       side == 1 && i + 1 == NTRACK_FIELDS);
        }
    }
    fputs("  ],\n", f);
}

void batch_json_head(FILE *f, const batch_job *job)
{
    fputs("{\n  \"program\": \"trackturn\",\n  \"version\": ", f);
    json_string(f, TT_VERSION);
    fputs(",\n  \"scenario\": {\"name\": ", f);
    json_string(f, job->scenario_name ? job->scenario_name : "built-in default");
    fputs(", \"file\": ", f);
    if (job->scenario_origin) json_string(f, job->scenario_origin); else fputs("null", f);
    fputs(", \"source\": ", f);
    if (job->scenario_source && *job->scenario_source) json_string(f, job->scenario_source); else fputs("null", f);
    fputs("},\n", f);
}

static void json_begin(batch_writer *w)
{
    FILE *f = w->out;
    const batch_job *job = w->job;
    batch_json_head(f, job);
    if (job->has_baseline) {
        fputs("  \"baseline\": {\"name\": ", f);
        json_string(f, job->baseline_name ? job->baseline_name : "");
        fputs(", \"file\": ", f);
        if (job->baseline_origin) json_string(f, job->baseline_origin); else fputs("null", f);
        fputs("},\n", f);
    }
    json_inputs(w);
    fputs("  \"sweeps\": [", f);
    for (size_t k = 0; k < job->nsweeps; k++) {
        const batch_sweep *sw = &job->sweeps[k];
        fputs(k ? ",\n    {\"key\": " : "\n    {\"key\": ", f);
        json_string(f, sw->param->key);
        fputs(", \"start\": ", f); batch_json_number(f, sw->start);
        fputs(", \"stop\": ", f);  batch_json_number(f, sw->stop);
        fputs(", \"step\": ", f);  batch_json_number(f, sw->step);
        fputs(", \"unit\": ", f);  json_string(f, tt_units_si_name(sw->param->quantity));
        fprintf(f, ", \"points\": %zu}", sw->count);
    }
    fputs(job->nsweeps ? "\n  ],\n" : "],\n", f);
    json_fields(w);
    fputs("  \"points\": [", f);
}

static void json_track(FILE *f, const tt_track_result *t, const tt_track_result *base)
{
    fputc('{', f);
    for (size_t i = 0; i < NTRACK_FIELDS; i++) {
        fprintf(f, "%s\"%s\": ", i ? ", " : "", track_fields[i].name);
        batch_json_number(f, track_value(t, &track_fields[i]));
    }
    for (int d = 0; base && d < 2; d++)
        for (size_t i = 0; i < NJSON_BASE_TRACK; i++) {
            const track_field *tf = track_field_named(json_base_track[i]);
            if (!tf)
                continue;   /* json_base_track names fields of track_fields only */
            double b = track_value(base, tf);
            fprintf(f, ", \"%s_%s\": ", d ? "delta" : "base", tf->name);
            batch_json_number(f, d ? track_value(t, tf) - b : b);
        }
    fputc('}', f);
}

static void json_point(batch_writer *w, const batch_point *pt)
{
    FILE *f = w->out;
    fprintf(f, "%s\n    {\"index\": %zu, \"swept\": {", w->written ? "," : "", pt->index + 1);
    for (size_t k = 0; k < w->job->nsweeps; k++) {
        fputs(k ? ", " : "", f);
        json_string(f, w->job->sweeps[k].param->key);
        fputs(": ", f);
        batch_json_number(f, pt->swept[k]);
    }
    fputs("}, \"status\": ", f);
    json_string(f, point_status_word(pt));
    if (pt->kind == BATCH_POINT_INVALID) {
        fputs(", \"errors\": [", f);
        size_t kept = pt->nissues < BATCH_MAX_ISSUES ? pt->nissues : BATCH_MAX_ISSUES;
        for (size_t i = 0; i < kept; i++) {
            fputs(i ? ", " : "", f);
            json_string(f, pt->issues[i].message);
        }
        fputs("]}", f);
        return;
    }
    if (pt->kind != BATCH_POINT_OK) {
        fputs(", \"errors\": [", f);
        json_string(f, pt->message);
        fputs("]}", f);
        return;
    }
    const tt_result *r = &pt->result;
    fprintf(f, ",\n     \"results\": {\"straight\": %s, \"turning_radius\": ", r->straight ? "true" : "false");
    if (r->straight) fputs("null", f); else batch_json_number(f, r->turning_radius);
    fputs(", \"yaw_rate\": ", f);        batch_json_number(f, r->yaw_rate);
    fputs(", \"centre_speed\": ", f);    batch_json_number(f, r->centre_speed);
    fputs(", \"steering_power\": ", f);  batch_json_number(f, r->steering_power);
    if (w->predicted) {
        fputs(", \"offset_s0\": ", f);   batch_json_number(f, r->offset_s0);
        fputs(", \"residual\": ", f);    batch_json_number(f, r->residual);
    }
    const tt_result *base = w->job->has_baseline ? &w->job->baseline : NULL;
    if (base) {
        /* NAN (no turning centre) comes out as null */
        double br = base->straight ? NAN : base->turning_radius, nr = r->straight ? NAN : r->turning_radius;
        fputs(",\n      \"base_turning_radius\": ", f); batch_json_number(f, br);
        fputs(", \"delta_turning_radius\": ", f);       batch_json_number(f, nr - br);
        fputs(", \"base_yaw_rate\": ", f);              batch_json_number(f, base->yaw_rate);
        fputs(", \"delta_yaw_rate\": ", f);             batch_json_number(f, r->yaw_rate - base->yaw_rate);
    }
    char word[32];
    pressure_word(&pt->scenario, word, sizeof word);
    fputs(",\n      \"W_outer\": ", f);  batch_json_number(f, r->outer.normal_load);
    fputs(", \"W_inner\": ", f);         batch_json_number(f, r->inner.normal_load);
    fputs(", \"load_centre\": ", f);     batch_json_number(f, r->loads.centre);
    fputs(", \"pressure_model\": ", f);  json_string(f, word);
    fputs(",\n      \"outer\": ", f);
    json_track(f, &r->outer, base ? &base->outer : NULL);
    fputs(",\n      \"inner\": ", f);
    json_track(f, &r->inner, base ? &base->inner : NULL);
    fputs("},\n     \"accuracy\": {\"max_relative_error\": ", f);
    batch_json_number(f, r->max_relative_error);
    fputs(", \"tolerance\": ", f);
    batch_json_number(f, pt->scenario.model.tolerance);
    fprintf(f, ", \"reached\": %s}}", pt->status == TT_OK ? "true" : "false");
}

/* After the points, since the last note may be known only then: the
 * inputs the user gave that do not act (as on stderr), and whether the
 * run was interrupted. */
static void json_end(batch_writer *w)
{
    FILE *f = w->out;
    fputs(w->written ? "\n  ],\n" : "],\n", f);
    fputs("  \"notes\": [", f);
    char note[600];
    size_t i = 0;
    for (; batch_input_note(w->job, i, note, sizeof note); i++) {
        fputs(i ? ",\n    " : "\n    ", f);
        json_string(f, note);
    }
    if (w->interrupted) {
        char done[64];
        snprintf(done, sizeof done, "%zu of %zu points", w->written, w->planned);
        batch_interrupted_text(done, note, sizeof note);
        fputs(i ? ",\n    " : "\n    ", f);
        json_string(f, note);
    }
    fputs("],\n  \"interrupted\": ", f);
    if (w->interrupted)
        fprintf(f, "{\"done\": %zu, \"planned\": %zu}\n}\n", w->written, w->planned);
    else
        fputs("null\n}\n", f);
}

void batch_interrupted_text(const char *done, char *buf, size_t len)
{
    snprintf(buf, len, "interrupted after %s: this file holds only those", done);
}

/* ---- table: one point ---------------------------------------------------------- */

#define KNM 1e3   /* N*m per kN*m */
#define KN  1e3

void batch_write_title(FILE *f, const batch_job *job)
{
    fprintf(f, "trackturn %s: %s%s%s%s\n", TT_VERSION,
            job->scenario_name ? job->scenario_name : "built-in default scenario",
            job->scenario_origin ? " (" : "", job->scenario_origin ? job->scenario_origin : "",
            job->scenario_origin ? ")" : "");
    if (job->scenario_source && *job->scenario_source)
        fprintf(f, "source: %s\n", job->scenario_source);
}

static void table_header(batch_writer *w)
{
    batch_write_title(w->out, w->job);
}

static void table_inputs(batch_writer *w)
{
    FILE *f = w->out;
    const tt_scenario *s = &w->job->base;
    size_t n, hidden = 0;
    const tt_param *table = tt_param_table(&n);
    fputs("\nInputs (* = set with --set; [ext] = used only by an extension)\n", f);
    for (size_t i = 0; i < n; i++) {
        const tt_param *p = &table[i];
        if (!tt_param_is_active(s, p)) {
            hidden++;
            continue;
        }
        char shown[128];
        tt_param_format(p, s, shown, sizeof shown);
        bool set = i < BATCH_MAX_KEYS && w->job->set_by_user[i];
        fprintf(f, "  %c ", set ? '*' : ' ');
        put_padded(w, p->key, 32, false);
        put_padded(w, p->symbol ? p->symbol : "", w->ascii ? 9 : 6, false);   /* "gamma_s", "k_phi" */
        fputs(shown, f);
        fputs((p->flags & TT_PARAM_EXTENSION) ? "  [ext]\n" : "\n", f);
    }
    if (hidden)
        fprintf(f, "  (%zu parameters that do not act in this scenario are not shown)\n", hidden);
}

/* The change columns of a row against the baseline: base NULL for none
 * (no baseline, or a row with no counterpart). */
static void table_change(const batch_writer *w, const double *now, const double *base, size_t n)
{
    for (size_t k = 0; base && k < n; k++) {
        char c[32];
        change_text(c, sizeof c, now[k], base[k]);
        fputc(' ', w->out);
        put_padded(w, c, 10, true);
    }
}

static void table_row2(const batch_writer *w, const char *sym, const char *what, const char *unit, double o,
                       double i, double per, const double *base)
{
    const double now[2] = { o, i };
    char a[32], b[32];
    /* Integration noise (F_x of a locked track: 1e-11 kN beside 0.1 kN)
     * reads as a real number; below the integrals' accuracy it is zero. */
    double big = fmax(fabs(o), fabs(i));
    if (fabs(o) < 1e-7 * big) o = 0.0;
    if (fabs(i) < 1e-7 * big) i = 0.0;
    human(a, sizeof a, o, per);
    human(b, sizeof b, i, per);
    FILE *f = w->out;
    fputs("  ", f);
    put_padded(w, sym, 5, false);
    put_padded(w, what, 34, false);
    put_padded(w, unit, 7, false);
    put_padded(w, a, 12, true);
    put_padded(w, b, 12, true);
    table_change(w, now, base, 2);
    fputc('\n', f);
}

/* A row of integrals with their absolute error estimates: a value no
 * larger than its own error (F_x of a locked track, 1e-5 N of noise beside
 * 100 N) is shown as zero. */
static void table_row2e(const batch_writer *w, const char *sym, const char *what, const char *unit, double o,
                        double i, double per, double err_o, double err_i, const double *base, const double *base_err)
{
    if (fabs(o) <= err_o) o = 0.0;
    if (fabs(i) <= err_i) i = 0.0;
    double b[2];
    if (base) {   /* the baseline's noise is zero too: no change in % of 1e-13 N */
        for (int k = 0; k < 2; k++) b[k] = fabs(base[k]) <= base_err[k] ? 0.0 : base[k];
    }
    table_row2(w, sym, what, unit, o, i, per, base ? b : NULL);
}

static void table_row1(const batch_writer *w, const char *sym, const char *what, const char *unit,
                       const char *value, double now, const double *base)
{
    FILE *f = w->out;
    fputs("  ", f);
    put_padded(w, sym, 5, false);
    put_padded(w, what, 34, false);
    put_padded(w, unit, 7, false);
    put_padded(w, value, 12, true);
    if (base) {
        put_padded(w, "", 12, true);
        table_change(w, &now, base, 1);
    }
    fputc('\n', f);
}

/* The load transfer and the pressure along the tracks (docs/model.md §12). */
static void table_loads(const batch_writer *w, const batch_point *pt)
{
    const tt_result *r = &pt->result;
    const tt_pressure *po = &r->outer.state.profile, *pi = &r->inner.state.profile;
    char v[64], word[32], line[256];
    table_row2(w, "p_pk", "peak ground pressure", "kPa", r->outer.pressure * tt_pressure_peak(po),
               r->inner.pressure * tt_pressure_peak(pi), 1e3, NULL);
    table_row2(w, "l_c", "contact length (an end lifted)", "m", po->hi - po->lo, pi->hi - pi->lo, 1.0, NULL);
    human(v, sizeof v, r->loads.centre, 0.01);
    table_row1(w, "e", "load resultant ahead of centre", "cm", v, r->loads.centre, NULL);
    human(v, sizeof v, r->loads.lateral_accel, 1.0);
    table_row1(w, "a_y", "centrifugal acceleration at CG", "m/s²", v, r->loads.lateral_accel, NULL);
    pressure_word(&pt->scenario, word, sizeof word);
    int n = snprintf(line, sizeof line, "  pressure along the tracks: %s", word);
    if (pt->scenario.model.pressure == TT_PRESSURE_WHEELS && n > 0 && (size_t)n < sizeof line)
        snprintf(line + n, sizeof line - (size_t)n, ", peaks under %g road wheels per track",
                 pt->scenario.vehicle.road_wheels);
    put_padded(w, line, 0, false);
    put_padded(w, " (docs/model.md §12)\n", 0, false);
}

/* The baseline's two values of a track field, for the change columns. */
#define BASE2(field) (base ? (const double[2]){ base->outer.field, base->inner.field } : NULL)
#define BASE1(field) (base ? &base->field : NULL)

static void table_single(batch_writer *w, const batch_point *pt)
{
    FILE *f = w->out;
    const tt_result *r = &pt->result;
    const tt_model_options *m = &pt->scenario.model;
    char v[64];
    bool pred = m->kinematics == TT_KIN_PREDICTED;
    const tt_result *base = w->job->has_baseline ? &w->job->baseline : NULL;
    const char *change_head = base ? "  outer chg%  inner chg%" : "";
    const double base_rs = base && !base->straight ? base->turning_radius : NAN;   /* none when straight */

    fprintf(f, "\nResults: paper's model%s", pred ? " on predicted kinematics (extension E4)" : "");
    fputs("\n", f);
    if (base)
        fprintf(f, "Baseline: %s%s%s%s; change = (this - baseline)/|baseline|\n", w->job->baseline_name,
                w->job->baseline_origin ? " (" : "", w->job->baseline_origin ? w->job->baseline_origin : "",
                w->job->baseline_origin ? ")" : "");
    fprintf(f, "                                                      outer       inner%s\n", change_head);
    table_row2(w, "M_T", "lateral shear moment (9)", "kN·m", r->outer.MT, r->inner.MT, KNM, BASE2(MT));
    table_row2(w, "M_d", "bulldozing moment (19)", "kN·m", r->outer.Md, r->inner.Md, KNM, BASE2(Md));
    table_row2(w, "M", "turning resistance M_T+M_d (20)", "kN·m", r->outer.M, r->inner.M, KNM, BASE2(M));
    table_row2(w, "T", m->motion_resistance ? "sprocket torque (21)-(22) + E1" : "sprocket torque (21)-(22)",
               "kN·m", r->outer.T, r->inner.T, KNM, BASE2(T));
    if (pred)
        table_row2(w, "T_eq", "equilibrium torque r·|F_y| (E4)", "kN·m", r->outer.torque_from_shear,
                   r->inner.torque_from_shear, KNM, BASE2(torque_from_shear));
    table_row2e(w, "F_x", "lateral shear force (9)", "kN", r->outer.Fx, r->inner.Fx, KN,
                r->outer.err_Fx, r->inner.err_Fx, BASE2(Fx), BASE2(err_Fx));
    table_row2(w, "σ", pred ? "slip / skid (E4, predicted)" : "slip / skid used", "", r->outer.slip,
               r->inner.slip, 1.0, BASE2(slip));
    table_row2(w, "Z_0", m->sinkage_source == TT_SINKAGE_BEKKER ? "sinkage (E2, Bekker)" : "sinkage (input)",
               "cm", r->outer.sinkage, r->inner.sinkage, 0.01, BASE2(sinkage));
    table_row2(w, "W", w->loads ? "normal load (load transfer, ext.)" : "normal load (W/2)", "kN",
               r->outer.normal_load, r->inner.normal_load, KN, BASE2(normal_load));
    if (r->straight)
        snprintf(v, sizeof v, "straight");
    else
        human(v, sizeof v, r->turning_radius, 1.0);
    table_row1(w, "R_s", "turning radius (16)", r->straight ? "" : "m", v, r->straight ? NAN : r->turning_radius,
               base ? &base_rs : NULL);
    human(v, sizeof v, r->yaw_rate, 1.0);
    table_row1(w, "ω_s", "yaw rate (17)", "rad/s", v, r->yaw_rate, BASE1(yaw_rate));
    if (pred) {
        human(v, sizeof v, r->offset_s0, 0.01);
        table_row1(w, "s_0", "turning-centre offset (E4)", "cm", v, r->offset_s0, BASE1(offset_s0));
    }

    fprintf(f, "\nExtensions (not in the paper)                         outer       inner%s\n", change_head);
    table_row2e(w, "F_y", "longitudinal shear force", "kN", r->outer.Fy, r->inner.Fy, KN,
                r->outer.err_Fy, r->inner.err_Fy, BASE2(Fy), BASE2(err_Fy));
    table_row2(w, "T/r", "force the torque implies", "kN", r->outer.force_from_torque,
               r->inner.force_from_torque, KN, BASE2(force_from_torque));
    table_row2(w, "gap", "|F_y| - T/r, consistency (E5)", "kN", r->outer.gap, r->inner.gap, KN, BASE2(gap));
    if (w->loads)
        table_loads(w, pt);
    if (m->motion_resistance) {
        table_row2(w, "R", "motion resistance (E1)", "kN", r->outer.motion_resistance,
                   r->inner.motion_resistance, KN, BASE2(motion_resistance));
        human(v, sizeof v, r->steering_power, 1e3);
        table_row1(w, "P", "steering power (E1)", "kW", v, r->steering_power, BASE1(steering_power));
    }

    if (m->sinkage_source == TT_SINKAGE_BEKKER) {
        /* E2: say so rather than hide it when the textbook values give millimetres */
        char note[400];
        const double z = fmin(r->outer.sinkage, r->inner.sinkage);
        if (tt_bekker_sinkage_note(z, note, sizeof note) > 0)
            fprintf(f, "\nNote (E2): %s.\n", note);
    }

    fprintf(f, "\nAccuracy: worst estimated relative error of the integrals %.2g (model.tolerance %g)%s\n",
            r->max_relative_error, m->tolerance, pt->status == TT_ERR_ACCURACY ? ": NOT REACHED" : "");
}

/* ---- table: a sweep ------------------------------------------------------------ */

typedef struct {
    const char *head, *unit;
    double per;
} sweep_col;

static size_t sweep_columns(const batch_writer *w, sweep_col *c)
{
    size_t n = 0;
    c[n++] = (sweep_col){ "R_s", "m", 1.0 };
    c[n++] = (sweep_col){ "M_o", "kN·m", KNM };
    c[n++] = (sweep_col){ "M_i", "kN·m", KNM };
    c[n++] = (sweep_col){ "T_o", "kN·m", KNM };
    c[n++] = (sweep_col){ "T_i", "kN·m", KNM };
    c[n++] = (sweep_col){ "gap_o", "kN", KN };
    if (w->predicted) {
        c[n++] = (sweep_col){ "σ_o", "", 1.0 };
        c[n++] = (sweep_col){ "σ_i", "", 1.0 };
        c[n++] = (sweep_col){ "T_eq_o", "kN·m", KNM };
        c[n++] = (sweep_col){ "T_eq_i", "kN·m", KNM };
    }
    if (w->loads) {
        c[n++] = (sweep_col){ "W_o", "kN", KN };
        c[n++] = (sweep_col){ "W_i", "kN", KN };
    }
    if (w->job->has_baseline) {   /* the change of the torques against the baseline */
        c[n++] = (sweep_col){ "T_o chg", "%", 0.0 };
        c[n++] = (sweep_col){ "T_i chg", "%", 0.0 };
    }
    return n;
}

#define SWEEP_W 12
#define SWEEP_MAX_COLS 14

static void table_sweep_begin(batch_writer *w)
{
    FILE *f = w->out;
    sweep_col c[SWEEP_MAX_COLS];
    size_t nc = sweep_columns(w, c);
    fputc('\n', f);
    for (int line = 0; line < 2; line++) {
        for (size_t k = 0; k < w->job->nsweeps; k++) {
            const tt_param *p = w->job->sweeps[k].param;
            const char *t = line == 0 ? p->key : (p->unit ? p->unit : "");
            put_padded(w, t, textw_width(p->key) > SWEEP_W ? textw_width(p->key) + 2 : SWEEP_W, false);
        }
        for (size_t i = 0; i < nc; i++)
            put_padded(w, line == 0 ? c[i].head : c[i].unit, SWEEP_W, true);
        fputc('\n', f);
    }
}

static void table_sweep_point(batch_writer *w, const batch_point *pt)
{
    FILE *f = w->out;
    for (size_t k = 0; k < w->job->nsweeps; k++) {
        const tt_param *p = w->job->sweeps[k].param;
        char num[48];
        tt_param_format_number(p, pt->swept[k], num, sizeof num);
        put_padded(w, num, textw_width(p->key) > SWEEP_W ? textw_width(p->key) + 2 : SWEEP_W, false);
    }
    if (pt->kind != BATCH_POINT_OK) {
        fprintf(f, "   %s: %s\n", point_status_word(pt),
                pt->kind == BATCH_POINT_INVALID && pt->nissues ? pt->issues[0].message : pt->message);
        return;
    }
    const tt_result *r = &pt->result;
    sweep_col c[SWEEP_MAX_COLS];
    size_t nc = sweep_columns(w, c);
    double v[SWEEP_MAX_COLS] = { r->turning_radius, r->outer.M, r->inner.M, r->outer.T, r->inner.T, r->outer.gap };
    size_t k = 6;
    if (w->predicted) {
        v[k++] = r->outer.slip;
        v[k++] = r->inner.slip;
        v[k++] = r->outer.torque_from_shear;
        v[k++] = r->inner.torque_from_shear;
    }
    if (w->loads) {
        v[k++] = r->outer.normal_load;
        v[k++] = r->inner.normal_load;
    }
    for (size_t i = 0; i < nc; i++) {
        char num[32];
        if (c[i].per == 0.0)   /* a change column: T_o then T_i */
            change_text(num, sizeof num, i + 1 == nc ? r->inner.T : r->outer.T,
                        i + 1 == nc ? w->job->baseline.inner.T : w->job->baseline.outer.T);
        else if (i == 0 && r->straight)
            snprintf(num, sizeof num, "straight");
        else
            human(num, sizeof num, v[i], c[i].per);
        put_padded(w, num, SWEEP_W, true);
    }
    fputs(pt->status == TT_ERR_ACCURACY ? "  (accuracy not reached)\n" : "\n", f);
}

static void table_sweep_end(batch_writer *w)
{
    fputs("\nR_s (16), M = M_T + M_d (20), T (21)-(22): the paper's model", w->out);
    if (w->job->base.model.motion_resistance)
        fputs(" (T with motion resistance, E1)", w->out);
    fputs(";\ngap_o = |F_y| - T/r of the outer track: extension E5", w->out);
    if (w->predicted)
        fputs(";\nσ_o, σ_i predicted from the equilibrium, T_eq = r·|F_y| the equilibrium torques:\n"
              "extension E4", w->out);
    if (w->loads)
        fputs(";\nW_o, W_i the normal loads with load transfer: extension (docs/model.md §12)", w->out);
    if (w->job->has_baseline)
        fprintf(w->out, ";\nT_o chg, T_i chg: change of the torques against the baseline %s, in %% of its value",
                w->job->baseline_name);
    fputs(".\n", w->out);
}

/* ---- dispatch -------------------------------------------------------------------- */

void batch_write_begin(batch_writer *w)
{
    switch (w->job->format) {
    case CLI_FORMAT_CSV:
        csv_begin(w);
        break;
    case CLI_FORMAT_JSON:
        json_begin(w);
        break;
    default:
        table_header(w);
        table_inputs(w);
        if (w->job->nsweeps > 0)
            table_sweep_begin(w);
    }
}

void batch_write_point(batch_writer *w, const batch_point *pt)
{
    switch (w->job->format) {
    case CLI_FORMAT_CSV:
        csv_point(w, pt);
        break;
    case CLI_FORMAT_JSON:
        json_point(w, pt);
        break;
    default:
        if (w->job->nsweeps > 0)
            table_sweep_point(w, pt);
        else if (pt->kind == BATCH_POINT_OK)
            table_single(w, pt);
        else
            fprintf(w->out, "\n%s: %s\n", point_status_word(pt), pt->message);
    }
    w->written++;
}

void batch_write_end(batch_writer *w)
{
    switch (w->job->format) {
    case CLI_FORMAT_CSV:
        break;
    case CLI_FORMAT_JSON:
        json_end(w);
        return;
    default:
        if (w->job->nsweeps > 0)
            table_sweep_end(w);
    }
    if (w->interrupted) {   /* CSV and table: a last comment line (docs/trackturn.1) */
        char done[64], note[200];
        snprintf(done, sizeof done, "%zu of %zu points", w->written, w->planned);
        batch_interrupted_text(done, note, sizeof note);
        fprintf(w->out, "# %s\n", note);
    }
}
