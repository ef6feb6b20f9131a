/* tornado.c — the sensitivity view's tornado chart (tornado.h). */
#include "tornado.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render.h"

static int cmp_rank(const void *a, const void *b)
{
    const tornado_row *x = a, *y = b;
    const double ex = x->done && isfinite(x->elasticity) ? fabs(x->elasticity) : -1.0;
    const double ey = y->done && isfinite(y->elasticity) ? fabs(y->elasticity) : -1.0;
    if (ex != ey)
        return ex < ey ? 1 : -1;
    return strcmp(x->key, y->key);
}

void tornado_build(tornado *t, const tt_sensitivity *sens, const double (*minus)[TT_OUT_COUNT],
                   const double (*plus)[TT_OUT_COUNT], tt_output result)
{
    memset(t, 0, sizeof *t);
    t->result = result;
    const tt_output_info *o = tt_output_get(result);
    snprintf(t->unit, sizeof t->unit, "%s", o->unit);
    char val[40] = "?";
    if (sens->status == TT_OK || sens->status == TT_ERR_ACCURACY)
        snprintf(val, sizeof val, "%.4g%s%s", sens->value[result] / o->per, o->unit[0] ? " " : "", o->unit);
    snprintf(t->title, sizeof t->title, "Sensitivity of %s = %s to each input -/+ 10 %% (%s)", o->symbol, val, o->label);
    size_t inactive = 0;
    for (size_t i = 0; i < sens->count && t->nrows < TORNADO_MAX_ROWS; i++) {
        const tt_sensitivity_row *r = &sens->row[i];
        if (r->state == TT_SENSITIVITY_INACTIVE)
            inactive++;
        if (r->state != TT_SENSITIVITY_OK && r->state != TT_SENSITIVITY_PENDING && r->state != TT_SENSITIVITY_FAILED)
            continue;
        tornado_row *row = &t->row[t->nrows++];
        char shown[32];
        tt_param_format(r->param, &sens->scenario, shown, sizeof shown);
        snprintf(row->label, sizeof row->label, "%s %s", r->param->symbol, shown);
        snprintf(row->key, sizeof row->key, "%s", r->param->key);
        row->failed = r->state == TT_SENSITIVITY_FAILED;
        row->done = r->state == TT_SENSITIVITY_OK && !(isnan(minus[i][result]) && isnan(plus[i][result]));
        row->zero_input = r->value == 0.0;
        row->elasticity = r->out[result].elasticity;
        row->minus = minus[i][result] / o->per;
        row->plus = plus[i][result] / o->per;
        t->ndone += row->done || row->failed;
    }
    qsort(t->row, t->nrows, sizeof t->row[0], cmp_rank);
    int used = 0;
    if (t->ndone < t->nrows)
        used = snprintf(t->note, sizeof t->note, "computing: %zu of %zu inputs; ", t->ndone, t->nrows);
    snprintf(t->note + used, sizeof t->note - (size_t)used,
             "%zu inputs do not act here; e = (dy/y)/(dx/x)", inactive);
}

/* "+0.0284" with 3 significant digits, or "–" */
static void fmt_change(char *buf, size_t len, double v)
{
    if (!isfinite(v))
        snprintf(buf, len, "–");
    else if (v == 0.0)
        snprintf(buf, len, "0");
    else
        snprintf(buf, len, "%+#.3g", v);
}

