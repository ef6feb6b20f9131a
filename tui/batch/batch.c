/* batch.c — batch mode: --set, --sweep, point evaluation and the run
 * loop. The formats themselves are in batch_write.c. */
#include "batch.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sysexits.h>
#include <time.h>
#include <unistd.h>

#include "budget.h"

#include "batch_write.h"
#include "study.h"

/* "4.14 kPa", "0.45": v (SI) in p's display unit. */
static void value_text(const tt_param *p, double v, char *buf, size_t len)
{
    char num[64];
    tt_param_format_number(p, v, num, sizeof num);
    snprintf(buf, len, "%s%s%s", num, p->unit && *p->unit ? " " : "", p->unit ? p->unit : "");
}

/* ---- --set --------------------------------------------------------------- */

/* Row of p in the key table (for job->set_by_user). */
static size_t param_row(const tt_param *p)
{
    size_t n;
    const tt_param *table = tt_param_table(&n);
    return (size_t)(p - table);
}

/* Split "KEY=VALUE" into key (copied into buf) and value. */
static bool split_assignment(const char *text, char *key, size_t keylen, const char **value)
{
    const char *eq = strchr(text, '=');
    if (!eq || eq == text || (size_t)(eq - text) >= keylen)
        return false;
    memcpy(key, text, (size_t)(eq - text));
    key[eq - text] = '\0';
    *value = eq + 1;
    return true;
}

int batch_apply_set(batch_job *job, const char *assignment, char *err, size_t errlen)
{
    char key[96];
    const char *value;
    if (!split_assignment(assignment, key, sizeof key, &value)) {
        snprintf(err, errlen, "--set '%s': expected KEY=VALUE, e.g. --set soil.cohesion=4.14kPa", assignment);
        return EX_USAGE;
    }
    const tt_param *p = tt_param_find(key);
    if (!p) {
        snprintf(err, errlen, "--set %s: unknown key '%s' (trackturn(1) lists the keys, e.g. soil.cohesion)",
                 assignment, key);
        return EX_USAGE;
    }
    char why[320];
    tt_status st = tt_param_assign(&job->base, p, value, why, sizeof why);
    if (st != TT_OK) {
        /* Range messages name the range already; parse errors get it added. */
        char range[160] = "";
        if (st != TT_ERR_RANGE)
            tt_param_range_text(p, range, sizeof range);
        snprintf(err, errlen, "--set %s: %s%s%s", assignment, why, *range ? "; allowed " : "", range);
        return EX_DATAERR;
    }
    size_t row = param_row(p);
    if (row < BATCH_MAX_KEYS)
        job->set_by_user[row] = true;
    return 0;
}

bool batch_unit_note(const char *option, const char *assignment, char *buf, size_t len)
{
    char key[96], value[128];
    const char *v;
    if (len)
        buf[0] = '\0';
    if (!split_assignment(assignment, key, sizeof key, &v))
        return false;
    const tt_param *p = tt_param_find(key);
    if (!p)
        return false;
    /* --uncertain's ",uniform" is not part of the number */
    const char *comma = strcmp(option, "--uncertain") == 0 ? strrchr(v, ',') : NULL;
    snprintf(value, sizeof value, "%.*s", (int)(comma ? (size_t)(comma - v) : strlen(v)), v);
    char note[320];
    if (!tt_units_bare_number_note(p->quantity, p->unit, value, note, sizeof note))
        return false;
    snprintf(buf, len, "%s %s: note: %s", option, assignment, note);
    return true;
}

/* ---- --uncertain ---------------------------------------------------------- */

