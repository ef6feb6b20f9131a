/* cli.c — command-line parsing with getopt_long (GNU argument
 * permutation: options and the PRESET operand may come in any order). */
#include "cli.h"

#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <sysexits.h>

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

enum { OPT_FIELD_CHECK = 1000 };

static const struct option long_options[] = {
    { "batch",       no_argument,       NULL, 'b' },
    { "set",         required_argument, NULL, 's' },
    { "sweep",       required_argument, NULL, 'S' },
    { "format",      required_argument, NULL, 'f' },
    { "output",      required_argument, NULL, 'o' },
    { "plot",        required_argument, NULL, 'p' },
    { "field-check", required_argument, NULL, OPT_FIELD_CHECK },
    { "help",        no_argument,       NULL, 'h' },
    { "version",     no_argument,       NULL, 'V' },
    { NULL, 0, NULL, 0 }
};

int cli_parse(int argc, char **argv, cli_options *o, char *err, size_t errlen)
{
    memset(o, 0, sizeof *o);
    o->format = CLI_FORMAT_TABLE;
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
        case 'p':
            if (!figure_kind_parse(optarg, &o->plot_kind)) {
                tt_errorf(err, errlen, "--plot '%s': allowed plots are slip, sinkage, torque "
                          "and field (with --field-check)", optarg);
                return EX_USAGE;
            }
            o->plot = true;
            batch_only = true;
            break;
        case OPT_FIELD_CHECK:
            o->field_check = optarg;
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
        tt_errorf(err, errlen, "--plot needs -o FILE (a .svg or .png file name)");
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
    return 0;
}

void cli_print_usage(FILE *out)
{
    fputs(
"usage: trackturn [PRESET]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... [--sweep KEY=START:STOP:STEP]...\n"
"                 [--format table|csv|json] [-o FILE]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --plot slip|sinkage|torque -o FILE.svg|FILE.png\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --field-check RUNS.csv [--format ...]\n"
"       trackturn --batch [PRESET] [--set KEY=VALUE]... --field-check RUNS.csv --plot field -o FILE.svg\n"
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
"  -S, --sweep KEY=A:B:STEP  evaluate KEY from A to B in steps of STEP (units allowed:\n"
"                            --sweep turn.sinkage=4cm:12cm:2cm); two sweeps make a grid\n"
"  -f, --format FORMAT       table (default, for people), csv or json (SI units)\n"
"  -o, --output FILE         write to FILE (atomically) instead of standard output\n"
"  -p, --plot KIND           export the slip, sinkage or torque figure to -o FILE;\n"
"                            .svg is written directly, .png needs gnuplot; with\n"
"                            --field-check, 'field': predicted vs measured torque\n"
"      --field-check FILE    compare measured runs (CSV) with the model\n"
"  -h, --help                this text\n"
"  -V, --version             the version\n"
"\n"
"KEY is section.key as in preset files (vehicle.mass, soil.cohesion, turn.slip_outer,\n"
"model.shear_law, ...); trackturn(1) lists them all. Exit status: 0 ok, 64 usage,\n"
"65 bad data (also: some sweep points invalid), 66 missing input, 69 PNG without\n"
"gnuplot, 70 internal error, 73 cannot create the output.\n",
        out);
}
