/* sensitivity.c — derivatives and elasticities of the results by
 * Richardson-extrapolated finite differences (sensitivity.h). */
#include "sensitivity.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* The relative noise that sets the step is capped: a result that is ~0
 * (s_0 of a pivot turn) must not blow the step up. */
#define EPS_REL_MAX 1e-4
#define MAX_SHRINK 12            /* halvings of h when the range is narrow */

static bool is_sinkage(const tt_param *p)
{
    return strcmp(p->key, "turn.sinkage") == 0 || strcmp(p->key, "turn.sinkage_inner") == 0;
}

static void read_outputs(const tt_scenario *s, const tt_result *r, double y[TT_OUT_COUNT],
                         double e[TT_OUT_COUNT])
{
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        y[k] = tt_output_value(r, (tt_output)k);
        e[k] = tt_output_noise(s, r, (tt_output)k);
    }
}

tt_sensitivity_row *tt_sensitivity_row_of(tt_sensitivity *sens, const tt_param *p)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    if (!p || p < t || p >= t + n || (size_t)(p - t) >= sens->count)
        return NULL;
    return &sens->row[p - t];
}

tt_status tt_sensitivity_prepare(const tt_scenario *s, const tt_result *near, tt_sensitivity *sens)
{
    memset(sens, 0, sizeof *sens);
    sens->scenario = *s;
    sens->tolerance = fmin(s->model.tolerance, TT_SENSITIVITY_TOLERANCE);
    if (!(sens->tolerance > 0.0))
        sens->tolerance = TT_SENSITIVITY_TOLERANCE;
    sens->scenario.model.tolerance = sens->tolerance;
    size_t n;
    const tt_param *t = tt_param_table(&n);
    sens->count = n < TT_SENSITIVITY_MAX_INPUTS ? n : TT_SENSITIVITY_MAX_INPUTS;
    sens->status = tt_evaluate_near(&sens->scenario, near, &sens->base);
    sens->evaluations = 1;
    for (size_t i = 0; i < sens->count; i++) {
        tt_sensitivity_row *row = &sens->row[i];
        const tt_param *p = &t[i];
        row->param = p;
        row->value = tt_param_get(s, p);
        if (p->quantity == TT_Q_CHOICE || (p->flags & (TT_PARAM_BOOL | TT_PARAM_INT | TT_PARAM_WHOLE)))
            row->state = TT_SENSITIVITY_CHOICE;    /* (a count, like vehicle.road_wheels, has no derivative) */
        else if (strcmp(p->key, "model.tolerance") == 0)
            row->state = TT_SENSITIVITY_NUMERICAL;
        else if (!tt_param_is_active(s, p))
            row->state = TT_SENSITIVITY_INACTIVE;
        else
            row->state = TT_SENSITIVITY_PENDING;
    }
    if (sens->status != TT_OK && sens->status != TT_ERR_ACCURACY)
        return sens->status;
    read_outputs(&sens->scenario, &sens->base, sens->value, sens->noise);
    for (int k = 0; k < TT_OUT_COUNT; k++)
        sens->defined[k] = tt_output_defined(s, (tt_output)k);
    return sens->status;
}

/* One evaluation at x: the sinkage only moves the bulldozing (with imposed
 * kinematics), so the patch integrals of the point are reused; E4 starts
 * from the point's equilibrium. */
static tt_status eval_at(const tt_sensitivity *sens, const tt_param *p, double x, double y[TT_OUT_COUNT],
                         double e[TT_OUT_COUNT])
{
    tt_scenario ps = sens->scenario;
    tt_param_set(&ps, p, x);
    tt_result r;
    tt_status st;
    if (is_sinkage(p) && ps.model.kinematics == TT_KIN_IMPOSED)
        st = tt_evaluate_sinkage_only(&ps, &sens->base, &r);
    else
        st = tt_evaluate_near(&ps, &sens->base, &r);
    if (st != TT_OK && st != TT_ERR_ACCURACY)
        return st;
    read_outputs(&ps, &r, y, e);
    return TT_OK;
}

/* The step from the noise: the largest relative error bound of the results
 * (s_0 left out: it is ~0, so its relative error says nothing about the
 * integrals). */
