/* fuzz_fieldcheck.c — libFuzzer harness for the field-check CSV parser
 * (extension E6): arbitrary bytes into tt_fieldcheck_parse. On success
 * every run must be something the front ends can show and compute: its
 * label valid UTF-8 without control characters (it reaches the terminal,
 * JSON and SVG), its values finite and in their parameters' ranges, its
 * measured torques finite, positive and present where said; and each run
 * must give a valid scenario or a clear refusal. No crash, no leak. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fieldcheck.h"
#include "textfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tt_fieldcheck_data d;
    char err[512];
    if (tt_fieldcheck_parse((const char *)data, size, &d, err, sizeof err) != TT_OK) {
        if (!err[0])
            abort();                          /* every refusal says why */
        return 0;
    }
    tt_scenario base;
    tt_scenario_default(&base);
    for (size_t i = 0; i < d.nruns; i++) {
        const tt_fieldcheck_run *r = &d.runs[i];
        const size_t n = strnlen(r->label, sizeof r->label);
        if (n == sizeof r->label || tt_text_check(r->label, n, NULL) != n)
            abort();
        if (!r->has_T_outer && !r->has_T_inner)
            abort();
        if ((r->has_T_outer && !(isfinite(r->T_outer) && r->T_outer > 0)) ||
            (r->has_T_inner && !(isfinite(r->T_inner) && r->T_inner > 0)))
            abort();
        for (size_t c = 0; c < d.ncolumns; c++)
            if (r->given[c] && tt_param_check(d.param[c], r->value[c], NULL, 0) != TT_OK)
                abort();
        tt_scenario s;
        char why[512] = "";
        if (tt_fieldcheck_run_scenario(&d, i, &base, &s, why, sizeof why) != TT_OK && !why[0])
            abort();
    }
    tt_fieldcheck_free(&d);
    return 0;
}
