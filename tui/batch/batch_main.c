/* batch_main.c — one batch run from the parsed command line
 * (batch.h batch_main): the preset or the default scenario, every --set
 * and --sweep, then a table, CSV, JSON, a field check or a figure, to -o
 * FILE (written atomically) or standard output. Exit statuses follow
 * sysexits.h. */
#include "batch.h"
#include "batch_write.h"
#include "exits.h"
#include "explain.h"
#include "textout.h"

#include <errno.h>
#include <signal.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sysexits.h>
#include <unistd.h>

#include "export.h"
#include "fieldcheck.h"
#include "fieldcheck_report.h"
#include "figure.h"
#include "model.h"
#include "outfile.h"
#include "paths.h"
#include "preset.h"
#include "scenario.h"

/* Points per curve of an exported figure: the figure module's maximum,
 * so a slide shows smooth curves. */
#define EXPORT_POINTS FIGURE_MAX_POINTS

/* The title of the built-in scenario (no preset, or the name "default"). */
#define BATCH_DEFAULT_SCENARIO_NAME "built-in default scenario (4LZ-4.0-class combine, brake turn, wet paddy clay loam)"

/* Messages for the user: stderr through textout, so that a file name or
 * a value with escape sequences in it is shown, not obeyed. */
static FILE *msg;

static void say(const char *text)
{
    fprintf(msg, "trackturn: %s\n", text);
}

/* ---- presets ---------------------------------------------------------------- */

typedef struct {
    tt_preset preset;
    char path[PATH_MAX];
} loaded_preset;

/* Load the preset named ref into lp ("default": the built-in scenario, as
 * the calculator's :load takes it; lp->path is then empty). Returns 0,
 * EX_NOINPUT (cannot be found or read) or EX_DATAERR (found but not valid). */
static int load_preset(const char *ref, loaded_preset *lp)
{
    char err[600];
    if (strcmp(ref, TT_PRESET_DEFAULT) == 0) {
        memset(lp, 0, sizeof *lp);
        tt_scenario_default(&lp->preset.scenario);
        char file[PATH_MAX];
        if (paths_resolve_preset(ref, file, sizeof file, err, sizeof err) == TT_OK)
            fprintf(msg, "trackturn: note: '%s' is the built-in scenario; the preset file %s is loaded by its path\n",
                    ref, file);
        return 0;
    }
    if (paths_resolve_preset(ref, lp->path, sizeof lp->path, err, sizeof err) != TT_OK) {
        say(err);
        return exits_of_status(TT_ERR_IO, EXITS_READING);
    }
    if (paths_preset_shadows(ref))
        fprintf(msg, "trackturn: %s: a user preset (%s) that shadows the shipped preset of that name; "
                "%s%s loads the shipped one\n", ref, lp->path, TT_PRESET_SHIPPED_PREFIX, ref);
    tt_preset_errors errors;
    memset(&errors, 0, sizeof errors);
    tt_status st = tt_preset_load(lp->path, &lp->preset, &errors);
    if (st == TT_OK) {
        /* omitted keys take the built-in default (docs/presets.md), and we say which */
        char defaulted[1024];
        if (tt_preset_defaulted_text(&lp->preset, defaulted, sizeof defaulted) > 0 && defaulted[0])
            fprintf(msg, "trackturn: %s: not in the file, built-in default used for: %s\n",
                    lp->path, defaulted);
        char note[400];
        for (size_t i = 0; tt_preset_bare_note(&lp->preset, i, note, sizeof note); i++)
            fprintf(msg, "trackturn: %s: %s\n", lp->path, note);
        return 0;
    }
    size_t kept = errors.count < TT_PRESET_MAX_ERRORS ? errors.count : TT_PRESET_MAX_ERRORS;
    for (size_t i = 0; i < kept; i++)
        say(errors.message[i]);
    if (errors.count > kept)
        fprintf(msg, "trackturn: %s: and %zu more errors\n", lp->path, errors.count - kept);
    if (kept == 0)
        fprintf(msg, "trackturn: %s: %s\n", lp->path, tt_strerror(st));
    return exits_of_status(st, EXITS_READING);
}

/* ---- batch ------------------------------------------------------------------ */


/* The field-check figure (E6): the runs of FILE predicted with the base
 * scenario, against their measured torques, with the 1:1 line. */
