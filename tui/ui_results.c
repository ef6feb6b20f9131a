/* ui_results.c — the results panel: R_s, ω_s and per track M_T, M_d, M,
 * T (the paper's model), then F_y and the E5 consistency gap (extensions),
 * plus kinematics and E1/E4 rows when the panel is tall. Every value is
 * finite here: without a valid result the panel shows why instead. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "textw.h"
#include "ui_parts.h"

static void fmt(char *b, size_t n, double v)
{
    if (!isfinite(v)) { snprintf(b, n, "-"); return; }
    double av = fabs(v);
    if (av != 0.0 && (av < 1e-3 || av >= 1e6)) { snprintf(b, n, "%.3e", v); return; }
    int dec = av >= 1000 ? 0 : av >= 100 ? 1 : av >= 10 ? 2 : 3;
    snprintf(b, n, "%.*f", dec, v);
}

typedef struct {
    WINDOW *w;
    const app_state *a;
    int width;
    bool wide;       /* room for a description column */
} res_ctx;

/* label, unit, outer, inner, description */
static void row2(const res_ctx *c, int y, const char *label, const char *unit, double o, double i,
                 const char *desc, bool ext)
{
    char vo[32], vi[32];
    fmt(vo, sizeof vo, o);
    fmt(vi, sizeof vi, i);
    bool u = c->a->caps.utf8;
    if (ext) ui_set(c->w, ui_attr(UI_ATTR_EXT));
    ui_put(c->w, y, 1, label, 5, u);
    ui_set(c->w, A_DIM);
    ui_put(c->w, y, 6, unit, 6, u);
    ui_set(c->w, ui_attr(UI_ATTR_VALUE));
    ui_put(c->w, y, 12 + 10 - textw_width(vo), vo, 10, u);
    ui_put(c->w, y, 23 + 10 - textw_width(vi), vi, 10, u);
    ui_set(c->w, A_DIM);
    if (c->wide) ui_put(c->w, y, 35, desc, c->width - 35, u);
    ui_set(c->w, A_NORMAL);
}

static void wrap(const res_ctx *c, int y, int h, const char *text)
{
    /* word wrap into rows y..h-1 */
    const char *p = text;
    int wd = c->width - 2;
    while (*p && y < h) {
        size_t n = textw_prefix_bytes(p, wd);
        if (p[n]) {
            size_t sp = n;
            while (sp > 0 && p[sp] != ' ') sp--;
            if (sp > 0) n = sp;
        }
        char line[512];
        snprintf(line, sizeof line, "%.*s", (int)n, p);
        ui_put(c->w, y++, 1, line, wd, c->a->caps.utf8);
        p += n;
        while (*p == ' ') p++;
    }
}

void ui_paint_results(WINDOW *w, const app_state *a)
{
    int h = getmaxy(w), wd = getmaxx(w);
    werase(w);
    res_ctx c = { w, a, wd, wd >= 60 };
    bool u = a->caps.utf8;
    const tt_result *r = &a->result;
    ui_set(w, ui_attr(UI_ATTR_HEADING));
    ui_put(w, 0, 1, "Results — paper's model (9)–(22)", wd - 2, u);
    ui_set(w, A_NORMAL);
    if (!a->result_ok) {
        ui_set(w, ui_attr(UI_ATTR_ERROR));
        ui_put(w, 1, 1, "No results:", wd - 2, u);
        ui_set(w, A_NORMAL);
        wrap(&c, 2, h, a->result_error);
        return;
    }
    char t[256], v1[32], v2[32];
    bool pred = r->predicted;
    if (r->straight) snprintf(v1, sizeof v1, "∞ (straight)");
    else { fmt(v1, sizeof v1, r->turning_radius); strcat(v1, " m"); }
    fmt(v2, sizeof v2, r->yaw_rate);
    snprintf(t, sizeof t, "R_s %s   ω_s %s rad/s%s", v1, v2, pred ? " [E4]" : "");
    if (pred) ui_set(w, ui_attr(UI_ATTR_EXT));
    ui_put(w, 1, 1, t, wd - 2, u);
    ui_set(w, A_NORMAL);
    ui_set(w, A_DIM);
    ui_put(w, 2, 12 + 5, "outer", 5, u);
    ui_put(w, 2, 23 + 5, "inner", 5, u);
    ui_set(w, A_NORMAL);
    const tt_track_result *o = &r->outer, *in = &r->inner;
    const char *knm = u ? "kN·m" : "kN*m";
    row2(&c, 3, "M_T", knm, o->MT / 1e3, in->MT / 1e3, "moment of lateral shear resistance (9)", false);
    row2(&c, 4, "M_d", knm, o->Md / 1e3, in->Md / 1e3, "bulldozing moment (18)-(19)", false);
    row2(&c, 5, "M", knm, o->M / 1e3, in->M / 1e3, "resultant M_T + M_d (20)", false);
    bool e1 = a->cur.model.motion_resistance;
    row2(&c, 6, "T", knm, o->T / 1e3, in->T / 1e3,
         e1 ? "sprocket torque, with motion resistance [E1]" : "sprocket torque (21)-(22)", e1);
    int y = 7;
    if (y < h) {
        ui_set(w, ui_attr(UI_ATTR_EXT));
        ui_put(w, y++, 1, "Extensions [ext] — not in the paper:", wd - 2, u);
        ui_set(w, A_NORMAL);
    }
    if (y < h) row2(&c, y++, "F_y", "kN", o->Fy / 1e3, in->Fy / 1e3, "shear thrust (+) / braking (-)", true);
    if (y < h) row2(&c, y++, "gap", "%", 100 * o->gap_relative, 100 * in->gap_relative,
                    "E5: |F_y| against T/r, relative", true);
    /* tall panel: kinematics and the other extensions */
    if (y < h) row2(&c, y++, "V", "m/s", o->ground_speed, in->ground_speed, "track ground speeds", false);
    if (y < h) row2(&c, y++, "σ", "", o->slip, in->slip, pred ? "slip / skid predicted [E4]" : "slip / skid used",
                    pred);
    if (y < h && e1)
        row2(&c, y++, "R", "kN", o->motion_resistance / 1e3, in->motion_resistance / 1e3,
             "motion resistance [E1]", true);
    if (y < h && pred) {
        char s0[32];
        fmt(s0, sizeof s0, r->offset_s0);
        snprintf(t, sizeof t, "s_0 %s m   residual %.1e  [E4]", s0, r->residual);
        ui_set(w, ui_attr(UI_ATTR_EXT));
        ui_put(w, y++, 1, t, wd - 2, u);
        ui_set(w, A_NORMAL);
    }
    if (y < h) {
        snprintf(t, sizeof t, "accuracy: est. rel. error %.1e (tol %.0e)%s", r->max_relative_error,
                 a->cur.model.tolerance, r->status == TT_ERR_ACCURACY ? " NOT REACHED" : "");
        ui_set(w, r->status == TT_ERR_ACCURACY ? ui_attr(UI_ATTR_ERROR) : A_DIM);
        ui_put(w, y++, 1, t, wd - 2, u);
        ui_set(w, A_NORMAL);
    }
}
