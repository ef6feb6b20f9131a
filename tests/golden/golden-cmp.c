/* golden-cmp.c — compare a batch output with its golden file: every word,
 * punctuation mark and line break byte for byte, every number to a
 * relative tolerance in the manner of GSL's gsl_test_rel.
 *
 *   golden-cmp [-t TOLERANCES] [-s] EXPECTED ACTUAL
 *
 * Both files are cut into tokens: line breaks, runs of blanks, single
 * punctuation marks (, ; : " ' ( ) [ ] { } | = < > %) and words (everything
 * else). A word that is entirely a decimal number (sign, digits, point,
 * exponent; no hex, inf or nan) is a number. The token sequences must have
 * the same length and kinds, words and punctuation must be identical, and
 * a run of blanks must be identical too unless it touches a number printed
 * differently (table columns are padded to a width). Two numbers e and a
 * agree when
 *
 *     |a - e| <= max(rel * |e|, abs, q)
 *
 * with rel and abs the tolerance of the number's column (below) and q one
 * unit in the last printed digit of the finer of the two (a number printed
 * with few digits moves by one unit when a tiny change crosses a rounding
 * boundary; q is 0 when both are printed as integers, so counts, indices
 * and equation numbers must be equal). abs is the floor for values that
 * vanish by symmetry and come out as round-off (0 against 2.6e-13).
 *
 * The column of a number is, in this order: its CSV column's header (when
 * the file's first line is a comma-separated list of names), the last JSON
 * key ("key": ...) before it on its line, or the line's first word. The
 * TOLERANCES file has lines "GLOB REL ABS" matched against that name with
 * fnmatch(3), the first match counting; without a match rel = 1e-9 and
 * abs = 1e-12.
 *
 * Exit status 0 when the files agree, 1 when they differ (the first
 * differences go to stdout), 2 on a usage or I/O error. -s prints, per
 * column, the largest |a - e| / max(|e|, abs) seen, to choose tolerances. */
#include <errno.h>
#include <fnmatch.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GC_DEFAULT_REL 1e-9
#define GC_DEFAULT_ABS 1e-12
#define GC_MAX_REPORTS 8

enum gc_kind { GC_NEWLINE, GC_BLANK, GC_PUNCT, GC_WORD, GC_NUMBER };

typedef struct {
    enum gc_kind kind;
    const char *text;
    size_t len;
    size_t line, col;       /* 1-based */
    const char *name;       /* column of a number (points into a name pool) */
    double value;
    double quantum;         /* one unit in the last printed digit; 0 for integers */
} gc_token;

typedef struct {
    char *data;
    size_t size;
    gc_token *tok;
    size_t ntok;
    char **names;           /* CSV header names */
    size_t nnames;
} gc_file;

typedef struct {
    const char *glob;
    double rel, abs;
} gc_tol;

typedef struct {
    const char *name;
    double worst;
} gc_stat;

static bool gc_is_punct(char c)
{
    return c != '\0' && strchr(",;:\"'()[]{}|=<>%", c) != NULL;
}

static bool gc_is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

/* A decimal number and nothing else; *quantum gets one unit in its last
 * digit (0 when it is written as an integer). */
static bool gc_parse_number(const char *s, size_t n, double *value, double *quantum)
{
    size_t i = 0, int_digits = 0, frac_digits = 0;
    long exp10 = 0;
    bool point = false, exponent = false;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        i++;
    while (i < n && s[i] >= '0' && s[i] <= '9') { i++; int_digits++; }
    if (i < n && s[i] == '.') {
        point = true;
        i++;
        while (i < n && s[i] >= '0' && s[i] <= '9') { i++; frac_digits++; }
    }
    if (int_digits + frac_digits == 0)
        return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        exponent = true;
        size_t j = i + 1, digits = 0;
        bool negative = false;
        if (j < n && (s[j] == '+' || s[j] == '-'))
            negative = s[j++] == '-';
        while (j < n && s[j] >= '0' && s[j] <= '9' && digits < 6) {
            exp10 = 10 * exp10 + (s[j] - '0');
            j++;
            digits++;
        }
        if (digits == 0)
            return false;
        if (negative)
            exp10 = -exp10;
        i = j;
    }
    if (i != n)
        return false;
    char buf[128];
    if (n >= sizeof buf)
        return false;
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    *value = strtod(buf, NULL);
    if (errno == ERANGE && !isfinite(*value))
        return false;
    *quantum = (point || exponent) ? pow(10.0, (double)(exp10 - (long)frac_digits)) : 0.0;
    return true;
}

