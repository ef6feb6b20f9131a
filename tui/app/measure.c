/* measure.c — measured runs entered in the UI (extension E6). */
#include "measure.h"

#include <ctype.h>
#include <stdarg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "batch_write.h"
#include "outfile.h"
#include "units.h"

static const char *skip_blanks(const char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    return s;
}

/* Which torque a name means: 0 outer, 1 inner, -1 none. */
static int torque_name(const char *s, size_t n)
{
    static const char *const outer[] = { "T_o", "T_outer", "To", "T_out" };
    static const char *const inner[] = { "T_i", "T_inner", "Ti", "T_in" };
    for (size_t i = 0; i < 4; i++) {
        if (strlen(outer[i]) == n && strncasecmp(s, outer[i], n) == 0) return 0;
        if (strlen(inner[i]) == n && strncasecmp(s, inner[i], n) == 0) return 1;
    }
    return -1;
}

/* Start of the next "NAME =" (NAME a word at a word start) at or after s. */
static const char *next_assignment(const char *s, const char *line)
{
    for (const char *p = s; *p; p++) {
        if (p != line && !isspace((unsigned char)p[-1])) continue;
        if (!isalpha((unsigned char)*p)) continue;
        const char *q = p;
        while (isalnum((unsigned char)*q) || *q == '_') q++;
        if (*skip_blanks(q) == '=') return p;
    }
    return NULL;
}

tt_status measure_parse_torques(const char *args, measure_run *r, char *err, size_t errlen)
{
    r->has_T_outer = r->has_T_inner = false;
    r->bare_number = r->negative = false;
    const char *p = skip_blanks(args);
    if (!*p) {
        snprintf(err, errlen, "give the measured torques, e.g. :measure T_o=1.2kN*m T_i=480N*m");
        return TT_ERR_PARSE;
    }
    while (*p) {
        const char *name = p;
        while (isalnum((unsigned char)*p) || *p == '_') p++;
        size_t nlen = (size_t)(p - name);
        const char *eq = skip_blanks(p);
        if (nlen == 0 || *eq != '=') {
            snprintf(err, errlen, "'%.40s': expected T_o=TORQUE or T_i=TORQUE", name);
            return TT_ERR_PARSE;
        }
        int which = torque_name(name, nlen);
        if (which < 0) {
            snprintf(err, errlen, "'%.*s': unknown; the measured torques are T_o (outer) and T_i (inner)",
                     (int)(nlen > 40 ? 40 : nlen), name);
            return TT_ERR_PARSE;
        }
        const char *vs = skip_blanks(eq + 1);
        const char *ve = next_assignment(vs, args);
        if (!ve) ve = vs + strlen(vs);
        char val[128];
        size_t vl = (size_t)(ve - vs);
        while (vl > 0 && isspace((unsigned char)vs[vl - 1])) vl--;
        if (vl == 0 || vl >= sizeof val) {
            snprintf(err, errlen, "%s: no torque given after '='", which ? "T_i" : "T_o");
            return TT_ERR_PARSE;
        }
        memcpy(val, vs, vl);
        val[vl] = '\0';
        double v;
        char why[200];
        if (tt_units_parse(TT_Q_MOMENT, val, &v, why, sizeof why) != TT_OK) {
            snprintf(err, errlen, "%s = '%s': %s", which ? "T_i" : "T_o", val, why);
            return TT_ERR_UNIT;
        }
        if (tt_fieldcheck_torque_check(which ? "T_i" : "T_o", v, err, errlen) != TT_OK)
            return TT_ERR_RANGE;
        if (which == 0 ? r->has_T_outer : r->has_T_inner) {
            snprintf(err, errlen, "%s given twice; give each measured torque once", which ? "T_i" : "T_o");
            return TT_ERR_PARSE;
        }
        char *end;
        strtod(val, &end);
        if (*skip_blanks(end) == '\0') r->bare_number = true;
        if (v < 0) r->negative = true;   /* its magnitude is used: the status line says so */
        if (which == 0) { r->T_outer = fabs(v); r->has_T_outer = true; }
        else { r->T_inner = fabs(v); r->has_T_inner = true; }
        p = ve;
    }
    return TT_OK;
}

tt_status measure_point(const tt_scenario *s, const tt_result *r, measure_run *out,
                          char *err, size_t errlen)
{
    int mode = s->turn.mode;
    if (mode != TT_MODE_BRAKE && mode != TT_MODE_PIVOT && mode != TT_MODE_GENERAL) {
        snprintf(err, errlen, "a field-check run is a brake, pivot or general turn, not straight running");
        return TT_ERR_INVALID;
    }
    out->mode = mode;
    out->slip_outer = r->outer.slip;
    out->skid_inner = mode == TT_MODE_GENERAL ? r->inner.slip : NAN;
    out->inner_ground_speed = mode == TT_MODE_BRAKE ? r->inner.ground_speed : NAN;
    out->sinkage = r->outer.sinkage;
    out->sinkage_inner = r->inner.sinkage;
    out->sinkage_inner_given = r->inner.sinkage != r->outer.sinkage;
    return TT_OK;
}

