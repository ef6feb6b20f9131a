/* study.c — sensitivity and uncertainty of one operating point in batch
 * mode (study.h). The numbers come from core/sensitivity.c and
 * core/uncertainty.c; this file only chooses what to compute and writes it. */
#include "study.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>

#include "batch_write.h"
#include "textw.h"
#include "json.h"
#include "sensitivity.h"
#include "uncertainty.h"

typedef struct {
    const batch_job *job;
    FILE *out, *err;
    tt_sensitivity *sens;            /* full table with --sensitivity, else the uncertain inputs' rows */
    tt_uncertainty_run *run;          /* NULL without spreads */
    tt_uncertainty_summary *sum;
    bool selected[TT_OUT_COUNT];   /* results written */
    bool interrupted;              /* job->stop ended the run: what was done is written */
} study;

/* ---- what is shown ------------------------------------------------------------- */

/* The table's display unit of a result. */
static void display(tt_output k, const char **unit, double *per)
{
    *unit = tt_output_get(k)->unit;
    *per = tt_output_get(k)->per;
}

static const char *si_unit(tt_output k)
{
    return tt_units_si_name(tt_output_get(k)->quantity);
}

/* "vehicle.mass, soil.k_c" of the rows in a state. */
static void list_rows(const tt_sensitivity *sens, tt_sensitivity_state state, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < sens->count && used < len; i++) {
        if (sens->row[i].state != state)
            continue;
        int w = snprintf(buf + used, len - used, "%s%s", used ? ", " : "", sens->row[i].param->key);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

/* ---- table ----------------------------------------------------------------------- */

/* lead + a ", "-separated list, wrapped at 100 columns with an indent of 4. */
static void put_wrapped(FILE *f, const char *lead, const char *list)
{
    int col = textw_width(lead);
    fputs(lead, f);
    const char *at = list;
    while (*at) {
        const char *comma = strstr(at, ", ");
        size_t n = comma ? (size_t)(comma - at) + 1 : strlen(at);
        if (col + (int)n > 100 && col > 4) {
            fputs("\n    ", f);
            col = 4;
        }
        fprintf(f, "%s%.*s", col > 4 && at != list ? " " : "", (int)n, at);
        col += (int)n + 1;
        at += n;
        if (*at == ' ')
            at++;
    }
    fputc('\n', f);
}

/* A number right-aligned in width columns with `digits` significant
 * digits (%g), or signed with `decimals` decimals (%+.Nf); "–" when undefined. */
static void table_number(FILE *f, double v, bool sign, int digits, int width, bool ascii)
{
    char buf[48];
    if (!isfinite(v))
        snprintf(buf, sizeof buf, "–");
    else if (sign)
        snprintf(buf, sizeof buf, "%+.*f", digits, v);
    else
        snprintf(buf, sizeof buf, "%.*g", digits, v);
    batch_put_padded(f, buf, width, true, ascii);
}

/* A row and the size of its elasticity, for ranking (-1: none). */
typedef struct {
    double size;
    const tt_sensitivity_row *row;
} ranked_row;

static int cmp_ranked(const void *a, const void *b)
{
    const ranked_row *x = a, *y = b;
    if (x->size != y->size)
        return x->size < y->size ? 1 : -1;
    return (x->row > y->row) - (x->row < y->row);   /* key-table order among equals */
}

/* A table row's input and value; false (the row ended with why) when the
 * input had no valid point near its value. */
static bool row_head(const study *st, const tt_sensitivity_row *r)
{
    FILE *f = st->out;
    char shown[64];
    tt_param_format(r->param, &st->sens->scenario, shown, sizeof shown);
    fputs("  ", f);
    batch_put_padded(f, r->param->key, 28, false, st->job->ascii);
    batch_put_padded(f, shown, 12, true, st->job->ascii);
    if (r->state != TT_SENSITIVITY_OK) {
        fputs("   no valid point near this value\n", f);
        return false;
    }
    return true;
}

static void table_sensitivity_one(study *st, tt_output k)
{
    FILE *f = st->out;
    const tt_sensitivity *sens = st->sens;
    const tt_output_info *o = tt_output_get(k);
    const char *unit;
    double per;
    display(k, &unit, &per);
    char val[48];
    snprintf(val, sizeof val, "%.4g", sens->value[k] / per);
    fprintf(f, "\nSensitivity of %s, %s = %s%s%s, ranked by the size of its elasticity\n", o->symbol, o->label, val,
            unit[0] ? " " : "", unit);
    fprintf(f, "  e = (d%s/%s)/(dx/x): +0.5 means +1 %% of x gives +0.5 %% of %s; d = d%s/dx per unit of x\n",
            o->symbol, o->symbol, o->symbol, o->symbol);
    fputs("  ", f);
    batch_put_padded(f, "input", 28, false, st->job->ascii);
    batch_put_padded(f, "value", 12, true, st->job->ascii);
    batch_put_padded(f, "e", 14, true, st->job->ascii);
    batch_put_padded(f, "± error", 11, true, st->job->ascii);
    batch_put_padded(f, "d", 14, true, st->job->ascii);
    fputc('\n', f);
    ranked_row rows[TT_SENSITIVITY_MAX_INPUTS] = { { 0 } };
    size_t n = 0;
    for (size_t i = 0; i < sens->count; i++) {
        const tt_sensitivity_row *r = &sens->row[i];
        if (r->state != TT_SENSITIVITY_OK && r->state != TT_SENSITIVITY_FAILED)
            continue;
        const double e = r->out[k].elasticity;
        rows[n++] = (ranked_row){ r->state == TT_SENSITIVITY_OK && isfinite(e) ? fabs(e) : -1.0, r };
    }
    qsort(rows, n, sizeof rows[0], cmp_ranked);
    for (size_t j = 0; j < n; j++) {
        const tt_sensitivity_row *r = rows[j].row;
        if (!row_head(st, r))
            continue;
        table_number(f, r->out[k].elasticity, true, 4, 14, st->job->ascii);
        table_number(f, r->out[k].elasticity_error, false, 2, 11, st->job->ascii);
        /* the derivative per display unit of the input */
        double factor = 1.0;
        if (tt_units_factor(r->param->quantity, r->param->unit, &factor) != TT_OK)
            factor = 1.0;
        char d[64];
        snprintf(d, sizeof d, "%.4g", r->out[k].derivative * factor / per);
        batch_put_padded(f, d, 14, true, st->job->ascii);
        const char *xu = r->param->unit;
        const bool compound = strchr(xu, '/') != NULL;
        fprintf(f, " %s%s%s%s%s\n", unit[0] ? unit : "1", xu[0] ? "/" : "", compound ? "(" : "", xu,
                compound ? ")" : "");
    }
}

static void table_sensitivity_all(study *st)
{
    FILE *f = st->out;
    const tt_sensitivity *sens = st->sens;
    fputs("\nSensitivity: elasticities (dy/y)/(dx/x) of the results to each input that acts\n"
          "  (+0.5: +1 % of the input gives +0.5 % of the result; – where the result is 0;\n"
          "  derivatives and error estimates: --sensitivity RESULT, or --format csv or json)\n", f);
    fputs("  ", f);
    batch_put_padded(f, "input", 28, false, st->job->ascii);
    batch_put_padded(f, "value", 12, true, st->job->ascii);
    for (int k = 0; k < TT_OUT_COUNT; k++)
        if (st->selected[k])
            batch_put_padded(f, tt_output_get((tt_output)k)->symbol, 8, true, st->job->ascii);
    fputc('\n', f);
    for (size_t i = 0; i < sens->count; i++) {
        const tt_sensitivity_row *r = &sens->row[i];
        if (r->state != TT_SENSITIVITY_OK && r->state != TT_SENSITIVITY_FAILED)
            continue;
        if (!row_head(st, r))
            continue;
        for (int k = 0; k < TT_OUT_COUNT; k++)
            if (st->selected[k])
                table_number(f, r->out[k].elasticity, true, 3, 8, st->job->ascii);
        fputc('\n', f);
    }
}

static void table_sensitivity_notes(study *st)
{
    FILE *f = st->out;
    const tt_sensitivity *sens = st->sens;
    char list[1200];
    list_rows(sens, TT_SENSITIVITY_INACTIVE, list, sizeof list);
    if (list[0])
        put_wrapped(f, "  Not acting in this scenario, so no sensitivity: ", list);
    double worst = 0.0;
    for (size_t i = 0; i < sens->count; i++)
        for (int k = 0; k < TT_OUT_COUNT; k++)
            if (sens->row[i].state == TT_SENSITIVITY_OK && st->selected[k] &&
                isfinite(sens->row[i].out[k].elasticity_error))
                worst = fmax(worst, sens->row[i].out[k].elasticity_error);
    fprintf(f,
            "  Central differences (one-sided at a bound) on integrals at %g; %zu evaluations; largest stated\n"
            "  error of an elasticity shown %.1e (docs/model.md §11)\n",
            sens->tolerance, sens->evaluations, worst);
}

static void table_uncertainty(study *st)
{
    FILE *f = st->out;
    const tt_uncertainty_run *run = st->run;
    const tt_uncertainty_summary *sum = st->sum;
    fprintf(f, "\nUncertainty: Monte Carlo, %zu samples, seed %llu (the same seed gives the same numbers)\n",
            run->samples, (unsigned long long)run->seed);
    fputs("  ", f);
    batch_put_padded(f, "input", 28, false, st->job->ascii);
    batch_put_padded(f, "value", 12, true, st->job->ascii);
    fputs("   ", f);
    batch_put_padded(f, "spread", 22, false, st->job->ascii);
    fputs(" after the cut to its range\n", f);
    for (size_t j = 0; j < run->inputs; j++) {
        const tt_uncertainty_input *in = &run->input[j];
        char shown[64], spread[96];
        tt_param_format(in->param, &run->scenario, shown, sizeof shown);
        tt_spread_describe(in->param, in->sd, in->kind, spread, sizeof spread);
        fputs("  ", f);
        batch_put_padded(f, in->param->key, 28, false, st->job->ascii);
        batch_put_padded(f, shown, 12, true, st->job->ascii);
        fputs("   ", f);
        batch_put_padded(f, spread, 22, false, st->job->ascii);
        if (!in->active) {
            fputs(" does not act here: not sampled\n", f);
            continue;
        }
        char m[48], s[48];
        tt_param_format_number(in->param, in->mean, m, sizeof m);
        tt_param_format_number(in->param, in->sd_eff, s, sizeof s);
        fprintf(f, " mean %s, sd %s%s%s\n", m, s, in->param->unit[0] ? " " : "", in->param->unit);
    }
    static const char *const heads[7] = { "value", "mean", "sd", "5 %", "95 %", "linear mean", "linear sd" };
    fputs("  ", f);
    batch_put_padded(f, "result", 18, false, st->job->ascii);
    for (int c = 0; c < 7; c++)
        batch_put_padded(f, heads[c], c < 5 ? 11 : 13, true, st->job->ascii);
    fputc('\n', f);
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!st->selected[k])
            continue;
        const tt_uncertainty_stat *s = &sum->stat[k];
        const char *unit;
        double per;
        display((tt_output)k, &unit, &per);
        char head[48];
        snprintf(head, sizeof head, "%s%s%s%s", tt_output_get((tt_output)k)->symbol, unit[0] ? " (" : "", unit,
                 unit[0] ? ")" : "");
        fputs("  ", f);
        batch_put_padded(f, head, 18, false, st->job->ascii);
        const double v[7] = { s->nominal, s->mean, s->sd, s->q05, s->q95, s->linearised ? s->mean_lin : NAN,
                              s->linearised ? s->sd_lin : NAN };
        for (int c = 0; c < 7; c++)
            table_number(f, v[c] / per, false, 4, c < 5 ? 11 : 13, st->job->ascii);
        fputc('\n', f);
    }
    fprintf(f,
            "  Samples: %zu evaluated, %zu with results; without: %zu invalid, %zu no steady turn, %zu failed\n"
            "  (%zu short of the integrals' tolerance, kept)\n",
            sum->done, sum->count[TT_UNCERTAINTY_SAMPLE_OK] + sum->count[TT_UNCERTAINTY_SAMPLE_ACCURACY],
            sum->count[TT_UNCERTAINTY_SAMPLE_INVALID], sum->count[TT_UNCERTAINTY_SAMPLE_NO_TURN],
            sum->count[TT_UNCERTAINTY_SAMPLE_FAILED], sum->count[TT_UNCERTAINTY_SAMPLE_ACCURACY]);
    /* which input makes the spread: of the torque, or of the one result shown */
    int k = st->selected[TT_OUT_T_OUTER] ? TT_OUT_T_OUTER : -1;
    for (int j = 0; k < 0 && j < TT_OUT_COUNT; j++)
        if (st->selected[j])
            k = j;
    if (k >= 0 && sum->stat[k].linearised && sum->stat[k].sd_lin > 0) {
        fprintf(f, "  Share of the linearised variance of %s:", tt_output_get((tt_output)k)->symbol);
        bool first = true;
        for (size_t j = 0; j < run->inputs; j++)
            if (run->input[j].active) {
                fprintf(f, "%s %s %.0f %%", first ? "" : ",", run->input[j].param->key,
                        100.0 * sum->stat[k].share[run->input[j].row]);
                first = false;
            }
        fputc('\n', f);
    }
    fputs("  Linear: mean y + Σ d·(E[x] - x), sd sqrt(Σ (d·sd_x)²) with the sensitivities d and the inputs'\n"
          "  mean and sd after the cut; quantiles interpolate between order statistics (docs/model.md §11)\n", f);
}