static int gc_read(const char *path, gc_file *f)
{
    memset(f, 0, sizeof *f);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "golden-cmp: %s: %s\n", path, strerror(errno));
        return -1;
    }
    size_t cap = 4096;
    f->data = malloc(cap + 1);
    if (!f->data) {
        fclose(fp);
        return -1;
    }
    size_t got;
    while ((got = fread(f->data + f->size, 1, cap - f->size, fp)) > 0) {
        f->size += got;
        if (f->size == cap) {
            char *bigger = realloc(f->data, 2 * cap + 1);
            if (!bigger) {
                fclose(fp);
                return -1;
            }
            f->data = bigger;
            cap *= 2;
        }
    }
    const bool bad = ferror(fp) != 0;
    fclose(fp);
    if (bad) {
        fprintf(stderr, "golden-cmp: %s: read error\n", path);
        return -1;
    }
    f->data[f->size] = '\0';
    return 0;
}

/* The CSV header: a first line of names joined by commas, nothing else. */
static int gc_csv_header(gc_file *f)
{
    const char *end = strchr(f->data, '\n');
    if (!end || end == f->data || !memchr(f->data, ',', (size_t)(end - f->data)))
        return 0;
    for (const char *p = f->data; p < end; p++)
        if (!(*p == ',' || *p == '_' || *p == '.' || (*p >= 'a' && *p <= 'z') ||
              (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9')))
            return 0;
    for (const char *p = f->data; p <= end; ) {
        const char *q = p;
        while (q < end && *q != ',')
            q++;
        char **more = realloc(f->names, (f->nnames + 1) * sizeof *more);
        if (!more)
            return -1;
        f->names = more;
        f->names[f->nnames] = strndup(p, (size_t)(q - p));
        if (!f->names[f->nnames])
            return -1;
        f->nnames++;
        p = q + 1;
    }
    return 0;
}

static int gc_push(gc_file *f, size_t *cap, gc_token t)
{
    if (f->ntok == *cap) {
        *cap = *cap ? 2 * *cap : 1024;
        gc_token *more = realloc(f->tok, *cap * sizeof *more);
        if (!more)
            return -1;
        f->tok = more;
    }
    f->tok[f->ntok++] = t;
    return 0;
}

/* Cut f->data into tokens and name every number's column. Names are kept
 * as pointers into a pool of NUL-terminated copies owned by *pool. */
static int gc_tokenise(gc_file *f, char ***pool, size_t *npool)
{
    if (gc_csv_header(f) != 0)
        return -1;
    size_t cap = 0, line = 1, col = 1;
    const char *p = f->data, *end = f->data + f->size;
    const char *line_name = NULL, *json_key = NULL;
    size_t field = 0;               /* CSV field index on this line */
    size_t line_start_tok = 0;
    while (p < end) {
        gc_token t = {.text = p, .line = line, .col = col};
        if (*p == '\n') {
            t.kind = GC_NEWLINE;
            t.len = 1;
        } else if (gc_is_blank(*p)) {
            t.kind = GC_BLANK;
            while (p + t.len < end && gc_is_blank(p[t.len]))
                t.len++;
        } else if (gc_is_punct(*p)) {
            t.kind = GC_PUNCT;
            t.len = 1;
        } else {
            t.kind = GC_WORD;
            while (p + t.len < end && p[t.len] != '\n' && !gc_is_blank(p[t.len]) &&
                   !gc_is_punct(p[t.len]))
                t.len++;
            if (gc_parse_number(p, t.len, &t.value, &t.quantum))
                t.kind = GC_NUMBER;
        }
        /* a JSON key: " WORD " : */
        if (t.kind == GC_PUNCT && *p == ':' && f->ntok >= 3 + line_start_tok) {
            const gc_token *q = &f->tok[f->ntok - 1];
            if (q->kind == GC_PUNCT && *q->text == '"' && q[-1].kind == GC_WORD &&
                q[-2].kind == GC_PUNCT && *q[-2].text == '"') {
                char *k = strndup(q[-1].text, q[-1].len);
                char **more = realloc(*pool, (*npool + 1) * sizeof *more);
                if (!k || !more) {
                    free(k);
                    if (more)
                        *pool = more;
                    return -1;
                }
                *pool = more;
                (*pool)[(*npool)++] = k;
                json_key = k;
            }
        }
        if (t.kind == GC_WORD && !line_name) {
            char *k = strndup(p, t.len);
            char **more = realloc(*pool, (*npool + 1) * sizeof *more);
            if (!k || !more) {
                free(k);
                if (more)
                    *pool = more;
                return -1;
            }
            *pool = more;
            (*pool)[(*npool)++] = k;
            line_name = k;
        }
        if (t.kind == GC_NUMBER) {
            if (f->nnames > 1 && line > 1 && field < f->nnames)
                t.name = f->names[field];
            else if (json_key)
                t.name = json_key;
            else
                t.name = line_name ? line_name : "";
        }
        if (t.kind == GC_PUNCT && *p == ',')
            field++;
        if (gc_push(f, &cap, t) != 0)
            return -1;
        p += t.len;
        col += t.len;
        if (t.kind == GC_NEWLINE) {
            line++;
            col = 1;
            line_name = json_key = NULL;
            field = 0;
            line_start_tok = f->ntok;
        }
    }
    return 0;
}

static int gc_read_tolerances(const char *path, gc_tol **tols, size_t *ntols)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        fprintf(stderr, "golden-cmp: %s: %s\n", path, strerror(errno));
        return -1;
    }
    char line[512];
    unsigned lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        char glob[256], extra[2];
        double rel, abs_floor;
        const char *s = line + strspn(line, " \t");
        if (*s == '#' || *s == '\n' || *s == '\0')
            continue;
        if (sscanf(s, "%255s %lf %lf %1s", glob, &rel, &abs_floor, extra) != 3 || !(rel >= 0) ||
            !(abs_floor >= 0)) {
            fprintf(stderr, "golden-cmp: %s:%u: expected GLOB REL ABS\n", path, lineno);
            fclose(fp);
            return -1;
        }
        gc_tol *more = realloc(*tols, (*ntols + 1) * sizeof *more);
        if (!more) {
            fclose(fp);
            return -1;
        }
        *tols = more;
        char *copy = strdup(glob);
        if (!copy) {
            fclose(fp);
            return -1;
        }
        (*tols)[*ntols] = (gc_tol){.glob = copy, .rel = rel, .abs = abs_floor};
        (*ntols)++;
    }
    fclose(fp);
    return 0;
}

