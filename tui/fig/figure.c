/* figure.c — the curves of the slip, sinkage and torque plots (figure.h).
 *
 * All three figures are built from the core only: tt_sweep for the swept
 * slip, tt_evaluate_sinkage_only for other depths (M_T, F_x, F_y do not
 * depend on Z_0, so a second depth costs only the bulldozing terms), and
 * tt_evaluate for the operating-point markers. Values are converted to
 * display units here once so the terminal and the SVG show the same
 * numbers. */
#include "figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "sweep.h"
#include "textfile.h"
#include "units.h"

#define KNM 1e-3   /* N*m -> kN*m */
#define CM  1e2    /* m -> cm */

/* The slip plot's default range, as in the paper's Figs. 8-9. */
#define SLIP_FROM 0.05
#define SLIP_TO   0.95

static const char *const kind_names[FIGURE_KIND_COUNT] = { "slip", "sinkage", "torque", "field", "top" };

const char *figure_kind_name(figure_kind kind)
{
    if ((int)kind < 0 || kind >= FIGURE_KIND_COUNT)
        return "?";
    return kind_names[kind];
}

bool figure_kind_parse(const char *name, figure_kind *kind)
{
    if (!name)
        return false;
    for (int k = 0; k < FIGURE_KIND_COUNT; k++) {
        if (strcmp(name, kind_names[k]) == 0) {
            if (kind)
                *kind = (figure_kind)k;
            return true;
        }
    }
    return false;
}

figure_mark figure_style_mark(int style, bool *filled)
{
    int t = FIGURE_STYLE_TRACK(style), v = FIGURE_STYLE_VARIANT(style);
    if (filled)
        *filled = t == 0;
    if (t == 2)
        return v == 0 ? FIGURE_MARK_CROSS : FIGURE_MARK_SLASH;
    static const figure_mark shapes[FIGURE_STYLE_VARIANTS] = {
        FIGURE_MARK_SQUARE, FIGURE_MARK_TRIANGLE, FIGURE_MARK_CIRCLE, FIGURE_MARK_DIAMOND,
        FIGURE_MARK_TRIANGLE_DOWN
    };
    return shapes[(v >= 0 ? v : 0) % FIGURE_STYLE_VARIANTS];
}

/* The allowed interval of a parameter, pulled inside open bounds so that
 * a sweep end point is never refused for sitting exactly on one. */
static void param_interval(const tt_param *p, double *lo, double *hi)
{
    double span = p->max - p->min;
    double eps = isfinite(span) && span > 0 ? span * 1e-9 : 1e-12;
    *lo = p->min_open ? p->min + eps : p->min;
    *hi = p->max_open ? p->max - eps : p->max;
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

static void series_init(figure_series *ser, const char *label, int style, size_t n)
{
    memset(ser, 0, sizeof *ser);
    snprintf(ser->label, sizeof ser->label, "%s", label);
    ser->style = style;
    ser->n = n;
}

static void add_marker(figure *f, double x, double y, int style)
{
    if (f->nmarkers >= FIGURE_MAX_SERIES || !isfinite(x) || !isfinite(y))
        return;
    f->marker_x[f->nmarkers] = x;
    f->marker_y[f->nmarkers] = y;
    f->marker_style[f->nmarkers] = style;
    f->nmarkers++;
}

/* Data range over every valid point and marker; a flat or empty range is
 * widened so renderers never divide by zero. */
static void compute_range(figure *f)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t s = 0; s < f->nseries; s++) {
        const figure_series *ser = &f->series[s];
        for (size_t i = 0; i < ser->n; i++) {
            if (!ser->valid[i])
                continue;
            x0 = fmin(x0, ser->x[i]); x1 = fmax(x1, ser->x[i]);
            y0 = fmin(y0, ser->y[i]); y1 = fmax(y1, ser->y[i]);
        }
    }
    for (size_t m = 0; m < f->nmarkers; m++) {
        x0 = fmin(x0, f->marker_x[m]); x1 = fmax(x1, f->marker_x[m]);
        y0 = fmin(y0, f->marker_y[m]); y1 = fmax(y1, f->marker_y[m]);
    }
    if (!(x0 <= x1)) { x0 = 0.0; x1 = 1.0; }
    if (!(y0 <= y1)) { y0 = 0.0; y1 = 1.0; }
    if (x1 - x0 <= 1e-12 * fmax(1.0, fabs(x0))) { x0 -= 0.5; x1 += 0.5; }
    if (y1 - y0 <= 1e-12 * fmax(1.0, fabs(y0))) {
        double d = fabs(y0) > 0 ? 0.1 * fabs(y0) : 0.5;
        y0 -= d; y1 += d;
    }
    f->x_min = x0; f->x_max = x1; f->y_min = y0; f->y_max = y1;
}

static bool any_valid(const figure *f)
{
    for (size_t s = 0; s < f->nseries; s++)
        for (size_t i = 0; i < f->series[s].n; i++)
            if (f->series[s].valid[i])
                return true;
    return false;
}

static bool point_ok(tt_status st)
{
    return st == TT_OK || st == TT_ERR_ACCURACY;
}

/* Set the sinkage of both tracks to z, keeping the inner/outer ratio when
 * the tracks sink differently, and make it a given input (a Bekker
 * scenario's other depths are "what if it sank this far"). */
static void set_sinkage(tt_scenario *s, double z, double z_ref)
{
    if (s->turn.sinkage_inner_given && z_ref > 0)
        s->turn.sinkage_inner *= z / z_ref;
    s->turn.sinkage = z;
    s->model.sinkage_source = TT_SINKAGE_GIVEN;
}