static void write_table(study *st)
{
    batch_write_title(st->out, st->job);
    if (st->job->sensitivity) {
        if (st->job->sensitivity_result != TT_OUT_COUNT)
            table_sensitivity_one(st, st->job->sensitivity_result);
        else
            table_sensitivity_all(st);
        table_sensitivity_notes(st);
    }
    if (st->run)
        table_uncertainty(st);
}

/* ---- CSV ----------------------------------------------------------------------------- */

static void csv_sensitivity(study *st)
{
    FILE *f = st->out;
    const tt_sensitivity *sens = st->sens;
    static const char *const prefix[4] = { "e_", "d_", "e_err_", "d_err_" };
    fputs("key,value,unit", f);
    for (int g = 0; g < 4; g++)
        for (int k = 0; k < TT_OUT_COUNT; k++)
            if (st->selected[k])
                fprintf(f, ",%s%s", prefix[g], tt_output_get((tt_output)k)->name);
    fputs(",scheme,step\n", f);
    static const char *const scheme[3] = { "central", "forward", "backward" };
    for (size_t i = 0; i < sens->count; i++) {
        const tt_sensitivity_row *r = &sens->row[i];
        if (r->state != TT_SENSITIVITY_OK && r->state != TT_SENSITIVITY_FAILED)
            continue;
        fprintf(f, "%s,", r->param->key);
        batch_put_number(f, r->value);
        fprintf(f, ",%s", tt_units_si_name(r->param->quantity));
        const bool ok = r->state == TT_SENSITIVITY_OK;
        for (int g = 0; g < 4; g++)
            for (int k = 0; k < TT_OUT_COUNT; k++) {
                if (!st->selected[k])
                    continue;
                const tt_sensitivity_value *v = &r->out[k];
                const double x = g == 0 ? v->elasticity : g == 1 ? v->derivative : g == 2 ? v->elasticity_error
                                                                                           : v->derivative_error;
                fputc(',', f);
                if (ok)
                    batch_put_number(f, x);   /* NaN (undefined elasticity) is empty */
            }
        fprintf(f, ",%s,", ok ? scheme[r->scheme] : "failed");
        if (ok)
            batch_put_number(f, r->step);
        fputc('\n', f);
    }
}

