/* cli.h — the command line of trackturn: options into a plain struct.
 *
 * Only the syntax is checked here (which options, how many, their
 * spelling). Values are checked later against the key table by batch.c,
 * because their meaning depends on the scenario (units, ranges). */
#ifndef TT_CLI_H
#define TT_CLI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "figure.h"

#define CLI_MAX_SETS   128
#define CLI_MAX_SWEEPS 2      /* one sweep = a curve, two = a grid */

typedef enum { CLI_FORMAT_TABLE, CLI_FORMAT_CSV, CLI_FORMAT_JSON, CLI_FORMAT_COUNT } cli_format;

typedef struct {
    bool help, version;
    bool batch;              /* --batch given, or implied by a batch-only option */
    bool batch_explicit;     /* --batch itself was given */
    const char *preset;      /* NULL: the built-in default scenario */
    const char *sets[CLI_MAX_SETS];     /* "KEY=VALUE", in command-line order */
    size_t nsets;
    const char *sweeps[CLI_MAX_SWEEPS]; /* "KEY=START:STOP:STEP" */
    size_t nsweeps;
    cli_format format;
    const char *output;      /* -o FILE; NULL = stdout */
    bool plot;               /* --plot KIND given */
    figure_kind plot_kind;
    figure_options plot_opts; /* --plot 'KIND Z0=... sigma=...' */
    char plot_note[320];     /* options the plot does not use ("" = none) */
    const char *field_check; /* --field-check FILE */
    const char *uncertain[CLI_MAX_SETS]; /* "KEY=SD[unit][,uniform]", in order */
    size_t nuncertain;
    bool samples_given, seed_given;
    size_t samples;          /* --samples N (checked: 1 ..) */
    uint64_t seed;           /* --seed S */
    bool sensitivity;        /* --sensitivity [RESULT] */
    /* RESULT as the result is named (T_outer for t_OUTER), or NULL (all).
     * The word after "--sensitivity " is RESULT when it is not a path and
     * names a results column or starts like one (T_, MT_, gap_, turning_,
     * ...: cli.c looks_like_result), else it is the PRESET. */
    const char *sensitivity_result;
    const char *sensitivity_next;     /* the word after "--sensitivity " taken as the PRESET, or NULL */
    const char *explain;     /* --explain RESULT: the derivation of one result (explain.h) */
    const char *baseline;    /* --baseline PRESET: every point compared with that preset's results */
} cli_options;

const char *cli_format_name(cli_format f);               /* "table", "csv", "json" */
bool cli_format_parse(const char *name, cli_format *f);

/* Parse argv. Returns 0, or EX_USAGE with a one-line reason in err
 * (the caller adds "try trackturn --help"). */
int cli_parse(int argc, char **argv, cli_options *o, char *err, size_t errlen);

/* The results --sensitivity ranks: "turning_radius, yaw_rate, MT_outer, ...". */
void cli_sensitivity_results(char *buf, size_t len);

/* The --help text. */
void cli_print_usage(FILE *out);

#endif