static const char *mode_phrase(const tt_scenario *s)
{
    switch (s->turn.mode) {
    case TT_MODE_BRAKE:   return "brake turn";
    case TT_MODE_PIVOT:   return "pivot turn";
    case TT_MODE_GENERAL: return "general turn";
    case TT_MODE_STRAIGHT: return "straight";
    default:              return "turn";
    }
}

static const char *slip_label(const tt_scenario *s)
{
    return s->turn.mode == TT_MODE_PIVOT ? "slip ratio σ_o = σ_i" : "slip ratio σ_o";
}

/* The slip range of the slip and torque plots: the user's, else the
 * paper's 0.05..0.95, inside the parameter's allowed range. */
static void slip_range(const tt_param *p, const figure_options *o, double *from, double *to)
{
    double lo, hi;
    param_interval(p, &lo, &hi);
    *from = clampd(o->slip_given ? o->slip_from : SLIP_FROM, lo, hi);
    *to = clampd(o->slip_given ? o->slip_to : SLIP_TO, lo, hi);
}

/* The depths of the slip plot: the user's, else the current one first,
 * then half and one and a half times it (within the parameter range). */
static size_t slip_depths(const tt_param *pz, const figure_options *o, double z0,
                          double depth[FIGURE_MAX_DEPTHS])
{
    double lo, hi;
    param_interval(pz, &lo, &hi);
    if (o->ndepths > 0) {
        size_t n = o->ndepths < FIGURE_MAX_DEPTHS ? o->ndepths : FIGURE_MAX_DEPTHS;
        for (size_t k = 0; k < n; k++)
            depth[k] = clampd(o->depth[k], lo, hi);
        return n;
    }
    depth[0] = z0;
    if (z0 > 1e-6) {
        depth[1] = clampd(0.5 * z0, lo, hi);
        depth[2] = clampd(1.5 * z0, lo, hi);
    } else {                       /* no sinkage: show 4 and 8 cm instead */
        depth[1] = clampd(0.04, lo, hi);
        depth[2] = clampd(0.08, lo, hi);
    }
    size_t n = 1;
    for (size_t k = 1; k < 3; k++)
        if (fabs(depth[k] - z0) > 1e-9 && (n < 2 || fabs(depth[k] - depth[1]) > 1e-9))
            depth[n++] = depth[k];
    return n;
}

static void fmt_depth(char *buf, size_t len, double z)
{
    snprintf(buf, len, "%.3g cm", z * CM);
}

/* value pulled into a parameter's allowed interval */
static double clamp_param(const char *key, double v)
{
    const tt_param *p = tt_param_find(key);
    if (!p)
        return v;
    double lo, hi;
    param_interval(p, &lo, &hi);
    return clampd(v, lo, hi);
}

/* The scenario s with the paper's imposed kinematics through the
 * predicted operating point r (E4): the predicted slip, and the inner
 * ground speed (brake) or skid (general) of the solution, so that the
 * curves pass through it. The offset s0 of the turning centre is not an
 * input of the paper's model (0 there). With r == NULL (no steady turn)
 * the scenario's own slip inputs are kept. */
static void imposed_through(const tt_scenario *s, const tt_result *r, tt_scenario *out)
{
    *out = *s;
    out->model.kinematics = TT_KIN_IMPOSED;
    if (!r)
        return;
    out->turn.slip_outer = clamp_param("turn.slip_outer", r->outer.slip);
    switch (s->turn.mode) {
    case TT_MODE_BRAKE:
        out->turn.brake_by = TT_BRAKE_BY_SPEED;
        out->turn.inner_ground_speed = clamp_param("turn.inner_ground_speed", r->inner.ground_speed);
        break;
    case TT_MODE_GENERAL:
        out->turn.skid_inner = clamp_param("turn.skid_inner", r->inner.slip);
        break;
    default:
        break;
    }
}

/* The operating point the markers show: the scenario's own result (in
 * predicted mode the equilibrium's), and the slip it sits at. */
typedef struct {
    bool ok;
    tt_result r;
    double slip;       /* marker x of the slip and torque plots */
    const tt_scenario *own;       /* the user's scenario (the curves are of it in imposed mode) */
    tt_budget *budget;            /* every solve of the figure spends from it (NULL: defaults) */
} op_point;

/* One point of a figure, from the figure's budget (a child of at most
 * TT_BUDGET_POINT), starting from `near` (may be NULL) and, in predicted
 * mode, from the patch integrals' boxes in memory (may be NULL). */
static tt_status figure_point(tt_budget *budget, const tt_scenario *s, const tt_result *near,
                              tt_equilibrium_memory *memory, tt_result *r)
{
    if (!budget)
        return tt_evaluate_reusing(s, near, NULL, memory, r);
    tt_budget child;
    tt_budget_child(&child, budget, TT_BUDGET_POINT);
    const tt_status st = tt_evaluate_reusing(s, near, &child, memory, r);
    tt_budget_join(budget, &child);
    return st;
}

/* The predicted curves (E4): the equilibrium over the sinkage, from 0 to
 * twice the current depth (as the sinkage plot), solved outwards from the
 * predicted point, each point from its neighbour. With predicted
 * kinematics the slip is an output, so the slip and torque plots draw this
 * as a path in their plane (the predicted slip and M or T of each depth)
 * through the predicted point. A predicted point costs tens of imposed
 * ones (docs/model.md §10), hence a fifth of the points, odd so that the
 * current depth is one of them. */
#define FIGURE_E4_POINTS 21

typedef struct {
    size_t n;
    double z[FIGURE_E4_POINTS];
    bool ok[FIGURE_E4_POINTS];
    tt_result r[FIGURE_E4_POINTS];
} e4_curve;