static void csv_uncertainty(study *st)
{
    FILE *f = st->out;
    fputs("result,unit,value,mean,sd,q05,q95,mean_lin,sd_lin,n,se_mean\n", f);
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!st->selected[k])
            continue;
        const tt_uncertainty_stat *s = &st->sum->stat[k];
        fprintf(f, "%s,%s", tt_output_get((tt_output)k)->name, si_unit((tt_output)k));
        const double v[8] = { s->nominal, s->mean, s->sd, s->q05, s->q95, s->linearised ? s->mean_lin : NAN,
                              s->linearised ? s->sd_lin : NAN, (double)s->n };
        for (int c = 0; c < 8; c++) {
            fputc(',', f);
            batch_put_number(f, v[c]);
        }
        fputc(',', f);
        batch_put_number(f, s->se_mean);
        fputc('\n', f);
    }
}

static void write_csv(study *st)
{
    if (st->job->sensitivity)
        csv_sensitivity(st);
    if (st->job->sensitivity && st->run)
        fputc('\n', st->out);
    if (st->run)
        csv_uncertainty(st);
}

/* ---- JSON ---------------------------------------------------------------------------- */

static void json_key_numbers(FILE *f, const char *name, const study *st, const tt_sensitivity_row *r, int which)
{
    fprintf(f, ", \"%s\": {", name);
    bool first = true;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!st->selected[k])
            continue;
        const tt_sensitivity_value *v = &r->out[k];
        const double x = which == 0 ? v->elasticity : which == 1 ? v->derivative : which == 2 ? v->elasticity_error
                                                                                             : v->derivative_error;
        fprintf(f, "%s\"%s\": ", first ? "" : ", ", tt_output_get((tt_output)k)->name);
        batch_json_number(f, x);
        first = false;
    }
    fputc('}', f);
}

