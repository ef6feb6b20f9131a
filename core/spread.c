/* spread.c — per-input uncertainty: parse, check and format (spread.h). */
#include "spread.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

static const char *const KIND_NAMES[TT_SPREAD_KIND_COUNT] = { "normal", "uniform" };


const char *tt_spread_kind_name(tt_spread_kind kind)
{
    return (unsigned)kind < TT_SPREAD_KIND_COUNT ? KIND_NAMES[kind] : "?";
}

void tt_spread_clear(tt_spread_set *set)
{
    memset(set, 0, sizeof *set);
}

size_t tt_spread_count(const tt_spread_set *set)
{
    size_t n = 0;
    for (size_t i = 0; set && i < TT_SPREAD_MAX_KEYS; i++)
        n += set->sd[i] > 0.0;
    return n;
}

size_t tt_spread_row(const tt_param *p)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    return (size_t)(p - t);
}

bool tt_spread_allowed(const tt_param *p, char *err, size_t errlen)
{
    if (p->quantity == TT_Q_CHOICE || (p->flags & (TT_PARAM_BOOL | TT_PARAM_INT))) {
        tt_errorf(err, errlen, "%s: a choice has no spread; spreads are for numeric inputs", p->key);
        return false;
    }
    if (strcmp(p->key, "model.tolerance") == 0) {
        tt_errorf(err, errlen, "%s: a numerical setting, not an uncertain input", p->key);
        return false;
    }
    if (p->flags & TT_PARAM_WHOLE) {
        tt_errorf(err, errlen, "%s: a count takes whole values only; spreads are for continuous inputs", p->key);
        return false;
    }
    if (tt_spread_row(p) >= TT_SPREAD_MAX_KEYS) {
        tt_errorf(err, errlen, "%s: internal: key table larger than TT_SPREAD_MAX_KEYS", p->key);
        return false;
    }
    return true;
}

/* "1000 kPa" of a span in p's display unit. */
static void shown(const tt_param *p, double si, char *buf, size_t len)
{
    tt_units_format(buf, len, p->quantity, si, p->unit, 10);
}

tt_status tt_spread_check(const tt_param *p, double sd, char *err, size_t errlen)
{
    if (!tt_spread_allowed(p, err, errlen))
        return TT_ERR_INVALID;
    const double width = p->max - p->min;
    if (!isfinite(sd) || sd < 0.0 || sd > width) {
        char v[64], w[64];
        shown(p, sd, v, sizeof v);
        shown(p, width, w, sizeof w);
        tt_errorf(err, errlen, "%s: spread %s out of range; allowed 0 ≤ sd ≤ %s (the width of its range)", p->key,
                isfinite(sd) ? v : "(not a number)", w);
        return TT_ERR_RANGE;
    }
    return TT_OK;
}

tt_status tt_spread_parse(const tt_param *p, const char *text, double *sd, tt_spread_kind *kind, char *err,
                          size_t errlen)
{
    if (!tt_spread_allowed(p, err, errlen))
        return TT_ERR_INVALID;
    if (!text)
        text = "";
    char number[128];
    tt_spread_kind k = TT_SPREAD_NORMAL;
    const char *comma = strrchr(text, ',');
    size_t n = comma ? (size_t)(comma - text) : strlen(text);
    if (n >= sizeof number) {
        tt_errorf(err, errlen, "%s: spread too long", p->key);
        return TT_ERR_PARSE;
    }
    memcpy(number, text, n);
    number[n] = '\0';
    if (comma) {
        char word[32];
        const char *w = comma + 1;
        while (*w == ' ' || *w == '\t')
            w++;
        size_t wl = strlen(w);
        while (wl > 0 && (w[wl - 1] == ' ' || w[wl - 1] == '\t'))
            wl--;
        bool known = false;
        if (wl < sizeof word) {
            memcpy(word, w, wl);
            word[wl] = '\0';
            for (int i = 0; i < TT_SPREAD_KIND_COUNT; i++)
                if (strcasecmp(word, KIND_NAMES[i]) == 0) {
                    k = (tt_spread_kind)i;
                    known = true;
                }
        }
        if (!known) {
            tt_errorf(err, errlen, "%s: unknown distribution '%.*s'; allowed normal (default), uniform", p->key,
                    (int)(wl < 40 ? wl : 40), w);
            return TT_ERR_PARSE;
        }
    }
    double v;
    char why[240];
    tt_status st = tt_param_parse(p, number, &v, why, sizeof why);
    if (st != TT_OK) {
        /* tt_param_parse names the key already: "soil.cohesion: unknown unit ..." */
        tt_errorf(err, errlen, "%s (spread)", why);
        return st;
    }
    st = tt_spread_check(p, v, err, errlen);
    if (st != TT_OK)
        return st;
    if (sd)
        *sd = v;
    if (kind)
        *kind = k;
    return TT_OK;
}

tt_status tt_spread_assign(tt_spread_set *set, const tt_param *p, const char *text, char *err, size_t errlen)
{
    double sd;
    tt_spread_kind kind;
    const tt_status st = tt_spread_parse(p, text, &sd, &kind, err, errlen);
    if (st != TT_OK)
        return st;
    const size_t row = tt_spread_row(p);
    set->sd[row] = sd;
    set->kind[row] = (unsigned char)kind;
    return TT_OK;
}

int tt_spread_format(const tt_param *p, double sd, tt_spread_kind kind, char *buf, size_t len)
{
    char v[96];
    tt_units_format_roundtrip(v, sizeof v, p->quantity, sd, p->unit);
    return snprintf(buf, len, "%s%s", v, kind == TT_SPREAD_UNIFORM ? ", uniform" : "");
}

int tt_spread_describe(const tt_param *p, double sd, tt_spread_kind kind, char *buf, size_t len)
{
    char v[96];
    tt_units_format(v, sizeof v, p->quantity, sd, p->unit, p->digits < 3 ? p->digits : 3);
    return snprintf(buf, len, "± %s%s", v, kind == TT_SPREAD_UNIFORM ? " uniform" : "");
}