/* The sinkage plot's range: the user's (:plot sinkage Z0=A:B), else 0 to
 * twice the current depth (at least 5 cm), inside the key's range. */
static void sinkage_span(const tt_param *pz, const figure_options *o, double z0, double *from, double *to)
{
    double lo, hi;
    param_interval(pz, &lo, &hi);
    *from = clampd(o->sinkage_given ? o->sinkage_from : 0.0, lo, hi);
    *to = clampd(o->sinkage_given ? o->sinkage_to : fmax(2.0 * z0, 0.05), lo, hi);
}

static tt_status predicted_over_sinkage(const tt_scenario *s, const figure_options *o, const tt_result *at,
                                        size_t n, tt_budget *budget, e4_curve *c)
{
    const tt_param *pz = tt_param_find("turn.sinkage");
    if (!pz)
        return TT_ERR_UNKNOWN_KEY;
    const double z0 = at->outer.sinkage;
    double from, to;
    sinkage_span(pz, o, z0, &from, &to);
    size_t m = n / 5 < 5 ? 5 : n / 5;
    c->n = (m > FIGURE_E4_POINTS ? FIGURE_E4_POINTS : m) | 1;
    size_t mid = 0;
    for (size_t i = 0; i < c->n; i++) {
        c->z[i] = from + (to - from) * (double)i / (double)(c->n - 1);
        c->ok[i] = false;
        if (fabs(c->z[i] - z0) < fabs(c->z[mid] - z0))
            mid = i;
    }
    for (int dir = 1; dir >= -1; dir -= 2) {       /* up from the predicted point, then down */
        const tt_result *previous = at;
        /* each point's integrals from its neighbour's boxes (none without memory for them) */
        tt_equilibrium_memory memory;
        tt_equilibrium_memory_init(&memory);
        for (size_t i = dir > 0 ? mid : mid - 1; i < c->n; i = dir > 0 ? i + 1 : i - 1) {
            if (tt_param_check(pz, c->z[i], NULL, 0) != TT_OK)
                break;
            tt_scenario sz = *s;
            set_sinkage(&sz, c->z[i], z0);
            c->ok[i] = point_ok(figure_point(budget, &sz, previous, &memory, &c->r[i])) &&
                       c->r[i].predicted;
            previous = c->ok[i] ? &c->r[i] : NULL;
            if (dir < 0 && i == 0)
                break;
        }
        tt_equilibrium_memory_free(&memory);
    }
    return TT_OK;
}

/* Two E4 series from the curve: y of the outer and inner track (M or |T|),
 * at x = the sinkage (cm) or the predicted outer slip. */
static void add_e4_series(figure *f, const e4_curve *c, bool x_is_slip, bool torque)
{
    if (f->nseries + 2 > FIGURE_MAX_SERIES)
        return;
    figure_series *so = &f->series[f->nseries], *si = &f->series[f->nseries + 1];
    char span[40] = "";
    if (x_is_slip)      /* the path's parameter */
        snprintf(span, sizeof span, ", Z0 %.3g-%.3g cm", c->z[0] * CM, c->z[c->n - 1] * CM);
    char lab[64];
    snprintf(lab, sizeof lab, "%s predicted (E4)%s", torque ? "T_o" : "M_o", span);
    series_init(so, lab, FIGURE_STYLE(0, 0), c->n);
    snprintf(lab, sizeof lab, "%s predicted (E4)%s", torque ? "T_i" : "M_i", span);
    series_init(si, lab, FIGURE_STYLE(1, 0), c->n);
    for (size_t i = 0; i < c->n; i++) {
        const tt_result *r = &c->r[i];
        so->x[i] = si->x[i] = x_is_slip ? r->outer.slip : c->z[i] * CM;
        so->valid[i] = si->valid[i] = c->ok[i];
        if (!c->ok[i])
            continue;
        so->y[i] = (torque ? fabs(r->outer.T) : r->outer.M) * KNM;
        si->y[i] = (torque ? fabs(r->inner.T) : r->inner.M) * KNM;
    }
    f->nseries += 2;
}

/* In predicted mode the imposed curves are the comparison: dashed (the
 * variant of another depth), the E4 curves solid on top. */
static void imposed_as_comparison(figure *f, size_t first, size_t count)
{
    for (size_t k = first; k < first + count && k < f->nseries; k++) {
        figure_series *ser = &f->series[k];
        if (FIGURE_STYLE_TRACK(ser->style) == 2)
            continue;                       /* M_d: the same in both */
        ser->style = FIGURE_STYLE(FIGURE_STYLE_TRACK(ser->style), 1);
        ser->comparison = true;
        const size_t len = strlen(ser->label);
        snprintf(ser->label + len, sizeof ser->label - len, ", imposed");
    }
}

/* FIGURE_SLIP and FIGURE_TORQUE share the sweep over the outer slip.
 * s is the scenario the curves are computed for (imposed kinematics). */