int batch_apply_uncertain(batch_job *job, const char *assignment, char *err, size_t errlen)
{
    char key[96];
    const char *value;
    if (!split_assignment(assignment, key, sizeof key, &value)) {
        snprintf(err, errlen, "--uncertain '%s': expected KEY=SD, e.g. --uncertain soil.cohesion=0.5kPa", assignment);
        return EX_USAGE;
    }
    const tt_param *p = tt_param_find(key);
    if (!p) {
        snprintf(err, errlen, "--uncertain %s: unknown key '%s' (trackturn(1) lists the keys, e.g. soil.cohesion)",
                 assignment, key);
        return EX_USAGE;
    }
    char why[320];
    if (tt_spread_assign(&job->spreads, p, value, why, sizeof why) != TT_OK) {
        snprintf(err, errlen, "--uncertain %s: %s", assignment, why);
        return EX_DATAERR;
    }
    return 0;
}

/* ---- --sweep ------------------------------------------------------------- */

static double round15(double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.15g", v);
    return strtod(buf, NULL);
}

double batch_sweep_value(const batch_sweep *sw, size_t i)
{
    if (sw->count > 1 && i == sw->count - 1 && fabs(sw->start + (double)i * sw->step - sw->stop) <= 1e-9 * fabs(sw->step))
        return sw->stop;   /* the end the user typed, not a rounding of it */
    double v = round15(sw->start + (double)i * sw->step);
    /* 0.1 - 2*0.05 is 1e-17, not 0 */
    if (fabs(v) < 1e-12 * fmax(fabs(sw->start), fabs(sw->stop)))
        v = 0.0;
    return v;
}

static const char *const sweep_part_names[3] = { "START", "STOP", "STEP" };

/* Say how the parts written without a unit were read (sw->note): in
 * `unit`, the one written on the others (NULL: none or several were
 * written, so SI). A bare 0 is 0 in every unit and is not mentioned. */
static void sweep_unit_notes(batch_sweep *sw, const char *arg, char parts[3][64], const bool bare[3], const char *unit,
                             const double v[3])
{
    const tt_param *p = sw->param;
    bool said[3], any = false;
    for (int k = 0; k < 3; k++)
        any |= said[k] = bare[k] && v[k] != 0.0;
    if (!any)
        return;
    if (unit) {
        char which[40] = "", given[40] = "", shown[3][80];
        for (int k = 0; k < 3; k++) {
            value_text(p, v[k], shown[k], sizeof shown[k]);
            if (bare[k] && !said[k])
                continue;
            char *to = said[k] ? which : given;
            size_t used = strlen(to);
            snprintf(to + used, sizeof which - used, "%s%s", used ? " and " : "", sweep_part_names[k]);
        }
        snprintf(sw->note[sw->nnotes++], sizeof sw->note[0], "--sweep %s: note: %s %s no unit: read in %s, the unit "
                 "of %s (%s to %s in steps of %s)", arg, which, strstr(which, " and ") ? "have" : "has", unit, given,
                 shown[0], shown[1], shown[2]);
        return;
    }
    char hint[320];
    if (bare[0] && bare[1] && bare[2]) {   /* one note for the three, with the spelling that reads as meant */
        char typed[200];
        snprintf(typed, sizeof typed, "%s:%s:%s", parts[0], parts[1], parts[2]);
        if (!tt_units_no_unit_hint(p->quantity, p->unit, typed, hint, sizeof hint))
            return;
        char si[3][64];
        for (int k = 0; k < 3; k++)
            tt_units_format(si[k], sizeof si[k], p->quantity, v[k], NULL, 6);
        snprintf(sw->note[sw->nnotes++], sizeof sw->note[0], "--sweep %s: note: %s to %s in steps of %s (%s)", arg,
                 si[0], si[1], si[2], hint);
        return;
    }
    for (int k = 0; k < 3; k++)   /* next to two different units: each bare part on its own */
        if (said[k] && tt_units_bare_number_note(p->quantity, p->unit, parts[k], hint, sizeof hint))
            snprintf(sw->note[sw->nnotes++], sizeof sw->note[0], "--sweep %s: note: %s %s", arg, sweep_part_names[k],
                     hint);
}

