/* sweep.h — results of the model over a range of any numeric parameter,
 * into a caller's array (the plots and batch --sweep use it). */
#ifndef TT_SWEEP_H
#define TT_SWEEP_H

#include <stddef.h>
#include "model.h"

typedef struct {
    double value;       /* the swept parameter's SI value at this point */
    tt_status status;   /* TT_OK, TT_ERR_ACCURACY, TT_ERR_INVALID for an invalid point, or
                           what tt_evaluate_with says (TT_ERR_NO_SOLUTION, TT_ERR_BUDGET, ...) */
    tt_result result;   /* valid when status is TT_OK or TT_ERR_ACCURACY */
} tt_sweep_point;

/* n points evenly from `from` to `to` (inclusive; n = 1 gives `from`).
 * Each point's patch integrals start from the final boxes of the point
 * before (docs/model.md §8), so a point agrees with the same point
 * computed alone (tt_evaluate) to within its stated errors, not bit for
 * bit. Points outside the parameter's range are marked TT_ERR_INVALID, not
 * computed. Returns TT_ERR_INVALID if p is not numeric, else TT_OK (the
 * per-point status says which points are valid). */
tt_status tt_sweep(const tt_scenario *base, const tt_param *p, double from, double to,
                   size_t n, tt_sweep_point *out);

/* The same, spending from the caller's budget (NULL: no limit beyond
 * TT_BUDGET_POINT per point, no cancel callback): each point at most
 * TT_BUDGET_POINT evaluations; once the budget has stopped (spent, or its
 * cancel callback said so), the remaining points say TT_ERR_BUDGET or
 * TT_ERR_CANCELLED without being computed. */
tt_status tt_sweep_with(const tt_scenario *base, const tt_param *p, double from, double to,
                        size_t n, tt_budget *budget, tt_sweep_point *out);

#endif