static tt_status build_slip_like(figure_kind kind, const tt_scenario *s, const op_point *op,
                                 const figure_options *o, size_t n, figure *f)
{
    const tt_param *ps = tt_param_find("turn.slip_outer");
    const tt_param *pz = tt_param_find("turn.sinkage");
    if (!ps || !pz)
        return TT_ERR_UNKNOWN_KEY;
    f->x_key = ps->key;

    const tt_result cur = op->r;
    const bool cur_ok = op->ok;
    /* The depth actually used (Bekker scenarios compute their own). */
    double z0 = cur_ok ? cur.outer.sinkage : s->turn.sinkage;

    double from, to;
    slip_range(ps, o, &from, &to);
    tt_sweep_point *pts = calloc(n, sizeof *pts);
    if (!pts)
        return TT_ERR_NO_MEMORY;
    tt_status st = tt_sweep_with(s, ps, from, to, n, op->budget, pts);
    if (st != TT_OK) {
        free(pts);
        return st;
    }

    char zb[32];
    fmt_depth(zb, sizeof zb, z0);
    if (kind == FIGURE_TORQUE) {
        snprintf(f->title, sizeof f->title, "Sprocket torque T vs slip (%s, Z0 = %s)", mode_phrase(s), zb);
        snprintf(f->x_label, sizeof f->x_label, "%s", slip_label(s));
        snprintf(f->y_label, sizeof f->y_label, "torque (kN·m)");
        figure_series *so = &f->series[0], *si = &f->series[1];
        series_init(so, "T_o outer", FIGURE_STYLE(0, 0), n);
        series_init(si, "T_i inner", FIGURE_STYLE(1, 0), n);
        f->nseries = 2;
        for (size_t i = 0; i < n; i++) {
            so->x[i] = si->x[i] = pts[i].value;
            so->valid[i] = si->valid[i] = point_ok(pts[i].status);
            if (so->valid[i]) {
                so->y[i] = fabs(pts[i].result.outer.T) * KNM;
                si->y[i] = fabs(pts[i].result.inner.T) * KNM;
            }
        }
        if (cur_ok) {
            add_marker(f, op->slip, fabs(cur.outer.T) * KNM, FIGURE_STYLE(0, 0));
            add_marker(f, op->slip, fabs(cur.inner.T) * KNM, FIGURE_STYLE(1, 0));
        }
        free(pts);
        return TT_OK;
    }

    snprintf(f->title, sizeof f->title, "Turning resistance M vs slip (%s)", mode_phrase(s));
    snprintf(f->x_label, sizeof f->x_label, "%s", slip_label(s));
    snprintf(f->y_label, sizeof f->y_label, "moment (kN·m)");
    double depth[FIGURE_MAX_DEPTHS];
    size_t nd = slip_depths(pz, o, z0, depth);
    if (s != op->own)
        nd = 1;     /* predicted mode: the E4 curve and the imposed one at the current depth */
    for (size_t d = 0; d < nd; d++) {
        figure_series *so = &f->series[2 * d], *si = &f->series[2 * d + 1];
        char lab[64];
        fmt_depth(zb, sizeof zb, depth[d]);
        snprintf(lab, sizeof lab, "M_o, Z0 = %s", zb);
        series_init(so, lab, FIGURE_STYLE(0, (int)d), n);
        snprintf(lab, sizeof lab, "M_i, Z0 = %s", zb);
        series_init(si, lab, FIGURE_STYLE(1, (int)d), n);
        for (size_t i = 0; i < n; i++) {
            so->x[i] = si->x[i] = pts[i].value;
            if (!point_ok(pts[i].status))
                continue;
            const tt_result *r = &pts[i].result;
            tt_result other;
            /* the sweep is at the current depth; any other, the first of
             * the user's list too, from the same integrals at its own */
            if (fabs(depth[d] - z0) > 1e-12 * fmax(1.0, z0)) {
                tt_scenario sd = *s;
                tt_param_set(&sd, ps, pts[i].value);
                set_sinkage(&sd, depth[d], z0);
                if (!point_ok(tt_evaluate_sinkage_only(&sd, r, &other)))
                    continue;
                r = &other;
            }
            so->valid[i] = si->valid[i] = true;
            so->y[i] = r->outer.M * KNM;
            si->y[i] = r->inner.M * KNM;
        }
    }
    f->nseries = 2 * nd;
    if (cur_ok) {
        add_marker(f, op->slip, cur.outer.M * KNM, FIGURE_STYLE(0, 0));
        add_marker(f, op->slip, cur.inner.M * KNM, FIGURE_STYLE(1, 0));
        /* the user's depths may leave the operating point off every curve */
        bool on_curve = false;
        for (size_t d = 0; d < nd; d++)
            on_curve |= fabs(depth[d] - z0) <= 1e-9 * fmax(1.0, z0);
        if (!on_curve) {
            fmt_depth(zb, sizeof zb, z0);
            snprintf(f->marker_label, sizeof f->marker_label, "operating point, Z0 = %.16s", zb);
        }
    }
    free(pts);
    return TT_OK;
}

/* FIGURE_SINKAGE: M_o, M_i and M_d versus Z_0 from 0 to twice the current
 * depth. One full evaluation; every other depth reuses its integrals. */
