/* ui_results.c — the results panel. Every row says whose it is: the
 * paper's model (9)-(22) plain, extensions in the extension colour with
 * their tag (E1 motion resistance, E2/E3 Bekker and slip sinkage, E4
 * predicted kinematics, E5 the consistency gap) — in a description column
 * when the panel is wide, in a short tag column when it is narrow, so the
 * distinction survives monochrome terminals. Rows come in order of
 * importance and are painted while there is room. Every value is finite
 * here: without a valid result the panel shows why instead. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "batch_write.h"
#include "bekker.h"
#include "textw.h"
#include "track.h"
#include "ui_parts.h"

static void fmt(char *b, size_t n, double v)
{
    if (!isfinite(v)) { snprintf(b, n, "-"); return; }
    double av = fabs(v);
    if (av != 0.0 && (av < 1e-3 || av >= 1e6)) { snprintf(b, n, "%.3e", v); return; }
    int dec = av >= 1000 ? 0 : av >= 100 ? 1 : av >= 10 ? 2 : 3;
    snprintf(b, n, "%.*f", dec, v);
}

/* With a baseline pinned every two-track row also shows the change in %,
 * and as the panel widens the baseline's value and the absolute change:
 *   BASE_COMPACT  label unit  now chg%  now chg%              (38 columns)
 *   BASE_VALUE    label unit  now base chg%  now base chg%    (from 54)
 *   BASE_FULL     label unit  now base chg chg%  (twice)      (from 68) */
typedef enum { BASE_NONE, BASE_COMPACT, BASE_VALUE, BASE_FULL } base_cols;

typedef struct {
    WINDOW *w;
    const app_state *a;
    int width, height;
    int y;           /* next free row */
    bool wide;       /* room for a description column */
    const tt_result *base;   /* the baseline, or NULL */
    base_cols bcols;
    bool optional;   /* rows shown only when there is room (tail_rows) */
    bool dropped;    /* a row that is not optional found no room: marked */
} res_ctx;

#define BASE_W 7     /* columns of a number in the baseline layouts */

static int base_track_width(base_cols b) { return b == BASE_FULL ? 4 * BASE_W : b == BASE_VALUE ? 3 * BASE_W : 0; }

/* The change in %, at most 7 columns: "+54.0%", "-100%", "n/a" where the baseline is 0. */
static void pct(char *b, size_t n, double now, double base)
{
    double p = batch_change_percent(now, base);
    if (!isfinite(p)) snprintf(b, n, "n/a");
    else if (fabs(p) < 0.05) snprintf(b, n, "0.0%%");   /* rounds to nothing: no sign, never "-0.0%" */
    else if (fabs(p) < 99.95) snprintf(b, n, "%+.1f%%", p);
    else if (fabs(p) < 9999.5) snprintf(b, n, "%+.0f%%", p);
    else snprintf(b, n, "%+.0e%%", p);
}

static bool room(res_ctx *c)
{
    if (c->y < c->height) return true;
    if (!c->optional) c->dropped = true;
    return false;
}

static void put_right(res_ctx *c, int y, int x, int w, const char *text)
{
    ui_put(c->w, y, x + w - textw_width(text), text, w, c->a->caps.utf8);
}

/* One track's numbers of a row against the baseline, from column x. */
static int base_numbers(res_ctx *c, int y, int x, double now, double base, bool percent)
{
    char v[32];
    bool have = isfinite(base);
    fmt(v, sizeof v, now);
    ui_set(c->w, ui_attr(UI_ATTR_VALUE));
    put_right(c, y, x, BASE_W, v);
    ui_set(c->w, A_NORMAL);
    x += BASE_W;
    if (c->bcols != BASE_COMPACT) {
        fmt(v, sizeof v, base);
        put_right(c, y, x, BASE_W, have ? v : "");
        x += BASE_W;
    }
    /* a change within the last bits of the numbers (a mirrored turn) is none */
    double d = now - base;
    if (fabs(d) <= 1e-9 * fmax(fabs(now), fabs(base)) || (percent && fabs(d) < 0.05)) d = 0.0;
    if (c->bcols == BASE_FULL) {
        if (percent) snprintf(v, sizeof v, d == 0.0 ? "0.0" : "%+.1f", d);   /* no sign on nothing */
        else fmt(v, sizeof v, d);
        if (have && !percent && d > 0) { memmove(v + 1, v, strlen(v) + 1); v[0] = '+'; }
        put_right(c, y, x, BASE_W, have ? v : "");
        x += BASE_W;
    }
    /* a quantity in % changes by percentage points, not by a % of itself */
    if (percent && c->bcols == BASE_FULL) snprintf(v, sizeof v, "pp");
    else if (percent) snprintf(v, sizeof v, d == 0.0 ? "0.0pp" : fabs(d) < 9.95 ? "%+.1fpp" : "%+.0fpp", d);
    else pct(v, sizeof v, now, base);
    put_right(c, y, x, BASE_W, have ? v : "");
    return x + BASE_W;
}

