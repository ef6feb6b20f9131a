/* sweep.c — the model over a range of one parameter. */
#include "sweep.h"

#include <string.h>

/* Does only the bulldozing depend on this parameter? (M_T, F_x, F_y do
 * not depend on Z_0, so a sinkage sweep integrates the patches once.) */
static bool sinkage_only(const tt_param *p)
{
    return strcmp(p->key, "turn.sinkage") == 0 || strcmp(p->key, "turn.sinkage_inner") == 0;
}

/* Where the equilibrium (E4) of the next point of an even sweep is likely:
 * the secant through the last two points (both valid, one step apart),
 * else the last point itself. Only the kinematics are extrapolated; the
 * model reads nothing else from a nearby result. */
static const tt_result *predict(const tt_result *previous, const tt_result *before, tt_result *guess)
{
    if (!previous || !before || !previous->predicted || !before->predicted)
        return previous;
    *guess = *previous;
    guess->outer.ground_speed = 2.0 * previous->outer.ground_speed - before->outer.ground_speed;
    guess->inner.ground_speed = 2.0 * previous->inner.ground_speed - before->inner.ground_speed;
    guess->offset_s0 = 2.0 * previous->offset_s0 - before->offset_s0;
    return guess;
}

tt_status tt_sweep(const tt_scenario *base, const tt_param *p, double from, double to,
                   size_t n, tt_sweep_point *out)
{
    return tt_sweep_with(base, p, from, to, n, NULL, out);
}

tt_status tt_sweep_with(const tt_scenario *base, const tt_param *p, double from, double to,
                        size_t n, tt_budget *budget, tt_sweep_point *out)
{
    if (!p || p->quantity == TT_Q_CHOICE || (p->flags & (TT_PARAM_BOOL | TT_PARAM_INT)))
        return TT_ERR_INVALID;
    tt_budget own;
    if (!budget) {
        tt_budget_init(&own, TT_BUDGET_UNLIMITED, NULL, NULL);
        budget = &own;
    }
    tt_scenario s = *base;
    /* the final boxes of the last point's patch integrals, to start the
     * next point's from (without memory for them, the same answers to
     * within the tolerance) */
    tt_equilibrium_memory memory = {{NULL, NULL}, {NULL, NULL}};
    tt_equilibrium_memory_init(&memory);
    const tt_result *patches = NULL;      /* a valid point whose integrals can be reused */
    const tt_result *previous = NULL;     /* the last valid point */
    const tt_result *before = NULL;       /* the valid point just before it, if any */
    tt_result guess;
    for (size_t i = 0; i < n; i++) {
        tt_sweep_point *pt = &out[i];
        pt->value = (n == 1) ? from : from + (to - from) * (double)i / (double)(n - 1);
        memset(&pt->result, 0, sizeof pt->result);
        if (tt_param_check(p, pt->value, NULL, 0) != TT_OK) {
            pt->status = TT_ERR_INVALID;
            pt->result.status = TT_ERR_INVALID;
            continue;
        }
        tt_param_set(&s, p, pt->value);
        tt_budget point;
        tt_budget_child(&point, budget, TT_BUDGET_POINT);
        /* the sinkage moves the equilibrium (E4): there, each point from the
         * previous one, not a cold solve per depth */
        if (patches && sinkage_only(p) && s.model.kinematics == TT_KIN_IMPOSED)
            pt->status = tt_evaluate_sinkage_only(&s, patches, &pt->result);
        else        /* the previous points start the equilibrium (E4) of this one */
            pt->status = tt_evaluate_reusing(&s, predict(previous, before, &guess), &point, &memory,
                                             &pt->result);
        tt_budget_join(budget, &point);
        before = (pt->status == TT_OK && previous == &out[i - (i > 0)].result) ? previous : NULL;
        if (pt->status == TT_OK)
            previous = &pt->result;
        else
            before = previous = NULL;
        if ((pt->status == TT_OK || pt->status == TT_ERR_ACCURACY) && sinkage_only(p) && !patches)
            patches = &pt->result;
    }
    tt_equilibrium_memory_free(&memory);
    return TT_OK;
}
