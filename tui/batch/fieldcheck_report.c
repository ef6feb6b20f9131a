/* fieldcheck_report.c — batch front end of extension E6: read measured
 * runs, compare them with the paper's model at the measured slips, print
 * the per-run table, the mean absolute percentage error per track, and
 * three calibrations (K; c; K, c and phi together) with their warnings.
 * Formats: table (people), csv (one row per run), json. The figure of
 * predicted against measured torques with the 1:1 line is
 * figure_build_fieldcheck's (tui/fig), drawn like every other figure. */
#include "fieldcheck_report.h"
#include "exits.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>

#include "batch_write.h"
#include "fieldcheck.h"
#include "json.h"
#include "units.h"

#define PAPER_NOTE "the paper reports MAPE 9.5 % (outer) and 15.3 % (inner) for its brake turns"
#define MODEL_NOTE "predictions: the paper's model at the measured slips (imposed kinematics); " \
                   "the field check and the calibration are extension E6"

/* The bands of every run, when the inputs have spreads. */
typedef struct {
    const fieldcheck_bands *req;
    tt_fieldcheck_band *band;          /* NULL: no bands */
    tt_fieldcheck_band_summary sum;
} band_report;

typedef struct {
    unsigned params;
    const char *name;
    tt_status status;
    char err[320];
    tt_fieldcheck_calibration cal;
    tt_fieldcheck_summary after;
} fit_report;

static const char *mode_name(int mode)
{
    static const char *const names[] = {"brake", "pivot", "general", "straight"};
    return (mode >= 0 && mode < TT_MODE_COUNT) ? names[mode] : "?";
}

/* The run's value of a column (or the base's when the run leaves it out). */
static double run_value(const tt_fieldcheck_data *d, size_t i, const tt_scenario *base, const char *key)
{
    tt_scenario s;
    if (tt_fieldcheck_run_scenario(d, i, base, &s, NULL, 0) != TT_OK) {
        /* still show what the file says */
        s = *base;
        for (size_t c = 0; c < d->ncolumns; c++)
            if (d->runs[i].given[c])
                tt_param_set(&s, d->param[c], d->runs[i].value[c]);
    }
    const tt_param *p = tt_param_find(key);
    return p ? tt_param_get(&s, p) : NAN;
}

/* ---- text plot: predicted against measured, 1:1 line ------------------- */

#define PLOT_W 50
#define PLOT_H 16

static void text_plot(FILE *out, const tt_fieldcheck_data *d, const tt_fieldcheck_prediction *pred)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < d->nruns; i++) {
        if (pred[i].status != TT_OK && pred[i].status != TT_ERR_ACCURACY)
            continue;
        const tt_fieldcheck_run *r = &d->runs[i];
        if (r->has_T_outer) {
            lo = fmin(lo, fmin(r->T_outer, pred[i].T_outer));
            hi = fmax(hi, fmax(r->T_outer, pred[i].T_outer));
        }
        if (r->has_T_inner) {
            lo = fmin(lo, fmin(r->T_inner, pred[i].T_inner));
            hi = fmax(hi, fmax(r->T_inner, pred[i].T_inner));
        }
    }
    if (!(hi > lo))
        return;
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    char grid[PLOT_H][PLOT_W + 1];
    for (int y = 0; y < PLOT_H; y++) {
        memset(grid[y], ' ', PLOT_W);
        grid[y][PLOT_W] = '\0';
    }
    /* the 1:1 line first, so points are drawn over it */
    for (int x = 0; x < PLOT_W; x++) {
        const double v = lo + (hi - lo) * (x + 0.5) / PLOT_W;
        const int y = (int)((v - lo) / (hi - lo) * PLOT_H);
        if (y >= 0 && y < PLOT_H)
            grid[PLOT_H - 1 - y][x] = '.';
    }
    for (size_t i = 0; i < d->nruns; i++) {
        if (pred[i].status != TT_OK && pred[i].status != TT_ERR_ACCURACY)
            continue;
        const tt_fieldcheck_run *r = &d->runs[i];
        for (int t = 0; t < 2; t++) {
            const bool has = t == 0 ? r->has_T_outer : r->has_T_inner;
            if (!has)
                continue;
            const double m = t == 0 ? r->T_outer : r->T_inner;
            const double p = t == 0 ? pred[i].T_outer : pred[i].T_inner;
            int x = (int)((m - lo) / (hi - lo) * PLOT_W);
            int y = (int)((p - lo) / (hi - lo) * PLOT_H);
            if (x >= PLOT_W) x = PLOT_W - 1;
            if (y >= PLOT_H) y = PLOT_H - 1;
            char *cell = &grid[PLOT_H - 1 - y][x];
            const char mark = t == 0 ? 'o' : 'i';
            *cell = (*cell == ' ' || *cell == '.' || *cell == mark) ? mark : '*';
        }
    }
    fprintf(out, "\nPredicted against measured torque (N*m): o outer, i inner, * both, . the 1:1 line\n");
    for (int y = 0; y < PLOT_H; y++) {
        const double v = hi - (hi - lo) * (y + 0.5) / PLOT_H;
        if (y == 0 || y == PLOT_H - 1 || y == PLOT_H / 2)
            fprintf(out, "%9.4g |%s\n", v, grid[y]);
        else
            fprintf(out, "          |%s\n", grid[y]);
    }
    fprintf(out, "          +");
    for (int x = 0; x < PLOT_W; x++)
        fputc(x == 0 || x == PLOT_W - 1 || x == PLOT_W / 2 ? '+' : '-', out);
    fprintf(out, "\n          %-*.4g%*.4g%*.4g   measured\n", PLOT_W / 2, lo + 0.5 * (hi - lo) / PLOT_W,
            1, lo + (hi - lo) * (PLOT_W / 2 + 0.5) / PLOT_W, PLOT_W / 2 - 1,
            lo + (hi - lo) * (PLOT_W - 0.5) / PLOT_W);
}

