/* cli.c — command-line parsing with getopt_long (GNU argument
 * permutation: options and the PRESET operand may come in any order). */
#include "cli.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sysexits.h>

#include "batch_write.h"
#include "output.h"
#include "uncertainty.h"

static const char *const format_names[CLI_FORMAT_COUNT] = { "table", "csv", "json" };

const char *cli_format_name(cli_format f)
{
    return (f >= 0 && f < CLI_FORMAT_COUNT) ? format_names[f] : "?";
}

bool cli_format_parse(const char *name, cli_format *f)
{
    for (int i = 0; i < CLI_FORMAT_COUNT; i++) {
        if (strcmp(name, format_names[i]) == 0) {
            *f = (cli_format)i;
            return true;
        }
    }
    return false;
}

enum { OPT_FIELD_CHECK = 1000, OPT_UNCERTAIN, OPT_SAMPLES, OPT_SEED, OPT_SENSITIVITY, OPT_EXPLAIN, OPT_BASELINE };

static const struct option long_options[] = {
    { "batch",       no_argument,       NULL, 'b' },
    { "set",         required_argument, NULL, 's' },
    { "sweep",       required_argument, NULL, 'S' },
    { "format",      required_argument, NULL, 'f' },
    { "output",      required_argument, NULL, 'o' },
    { "plot",        required_argument, NULL, 'p' },
    { "field-check", required_argument, NULL, OPT_FIELD_CHECK },
    { "uncertain",   required_argument, NULL, OPT_UNCERTAIN },
    { "samples",     required_argument, NULL, OPT_SAMPLES },
    { "seed",        required_argument, NULL, OPT_SEED },
    { "sensitivity", optional_argument, NULL, OPT_SENSITIVITY },
    { "explain",     required_argument, NULL, OPT_EXPLAIN },
    { "baseline",    required_argument, NULL, OPT_BASELINE },
    { "help",        no_argument,       NULL, 'h' },
    { "version",     no_argument,       NULL, 'V' },
    { NULL, 0, NULL, 0 }
};

/* A whole decimal number without sign, blanks or junk. */
static bool parse_count(const char *text, uint64_t *v)
{
    if (!text || text[0] < '0' || text[0] > '9')
        return false;
    char *end;
    errno = 0;
    unsigned long long n = strtoull(text, &end, 10);
    if (errno || *end)
        return false;
    *v = (uint64_t)n;
    return true;
}

/* The result --sensitivity ranks that `name` names, in any letter case
 * (as --explain takes them); TT_OUT_COUNT when none. */
static tt_output ranked_result(const char *name)
{
    for (int k = 0; k < TT_OUT_COUNT; k++)
        if (strcasecmp(name, tt_output_get((tt_output)k)->name) == 0)
            return (tt_output)k;
    return TT_OUT_COUNT;
}

/* Whether w, after a base_ or delta_, is the name of a results column of
 * CSV output in any letter case (gap_inner, Fx_outer, rel_error, T_eq_inner:
 * results, though not all of them ranked). */
static bool is_result_column(const char *w)
{
    if (strncasecmp(w, "base_", 5) == 0) w += 5;
    else if (strncasecmp(w, "delta_", 6) == 0) w += 6;
    size_t n;
    const char *const *cols = batch_result_columns(&n);
    for (size_t i = 0; i < n; i++)
        if (strcasecmp(w, cols[i]) == 0)
            return true;
    return strcasecmp(w, "W_outer") == 0 || strcasecmp(w, "W_inner") == 0;
}

/* The rule for the word after "--sensitivity " (cli.h): a RESULT when it
 * is not a path (no '/', no ".ini") and names a result column or starts
 * like one: the stem of a column up to its first '_' (T_, MT_, Md_, M_,
 * Fx_, Fy_, gap_, turning_, yaw_, rel_, slip_, skid_, offset_) or base_,
 * delta_, W_, any case. So a misspelt result (T_outre) is refused as a
 * result, never looked up as a preset; a preset whose name starts so is
 * reached as ./NAME.ini. */
static bool looks_like_result(const char *w)
{
    const size_t len = strlen(w);
    if (strchr(w, '/') || (len >= 4 && strcmp(w + len - 4, ".ini") == 0))
        return false;
    if (is_result_column(w))
        return true;
    static const char *const more[] = { "base_", "delta_", "W_" };
    for (size_t i = 0; i < sizeof more / sizeof more[0]; i++)
        if (strncasecmp(w, more[i], strlen(more[i])) == 0)
            return true;
    size_t n;
    const char *const *cols = batch_result_columns(&n);
    for (size_t i = 0; i < n; i++) {
        const char *us = strchr(cols[i], '_');
        if (us && strncasecmp(w, cols[i], (size_t)(us - cols[i]) + 1) == 0)
            return true;
    }
    return false;
}

