/* ui_explain.c — the explain page (explain.h) over the panels: the
 * derivation of one result, wrapped to the terminal's width (a long line
 * continues under its own text), scrolled with j/k. The number each step
 * arrives at is drawn bold, so it reads from the back of a lecture hall;
 * the title, the field hint, the status line and a key line of its own
 * stay around it. */
#include <stdio.h>
#include <string.h>

#include "textw.h"
#include "ui_parts.h"

#define EXPLAIN_ROWS 512

typedef struct {
    unsigned short line;   /* index into the page */
    unsigned short from;   /* byte offset of the row in the line's text */
    unsigned short len;    /* bytes */
    unsigned short indent; /* columns before the text (continuation rows) */
} ex_row;

/* The lines as they will be drawn: transliterated on a terminal that is
 * not UTF-8 ("σ_o" is "sigma_o" there), so rows are cut where the drawn
 * text really ends. */
#define EXPLAIN_DRAWN_MAX (2 * EXPLAIN_LINE_MAX)
static char ex_drawn[EXPLAIN_MAX_LINES][EXPLAIN_DRAWN_MAX];

static const char *drawn(const explain_page *pg, size_t i, bool utf8)
{
    if (utf8) return pg->line[i].text;
    return textw_render(pg->line[i].text, false, ex_drawn[i], sizeof ex_drawn[i]);
}

/* A paragraph of prose the page writes over several lines under its text
 * column ("with s_0 = 0 the front half ... and the rear" / "half away from
 * it, ..."): where one of its lines does not fit, it is joined into its
 * first line (texts[i]) and wrapped as one, the others absorbed (NULL), so
 * a narrow window shows no orphan words. Lines that fit stay as written. */
static char ex_joined[EXPLAIN_MAX_LINES][4 * EXPLAIN_DRAWN_MAX];

static size_t lead_of(const char *t) { return strspn(t, " "); }

static void join_paragraphs(const explain_page *pg, const char **texts, int width)
{
    for (size_t i = 0; i < pg->n; i++) {
        if (!texts[i] || pg->line[i].kind != EXPLAIN_TEXT || lead_of(texts[i]) < 4 || !texts[i][lead_of(texts[i])])
            continue;
        const size_t lead = lead_of(texts[i]);
        size_t j = i + 1;
        bool cut = textw_width(texts[i]) > width;
        while (j < pg->n && pg->line[j].kind == EXPLAIN_TEXT && lead_of(texts[j]) == lead && texts[j][lead] &&
               texts[j][lead] != '(') {
            cut = cut || textw_width(texts[j]) > width;
            j++;
        }
        if (j == i + 1 || !cut)
            continue;
        char *out = ex_joined[i];
        size_t used = (size_t)snprintf(out, sizeof ex_joined[i], "%s", texts[i]);
        for (size_t k = i + 1; k < j; k++) {
            if (used < sizeof ex_joined[i])
                used += (size_t)snprintf(out + used, sizeof ex_joined[i] - used, " %s", texts[k] + lead);
            texts[k] = NULL;
        }
        texts[i] = out;
        i = j - 1;
    }
}

/* Cut every line into rows of at most `width` columns, at blanks where
 * possible; continuation rows start under the line's own text. */
static size_t layout_rows(const explain_page *pg, const char *const *texts, int width, ex_row *rows, size_t max)
{
    size_t n = 0;
    for (size_t i = 0; i < pg->n && n < max; i++) {
        const char *t = texts[i];
        if (!t)
            continue;                 /* joined into the line above */
        size_t len = strlen(t), at = 0;
        size_t lead = 0;
        while (t[lead] == ' ') lead++;
        /* continuation indent: after the equation-number column of a step
         * ("  (18)      N_phi = ..."), else two in from the line's own text */
        int cont = pg->line[i].kind == EXPLAIN_HEADING ? 2 : (int)lead + (lead == 2 && t[lead] == '(' ? 12 : 2);
        if (cont > width / 2) cont = 2;
        bool first = true;
        do {
            int ind = first ? 0 : cont;
            int room = width - ind;
            if (room < 10) room = 10;
            size_t take = textw_prefix_bytes(t + at, room);
            if (t[at + take]) {   /* break at a blank */
                size_t sp = take;
                while (sp > 0 && t[at + sp] != ' ') sp--;
                if (sp > 0) take = sp;
            }
            rows[n++] = (ex_row){ (unsigned short)i, (unsigned short)at, (unsigned short)take, (unsigned short)ind };
            at += take;
            while (t[at] == ' ') at++;
            first = false;
        } while (at < len && n < max);
    }
    return n;
}

/* Draw one row, scrolled `left` columns; of a step line, the part from
 * the last " = " on (the number it arrives at) in bold. */