int batch_sweep_parse(const char *arg, batch_sweep *sw, char *err, size_t errlen)
{
    static const char form[] = "expected KEY=START:STOP:STEP, e.g. --sweep turn.slip_outer=0.05:0.95:0.05";
    memset(sw, 0, sizeof *sw);
    char key[96];
    const char *range;
    if (!split_assignment(arg, key, sizeof key, &range)) {
        snprintf(err, errlen, "--sweep '%s': %s", arg, form);
        return EX_USAGE;
    }
    const tt_param *p = tt_param_find(key);
    if (!p) {
        snprintf(err, errlen, "--sweep %s: unknown key '%s' (trackturn(1) lists the keys)", arg, key);
        return EX_USAGE;
    }
    if (p->quantity == TT_Q_CHOICE) {
        char allowed[200];
        tt_param_range_text(p, allowed, sizeof allowed);
        snprintf(err, errlen, "--sweep %s: %s is a choice (%s), not a number; run once per choice with --set",
                 arg, key, allowed);
        return EX_USAGE;
    }
    /* Three fields separated by ':' */
    char parts[3][64];
    const char *at = range;
    for (int k = 0; k < 3; k++) {
        size_t n = strcspn(at, ":");
        if (n == 0 || n >= sizeof parts[k] || (k < 2 && at[n] != ':') || (k == 2 && at[n] != '\0')) {
            snprintf(err, errlen, "--sweep '%s': %s", arg, form);
            return EX_USAGE;
        }
        memcpy(parts[k], at, n);
        parts[k][n] = '\0';
        at += n + 1;
    }
    const char *const *names = sweep_part_names;
    /* "2:8:2kPa" reads as one writes "2 to 8 kPa in steps of 2 kPa": the
     * parts without a unit take the one unit written on the others. With
     * two different units written, a bare part stays SI (and is said). */
    char written[3][64];
    const char *unit = "";
    bool bare[3], mixed = false;
    for (int k = 0; k < 3; k++) {
        bare[k] = tt_units_written(parts[k], written[k], sizeof written[k]) && !written[k][0];
        if (written[k][0] && !unit[0])
            unit = written[k];
        else if (written[k][0] && strcmp(written[k], unit) != 0)
            mixed = true;
    }
    const bool infer = unit[0] && !mixed && (bare[0] || bare[1] || bare[2]);
    double v[3];
    for (int k = 0; k < 3; k++) {
        char text[2 * 64 + 8], why[256];
        snprintf(text, sizeof text, "%.63s%.63s", parts[k], infer && bare[k] ? unit : "");
        if (tt_units_parse(p->quantity, text, &v[k], why, sizeof why) != TT_OK) {
            char allowed[160];
            tt_param_range_text(p, allowed, sizeof allowed);
            snprintf(err, errlen, "--sweep %s: %s '%s' of %s: %s; allowed %s", arg, names[k], parts[k], key, why,
                     allowed);
            return EX_DATAERR;
        }
    }
    sw->param = p;
    sw->start = v[0];
    sw->stop = v[1];
    sw->step = v[2];
    sweep_unit_notes(sw, arg, parts, bare, infer ? unit : NULL, v);
    double span = v[1] - v[0];
    if (span == 0.0 && v[2] != 0.0) {   /* one point; a zero step is refused even then */
        sw->count = 1;
        return 0;
    }
    if (v[2] == 0.0 || (span > 0) != (v[2] > 0)) {
        snprintf(err, errlen, "--sweep %s: STEP '%s' must be non-zero and go from START '%s' towards STOP '%s'",
                 arg, parts[2], parts[0], parts[1]);
        return EX_USAGE;
    }
    /* The tolerance lets 0.05:0.95:0.05 end on 0.95 despite rounding. */
    double n = floor(span / v[2] + 1e-9) + 1.0;
    if (!(n <= (double)BATCH_MAX_POINTS)) {
        snprintf(err, errlen, "--sweep %s: %.0f points; at most %d", arg, n, BATCH_MAX_POINTS);
        return EX_USAGE;
    }
    sw->count = (size_t)n;
    if (sw->count == 1 && sw->nnotes < BATCH_SWEEP_NOTES) {
        char gap[80], shown[3][80];
        value_text(p, fabs(span), gap, sizeof gap);
        for (int k = 0; k < 3; k++)
            value_text(p, v[k], shown[k], sizeof shown[k]);
        snprintf(sw->note[sw->nnotes++], sizeof sw->note[0], "--sweep %s: note: STEP %s is larger than STOP - START "
                 "(%s): the sweep has one point, START = %s", arg, shown[2], gap, shown[0]);
    }
    return 0;
}