/* ---- table -------------------------------------------------------------- */

/* "4.30 % (1 run)", or "no runs" where none was compared */
static void put_mape(FILE *out, double mape, size_t n)
{
    if (n == 0 || !isfinite(mape))
        fputs("no runs", out);
    else
        fprintf(out, "%.2f %% (%zu run%s)", mape, n, n == 1 ? "" : "s");
}

static void print_pct(FILE *out, bool has, double rel)
{
    if (has)
        fprintf(out, " %+7.1f", 100.0 * rel);
    else
        fprintf(out, " %7s", "-");
}

static void print_T(FILE *out, bool has, double T)
{
    if (has)
        fprintf(out, " %9.1f", T);
    else
        fprintf(out, " %9s", "-");
}

static void table_calibration(FILE *out, const fit_report *f)
{
    static const char *const names[3] = {"K", "c", "phi"};
    static const char *const units[3] = {"cm", "kPa", "deg"};
    static const double scale[3] = {100.0, 1e-3, 180.0 / M_PI};
    fprintf(out, "\nCalibration of %s (least squares on the measured torques):\n", f->name);
    if (f->status != TT_OK) {
        fprintf(out, "  not possible: %s\n", f->err);
        return;
    }
    for (int k = 0; k < 3; k++) {
        if (!(f->params & (1u << k)))
            continue;
        /* a value without a standard error (at a bound, or one that does not
         * act) prints none: "± 0" would read as perfectly determined */
        char se[64];
        if (f->cal.at_bound[k])
            snprintf(se, sizeof se, "at the bound of its range, not determined");
        else if (!isfinite(f->cal.std_error[k]))
            snprintf(se, sizeof se, "not determined");
        else
            snprintf(se, sizeof se, "± %.2g %s", f->cal.std_error[k] * scale[k], units[k]);
        fprintf(out, "  %-3s = %.4g %s %s   (start %.4g %s)\n", names[k], f->cal.value[k] * scale[k], units[k], se,
                f->cal.initial[k] * scale[k], units[k]);
    }
    fprintf(out, "  rms torque residual %.4g N*m -> %.4g N*m; MAPE outer ", f->cal.rms_before, f->cal.rms_after);
    put_mape(out, f->after.mape_outer, f->after.n_outer);
    fputs(", inner ", out);
    put_mape(out, f->after.mape_inner, f->after.n_inner);
    fputs(" after the fit\n", out);
    if (isfinite(f->cal.rcond))
        fprintf(out, "  %zu torques, %zu parameter%s, %zu iterations, reciprocal condition %.2g\n",
                f->cal.nresiduals, f->cal.nparams, f->cal.nparams == 1 ? "" : "s", f->cal.iterations, f->cal.rcond);
    else
        fprintf(out, "  %zu torques, %zu parameter%s, %zu iterations, reciprocal condition not computable\n",
                f->cal.nresiduals, f->cal.nparams, f->cal.nparams == 1 ? "" : "s", f->cal.iterations);
    if (!f->cal.determined)
        fprintf(out, "  WARNING: the data cannot determine this fit: %s\n", f->cal.warning);
    else if (f->cal.warning[0])
        fprintf(out, "  note: %s\n", f->cal.warning);
}