static void json_row_list(FILE *f, const tt_sensitivity *sens, tt_sensitivity_state state)
{
    fputc('[', f);
    bool first = true;
    for (size_t i = 0; i < sens->count; i++) {
        if (sens->row[i].state != state)
            continue;
        fputs(first ? "" : ", ", f);
        json_string(f, sens->row[i].param->key);
        first = false;
    }
    fputc(']', f);
}

static void json_sensitivity(study *st)
{
    FILE *f = st->out;
    const tt_sensitivity *sens = st->sens;
    fputs("  \"sensitivity\": {\"result\": ", f);
    if (st->job->sensitivity_result != TT_OUT_COUNT)
        json_string(f, tt_output_get(st->job->sensitivity_result)->name);
    else
        fputs("null", f);
    fputs(", \"tolerance\": ", f);
    batch_json_number(f, sens->tolerance);
    fprintf(f, ", \"evaluations\": %zu,\n    \"results\": {", sens->evaluations);
    bool first = true;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!st->selected[k])
            continue;
        fprintf(f, "%s\"%s\": {\"value\": ", first ? "" : ", ", tt_output_get((tt_output)k)->name);
        batch_json_number(f, sens->value[k]);
        fprintf(f, ", \"unit\": \"%s\"}", si_unit((tt_output)k));
        first = false;
    }
    fputs("},\n    \"inputs\": [", f);
    static const char *const scheme[3] = { "central", "forward", "backward" };
    first = true;
    for (size_t i = 0; i < sens->count; i++) {
        const tt_sensitivity_row *r = &sens->row[i];
        if (r->state != TT_SENSITIVITY_OK && r->state != TT_SENSITIVITY_FAILED)
            continue;
        fputs(first ? "\n      {\"key\": " : ",\n      {\"key\": ", f);
        first = false;
        json_string(f, r->param->key);
        fputs(", \"value\": ", f);
        batch_json_number(f, r->value);
        fprintf(f, ", \"unit\": \"%s\"", tt_units_si_name(r->param->quantity));
        if (r->state != TT_SENSITIVITY_OK) {
            fputs(", \"scheme\": \"failed\", \"status\": ", f);
            json_string(f, tt_strerror(r->status));
            fputc('}', f);
            continue;
        }
        fprintf(f, ", \"scheme\": \"%s\", \"step\": ", scheme[r->scheme]);
        batch_json_number(f, r->step);
        json_key_numbers(f, "e", st, r, 0);
        json_key_numbers(f, "d", st, r, 1);
        json_key_numbers(f, "e_err", st, r, 2);
        json_key_numbers(f, "d_err", st, r, 3);
        fputc('}', f);
    }
    fputs("\n    ],\n    \"not_acting\": ", f);
    json_row_list(f, sens, TT_SENSITIVITY_INACTIVE);
    fputs(", \"choices\": ", f);
    json_row_list(f, sens, TT_SENSITIVITY_CHOICE);
    fputs(", \"numerical\": ", f);
    json_row_list(f, sens, TT_SENSITIVITY_NUMERICAL);
    fputs("}", f);
}

