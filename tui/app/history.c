/* history.c — the undo ring (history.h). */
#include "history.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void history_init(history_list *h)
{
    memset(h, 0, sizeof *h);
}

static history_step *at(history_list *h, size_t i)
{
    return &h->step[(h->first + i) % HISTORY_MAX];
}

static void drop(history_step *s)
{
    free(s->doc_before);
    free(s->doc_after);
    s->doc_before = s->doc_after = NULL;
}

void history_free(history_list *h)
{
    for (size_t i = 0; i < h->count; i++) drop(at(h, i));
    h->first = h->count = h->done = 0;
}

void history_push(history_list *h, const history_step *s)
{
    /* what was undone cannot be redone after a new change */
    while (h->count > h->done) drop(at(h, --h->count));
    if (h->count == HISTORY_MAX) {
        drop(at(h, 0));
        h->first = (h->first + 1) % HISTORY_MAX;
        h->count--;
        h->done--;
    }
    *at(h, h->count) = *s;
    h->count++;
    h->done = h->count;
}

const history_step *history_undo(history_list *h)
{
    if (h->done == 0) return NULL;
    return at(h, --h->done);
}

const history_step *history_redo(history_list *h)
{
    if (h->done == h->count) return NULL;
    return at(h, h->done++);
}

size_t history_can_undo(const history_list *h) { return h->done; }
size_t history_can_redo(const history_list *h) { return h->count - h->done; }

/* Whether p differs; the inner sinkage only counts when either scenario
 * gives it (otherwise it follows turn.sinkage and is no change of its own). */
static bool differs(const tt_param *p, const tt_scenario *a, const tt_scenario *b)
{
    if (!strcmp(p->key, "turn.sinkage_inner") && !a->turn.sinkage_inner_given && !b->turn.sinkage_inner_given)
        return false;
    return tt_param_get(a, p) != tt_param_get(b, p);
}

const tt_param *history_single_change(const tt_scenario *from, const tt_scenario *to)
{
    size_t n = 0, found = 0;
    const tt_param *t = tt_param_table(&n), *one = NULL;
    for (size_t i = 0; i < n; i++)
        if (differs(&t[i], from, to)) {
            one = &t[i];
            found++;
        }
    return found == 1 ? one : NULL;
}

void history_describe(const tt_scenario *from, const tt_scenario *to, char *buf, size_t len)
{
    size_t n = 0;
    const tt_param *t = tt_param_table(&n);
    const tt_param *diff[4];
    size_t ndiff = 0;
    for (size_t i = 0; i < n; i++)
        if (differs(&t[i], from, to)) {
            if (ndiff < 4) diff[ndiff] = &t[i];
            ndiff++;
        }
    if (ndiff == 0) {
        /* only turn.sinkage_inner's "given" flag can differ without a value */
        snprintf(buf, len, "%s", from->turn.sinkage_inner_given != to->turn.sinkage_inner_given
                                     ? "whether the inner track has a sinkage of its own" : "no value");
        return;
    }
    if (ndiff <= 2) {
        size_t used = 0;
        for (size_t k = 0; k < ndiff && used < len; k++) {
            char a[96], b[96];
            tt_param_format(diff[k], from, a, sizeof a);
            tt_param_format(diff[k], to, b, sizeof b);
            used += (size_t)snprintf(buf + used, len - used, "%s%s %s → %s", k ? " and " : "", diff[k]->key, a, b);
        }
        return;
    }
    size_t used = (size_t)snprintf(buf, len, "%zu values (", ndiff);
    for (size_t k = 0; k < 3 && used < len; k++)
        used += (size_t)snprintf(buf + used, len - used, "%s%s", k ? ", " : "", diff[k]->key);
    if (used < len) snprintf(buf + used, len - used, "%s)", ndiff > 3 ? ", …" : "");
}
