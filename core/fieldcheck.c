/* fieldcheck.c — extension E6: measured runs (CSV) against the paper's
 * model, the mean absolute percentage error per track (as the paper
 * reports: inner 15.3 %, outer 9.5 % in its brake turns), and a
 * least-squares calibration of K (optionally c and phi) to the measured
 * torques with GSL's nonlinear least squares. */
#include "fieldcheck.h"
#include "textfile.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include "uncertainty.h"
#include "units.h"

/* ---- CSV parsing ---------------------------------------------------------- */

enum { COL_RUN = -1, COL_T_OUTER = -2, COL_T_INNER = -3 };

tt_status tt_fieldcheck_torque_check(const char *name, double T, char *err, size_t errlen)
{
    if (isfinite(T) && fabs(T) >= TT_FIELDCHECK_T_MIN && fabs(T) <= TT_FIELDCHECK_T_MAX)
        return TT_OK;
    tt_errorf(err, errlen, "%s = %.6g N·m: out of range; allowed %g N·m ≤ |T| ≤ %g N·m (a measured "
              "magnitude; 0 gives no percentage error)", name, T, TT_FIELDCHECK_T_MIN, TT_FIELDCHECK_T_MAX);
    return TT_ERR_RANGE;
}

typedef struct {
    int kind[TT_FIELDCHECK_MAX_COLUMNS * 2];   /* parameter index >= 0, or COL_* */
    size_t n;
} header_map;

__attribute__((format(printf, 5, 6)))
static tt_status fail(char *err, size_t errlen, tt_status st, int line, const char *fmt, ...)
{
    if (err && errlen) {
        char msg[384];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, sizeof msg, fmt, ap);
        va_end(ap);
        if (line > 0)
            snprintf(err, errlen, "line %d: %s", line, msg);
        else
            snprintf(err, errlen, "%s", msg);
    }
    return st;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

/* Split one line in place into fields; double quotes protect commas
 * ("" inside quotes is a literal quote). Returns the number of fields,
 * or -1 when there are too many. */
static int split_fields(char *line, char **fields, int maxf)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == maxf)
            return -1;
        while (*p == ' ' || *p == '\t')
            p++;
        char *out = p, *start = p;
        if (*p == '"') {
            p++;
            for (; *p; p++) {
                if (*p == '"' && p[1] == '"') {
                    *out++ = '"';
                    p++;
                } else if (*p == '"') {
                    p++;
                    break;
                } else {
                    *out++ = *p;
                }
            }
            while (*p && *p != ',')
                p++;
        } else {
            while (*p && *p != ',')
                *out++ = *p++;
        }
        const bool more = (*p == ',');
        if (more)
            p++;
        *out = '\0';
        fields[n++] = trim(start);
        if (!more)
            return n;
    }
}

static bool name_is(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return false;
    return *a == *b;
}

/* Column name -> parameter: a full key "section.name", or a turn key
 * without its section (the documented short names). */
static const tt_param *column_param(const char *name)
{
    char key[96];
    size_t n = strlen(name);
    if (n == 0 || n >= sizeof key - 6)
        return NULL;
    for (size_t i = 0; i <= n; i++)
        key[i] = (char)tolower((unsigned char)name[i]);
    if (strchr(key, '.'))
        return tt_param_find(key);
    char full[112];
    snprintf(full, sizeof full, "turn.%s", key);
    return tt_param_find(full);
}

static tt_status parse_header(char *line, int lineno, tt_fieldcheck_data *d, header_map *h, char *err,
                              size_t errlen)
{
    char *fields[TT_FIELDCHECK_MAX_COLUMNS * 2];
    int nf = split_fields(line, fields, TT_FIELDCHECK_MAX_COLUMNS * 2);
    if (nf < 0)
        return fail(err, errlen, TT_ERR_FORMAT, lineno, "too many columns");
    bool have_mode = false, have_slip = false, have_sinkage = false, have_T = false;
    h->n = (size_t)nf;
    for (int i = 0; i < nf; i++) {
        const char *name = fields[i];
        for (int j = 0; j < i; j++)
            if (name_is(fields[j], name))
                return fail(err, errlen, TT_ERR_FORMAT, lineno, "column '%s' appears twice", name);
        if (name_is(name, "run")) {
            h->kind[i] = COL_RUN;
            continue;
        }
        if (name_is(name, "T_outer") || name_is(name, "T_inner")) {
            h->kind[i] = name_is(name, "T_outer") ? COL_T_OUTER : COL_T_INNER;
            have_T = true;
            continue;
        }
        const tt_param *p = column_param(name);
        if (!p)
            return fail(err, errlen, TT_ERR_UNKNOWN_KEY, lineno,
                        "unknown column '%s' (expected run, mode, slip_outer, skid_inner, "
                        "inner_ground_speed, sinkage, T_outer, T_inner or a key such as soil.cohesion)",
                        name);
        if (d->ncolumns == TT_FIELDCHECK_MAX_COLUMNS)
            return fail(err, errlen, TT_ERR_FORMAT, lineno, "too many parameter columns");
        have_mode |= strcmp(p->key, "turn.mode") == 0;
        have_slip |= strcmp(p->key, "turn.slip_outer") == 0;
        have_sinkage |= strcmp(p->key, "turn.sinkage") == 0;
        h->kind[i] = (int)d->ncolumns;
        d->param[d->ncolumns++] = p;
    }
    const char *missing = !have_mode ? "mode" : !have_slip ? "slip_outer"
                        : !have_sinkage ? "sinkage" : !have_T ? "T_outer or T_inner" : NULL;
    if (missing)
        return fail(err, errlen, TT_ERR_FORMAT, lineno, "the header has no column %s", missing);
    return TT_OK;
}