bool measure_add(measure_list *l, const measure_run *r)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 16;
        measure_run *nr = realloc(l->run, cap * sizeof *nr);
        if (!nr) return false;
        l->run = nr;
        l->cap = cap;
    }
    l->run[l->n++] = *r;
    return true;
}

void measure_clear(measure_list *l)
{
    free(l->run);
    l->run = NULL;
    l->n = l->cap = 0;
}

typedef struct { char *buf; size_t len, cap; bool oom; } sbuf;

__attribute__((format(printf, 2, 3)))
static void sb_add(sbuf *b, const char *fmt, ...)
{
    if (b->oom) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(b->buf + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (n < 0) { b->oom = true; return; }
        if (b->len + (size_t)n < b->cap) { b->len += (size_t)n; return; }
        size_t cap = (b->cap + (size_t)n + 1) * 2;
        char *nb = realloc(b->buf, cap);
        if (!nb) { b->oom = true; return; }
        b->buf = nb;
        b->cap = cap;
    }
}

static void sb_num(sbuf *b, bool has, double v)
{
    char num[40] = "";
    if (has) batch_format_number(num, sizeof num, v);   /* shortest exact text; "" when not finite */
    sb_add(b, ",%s", num);
}

char *measure_csv(const measure_list *l, size_t *len)
{
    static const char *const modes[] = { "brake", "pivot", "general" };
    sbuf b = { malloc(256), 0, 256, false };
    if (!b.buf) return NULL;
    b.buf[0] = '\0';
    bool inner_z = false;
    for (size_t i = 0; i < l->n; i++) inner_z |= l->run[i].sinkage_inner_given;
    sb_add(&b, "# trackturn field-check runs (extension E6), entered with :measure\n"
               "# SI units: slips -, inner_ground_speed m/s, sinkage m, torques N*m; the other\n"
               "# parameters come from the preset the check runs against.\n");
    sb_add(&b, "run,mode,slip_outer,skid_inner,inner_ground_speed,sinkage,%sT_outer,T_inner\n",
           inner_z ? "turn.sinkage_inner," : "");
    for (size_t i = 0; i < l->n; i++) {
        const measure_run *r = &l->run[i];
        sb_add(&b, "run%zu,%s", i + 1, r->mode >= 0 && r->mode < 3 ? modes[r->mode] : "brake");
        sb_num(&b, true, r->slip_outer);
        sb_num(&b, r->mode == TT_MODE_GENERAL, r->skid_inner);
        sb_num(&b, r->mode == TT_MODE_BRAKE, r->inner_ground_speed);
        sb_num(&b, true, r->sinkage);
        if (inner_z) sb_num(&b, true, r->sinkage_inner_given ? r->sinkage_inner : r->sinkage);
        sb_num(&b, r->has_T_outer, r->T_outer);
        sb_num(&b, r->has_T_inner, r->T_inner);
        sb_add(&b, "\n");
    }
    if (b.oom) { free(b.buf); return NULL; }
    if (len) *len = b.len;
    return b.buf;
}

tt_status measure_save(const measure_list *l, const char *path, const tt_file_stamp *expect, char *err,
                         size_t errlen)
{
    size_t len = 0;
    char *text = measure_csv(l, &len);
    if (!text) { snprintf(err, errlen, "out of memory"); return TT_ERR_NO_MEMORY; }
    tt_status st = tt_outfile_write(path, text, len, expect, err, errlen);
    free(text);
    return st;
}

tt_status measure_load(measure_list *l, const char *path, char *err, size_t errlen)
{
    tt_fieldcheck_data d;
    tt_status st = tt_fieldcheck_load(path, &d, err, errlen);
    if (st != TT_OK) return st;
    for (size_t i = 0; i < d.nruns; i++) {
        const tt_fieldcheck_run *fr = &d.runs[i];
        measure_run r = { .mode = TT_MODE_BRAKE, .skid_inner = NAN, .inner_ground_speed = NAN };
        for (size_t c = 0; c < d.ncolumns; c++) {
            if (!fr->given[c]) continue;
            const char *k = d.param[c]->key;
            const double v = fr->value[c];
            if (!strcmp(k, "turn.mode")) r.mode = (int)v;
            else if (!strcmp(k, "turn.slip_outer")) r.slip_outer = v;
            else if (!strcmp(k, "turn.skid_inner")) r.skid_inner = v;
            else if (!strcmp(k, "turn.inner_ground_speed")) r.inner_ground_speed = v;
            else if (!strcmp(k, "turn.sinkage")) r.sinkage = v;
            else if (!strcmp(k, "turn.sinkage_inner")) { r.sinkage_inner = v; r.sinkage_inner_given = true; }
        }
        if (!r.sinkage_inner_given) r.sinkage_inner = r.sinkage;
        r.T_outer = fr->T_outer;
        r.T_inner = fr->T_inner;
        r.has_T_outer = fr->has_T_outer;
        r.has_T_inner = fr->has_T_inner;
        if (!measure_add(l, &r)) {
            tt_fieldcheck_free(&d);
            snprintf(err, errlen, "out of memory");
            return TT_ERR_NO_MEMORY;
        }
    }
    tt_fieldcheck_free(&d);
    return TT_OK;
}
