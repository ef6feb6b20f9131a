/* explain.h — where a number comes from: the derivation of one result
 * (named as its CSV column: MT_outer, Md_outer, T_outer, turning_radius,
 * ...) for one scenario, equation by equation with the scenario's values
 * substituted and units carried, the equation numbers those of
 * docs/model.md. For the patch integrals M_T, F_x, F_y: the definition,
 * the kinematics that enter, where the integrand is not smooth, the
 * shear strength, the result with its error estimate and the work the
 * cubature did.
 *
 * The text is UTF-8 (φ, ², ·, −); front ends on other terminals
 * transliterate it (the calculator's textw_render). Every line that
 * computes a number carries that number (SI) and an id, so a test can
 * recompute each one independently and compare it with what is shown.
 * No curses, no printing. */
#ifndef TT_EXPLAIN_H
#define TT_EXPLAIN_H

#include <stdbool.h>
#include <stddef.h>
#include "model.h"
#include "scenario.h"
#include "status.h"

typedef enum {
    EXPLAIN_HEADING,   /* a section heading */
    EXPLAIN_TEXT,      /* prose */
    EXPLAIN_STEP       /* a line ending in "= NUMBER [UNIT]": value and id are set */
} explain_kind;

#define EXPLAIN_LINE_MAX 320
#define EXPLAIN_MAX_LINES 80

typedef struct {
    explain_kind kind;
    char id[40];       /* EXPLAIN_STEP: what the line computes ("N_phi", "F_p", "M_T"); "" otherwise */
    double value;      /* EXPLAIN_STEP: the number the line ends with, in SI; NAN otherwise */
    char text[EXPLAIN_LINE_MAX];   /* the line, indented, without '\n' */
} explain_line;

typedef struct {
    char name[24];     /* the result explained, as its column ("MT_outer") */
    char title[200];   /* one line: the name and what it is */
    size_t n;
    explain_line line[EXPLAIN_MAX_LINES];
} explain_page;

/* Every result that can be explained, in column order (batch_write.h):
 * the completion words of :explain and --explain. */
const char *const *explain_names(size_t *count);
/* The name as listed when it is one (any case), else NULL. */
const char *explain_find(const char *name);

/* The derivation of `name` for scenario s and its result r (from
 * tt_evaluate of s). r may be NULL, or a result without values (status
 * TT_ERR_INVALID, TT_ERR_NO_SOLUTION): the page then says why there is
 * nothing to derive (validation's first problems, or why no steady turn
 * exists). TT_ERR_UNKNOWN_KEY with the names in err for an unknown name;
 * TT_ERR_UNSUPPORTED when the result does not exist for this scenario
 * (the E4 columns with imposed kinematics): err says why. command is
 * what opens another result's page in the front end that shows this one
 * (":explain" in the calculator, "--explain" in batch): a step that comes
 * from another page names it so, "(--explain Fy_outer)". */
tt_status explain_build(const tt_scenario *s, const tt_result *r, const char *name, const char *command,
                        explain_page *pg, char *err, size_t errlen);

/* The page as text: the title, then every line, each ending in '\n'.
 * malloc'ed (NULL when out of memory); *len its length. */
char *explain_text(const explain_page *pg, size_t *len);

#endif