/* ---- points -------------------------------------------------------------- */

bool batch_stop_requested(void *flag)
{
    return flag && *(const volatile sig_atomic_t *)flag != 0;
}

/* idx[k] is the index into sweep k. The point's patch integrals start from
 * the boxes the last point left in memory (docs/model.md §8), so a row
 * agrees with the same point computed alone to within its stated errors. */
static void eval_point(const batch_job *job, const size_t *idx, tt_equilibrium_memory *memory,
                       batch_point *pt)
{
    pt->scenario = job->base;
    pt->kind = BATCH_POINT_OK;
    pt->nissues = 0;
    pt->message[0] = '\0';
    for (size_t k = 0; k < job->nsweeps; k++) {
        const batch_sweep *sw = &job->sweeps[k];
        double v = batch_sweep_value(sw, idx[k]);
        pt->swept[k] = v;
        char why[256];
        if (tt_param_check(sw->param, v, why, sizeof why) != TT_OK) {
            if (pt->nissues < BATCH_MAX_ISSUES) {
                tt_issue *is = &pt->issues[pt->nissues];
                is->param = sw->param;
                is->value = v;
                snprintf(is->message, sizeof is->message, "%s", why);
            }
            pt->nissues++;
            continue;
        }
        tt_param_set(&pt->scenario, sw->param, v);
    }
    if (pt->nissues == 0)
        pt->nissues = tt_scenario_validate(&pt->scenario, pt->issues, BATCH_MAX_ISSUES);
    if (pt->nissues > 0) {
        pt->kind = BATCH_POINT_INVALID;
        pt->status = TT_ERR_INVALID;
        return;
    }
    tt_budget budget;   /* a point's budget, cancelled by job->stop */
    tt_budget_init(&budget, TT_BUDGET_POINT, job->stop ? batch_stop_requested : NULL, (void *)job->stop);
    pt->status = tt_evaluate_reusing(&pt->scenario, NULL, &budget, memory, &pt->result);
    if (pt->status == TT_OK || pt->status == TT_ERR_ACCURACY || pt->status == TT_ERR_CANCELLED)
        return;
    if (pt->status == TT_ERR_NO_SOLUTION) {   /* the result says why (E4) */
        pt->kind = BATCH_POINT_NO_TURN;
        snprintf(pt->message, sizeof pt->message, "the vehicle cannot turn here: %s", pt->result.message);
        return;
    }
    if (pt->status == TT_ERR_BUDGET) {        /* every solve has a budget: say it was spent */
        pt->kind = BATCH_POINT_NO_TURN;
        snprintf(pt->message, sizeof pt->message, "no result: %s", pt->result.message[0] ? pt->result.message
                 : tt_strerror(pt->status));
        return;
    }
    pt->kind = BATCH_POINT_FAILED;     /* a spent budget, a sinkage that overflows: the reason */
    snprintf(pt->message, sizeof pt->message, "the model failed: %s",
             pt->result.message[0] ? pt->result.message : tt_strerror(pt->status));
}

/* "point 3 (turn.slip_outer = 0.15, turn.sinkage = 8 cm)" */
static void describe_point(const batch_job *job, const batch_point *pt, char *buf, size_t len)
{
    int used = snprintf(buf, len, "point %zu", pt->index + 1);
    for (size_t k = 0; k < job->nsweeps && used >= 0 && (size_t)used < len; k++) {
        const tt_param *p = job->sweeps[k].param;
        char shown[80];
        value_text(p, pt->swept[k], shown, sizeof shown);
        used += snprintf(buf + used, len - (size_t)used, "%s%s = %s", k ? ", " : " (", p->key, shown);
    }
    if (job->nsweeps > 0 && used >= 0 && (size_t)used < len)
        snprintf(buf + used, len - (size_t)used, ")");
}