static const gc_tol *gc_lookup(const gc_tol *tols, size_t ntols, const char *name)
{
    static const gc_tol fallback = {.glob = "*", .rel = GC_DEFAULT_REL, .abs = GC_DEFAULT_ABS};
    for (size_t i = 0; i < ntols; i++)
        if (fnmatch(tols[i].glob, name, 0) == 0)
            return &tols[i];
    return &fallback;
}

static void gc_show(const char *what, const gc_token *e, const gc_token *a)
{
    printf("golden-cmp: line %zu, column %zu: %s: expected '%.*s', got '%.*s'\n", e->line, e->col,
           what, (int)(e->len > 60 ? 60 : e->len), e->text, (int)(a->len > 60 ? 60 : a->len), a->text);
}

static void gc_stat_add(gc_stat **stats, size_t *nstats, const char *name, double r)
{
    for (size_t i = 0; i < *nstats; i++)
        if (strcmp((*stats)[i].name, name) == 0) {
            if (r > (*stats)[i].worst)
                (*stats)[i].worst = r;
            return;
        }
    gc_stat *more = realloc(*stats, (*nstats + 1) * sizeof *more);
    if (!more)
        return;
    *stats = more;
    (*stats)[(*nstats)++] = (gc_stat){.name = name, .worst = r};
}

static bool gc_touches_changed_number(const gc_file *e, const gc_file *a, size_t i)
{
    for (size_t j = (i > 0 ? i - 1 : i); j <= i + 1 && j < e->ntok; j++)
        if (e->tok[j].kind == GC_NUMBER && a->tok[j].kind == GC_NUMBER &&
            (e->tok[j].len != a->tok[j].len || memcmp(e->tok[j].text, a->tok[j].text, e->tok[j].len) != 0))
            return true;
    return false;
}

