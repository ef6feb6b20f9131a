/* layout.c — panel geometry. */
#include "layout.h"

static layout_rect rect(int y, int x, int h, int w)
{
    layout_rect r = { y, x, h, w };
    return r;
}

void layout_compute(int lines, int cols, bool full_plot, layout *out)
{
    *out = (layout){ 0 };
    out->lines = lines;
    out->cols = cols;
    if (lines < LAYOUT_MIN_LINES || cols < LAYOUT_MIN_COLS) {
        out->too_small = true;
        return;
    }
    if (full_plot) {
        out->full_plot = true;
        out->plot = rect(0, 0, lines - 1, cols);
        out->status = rect(lines - 1, 0, 1, cols);
        return;
    }
    int body_y = 1, body_h = lines - 5;
    /* The parameter panel needs ~42 columns for label, value and unit;
     * from 170 columns it also shows each field's short hint (narrower, a
     * hint would be cut to a few letters: better give the room to the
     * results and the plot). */
    int pw = 42;
    if (cols >= 170) {
        pw = cols * 45 / 100;
        if (pw > 96) pw = 96;
        out->inline_hints = true;
    } else if (cols >= 100) {
        pw = 44;   /* the results keep 56 columns: a baseline's value beside each row */
    }
    int rw = cols - pw;
    /* Results need 10 rows; tall terminals get the extension rows too. */
    int rh = body_h >= 36 ? 15 : 10;
    out->title = rect(0, 0, 1, cols);
    out->params = rect(body_y, 0, body_h, pw);
    out->results = rect(body_y, pw, rh, rw);
    out->plot = rect(body_y + rh, pw, body_h - rh, rw);
    out->hint = rect(lines - 4, 0, 2, cols);
    out->status = rect(lines - 2, 0, 1, cols);
    out->keybar = rect(lines - 1, 0, 1, cols);
}