static void json_uncertainty(study *st)
{
    FILE *f = st->out;
    const tt_uncertainty_run *run = st->run;
    const tt_uncertainty_summary *sum = st->sum;
    fprintf(f, "  \"uncertainty\": {\"samples\": %zu, \"seed\": %llu, \"evaluated\": %zu,\n", run->samples,
            (unsigned long long)run->seed, sum->done);
    fprintf(
        f,
        "    \"outcomes\": {\"ok\": %zu, \"accuracy\": %zu, \"invalid\": %zu, \"no_turn\": %zu, \"failed\": %zu},\n",
        sum->count[TT_UNCERTAINTY_SAMPLE_OK], sum->count[TT_UNCERTAINTY_SAMPLE_ACCURACY],
        sum->count[TT_UNCERTAINTY_SAMPLE_INVALID], sum->count[TT_UNCERTAINTY_SAMPLE_NO_TURN],
        sum->count[TT_UNCERTAINTY_SAMPLE_FAILED]);
    fputs("    \"inputs\": [", f);
    for (size_t j = 0; j < run->inputs; j++) {
        const tt_uncertainty_input *in = &run->input[j];
        fputs(j ? ",\n      {\"key\": " : "\n      {\"key\": ", f);
        json_string(f, in->param->key);
        fputs(", \"value\": ", f);
        batch_json_number(f, in->value);
        fprintf(f, ", \"unit\": \"%s\", \"sd\": ", tt_units_si_name(in->param->quantity));
        batch_json_number(f, in->sd);
        fprintf(f, ", \"distribution\": \"%s\", \"active\": %s, \"low\": ", tt_spread_kind_name(in->kind),
                in->active ? "true" : "false");
        batch_json_number(f, in->lo);
        fputs(", \"high\": ", f);
        batch_json_number(f, in->hi);
        fputs(", \"mean\": ", f);
        batch_json_number(f, in->mean);
        fputs(", \"sd_after_cut\": ", f);
        batch_json_number(f, in->sd_eff);
        fputc('}', f);
    }
    fputs("\n    ],\n    \"results\": [", f);
    bool first = true;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!st->selected[k])
            continue;
        const tt_uncertainty_stat *s = &sum->stat[k];
        fputs(first ? "\n      {\"name\": " : ",\n      {\"name\": ", f);
        first = false;
        json_string(f, tt_output_get((tt_output)k)->name);
        fprintf(f, ", \"unit\": \"%s\"", si_unit((tt_output)k));
        const char *names[9] = { "value", "mean", "sd", "q05", "q95", "se_mean", "mean_lin", "sd_lin", "n" };
        const double v[9] = { s->nominal, s->mean, s->sd, s->q05, s->q95, s->se_mean,
                              s->linearised ? s->mean_lin : NAN, s->linearised ? s->sd_lin : NAN, (double)s->n };
        for (int c = 0; c < 9; c++) {
            fprintf(f, ", \"%s\": ", names[c]);
            batch_json_number(f, v[c]);
        }
        fputs(", \"shares\": {", f);
        bool first_share = true;
        for (size_t j = 0; j < run->inputs; j++) {
            if (!run->input[j].active)
                continue;
            fputs(first_share ? "" : ", ", f);
            json_string(f, run->input[j].param->key);
            fputs(": ", f);
            batch_json_number(f, s->linearised ? s->share[run->input[j].row] : NAN);
            first_share = false;
        }
        fputs("}}", f);
    }
    fputs("\n    ]}", f);
}