/* Count a value read in a way the user is told about; keep the first. */
static void remember(tt_fieldcheck_reading *r, int lineno, const char *text)
{
    if (r->count++ == 0) {
        r->line = lineno;
        snprintf(r->text, sizeof r->text, "%s", text);
    }
}

static tt_status parse_run(char *line, int lineno, tt_fieldcheck_data *d, const header_map *h, char *err,
                           size_t errlen)
{
    char *fields[TT_FIELDCHECK_MAX_COLUMNS * 2];
    int nf = split_fields(line, fields, TT_FIELDCHECK_MAX_COLUMNS * 2);
    if (nf < 0 || (size_t)nf != h->n) {
        char a[32], b[32];
        snprintf(a, sizeof a, "%d", nf < 0 ? (int)(TT_FIELDCHECK_MAX_COLUMNS * 2) : nf);
        snprintf(b, sizeof b, "%zu", h->n);
        return fail(err, errlen, TT_ERR_FORMAT, lineno, "%s fields where the header has %s", a, b);
    }
    if (d->nruns == TT_FIELDCHECK_MAX_RUNS)
        return fail(err, errlen, TT_ERR_FORMAT, lineno, "too many runs");
    if (d->nruns == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 16;
        tt_fieldcheck_run *r = realloc(d->runs, cap * sizeof *r);
        if (!r)
            return fail(err, errlen, TT_ERR_NO_MEMORY, lineno, "out of memory");
        d->runs = r;
        d->cap = cap;
    }
    tt_fieldcheck_run *run = &d->runs[d->nruns];
    memset(run, 0, sizeof *run);
    run->line = lineno;
    snprintf(run->label, sizeof run->label, "line %d", lineno);
    for (int i = 0; i < nf; i++) {
        const char *f = fields[i];
        if (h->kind[i] == COL_RUN) {
            if (*f)
                snprintf(run->label, sizeof run->label, "%s", f);
            continue;
        }
        if (*f == '\0')
            continue;                      /* not measured / not given */
        char why[256] = "";
        if (h->kind[i] == COL_T_OUTER || h->kind[i] == COL_T_INNER) {
            double T = 0.0;
            tt_status st = tt_units_parse(TT_Q_MOMENT, f, &T, why, sizeof why);
            if (st != TT_OK)
                return fail(err, errlen, st, lineno, "%s: %s",
                            h->kind[i] == COL_T_OUTER ? "T_outer" : "T_inner", why);
            if (tt_fieldcheck_torque_check(h->kind[i] == COL_T_OUTER ? "T_outer" : "T_inner", T, why, sizeof why)
                != TT_OK)
                return fail(err, errlen, TT_ERR_RANGE, lineno, "%s", why);
            if (T < 0.0)
                remember(&d->negative[h->kind[i] == COL_T_OUTER ? 0 : 1], lineno, f);
            if (h->kind[i] == COL_T_OUTER) {
                run->T_outer = fabs(T);
                run->has_T_outer = true;
            } else {
                run->T_inner = fabs(T);
                run->has_T_inner = true;
            }
            continue;
        }
        const size_t c = (size_t)h->kind[i];
        const tt_param *p = d->param[c];
        double v = 0.0;
        tt_status st = tt_param_parse(p, f, &v, why, sizeof why);
        if (st == TT_OK)   /* "turn.sinkage = 800 cm: out of range" is clear only with how 8 was read */
            st = tt_param_check_typed(p, f, v, why, sizeof why);
        char note[320];
        const bool bare = p->quantity != TT_Q_CHOICE && tt_units_bare_number_note(p->quantity, p->unit, f, note,
                                                                                 sizeof note);
        if (st != TT_OK)
            return fail(err, errlen, st, lineno, "%s", why);
        if (bare)
            remember(&d->bare[c], lineno, f);
        run->value[c] = v;
        run->given[c] = true;
    }
    if (!run->has_T_outer && !run->has_T_inner)
        return fail(err, errlen, TT_ERR_FORMAT, lineno, "no measured torque (T_outer or T_inner)");
    for (size_t c = 0; c < d->ncolumns; c++)
        if (run->given[c] && !strcmp(d->param[c]->key, "turn.mode") && (int)run->value[c] == TT_MODE_STRAIGHT)
            return fail(err, errlen, TT_ERR_RANGE, lineno,
                        "mode = straight: a field-check run is a turn (brake, pivot or general); straight "
                        "running has no turning torque to compare");
    for (size_t c = 0; c < d->ncolumns; c++) {
        const char *k = d->param[c]->key;
        if (!run->given[c] && (!strcmp(k, "turn.mode") || !strcmp(k, "turn.slip_outer")
                               || !strcmp(k, "turn.sinkage")))
            return fail(err, errlen, TT_ERR_FORMAT, lineno, "%s is empty", k + 5);
    }
    d->nruns++;
    return TT_OK;
}

