/* budget.h — the work allowance of one solve, and a way to stop it early.
 *
 * Every solve in the core spends integrand evaluations from a budget: the
 * patch integrals (docs/model.md §8), the steady-turn equilibrium of E4,
 * the field-check fit of E6. Counting evaluations rather than seconds
 * makes the stop deterministic: the same input gives the same answer, or
 * the same TT_ERR_BUDGET, on every machine. One evaluation costs 15-30 ns
 * on the build machine (up to 110 ns in the slowest integrands seen), so
 * the default for one operating point, TT_BUDGET_POINT, is at most about a
 * quarter of a second of work; a usual point needs 1e3-1e5 evaluations.
 *
 * A front end may add a cancel callback. The core polls it about every
 * TT_BUDGET_POLL evaluations (well under a millisecond of work) and, when
 * it returns true, stops with TT_ERR_CANCELLED. The callback must be
 * cheap and must not call back into the solve; reading a flag that a
 * signal handler or an input poll sets is the intended use.
 *
 * Use: tt_budget b; tt_budget_init(&b, TT_BUDGET_POINT, cancel, ctx);
 * pass &b to a *_with() entry; afterwards b.used says what was spent and
 * b.stop why the work ended early (TT_OK if it did not). A budget that
 * has stopped stays stopped. */
#ifndef TT_BUDGET_H
#define TT_BUDGET_H

#include <stdbool.h>
#include <stddef.h>
#include "status.h"

#define TT_BUDGET_POINT 2000000u   /* one operating point, with or without E4 */
#define TT_BUDGET_POLL 8192u       /* evaluations between polls of the cancel callback */
#define TT_BUDGET_UNLIMITED ((size_t)-1) /* a parent that only counts (and may cancel) */

typedef bool (*tt_cancel_fn)(void *ctx);   /* true: stop now */

typedef struct {
    size_t limit;          /* evaluations allowed */
    size_t used;           /* evaluations spent (the core adds to it) */
    tt_cancel_fn cancel;   /* NULL, or polled while work goes on */
    void *cancel_ctx;
    size_t next_poll;      /* `used` at which cancel is polled next */
    tt_status stop;        /* TT_OK; TT_ERR_BUDGET once spent; TT_ERR_CANCELLED */
    bool bounded;          /* a child whose limit is what its parent had left */
} tt_budget;

void tt_budget_init(tt_budget *b, size_t limit, tt_cancel_fn cancel, void *ctx);

/* Evaluations that may still be spent (0 once stopped). */
size_t tt_budget_left(const tt_budget *b);

/* Record n evaluations that were made (a solve asks tt_budget_left first
 * and never makes more); polls the cancel callback when TT_BUDGET_POLL
 * more have been spent since the last poll. False, with b->stop set, once
 * the work is to stop. */
bool tt_budget_spend(tt_budget *b, size_t n);

/* Poll the cancel callback now (at the start of a long stage); false, with
 * b->stop set, if the work is to stop. */
bool tt_budget_poll(tt_budget *b);

/* A solve that needs more than tt_budget_left: b->stop = TT_ERR_BUDGET
 * (unless it stopped already). */
void tt_budget_exhaust(tt_budget *b);

/* Work made of many points (a sweep, the runs of a field check, a fit):
 * each point gets a child budget of at most `limit` evaluations and no
 * more than the parent has left, with the parent's cancel callback;
 * tt_budget_join then adds what the child spent to the parent, and stops
 * the parent if the child was cancelled, or ran out where its limit was
 * what the parent had left. A parent that has stopped gives children that
 * have too. */
void tt_budget_child(tt_budget *child, const tt_budget *parent, size_t limit);
void tt_budget_join(tt_budget *parent, const tt_budget *child);

#endif