void tornado_render(canvas *cv, const tornado *t)
{
    const int W = cv->w, H = cv->h;
    canvas_clear(cv);
    if (W < 20 || H < 3) {
        canvas_text(cv, 0, 0, "too small", -1);
        return;
    }
    canvas_text(cv, 0, 0, t->title, RENDER_COL_TITLE);
    /* columns: label | bars | "-0.0284 +0.0284 kN·m  e +0.540" */
    const int label_w = W >= 90 ? 22 : W >= 60 ? 16 : 12;
    const int text_w = W >= 60 ? 30 : 17;
    const int bar_w = W - label_w - text_w - 3;
    const int rows_avail = H - 3;    /* title, header, note */
    double scale = 0.0;
    for (size_t i = 0; i < t->nrows; i++) {
        if (!t->row[i].done)
            continue;
        if (isfinite(t->row[i].minus))
            scale = fmax(scale, fabs(t->row[i].minus));
        if (isfinite(t->row[i].plus))
            scale = fmax(scale, fabs(t->row[i].plus));
    }
    const int mid = label_w + 1 + bar_w / 2;
    /* a bar's side is the sign of the result's change, not of the input's
     * (a wider tread, +10 %, lowers the torque: its █ bar points left), so
     * the header says which bar is which input change, and the sides */
    char head[160];
    const char *unit = t->unit[0] ? t->unit : "ratio";
    snprintf(head, sizeof head, "▓ input -10 %%  █ input +10 %%: the result lower | higher (%s)", unit);
    if (canvas_text_width(cv->utf8, head) > W - label_w)
        snprintf(head, sizeof head, "▓ -10 %% █ +10 %%: lower | higher (%s)", unit);
    if (canvas_text_width(cv->utf8, head) > W - label_w)
        snprintf(head, sizeof head, "▓ input -10 %%  █ +10 %%");
    canvas_text(cv, label_w, 1, head, RENDER_COL_AXIS);
    size_t shown = 0;
    for (size_t i = 0; i < t->nrows && (int)shown < rows_avail; i++, shown++) {
        const tornado_row *r = &t->row[i];
        const int y = 2 + (int)shown;
        char lab[64];
        snprintf(lab, sizeof lab, "%s", r->label);
        canvas_text(cv, 0, y, lab, -1);
        for (int x = canvas_text_width(cv->utf8, lab); x < label_w; x++)
            canvas_put(cv, x, y, ' ', -1);
        canvas_put(cv, mid, y, 0x2502, RENDER_COL_AXIS);   /* the zero line */
        char txt[96];
        if (r->failed) {
            snprintf(txt, sizeof txt, "no valid point near this value");
        } else if (!r->done) {
            snprintf(txt, sizeof txt, "…");
        } else if (r->zero_input) {
            snprintf(txt, sizeof txt, "input is 0: ±10 %% changes nothing");
        } else {
            /* one bar per side, in cells; the side of each end follows its sign */
            const double ends[2] = { r->minus, r->plus };
            for (int e = 0; e < 2; e++) {
                if (!isfinite(ends[e]) || scale <= 0.0)
                    continue;
                const int len = (int)lround(fabs(ends[e]) / scale * (bar_w / 2));
                const int dir = ends[e] > 0 ? 1 : -1;
                const int col = ends[e] > 0 ? RENDER_COL_POS : RENDER_COL_NEG;
                for (int k = 1; k <= len; k++)
                    canvas_put(cv, mid + dir * k, y, cv->utf8 ? (e ? 0x2588 : 0x2593) : (e ? '@' : '#'), col);
            }
            char a[24], b[24], el[24];
            fmt_change(a, sizeof a, r->minus);
            fmt_change(b, sizeof b, r->plus);
            if (isfinite(r->elasticity))
                snprintf(el, sizeof el, "e %+.3f", r->elasticity);
            else
                snprintf(el, sizeof el, "e –");
            /* narrow: the changes only (the required part); wide: the elasticity too */
            if (W >= 60)
                snprintf(txt, sizeof txt, "%s %s  %s", a, b, el);
            else
                snprintf(txt, sizeof txt, "%s %s", a, b);
        }
        canvas_text(cv, label_w + bar_w + 3, y, txt, -1);
    }
    char note[300];
    if (shown < t->nrows)
        snprintf(note, sizeof note, "(%zu smaller not shown) %s", t->nrows - shown, t->note);
    else
        snprintf(note, sizeof note, "%s", t->note);
    canvas_text(cv, 0, H - 1, note, RENDER_COL_AXIS);
}
