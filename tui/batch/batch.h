/* batch.h — batch mode: a scenario (or a sweep or grid of them) in,
 * results out as a table for people, CSV for spreadsheets or JSON for
 * scripts.
 *
 * Every point is validated before it is evaluated; an invalid point is
 * reported (which point, why) on the error stream and in the output, never
 * silently dropped. Output is deterministic: the same job gives the same
 * bytes, in the C locale whatever LC_NUMERIC says. */
#ifndef TT_BATCH_H
#define TT_BATCH_H

#include <stdbool.h>
#include <stddef.h>
#include <signal.h>
#include <stdio.h>
#include "cli.h"
#include "model.h"
#include "output.h"
#include "scenario.h"
#include "spread.h"

#define BATCH_MAX_POINTS 100000   /* a grid larger than this is refused */
#define BATCH_MAX_KEYS   64       /* >= rows of the key table */

#define BATCH_SWEEP_NOTES 4

/* One --sweep KEY=START:STOP:STEP, in SI. */
typedef struct {
    const tt_param *param;
    double start, stop, step;
    size_t count;             /* points, both ends included when on the step */
    /* what the user is told on stderr: how parts without a unit were read,
     * a STEP so large that only START is left ("--sweep ...: note: ...") */
    char note[BATCH_SWEEP_NOTES][640];
    size_t nnotes;
} batch_sweep;

/* Parse "KEY=START:STOP:STEP" (values with units, "turn.sinkage=4cm:12cm:2cm").
 * The parts without a unit take the one unit written on the others
 * ("2:8:2kPa" is 2 kPa to 8 kPa in steps of 2 kPa); with no unit, or two
 * different ones, a bare part is SI. Both are said in sw->note, and so is
 * a STEP larger than STOP - START (one point, START).
 * Returns 0, EX_USAGE for bad syntax, an unknown or non-numeric key, a zero
 * step or one pointing away from STOP, or too many points; EX_DATAERR when a
 * value does not parse (bad number or unit). err names key, value and unit. */
int batch_sweep_parse(const char *arg, batch_sweep *sw, char *err, size_t errlen);

/* The i-th value: START + i*STEP rounded to 15 significant digits, so that
 * 0.05:0.95:0.05 gives 0.15, not 0.15000000000000002. */
double batch_sweep_value(const batch_sweep *sw, size_t i);

/* What to run. */
typedef struct {
    tt_scenario base;              /* preset or default, with every --set applied */
    const char *scenario_name;     /* "built-in default" or the preset's name */
    const char *scenario_origin;   /* the preset file, or NULL */
    const char *scenario_source;   /* the preset's source note, or NULL */
    bool set_by_user[BATCH_MAX_KEYS]; /* per key-table row: given with --set */
    batch_sweep sweeps[CLI_MAX_SWEEPS];
    size_t nsweeps;
    cli_format format;
    /* sensitivity and uncertainty at the point (study.c) */
    bool sensitivity;              /* --sensitivity */
    tt_output sensitivity_result;  /* its RESULT, TT_OUT_COUNT = all */
    tt_spread_set spreads;         /* the preset's [uncertainty], then every --uncertain */
    size_t samples;
    uint64_t seed;
    /* NULL, or a flag a signal handler sets: the run stops at once (the
     * point being solved is cancelled), with what was done written */
    const volatile sig_atomic_t *stop;
    bool ascii;                    /* the table goes to a terminal that is not UTF-8 */
    bool progress;                 /* the messages go to a terminal: show the progress of long runs */
    /* --baseline PRESET: every point is compared with that preset's results */
    bool has_baseline;
    tt_result baseline;
    const char *baseline_name;     /* the preset's name */
    const char *baseline_origin;   /* its file */
} batch_job;

/* Apply one "KEY=SD[unit][,uniform]" to job->spreads. 0, EX_USAGE (no '=',
 * unknown key) or EX_DATAERR (bad value, unit, range, a choice) with the
 * message in err. */
int batch_apply_uncertain(batch_job *job, const char *assignment, char *err, size_t errlen);

/* When the value of "KEY=VALUE" (option "--set"; "--uncertain" with its
 * ",uniform" left out) is a bare number for a key shown in a unit that is
 * not SI: "--set soil.cohesion=4: note: 4 Pa (no unit given: read as SI;
 * type 4kPa for kilopascal)" into buf. false when nothing needs saying. */
bool batch_unit_note(const char *option, const char *assignment, char *buf, size_t len);

/* Apply one "KEY=VALUE" to job->base. 0, EX_USAGE (no '=', unknown key) or
 * EX_DATAERR (bad value, unit or range) with the message in err. */
int batch_apply_set(batch_job *job, const char *assignment, char *err, size_t errlen);

/* The checks that need no evaluation: the base scenario is valid when no
 * sweep changes it, and the grid is not too large. 0, EX_DATAERR or
 * EX_USAGE with every problem reported on err. Call it before creating an
 * output file, so that a run that cannot start leaves no file behind. */
int batch_check(const batch_job *job, FILE *err);

/* Whether the job is a sensitivity or uncertainty study of its point
 * (study.h) rather than a table of results. */
bool batch_is_study(const batch_job *job);

/* The cancel callback (budget.h) of batch work: whether the flag a signal
 * handler sets (batch_job.stop, passed as ctx) is up. */
bool batch_stop_requested(void *flag);

/* Exit status of a run that job->stop ended (as a shell reports SIGINT). */
#define BATCH_INTERRUPTED 130

/* Evaluate every point and write the results to out; on a terminal the
 * error stream shows progress once the run has taken 2 s. Returns 0;
 * BATCH_INTERRUPTED when job->stop ended it (the points done are written
 * and the output is complete as a file); EX_DATAERR
 * when the base scenario or any sweep point is invalid (each reported on
 * err), or when a run without sweeps has no steady turn (predicted
 * kinematics: "the vehicle cannot turn here: ..." on err); EX_SOFTWARE
 * when the core fails unexpectedly. */
int batch_run(const batch_job *job, FILE *out, FILE *err);

/* The whole batch run the command line asks for (o from cli_parse, with
 * o->batch set or no terminal): load the preset, apply --set and --sweep,
 * then batch_run, the field check or the figure of --plot, into -o FILE
 * or standard output; messages on stderr. Returns the process exit status
 * (sysexits.h). */
int batch_main(const cli_options *o);

#endif
