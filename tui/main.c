/* main.c — trackturn's entry point: the interactive calculator on a
 * terminal (tui/app), batch mode otherwise (tui/batch: cli.c for the
 * options, batch_main.c for the run). Exit statuses follow sysexits.h. */
#include <stdio.h>
#include <sysexits.h>
#include <unistd.h>

#include "app.h"
#include "batch.h"
#include "cli.h"
#include "textout.h"

#ifndef TT_VERSION
#define TT_VERSION "unknown"
#endif

int main(int argc, char **argv)
{
    cli_options o;
    char err[400];
    if (cli_parse(argc, argv, &o, err, sizeof err) != 0) {
        /* the message quotes the argument: shown, not obeyed (textout.h) */
        FILE *msg = textout_open(stderr, !textout_locale_utf8());
        fprintf(msg ? msg : stderr, "trackturn: %s\ntry 'trackturn --help'\n", err);
        if (msg)
            fclose(msg);
        return EX_USAGE;
    }
    if (o.help) {
        cli_print_usage(stdout);
        return fflush(stdout) == 0 ? 0 : EX_IOERR;
    }
    if (o.version) {
        printf("trackturn %s\n", TT_VERSION);
        return fflush(stdout) == 0 ? 0 : EX_IOERR;
    }
    /* The calculator needs a terminal; anything else (a pipe, a file) is
     * batch mode, so `trackturn > out.txt` does what it says. */
    if (!o.batch && isatty(STDOUT_FILENO))
        return app_run(o.preset);
    return batch_main(&o);
}