static void print_band(FILE *out, bool has, const tt_fieldcheck_band *b, double q05, double q95, bool inside)
{
    if (b->n < 2) {            /* no band from fewer than two values */
        fprintf(out, " %9s %9s %4s", "-", "-", "");
        return;
    }
    fprintf(out, " %9.1f %9.1f %4s", q05, q95, has ? (inside ? "in" : "OUT") : "");
}

static void put_fraction(FILE *out, size_t k, size_t n)
{
    if (n)
        fprintf(out, "%zu of %zu (%.0f %%)", k, n, 100.0 * (double)k / (double)n);
    else
        fputs("no runs", out);
}

static void table_bands(FILE *out, const tt_fieldcheck_data *d, const tt_fieldcheck_prediction *pred,
                        const tt_fieldcheck_summary *sum, const band_report *bands)
{
    const tt_spread_set *sp = bands->req->spreads;
    fprintf(out, "\nPredicted 90 %% band (5 %%-95 %% of %zu Monte Carlo samples per run, seed %llu) for the spreads",
            bands->req->samples, (unsigned long long)bands->req->seed);
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t r = 0; r < n && r < TT_SPREAD_MAX_KEYS; r++) {
        if (sp->sd[r] <= 0.0)
            continue;
        char v[96];
        tt_spread_describe(&t[r], sp->sd[r], (tt_spread_kind)sp->kind[r], v, sizeof v);
        fprintf(out, "\n  %s %s", t[r].key, v);
    }
    fputc('\n', out);
    fprintf(out, "%-10s %9s %9s %9s %4s %9s %9s %9s %4s\n", "run", "T_o meas", "T_o 5 %", "T_o 95 %", "",
            "T_i meas", "T_i 5 %", "T_i 95 %", "");
    for (size_t i = 0; i < d->nruns; i++) {
        const tt_fieldcheck_run *r = &d->runs[i];
        const tt_fieldcheck_band *b = &bands->band[i];
        fprintf(out, "%-10.10s", r->label);
        if ((pred[i].status != TT_OK && pred[i].status != TT_ERR_ACCURACY) || b->status != TT_OK) {
            fputs("  not computed\n", out);
            continue;
        }
        print_T(out, r->has_T_outer, r->T_outer);
        print_band(out, r->has_T_outer, b, b->q05_outer, b->q95_outer, b->inside_outer);
        print_T(out, r->has_T_inner, r->T_inner);
        print_band(out, r->has_T_inner, b, b->q05_inner, b->q95_inner, b->inside_inner);
        if (b->failed)
            fprintf(out, "  (%zu samples without a result)", b->failed);
        fputc('\n', out);
    }
    fputs("\nRuns inside the predicted 90 % band: outer ", out);
    put_fraction(out, bands->sum.inside_outer, bands->sum.n_outer);
    fputs(", inner ", out);
    put_fraction(out, bands->sum.inside_inner, bands->sum.n_inner);
    fputs("\n(beside MAPE outer ", out);
    put_mape(out, sum->mape_outer, sum->n_outer);
    fputs(", inner ", out);
    put_mape(out, sum->mape_inner, sum->n_inner);
    fputs(": runs outside the band differ from the model by more\n"
          "than these spreads of the inputs explain)\n", out);
    /* the 5 % and 95 % of a small sample lie inside the true ones on
     * average: at 20 samples such a band holds about 81 % of the model's
     * spread, at 200 89 % (order statistics) */
    if (bands->req->samples < 2)
        fputs("note: one sample has no spread: no band and no verdict; use --samples 1000\n", out);
    else if (bands->req->samples < 200)
        fprintf(out, "note: with %zu samples the band is narrower than 90 %% on average (about 81 %% at 20, "
                     "89 %% at 200): more runs fall outside than the spreads explain; use --samples 1000\n",
                bands->req->samples);
}