int main(int argc, char **argv)
{
    const char *tolfile = NULL;
    bool stats_wanted = false;
    int i = 1;
    for (; i < argc && argv[i][0] == '-'; i++) {
        if (strcmp(argv[i], "-t") == 0 && i + 1 < argc)
            tolfile = argv[++i];
        else if (strcmp(argv[i], "-s") == 0)
            stats_wanted = true;
        else
            break;
    }
    if (argc - i != 2) {
        fprintf(stderr, "usage: golden-cmp [-t TOLERANCES] [-s] EXPECTED ACTUAL\n");
        return 2;
    }
    gc_tol *tols = NULL;
    size_t ntols = 0;
    if (tolfile && gc_read_tolerances(tolfile, &tols, &ntols) != 0)
        return 2;
    gc_file e, a;
    char **pool = NULL;
    size_t npool = 0;
    if (gc_read(argv[i], &e) != 0 || gc_read(argv[i + 1], &a) != 0 ||
        gc_tokenise(&e, &pool, &npool) != 0 || gc_tokenise(&a, &pool, &npool) != 0) {
        fprintf(stderr, "golden-cmp: cannot read the files\n");
        return 2;
    }

    unsigned differences = 0;
    gc_stat *stats = NULL;
    size_t nstats = 0;
    const size_t n = e.ntok < a.ntok ? e.ntok : a.ntok;
    size_t k = 0;
    for (; k < n; k++) {
        const gc_token *te = &e.tok[k], *ta = &a.tok[k];
        const bool same_text = te->len == ta->len && memcmp(te->text, ta->text, te->len) == 0;
        if (te->kind != ta->kind) {
            gc_show("not the same kind of text", te, ta);
            differences++;
            break;                      /* everything after is out of step */
        }
        if (te->kind == GC_NUMBER) {
            const gc_tol *t = gc_lookup(tols, ntols, te->name);
            const double diff = fabs(ta->value - te->value);
            double q = fmin(te->quantum > 0 ? te->quantum : INFINITY,
                            ta->quantum > 0 ? ta->quantum : INFINITY);
            if (!isfinite(q))
                q = 0.0;
            const double allowed = fmax(fmax(t->rel * fabs(te->value), t->abs), q * (1.0 + 1e-9));
            if (stats_wanted)
                gc_stat_add(&stats, &nstats, te->name, diff / fmax(fabs(te->value), t->abs));
            if (!(diff <= allowed)) {
                if (differences < GC_MAX_REPORTS)
                    printf("golden-cmp: line %zu, column %zu%s%s%s: expected %.*s, got %.*s: "
                           "|diff| %.3g > %.3g (rel %.3g, abs %.3g)\n",
                           te->line, te->col, *te->name ? " (" : "", te->name, *te->name ? ")" : "",
                           (int)te->len, te->text, (int)ta->len, ta->text, diff, allowed, t->rel,
                           t->abs);
                differences++;
            }
        } else if (!same_text && !(te->kind == GC_BLANK && gc_touches_changed_number(&e, &a, k))) {
            if (differences < GC_MAX_REPORTS)
                gc_show(te->kind == GC_BLANK ? "spacing differs" : "text differs", te, ta);
            differences++;
        }
    }
    if (k == n && e.ntok != a.ntok) {
        const gc_token *at = e.ntok > n ? &e.tok[n] : &a.tok[n];
        printf("golden-cmp: line %zu: the %s file goes on ('%.*s')\n", at->line,
               e.ntok > n ? "expected" : "actual", (int)(at->len > 60 ? 60 : at->len), at->text);
        differences++;
    }
    if (differences > GC_MAX_REPORTS)
        printf("golden-cmp: ... %u differences in all\n", differences);
    for (size_t s = 0; s < nstats; s++)
        printf("golden-cmp: stat %-28s %.3g\n", stats[s].name, stats[s].worst);

    for (size_t s = 0; s < npool; s++)
        free(pool[s]);
    free(pool);
    for (size_t s = 0; s < e.nnames; s++)
        free(e.names[s]);
    for (size_t s = 0; s < a.nnames; s++)
        free(a.names[s]);
    for (size_t s = 0; s < ntols; s++)
        free((char *)tols[s].glob);
    free(tols);
    free(stats);
    free(e.names);
    free(a.names);
    free(e.tok);
    free(a.tok);
    free(e.data);
    free(a.data);
    return differences ? 1 : 0;
}