static tt_status build_field_figure(const char *csv, const tt_scenario *base, figure *fig, int *rc)
{
    tt_fieldcheck_data d;
    char err[600];
    tt_status st = tt_fieldcheck_load(csv, &d, err, sizeof err);
    if (st != TT_OK) {
        say(err);
        *rc = exits_of_status(st, EXITS_READING);
        return st;
    }
    tt_fieldcheck_prediction *pred = calloc(d.nruns ? d.nruns : 1, sizeof *pred);
    if (!pred) {
        tt_fieldcheck_free(&d);
        say("out of memory");
        *rc = EX_OSERR;
        return TT_ERR_NO_MEMORY;
    }
    tt_fieldcheck_summary sum;
    tt_fieldcheck_predict(&d, base, pred, &sum);
    for (size_t i = 0; i < d.nruns; i++)   /* the plot leaves such runs out; say so */
        if (pred[i].status != TT_OK && pred[i].status != TT_ERR_ACCURACY)
            fprintf(msg, "trackturn: %s: %s: not plotted: %s\n", csv, d.runs[i].label, pred[i].message);
    st = figure_build_fieldcheck(&d, pred, &sum, fig);
    if (st != TT_OK) {
        fprintf(msg, "trackturn: --plot field: no run of %s has a measured torque that could be predicted\n", csv);
        *rc = EX_DATAERR;
    }
    free(pred);
    tt_fieldcheck_free(&d);
    return st;
}

static int run_plot(const cli_options *o, const batch_job *job)
{
    char err[1024] = "";
    if (!export_format_of(o->output, NULL, err, sizeof err)) {
        fprintf(msg, "trackturn: -o %s\n", err);
        return EX_USAGE;
    }
    if (o->plot_note[0])
        fprintf(msg, "trackturn: --plot: note: %s\n", o->plot_note);
    tt_issue issues[16];
    size_t n = tt_scenario_validate(&job->base, issues, 16);
    if (n > 0) {
        for (size_t i = 0; i < n && i < 16; i++)
            fprintf(msg, "trackturn: invalid scenario: %s\n", issues[i].message);
        return EX_DATAERR;
    }
    figure *fig = malloc(sizeof *fig);
    if (!fig) {
        say("out of memory");
        return EX_OSERR;
    }
    tt_result cur;
    tt_status st = TT_OK;
    if (o->plot_kind == FIGURE_FIELD) {
        int rc = 0;
        st = build_field_figure(o->field_check, &job->base, fig, &rc);
        if (st != TT_OK) {
            free(fig);
            return rc;
        }
    }
    /* INT/TERM/HUP stop the work (job->stop): nothing is written then */
    tt_budget point, whole;
    tt_budget_init(&point, TT_BUDGET_POINT, batch_stop_requested, (void *)job->stop);
    tt_budget_init(&whole, TT_BUDGET_UNLIMITED, batch_stop_requested, (void *)job->stop);
    tt_status est = tt_evaluate_with(&job->base, NULL, &point, &cur);
    if (est != TT_ERR_CANCELLED && o->plot_kind != FIGURE_FIELD) {
        if (est == TT_ERR_NO_SOLUTION) {
            fprintf(msg, "trackturn: the vehicle cannot turn here: %s\n", cur.message);
            free(fig);
            return EX_DATAERR;
        }
        if (o->plot_kind != FIGURE_TOP)
            st = figure_build_budgeted(o->plot_kind, &job->base, &cur, &o->plot_opts, EXPORT_POINTS, &whole, fig);
    }
    if (est == TT_ERR_CANCELLED || st == TT_ERR_CANCELLED || batch_stop_requested((void *)job->stop)) {
        fprintf(msg, "trackturn: --plot interrupted; nothing written\n");
        free(fig);
        return BATCH_INTERRUPTED;
    }
    if (st != TT_OK) {
        fprintf(msg, "trackturn: --plot %s: cannot compute the figure: %s\n",
                figure_kind_name(o->plot_kind), tt_strerror(st));
        free(fig);
        return exits_of_status(st, EXITS_READING);
    }
    export_plot plot = { .scenario = &job->base, .scenario_name = job->scenario_name, .result = &cur,
                         .fig = o->plot_kind == FIGURE_TOP ? NULL : fig };
    st = export_write(o->output, &plot, err, sizeof err);
    free(fig);
    if (st != TT_OK) {
        say(err);
        return exits_of_status(st, EXITS_WRITING);
    }
    return 0;
}