void tt_fieldcheck_free(tt_fieldcheck_data *d)
{
    if (!d)
        return;
    free(d->runs);
    memset(d, 0, sizeof *d);
}

bool tt_fieldcheck_note(const tt_fieldcheck_data *d, size_t i, char *buf, size_t len)
{
    if (len)
        buf[0] = '\0';
    for (size_t c = 0; c < d->ncolumns + 2; c++) {
        const bool torque = c >= d->ncolumns;
        const tt_fieldcheck_reading *r = torque ? &d->negative[c - d->ncolumns] : &d->bare[c];
        if (r->count == 0 || i-- > 0)
            continue;
        const char *name = torque ? (c == d->ncolumns ? "T_outer" : "T_inner") : d->param[c]->key;
        char how[400] = "";
        if (torque) {
            double T = 0.0;
            tt_units_parse(TT_Q_MOMENT, r->text, &T, NULL, 0);
            char shown[64];
            tt_units_format(shown, sizeof shown, TT_Q_MOMENT, fabs(T), NULL, 6);
            snprintf(how, sizeof how, "is negative: its magnitude %s is used (the sign only says drive or brake)",
                     shown);
        } else {
            char note[320];
            tt_units_bare_number_note(d->param[c]->quantity, d->param[c]->unit, r->text, note, sizeof note);
            snprintf(how, sizeof how, "is %s", note);
        }
        char more[96] = "";
        if (r->count > 1)
            snprintf(more, sizeof more, "; so %s %zu more value%s of the column", r->count == 2 ? "is" : "are",
                     r->count - 1, r->count == 2 ? "" : "s");
        snprintf(buf, len, "%s = %s (line %d) %s%s", name, r->text, r->line, how, more);
        return true;
    }
    return false;
}

tt_status tt_fieldcheck_parse(const char *text, size_t len, tt_fieldcheck_data *d, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    if (err && errlen)
        err[0] = '\0';
    if (len > TT_FIELDCHECK_MAX_FILE)
        return fail(err, errlen, TT_ERR_FORMAT, 0, "file too large (limit 4 MiB)");
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB
        && (unsigned char)text[2] == 0xBF) {
        text += 3;                          /* UTF-8 byte-order mark */
        len -= 3;
    }
    header_map h = {.n = 0};
    bool have_header = false;
    int lineno = 0;
    char line[TT_FIELDCHECK_MAX_LINE + 2];
    size_t pos = 0;
    tt_status st = TT_OK;
    while (pos < len && st == TT_OK) {
        lineno++;
        size_t end = pos;
        while (end < len && text[end] != '\n')
            end++;
        size_t n = end - pos;
        if (n > TT_FIELDCHECK_MAX_LINE) {
            st = fail(err, errlen, TT_ERR_FORMAT, lineno, "line longer than 4096 bytes");
            break;
        }
        memcpy(line, text + pos, n);
        line[n] = '\0';
        pos = end + 1;
        const char *nul = memchr(line, '\0', n);
        if (nul) {   /* a binary file, most likely: where, as for any other byte refused */
            st = fail(err, errlen, TT_ERR_FORMAT, lineno, "NUL byte (byte 0x00 at column %zu); the file must be UTF-8 text",
                      (size_t)(nul - line) + 1);
            break;
        }
        const size_t keep = n > 0 && line[n - 1] == '\r' ? n - 1 : n;   /* CRLF files */
        const char *why;
        const size_t bad = tt_text_check(line, keep, &why);
        if (bad < keep) {   /* run labels reach the terminal, JSON and SVG */
            st = fail(err, errlen, TT_ERR_FORMAT, lineno, "%s (byte 0x%02X at column %zu); the file must be UTF-8 text",
                      why, (unsigned)(unsigned char)line[bad], bad + 1);
            break;
        }
        char *l = trim(line);
        if (*l == '\0' || *l == '#')
            continue;
        if (!have_header) {
            st = parse_header(l, lineno, d, &h, err, errlen);
            have_header = true;
        } else {
            st = parse_run(l, lineno, d, &h, err, errlen);
        }
    }
    if (st == TT_OK && d->nruns == 0)
        st = fail(err, errlen, TT_ERR_FORMAT, 0, have_header ? "no runs after the header"
                                                             : "empty file: no header line");
    if (st != TT_OK)
        tt_fieldcheck_free(d);
    return st;
}