static void write_table(FILE *out, const char *path, const tt_fieldcheck_data *d, const tt_scenario *base,
                        const tt_fieldcheck_prediction *pred, const tt_fieldcheck_summary *sum,
                        const fit_report *fits, size_t nfits, const band_report *bands)
{
    fprintf(out, "Field check (extension E6): %s, %zu run%s\n%s.\n\n", path, d->nruns, d->nruns == 1 ? "" : "s",
            MODEL_NOTE);
    /* the inner track's kinematics, each in its own column: V_i of a brake
     * run, s_i of a general run, and of a pivot run (there s_i = sigma_o) */
    fprintf(out, "%-10s %-7s %6s %6s %6s %7s %9s %9s %7s %9s %9s %7s\n", "run", "mode", "sigma_o",
            "V_i", "s_i", "Z_0", "T_o meas", "T_o pred", "err %", "T_i meas", "T_i pred", "err %");
    fprintf(out, "%-10s %-7s %6s %6s %6s %7s %9s %9s %7s %9s %9s %7s\n", "", "", "", "m/s", "", "cm",
            "N*m", "N*m", "", "N*m", "N*m", "");
    bool pivot = false;
    for (size_t i = 0; i < d->nruns; i++) {
        const tt_fieldcheck_run *r = &d->runs[i];
        const int mode = (int)run_value(d, i, base, "turn.mode");
        const double slip = run_value(d, i, base, "turn.slip_outer");
        pivot |= mode == TT_MODE_PIVOT;
        fprintf(out, "%-10.10s %-7s %6.3f", r->label, mode_name(mode), slip);
        if (mode == TT_MODE_BRAKE)
            fprintf(out, " %6.3f %6s", run_value(d, i, base, "turn.inner_ground_speed"), "");
        else
            fprintf(out, " %6s %6.3f", "", mode == TT_MODE_GENERAL ? run_value(d, i, base, "turn.skid_inner") : slip);
        fprintf(out, " %7.2f", 100.0 * run_value(d, i, base, "turn.sinkage"));
        const bool ok = pred[i].status == TT_OK || pred[i].status == TT_ERR_ACCURACY;
        if (!ok) {
            fprintf(out, "  not computed: %s\n", pred[i].message);
            continue;
        }
        print_T(out, r->has_T_outer, r->T_outer);
        fprintf(out, " %9.1f", pred[i].T_outer);
        print_pct(out, r->has_T_outer, pred[i].rel_outer);
        print_T(out, r->has_T_inner, r->T_inner);
        fprintf(out, " %9.1f", pred[i].T_inner);
        print_pct(out, r->has_T_inner, pred[i].rel_inner);
        fputc('\n', out);
    }
    if (pivot)
        fputs("(a pivot run's s_i is its sigma_o: its tracks run at opposite speeds)\n", out);
    fputs("\nMean absolute percentage error: outer ", out);
    put_mape(out, sum->mape_outer, sum->n_outer);
    fputs(", inner ", out);
    put_mape(out, sum->mape_inner, sum->n_inner);
    if (isfinite(sum->rms))
        fprintf(out, "; rms %.4g N*m\n(%s)\n", sum->rms, PAPER_NOTE);
    else
        fprintf(out, "; no measured torque was compared\n(%s)\n", PAPER_NOTE);
    if (sum->failed)
        fprintf(out, "%zu run%s could not be computed (see above).\n", sum->failed, sum->failed == 1 ? "" : "s");
    if (bands->band)
        table_bands(out, d, pred, sum, bands);
    text_plot(out, d, pred);
    for (size_t k = 0; k < nfits; k++)
        table_calibration(out, &fits[k]);
}

/* ---- csv ---------------------------------------------------------------- */

/* As the results CSV: the shortest text that reads back exactly. */
static void csv_num(FILE *out, bool has, double v)
{
    fputc(',', out);
    if (has)
        batch_put_number(out, v);
}