static void report_point(const batch_job *job, const batch_point *pt, FILE *err)
{
    char where[320];
    describe_point(job, pt, where, sizeof where);
    if (pt->kind == BATCH_POINT_INVALID) {
        size_t kept = pt->nissues < BATCH_MAX_ISSUES ? pt->nissues : BATCH_MAX_ISSUES;
        for (size_t i = 0; i < kept; i++)
            fprintf(err, "trackturn: %s: invalid: %s\n", where, pt->issues[i].message);
        if (pt->nissues > kept)
            fprintf(err, "trackturn: %s: and %zu more problems\n", where, pt->nissues - kept);
    } else if (pt->kind == BATCH_POINT_NO_TURN || pt->kind == BATCH_POINT_FAILED) {
        fprintf(err, "trackturn: %s: %s\n", where, pt->message);
    } else if (pt->status == TT_ERR_ACCURACY && pt->result.message[0]) {
        /* why, in the model's words (E4: the equilibrium's own integrals fell
         * short, while the reported ones may look within the tolerance) */
        fprintf(err, "trackturn: %s: warning: %s (reported integrals: %.3g relative error, "
                "model.tolerance = %g)\n", where, pt->result.message, pt->result.max_relative_error,
                pt->scenario.model.tolerance);
    } else if (pt->status == TT_ERR_ACCURACY) {
        fprintf(err, "trackturn: %s: warning: the integrals reached only %.2g relative error "
                "(model.tolerance = %g)\n", where, pt->result.max_relative_error, pt->scenario.model.tolerance);
    }
    bool inner;
    const double turns = tt_result_path_turns(&pt->result, &inner);
    if (pt->kind == BATCH_POINT_OK && turns >= TT_PATCH_TURNS_WEAK)
        fprintf(err, "trackturn: %s: warning: the %s belt is nearly still: its ground path turns %.1f "
                "times over the patch, and there the stated errors may be too small (docs/model.md §9)\n",
                where, inner ? "inner" : "outer", turns);
}

/* ---- the run ------------------------------------------------------------- */

static size_t total_points(const batch_job *job)
{
    size_t total = 1;
    for (size_t k = 0; k < job->nsweeps; k++) {
        if (job->sweeps[k].count == 0 || total > BATCH_MAX_POINTS / job->sweeps[k].count)
            return 0;
        total *= job->sweeps[k].count;
    }
    return total;
}

int batch_check(const batch_job *job, FILE *err)
{
    /* A base scenario that is invalid with no sweep to change it is one
     * error with every problem listed, not a row of blanks. */
    if (job->nsweeps == 0) {
        tt_issue issues[16];
        size_t n = tt_scenario_validate(&job->base, issues, 16);
        if (n > 0) {
            for (size_t i = 0; i < n && i < 16; i++)
                fprintf(err, "trackturn: invalid scenario: %s\n", issues[i].message);
            if (n > 16)
                fprintf(err, "trackturn: and %zu more problems\n", n - 16);
            return EX_DATAERR;
        }
    }
    if (total_points(job) == 0) {
        fprintf(err, "trackturn: the sweeps make more than %d points\n", BATCH_MAX_POINTS);
        return EX_USAGE;
    }
    return 0;
}

bool batch_is_study(const batch_job *job)
{
    return job->nsweeps == 0 && (job->sensitivity || tt_spread_count(&job->spreads) > 0);
}

/* ---- progress on a terminal ------------------------------------------------------- */

#define PROGRESS_AFTER_S 2.0    /* shown once a run has taken this long */
#define PROGRESS_EVERY_S 0.25