/* "turning_radius, yaw_rate, MT_outer, ..." */
static void ranked_names(char *names, size_t len)
{
    size_t used = 0;
    names[0] = '\0';
    for (int k = 0; k < TT_OUT_COUNT && used < len; k++)
        used += (size_t)snprintf(names + used, len - used, "%s%s", k ? ", " : "", tt_output_get((tt_output)k)->name);
}

/* "--sensitivity 'x': unknown result; allowed turning_radius, ...", or for
 * a result it does not rank (gap_inner): "a result that --sensitivity does
 * not rank; allowed ..." */
static int unknown_result(const char *name, char *err, size_t errlen)
{
    char names[400];
    ranked_names(names, sizeof names);
    tt_errorf(err, errlen, "--sensitivity '%s': %s; allowed %s", name,
              is_result_column(name) ? "a result that --sensitivity does not rank" : "unknown result", names);
    return EX_USAGE;
}

void cli_sensitivity_results(char *buf, size_t len)
{
    ranked_names(buf, len);
}

int cli_parse(int argc, char **argv, cli_options *o, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->format = CLI_FORMAT_TABLE;
    o->samples = TT_UNCERTAINTY_DEFAULT_SAMPLES;
    o->seed = TT_UNCERTAINTY_DEFAULT_SEED;
    bool batch_only = false;   /* an option that only makes sense in batch mode */
    bool format_given = false;

    optind = 0;   /* glibc: 0 re-initialises getopt, so tests can parse twice */
    opterr = 0;   /* we word the messages ourselves */
    int c;
    while ((c = getopt_long(argc, argv, ":bs:S:f:o:p:hV", long_options, NULL)) != -1) {
        switch (c) {
        case 'b':
            o->batch_explicit = true;
            break;
        case 's':
            if (o->nsets == CLI_MAX_SETS) {
                tt_errorf(err, errlen, "too many --set options (at most 128)");
                return EX_USAGE;
            }
            if (!strchr(optarg, '=')) {
                tt_errorf(err, errlen, "--set '%s': expected KEY=VALUE, e.g. --set soil.cohesion=4.14kPa", optarg);
                return EX_USAGE;
            }
            o->sets[o->nsets++] = optarg;
            batch_only = true;
            break;
        case 'S':
            if (o->nsweeps == CLI_MAX_SWEEPS) {
                tt_errorf(err, errlen, "--sweep '%s': at most two sweeps (two make a grid)", optarg);
                return EX_USAGE;
            }
            o->sweeps[o->nsweeps++] = optarg;
            batch_only = true;
            break;
        case 'f':
            if (!cli_format_parse(optarg, &o->format)) {
                tt_errorf(err, errlen, "--format '%s': allowed formats are table, csv and json", optarg);
                return EX_USAGE;
            }
            format_given = true;
            batch_only = true;
            break;
        case 'o':
            if (o->output) {
                tt_errorf(err, errlen, "-o '%s': only one output file may be given", optarg);
                return EX_USAGE;
            }
            o->output = optarg;
            batch_only = true;
            break;
        case 'p': {
            /* the same words as the calculator's :plot */
            bool kind_given = false;
            char perr[512];
            o->plot_kind = FIGURE_SLIP;
            if (figure_spec_parse(optarg, &o->plot_kind, &kind_given, &o->plot_opts, o->plot_note,
                                  sizeof o->plot_note, perr, sizeof perr) != TT_OK) {
                tt_errorf(err, errlen, "--plot %s", perr);
                return EX_USAGE;
            }
            if (!kind_given) {
                tt_errorf(err, errlen, "--plot '%s': name the plot first: slip, sinkage, torque, top, "
                          "or field (with --field-check), e.g. --plot 'slip Z0=5cm,10cm'", optarg);
                return EX_USAGE;
            }
            o->plot = true;
            batch_only = true;
            break;
        }
        case OPT_FIELD_CHECK:
            o->field_check = optarg;
            batch_only = true;
            break;
        case OPT_UNCERTAIN:
            if (o->nuncertain == CLI_MAX_SETS) {
                tt_errorf(err, errlen, "too many --uncertain options (at most 128)");
                return EX_USAGE;
            }
            if (!strchr(optarg, '=')) {
                tt_errorf(err, errlen, "--uncertain '%s': expected KEY=SD, e.g. --uncertain "
                          "soil.cohesion=0.5kPa (add ,uniform for a uniform spread)", optarg);
                return EX_USAGE;
            }
            o->uncertain[o->nuncertain++] = optarg;
            batch_only = true;
            break;
        case OPT_SAMPLES: {
            uint64_t n;
            if (!parse_count(optarg, &n) || n < 1 || n > TT_UNCERTAINTY_MAX_SAMPLES) {
                tt_errorf(err, errlen, "--samples '%s': expected a whole number from 1 to %d", optarg,
                          TT_UNCERTAINTY_MAX_SAMPLES);
                return EX_USAGE;
            }
            o->samples = (size_t)n;
            o->samples_given = true;
            batch_only = true;
            break;
        }
        case OPT_SEED:
            if (!parse_count(optarg, &o->seed)) {
                tt_errorf(err, errlen, "--seed '%s': expected a whole number from 0 to 18446744073709551615", optarg);
                return EX_USAGE;
            }
            o->seed_given = true;
            batch_only = true;
            break;
        case OPT_SENSITIVITY:
            o->sensitivity = true;
            o->sensitivity_result = optarg;
            /* "--sensitivity T_outer" as well as "--sensitivity=T_outer": a
             * following word that names a result or looks like one is its
             * argument (looks_like_result); any other word is the PRESET */
            if (!optarg && optind < argc && argv[optind][0] != '-') {
                if (looks_like_result(argv[optind]))
                    o->sensitivity_result = argv[optind++];   /* a misspelt result is refused, not taken as a preset */
                else
                    o->sensitivity_next = argv[optind];
            }
            if (o->sensitivity_result) {
                const tt_output k = ranked_result(o->sensitivity_result);
                if (k == TT_OUT_COUNT)
                    return unknown_result(o->sensitivity_result, err, errlen);
                o->sensitivity_result = tt_output_get(k)->name;
            }
            batch_only = true;
            break;
        case OPT_EXPLAIN:
            o->explain = optarg;
            batch_only = true;
            break;
        case OPT_BASELINE:
            o->baseline = optarg;
            batch_only = true;
            break;
        case 'h':
            o->help = true;
            break;
        case 'V':
            o->version = true;
            break;
        case ':': {
            char name[64];
            if (optopt) snprintf(name, sizeof name, "-%c", optopt);
            else        snprintf(name, sizeof name, "%s", argv[optind - 1]);
            tt_errorf(err, errlen, "%s needs a value", name);
            return EX_USAGE;
        }
        default:
            if (optopt) {
                char name[3] = { '-', (char)optopt, '\0' };
                tt_errorf(err, errlen, "unknown option '%s'", name);
                return EX_USAGE;
            }
            tt_errorf(err, errlen, "unknown option '%s'", argv[optind - 1]);
            return EX_USAGE;
        }
    }
    for (int i = optind; i < argc; i++) {
        if (o->preset) {
            tt_errorf(err, errlen, "'%s': only one PRESET may be given", argv[i]);
            return EX_USAGE;
        }
        o->preset = argv[i];
    }

    o->batch = o->batch_explicit || batch_only;
    if (o->plot && !o->output) {
        tt_errorf(err, errlen, "--plot needs -o FILE (.svg, .png, .csv or .json)");
        return EX_USAGE;
    }
    if (o->plot && (o->nsweeps > 0 || format_given)) {
        tt_errorf(err, errlen, "--plot draws its own sweep: leave out --sweep and --format");
        return EX_USAGE;
    }
    if (o->plot && o->plot_kind == FIGURE_FIELD && !o->field_check) {
        tt_errorf(err, errlen, "--plot field needs the measured runs: --field-check FILE");
        return EX_USAGE;
    }
    if (o->field_check && (o->nsweeps > 0 || (o->plot && o->plot_kind != FIGURE_FIELD))) {
        tt_errorf(err, errlen, "--field-check '%s' runs on its own: leave out --sweep, "
                  "and plot it with --plot field", o->field_check);
        return EX_USAGE;
    }
    if (o->sensitivity && (o->nsweeps > 0 || o->plot || o->field_check)) {
        tt_errorf(err, errlen, "--sensitivity is computed at one operating point: leave out --sweep, --plot and "
                  "--field-check");
        return EX_USAGE;
    }
    if (o->nuncertain > 0 && (o->nsweeps > 0 || o->plot)) {
        tt_errorf(err, errlen, "--uncertain is propagated at one operating point (or per run of --field-check): "
                  "leave out --sweep and --plot");
        return EX_USAGE;
    }
    if (o->explain && (o->nsweeps > 0 || o->plot || o->field_check || format_given || o->baseline)) {
        tt_errorf(err, errlen, "--explain %s derives one result of one scenario as text: leave out "
                  "--sweep, --plot, --field-check, --baseline and --format", o->explain);
        return EX_USAGE;
    }
    if (o->baseline && (o->plot || o->field_check)) {
        tt_errorf(err, errlen, "--baseline %s compares results (table, CSV, JSON): leave out --plot "
                  "and --field-check", o->baseline);
        return EX_USAGE;
    }
    if ((o->explain || o->baseline) && (o->sensitivity || o->nuncertain > 0)) {
        tt_errorf(err, errlen, "--%s does not combine with --sensitivity or --uncertain: run them one at a time",
                  o->explain ? "explain" : "baseline");
        return EX_USAGE;
    }
    return 0;
}