/* label, unit, outer, inner (and the baseline's, NAN for none),
 * description; tag = "E4" etc. for an extension, NULL for the paper's model */
static void row2(res_ctx *c, const char *label, const char *unit, double o, double i, double bo, double bi,
                 const char *desc, const char *tag)
{
    if (!room(c)) return;
    int y = c->y++;
    char vo[32], vi[32];
    fmt(vo, sizeof vo, o);
    fmt(vi, sizeof vi, i);
    bool u = c->a->caps.utf8;
    if (tag) ui_set(c->w, ui_attr(UI_ATTR_EXT));
    if (c->bcols != BASE_NONE) {
        bool compact = c->bcols == BASE_COMPACT;
        ui_put(c->w, y, 1, label, compact ? 4 : 5, u);
        ui_set(c->w, A_DIM);
        ui_put(c->w, y, compact ? 5 : 6, unit, compact ? 5 : 6, u);
        ui_set(c->w, A_NORMAL);
        bool percent = strcmp(unit, "%") == 0;
        int x = base_numbers(c, y, compact ? 10 : 12, o, bo, percent);
        if (isfinite(i) || isfinite(bi))   /* R_s, ω_s: one value */
            x = base_numbers(c, y, x + (compact ? 0 : 1), i, bi, percent);
        else
            x += base_track_width(c->bcols) + 1;
        if (c->wide && c->width - x > 24) {
            char d[256];
            snprintf(d, sizeof d, "%s%s%s%s", desc, tag ? " [" : "", tag ? tag : "", tag ? "]" : "");
            ui_set(c->w, tag ? ui_attr(UI_ATTR_EXT) : A_DIM);
            ui_put(c->w, y, x + 2, d, c->width - x - 2, u);
        }
        ui_set(c->w, A_NORMAL);
        return;
    }
    ui_put(c->w, y, 1, label, 5, u);
    ui_set(c->w, A_DIM);
    ui_put(c->w, y, 6, unit, 6, u);
    ui_set(c->w, ui_attr(UI_ATTR_VALUE));
    ui_put(c->w, y, 12 + 10 - textw_width(vo), vo, 10, u);
    ui_put(c->w, y, 23 + 10 - textw_width(vi), vi, 10, u);
    if (c->wide) {
        char d[256];
        snprintf(d, sizeof d, "%s%s%s%s", desc, tag ? " [" : "", tag ? tag : "", tag ? "]" : "");
        ui_set(c->w, tag ? ui_attr(UI_ATTR_EXT) : A_DIM);
        ui_put(c->w, y, 35, d, c->width - 35, u);
    } else if (tag) {
        ui_set(c->w, ui_attr(UI_ATTR_EXT));
        ui_put(c->w, y, 34, tag, c->width - 34, u);
    }
    ui_set(c->w, A_NORMAL);
}

/* The baseline's value of a track field (display units), NAN without one. */
#define BO(field, per) (c->base ? c->base->outer.field / (per) : NAN)
#define BI(field, per) (c->base ? c->base->inner.field / (per) : NAN)

static void line(res_ctx *c, attr_t attr, const char *text)
{
    if (!room(c)) return;
    ui_set(c->w, attr);
    ui_put(c->w, c->y++, 1, text, c->width - 2, c->a->caps.utf8);
    ui_set(c->w, A_NORMAL);
}

static void wrap(res_ctx *c, attr_t attr, const char *text)
{
    const char *p = text;
    int wd = c->width - 2;
    while (*p && room(c)) {
        size_t n = textw_prefix_bytes(p, wd);
        if (p[n]) {
            size_t sp = n;
            while (sp > 0 && p[sp] != ' ') sp--;
            if (sp > 0) n = sp;
        }
        char buf[512];
        snprintf(buf, sizeof buf, "%.*s", (int)n, p);
        line(c, attr, buf);
        p += n;
        while (*p == ' ') p++;
    }
}