static void write_csv(FILE *out, const tt_fieldcheck_data *d, const tt_scenario *base,
                      const tt_fieldcheck_prediction *pred, const band_report *bands)
{
    fputs("run,line,mode,slip_outer,skid_inner,inner_ground_speed,sinkage,"
          "T_outer_measured,T_outer_predicted,T_outer_error,"
          "T_inner_measured,T_inner_predicted,T_inner_error,M_outer,M_inner,turning_radius,status", out);
    fputs(bands->band ? ",T_outer_q05,T_outer_q95,T_outer_inside,T_inner_q05,T_inner_q95,T_inner_inside,"
                        "samples_without_result\n" : "\n", out);
    for (size_t i = 0; i < d->nruns; i++) {
        const tt_fieldcheck_run *r = &d->runs[i];
        const bool ok = pred[i].status == TT_OK || pred[i].status == TT_ERR_ACCURACY;
        batch_csv_text(out, r->label);
        const int mode = (int)run_value(d, i, base, "turn.mode");
        fprintf(out, ",%d,%s", r->line, mode_name(mode));
        csv_num(out, true, run_value(d, i, base, "turn.slip_outer"));
        /* as the table: a value that does not act in the run's turn stays empty */
        csv_num(out, mode == TT_MODE_GENERAL, run_value(d, i, base, "turn.skid_inner"));
        csv_num(out, mode == TT_MODE_BRAKE, run_value(d, i, base, "turn.inner_ground_speed"));
        csv_num(out, true, run_value(d, i, base, "turn.sinkage"));
        csv_num(out, r->has_T_outer, r->T_outer);
        csv_num(out, ok, pred[i].T_outer);
        csv_num(out, ok && r->has_T_outer, pred[i].rel_outer);
        csv_num(out, r->has_T_inner, r->T_inner);
        csv_num(out, ok, pred[i].T_inner);
        csv_num(out, ok && r->has_T_inner, pred[i].rel_inner);
        csv_num(out, ok, pred[i].M_outer);
        csv_num(out, ok, pred[i].M_inner);
        csv_num(out, ok, pred[i].turning_radius);
        fputc(',', out);
        batch_csv_text(out, ok ? "ok" : pred[i].message);
        if (bands->band) {
            const tt_fieldcheck_band *b = &bands->band[i];
            const bool has = ok && b->status == TT_OK && b->n > 1;   /* a band needs two values */
            csv_num(out, has, b->q05_outer);
            csv_num(out, has, b->q95_outer);
            fprintf(out, ",%s", has && r->has_T_outer ? (b->inside_outer ? "yes" : "no") : "");
            csv_num(out, has, b->q05_inner);
            csv_num(out, has, b->q95_inner);
            fprintf(out, ",%s", has && r->has_T_inner ? (b->inside_inner ? "yes" : "no") : "");
            fprintf(out, ",%zu", b->failed);
        }
        fputc('\n', out);
    }
}

/* ---- json --------------------------------------------------------------- */

static void json_num(FILE *out, bool has, double v)
{
    if (has)
        batch_json_number(out, v);   /* null when not finite */
    else
        fputs("null", out);
}

