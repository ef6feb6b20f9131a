/* budget.c — the work allowance of a solve (see budget.h). */
#include "budget.h"

void tt_budget_init(tt_budget *b, size_t limit, tt_cancel_fn cancel, void *ctx)
{
    *b = (tt_budget){.limit = limit, .cancel = cancel, .cancel_ctx = ctx,
                     .next_poll = TT_BUDGET_POLL, .stop = TT_OK};
}

size_t tt_budget_left(const tt_budget *b)
{
    if (b->stop != TT_OK || b->used >= b->limit)
        return 0;
    return b->limit - b->used;
}

bool tt_budget_poll(tt_budget *b)
{
    if (b->stop == TT_OK && b->cancel && b->cancel(b->cancel_ctx))
        b->stop = TT_ERR_CANCELLED;
    return b->stop == TT_OK;
}

void tt_budget_exhaust(tt_budget *b)
{
    if (b->stop == TT_OK)
        b->stop = TT_ERR_BUDGET;
}

bool tt_budget_spend(tt_budget *b, size_t n)
{
    b->used += n;
    if (b->used > b->limit)
        tt_budget_exhaust(b);
    if (b->used >= b->next_poll) {
        b->next_poll = b->used + TT_BUDGET_POLL;
        tt_budget_poll(b);
    }
    return b->stop == TT_OK;
}

void tt_budget_child(tt_budget *child, const tt_budget *parent, size_t limit)
{
    const size_t left = tt_budget_left(parent);
    tt_budget_init(child, limit < left ? limit : left, parent->cancel, parent->cancel_ctx);
    child->stop = parent->stop;
    child->bounded = left <= limit;
    /* the polls keep their spacing across the points */
    child->next_poll = parent->next_poll > parent->used ? parent->next_poll - parent->used : 0;
}

void tt_budget_join(tt_budget *parent, const tt_budget *child)
{
    parent->used += child->used;
    parent->next_poll = parent->used + (child->next_poll > child->used
                                        ? child->next_poll - child->used : 0);
    if (child->stop == TT_ERR_CANCELLED && parent->stop == TT_OK)
        parent->stop = TT_ERR_CANCELLED;
    else if (child->stop == TT_ERR_BUDGET && child->bounded)
        tt_budget_exhaust(parent);
}