static void radius_text(const tt_result *r, char *b, size_t n)
{
    if (r->straight) { snprintf(b, n, "∞ (straight)"); return; }
    fmt(b, n, r->turning_radius);
    strncat(b, " m", n - strlen(b) - 1);
}

static void column_header(res_ctx *c)
{
    if (!room(c)) return;
    bool u = c->a->caps.utf8;
    ui_set(c->w, A_DIM);
    if (c->bcols == BASE_NONE) {
        ui_put(c->w, c->y, 12 + 5, "outer", 5, u);
        ui_put(c->w, c->y, 23 + 5, "inner", 5, u);
    } else {
        static const char *const heads[] = { "base", "chg", "chg%" };
        bool compact = c->bcols == BASE_COMPACT;
        int x = compact ? 10 : 12;
        for (int t = 0; t < 2; t++) {
            put_right(c, c->y, x, BASE_W, t ? "inner" : "outer");
            x += BASE_W;
            int extra = compact ? 1 : base_track_width(c->bcols) / BASE_W - 1;
            for (int k = 0; k < extra; k++) {
                const char *h = compact ? heads[2] : heads[k == extra - 1 ? 2 : k];
                put_right(c, c->y, x, BASE_W, h);
                x += BASE_W;
            }
            if (!compact) x++;
        }
    }
    ui_set(c->w, A_NORMAL);
    c->y++;
}

/* The rows of a short panel (LAYOUT: 10) are all taken by the paper's
 * rows and E5's F_y and gap: R_s and ω_s get rows of their own only in a
 * taller one. */
#define RES_KIN_ROWS_FROM 12

/* R_s and ω_s against the baseline: one line when narrow or short, rows
 * when wide and tall. */
static void kinematics_vs_base(res_ctx *c, const tt_result *r)
{
    const tt_result *b = c->base;
    double rs = r->straight ? NAN : r->turning_radius, brs = b->straight ? NAN : b->turning_radius;
    if (c->bcols == BASE_COMPACT || c->height < RES_KIN_ROWS_FROM) {
        if (!room(c)) return;
        char t[320], v1[48], v2[32], p1[16], p2[16], b1[48], b2[32];
        radius_text(r, v1, sizeof v1);
        fmt(v2, sizeof v2, r->yaw_rate);
        pct(p1, sizeof p1, rs, brs);
        pct(p2, sizeof p2, r->yaw_rate, b->yaw_rate);
        radius_text(b, b1, sizeof b1);
        fmt(b2, sizeof b2, b->yaw_rate);
        snprintf(t, sizeof t, "R_s %s (base %s) %s   ω_s %s rad/s (base %s) %s", v1, b1, p1, v2, b2, p2);
        if (textw_width(t) > c->width - 2) {   /* the baseline's without the units */
            fmt(v1, sizeof v1, rs);
            fmt(b1, sizeof b1, brs);
            snprintf(t, sizeof t, "R_s %s base %s %s  ω_s %s base %s %s", r->straight ? "∞" : v1,
                     b->straight ? "∞" : b1, p1, v2, b2, p2);
            radius_text(r, v1, sizeof v1);
        }
        if (c->bcols == BASE_COMPACT || textw_width(t) > c->width - 2)   /* no room for the baseline's */
            snprintf(t, sizeof t, "R_s %s %s  ω_s %s %s", v1, p1, v2, p2);
        if (textw_width(t) > c->width - 2) {   /* no room for the units */
            fmt(v1, sizeof v1, rs);
            snprintf(t, sizeof t, "R_s %s %s  ω_s %s %s", r->straight ? "∞" : v1, p1, v2, p2);
        }
        line(c, A_NORMAL, t);
        return;
    }
    row2(c, "R_s", "m", rs, NAN, brs, NAN, "turning radius (16)", NULL);
    row2(c, "ω_s", "rad/s", r->yaw_rate, NAN, b->yaw_rate, NAN, "yaw rate (17)", NULL);
}