static void write_json(FILE *out, const char *path, const tt_fieldcheck_data *d, const tt_scenario *base,
                       const tt_fieldcheck_prediction *pred, const tt_fieldcheck_summary *sum,
                       const fit_report *fits, size_t nfits, const band_report *bands)
{
    fputs("{\n  \"field_check\": {\n    \"file\": ", out);
    json_string(out, path);
    fputs(",\n    \"model\": ", out);
    json_string(out, MODEL_NOTE);
    fputs(",\n    \"extension\": \"E6\",\n    \"units\": {\"torque\": \"N*m\", \"sinkage\": \"m\", "
          "\"inner_ground_speed\": \"m/s\", \"error\": \"fraction\", \"mape\": \"%\"},\n"
          "    \"notes\": [", out);
    /* how the file's values were read (as on stderr): a bare number, a negative torque */
    char note[600];
    for (size_t i = 0; tt_fieldcheck_note(d, i, note, sizeof note); i++) {
        fputs(i ? ",\n      " : "\n      ", out);
        json_string(out, note);
    }
    fputs("],\n    \"runs\": [\n", out);
    for (size_t i = 0; i < d->nruns; i++) {
        const tt_fieldcheck_run *r = &d->runs[i];
        const bool ok = pred[i].status == TT_OK || pred[i].status == TT_ERR_ACCURACY;
        fputs("      {\"run\": ", out);
        json_string(out, r->label);
        fprintf(out, ", \"line\": %d, \"mode\": \"%s\", \"slip_outer\": ", r->line,
                mode_name((int)run_value(d, i, base, "turn.mode")));
        json_num(out, true, run_value(d, i, base, "turn.slip_outer"));
        fputs(", \"sinkage\": ", out);
        json_num(out, true, run_value(d, i, base, "turn.sinkage"));
        fputs(", \"T_outer_measured\": ", out);
        json_num(out, r->has_T_outer, r->T_outer);
        fputs(", \"T_outer_predicted\": ", out);
        json_num(out, ok, pred[i].T_outer);
        fputs(", \"T_outer_error\": ", out);
        json_num(out, ok && r->has_T_outer, pred[i].rel_outer);
        fputs(", \"T_inner_measured\": ", out);
        json_num(out, r->has_T_inner, r->T_inner);
        fputs(", \"T_inner_predicted\": ", out);
        json_num(out, ok, pred[i].T_inner);
        fputs(", \"T_inner_error\": ", out);
        json_num(out, ok && r->has_T_inner, pred[i].rel_inner);
        fputs(", \"status\": ", out);
        json_string(out, ok ? "ok" : pred[i].message);
        if (bands->band) {
            const tt_fieldcheck_band *b = &bands->band[i];
            const bool has = ok && b->status == TT_OK && b->n > 1;   /* a band needs two values */
            fputs(", \"band\": {\"T_outer_q05\": ", out);
            json_num(out, has, b->q05_outer);
            fputs(", \"T_outer_q95\": ", out);
            json_num(out, has, b->q95_outer);
            fprintf(out, ", \"T_outer_inside\": %s, \"T_inner_q05\": ",
                    has && r->has_T_outer ? (b->inside_outer ? "true" : "false") : "null");
            json_num(out, has, b->q05_inner);
            fputs(", \"T_inner_q95\": ", out);
            json_num(out, has, b->q95_inner);
            fprintf(out, ", \"T_inner_inside\": %s, \"samples_without_result\": %zu}",
                    has && r->has_T_inner ? (b->inside_inner ? "true" : "false") : "null", b->failed);
        }
        fprintf(out, "}%s\n", i + 1 < d->nruns ? "," : "");
    }
    /* every number through json_num: a non-finite one is null, never "inf" (invalid JSON) */
    fputs("    ],\n    \"mape_outer\": ", out);
    json_num(out, true, sum->mape_outer);
    fputs(",\n    \"mape_inner\": ", out);
    json_num(out, true, sum->mape_inner);
    fprintf(out, ",\n    \"runs_outer\": %zu,\n    \"runs_inner\": %zu,\n    \"rms\": ", sum->n_outer, sum->n_inner);
    json_num(out, true, sum->rms);
    fprintf(out, ",\n    \"failed\": %zu,\n", sum->failed);
    if (bands->band)
        fprintf(out, "    \"band\": {\"samples\": %zu, \"seed\": %llu, \"runs_outer\": %zu, \"inside_outer\": %zu, "
                     "\"runs_inner\": %zu, \"inside_inner\": %zu},\n",
                bands->req->samples, (unsigned long long)bands->req->seed, bands->sum.n_outer,
                bands->sum.inside_outer, bands->sum.n_inner, bands->sum.inside_inner);
    fputs("    \"calibrations\": [\n", out);
    static const char *const names[3] = {"K", "c", "phi"};
    static const char *const units[3] = {"m", "Pa", "rad"};
    for (size_t k = 0; k < nfits; k++) {
        const fit_report *f = &fits[k];
        fputs("      {\"parameters\": ", out);
        json_string(out, f->name);
        if (f->status != TT_OK) {
            fputs(", \"error\": ", out);
            json_string(out, f->err);
        } else {
            fputs(", \"values\": {", out);
            bool first = true;
            for (int j = 0; j < 3; j++) {
                if (!(f->params & (1u << j)))
                    continue;
                fprintf(out, "%s\"%s\": {\"value\": ", first ? "" : ", ", names[j]);
                json_num(out, true, f->cal.value[j]);
                fputs(", \"std_error\": ", out);
                json_num(out, true, f->cal.std_error[j]);
                fputs(", \"initial\": ", out);
                json_num(out, true, f->cal.initial[j]);
                fprintf(out, ", \"at_bound\": %s, \"unit\": \"%s\"}", f->cal.at_bound[j] ? "true" : "false",
                        units[j]);
                first = false;
            }
            const char *keys[5] = { "rms_before", "rms_after", "mape_outer_after", "mape_inner_after", "rcond" };
            const double vals[5] = { f->cal.rms_before, f->cal.rms_after, f->after.mape_outer, f->after.mape_inner,
                                     f->cal.rcond };
            fputc('}', out);
            for (int j = 0; j < 5; j++) {
                fprintf(out, ", \"%s\": ", keys[j]);
                json_num(out, true, vals[j]);
            }
            fprintf(out, ", \"determined\": %s, \"warning\": ", f->cal.determined ? "true" : "false");
            json_string(out, f->cal.warning);
        }
        fprintf(out, "}%s\n", k + 1 < nfits ? "," : "");
    }
    fputs("    ]\n  }\n}\n", out);
}