static double base_step(const tt_sensitivity *sens, const tt_param *p, double x)
{
    double eps = 4.0 * DBL_EPSILON;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        if (!sens->defined[k] || sens->value[k] == 0.0 || k == TT_OUT_OFFSET_S0)
            continue;
        eps = fmax(eps, fmin(sens->noise[k] / fabs(sens->value[k]), EPS_REL_MAX));
    }
    /* the input's own scale (its coarse UI step where it is ~0); next to an open bound (sigma -> 1, b -> 0),
     * where the model is singular, the distance to it */
    double scale = fmax(fabs(x), p->coarse_step);
    if (p->min_open && x - p->min > 0.0)
        scale = fmin(scale, x - p->min);
    if (p->max_open && p->max - x > 0.0)
        scale = fmin(scale, p->max - x);
    return scale * cbrt(3.0 * eps);
}

static bool in_range(const tt_param *p, double x)
{
    return tt_param_check(p, x, NULL, 0) == TT_OK;
}

/* Offsets (in units of h) of the points each scheme evaluates. */
static const int CENTRAL[4] = { -2, -1, 1, 2 };
static const int FORWARD[3] = { 1, 2, 4 };
static const int BACKWARD[3] = { -1, -2, -4 };

static bool scheme_fits(const tt_param *p, double x, double h, const int *off, int n)
{
    for (int i = 0; i < n; i++)
        if (!in_range(p, x + off[i] * h))
            return false;
    return true;
}

/* Values at x + off[i] h; TT_OK or the first failing status. */
static tt_status eval_points(const tt_sensitivity *sens, tt_sensitivity_row *row, double h, const int *off, int n,
                             double y[][TT_OUT_COUNT], double e[][TT_OUT_COUNT])
{
    for (int i = 0; i < n; i++) {
        row->evaluations++;
        const tt_status st = eval_at(sens, row->param, row->value + off[i] * h, y[i], e[i]);
        if (st != TT_OK)
            return st;
    }
    return TT_OK;
}

static void finish_value(const tt_sensitivity *sens, const tt_sensitivity_row *row, int k, double d, double err,
                         tt_sensitivity_value *v)
{
    v->derivative = d;
    v->derivative_error = err;
    const double x = row->value, y = sens->value[k];
    if (x == 0.0) {
        v->elasticity = 0.0;
        v->elasticity_error = 0.0;
    } else if (y == 0.0 || fabs(y) <= sens->noise[k]) {
        v->elasticity = NAN;
        v->elasticity_error = NAN;
    } else {
        v->elasticity = x * d / y;
        v->elasticity_error = fabs(x / y) * err;
    }
}

static void central(const tt_sensitivity *sens, tt_sensitivity_row *row, double h, double y[][TT_OUT_COUNT],
                    double e[][TT_OUT_COUNT])
{
    /* rows of y: x-2h, x-h, x+h, x+2h */
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        const double d1 = (y[2][k] - y[1][k]) / (2.0 * h);
        const double d2 = (y[3][k] - y[0][k]) / (4.0 * h);
        const double d = (8.0 * (y[2][k] - y[1][k]) - (y[3][k] - y[0][k])) / (12.0 * h);
        const double noise = (8.0 * (e[2][k] + e[1][k]) + e[3][k] + e[0][k]) / (12.0 * h);
        finish_value(sens, row, k, d, fabs(d1 - d2) / 3.0 + noise, &row->out[k]);
    }
}

static void one_sided(const tt_sensitivity *sens, tt_sensitivity_row *row, double h, double sign,
                      double y[][TT_OUT_COUNT], double e[][TT_OUT_COUNT])
{
    /* rows of y: x + sign h, x + 2 sign h, x + 4 sign h; the point itself from sens */
    const double sh = sign * h;
    for (int k = 0; k < TT_OUT_COUNT; k++) {
        const double y0 = sens->value[k], e0 = sens->noise[k];
        const double d1 = (-3.0 * y0 + 4.0 * y[0][k] - y[1][k]) / (2.0 * sh);
        const double d2 = (-3.0 * y0 + 4.0 * y[1][k] - y[2][k]) / (4.0 * sh);
        const double d = (-21.0 * y0 + 32.0 * y[0][k] - 12.0 * y[1][k] + y[2][k]) / (12.0 * sh);
        const double noise = (21.0 * e0 + 32.0 * e[0][k] + 12.0 * e[1][k] + e[2][k]) / (12.0 * h);
        finish_value(sens, row, k, d, fabs(d1 - d2) / 3.0 + noise, &row->out[k]);
    }
}