/* Z_0 in use when it is not simply the given one (E2 Bekker, E3 slip-sinkage) */
static void sinkage_row(res_ctx *c)
{
    const tt_scenario *s = &c->a->cur;
    if (s->model.sinkage_source != TT_SINKAGE_BEKKER) return;
    const tt_result *r = &c->a->result;
    bool e3 = s->soil.sinkage_exponent_slip != 0.0;
    row2(c, "Z_0", "cm", 100 * r->outer.sinkage, 100 * r->inner.sinkage, BO(sinkage, 0.01), BI(sinkage, 0.01),
         e3 ? "sinkage from Bekker with slip-sinkage" : "sinkage from Bekker's n, k_c, k_φ",
         e3 ? "E2+3" : "E2");
    /* E2: textbook values give millimetres under a harvester; say so */
    const double z = fmin(r->outer.sinkage, r->inner.sinkage);
    if (room(c) && tt_bekker_sinkage_note(z, NULL, 0) > 0) {
        char note[96];       /* the short form; batch prints tt_bekker_sinkage_note in full */
        snprintf(note, sizeof note, "E2: Z_0 %.2g mm is implausibly small: measure Z_0", 1e3 * z);
        line(c, ui_attr(UI_ATTR_ERROR), note);
    }
}

/* E6: after :measure, the measured torques of the run entered at this
 * operating point and how far the model's prediction is from them. */
static void field_rows(res_ctx *c)
{
    const app_field_point *f = &c->a->field;
    if (f->runs == 0 || !room(c)) return;
    const char *knm = c->a->caps.utf8 ? "kN·m" : "kN*m";
    if (f->run == 0) {
        char t[128];
        snprintf(t, sizeof t, "E6: %zu run%s, none at this point", f->runs, f->runs == 1 ? "" : "s");
        line(c, A_DIM, t);
        return;
    }
    char desc[96];
    snprintf(desc, sizeof desc, "measured, run %zu%s", f->run, f->matches > 1 ? " (the last here)" : "");
    row2(c, "T_m", knm, f->has_outer ? f->meas_outer / 1e3 : NAN, f->has_inner ? f->meas_inner / 1e3 : NAN, NAN, NAN,
         desc, "E6");
    if (!f->pred_ok) {
        char t[300];
        snprintf(t, sizeof t, "E6: run %zu not predicted: %s", f->run, f->why);
        line(c, ui_attr(UI_ATTR_ERROR), t);
        return;
    }
    double eo = f->has_outer ? 100 * (f->pred_outer - f->meas_outer) / f->meas_outer : NAN;
    double ei = f->has_inner ? 100 * (f->pred_inner - f->meas_inner) / f->meas_inner : NAN;
    row2(c, "err", "%", eo, ei, NAN, NAN, "predicted against measured (as :fieldcheck)", "E6");
}

static void paper_rows(res_ctx *c, const tt_result *r)
{
    const char *knm = c->a->caps.utf8 ? "kN·m" : "kN*m";
    row2(c, "M_T", knm, r->outer.MT / 1e3, r->inner.MT / 1e3, BO(MT, 1e3), BI(MT, 1e3),
         "moment of lateral shear resistance (9)", NULL);
    row2(c, "M_d", knm, r->outer.Md / 1e3, r->inner.Md / 1e3, BO(Md, 1e3), BI(Md, 1e3), "bulldozing moment (18)-(19)", NULL);
    row2(c, "M", knm, r->outer.M / 1e3, r->inner.M / 1e3, BO(M, 1e3), BI(M, 1e3), "resultant M_T + M_d (20)", NULL);
    bool e1 = c->a->cur.model.motion_resistance;
    row2(c, "T", knm, r->outer.T / 1e3, r->inner.T / 1e3, BO(T, 1e3), BI(T, 1e3),
         e1 ? "sprocket torque (21)-(22) with motion resistance" : "sprocket torque (21)-(22)",
         e1 ? "E1" : NULL);
    field_rows(c);
}

/* The loads and the pressure along the tracks, when the scenario moves
 * them off the paper's W/2 uniform (docs/model.md §12). */