/* What an interrupted run did, for its file's last words: "345 of 1000
 * samples and 3 of 14 sensitivity rows" (the rows that act). */
static void done_text(const study *st, char *buf, size_t len)
{
    size_t rows = 0, done = 0;
    for (size_t i = 0; st->job->sensitivity && i < st->sens->count; i++) {
        const int state = st->sens->row[i].state;
        if (state == TT_SENSITIVITY_INACTIVE || state == TT_SENSITIVITY_CHOICE || state == TT_SENSITIVITY_NUMERICAL)
            continue;
        rows++;
        done += state != TT_SENSITIVITY_PENDING;
    }
    char samples[80] = "";
    if (st->run)
        snprintf(samples, sizeof samples, "%zu of %zu samples", st->run->done, st->run->samples);
    if (st->job->sensitivity)
        snprintf(buf, len, "%s%s%zu of %zu sensitivity rows", samples, samples[0] ? " and " : "", done, rows);
    else
        snprintf(buf, len, "%s", samples);
}

static void write_json(study *st)
{
    FILE *f = st->out;
    const batch_job *job = st->job;
    batch_json_head(f, job);
    if (job->sensitivity) {
        json_sensitivity(st);
        fputs(",\n", f);
    }
    if (st->run) {
        json_uncertainty(st);
        fputs(",\n", f);
    }
    /* a run that a signal stopped says so in the file (docs/trackturn.1) */
    fputs("  \"interrupted\": ", f);
    if (st->interrupted) {
        char done[160], note[300];
        done_text(st, done, sizeof done);
        batch_interrupted_text(done, note, sizeof note);
        json_string(f, note);
    } else {
        fputs("null", f);
    }
    fputs("\n}\n", f);
}