void cli_print_usage(FILE *out)
{
    fputs(
"usage: trackturn [PRESET]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... [--sweep KEY=START:STOP:STEP]...\n"
"                 [--format table|csv|json] [-o FILE]\n"
"                 [--baseline PRESET]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --explain RESULT\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --plot 'KIND [OPTIONS]' -o FILE\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --field-check RUNS.csv [--format ...]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --field-check RUNS.csv --plot field -o FILE.svg\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... [--sensitivity [RESULT]]\n"
"                 [--uncertain KEY=SD[,uniform]]... [--samples N] [--seed S] [--format ...]\n"
"       trackturn --help | --version\n"
"\n"
"Turning resistance of a skid-steered tracked vehicle on soft terrain\n"
"(J. Y. Wong's skid-steering theory extended to soft soil).\n"
"\n"
"PRESET is a preset name (user presets first, then shipped ones) or a path;\n"
"without one the built-in default scenario is used. On a terminal trackturn\n"
"starts the interactive calculator; with --batch, or any option below, or\n"
"when standard output is not a terminal, it computes and prints instead.\n"
"\n"
"  -b, --batch               batch mode even on a terminal\n"
"  -s, --set KEY=VALUE       set a parameter, with a unit: --set soil.cohesion=4.14kPa\n"
"                            (without one it is SI, and a note says so)\n"
"  -S, --sweep KEY=A:B:STEP  evaluate KEY from A to B in steps of STEP (units allowed:\n"
"                            --sweep turn.sinkage=4cm:12cm:2cm; a unit written once is\n"
"                            the unit of all three: 4:12:2cm); two sweeps make a grid\n"
"  -f, --format FORMAT       table (default, for people), csv or json (SI units)\n"
"  -o, --output FILE         write to FILE (atomically) instead of standard output\n"
"  -p, --plot 'KIND [OPTIONS]'\n"
"                            export a figure to -o FILE: KIND slip, sinkage, torque,\n"
"                            top (the contact patches' shear stress), or with\n"
"                            --field-check, field (predicted vs measured torque);\n"
"                            OPTIONS as the calculator's :plot: Z0=5cm,10cm,15cm\n"
"                            (the slip plot's sinkages, at most 5), Z0=0cm:20cm (the\n"
"                            sinkage plot's range), sigma=0.1:0.8 (the slip range);\n"
"                            FILE's extension chooses the format: .svg, .png (drawn\n"
"                            by gnuplot), .csv or .json (the results, then the curves)\n"
"      --field-check FILE    compare measured runs (CSV) with the model\n"
"      --sensitivity [RESULT] elasticities (dy/y)/(dx/x) and derivatives of the results\n"
"                            (or of RESULT, e.g. T_outer) for every input that acts;\n"
"                            the word after it is RESULT when it names a CSV result\n"
"                            column or starts like one (T_, MT_, gap_, turning_, ...;\n"
"                            any case), else PRESET (a path: ./T_x.ini)\n"
"      --uncertain KEY=SD    a standard deviation of an input, with a unit\n"
"                            (--uncertain soil.cohesion=0.5kPa; ',uniform' for a uniform\n"
"                            spread): Monte Carlo mean, sd and 90 % band of every result,\n"
"                            beside the linearised estimate; also per run of --field-check\n"
"      --samples N           Monte Carlo samples (default 1000, at most 100000)\n"
"      --seed S              Monte Carlo seed (default 1): the same seed, the same numbers\n"
"      --baseline PRESET     add that preset's results (base_*) and the change (delta_*;\n"
"                            the table: change in %) to every point\n"
"      --explain RESULT      derive one result step by step with this scenario's numbers;\n"
"                            RESULT is a CSV column: turning_radius, MT_outer, Md_outer,\n"
"                            T_outer, Fy_inner, ... (trackturn(1) lists them)\n"
"  -h, --help                this text\n"
"  -V, --version             the version\n"
"\n"
"KEY is section.key as in preset files (vehicle.mass, soil.cohesion, turn.slip_outer,\n"
"model.shear_law, ...); trackturn(1) lists them all. Exit status: 0 ok, 64 usage,\n"
"65 bad data (also: some sweep points invalid, no steady turn), 66 missing input,\n"
"69 PNG without gnuplot or no usable terminal, 70 internal error, 71 out of memory,\n"
"73 cannot write the output, 74 standard output failed, 130 stopped by Ctrl-C,\n"
"SIGTERM or SIGHUP (batch: what was done is written).\n",
        out);
}