tt_status tt_fieldcheck_load(const char *path, tt_fieldcheck_data *d, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    char *buf = NULL;
    size_t n = 0;
    const tt_status rd = tt_textfile_read(path, TT_FIELDCHECK_MAX_FILE, &buf, &n, err, errlen);
    if (rd != TT_OK)
        return rd;
    char inner[384];
    tt_status st = tt_fieldcheck_parse(buf, n, d, inner, sizeof inner);
    free(buf);
    if (st != TT_OK && err && errlen)
        snprintf(err, errlen, "%s:%s%s", path, strncmp(inner, "line ", 5) == 0 ? "" : " ",
                 strncmp(inner, "line ", 5) == 0 ? inner + 5 : inner);
    return st;
}

/* ---- prediction --------------------------------------------------------------- */

tt_status tt_fieldcheck_run_scenario(const tt_fieldcheck_data *d, size_t run, const tt_scenario *base,
                             tt_scenario *out, char *err, size_t errlen)
{
    *out = *base;
    /* the run gives the measured slips: the paper's imposed kinematics */
    out->model.kinematics = TT_KIN_IMPOSED;
    const tt_fieldcheck_run *r = &d->runs[run];
    for (size_t c = 0; c < d->ncolumns; c++) {
        if (!r->given[c])
            continue;
        tt_param_set(out, d->param[c], r->value[c]);
        if (!strcmp(d->param[c]->key, "turn.inner_ground_speed"))
            out->turn.brake_by = TT_BRAKE_BY_SPEED;
        if (!strcmp(d->param[c]->key, "turn.sinkage_inner"))
            out->turn.sinkage_inner_given = true;
    }
    tt_issue issue;
    if (tt_scenario_validate(out, &issue, 1) != 0) {
        if (err && errlen)
            snprintf(err, errlen, "line %d: %s", r->line, issue.message);
        return TT_ERR_INVALID;
    }
    return TT_OK;
}

/* One run, with at most TT_BUDGET_POINT evaluations from `budget`; with
 * `whole` (a fit, which needs every run), a run that runs out of its
 * allowance stops the budget too. */
static tt_status predict_one(const tt_fieldcheck_data *d, size_t i, const tt_scenario *base,
                             tt_budget *budget, bool whole, tt_fieldcheck_prediction *p)
{
    memset(p, 0, sizeof *p);
    tt_scenario s;
    p->status = tt_fieldcheck_run_scenario(d, i, base, &s, p->message, sizeof p->message);
    if (p->status != TT_OK)
        return p->status;
    tt_result r;
    tt_budget point;
    tt_budget_child(&point, budget, TT_BUDGET_POINT);
    p->status = tt_evaluate_with(&s, NULL, &point, &r);
    tt_budget_join(budget, &point);
    if (whole && point.stop == TT_ERR_BUDGET)
        tt_budget_exhaust(budget);
    if (p->status != TT_OK && p->status != TT_ERR_ACCURACY) {
        snprintf(p->message, sizeof p->message, "line %d: %s", d->runs[i].line,
                 r.message[0] ? r.message : tt_strerror(p->status));
        return p->status;
    }
    const tt_fieldcheck_run *run = &d->runs[i];
    p->T_outer = fabs(r.outer.T);
    p->T_inner = fabs(r.inner.T);
    p->M_outer = r.outer.M;
    p->M_inner = r.inner.M;
    p->turning_radius = r.turning_radius;
    p->rel_outer = run->has_T_outer ? (p->T_outer - run->T_outer) / run->T_outer : 0.0;
    p->rel_inner = run->has_T_inner ? (p->T_inner - run->T_inner) / run->T_inner : 0.0;
    return p->status;
}

void tt_fieldcheck_predict(const tt_fieldcheck_data *d, const tt_scenario *base, tt_fieldcheck_prediction *pred,
                   tt_fieldcheck_summary *sum)
{
    tt_fieldcheck_predict_with(d, base, NULL, pred, sum);
}