/* ---- driver ------------------------------------------------------------- */

int fieldcheck_report_run(const char *csv_path, const tt_scenario *base, const fieldcheck_bands *bands,
                          const char *format, tt_budget *budget, FILE *out, FILE *err_stream)
{
    const char *fmt = format ? format : "table";
    if (strcmp(fmt, "table") && strcmp(fmt, "csv") && strcmp(fmt, "json")) {
        fprintf(err_stream, "trackturn: --format %s: use table, csv or json\n", fmt);
        return EX_USAGE;
    }
    tt_fieldcheck_data d;
    char err[512];
    tt_status st = tt_fieldcheck_load(csv_path, &d, err, sizeof err);
    if (st != TT_OK) {
        fprintf(err_stream, "trackturn: %s\n", err);
        return exits_of_status(st, EXITS_READING);
    }
    int rc = fieldcheck_report_data(&d, csv_path, base, bands, fmt, budget, out, err_stream);
    tt_fieldcheck_free(&d);
    return rc;
}

/* A run's kinematics that the file leaves to the preset: said once per
 * key, so that a general run without its inner skid does not silently
 * take the preset's. */
static void note_preset_values(const tt_fieldcheck_data *d, const char *csv_path, const tt_scenario *base,
                               FILE *err_stream)
{
    static const struct { const char *key; int mode; } needs[] = {
        { "turn.skid_inner", TT_MODE_GENERAL }, { "turn.sprocket_speed_inner", TT_MODE_GENERAL },
        { "turn.inner_ground_speed", TT_MODE_BRAKE },
    };
    for (size_t k = 0; k < sizeof needs / sizeof needs[0]; k++) {
        size_t runs = 0;
        for (size_t i = 0; i < d->nruns; i++) {
            if ((int)run_value(d, i, base, "turn.mode") != needs[k].mode) continue;
            bool given = false;
            for (size_t c = 0; c < d->ncolumns; c++)
                given |= d->runs[i].given[c] && !strcmp(d->param[c]->key, needs[k].key);
            runs += !given;
        }
        if (runs == 0) continue;
        const tt_param *p = tt_param_find(needs[k].key);
        char shown[96];
        tt_param_format(p, base, shown, sizeof shown);
        fprintf(err_stream, "trackturn: %s: note: %zu %s run%s without %s take%s the preset's %s\n", csv_path,
                runs, needs[k].mode == TT_MODE_GENERAL ? "general" : "brake", runs == 1 ? "" : "s", needs[k].key,
                runs == 1 ? "s" : "", shown);
    }
}

static bool interrupted(const tt_budget *budget, FILE *err_stream)
{
    if (!budget || budget->stop != TT_ERR_CANCELLED)
        return false;
    fprintf(err_stream, "trackturn: field check interrupted; nothing written\n");
    return true;
}

