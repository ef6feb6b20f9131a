/* fields.h — the parameter form as a list of rows: a heading per section
 * (Vehicle, Soil, Turn, Model) followed by its parameters, in key-table
 * order. Knows which row is selected and which rows are visible; knows
 * nothing about curses. */
#ifndef TT_FIELDS_H
#define TT_FIELDS_H

#include <stdbool.h>
#include <stddef.h>
#include "scenario.h"

#define FIELDS_MAX_ROWS 128

typedef struct {
    const tt_param *param;  /* NULL for a section heading */
    tt_section section;
} fields_row;

typedef struct {
    fields_row rows[FIELDS_MAX_ROWS];
    size_t nrows;
    size_t selected;        /* index of a parameter row */
    size_t top;             /* first visible row */
} fields_form;

void fields_init(fields_form *f);
/* Move the selection by delta parameter rows (wraps around). */
void fields_move(fields_form *f, int delta);
/* Select the row of this parameter (no-op if it is not in the form). */
void fields_select(fields_form *f, const tt_param *p);
const tt_param *fields_selected(const fields_form *f);
/* Scroll so the selection is visible in `height` rows (keeping its
 * section heading in view when possible). */
void fields_scroll(fields_form *f, int height);
/* "Vehicle", "Soil", "Turn", "Model". */
const char *fields_section_title(tt_section s);
/* The label of p in at most cols columns: whole when it fits, else with
 * its long words shortened ("Shear deform. modulus"), else cut with "…"
 * (textw_cut). Returns the columns used. */
int fields_label_fit(const tt_param *p, int cols, bool utf8, char *out, size_t outlen);

/* Whether the parameter's value differs from the reference scenario. */
bool fields_differs(const tt_param *p, const tt_scenario *cur, const tt_scenario *ref);
/* Whether any parameter differs. */
bool fields_any_differs(const tt_scenario *cur, const tt_scenario *ref);

#endif