static void load_rows(res_ctx *c)
{
    const app_state *a = c->a;
    if (!tt_track_loads_in_play(&a->cur))
        return;
    const tt_result *r = &a->result;
    row2(c, "W", "kN", r->outer.normal_load / 1e3, r->inner.normal_load / 1e3, BO(normal_load, 1e3),
         BI(normal_load, 1e3), "normal load with load transfer", "load");
    const tt_pressure *po = &r->outer.state.profile, *pi = &r->inner.state.profile;
    const tt_result *b = c->base;
    row2(c, "p_pk", "kPa", r->outer.pressure * tt_pressure_peak(po) / 1e3,
         r->inner.pressure * tt_pressure_peak(pi) / 1e3,
         b ? b->outer.pressure * tt_pressure_peak(&b->outer.state.profile) / 1e3 : NAN,
         b ? b->inner.pressure * tt_pressure_peak(&b->inner.state.profile) / 1e3 : NAN,
         tt_pressure_is_uniform(po) ? "ground pressure, uniform" :
         po->wheels > 0 ? "peak p, under the wheels" : "peak p, linear trend", "load");
    if (room(c) && !tt_pressure_is_uniform(po)) {
        char t[160], e[32], lo[32], li[32];
        fmt(e, sizeof e, 100 * r->loads.centre);
        fmt(lo, sizeof lo, po->hi - po->lo);
        fmt(li, sizeof li, pi->hi - pi->lo);
        if (c->wide)
            snprintf(t, sizeof t, "load resultant %s cm ahead; contact %s / %s m  [load]", e, lo, li);
        else
            snprintf(t, sizeof t, "e %s cm, contact %s/%s m", e, lo, li);
        line(c, ui_attr(UI_ATTR_EXT), t);
    }
}

/* "T_o 0.526 ± 0.041 kN·m (90 %: 0.46–0.59)" of one result's Monte Carlo. */
static void spread_line(res_ctx *c, const tt_uncertainty_summary *sum, tt_output k, const char *label)
{
    const tt_uncertainty_stat *st = &sum->stat[k];
    const tt_output_info *o = tt_output_get(k);
    const char *sym = label ? label : o->symbol;
    const bool u = c->a->caps.utf8;
    const char *unit = u ? o->unit : (k >= TT_OUT_MT_OUTER && k <= TT_OUT_T_INNER ? "kN*m" : o->unit);
    char m[32], sd[32], lo[32], hi[32], t[200];
    fmt(m, sizeof m, st->mean / o->per);
    fmt(sd, sizeof sd, st->sd / o->per);
    fmt(lo, sizeof lo, st->q05 / o->per);
    fmt(hi, sizeof hi, st->q95 / o->per);
    if (st->n == 0)
        snprintf(t, sizeof t, "%s: no sample gave a result", sym);
    else
        snprintf(t, sizeof t, "%s %s %s %s%s%s (90 %%: %s%s%s)", sym, m, u ? "±" : "+-", sd, unit[0] ? " " : "",
                 unit, lo, u ? "–" : "..", hi);
    line(c, ui_attr(UI_ATTR_VALUE), t);
}

/* The Monte Carlo of the inputs' spreads ([uncertainty], :uncertain),
 * computed while the keyboard is idle (analysis.h). */
static void uncertainty_rows(res_ctx *c)
{
    const app_state *a = c->a;
    if (tt_spread_count(&a->meta.spreads) == 0 || !room(c) || !a->an)
        return;
    analysis_request rq;
    state_analysis_request(a, &rq);
    const analysis *an = a->an;
    char t[256];
    const bool now = analysis_current(an, &rq) && an->mc_begun;
    if (now && an->mc_status != TT_OK) {
        snprintf(t, sizeof t, "uncertainty: %.200s", an->mc_error);
        line(c, ui_attr(UI_ATTR_ERROR), t);
        return;
    }
    if (!now || !an->mc_done) {
        size_t n = 0, rows;
        const tt_param *tab = tt_param_table(&rows);
        for (size_t i = 0; i < rows && i < TT_SPREAD_MAX_KEYS; i++)
            n += a->meta.spreads.sd[i] > 0.0 && tt_param_is_active(&a->cur, &tab[i]);
        snprintf(t, sizeof t, "spreads of %zu inputs: Monte Carlo %zu of %d samples…", n, now ? an->run.done : 0,
                 ANALYSIS_SAMPLES);
        line(c, A_DIM, t);
        return;
    }
    const size_t bad = an->sum.done - an->sum.stat[TT_OUT_T_OUTER].n;
    snprintf(t, sizeof t, "with the inputs' spreads (%zu samples%s):", an->sum.done,
             bad ? ", some without a result" : "");
    line(c, A_DIM, t);
    /* (21)-(22) without motion resistance: T_o = T_i, one line "T" */
    const bool equal = !a->cur.model.motion_resistance && a->cur.turn.mode != TT_MODE_STRAIGHT;
    spread_line(c, &an->sum, TT_OUT_T_OUTER, equal ? "T" : NULL);
    if (!equal)
        spread_line(c, &an->sum, TT_OUT_T_INNER, NULL);
    if (a->result.predicted)
        spread_line(c, &an->sum, TT_OUT_SLIP_OUTER, NULL);
    if (bad && room(c)) {
        snprintf(t, sizeof t, "%zu of %zu samples: %zu invalid, %zu no steady turn", bad, an->sum.done,
                 an->sum.count[TT_UNCERTAINTY_SAMPLE_INVALID], an->sum.count[TT_UNCERTAINTY_SAMPLE_NO_TURN]);
        line(c, A_DIM, t);
    }
}