static tt_status build_sinkage(const tt_scenario *s, const op_point *op, const figure_options *o,
                               size_t n, figure *f)
{
    const tt_param *pz = tt_param_find("turn.sinkage");
    if (!pz)
        return TT_ERR_UNKNOWN_KEY;
    f->x_key = pz->key;

    const tt_result cur = op->r;
    const bool cur_ok = op->ok;
    double z0 = cur_ok ? cur.outer.sinkage : s->turn.sinkage;

    double from, to;
    sinkage_span(pz, o, z0, &from, &to);

    snprintf(f->title, sizeof f->title, "Turning resistance M vs sinkage (%s, σ_o = %.3g)",
             mode_phrase(s), op->slip);
    snprintf(f->x_label, sizeof f->x_label, "sinkage Z0 (cm)");
    snprintf(f->y_label, sizeof f->y_label, "moment (kN·m)");
    figure_series *so = &f->series[0], *si = &f->series[1], *sd = &f->series[2];
    series_init(so, "M_o outer", FIGURE_STYLE(0, 0), n);
    series_init(si, "M_i inner", FIGURE_STYLE(1, 0), n);
    series_init(sd, "M_d bulldozing", FIGURE_STYLE(2, 0), n);
    f->nseries = 3;

    /* The reference point: the same scenario with the sinkage given. */
    tt_scenario base = *s;
    set_sinkage(&base, z0, z0);
    tt_result ref;
    bool ref_ok = point_ok(figure_point(op->budget, &base, NULL, NULL, &ref));
    for (size_t i = 0; i < n; i++) {
        double z = n > 1 ? from + (to - from) * (double)i / (double)(n - 1) : from;
        so->x[i] = si->x[i] = sd->x[i] = z * CM;
        if (!ref_ok || tt_param_check(pz, z, NULL, 0) != TT_OK)
            continue;
        tt_scenario sz = base;
        set_sinkage(&sz, z, z0);
        tt_result r;
        if (!point_ok(tt_evaluate_sinkage_only(&sz, &ref, &r)))
            continue;
        so->valid[i] = si->valid[i] = sd->valid[i] = true;
        so->y[i] = r.outer.M * KNM;
        si->y[i] = r.inner.M * KNM;
        sd->y[i] = r.outer.Md * KNM;
    }
    if (cur_ok) {
        add_marker(f, z0 * CM, cur.outer.M * KNM, FIGURE_STYLE(0, 0));
        add_marker(f, z0 * CM, cur.inner.M * KNM, FIGURE_STYLE(1, 0));
        add_marker(f, z0 * CM, cur.outer.Md * KNM, FIGURE_STYLE(2, 0));
    }
    return TT_OK;
}

static bool curve_kind(figure_kind kind)
{
    return kind == FIGURE_SLIP || kind == FIGURE_SINKAGE || kind == FIGURE_TORQUE;
}

tt_status figure_build(figure_kind kind, const tt_scenario *s, size_t npoints, figure *out)
{
    if (!s || !out || !curve_kind(kind))
        return figure_build_with(kind, s, NULL, NULL, npoints, out);
    tt_result cur;
    tt_evaluate(s, &cur);
    return figure_build_with(kind, s, &cur, NULL, npoints, out);
}

/* Mark every series whose curve is an earlier one's (T_o = T_i in a
 * brake turn): same points, same validity, the same values within a
 * relative 1e-9 of the figure's range. */
static void mark_coincident(figure *f)
{
    double span = fmax(fabs(f->y_max), fabs(f->y_min));
    double tol = 1e-9 * (span > 0 ? span : 1.0);
    for (size_t k = 1; k < f->nseries; k++) {
        figure_series *b = &f->series[k];
        for (size_t j = 0; j < k && !b->coincident; j++) {
            const figure_series *a = &f->series[j];
            if (a->coincident || a->n != b->n || a->points_only != b->points_only)
                continue;
            bool same = true, any = false;
            for (size_t i = 0; i < a->n && same; i++) {
                if (a->valid[i] != b->valid[i] || a->x[i] != b->x[i])
                    same = false;
                else if (a->valid[i]) {
                    any = true;
                    same = fabs(a->y[i] - b->y[i]) <= tol;
                }
            }
            if (same && any) {
                b->coincident = true;
                b->same_as = j;
            }
        }
    }
}

tt_status figure_build_with(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                            const figure_options *opts, size_t npoints, figure *out)
{
    return figure_build_budgeted(kind, s, cur, opts, npoints, NULL, out);
}

tt_status figure_build_budgeted(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                                const figure_options *opts, size_t npoints, tt_budget *budget, figure *out)
{
    if (!out)
        return TT_ERR_INVALID;
    memset(out, 0, sizeof *out);
    if (!s || !cur || !curve_kind(kind))
        return TT_ERR_INVALID;
    static const figure_options defaults;
    if (!opts)
        opts = &defaults;
    out->y_from_zero = true;      /* moments and torques are magnitudes */
    out->kind = kind;
    size_t n = npoints < 2 ? 2 : npoints > FIGURE_MAX_POINTS ? FIGURE_MAX_POINTS : npoints;

    op_point op;
    op.r = *cur;
    tt_status pst = cur->status;
    op.ok = point_ok(pst);
    op.slip = op.ok && op.r.predicted ? op.r.outer.slip : s->turn.slip_outer;
    op.own = s;
    op.budget = budget;

    /* Predicted kinematics (E4): one equilibrium above; the curves are the
     * paper's model at imposed kinematics through the predicted point. */
    const tt_scenario *curves = s;
    tt_scenario imposed;
    bool predicted = s->model.kinematics == TT_KIN_PREDICTED;
    if (predicted) {
        imposed_through(s, op.ok ? &op.r : NULL, &imposed);
        curves = &imposed;
    }

    tt_status st = kind == FIGURE_SINKAGE ? build_sinkage(curves, &op, opts, n, out)
                                          : build_slip_like(kind, curves, &op, opts, n, out);
    if (predicted && op.ok && st == TT_OK) {
        /* the predicted curves themselves, and the imposed ones beside them */
        e4_curve *c = malloc(sizeof *c);
        if (!c)
            return TT_ERR_NO_MEMORY;
        const size_t imposed_series = out->nseries;
        st = predicted_over_sinkage(s, opts, &op.r, n, budget, c);
        if (st == TT_OK) {
            imposed_as_comparison(out, 0, imposed_series);
            add_e4_series(out, c, kind != FIGURE_SINKAGE, kind == FIGURE_TORQUE);
        }
        free(c);
    }
    if (predicted) {
        if (op.ok) {
            snprintf(out->note, sizeof out->note, "solid: predicted (E4); dashed: paper's model at imposed slip");
            if (out->marker_label[0]) {       /* off the curves: say at which depth */
                const char *z = strstr(out->marker_label, ", ");
                char tail[32];
                snprintf(tail, sizeof tail, "%s", z ? z : "");
                snprintf(out->marker_label, sizeof out->marker_label, "predicted (E4)%s", tail);
            } else {
                snprintf(out->marker_label, sizeof out->marker_label, "predicted (E4)");
            }
        } else {
            snprintf(out->note, sizeof out->note, "no steady turn (E4): paper's model at the given slip");
        }
    }
    compute_range(out);
    mark_coincident(out);
    if (st != TT_OK)
        return st;
    if (budget && budget->stop == TT_ERR_CANCELLED)
        return TT_ERR_CANCELLED;         /* a part of it is missing: not a figure to show */
    if (predicted && !op.ok && pst == TT_ERR_NO_SOLUTION)
        return pst;
    return any_valid(out) ? TT_OK : TT_ERR_INVALID;
}

