/* fields.c — the parameter form's rows, selection and scrolling. */
#include "fields.h"

#include <stdio.h>
#include <string.h>

#include "textw.h"

void fields_init(fields_form *f)
{
    size_t n = 0;
    const tt_param *table = tt_param_table(&n);
    f->nrows = 0;
    f->selected = 0;
    f->top = 0;
    for (int s = 0; s < TT_SECTION_COUNT; s++) {
        bool heading = false;
        for (size_t i = 0; i < n && f->nrows + 2 <= FIELDS_MAX_ROWS; i++) {
            if ((int)table[i].section != s) continue;
            if (!heading) {
                f->rows[f->nrows++] = (fields_row){ NULL, (tt_section)s };
                heading = true;
            }
            f->rows[f->nrows++] = (fields_row){ &table[i], (tt_section)s };
        }
    }
    fields_move(f, 0);
}

void fields_move(fields_form *f, int delta)
{
    if (f->nrows == 0) return;
    size_t i = f->selected < f->nrows ? f->selected : 0;
    if (delta == 0) {                       /* land on a parameter row */
        while (i < f->nrows && f->rows[i].param == NULL) i++;
        f->selected = i < f->nrows ? i : 0;
        return;
    }
    int dir = delta > 0 ? 1 : -1;
    int steps = delta > 0 ? delta : -delta;
    while (steps-- > 0) {
        for (size_t k = 0; k < f->nrows; k++) {
            i = (i + f->nrows + (size_t)(dir > 0 ? 1 : f->nrows - 1)) % f->nrows;
            if (f->rows[i].param != NULL) break;
        }
    }
    f->selected = i;
}

void fields_select(fields_form *f, const tt_param *p)
{
    for (size_t i = 0; i < f->nrows; i++)
        if (f->rows[i].param == p) f->selected = i;
}

const tt_param *fields_selected(const fields_form *f)
{
    return f->selected < f->nrows ? f->rows[f->selected].param : NULL;
}

void fields_scroll(fields_form *f, int height)
{
    if (height <= 0) return;
    size_t h = (size_t)height;
    if (f->nrows <= h) { f->top = 0; return; }
    size_t sel = f->selected;
    /* show the heading just above the first field of a section */
    size_t want_top = (sel > 0 && f->rows[sel - 1].param == NULL) ? sel - 1 : sel;
    if (want_top < f->top) f->top = want_top;
    if (sel >= f->top + h) f->top = sel - h + 1;
    if (f->top + h > f->nrows) f->top = f->nrows - h;
}

const char *fields_section_title(tt_section s)
{
    switch (s) {
    case TT_SECTION_VEHICLE: return "Vehicle";
    case TT_SECTION_SOIL:    return "Soil";
    case TT_SECTION_TURN:    return "Turn";
    case TT_SECTION_MODEL:   return "Model";
    case TT_SECTION_COUNT:   break;
    }
    return "";
}

int fields_label_fit(const tt_param *p, int cols, bool utf8, char *out, size_t outlen)
{
    /* the abbreviations a reader of the paper knows, tried in turn */
    static const struct { const char *word, *shorter; } abbrev[] = {
        { "deformation", "deform." }, { "coefficient", "coeff." }, { "exponent", "expon." },
        { "sprocket", "sprkt." }, { "resistance", "resist." }, { "Frictional", "Frict." },
    };
    char label[160];
    snprintf(label, sizeof label, "%s", p->label);
    for (size_t k = 0;; k++) {
        textw_render(label, utf8, out, outlen);
        if (textw_width(out) <= cols || k == sizeof abbrev / sizeof abbrev[0])
            break;
        char *at = strstr(label, abbrev[k].word);
        if (!at)
            continue;
        char rest[160];
        snprintf(rest, sizeof rest, "%s", at + strlen(abbrev[k].word));
        snprintf(at, sizeof label - (size_t)(at - label), "%s%s", abbrev[k].shorter, rest);
    }
    return textw_cut(label, cols, utf8, out, outlen);
}

bool fields_differs(const tt_param *p, const tt_scenario *cur, const tt_scenario *ref)
{
    /* exact comparison on purpose: a value typed back to the preset's
     * shown digits may still differ in the last bits, and then it is a
     * change the saved file would record */
    return tt_param_get(cur, p) != tt_param_get(ref, p);
}

bool fields_any_differs(const tt_scenario *cur, const tt_scenario *ref)
{
    size_t n = 0;
    const tt_param *table = tt_param_table(&n);
    for (size_t i = 0; i < n; i++)
        if (fields_differs(&table[i], cur, ref)) return true;
    return false;
}