/* Rows a tall panel adds; a short one does without them, unmarked. */
static void tail_rows(res_ctx *c)
{
    c->optional = true;
    const app_state *a = c->a;
    const tt_result *r = &a->result;
    bool pred = r->predicted;
    if (a->cur.model.motion_resistance)
        row2(c, "R", "kN", r->outer.motion_resistance / 1e3, r->inner.motion_resistance / 1e3,
             BO(motion_resistance, 1e3), BI(motion_resistance, 1e3), "motion resistance", "E1");
    row2(c, "V", "m/s", r->outer.ground_speed, r->inner.ground_speed, BO(ground_speed, 1), BI(ground_speed, 1),
         pred ? "track ground speeds, predicted" : "track ground speeds (12)-(15)", pred ? "E4" : NULL);
    if (!pred)
        row2(c, "σ", "", r->outer.slip, r->inner.slip, BO(slip, 1), BI(slip, 1), "slip / skid used (inputs)", NULL);
    if (room(c)) {
        char t[256];
        snprintf(t, sizeof t, "accuracy: est. rel. error %.1e (tol %.0e)%s", r->max_relative_error,
                 a->cur.model.tolerance, r->status == TT_ERR_ACCURACY ? " NOT REACHED" : "");
        line(c, r->status == TT_ERR_ACCURACY ? ui_attr(UI_ATTR_ERROR) : A_DIM, t);
    }
    bool inner;
    const double turns = tt_result_path_turns(r, &inner);
    if (turns >= TT_PATCH_TURNS_WEAK && room(c)) {   /* a nearly still belt: docs/model.md §9 */
        char t[128];
        snprintf(t, sizeof t, "estimate may be low: %s path turns %.1fx (model.md §9)",
                 inner ? "inner" : "outer", turns);
        line(c, ui_attr(UI_ATTR_ERROR), t);
    }
}

static void paint_imposed(res_ctx *c)
{
    const tt_result *r = &c->a->result;
    char t[256], v1[48], v2[32];
    if (c->base) {
        kinematics_vs_base(c, r);
    } else {
        radius_text(r, v1, sizeof v1);
        fmt(v2, sizeof v2, r->yaw_rate);
        snprintf(t, sizeof t, "R_s %s   ω_s %s rad/s", v1, v2);
        line(c, A_NORMAL, t);
    }
    column_header(c);
    paper_rows(c, r);
    uncertainty_rows(c);
    sinkage_row(c);
    /* a heading only with a row under it: an empty section reads as "none" */
    if (c->y + 1 < c->height)
        line(c, ui_attr(UI_ATTR_EXT), c->wide ? "Extensions — not in the paper:" : "Extensions (not in paper):");
    load_rows(c);
    row2(c, "F_y", "kN", r->outer.Fy / 1e3, r->inner.Fy / 1e3, BO(Fy, 1e3), BI(Fy, 1e3),
         "shear thrust (+) / braking (-)", "E5");
    row2(c, "gap", "%", 100 * r->outer.gap_relative, 100 * r->inner.gap_relative, BO(gap_relative, 0.01),
         BI(gap_relative, 0.01), "|F_y| against T/r, relative", "E5");
    tail_rows(c);
}