void tt_fieldcheck_predict_with(const tt_fieldcheck_data *d, const tt_scenario *base, tt_budget *budget,
                        tt_fieldcheck_prediction *pred, tt_fieldcheck_summary *sum)
{
    memset(sum, 0, sizeof *sum);
    tt_budget own;
    if (!budget) {
        tt_budget_init(&own, TT_BUDGET_UNLIMITED, NULL, NULL);
        budget = &own;
    }
    double so = 0.0, si = 0.0, sq = 0.0;
    size_t nq = 0;
    for (size_t i = 0; i < d->nruns; i++) {
        tt_status st = predict_one(d, i, base, budget, false, &pred[i]);
        if (st != TT_OK && st != TT_ERR_ACCURACY) {
            sum->failed++;
            continue;
        }
        const tt_fieldcheck_run *run = &d->runs[i];
        if (run->has_T_outer) {
            so += fabs(pred[i].rel_outer);
            sum->n_outer++;
            sq += (pred[i].T_outer - run->T_outer) * (pred[i].T_outer - run->T_outer);
            nq++;
        }
        if (run->has_T_inner) {
            si += fabs(pred[i].rel_inner);
            sum->n_inner++;
            sq += (pred[i].T_inner - run->T_inner) * (pred[i].T_inner - run->T_inner);
            nq++;
        }
    }
    /* no run compared: NaN, since a 0 would read as a perfect prediction */
    sum->mape_outer = sum->n_outer ? 100.0 * so / (double)sum->n_outer : NAN;
    sum->mape_inner = sum->n_inner ? 100.0 * si / (double)sum->n_inner : NAN;
    sum->rms = nq ? sqrt(sq / (double)nq) : NAN;
}

/* ---- the predicted 90 % band ------------------------------------------------------ */

tt_status tt_fieldcheck_bands(const tt_fieldcheck_data *d, const tt_scenario *base, const tt_spread_set *spreads,
                              size_t samples, uint64_t seed, tt_budget *budget, tt_fieldcheck_band *band,
                              tt_fieldcheck_band_summary *sum, char *err, size_t errlen)
{
    memset(sum, 0, sizeof *sum);
    tt_uncertainty_run *run = malloc(sizeof *run);
    tt_uncertainty_summary *us = malloc(sizeof *us);
    tt_status result = TT_OK;
    if (!run || !us) {
        result = TT_ERR_NO_MEMORY;
        snprintf(err, errlen, "%s", tt_strerror(result));
    }
    for (size_t i = 0; result == TT_OK && i < d->nruns; i++) {
        tt_fieldcheck_band *b = &band[i];
        memset(b, 0, sizeof *b);
        tt_scenario s;
        b->status = tt_fieldcheck_run_scenario(d, i, base, &s, NULL, 0);
        if (b->status != TT_OK)
            continue;
        char why[300];
        b->status = tt_uncertainty_begin(run, &s, spreads, samples, seed, why, sizeof why);
        if (b->status == TT_ERR_RANGE || (b->status == TT_ERR_INVALID && run->nominal_status == TT_OK)) {
            /* the plan itself (a spread, the sample count) is wrong: for every run */
            snprintf(err, errlen, "%s", why);
            result = b->status;
            break;
        }
        if (b->status != TT_OK)
            continue;
        /* in steps, so that the budget's cancel callback is heard */
        while (run->done < run->samples && (!budget || tt_budget_poll(budget)))
            tt_uncertainty_step(run, 16);
        if (run->done < run->samples) {
            tt_uncertainty_end(run);
            result = TT_ERR_CANCELLED;
            snprintf(err, errlen, "%s", tt_strerror(result));
            break;
        }
        if (tt_uncertainty_summarise(run, NULL, us) != TT_OK) {
            tt_uncertainty_end(run);
            result = TT_ERR_NO_MEMORY;
            snprintf(err, errlen, "%s", tt_strerror(result));
            break;
        }
        tt_uncertainty_end(run);
        b->n = us->stat[TT_OUT_T_OUTER].n;
        b->failed = us->done - b->n;
        b->q05_outer = us->stat[TT_OUT_T_OUTER].q05;
        b->q95_outer = us->stat[TT_OUT_T_OUTER].q95;
        b->q05_inner = us->stat[TT_OUT_T_INNER].q05;
        b->q95_inner = us->stat[TT_OUT_T_INNER].q95;
        const tt_fieldcheck_run *r = &d->runs[i];
        if (b->n < 2)
            continue;              /* a band needs two values at least: no verdict */
        if (r->has_T_outer) {
            b->inside_outer = fabs(r->T_outer) >= b->q05_outer && fabs(r->T_outer) <= b->q95_outer;
            sum->n_outer++;
            sum->inside_outer += b->inside_outer;
        }
        if (r->has_T_inner) {
            b->inside_inner = fabs(r->T_inner) >= b->q05_inner && fabs(r->T_inner) <= b->q95_inner;
            sum->n_inner++;
            sum->inside_inner += b->inside_inner;
        }
    }
    free(run);
    free(us);
    return result;
}

/* ---- calibration -------------------------------------------------------------- */

/* The fit works on unbounded parameters theta that map onto the allowed
 * ranges: K = e^theta, c = e^theta (c > 0), phi = PHI_MAX / (1 + e^-theta),
 * so no trial step leaves the physical domain. */
#define PHI_MAX (60.0 * M_PI / 180.0)
#define FIT_TOLERANCE 1e-9      /* integrals during the fit: clean FD Jacobian */
#define FIT_FD_STEP 1e-4        /* FD step in theta */