/* Copy at most len - 1 bytes of src, never cutting a UTF-8 sequence. */
static void utf8_copy(char *dst, size_t len, const char *src)
{
    size_t n = strlen(src);
    if (n >= len) {
        n = len - 1;
        while (n > 0 && ((unsigned char)src[n] & 0xC0) == 0x80)
            n--;
    }
    memcpy(dst, src, n);
    dst[n] = '\0';
}

/* FIGURE_FIELD: predicted against measured torque, one point per run and
 * track, and the 1:1 line over the common range. */
tt_status figure_build_fieldcheck(const tt_fieldcheck_data *d, const tt_fieldcheck_prediction *pred,
                                  const tt_fieldcheck_summary *sum, figure *out)
{
    if (!out)
        return TT_ERR_INVALID;
    memset(out, 0, sizeof *out);
    out->kind = FIGURE_FIELD;
    if (!d || !pred) {
        compute_range(out);
        return TT_ERR_INVALID;
    }
    size_t n = d->nruns < FIGURE_MAX_POINTS ? d->nruns : FIGURE_MAX_POINTS;
    snprintf(out->title, sizeof out->title, "Predicted vs measured torque (%zu run%s)",
             d->nruns, d->nruns == 1 ? "" : "s");
    snprintf(out->x_label, sizeof out->x_label, "measured |T| (kN·m)");
    snprintf(out->y_label, sizeof out->y_label, "predicted |T| (kN·m)");
    if (n < d->nruns)
        snprintf(out->note, sizeof out->note, "first %zu of %zu runs shown", n, d->nruns);
    out->x_key = NULL;

    char lo_lab[64], li_lab[64];
    if (sum && sum->n_outer > 0)
        snprintf(lo_lab, sizeof lo_lab, "T_o outer (MAPE %.1f %%)", sum->mape_outer);
    else
        snprintf(lo_lab, sizeof lo_lab, "T_o outer");
    if (sum && sum->n_inner > 0)
        snprintf(li_lab, sizeof li_lab, "T_i inner (MAPE %.1f %%)", sum->mape_inner);
    else
        snprintf(li_lab, sizeof li_lab, "T_i inner");
    figure_series *so = &out->series[0], *si = &out->series[1], *one = &out->series[2];
    series_init(so, lo_lab, FIGURE_STYLE(0, 0), n);
    series_init(si, li_lab, FIGURE_STYLE(1, 0), n);
    so->points_only = si->points_only = true;
    so->labelled = si->labelled = true;
    out->same_scale = true;        /* one unit, one range: the 1:1 line is the diagonal */

    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        const tt_fieldcheck_run *run = &d->runs[i];
        bool ok = point_ok(pred[i].status);
        utf8_copy(out->point_label[i], sizeof out->point_label[i], run->label);
        so->x[i] = run->has_T_outer ? fabs(run->T_outer) * KNM : 0.0;
        si->x[i] = run->has_T_inner ? fabs(run->T_inner) * KNM : 0.0;
        if (ok && run->has_T_outer && isfinite(pred[i].T_outer) && isfinite(so->x[i])) {
            so->y[i] = fabs(pred[i].T_outer) * KNM;
            so->valid[i] = true;
            lo = fmin(lo, fmin(so->x[i], so->y[i]));
            hi = fmax(hi, fmax(so->x[i], so->y[i]));
        }
        if (ok && run->has_T_inner && isfinite(pred[i].T_inner) && isfinite(si->x[i])) {
            si->y[i] = fabs(pred[i].T_inner) * KNM;
            si->valid[i] = true;
            lo = fmin(lo, fmin(si->x[i], si->y[i]));
            hi = fmax(hi, fmax(si->x[i], si->y[i]));
        }
    }
    bool any = lo <= hi;
    if (!any) { lo = 0.0; hi = 1.0; }
    /* the 1:1 line over the data: the axes fit the runs, not the origin */
    series_init(one, "1:1", FIGURE_STYLE(2, 1), 2);
    one->x[0] = one->y[0] = lo;
    one->x[1] = one->y[1] = hi;
    one->valid[0] = one->valid[1] = any;
    out->nseries = 3;
    compute_range(out);
    return any ? TT_OK : TT_ERR_INVALID;
}

/* ---- the user's choices: ":plot slip Z0=5cm,10cm sigma=0.1:0.8" -------- */

/* One value of a plot option through the key table's parser and range
 * (units as in presets, a bare number SI). */