/* ---- the run ---------------------------------------------------------------------------- */

static void report(study *st)
{
    FILE *e = st->err;
    if (st->job->sensitivity) {
        for (size_t i = 0; i < st->sens->count; i++) {
            const tt_sensitivity_row *r = &st->sens->row[i];
            if (r->state == TT_SENSITIVITY_FAILED)
                fprintf(e, "trackturn: sensitivity: %s: no valid point near its value on either side (%s)\n",
                        r->param->key, tt_strerror(r->status));
        }
    }
    if (!st->run)
        return;
    for (size_t j = 0; j < st->run->inputs; j++)
        if (!st->run->input[j].active)
            fprintf(e, "trackturn: uncertainty: %s does not act in this scenario; its spread is not sampled\n",
                    st->run->input[j].param->key);
    const size_t *c = st->sum->count;
    const size_t bad =
        c[TT_UNCERTAINTY_SAMPLE_INVALID] + c[TT_UNCERTAINTY_SAMPLE_NO_TURN] + c[TT_UNCERTAINTY_SAMPLE_FAILED];
    if (bad)
        fprintf(e,
                "trackturn: uncertainty: %zu of %zu samples have no result (%zu invalid scenarios, %zu without "
                "a steady turn, %zu failed); the statistics use the other %zu (so they describe the inputs' "
                "spread where it has a result; the linear estimate covers all of it)\n",
                bad, st->sum->done, c[TT_UNCERTAINTY_SAMPLE_INVALID], c[TT_UNCERTAINTY_SAMPLE_NO_TURN],
                c[TT_UNCERTAINTY_SAMPLE_FAILED], st->sum->done - bad);
    if (c[TT_UNCERTAINTY_SAMPLE_ACCURACY])
        fprintf(e, "trackturn: uncertainty: %zu samples did not reach the integrals' tolerance (kept)\n",
                c[TT_UNCERTAINTY_SAMPLE_ACCURACY]);
    if (st->sum->draw_limited)
        fprintf(e, "trackturn: uncertainty: %zu draws stayed outside an input's range %d times and took its value\n",
                st->sum->draw_limited, TT_UNCERTAINTY_DRAW_BUDGET);
}

