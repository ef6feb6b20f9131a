/* spread.h — the uncertainty of each input: one standard deviation in the
 * input's unit and a distribution (normal or uniform), both truncated to
 * the input's valid range when sampled (uncertainty.h).
 *
 * Text form, the same in presets ([uncertainty] soil.cohesion = 0.5 kPa),
 * the batch option --uncertain soil.cohesion=0.5kPa,uniform and the UI:
 *
 *     SD [unit] [, normal | , uniform]
 *
 * Only numeric physical inputs can carry one: choices and on/off switches
 * cannot, nor model.tolerance (a numerical setting). An input that does
 * not act in the scenario may carry one; it is then reported as not
 * acting, never refused. */
#ifndef TT_SPREAD_H
#define TT_SPREAD_H

#include <stdbool.h>
#include <stddef.h>
#include "scenario.h"
#include "status.h"

#define TT_SPREAD_MAX_KEYS 64   /* >= rows of the key table */

typedef enum { TT_SPREAD_NORMAL, TT_SPREAD_UNIFORM, TT_SPREAD_KIND_COUNT } tt_spread_kind;

typedef struct {
    double sd[TT_SPREAD_MAX_KEYS];             /* per key-table row, SI; 0 = known exactly */
    unsigned char kind[TT_SPREAD_MAX_KEYS];    /* tt_spread_kind */
} tt_spread_set;

void tt_spread_clear(tt_spread_set *set);
/* How many inputs carry a spread (sd > 0). set may be NULL (0). */
size_t tt_spread_count(const tt_spread_set *set);
/* Key-table row of a parameter (its index in tt_param_table). */
size_t tt_spread_row(const tt_param *p);
/* Whether p can carry a spread; if not, err says why ("turn.mode: a choice has no spread ..."). */
bool tt_spread_allowed(const tt_param *p, char *err, size_t errlen);
/* Range of a spread: 0 <= sd <= the width of the input's range (a wider one
 * would only sample the range itself). */
tt_status tt_spread_check(const tt_param *p, double sd, char *err, size_t errlen);
/* Parse "0.5 kPa", "0.5kPa, uniform", "2 deg,normal" for p, checked. */
tt_status tt_spread_parse(const tt_param *p, const char *text, double *sd, tt_spread_kind *kind,
                          char *err, size_t errlen);
/* Parse and store; on error the set is unchanged. */
tt_status tt_spread_assign(tt_spread_set *set, const tt_param *p, const char *text, char *err, size_t errlen);
/* The text form that parses back to exactly sd ("0.5 kPa", "0.5 kPa, uniform"). */
int tt_spread_format(const tt_param *p, double sd, tt_spread_kind kind, char *buf, size_t len);
/* Human form in the display unit with the parameter's digits ("± 0.5 kPa", "± 0.5 kPa uniform"). */
int tt_spread_describe(const tt_param *p, double sd, tt_spread_kind kind, char *buf, size_t len);
const char *tt_spread_kind_name(tt_spread_kind kind);   /* "normal", "uniform" */

#endif