static bool option_value(const char *word, const char *text, const tt_param *p, double *v,
                         char *err, size_t errlen)
{
    char perr[256];
    if (tt_param_parse(p, text, v, perr, sizeof perr) != TT_OK) {
        const char *why = strstr(perr, ": ");
        tt_errorf(err, errlen, "%s: %s", word, why ? why + 2 : perr);
        return false;
    }
    if (*v == 0)
        *v = 0.0;                  /* "-0" is 0 */
    if (!(*v >= p->min && *v <= p->max) || (p->min_open && *v <= p->min) || (p->max_open && *v >= p->max)) {
        char range[128], shown[64];
        tt_param_range_text(p, range, sizeof range);
        tt_units_format(shown, sizeof shown, p->quantity, *v, p->unit, 4);
        tt_errorf(err, errlen, "%s: '%s' is %s, outside the allowed %s%s", word, text, shown, range,
                  p->quantity == TT_Q_LENGTH ? " (a bare number is metres: write 5cm)" : "");
        return false;
    }
    return true;
}

/* "A:B" into two values, A below B. */
static bool option_range(const char *word, char *text, const tt_param *p, double *from, double *to,
                         char *err, size_t errlen)
{
    char *colon = strchr(text, ':');
    if (!colon || strchr(colon + 1, ':')) {
        tt_errorf(err, errlen, "%s: expected a range FROM:TO, e.g. %s", word,
                  p->quantity == TT_Q_LENGTH ? "Z0=0cm:20cm" : "sigma=0.1:0.8");
        return false;
    }
    *colon = '\0';
    if (!option_value(word, text, p, from, err, errlen) || !option_value(word, colon + 1, p, to, err, errlen))
        return false;
    if (!(*from < *to)) {
        tt_errorf(err, errlen, "%s: the range must run upwards (FROM below TO), e.g. %s", word,
                  p->quantity == TT_Q_LENGTH ? "Z0=0cm:20cm" : "sigma=0.1:0.8");
        return false;
    }
    return true;
}

/* "5cm,10cm,15cm": up to FIGURE_MAX_DEPTHS different sinkages. */
static bool option_depths(const char *word, char *text, const tt_param *p, figure_options *o,
                          char *err, size_t errlen)
{
    size_t n = 1;
    for (const char *c = text; *c; c++)
        n += *c == ',';
    if (n > FIGURE_MAX_DEPTHS) {
        tt_errorf(err, errlen, "%s: %zu sinkages given; the slip plot draws at most %d", word, n,
                  FIGURE_MAX_DEPTHS);
        return false;
    }
    o->ndepths = 0;
    for (char *item = text;; ) {
        char *comma = strchr(item, ',');
        if (comma)
            *comma = '\0';
        double v;
        if (!*item) {
            tt_errorf(err, errlen, "%s: an empty sinkage in the list; e.g. Z0=5cm,10cm,15cm", word);
            return false;
        }
        if (!option_value(word, item, p, &v, err, errlen))
            return false;
        for (size_t k = 0; k < o->ndepths; k++) {
            if (fabs(o->depth[k] - v) <= 1e-12) {
                tt_errorf(err, errlen, "%s: the sinkage '%s' is given twice", word, item);
                return false;
            }
        }
        o->depth[o->ndepths++] = v;
        if (!comma)
            break;
        item = comma + 1;
    }
    return true;
}

static void add_note(char *buf, size_t len, const char *note)
{
    if (!buf || len == 0)
        return;
    size_t used = strlen(buf);
    snprintf(buf + used, len - used, "%s%s", used ? "; " : "", note);
}