static int compute(study *st)
{
    const batch_job *job = st->job;
    const tt_scenario *s = &job->base;
    FILE *e = st->err;
    const tt_output want = job->sensitivity_result;
    if (job->sensitivity && want != TT_OUT_COUNT && !tt_output_defined(s, want)) {
        fprintf(e, "trackturn: --sensitivity %s: %s\n", tt_output_get(want)->name,
                want == TT_OUT_TURNING_RADIUS || want == TT_OUT_YAW_RATE
                    ? "straight running has no turning centre"
                    : "a result only with predicted kinematics (model.kinematics = predicted, E4); with imposed "
                      "kinematics it is an input");
        return EX_USAGE;
    }
    for (int k = 0; k < TT_OUT_COUNT; k++)
        st->selected[k] = tt_output_defined(s, (tt_output)k) && (want == TT_OUT_COUNT || want == (tt_output)k);

    const tt_result *near = NULL;
    if (tt_spread_count(&job->spreads) > 0) {
        char why[400];
        const tt_status us = tt_uncertainty_begin(st->run, s, &job->spreads, job->samples, job->seed, why, sizeof why);
        if (us == TT_ERR_NO_SOLUTION) {
            fprintf(e, "trackturn: the vehicle cannot turn here: %s\n", st->run->nominal.message);
            return EX_DATAERR;
        }
        if (us != TT_OK) {
            fprintf(e, "trackturn: %s\n", st->run->nominal.message[0] ? st->run->nominal.message : why);
            return us == TT_ERR_NO_MEMORY ? EX_OSERR : EX_DATAERR;
        }
        /* one sample at a time, so Ctrl-C (job->stop) ends the run at once
         * with the samples done so far */
        while (st->run->done < st->run->samples && !(st->interrupted = job->stop && *job->stop))
            tt_uncertainty_step(st->run, 1);
        near = &st->run->nominal;
    } else {
        st->run = NULL;
    }
    /* the rows: all with --sensitivity, else those of the uncertain inputs
     * that act (the linearised estimate); row by row for Ctrl-C */
    tt_status ss = tt_sensitivity_prepare(s, near, st->sens);
    for (size_t i = 0; (ss == TT_OK || ss == TT_ERR_ACCURACY) && i < st->sens->count && !st->interrupted; i++) {
        const bool uncertain = st->run && i < TT_SPREAD_MAX_KEYS && job->spreads.sd[i] > 0.0;
        if (!job->sensitivity && !uncertain)
            continue;
        if ((st->interrupted = job->stop && *job->stop))
            break;
        tt_sensitivity_row_compute(st->sens, i);
    }
    if (ss == TT_ERR_NO_SOLUTION) {
        fprintf(e, "trackturn: the vehicle cannot turn here: %s\n", st->sens->base.message);
        return EX_DATAERR;
    }
    if (st->sens->status != TT_OK && st->sens->status != TT_ERR_ACCURACY) {
        fprintf(e, "trackturn: the point cannot be evaluated: %s\n", tt_strerror(st->sens->status));
        return EX_DATAERR;
    }
    if (st->run && tt_uncertainty_summarise(st->run, st->sens, st->sum) != TT_OK) {
        fprintf(e, "trackturn: out of memory\n");
        return EX_OSERR;
    }
    if (st->interrupted) {
        char done[160];
        done_text(st, done, sizeof done);
        fprintf(e, "trackturn: interrupted after %s; the output holds those\n", done);
        return BATCH_INTERRUPTED;
    }
    return 0;
}

int study_run(const batch_job *job, FILE *out, FILE *err)
{
    study st = { .job = job, .out = out, .err = err };
    st.sens = malloc(sizeof *st.sens);
    st.run = malloc(sizeof *st.run);
    st.sum = malloc(sizeof *st.sum);
    int rc = 0;
    if (!st.sens || !st.run || !st.sum) {
        fprintf(err, "trackturn: out of memory\n");
        rc = EX_OSERR;
    }
    tt_uncertainty_run *owned = st.run;
    if (rc == 0)
        rc = compute(&st);
    if (rc == 0 || rc == BATCH_INTERRUPTED) {
        report(&st);
        locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
        locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;
        switch (job->format) {
        case CLI_FORMAT_CSV:  write_csv(&st); break;
        case CLI_FORMAT_JSON: write_json(&st); break;
        default:              write_table(&st); break;
        }
        if (st.interrupted && job->format != CLI_FORMAT_JSON) {   /* CSV and table: a last comment line */
            char done[160], note[300];
            done_text(&st, done, sizeof done);
            batch_interrupted_text(done, note, sizeof note);
            fprintf(out, "# %s\n", note);
        }
        if (c_locale) {
            uselocale(previous);
            freelocale(c_locale);
        }
    }
    if (owned)
        tt_uncertainty_end(owned);
    free(owned);
    free(st.sens);
    free(st.sum);
    return rc;
}