static void paint_predicted(res_ctx *c)
{
    const app_state *a = c->a;
    const tt_result *r = &a->result;
    char t[256], v1[48], v2[32], v3[32];
    radius_text(r, v1, sizeof v1);
    fmt(v2, sizeof v2, r->yaw_rate);
    fmt(v3, sizeof v3, r->offset_s0);
    if (c->base)
        kinematics_vs_base(c, r);
    else if (c->wide)
        snprintf(t, sizeof t, "R_s %s   ω_s %s rad/s   s_0 %s m   [E4 predicted]", v1, v2, v3);
    else
        snprintf(t, sizeof t, "R_s %s  s_0 %s m  [E4]", v1, v3);
    if (!c->base) line(c, ui_attr(UI_ATTR_EXT), t);
    column_header(c);
    row2(c, "σ", "", r->outer.slip, r->inner.slip, BO(slip, 1), BI(slip, 1), "slip σ_o / skid σ_i, predicted", "E4");
    const char *knm = a->caps.utf8 ? "kN·m" : "kN*m";
    row2(c, "T_eq", knm, r->outer.torque_from_shear / 1e3, r->inner.torque_from_shear / 1e3,
         BO(torque_from_shear, 1e3), BI(torque_from_shear, 1e3), "equilibrium torque r·|F_y|", "E4");
    /* the paper's formulas at the predicted slips */
    paper_rows(c, r);
    uncertainty_rows(c);
    if (room(c)) {
        if (a->paper_ok) {
            char to[32], ti[32], rs[48];
            fmt(to, sizeof to, a->paper.outer.T / 1e3);
            fmt(ti, sizeof ti, a->paper.inner.T / 1e3);
            radius_text(&a->paper, rs, sizeof rs);
            if (c->wide)
                snprintf(t, sizeof t, "paper's model at the form's σ: T_o %s, T_i %s %s, R_s %s", to, ti, knm, rs);
            else
                snprintf(t, sizeof t, "paper, form σ: T %s/%s", to, ti);
            line(c, A_DIM, t);
        } else {
            line(c, A_DIM, "paper's model: the form's slips give no valid turn");
        }
    }
    sinkage_row(c);
    load_rows(c);
    if (room(c)) {
        snprintf(t, sizeof t, "equilibrium residual %.1e  [E4]", r->residual);
        line(c, ui_attr(UI_ATTR_EXT), t);
    }
    row2(c, "F_y", "kN", r->outer.Fy / 1e3, r->inner.Fy / 1e3, BO(Fy, 1e3), BI(Fy, 1e3),
         "shear thrust (+) / braking (-)", "E4");
    tail_rows(c);
}

void ui_paint_results(WINDOW *w, const app_state *a)
{
    int h = getmaxy(w), wd = getmaxx(w);
    werase(w);
    res_ctx c = { w, a, wd, h, 0, wd >= 60, NULL, BASE_NONE, false, false };
    bool pred = a->cur.model.kinematics == TT_KIN_PREDICTED;
    const char *title = pred ? (c.wide ? "Results — predicted kinematics (E4) with the paper's (9)–(22)"
                                       : "Results — predicted slips [E4]")
                             : "Results — paper's model (9)–(22)";
    char btitle[300];
    if (a->base_ok) {
        c.base = &a->base;
        c.bcols = wd - 1 >= 12 + 2 * 4 * BASE_W + 1 ? BASE_FULL : wd - 1 >= 12 + 2 * 3 * BASE_W + 1 ? BASE_VALUE
                                                                                                    : BASE_COMPACT;
        snprintf(btitle, sizeof btitle, "Results vs baseline: %s", a->base_label);
        if (textw_width(btitle) > wd - 2)   /* narrow: the baseline's name matters more */
            snprintf(btitle, sizeof btitle, "Results vs base: %s", a->base_label);
        title = btitle;
    }
    line(&c, ui_attr(UI_ATTR_HEADING), title);
    if (!a->result_ok) {
        if (a->no_turn) {
            line(&c, ui_attr(UI_ATTR_ERROR), "The vehicle cannot turn here:");
            wrap(&c, A_NORMAL, a->result_error);
            wrap(&c, A_DIM, "(predicted kinematics, extension E4; model.kinematics = imposed gives "
                            "the paper's model at the form's slips)");
        } else {
            line(&c, ui_attr(UI_ATTR_ERROR), "No results:");
            wrap(&c, A_NORMAL, a->result_error);
        }
        return;
    }
    if (a->result.predicted) paint_predicted(&c);
    else paint_imposed(&c);
    if (c.dropped && h > 0 && wd > 1) {   /* a row did not fit: a taller window shows it */
        ui_set(w, A_BOLD);
        ui_put(w, h - 1, wd - 1, "↓", 1, a->caps.utf8);
        ui_set(w, A_NORMAL);
    }
}