/* --baseline PRESET: that preset's results, evaluated once, beside every
 * point. Returns 0 or the exit status of what went wrong (said on stderr). */
static int load_baseline(const char *ref, batch_job *job)
{
    static loaded_preset lp;
    int rc = load_preset(ref, &lp);
    if (rc != 0) {
        fprintf(msg, "trackturn: --baseline %s: the baseline preset cannot be used\n", ref);
        return rc;
    }
    tt_issue issues[16];
    size_t n = tt_scenario_validate(&lp.preset.scenario, issues, 16);
    if (n > 0) {
        for (size_t i = 0; i < n && i < 16; i++)
            fprintf(msg, "trackturn: --baseline %s: invalid scenario: %s\n", ref, issues[i].message);
        return EX_DATAERR;
    }
    tt_status st = tt_evaluate(&lp.preset.scenario, &job->baseline);
    if (st == TT_ERR_NO_SOLUTION) {
        fprintf(msg, "trackturn: --baseline %s: the vehicle cannot turn here: %s\n", ref, job->baseline.message);
        return exits_of_status(st, EXITS_READING);
    }
    if (st != TT_OK && st != TT_ERR_ACCURACY) {
        fprintf(msg, "trackturn: --baseline %s: no results: %s\n", ref,
                job->baseline.message[0] ? job->baseline.message : tt_strerror(st));
        return exits_of_status(st, EXITS_READING);
    }
    if (st == TT_ERR_ACCURACY)
        fprintf(msg, "trackturn: --baseline %s: warning: the integrals reached only %.2g relative error\n", ref,
                job->baseline.max_relative_error);
    job->has_baseline = true;
    job->baseline_name = lp.preset.meta.name[0] ? lp.preset.meta.name : ref;
    job->baseline_origin = lp.path[0] ? lp.path : NULL;
    return 0;
}

/* Write text to -o FILE (atomically) or standard output. */
static int write_text(const cli_options *o, const char *text, size_t len, bool ascii)
{
    char err[600];
    if (o->output) {
        if (tt_outfile_write(o->output, text, len, NULL, err, sizeof err) != TT_OK) {
            say(err);
            return EX_CANTCREAT;
        }
        return 0;
    }
    /* a terminal sees the text through textout: shown, not obeyed, in ASCII where not UTF-8 */
    FILE *people = textout_open(stdout, ascii);
    FILE *out = people ? people : stdout;
    bool ok = fwrite(text, 1, len, out) == len;
    if (people) ok = fclose(people) == 0 && ok;
    if (!ok || fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(msg, "trackturn: writing standard output: %s\n", strerror(errno));
        return EX_IOERR;
    }
    return 0;
}

/* --explain RESULT: the derivation of one result of the base scenario. */
static int run_explain(const cli_options *o, const batch_job *job)
{
    char err[1024];
    if (!explain_find(o->explain)) {
        explain_page probe;
        explain_build(&job->base, NULL, o->explain, "--explain", &probe, err, sizeof err);
        fprintf(msg, "trackturn: --explain: %s\n", err);
        return EX_USAGE;
    }
    int rc = batch_check(job, msg);
    if (rc != 0)
        return rc;
    tt_result r;
    tt_status st = tt_evaluate(&job->base, &r);
    if (st == TT_ERR_NO_SOLUTION) {
        fprintf(msg, "trackturn: the vehicle cannot turn here: %s\n", r.message);
        return exits_of_status(st, EXITS_READING);
    }
    if (st != TT_OK && st != TT_ERR_ACCURACY) {
        fprintf(msg, "trackturn: no results: %s\n", r.message[0] ? r.message : tt_strerror(st));
        return exits_of_status(st, EXITS_READING);
    }
    explain_page *pg = malloc(sizeof *pg);
    if (!pg) {
        say("out of memory");
        return EX_OSERR;
    }
    st = explain_build(&job->base, &r, o->explain, "--explain", pg, err, sizeof err);
    if (st != TT_OK) {
        fprintf(msg, "trackturn: --explain: %s\n", err);
        free(pg);
        return EX_USAGE;
    }
    size_t len = 0;
    char *body = explain_text(pg, &len);
    free(pg);
    char head[1200];
    int hn = snprintf(head, sizeof head, "trackturn %s: %s%s%s%s\n\n", TT_VERSION, job->scenario_name,
                      job->scenario_origin ? " (" : "", job->scenario_origin ? job->scenario_origin : "",
                      job->scenario_origin ? ")" : "");
    char *text = body ? malloc((size_t)hn + len + 1) : NULL;
    if (!text) {
        free(body);
        say("out of memory");
        return EX_OSERR;
    }
    memcpy(text, head, (size_t)hn);
    memcpy(text + hn, body, len + 1);
    free(body);
    rc = write_text(o, text, (size_t)hn + len, job->ascii);
    free(text);
    return rc;
}