typedef struct {
    const tt_fieldcheck_data *d;
    const tt_scenario *base;
    unsigned params;
    int index[3];               /* theta slot -> 0 K, 1 c, 2 phi */
    size_t np, nres;
    double scale;               /* mean measured |T| */
    tt_budget *budget;          /* the whole fit's allowance */
    tt_status failure;
    char failure_msg[256];
} fit_ctx;

static double clamp_to(const char *key, double v)
{
    const tt_param *p = tt_param_find(key);
    if (!p)
        return v;
    const double span = p->max - p->min;
    const double lo = p->min + 1e-9 * span, hi = p->max - 1e-9 * span;
    return v < lo ? lo : (v > hi ? hi : v);
}

static void apply_theta(const fit_ctx *c, const gsl_vector *theta, tt_scenario *s, double phys[3])
{
    phys[0] = s->soil.shear_modulus;
    phys[1] = s->soil.cohesion;
    phys[2] = s->soil.friction_angle;
    for (size_t k = 0; k < c->np; k++) {
        const double t = gsl_vector_get(theta, k);
        switch (c->index[k]) {
        case 0: phys[0] = clamp_to("soil.shear_modulus", exp(t)); break;
        case 1: phys[1] = clamp_to("soil.cohesion", exp(t)); break;
        default: phys[2] = PHI_MAX / (1.0 + exp(-t)); break;
        }
    }
    s->soil.shear_modulus = phys[0];
    s->soil.cohesion = phys[1];
    s->soil.friction_angle = phys[2];
}

static int fit_residuals(const gsl_vector *theta, void *params, gsl_vector *f)
{
    fit_ctx *c = params;
    if (c->budget->stop != TT_OK)      /* spent or cancelled: no more work */
        return GSL_EDOM;
    tt_scenario base = *c->base;
    double phys[3];
    apply_theta(c, theta, &base, phys);
    base.model.tolerance = FIT_TOLERANCE;
    size_t k = 0;
    for (size_t i = 0; i < c->d->nruns; i++) {
        tt_fieldcheck_prediction p;
        tt_status st = predict_one(c->d, i, &base, c->budget, true, &p);
        if ((st != TT_OK && st != TT_ERR_ACCURACY) || c->budget->stop != TT_OK) {
            c->failure = st;
            snprintf(c->failure_msg, sizeof c->failure_msg, "%s", p.message);
            return GSL_EDOM;
        }
        const tt_fieldcheck_run *run = &c->d->runs[i];
        if (run->has_T_outer)
            gsl_vector_set(f, k++, (p.T_outer - run->T_outer) / c->scale);
        if (run->has_T_inner)
            gsl_vector_set(f, k++, (p.T_inner - run->T_inner) / c->scale);
    }
    return GSL_SUCCESS;
}

static double theta_of(int which, double v)
{
    switch (which) {
    case 0: return log(v);
    case 1: return log(fmax(v, 100.0));          /* start a zero cohesion at 0.1 kPa */
    default: {
        double u = fmin(fmax(v / PHI_MAX, 1e-3), 1.0 - 1e-3);
        return log(u / (1.0 - u));
    }
    }
}

/* d(physical)/d(theta) for the standard errors (delta method) */
static double dphys_dtheta(int which, double theta)
{
    if (which < 2)
        return exp(theta);
    const double sg = 1.0 / (1.0 + exp(-theta));
    return PHI_MAX * sg * (1.0 - sg);
}

static const char *const FIT_NAMES[3] = {"K", "c", "phi"};
static const char *const FIT_KEYS[3] = {"soil.shear_modulus", "soil.cohesion", "soil.friction_angle"};

/* Whether a fitted value sits on the edge of what apply_theta can reach:
 * there the residuals no longer change with the parameter, so its
 * "standard error" is an artefact (zero), not a measure of certainty. */
static int bound_side(int which, double v)
{
    if (which == 2)
        return v < 1e-4 * PHI_MAX ? -1 : (v > (1.0 - 1e-4) * PHI_MAX ? 1 : 0);
    const tt_param *p = tt_param_find(FIT_KEYS[which]);
    if (!p)
        return 0;
    const double span = p->max - p->min, lo = p->min + 1e-9 * span, hi = p->max - 1e-9 * span;
    return v <= lo * (1.0 + 1e-6) + 1e-300 ? -1 : (v >= hi * (1.0 - 1e-6) ? 1 : 0);
}