static tt_status compute_row(const tt_sensitivity *sens, tt_sensitivity_row *row)
{
    if (sens->status != TT_OK && sens->status != TT_ERR_ACCURACY) {
        row->state = TT_SENSITIVITY_FAILED;
        row->status = sens->status;
        return sens->status;
    }
    const tt_param *p = row->param;
    const double x = row->value;
    double h = base_step(sens, p, x);
    double y[4][TT_OUT_COUNT], e[4][TT_OUT_COUNT];
    tt_status last = TT_ERR_RANGE;
    /* central if both sides fit the range, else the side that does; a side
     * whose points fail (a cross-field limit, no steady turn) is dropped
     * and the other one tried; a narrow range or a nearby cross-field limit
     * halves the step */
    for (int shrink = 0; shrink <= MAX_SHRINK; shrink++, h *= 0.5) {
        const bool c_fit = scheme_fits(p, x, h, CENTRAL, 4);
        const bool f_fit = scheme_fits(p, x, h, FORWARD, 3);
        const bool b_fit = scheme_fits(p, x, h, BACKWARD, 3);
        if (!c_fit && !f_fit && !b_fit)
            continue;
        row->step = h;
        if (c_fit) {
            last = eval_points(sens, row, h, CENTRAL, 4, y, e);
            if (last == TT_OK) {
                row->scheme = TT_SENSITIVITY_CENTRAL;
                central(sens, row, h, y, e);
                row->state = TT_SENSITIVITY_OK;
                return TT_OK;
            }
        }
        /* the forward side first where it is the roomier one */
        const bool forward_first = (p->max - x) >= (x - p->min);
        for (int side = 0; side < 2; side++) {
            const bool forward = (side == 0) == forward_first;
            if (!(forward ? f_fit : b_fit))
                continue;
            last = eval_points(sens, row, h, forward ? FORWARD : BACKWARD, 3, y, e);
            if (last == TT_OK) {
                row->scheme = forward ? TT_SENSITIVITY_FORWARD : TT_SENSITIVITY_BACKWARD;
                one_sided(sens, row, h, forward ? 1.0 : -1.0, y, e);
                row->state = TT_SENSITIVITY_OK;
                return TT_OK;
            }
        }
        /* a cross-field limit nearby (b < B, V_o > V_i) is found by validation
         * alone, cheaply: try a smaller step; an equilibrium that does not
         * exist (E4) costs a search per point, and a smaller step rarely helps */
        if (last != TT_ERR_INVALID)
            break;
    }
    row->state = TT_SENSITIVITY_FAILED;
    row->status = last;
    return last;
}

tt_status tt_sensitivity_row_compute(tt_sensitivity *sens, size_t index)
{
    if (index >= sens->count)
        return TT_ERR_INVALID;
    tt_sensitivity_row *row = &sens->row[index];
    if (row->state != TT_SENSITIVITY_PENDING)
        return TT_OK;
    const tt_status st = compute_row(sens, row);
    sens->evaluations += row->evaluations;
    return st;
}

tt_status tt_sensitivity_compute(const tt_scenario *s, const tt_result *near, tt_sensitivity *sens)
{
    const tt_status st = tt_sensitivity_prepare(s, near, sens);
    if (st != TT_OK && st != TT_ERR_ACCURACY)
        return st;
    for (size_t i = 0; i < sens->count; i++)
        tt_sensitivity_row_compute(sens, i);
    return st;
}

tt_status tt_sensitivity_effects(const tt_sensitivity *sens, size_t index, double fraction, double minus[TT_OUT_COUNT],
                          double plus[TT_OUT_COUNT])
{
    for (int k = 0; k < TT_OUT_COUNT; k++)
        minus[k] = plus[k] = NAN;
    if (index >= sens->count || (sens->status != TT_OK && sens->status != TT_ERR_ACCURACY))
        return TT_ERR_INVALID;
    const tt_sensitivity_row *row = &sens->row[index];
    if (row->state != TT_SENSITIVITY_OK && row->state != TT_SENSITIVITY_PENDING)
        return TT_ERR_INVALID;
    const double x = row->value;
    if (x == 0.0) {
        for (int k = 0; k < TT_OUT_COUNT; k++)
            minus[k] = plus[k] = 0.0;
        return TT_OK;
    }
    tt_status worst = TT_OK;
    for (int side = 0; side < 2; side++) {
        double *out = side ? plus : minus;
        const double xs = x * (side ? 1.0 + fraction : 1.0 - fraction);
        if (!in_range(row->param, xs)) {
            worst = TT_ERR_RANGE;
            continue;
        }
        double y[TT_OUT_COUNT], e[TT_OUT_COUNT];
        const tt_status st = eval_at(sens, row->param, xs, y, e);
        if (st != TT_OK) {
            worst = st;
            continue;
        }
        for (int k = 0; k < TT_OUT_COUNT; k++)
            out[k] = y[k] - sens->value[k];
    }
    return worst;
}