int fieldcheck_report_data(const tt_fieldcheck_data *dp, const char *csv_path, const tt_scenario *base,
                           const fieldcheck_bands *bands, const char *format, tt_budget *budget, FILE *out,
                           FILE *err_stream)
{
    const char *fmt = format ? format : "table";
    const tt_fieldcheck_data d = *dp;
    tt_fieldcheck_prediction *pred = calloc(d.nruns ? d.nruns : 1, sizeof *pred);
    if (!pred) {
        fprintf(err_stream, "trackturn: out of memory\n");
        return EX_SOFTWARE;
    }
    char note[600];
    for (size_t i = 0; tt_fieldcheck_note(&d, i, note, sizeof note); i++)   /* how its values were read */
        fprintf(err_stream, "trackturn: %s: note: %s\n", csv_path, note);
    note_preset_values(&d, csv_path, base, err_stream);
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict_with(&d, base, budget, pred, &sum);
    if (interrupted(budget, err_stream)) {
        free(pred);
        return FIELDCHECK_REPORT_INTERRUPTED;
    }
    int rc = EX_OK;
    for (size_t i = 0; i < d.nruns; i++)
        if (pred[i].status != TT_OK && pred[i].status != TT_ERR_ACCURACY) {
            fprintf(err_stream, "trackturn: %s:%s\n", csv_path,
                    strncmp(pred[i].message, "line ", 5) == 0 ? pred[i].message + 5 : pred[i].message);
            rc = EX_DATAERR;
        }

    fit_report fits[3] = {
        {.params = TT_FIELDCHECK_FIT_K, .name = "K"},
        {.params = TT_FIELDCHECK_FIT_C, .name = "c"},
        {.params = TT_FIELDCHECK_FIT_K | TT_FIELDCHECK_FIT_C | TT_FIELDCHECK_FIT_PHI, .name = "K, c, phi"},
    };
    /* a fit needs every run computable */
    const size_t nfits = rc == EX_OK ? 3 : 0;
    for (size_t k = 0; k < nfits; k++) {
        tt_scenario fitted;
        tt_budget fit;   /* the fit's own allowance, stopped with the report's */
        tt_budget_init(&fit, TT_BUDGET_FIT, budget ? budget->cancel : NULL, budget ? budget->cancel_ctx : NULL);
        fits[k].status = tt_fieldcheck_calibrate_with(&d, base, fits[k].params, &fit, &fits[k].cal, &fitted,
                                                      fits[k].err, sizeof fits[k].err);
        if (fit.stop == TT_ERR_CANCELLED && budget)
            budget->stop = TT_ERR_CANCELLED;
        if (fits[k].status == TT_OK) {
            tt_fieldcheck_prediction *after = calloc(d.nruns, sizeof *after);
            if (after) {
                tt_fieldcheck_predict_with(&d, &fitted, budget, after, &fits[k].after);
                free(after);
            }
        }
        if (interrupted(budget, err_stream)) {
            free(pred);
            return FIELDCHECK_REPORT_INTERRUPTED;
        }
    }
    band_report br = { .req = bands };
    if (bands && tt_spread_count(bands->spreads) > 0) {
        br.band = calloc(d.nruns ? d.nruns : 1, sizeof *br.band);
        char why[400];
        const tt_status bs = br.band ? tt_fieldcheck_bands(&d, base, bands->spreads, bands->samples, bands->seed,
                                                           budget, br.band, &br.sum, why, sizeof why)
                                     : TT_ERR_NO_MEMORY;
        if (bs == TT_ERR_CANCELLED) {
            fprintf(err_stream, "trackturn: field check interrupted; nothing written\n");
            free(br.band);
            free(pred);
            return FIELDCHECK_REPORT_INTERRUPTED;
        }
        if (bs != TT_OK) {
            fprintf(err_stream, "trackturn: the predicted band: %s\n", br.band ? why : "out of memory");
            free(br.band);
            free(pred);
            return bs == TT_ERR_NO_MEMORY ? EX_SOFTWARE : EX_DATAERR;
        }
    }
    if (!strcmp(fmt, "csv"))
        write_csv(out, &d, base, pred, &br);
    else if (!strcmp(fmt, "json"))
        write_json(out, csv_path, &d, base, pred, &sum, fits, nfits, &br);
    else
        write_table(out, csv_path, &d, base, pred, &sum, fits, nfits, &br);
    free(br.band);
    free(pred);
    return rc;
}