/* Run the results (or field check) into -o FILE or stdout. */
static int run_results(const cli_options *o, const batch_job *job)
{
    tt_outfile of = { 0 };
    FILE *out = stdout;
    char err[600];
    if (!o->field_check) {
        int rc = batch_check(job, msg);
        if (rc != 0)
            return rc;
    }
    if (o->output) {
        if (tt_outfile_open(&of, o->output, NULL, err, sizeof err) != TT_OK) {
            say(err);
            return EX_CANTCREAT;
        }
        out = of.fp;
    }
    /* the table is for people: shown safely, and in ASCII on a terminal
     * that is not UTF-8 (CSV and JSON keep their bytes; JSON escapes its own) */
    FILE *people = NULL;
    if (o->format == CLI_FORMAT_TABLE && (people = textout_open(out, job->ascii)) != NULL)
        out = people;
    int rc;
    const fieldcheck_bands bands = { &job->spreads, job->samples, job->seed };
    if (o->field_check) {
        tt_budget budget;   /* stopped by INT/TERM/HUP (job->stop) */
        tt_budget_init(&budget, TT_BUDGET_UNLIMITED, batch_stop_requested, (void *)job->stop);
        rc = fieldcheck_report_run(o->field_check, &job->base, &bands, cli_format_name(o->format), &budget, out,
                                   msg);
    } else {
        rc = batch_run(job, out, msg);
    }
    if (people && fclose(people) != 0 && rc == 0)
        rc = EX_IOERR;

    if (o->output) {
        /* Keep a file whose invalid sweep points were reported (they are
         * marked in it); throw it away when nothing useful was produced. */
        if (rc == 0 || ((rc == BATCH_INTERRUPTED || rc == EX_DATAERR) && !o->field_check)) {
            if (tt_outfile_commit(&of, err, sizeof err) != TT_OK) {
                say(err);
                return EX_CANTCREAT;
            }
        } else {
            tt_outfile_abort(&of);
        }
    } else if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(msg, "trackturn: writing standard output: %s\n", strerror(errno));
        return EX_IOERR;
    }
    return rc;
}

/* ---- signals -------------------------------------------------------------------
 * INT, TERM and HUP ask the run to stop (batch_job.stop): the point being
 * solved is cancelled, the points done are written and the file is
 * completed. A second one, and every other signal whose default action
 * ends the process, removes the temporary file of a write in progress
 * and ends the process as the signal would have. */

static volatile sig_atomic_t batch_stop;

static void on_fatal_signal(int sig)
{
    tt_outfile_remove_temporaries();
    signal(sig, SIG_DFL);
    raise(sig);
}

static void on_stop_signal(int sig)
{
    if (batch_stop)
        on_fatal_signal(sig);   /* asked twice: stop now */
    batch_stop = sig;
}

static void install_signals(void)
{
    static const int stop[] = { SIGINT, SIGTERM, SIGHUP };
    static const int fatal[] = {
        SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGXCPU, SIGXFSZ, SIGUSR1, SIGUSR2,
        SIGALRM, SIGVTALRM, SIGPROF, SIGPIPE, SIGPOLL,
#ifdef SIGSTKFLT
        SIGSTKFLT,
#endif
#ifdef SIGPWR
        SIGPWR,
#endif
    };
    struct sigaction sa, old;
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    /* a write blocked on a slow reader (a pipe) goes on after a stop
     * signal: interrupted (EINTR), stdio would drop what it held, in the
     * middle of the output; the run stops at its next point and says so
     * (a second signal stops it at once) */
    sa.sa_flags = SA_RESTART;
    for (size_t i = 0; i < sizeof stop / sizeof stop[0] + sizeof fatal / sizeof fatal[0]; i++) {
        const bool is_stop = i < sizeof stop / sizeof stop[0];
        const int sig = is_stop ? stop[i] : fatal[i - sizeof stop / sizeof stop[0]];
        if (sigaction(sig, NULL, &old) == 0 && old.sa_handler == SIG_IGN)
            continue;   /* ignored at start (nohup): stays so */
        sa.sa_handler = is_stop ? on_stop_signal : on_fatal_signal;
        sigaction(sig, &sa, NULL);
    }
}