static void judge(tt_fieldcheck_calibration *cal, const fit_ctx *c, const gsl_matrix *cov)
{
    char *w = cal->warning;
    const size_t wl = sizeof cal->warning;
    size_t used = 0;
    bool bounded = false;
    cal->determined = true;
    w[0] = '\0';
#define ADD(...) do { if (used < wl) used += (size_t)snprintf(w + used, wl - used, __VA_ARGS__); } while (0)
    const bool no_residual = cal->nresiduals <= cal->nparams;
    if (no_residual) {
        cal->determined = false;
        ADD("only %zu measured torque%s for %zu parameter%s: the fit has no redundancy and its "
            "errors are unknown. ", cal->nresiduals, cal->nresiduals == 1 ? "" : "s", cal->nparams,
            cal->nparams == 1 ? "" : "s");
    } else if (cal->nresiduals < cal->nparams + 3) {
        /* the residual variance from one or two residuals: its ± is itself
         * uncertain by a factor of several */
        const size_t dof = cal->nresiduals - cal->nparams;
        ADD("only %zu measured torques for %zu parameter%s (%zu degree%s of freedom): the ± rests on so few "
            "residuals that it says little. ", cal->nresiduals, cal->nparams, cal->nparams == 1 ? "" : "s", dof,
            dof == 1 ? "" : "s");
    }
    if (!(cal->rcond > 1e-7)) {
        cal->determined = false;
        if (isfinite(cal->rcond))
            ADD("the Jacobian is nearly singular (reciprocal condition %.1e): these runs barely "
                "depend on some fitted parameter. ", cal->rcond);
        else
            ADD("the Jacobian is singular: these runs do not depend on some fitted parameter. ");
    }
    for (size_t k = 0; k < c->np; k++) {
        const int which = c->index[k];
        const double v = cal->value[which], se = cal->std_error[which];
        const int side = bound_side(which, v);
        if (side != 0) {
            cal->determined = false;
            cal->at_bound[which] = true;
            cal->std_error[which] = NAN;
            ADD("%s ran to the %s end of its range: not determined. ", FIT_NAMES[which],
                side < 0 ? "lower" : "upper");
            bounded = true;
            continue;
        }
        if (!(se > 0.0)) {
            cal->determined = false;
            cal->std_error[which] = NAN;
            /* without a residual the error is unknown (said above), not zero */
            if (!no_residual)
                ADD("%s does not change the predicted torques of these runs: it is not determined. ",
                    FIT_NAMES[which]);
            continue;
        }
        if (!(se <= 0.5 * fabs(v))) {
            cal->determined = false;
            ADD("%s is not determined (standard error %.3g %% of the value, more than half). ", FIT_NAMES[which],
                isfinite(se) ? 100.0 * se / fabs(v) : INFINITY);
        }
    }
    if (bounded)
        ADD("A value at the end of its range means the model cannot match these runs through it; "
            "check the runs' mode, slips and sinkage, or fit another parameter. ");
    if ((cal->params & TT_FIELDCHECK_FIT_C) && (cal->params & TT_FIELDCHECK_FIT_PHI) && cov) {
        if (fabs(cal->correlation_c_phi) > 0.98) {
            cal->determined = false;
            ADD("c and phi are almost interchangeable here (correlation %.3f): at one load only "
                "c + p tan(phi) is seen; fit one of them or add runs at other loads. ",
                cal->correlation_c_phi);
        }
    }
#undef ADD
    /* drop the trailing blank */
    size_t n = strlen(w);
    if (n && w[n - 1] == ' ')
        w[n - 1] = '\0';
}

tt_status tt_fieldcheck_calibrate(const tt_fieldcheck_data *d, const tt_scenario *base, unsigned params,
                          tt_fieldcheck_calibration *cal, tt_scenario *fitted, char *err, size_t errlen)
{
    return tt_fieldcheck_calibrate_with(d, base, params, NULL, cal, fitted, err, errlen);
}

/* The fit ran out of budget or was cancelled: say so (the GSL status it
 * caused is only the symptom). */
static tt_status fit_stopped(const fit_ctx *c, char *err, size_t errlen)
{
    if (c->budget->stop == TT_ERR_CANCELLED)
        return fail(err, errlen, TT_ERR_CANCELLED, 0, "the fit was cancelled");
    return fail(err, errlen, TT_ERR_BUDGET, 0, "the fit did not finish within its work budget "
                "(%zu evaluations of the shear integrals): fit fewer runs or fewer parameters",
                c->budget->limit);
}

