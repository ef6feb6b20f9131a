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

#define KNM 1e-3   /* N*m -> kN*m */
#define CM  1e2    /* m -> cm */

/* The slip plot's default range, as in the paper's Figs. 8-9. */
#define SLIP_FROM 0.05
#define SLIP_TO   0.95

static const char *const kind_names[FIGURE_KIND_COUNT] = { "slip", "sinkage", "torque", "field" };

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

/* The slip range of the slip and torque plots: the paper's 0.05..0.95
 * inside the parameter's allowed range. */
static void slip_range(const tt_param *p, double *from, double *to)
{
    double lo, hi;
    param_interval(p, &lo, &hi);
    *from = clampd(SLIP_FROM, lo, hi);
    *to = clampd(SLIP_TO, lo, hi);
}

/* The three depths of the slip plot: the current one first, then half and
 * one and a half times it (within the parameter range). */
static size_t slip_depths(const tt_param *pz, double z0, double depth[3])
{
    double lo, hi;
    param_interval(pz, &lo, &hi);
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
} op_point;

/* FIGURE_SLIP and FIGURE_TORQUE share the sweep over the outer slip.
 * s is the scenario the curves are computed for (imposed kinematics). */
static tt_status build_slip_like(figure_kind kind, const tt_scenario *s, const op_point *op,
                                 size_t n, figure *f)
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
    slip_range(ps, &from, &to);
    tt_sweep_point *pts = calloc(n, sizeof *pts);
    if (!pts)
        return TT_ERR_NO_MEMORY;
    tt_status st = tt_sweep(s, ps, from, to, n, pts);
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
    double depth[3];
    size_t nd = slip_depths(pz, z0, depth);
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
            if (d > 0) {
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
    }
    free(pts);
    return TT_OK;
}

/* FIGURE_SINKAGE: M_o, M_i and M_d versus Z_0 from 0 to twice the current
 * depth. One full evaluation; every other depth reuses its integrals. */
static tt_status build_sinkage(const tt_scenario *s, const op_point *op, size_t n, figure *f)
{
    const tt_param *pz = tt_param_find("turn.sinkage");
    if (!pz)
        return TT_ERR_UNKNOWN_KEY;
    f->x_key = pz->key;

    const tt_result cur = op->r;
    const bool cur_ok = op->ok;
    double z0 = cur_ok ? cur.outer.sinkage : s->turn.sinkage;

    double lo, hi;
    param_interval(pz, &lo, &hi);
    double from = clampd(0.0, lo, hi);
    double to = clampd(fmax(2.0 * z0, 0.05), lo, hi);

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
    bool ref_ok = point_ok(tt_evaluate(&base, &ref));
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

tt_status figure_build(figure_kind kind, const tt_scenario *s, size_t npoints, figure *out)
{
    if (!s || !out || (int)kind < 0 || kind >= FIGURE_KIND_COUNT || kind == FIGURE_FIELD)
        return figure_build_with(kind, s, NULL, npoints, out);
    tt_result cur;
    tt_evaluate(s, &cur);
    return figure_build_with(kind, s, &cur, npoints, out);
}

tt_status figure_build_with(figure_kind kind, const tt_scenario *s, const tt_result *cur,
                            size_t npoints, figure *out)
{
    if (!out)
        return TT_ERR_INVALID;
    memset(out, 0, sizeof *out);
    if (!s || !cur || (int)kind < 0 || kind >= FIGURE_KIND_COUNT || kind == FIGURE_FIELD)
        return TT_ERR_INVALID;
    out->kind = kind;
    size_t n = npoints < 2 ? 2 : npoints > FIGURE_MAX_POINTS ? FIGURE_MAX_POINTS : npoints;

    op_point op;
    op.r = *cur;
    tt_status pst = cur->status;
    op.ok = point_ok(pst);
    op.slip = op.ok && op.r.predicted ? op.r.outer.slip : s->turn.slip_outer;

    /* Predicted kinematics (E4): one equilibrium above; the curves are the
     * paper's model at imposed kinematics through the predicted point. */
    const tt_scenario *curves = s;
    tt_scenario imposed;
    bool predicted = s->model.kinematics == TT_KIN_PREDICTED;
    if (predicted) {
        imposed_through(s, op.ok ? &op.r : NULL, &imposed);
        curves = &imposed;
    }

    tt_status st = kind == FIGURE_SINKAGE ? build_sinkage(curves, &op, n, out)
                                          : build_slip_like(kind, curves, &op, n, out);
    if (predicted) {
        if (op.ok) {
            snprintf(out->note, sizeof out->note, "curves: paper's model at imposed slip; ● predicted");
            snprintf(out->marker_label, sizeof out->marker_label, "predicted (E4)");
        } else {
            snprintf(out->note, sizeof out->note, "no steady turn (E4): paper's model at the given slip");
        }
    }
    compute_range(out);
    if (st != TT_OK)
        return st;
    if (predicted && !op.ok && pst == TT_ERR_NO_SOLUTION)
        return pst;
    return any_valid(out) ? TT_OK : TT_ERR_INVALID;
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

    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        const tt_fieldcheck_run *run = &d->runs[i];
        bool ok = point_ok(pred[i].status);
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
    lo = fmin(lo, 0.0);            /* the 1:1 line from the origin */
    series_init(one, "1:1", FIGURE_STYLE(2, 1), 2);
    one->x[0] = one->y[0] = lo;
    one->x[1] = one->y[1] = hi;
    one->valid[0] = one->valid[1] = any;
    out->nseries = 3;
    compute_range(out);
    return any ? TT_OK : TT_ERR_INVALID;
}