static int run(const cli_options *o);

int batch_main(const cli_options *o)
{
    msg = textout_open(stderr, !textout_locale_utf8());
    if (!msg)
        msg = stderr;
    const int rc = run(o);
    if (msg != stderr)
        fclose(msg);
    return rc;
}

static int run(const cli_options *o)
{
    static batch_job job;          /* large; one per process */
    static loaded_preset lp;
    memset(&job, 0, sizeof job);
    job.format = o->format;
    install_signals();
    job.stop = &batch_stop;
    char err[600];

    if (o->preset) {
        int rc = load_preset(o->preset, &lp);
        if (rc != 0 && o->sensitivity_next && o->preset == o->sensitivity_next && !tt_preset_is_path(o->preset)) {
            char names[400];   /* meant as a result? say what the results are */
            cli_sensitivity_results(names, sizeof names);
            fprintf(msg, "trackturn: --sensitivity %s: read as the preset, since it is no result either "
                    "(--sensitivity ranks %s)\n", o->preset, names);
        }
        if (rc != 0)
            return rc;
        job.base = lp.preset.scenario;
        job.scenario_name = lp.preset.meta.name[0] ? lp.preset.meta.name
                            : lp.path[0]           ? o->preset
                                                   : BATCH_DEFAULT_SCENARIO_NAME;
        job.scenario_origin = lp.path[0] ? lp.path : NULL;
        job.scenario_source = lp.preset.meta.source;
        job.spreads = lp.preset.meta.spreads;
    } else {
        tt_scenario_default(&job.base);
        job.scenario_name = BATCH_DEFAULT_SCENARIO_NAME;
    }
    for (size_t i = 0; i < o->nsets; i++) {
        int rc = batch_apply_set(&job, o->sets[i], err, sizeof err);
        if (rc != 0) {
            say(err);
            return rc;
        }
        if (batch_unit_note("--set", o->sets[i], err, sizeof err))
            say(err);
    }
    for (size_t i = 0; i < o->nuncertain; i++) {
        int rc = batch_apply_uncertain(&job, o->uncertain[i], err, sizeof err);
        if (rc != 0) {
            say(err);
            return rc;
        }
        if (batch_unit_note("--uncertain", o->uncertain[i], err, sizeof err))
            say(err);
    }
    job.samples = o->samples;
    job.seed = o->seed;
    job.sensitivity = o->sensitivity;
    job.sensitivity_result = o->sensitivity_result ? tt_output_find(o->sensitivity_result) : TT_OUT_COUNT;
    if (tt_spread_count(&job.spreads) > 0 && (o->nsweeps > 0 || o->plot))
        fprintf(stderr, "trackturn: %s: its [uncertainty] spreads are propagated at one operating point only; "
                "this %s shows the values without them\n", lp.path, o->plot ? "plot" : "sweep");
    for (size_t k = 0; k < o->nsweeps; k++) {
        int rc = batch_sweep_parse(o->sweeps[k], &job.sweeps[k], err, sizeof err);
        for (size_t i = 0; i < job.sweeps[k].nnotes; i++)   /* also before a refusal: how it was read */
            say(job.sweeps[k].note[i]);
        if (rc != 0) {
            say(err);
            return rc;
        }
        for (size_t j = 0; j < k; j++) {
            if (job.sweeps[j].param == job.sweeps[k].param) {
                fprintf(msg, "trackturn: --sweep %s: %s is already swept\n", o->sweeps[k],
                        job.sweeps[k].param->key);
                return EX_USAGE;
            }
        }
        job.nsweeps++;
    }
    job.ascii = !o->output && isatty(STDOUT_FILENO) == 1 && !textout_locale_utf8();
    job.progress = isatty(STDERR_FILENO) == 1;   /* msg is a filter on stderr: ask stderr itself */
    char note[600];
    for (size_t i = 0; batch_input_note(&job, i, note, sizeof note); i++)
        fprintf(msg, "trackturn: note: %s\n", note);
    if (o->plot)
        return run_plot(o, &job);
    if (o->explain)
        return run_explain(o, &job);
    if (o->baseline) {
        int rc = load_baseline(o->baseline, &job);
        if (rc != 0)
            return rc;
    }
    return run_results(o, &job);
}