tt_status figure_spec_parse(const char *words, figure_kind *kind, bool *kind_given, figure_options *opts,
                            char *unused, size_t unusedlen, char *err, size_t errlen)
{
    if (unused && unusedlen)
        unused[0] = '\0';
    if (kind_given)
        *kind_given = false;
    char buf[512];
    if (!words || !kind || !opts || strlen(words) >= sizeof buf) {
        tt_errorf(err, errlen, "the plot specification is missing or longer than %zu bytes", sizeof buf - 1);
        return TT_ERR_INVALID;
    }
    snprintf(buf, sizeof buf, "%s", words);
    /* it is echoed in messages: nothing that a terminal would take for a command */
    const char *why = NULL;
    size_t bad = tt_text_check(buf, strlen(buf), &why);
    if (bad < strlen(buf)) {
        why = why ? why : "an odd character";
        tt_errorf(err, errlen, "the plot specification holds %s%s at byte %zu; a plot is slip, sinkage, "
                  "torque, field or top, then Z0=..., sigma=...", strcmp(why, "control character") == 0 ? "a " : "",
                  why, bad + 1);
        return TT_ERR_INVALID;
    }
    const tt_param *pz = tt_param_find("turn.sinkage"), *ps = tt_param_find("turn.slip_outer");
    if (!pz || !ps)
        return TT_ERR_UNKNOWN_KEY;
    figure_kind k = *kind;
    figure_options o = *opts;
    bool first = true, depths_set = false, sink_set = false, slip_set = false;
    for (char *save = NULL, *w = strtok_r(buf, " \t", &save); w; w = strtok_r(NULL, " \t", &save), first = false) {
        char *eq = strchr(w, '=');
        if (!eq) {
            if (!first || !figure_kind_parse(w, &k)) {
                tt_errorf(err, errlen, "'%s': %s; a plot is slip, sinkage, torque, field or top, then "
                          "Z0=LIST (slip), Z0=FROM:TO (sinkage), sigma=FROM:TO (slip, torque)", w,
                          first ? "unknown plot" : "expected NAME=VALUE");
                return TT_ERR_INVALID;
            }
            if (kind_given)
                *kind_given = true;
            continue;
        }
        *eq = '\0';
        char *value = eq + 1;
        char word[96];
        snprintf(word, sizeof word, "%s=%s", w, value);
        bool is_z = strcmp(w, "Z0") == 0 || strcmp(w, "z0") == 0 || strcmp(w, "Z_0") == 0;
        bool is_s = strcmp(w, "sigma") == 0 || strcmp(w, "σ") == 0 || strcmp(w, "σ_o") == 0;
        if (!is_z && !is_s) {
            tt_errorf(err, errlen, "'%s': unknown plot option '%s'; allowed Z0=LIST (slip plot, e.g. "
                      "Z0=5cm,10cm,15cm), Z0=FROM:TO (sinkage plot), sigma=FROM:TO (slip and torque plots)",
                      word, w);
            return TT_ERR_INVALID;
        }
        bool is_default = strcmp(value, "default") == 0;
        if (is_s) {
            if (is_default) {
                o.slip_given = false;
            } else if (!option_range(word, value, ps, &o.slip_from, &o.slip_to, err, errlen)) {
                return TT_ERR_RANGE;
            } else {
                o.slip_given = true;
            }
            slip_set = true;
            continue;
        }
        /* Z0: a list for the slip plot, a range for the sinkage plot */
        bool range = strchr(value, ':') != NULL;
        if (is_default) {
            if (k == FIGURE_SINKAGE)
                o.sinkage_given = false, sink_set = true;
            else
                o.ndepths = 0, depths_set = true;
            continue;
        }
        if (range && k == FIGURE_SLIP) {
            tt_errorf(err, errlen, "%s: the slip plot takes a list of sinkages, e.g. Z0=5cm,10cm,15cm "
                      "(a range FROM:TO is the sinkage plot's)", word);
            return TT_ERR_INVALID;
        }
        if (!range && k == FIGURE_SINKAGE) {
            tt_errorf(err, errlen, "%s: the sinkage plot takes a range, e.g. Z0=0cm:20cm "
                      "(a list is the slip plot's sinkages)", word);
            return TT_ERR_INVALID;
        }
        if (range) {
            if (!option_range(word, value, pz, &o.sinkage_from, &o.sinkage_to, err, errlen))
                return TT_ERR_RANGE;
            o.sinkage_given = true;
            sink_set = true;
        } else {
            if (!option_depths(word, value, pz, &o, err, errlen))
                return TT_ERR_RANGE;
            depths_set = true;
        }
    }
    /* what was given that this plot does not draw */
    char note[160];
    if (depths_set && k != FIGURE_SLIP) {
        snprintf(note, sizeof note, "Z0=LIST does not act on the %s plot (it sets the slip plot's sinkages)",
                 figure_kind_name(k));
        add_note(unused, unusedlen, note);
    }
    if (sink_set && k != FIGURE_SINKAGE) {
        snprintf(note, sizeof note, "Z0=FROM:TO does not act on the %s plot (it sets the sinkage plot's range)",
                 figure_kind_name(k));
        add_note(unused, unusedlen, note);
    }
    if (slip_set && k != FIGURE_SLIP && k != FIGURE_TORQUE) {
        snprintf(note, sizeof note, "sigma does not act on the %s plot (it sets the slip range of the slip "
                 "and torque plots)",
                 figure_kind_name(k));
        add_note(unused, unusedlen, note);
    }
    *kind = k;
    *opts = o;
    return TT_OK;
}

void figure_options_describe(figure_kind kind, const figure_options *o, char *buf, size_t len)
{
    if (len == 0)
        return;
    buf[0] = '\0';
    size_t used = 0;
    if (kind == FIGURE_SLIP && o->ndepths > 0) {
        used += (size_t)snprintf(buf + used, len - used, "Z0 = ");
        for (size_t k = 0; k < o->ndepths && used < len; k++)
            used += (size_t)snprintf(buf + used, len - used, "%s%.6g", k ? ", " : "", o->depth[k] * CM);
        if (used < len)
            used += (size_t)snprintf(buf + used, len - used, " cm");
    }
    if (kind == FIGURE_SINKAGE && o->sinkage_given && used < len)
        used += (size_t)snprintf(buf + used, len - used, "Z0 %.6g to %.6g cm", o->sinkage_from * CM,
                                 o->sinkage_to * CM);
    if ((kind == FIGURE_SLIP || kind == FIGURE_TORQUE) && o->slip_given && used < len)
        used += (size_t)snprintf(buf + used, len - used, "%sσ_o %.6g to %.6g", used ? "; " : "",
                                 o->slip_from, o->slip_to);
    if (used == 0)
        snprintf(buf, len, "defaults");
}

tt_status figure_with_band(const figure *f, const double (*lo)[FIGURE_MAX_POINTS],
                           const double (*hi)[FIGURE_MAX_POINTS], size_t nsamples, figure *out)
{
    if (f->kind != FIGURE_SLIP || f->nseries < 2)
        return TT_ERR_INVALID;
    *out = *f;
    out->nseries = 2;
    static const char *const names[2] = { "M_o", "M_i" };
    for (int t = 0; t < 2; t++) {
        for (int edge = 0; edge < 2; edge++) {
            figure_series *b = &out->series[2 + 2 * t + edge];
            *b = f->series[t];
            b->style = FIGURE_STYLE(t, 2);
            b->band = true;
            b->coincident = b->labelled = false;
            b->label[0] = '\0';
            if (edge == 0)
                snprintf(b->label, sizeof b->label, "%s 90 %% band (%zu samples)", names[t], nsamples);
            const double *y = edge ? hi[t] : lo[t];
            for (size_t i = 0; i < b->n; i++) {
                b->valid[i] = f->series[t].valid[i] && isfinite(y[i]);
                b->y[i] = y[i];
                if (b->valid[i]) {
                    out->y_min = fmin(out->y_min, y[i]);
                    out->y_max = fmax(out->y_max, y[i]);
                }
            }
        }
    }
    out->nseries = 6;
    return TT_OK;
}
