/* measure.h — measured runs entered in the UI (extension E6): the
 * ":measure T_o=... T_i=..." arguments, the operating point they belong
 * to, the in-memory list and its CSV text in the field-check format of
 * core/fieldcheck.h (docs/extensions.md). No curses, no readline. */
#ifndef TT_MEASURE_H
#define TT_MEASURE_H

#include <stdbool.h>
#include <stddef.h>
#include "fieldcheck.h"
#include "model.h"
#include "outfile.h"
#include "scenario.h"
#include "status.h"

typedef struct {
    int mode;                    /* TT_MODE_BRAKE, _PIVOT or _GENERAL */
    double slip_outer;           /* sigma_o in use */
    double skid_inner;           /* sigma_i (general) */
    double inner_ground_speed;   /* V_i (brake), m/s */
    double sinkage;              /* Z_0 in use (outer), m */
    double sinkage_inner;        /* m, when it differs from the outer one */
    bool sinkage_inner_given;
    double T_outer, T_inner;     /* measured magnitudes, N*m */
    bool has_T_outer, has_T_inner;
    bool bare_number;            /* a torque was typed without a unit (read as N*m) */
    bool negative;               /* a torque was typed negative (its magnitude is used) */
} measure_run;

typedef struct {
    measure_run *run;
    size_t n, cap;
} measure_list;

/* Parse the measured torques: "T_o=1.2kN*m T_i=480", blanks allowed
 * around '=' and before the unit ("T_o = 1.2 kN*m"); names T_o, T_outer,
 * T_i, T_inner (any case); a bare number is N*m (SI, as in the CSV). At
 * least one torque. TT_ERR_PARSE / TT_ERR_UNIT / TT_ERR_RANGE with err. */
tt_status measure_parse_torques(const char *args, measure_run *r, char *err, size_t errlen);

/* The operating point of the result r of scenario s: mode, slips in use
 * (the predicted ones when s predicts them, E4), sinkage in use. A
 * straight run cannot be a field-check run: TT_ERR_INVALID with err. */
tt_status measure_point(const tt_scenario *s, const tt_result *r, measure_run *out,
                          char *err, size_t errlen);

bool measure_add(measure_list *l, const measure_run *r);   /* false: out of memory */
void measure_clear(measure_list *l);                          /* also frees */

/* The list as field-check CSV (malloc'ed, NUL-terminated; NULL when out
 * of memory). Full precision, SI units, a comment header. */
char *measure_csv(const measure_list *l, size_t *len);

/* Append the runs of a field-check CSV file (as measure_csv writes it) to
 * l: the journal of a session that ended before its runs were saved.
 * TT_ERR_* with err when the file cannot be read or is not such a file. */
tt_status measure_load(measure_list *l, const char *path, char *err, size_t errlen);

/* Write the CSV through the one writer (core/outfile.h); expect as there. */
tt_status measure_save(const measure_list *l, const char *path, const tt_file_stamp *expect, char *err,
                         size_t errlen);

#endif