tt_status tt_fieldcheck_calibrate_with(const tt_fieldcheck_data *d, const tt_scenario *base, unsigned params,
                               tt_budget *budget, tt_fieldcheck_calibration *cal, tt_scenario *fitted,
                               char *err, size_t errlen)
{
    memset(cal, 0, sizeof *cal);
    tt_status_guard_gsl();
    tt_budget own;
    if (!budget) {
        tt_budget_init(&own, TT_BUDGET_FIT, NULL, NULL);
        budget = &own;
    }
    fit_ctx c = {.d = d, .base = base, .params = params, .budget = budget};
    if (params & TT_FIELDCHECK_FIT_K) c.index[c.np++] = 0;
    if (params & TT_FIELDCHECK_FIT_C) c.index[c.np++] = 1;
    if (params & TT_FIELDCHECK_FIT_PHI) c.index[c.np++] = 2;
    double sumT = 0.0;
    for (size_t i = 0; i < d->nruns; i++) {
        if (d->runs[i].has_T_outer) { c.nres++; sumT += d->runs[i].T_outer; }
        if (d->runs[i].has_T_inner) { c.nres++; sumT += d->runs[i].T_inner; }
    }
    cal->params = params;
    cal->nparams = c.np;
    cal->nresiduals = c.nres;
    if (c.np == 0)
        return fail(err, errlen, TT_ERR_INVALID, 0, "nothing to fit: choose K, c or phi");
    if (c.nres < c.np)
        return fail(err, errlen, TT_ERR_INVALID, 0,
                    "fewer measured torques than parameters to fit: the data cannot determine them");
    c.scale = sumT / (double)c.nres;
    cal->initial[0] = base->soil.shear_modulus;
    cal->initial[1] = base->soil.cohesion;
    cal->initial[2] = base->soil.friction_angle;
    memcpy(cal->value, cal->initial, sizeof cal->value);

    /* every run must be computable at the start */
    for (size_t i = 0; i < d->nruns; i++) {
        tt_scenario s;
        char why[256];
        if (tt_fieldcheck_run_scenario(d, i, base, &s, why, sizeof why) != TT_OK)
            return fail(err, errlen, TT_ERR_INVALID, 0, "%s", why);
    }

    gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
    fp.h_df = FIT_FD_STEP;
    gsl_multifit_nlinear_fdf fdf = {.f = fit_residuals, .df = NULL, .fvv = NULL,
                                    .n = c.nres, .p = c.np, .params = &c};
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, c.nres, c.np);
    gsl_vector *theta = gsl_vector_alloc(c.np);
    gsl_matrix *cov = gsl_matrix_alloc(c.np, c.np);
    tt_status result = TT_OK;
    if (!w || !theta || !cov) {
        result = fail(err, errlen, TT_ERR_NO_MEMORY, 0, "out of memory");
        goto done;
    }
    for (size_t k = 0; k < c.np; k++)
        gsl_vector_set(theta, k, theta_of(c.index[k], cal->initial[c.index[k]]));

    if (gsl_multifit_nlinear_init(theta, &fdf, w) != GSL_SUCCESS) {
        result = budget->stop != TT_OK ? fit_stopped(&c, err, errlen)
               : fail(err, errlen, TT_ERR_NO_SOLUTION, 0, "the model fails at the start: %s",
                      c.failure_msg);
        goto done;
    }
    double chisq0;
    gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chisq0);
    cal->rms_before = c.scale * sqrt(chisq0 / (double)c.nres);
    int info = 0;
    int st = gsl_multifit_nlinear_driver(100, 1e-8, 1e-8, 1e-10, NULL, NULL, &info, w);
    cal->iterations = gsl_multifit_nlinear_niter(w);
    if (budget->stop != TT_OK) {
        result = fit_stopped(&c, err, errlen);
        goto done;
    }
    if (st != GSL_SUCCESS && st != GSL_EMAXITER && st != GSL_ENOPROG) {
        result = fail(err, errlen, TT_ERR_NO_SOLUTION, 0, "the fit failed: %s %s", gsl_strerror(st),
                      c.failure_msg);
        goto done;
    }
    const gsl_vector *th = gsl_multifit_nlinear_position(w);
    const gsl_vector *res = gsl_multifit_nlinear_residual(w);
    double chisq;
    gsl_blas_ddot(res, res, &chisq);
    cal->rms_after = c.scale * sqrt(chisq / (double)c.nres);
    gsl_multifit_nlinear_rcond(&cal->rcond, w);
    gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
    /* covariance of theta scaled by the residual variance (n - p dof) */
    const double dof = (double)c.nres - (double)c.np;
    const double s2 = dof > 0 ? chisq / dof : NAN;
    tt_scenario out = *base;
    double phys[3];
    apply_theta(&c, th, &out, phys);
    memcpy(cal->value, phys, sizeof phys);
    for (size_t k = 0; k < c.np; k++) {
        const int which = c.index[k];
        const double var = gsl_matrix_get(cov, k, k) * s2;
        cal->std_error[which] = fabs(dphys_dtheta(which, gsl_vector_get(th, k))) * sqrt(var);
    }
    if ((params & TT_FIELDCHECK_FIT_C) && (params & TT_FIELDCHECK_FIT_PHI)) {
        size_t kc = 0, kp = 0;
        for (size_t k = 0; k < c.np; k++) {
            if (c.index[k] == 1) kc = k;
            if (c.index[k] == 2) kp = k;
        }
        const double den = sqrt(gsl_matrix_get(cov, kc, kc) * gsl_matrix_get(cov, kp, kp));
        cal->correlation_c_phi = den > 0 ? gsl_matrix_get(cov, kc, kp) / den : 1.0;
    }
    judge(cal, &c, cov);
    if (fitted)
        *fitted = out;
done:
    gsl_matrix_free(cov);
    gsl_vector_free(theta);
    gsl_multifit_nlinear_free(w);
    return result;
}