static void draw_row(WINDOW *w, int y, int x, int maxw, const explain_line *l, const char *text, const ex_row *r,
                     int left, bool utf8)
{
    char row[EXPLAIN_DRAWN_MAX + 64];
    int ind = r->indent < 60 ? r->indent : 60;
    memset(row, ' ', (size_t)ind);
    snprintf(row + ind, sizeof row - (size_t)ind, "%.*s", (int)r->len, text + r->from);
    long bold = -1;   /* byte in row where bold starts */
    if (l->kind == EXPLAIN_STEP) {
        const char *last = NULL;
        for (const char *p = strstr(text, " = "); p; p = strstr(p + 1, " = ")) last = p + 3;
        long at = last ? (long)(last - text) - (long)r->from : -1;
        if (last && at < (long)r->len) bold = at < 0 ? ind : ind + at;
    }
    size_t skip = textw_prefix_bytes(row, left);
    const char *s = row + skip;
    if (bold >= 0 && (size_t)bold < skip) bold = (long)skip;
    if (bold < 0) {
        ui_put(w, y, x, s, maxw - x, utf8);
        return;
    }
    char head[EXPLAIN_DRAWN_MAX + 64];
    snprintf(head, sizeof head, "%.*s", (int)((size_t)bold - skip), s);
    int used = ui_put(w, y, x, head, maxw - x, utf8);
    ui_set(w, ui_attr(UI_ATTR_VALUE));
    ui_put(w, y, x + used, row + bold, maxw - x - used, utf8);
    ui_set(w, A_NORMAL);
}

int ui_explain_left(const app_state *a)
{
    /* wide terminals keep the parameter form beside the page, so the
     * fields a derivation uses stay in view while they are stepped */
    return a->lay.cols >= 150 ? a->lay.params.w : 0;
}

void ui_paint_explain(WINDOW *w, app_state *a)
{
    werase(w);
    const explain_page *pg = a->explain;
    int top = a->lay.title.h, h = a->lay.hint.y - top, x0 = ui_explain_left(a);
    int wd = getmaxx(w) - x0;
    if (!pg || h < 3 || wd < 20) return;
    static ex_row rows[EXPLAIN_ROWS];
    const char *texts[EXPLAIN_MAX_LINES];
    for (size_t i = 0; i < pg->n; i++) texts[i] = drawn(pg, i, a->caps.utf8);
    join_paragraphs(pg, texts, wd - 4);
    size_t n = layout_rows(pg, texts, wd - 4, rows, EXPLAIN_ROWS);
    int body = h - 1;
    int maxtop = (int)n - body;
    if (maxtop < 0) maxtop = 0;
    if (a->explain_top > maxtop) a->explain_top = maxtop;
    if (a->explain_top < 0) a->explain_top = 0;
    ui_set(w, ui_attr(UI_ATTR_HEADING));
    char title[260];
    snprintf(title, sizeof title, "Explain %s", pg->title);
    ui_put(w, top, x0 + 2, title, wd - 4, a->caps.utf8);
    ui_set(w, A_NORMAL);
    for (int k = 0; k < body; k++) {
        size_t i = (size_t)(a->explain_top + k);
        if (i >= n) break;
        const explain_line *l = &pg->line[rows[i].line];
        if (l->kind == EXPLAIN_HEADING) ui_set(w, ui_attr(UI_ATTR_HEADING));
        draw_row(w, top + 1 + k, x0 + 2, x0 + wd - 2, l, texts[rows[i].line], &rows[i], a->explain_left, a->caps.utf8);
        ui_set(w, A_NORMAL);
    }
    /* how much is left, where the key line cannot say it */
    if (a->explain_top > 0) mvwaddstr(w, top + 1, x0 + wd - 1, "^");
    if (a->explain_top < maxtop) mvwaddstr(w, top + body, x0 + wd - 1, "v");
}

void ui_paint_explain_hint(WINDOW *w, const app_state *a)
{
    /* over the first row of the usual hint (the field's range and default stay below) */
    const tt_param *p = a->mode == APP_MODE_EDIT && a->editing ? a->editing : fields_selected(&a->form);
    if (!p || a->mode != APP_MODE_NORMAL) return;
    char v[96], t[400];
    tt_param_format(p, &a->cur, v, sizeof v);
    snprintf(t, sizeof t, "Field %s %s = %s (%s): Tab/Shift-Tab another, +/- step, Enter edit; the page follows",
             p->label, p->symbol, v, p->key);
    wmove(w, 0, 0);
    wclrtoeol(w);
    ui_put(w, 0, 0, t, getmaxx(w), a->caps.utf8);
}

void ui_paint_explain_keybar(WINDOW *w, const app_state *a)
{
    int wd = getmaxx(w);
    werase(w);
    ui_set(w, ui_attr(UI_ATTR_BAR));
    ui_fill_row(w, 0, 0, wd);
    char t[200];
    snprintf(t, sizeof t, " j/k PgUp/PgDn scroll  n/N next result  Tab field  +/- step  : command  u undo  Esc close");
    ui_put(w, 0, 0, t, wd, a->caps.utf8);
    ui_set(w, A_NORMAL);
}