typedef struct {
    FILE *err;
    bool tty, shown;
    size_t total;
    double t0, last;
} progress;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void progress_start(progress *p, const batch_job *job, FILE *err, size_t total)
{
    p->err = err;
    p->tty = job->progress;
    p->shown = false;
    p->total = total;
    p->t0 = p->last = now_s();
}

static void progress_show(progress *p, size_t done)
{
    if (!p->tty || done >= p->total)
        return;
    const double t = now_s();
    if (t - p->t0 < PROGRESS_AFTER_S || t - p->last < PROGRESS_EVERY_S)
        return;
    p->last = t;
    p->shown = true;
    const double left = (t - p->t0) * (double)(p->total - done) / (double)done;
    fprintf(p->err, "\rtrackturn: point %zu of %zu (%.0f %%), about %.0f s left; Ctrl-C stops and keeps "
            "what is done ", done, p->total, 100.0 * (double)done / (double)p->total, left);
    fflush(p->err);
}

static void progress_end(progress *p)
{
    if (p->shown) {   /* wipe the line: what follows starts clean */
        fprintf(p->err, "\r%*s\r", 100, "");
        fflush(p->err);
    }
}

int batch_run(const batch_job *job, FILE *out, FILE *err)
{
    int checked = batch_check(job, err);
    if (checked != 0)
        return checked;
    if (batch_is_study(job))
        return study_run(job, out, err);
    size_t total = total_points(job);

    locale_t c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    locale_t previous = c_locale ? uselocale(c_locale) : (locale_t)0;

    batch_writer w = { .out = out, .job = job,
                       .predicted = job->base.model.kinematics == TT_KIN_PREDICTED, .ascii = job->ascii,
                       .loads = batch_loads_in_play(job) };
    batch_write_begin(&w);
    batch_point *pt = malloc(sizeof *pt);
    int rc = 0;
    if (!pt) {
        fprintf(err, "trackturn: out of memory\n");
        rc = EX_OSERR;
    }
    size_t idx[CLI_MAX_SWEEPS] = { 0 };
    tt_equilibrium_memory memory;     /* without memory for it, each point afresh */
    tt_equilibrium_memory_init(&memory);
    progress prog;
    progress_start(&prog, job, err, total);
    size_t done = 0;
    for (size_t i = 0; pt && i < total; i++) {
        if (job->stop && *job->stop)
            break;
        /* row-major: the last sweep varies fastest, the first is outermost */
        size_t rest = i;
        for (size_t k = job->nsweeps; k-- > 0;) {
            idx[k] = rest % job->sweeps[k].count;
            rest /= job->sweeps[k].count;
        }
        memset(pt, 0, sizeof *pt);
        pt->index = i;
        eval_point(job, idx, job->nsweeps > 0 ? &memory : NULL, pt);   /* one point: as alone */
        if (pt->status == TT_ERR_CANCELLED)
            break;                       /* stopped in the middle of it: not written */
        if (pt->kind == BATCH_POINT_NO_TURN && job->nsweeps == 0) {
            /* one operating point and no steady turn: say it plainly */
            fprintf(err, "trackturn: %s\n", pt->message);
            rc = EX_DATAERR;
        } else {
            report_point(job, pt, err);
        }
        if (pt->kind == BATCH_POINT_INVALID && rc == 0)
            rc = EX_DATAERR;
        if (pt->kind == BATCH_POINT_FAILED)
            rc = EX_SOFTWARE;
        batch_write_point(&w, pt);
        done++;
        progress_show(&prog, done);
    }
    progress_end(&prog);
    tt_equilibrium_memory_free(&memory);
    const bool interrupted = pt && done < total && job->stop && *job->stop;
    free(pt);
    w.interrupted = interrupted;
    w.planned = total;
    batch_write_end(&w);
    if (interrupted) {
        fprintf(err, "trackturn: interrupted after %zu of %zu points; the output holds those %zu\n", done, total,
                done);
        rc = BATCH_INTERRUPTED;
    }

    if (c_locale) {
        uselocale(previous);
        freelocale(c_locale);
    }
    return rc;
}
