/* preset.c — reading, writing and patching preset files (docs/presets.md).
 *
 * Reading: inih does the INI splitting; our reader callback feeds it one
 * normalised line at a time (CR, BOM, leading blanks and '#' comments
 * removed, over-long or binary lines refused) and counts lines, so every
 * message can say file:line even though Debian's inih does not pass line
 * numbers to handlers. Values are collected on a copy of the built-in
 * default and handed out only when the whole file is valid.
 *
 * Writing: text is built in memory, then written atomically. Patching an
 * existing file scans its lines with the same rules and rewrites only the
 * value spans that changed, so comments and layout survive. */
#include "preset.h"
#include "outfile.h"
#include "textfile.h"

#include <errno.h>
#include <fcntl.h>
#include <ini.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- small helpers ------------------------------------------------------------ */

enum {
    SEC_NONE = -1, SEC_SCENARIO = TT_SECTION_COUNT, SEC_UNCERTAINTY = TT_SECTION_COUNT + 1,
    SEC_KNOWN = TT_SECTION_COUNT + 2,    /* sections below this are ours */
    SEC_UNKNOWN = SEC_KNOWN
};
enum { META_NAME, META_DESCRIPTION, META_SOURCE, META_FORMAT, META_COUNT };
static const char *const META_KEYS[META_COUNT] = { "name", "description", "source", "format" };

static bool is_blank(char c) { return c == ' ' || c == '\t'; }

static int section_index(const char *name)
{
    if (strcmp(name, "scenario") == 0)
        return SEC_SCENARIO;
    if (strcmp(name, "uncertainty") == 0)
        return SEC_UNCERTAINTY;
    for (int i = 0; i < TT_SECTION_COUNT; i++)
        if (strcmp(name, tt_section_name((tt_section)i)) == 0)
            return i;
    return SEC_UNKNOWN;
}

static char *meta_field(tt_preset_meta *m, int which)
{
    switch (which) {
    case META_NAME:        return m->name;
    case META_DESCRIPTION: return m->description;
    case META_SOURCE:      return m->source;
    default:               return NULL;
    }
}

static const char *meta_field_c(const tt_preset_meta *m, int which)
{
    switch (which) {
    case META_NAME:        return m->name;
    case META_DESCRIPTION: return m->description;
    case META_SOURCE:      return m->source;
    default:               return "";
    }
}

static int meta_index(const char *name)
{
    for (int i = 0; i < META_COUNT; i++)
        if (strcmp(name, META_KEYS[i]) == 0)
            return i;
    return -1;
}

static size_t row_of(const tt_param *p)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    return (size_t)(p - t);
}

static bool is_optional(const tt_param *p)
{
    return strcmp(p->key, "turn.sinkage_inner") == 0;
}

/* Where a key-value line's pieces are, after the same normalisation the
 * reader applies: used by the patcher. Offsets are into the raw line. */
typedef struct {
    size_t start, end;      /* raw line without its line end */
    size_t eol;             /* bytes of the line end (0, 1 or 2) */
    int kind;               /* LINE_* */
    size_t name_start, name_end, value_start, value_end;
    int section;            /* section the line is in (for keys: the current one) */
} line_info;

enum { LINE_BLANK, LINE_COMMENT, LINE_SECTION, LINE_KEY, LINE_BAD };

/* End of the value: the first ';' or '#' preceded by a blank starts a comment. */
static size_t value_end_of(const char *s, size_t from, size_t to)
{
    for (size_t i = from; i < to; i++)
        if ((s[i] == ';' || s[i] == '#') && i > from && is_blank(s[i - 1]))
            return i;
    return to;
}

/* Classify raw line s[start, end). For a key, name/value spans are trimmed. */
static void scan_line(const char *s, line_info *li)
{
    size_t i = li->start, end = li->end;
    while (i < end && is_blank(s[i]))
        i++;
    if (i == end) {
        li->kind = LINE_BLANK;
        return;
    }
    if (s[i] == ';' || s[i] == '#') {
        li->kind = LINE_COMMENT;
        return;
    }
    if (s[i] == '[') {
        li->kind = LINE_SECTION;
        li->name_start = i + 1;
        const char *close = memchr(s + i, ']', end - i);
        li->name_end = close ? (size_t)(close - s) : end;
        return;
    }
    const char *eq = memchr(s + i, '=', end - i);
    if (!eq) {
        li->kind = LINE_BAD;
        return;
    }
    li->kind = LINE_KEY;
    size_t e = (size_t)(eq - s);
    li->name_start = i;
    li->name_end = e;
    while (li->name_end > li->name_start && is_blank(s[li->name_end - 1]))
        li->name_end--;
    size_t v = e + 1;
    while (v < end && is_blank(s[v]))
        v++;
    size_t ve = value_end_of(s, v, end);
    while (ve > v && is_blank(s[ve - 1]))
        ve--;
    li->value_start = v;
    li->value_end = ve;
}

/* ---- a growing text buffer ------------------------------------------------------ */

typedef struct {
    char *data;
    size_t len, cap;
    bool failed;
} text_buf;

static void tb_put(text_buf *b, const char *s, size_t n)
{
    if (b->failed)
        return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1)
            cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) {
            b->failed = true;
            return;
        }
        b->data = d;
        b->cap = cap;
    }
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = '\0';
}

__attribute__((format(printf, 2, 3)))
static void tb_printf(text_buf *b, const char *fmt, ...)
{
    char tmp[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0) {
        b->failed = true;
        return;
    }
    tb_put(b, tmp, (size_t)n < sizeof tmp ? (size_t)n : sizeof tmp - 1);
}

static tt_status tb_finish(text_buf *b, char **text, size_t *len)
{
    if (b->failed || !b->data) {
        free(b->data);
        return TT_ERR_NO_MEMORY;
    }
    *text = b->data;
    if (len)
        *len = b->len;
    return TT_OK;
}

/* ---- parsing -------------------------------------------------------------------- */

typedef struct {
    const char *data;
    size_t len, pos;
    int lineno;
    const char *origin;
    int section;                    /* SEC_* or tt_section */
    tt_scenario work;
    tt_preset_meta meta;
    bool given[TT_PRESET_MAX_KEYS];
    int line[TT_PRESET_MAX_KEYS];
    bool bare[TT_PRESET_MAX_KEYS];
    int spread_line[TT_PRESET_MAX_KEYS];
    int meta_line[META_COUNT];
    tt_preset_errors errors;
} parse_ctx;

__attribute__((format(printf, 3, 4)))
static void add_error(parse_ctx *c, int line, const char *fmt, ...)
{
    if (c->errors.count < TT_PRESET_MAX_ERRORS) {
        char *out = c->errors.message[c->errors.count];
        int w = line > 0 ? snprintf(out, TT_PRESET_MESSAGE, "%s:%d: ", c->origin, line)
                         : snprintf(out, TT_PRESET_MESSAGE, "%s: ", c->origin);
        size_t at = w < 0 ? 0 : ((size_t)w < TT_PRESET_MESSAGE ? (size_t)w : TT_PRESET_MESSAGE - 1);
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(out + at, TT_PRESET_MESSAGE - at, fmt, ap);
        va_end(ap);
    }
    c->errors.count++;
}

static const char ALLOWED_SECTIONS[] = "[scenario], [vehicle], [soil], [turn], [model], [uncertainty]";

/* inih's fgets-style reader: one normalised line per call. */
static char *read_line(char *str, int num, void *stream)
{
    parse_ctx *c = stream;
    if (c->pos >= c->len || num < 4)
        return NULL;
    const char *s = c->data + c->pos;
    size_t avail = c->len - c->pos;
    const char *nl = memchr(s, '\n', avail);
    size_t n = nl ? (size_t)(nl - s) : avail;
    c->pos += nl ? n + 1 : n;
    c->lineno++;
    if (n > 0 && s[n - 1] == '\r')
        n--;
    if (c->lineno == 1 && n >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) {
        s += 3;
        n -= 3;
    }
    strcpy(str, "\n"); /* what inih sees of a refused or empty line */
    const char *nul = memchr(s, '\0', n);
    if (nul) {
        add_error(c, c->lineno, "NUL byte (byte 0x00 at column %zu); a preset is UTF-8 text", (size_t)(nul - s) + 1);
        return str;
    }
    const char *why;
    const size_t bad = tt_text_check(s, n, &why);
    if (bad < n) {
        /* what JSON, the terminal and the next editor would choke on */
        add_error(c, c->lineno, "%s (byte 0x%02X at column %zu); a preset is UTF-8 text", why,
                  (unsigned)(unsigned char)s[bad], bad + 1);
        return str;
    }
    if (n > TT_PRESET_MAX_LINE || n + 2 > (size_t)num) {
        add_error(c, c->lineno, "line too long (%zu bytes; at most %d)", n, TT_PRESET_MAX_LINE);
        return str;
    }
    line_info li = { .start = 0, .end = n };
    scan_line(s, &li);
    switch (li.kind) {
    case LINE_BLANK:
    case LINE_COMMENT:
        return str;
    case LINE_BAD:
        add_error(c, c->lineno, "expected 'key = value', a [section] or a comment");
        return str;
    case LINE_SECTION: {
        char name[TT_PRESET_MAX_LINE + 1];
        size_t a = li.name_start, b = li.name_end;
        while (a < b && is_blank(s[a]))
            a++;
        while (b > a && is_blank(s[b - 1]))
            b--;
        memcpy(name, s + a, b - a);
        name[b - a] = '\0';
        if (li.name_end >= n || s[li.name_end] != ']') {
            add_error(c, c->lineno, "section header without ']'");
            c->section = SEC_UNKNOWN;
            snprintf(str, (size_t)num, "[?]\n");
            return str;
        }
        size_t rest = li.name_end + 1;
        while (rest < n && is_blank(s[rest]))
            rest++;
        if (rest < n && s[rest] != ';' && s[rest] != '#')
            add_error(c, c->lineno, "text after the section header [%s]", name);
        c->section = section_index(name);
        if (c->section == SEC_UNKNOWN)
            add_error(c, c->lineno, "unknown section [%s]; allowed %s", name, ALLOWED_SECTIONS);
        snprintf(str, (size_t)num, "[%s]\n", name);
        return str;
    }
    case LINE_KEY:
    default: {
        /* hand inih "name = value" without our '#' comment */
        size_t name_len = li.name_end - li.name_start, value_len = li.value_end - li.value_start;
        snprintf(str, (size_t)num, "%.*s = %.*s\n", (int)name_len, s + li.name_start, (int)value_len,
                 s + li.value_start);
        if (name_len == 0) {
            add_error(c, c->lineno, "a value without a key name");
            strcpy(str, "\n");
        }
        return str;
    }
    }
}

static void list_section_keys(tt_section sec, char *buf, size_t len)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n && used < len; i++) {
        if (t[i].section != sec)
            continue;
        const char *dot = strchr(t[i].key, '.');
        int w = snprintf(buf + used, len - used, "%s%s", used ? ", " : "", dot ? dot + 1 : t[i].key);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

static void scenario_value(parse_ctx *c, const char *name, const char *value)
{
    int m = meta_index(name);
    if (m < 0) {
        add_error(c, c->lineno, "unknown key '%s' in [scenario]; allowed name, description, source, format",
                  name);
        return;
    }
    if (c->meta_line[m]) {
        add_error(c, c->lineno, "scenario.%s given twice (first on line %d)", name, c->meta_line[m]);
        return;
    }
    c->meta_line[m] = c->lineno;
    if (m == META_FORMAT) {
        if (strcmp(value, "1") != 0)
            add_error(c, c->lineno, "format = %s: unsupported; allowed format = %d", value[0] ? value : "(empty)",
                      TT_PRESET_FORMAT);
        return;
    }
    if (strlen(value) > TT_PRESET_META_MAX) {
        add_error(c, c->lineno, "scenario.%s: too long (%zu bytes; at most %d)", name, strlen(value),
                  TT_PRESET_META_MAX);
        return;
    }
    snprintf(meta_field(&c->meta, m), TT_PRESET_META_MAX + 1, "%s", value);
}

static void param_value(parse_ctx *c, const char *section, const char *name, const char *value)
{
    char key[TT_PRESET_MAX_LINE + 16];
    snprintf(key, sizeof key, "%s.%s", section, name);
    const tt_param *p = tt_param_find(key);
    if (!p) {
        char keys[400];
        list_section_keys((tt_section)c->section, keys, sizeof keys);
        add_error(c, c->lineno, "unknown key '%s' in [%s]; allowed %s", name, section, keys);
        return;
    }
    size_t row = row_of(p);
    if (c->given[row]) {
        add_error(c, c->lineno, "%s given twice (first on line %d)", p->key, c->line[row]);
        return;
    }
    c->given[row] = true;
    c->line[row] = c->lineno;
    if (!value[0]) {
        char expect[200];
        if (p->flags & (TT_PARAM_INT | TT_PARAM_BOOL))
            tt_param_range_text(p, expect, sizeof expect);
        else {
            char units[120];
            tt_units_list(p->quantity, units, sizeof units);
            snprintf(expect, sizeof expect, "a number with unit %s", units);
        }
        add_error(c, c->lineno, "%s: missing value; expected %s", p->key, expect);
        return;
    }
    char err[300];
    double v;
    if (tt_param_parse(p, value, &v, err, sizeof err) != TT_OK) {
        add_error(c, c->lineno, "%s", err);
        return;
    }
    /* a bare number where the key is shown in kPa, cm, ... is SI: said on
     * loading, and with a range error, where it explains the error */
    char note[200];
    c->bare[row] = p->quantity != TT_Q_CHOICE && tt_units_bare_number_note(p->quantity, p->unit, value, note,
                                                                           sizeof note);
    if (tt_param_check_typed(p, value, v, err, sizeof err) != TT_OK) {
        add_error(c, c->lineno, "%s", err);
        return;
    }
    tt_param_set(&c->work, p, v);
}

/* [uncertainty] KEY = SD [unit] [, normal | , uniform] */
static void spread_value(parse_ctx *c, const char *name, const char *value)
{
    const tt_param *p = tt_param_find(name);
    if (!p) {
        add_error(c, c->lineno, "unknown key '%s' in [uncertainty]; expected an input's full key, such as "
                  "soil.cohesion", name);
        return;
    }
    char why[TT_PRESET_MESSAGE];
    if (!tt_spread_allowed(p, why, sizeof why)) {
        add_error(c, c->lineno, "%s", why);
        return;
    }
    size_t row = row_of(p);
    if (c->spread_line[row]) {
        add_error(c, c->lineno, "uncertainty of %s given twice (first on line %d)", p->key, c->spread_line[row]);
        return;
    }
    c->spread_line[row] = c->lineno;
    if (!value[0]) {
        char units[120];
        tt_units_list(p->quantity, units, sizeof units);
        add_error(c, c->lineno, "%s: missing uncertainty; expected a standard deviation with unit %s, "
                  "optionally followed by ', uniform'", p->key, units);
        return;
    }
    if (tt_spread_assign(&c->meta.spreads, p, value, why, sizeof why) != TT_OK)
        add_error(c, c->lineno, "%s", why);
}

static int on_value(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *c = user;
    if (c->section == SEC_UNKNOWN)
        return 1; /* already reported at the header */
    if (c->section == SEC_NONE) {
        add_error(c, c->lineno, "'%s' is outside any section; allowed sections %s", name, ALLOWED_SECTIONS);
        return 1;
    }
    if (c->section == SEC_SCENARIO)
        scenario_value(c, name, value ? value : "");
    else if (c->section == SEC_UNCERTAINTY)
        spread_value(c, name, value ? value : "");
    else
        param_value(c, section, name, value ? value : "");
    return 1;
}

static void copy_errors(const tt_preset_errors *from, tt_preset_errors *to)
{
    if (to)
        *to = *from;
}

tt_status tt_preset_parse(const char *data, size_t len, const char *origin, tt_preset *out,
                          tt_preset_errors *errors)
{
    parse_ctx *c = calloc(1, sizeof *c);
    if (!c)
        return TT_ERR_NO_MEMORY;
    c->data = data ? data : "";
    c->len = data ? len : 0;
    c->origin = origin && origin[0] ? origin : "preset";
    c->section = SEC_NONE;
    tt_scenario_default(&c->work);

    size_t rows;
    tt_param_table(&rows);
    tt_status st = TT_OK;
    if (rows > TT_PRESET_MAX_KEYS) {
        add_error(c, 0, "internal: key table larger than TT_PRESET_MAX_KEYS");
    } else if (len > TT_PRESET_MAX_BYTES) {
        add_error(c, 0, "file too large (%zu bytes; at most %d)", len, TT_PRESET_MAX_BYTES);
    } else {
        int rc = ini_parse_stream(read_line, c, on_value, c);
        if (rc == -2) {
            free(c);
            return TT_ERR_NO_MEMORY;
        }
        if (rc != 0 && c->errors.count == 0)
            add_error(c, rc > 0 ? rc : 0, "malformed line");
    }

    if (c->errors.count == 0) {
        tt_issue issues[TT_PRESET_MAX_ERRORS];
        size_t n = tt_scenario_validate(&c->work, issues, TT_PRESET_MAX_ERRORS);
        for (size_t i = 0; i < n && i < TT_PRESET_MAX_ERRORS; i++) {
            size_t row = row_of(issues[i].param);
            if (c->given[row])
                add_error(c, c->line[row], "%s", issues[i].message);
            else
                add_error(c, 0, "%s (key not in the file: built-in default)", issues[i].message);
        }
        c->errors.count = c->errors.count > n ? c->errors.count : n;
    }

    if (c->errors.count) {
        copy_errors(&c->errors, errors);
        st = TT_ERR_FORMAT;
    } else {
        if (errors)
            errors->count = 0;
        if (out) {
            memset(out, 0, sizeof *out);
            out->scenario = c->work;
            out->meta = c->meta;
            memcpy(out->given, c->given, sizeof out->given);
            memcpy(out->line, c->line, sizeof out->line);
            memcpy(out->bare, c->bare, sizeof out->bare);
        }
    }
    free(c);
    return st;
}

static void single_error(tt_preset_errors *errors, const char *message)
{
    if (!errors)
        return;
    errors->count = 1;
    snprintf(errors->message[0], TT_PRESET_MESSAGE, "%s", message);
}

tt_status tt_preset_load(const char *path, tt_preset *out, tt_preset_errors *errors)
{
    char *data = NULL, err[TT_PRESET_MESSAGE];
    size_t len = 0;
    tt_status st = tt_textfile_read(path, TT_PRESET_MAX_BYTES, &data, &len, err, sizeof err);
    if (st != TT_OK) {
        single_error(errors, err);
        return st;
    }
    st = tt_preset_parse(data, len, path, out, errors);
    free(data);
    return st;
}

bool tt_preset_bare_note(const tt_preset *p, size_t i, char *buf, size_t len)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t k = 0; k < n && k < TT_PRESET_MAX_KEYS; k++) {
        if (!p->bare[k] || i-- > 0)
            continue;
        /* the number as it was written: the value, read as SI, in its
         * shortest form */
        char typed[40], note[200];
        snprintf(typed, sizeof typed, "%.15g", tt_param_get(&p->scenario, &t[k]));
        tt_units_bare_number_note(t[k].quantity, t[k].unit, typed, note, sizeof note);
        snprintf(buf, len, "%s = %s (line %d) is %s", t[k].key, typed, p->line[k], note);
        return true;
    }
    if (len)
        buf[0] = '\0';
    return false;
}

size_t tt_preset_defaulted(const tt_preset *p, const tt_param **keys, size_t max)
{
    size_t n, count = 0;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n && i < TT_PRESET_MAX_KEYS; i++) {
        /* keys that do not matter here (e.g. V_i in a pivot turn) are not news */
        if (p->given[i] || is_optional(&t[i]) || !tt_param_is_active(&p->scenario, &t[i]))
            continue;
        if (keys && count < max)
            keys[count] = &t[i];
        count++;
    }
    return count;
}

int tt_preset_defaulted_text(const tt_preset *p, char *buf, size_t len)
{
    const tt_param *keys[TT_PRESET_MAX_KEYS];
    size_t n = tt_preset_defaulted(p, keys, TT_PRESET_MAX_KEYS);
    int used = 0;
    if (len)
        buf[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        size_t at = (size_t)used < len ? (size_t)used : len;
        int w = snprintf(len ? buf + at : NULL, len - at, "%s%s", i ? ", " : "", keys[i]->key);
        if (w < 0)
            return w;
        used += w;
    }
    return used;
}

bool tt_preset_same_scenario(const tt_scenario *a, const tt_scenario *b)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t i = 0; i < n; i++)
        if (tt_param_get(a, &t[i]) != tt_param_get(b, &t[i]))
            return false;
    return a->turn.sinkage_inner_given == b->turn.sinkage_inner_given;
}

/* ---- writing -------------------------------------------------------------------- */

/* A value as written to a file: reads back exactly, in the display unit when possible. */
static void file_value(const tt_param *p, const tt_scenario *s, char *buf, size_t len)
{
    double v = tt_param_get(s, p);
    if (p->flags & (TT_PARAM_INT | TT_PARAM_BOOL))
        tt_param_format_number(p, v, buf, len);
    else
        tt_units_format_roundtrip(buf, len, p->quantity, v, p->unit);
}

/* Meta text safe for one INI line: control characters become blanks, no
 * blank before ';' or '#',
 * surrounding blanks go (inih strips them anyway), at most META_MAX bytes
 * cut at a UTF-8 character boundary. */
static void clean_meta(const char *in, char *out, size_t outlen)
{
    size_t n = 0;
    if (!in)
        in = "";
    while (is_blank(*in))
        in++;
    for (; *in && n + 1 < outlen && n < TT_PRESET_META_MAX; in++) {
        /* a blank before ';' or '#' would start a comment on reading: drop it */
        if ((*in == ';' || *in == '#') && n > 0 && is_blank(out[n - 1]))
            while (n > 0 && is_blank(out[n - 1]))
                n--;
        out[n++] = (unsigned char)*in < 0x20 || *in == 0x7f ? ' ' : *in;
    }
    if (((unsigned char)*in & 0xC0) == 0x80) {
        /* cut inside a multi-byte character: drop its first bytes too */
        while (n > 0 && ((unsigned char)out[n - 1] & 0xC0) == 0x80)
            n--;
        if (n > 0 && ((unsigned char)out[n - 1] & 0x80))
            n--;
    }
    while (n > 0 && is_blank(out[n - 1]))
        n--;
    out[n] = '\0';
}

static void write_comment(text_buf *b, const tt_param *p, const tt_scenario *def)
{
    char units[160], range[200], dv[80];
    tt_param_range_text(p, range, sizeof range);
    if (p->flags & (TT_PARAM_INT | TT_PARAM_BOOL)) {
        tb_printf(b, "# %s: %s.\n#   %s\n", p->label, p->hint, range);
    } else {
        tt_units_list(p->quantity, units, sizeof units);
        tb_printf(b, "# %s %s: %s.\n#   unit %s (accepted: %s); range %s\n", p->label, p->symbol, p->hint,
                  p->unit[0] ? p->unit : "none", units, range);
    }
    tt_param_format(p, def, dv, sizeof dv);
    tb_printf(b, "#   built-in default %s: %s%s\n", dv, p->default_note,
              (p->flags & TT_PARAM_EXTENSION) ? " [extension]" : "");
}

/* "0.5 kPa, uniform": the file text of row's spread. */
static void file_spread(const tt_spread_set *sp, size_t row, char *buf, size_t len)
{
    size_t n;
    const tt_param *t = tt_param_table(&n);
    tt_spread_format(&t[row], sp->sd[row], (tt_spread_kind)sp->kind[row], buf, len);
}

/* The [uncertainty] section of a canonical file, when any input has a spread. */
static void write_spreads(text_buf *b, const tt_preset_meta *meta)
{
    if (!meta || tt_spread_count(&meta->spreads) == 0) {
        tb_printf(b, "\n# [uncertainty] gives inputs a standard deviation for the sensitivity and\n"
                     "# Monte Carlo results, e.g. soil.cohesion = 0.5 kPa (docs/presets.md).\n");
        return;
    }
    tb_printf(b, "\n[uncertainty]\n# One standard deviation per input, in its unit; ', uniform' for a uniform\n"
                 "# spread (default normal). Both are cut to the input's range. docs/presets.md.\n");
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (size_t row = 0; row < n && row < TT_SPREAD_MAX_KEYS; row++) {
        if (meta->spreads.sd[row] <= 0.0)
            continue;
        char v[128];
        file_spread(&meta->spreads, row, v, sizeof v);
        tb_printf(b, "%s = %s\n", t[row].key, v);
    }
}

tt_status tt_preset_format_canonical(const tt_scenario *s, const tt_preset_meta *meta, char **text, size_t *len)
{
    text_buf b = { 0 };
    tt_scenario def;
    tt_scenario_default(&def);
    tb_printf(&b, "# trackturn scenario preset. Values are \"number unit\" (unit optional: SI).\n"
                  "# Keys and units: docs/presets.md. Comments start with '#' or ';'.\n\n[scenario]\n"
                  "format = %d\n", TT_PRESET_FORMAT);
    for (int m = 0; m < META_FORMAT; m++) {
        char clean[TT_PRESET_META_MAX + 1];
        clean_meta(meta ? meta_field_c(meta, m) : "", clean, sizeof clean);
        tb_printf(&b, "%s = %s\n", META_KEYS[m], clean);
    }
    size_t n;
    const tt_param *t = tt_param_table(&n);
    for (int sec = 0; sec < TT_SECTION_COUNT; sec++) {
        tb_printf(&b, "\n[%s]\n", tt_section_name((tt_section)sec));
        for (size_t i = 0; i < n; i++) {
            const tt_param *p = &t[i];
            if ((int)p->section != sec)
                continue;
            char v[96];
            file_value(p, s, v, sizeof v);
            write_comment(&b, p, &def);
            const char *name = strchr(p->key, '.') + 1;
            if (is_optional(p) && !s->turn.sinkage_inner_given)
                tb_printf(&b, "#   optional; omitted: the inner track sinks like the outer\n# %s = %s\n", name,
                          v);
            else
                tb_printf(&b, "%s = %s\n", name, v);
        }
    }
    write_spreads(&b, meta);
    return tb_finish(&b, text, len);
}

/* ---- patching ------------------------------------------------------------------- */

typedef struct {
    size_t line;      /* insert after this line index */
    char text[256];
} insertion;

static tt_status split_lines(const char *old, size_t oldlen, line_info **out, size_t *count)
{
    size_t cap = 64, n = 0;
    line_info *li = malloc(cap * sizeof *li);
    if (!li)
        return TT_ERR_NO_MEMORY;
    size_t pos = 0;
    int section = SEC_NONE;
    while (pos < oldlen) {
        if (n == cap) {
            line_info *bigger = realloc(li, 2 * cap * sizeof *li);
            if (!bigger) {
                free(li);
                return TT_ERR_NO_MEMORY;
            }
            li = bigger;
            cap *= 2;
        }
        line_info *l = &li[n];
        memset(l, 0, sizeof *l);
        l->start = pos;
        const char *nl = memchr(old + pos, '\n', oldlen - pos);
        size_t end = nl ? (size_t)(nl - old) : oldlen;
        l->eol = nl ? 1 : 0;
        if (end > pos && old[end - 1] == '\r') {
            end--;
            l->eol++;
        }
        l->end = end;
        if (n == 0 && end - pos >= 3 && memcmp(old, "\xEF\xBB\xBF", 3) == 0)
            l->start += 3; /* keep the BOM in the output, scan after it */
        scan_line(old, l);
        if (l->kind == LINE_SECTION) {
            char name[64] = "";
            size_t a = l->name_start, e = l->name_end;
            while (a < e && is_blank(old[a]))
                a++;
            while (e > a && is_blank(old[e - 1]))
                e--;
            if (e - a < sizeof name) {
                memcpy(name, old + a, e - a);
                name[e - a] = '\0';
            }
            section = section_index(name);
        }
        l->section = section;
        if (n == 0)
            l->start = pos;
        pos = end + l->eol;
        n++;
    }
    *out = li;
    *count = n;
    return TT_OK;
}

tt_status tt_preset_patch_text(const char *old, size_t oldlen, const tt_scenario *s, const tt_preset_meta *meta,
                               char **text, size_t *len)
{
    line_info *lines = NULL;
    size_t nlines = 0;
    tt_status st = split_lines(old, oldlen, &lines, &nlines);
    if (st != TT_OK)
        return st;
    size_t nparams;
    const tt_param *t = tt_param_table(&nparams);
    tt_scenario def;
    tt_scenario_default(&def);

    /* per line: replacement value (NULL = keep), or comment the line out */
    char (*repl)[256] = calloc(nlines ? nlines : 1, sizeof *repl);
    bool *replace = calloc(nlines ? nlines : 1, sizeof *replace);
    bool *comment_out = calloc(nlines ? nlines : 1, sizeof *comment_out);
    insertion *ins = calloc(2 * nparams + META_COUNT, sizeof *ins);
    bool present[TT_PRESET_MAX_KEYS] = { false }, meta_present[META_COUNT] = { false };
    bool spread_present[TT_PRESET_MAX_KEYS] = { false };
    size_t last_line[SEC_KNOWN];
    bool has_section[SEC_KNOWN] = { false };
    if (!repl || !replace || !comment_out || !ins) {
        st = TT_ERR_NO_MEMORY;
        goto done;
    }
    const char *eol = "\n";
    for (size_t i = 0; i < nlines; i++)
        if (lines[i].eol) {
            eol = lines[i].eol == 2 ? "\r\n" : "\n";
            break;
        }

    for (size_t i = 0; i < nlines; i++) {
        line_info *l = &lines[i];
        int sec = l->section;
        if (sec < 0 || sec >= SEC_KNOWN)
            continue;
        if (l->kind == LINE_SECTION || l->kind == LINE_KEY) {
            has_section[sec] = true;
            last_line[sec] = i;
        }
        if (l->kind != LINE_KEY)
            continue;
        char name[128] = "", value[256] = "";
        size_t nl = l->name_end - l->name_start, vl = l->value_end - l->value_start;
        if (nl >= sizeof name || vl >= sizeof value)
            continue;
        memcpy(name, old + l->name_start, nl);
        memcpy(value, old + l->value_start, vl);
        if (sec == SEC_SCENARIO) {
            int m = meta_index(name);
            if (m < 0 || m == META_FORMAT || !meta)
                continue;
            meta_present[m] = true;
            char clean[TT_PRESET_META_MAX + 1];
            clean_meta(meta_field_c(meta, m), clean, sizeof clean);
            if (strcmp(clean, value) != 0) {
                replace[i] = true;
                snprintf(repl[i], sizeof repl[i], "%s", clean);
            }
            continue;
        }
        if (sec == SEC_UNCERTAINTY) {
            const tt_param *p = tt_param_find(name);
            if (!p || !tt_spread_allowed(p, NULL, 0) || !meta)
                continue;
            const size_t row = row_of(p);
            if (spread_present[row])
                continue;
            spread_present[row] = true;
            double sd;
            tt_spread_kind kind;
            const bool parsed = tt_spread_parse(p, value, &sd, &kind, NULL, 0) == TT_OK;
            if (parsed && sd == meta->spreads.sd[row] && (sd == 0.0 || (unsigned)kind == meta->spreads.kind[row]))
                continue;
            if (meta->spreads.sd[row] <= 0.0) {      /* the spread was removed */
                comment_out[i] = true;
                continue;
            }
            replace[i] = true;
            file_spread(&meta->spreads, row, repl[i], sizeof repl[i]);
            continue;
        }
        char key[160];
        snprintf(key, sizeof key, "%s.%s", tt_section_name((tt_section)sec), name);
        const tt_param *p = tt_param_find(key);
        if (!p)
            continue;
        size_t row = row_of(p);
        if (present[row])
            continue; /* a duplicate: leave it, the file did not load anyway */
        present[row] = true;
        if (is_optional(p) && !s->turn.sinkage_inner_given) {
            comment_out[i] = true;
            continue;
        }
        double now;
        if (tt_param_parse(p, value, &now, NULL, 0) == TT_OK && now == tt_param_get(s, p))
            continue;
        replace[i] = true;
        file_value(p, s, repl[i], sizeof repl[i]);
    }

    size_t nins = 0;
    for (int m = 0; meta && m < META_FORMAT; m++) {
        char clean[TT_PRESET_META_MAX + 1];
        clean_meta(meta_field_c(meta, m), clean, sizeof clean);
        if (meta_present[m] || !clean[0])
            continue;
        ins[nins].line = has_section[SEC_SCENARIO] ? last_line[SEC_SCENARIO] : SIZE_MAX;
        snprintf(ins[nins].text, sizeof ins[nins].text, "%d %s = %s", SEC_SCENARIO, META_KEYS[m], clean);
        nins++;
    }
    for (size_t r = 0; r < nparams; r++) {
        const tt_param *p = &t[r];
        if (present[r])
            continue;
        bool needed = is_optional(p) ? s->turn.sinkage_inner_given : tt_param_get(s, p) != tt_param_get(&def, p);
        if (!needed)
            continue;
        char v[96];
        file_value(p, s, v, sizeof v);
        ins[nins].line = has_section[p->section] ? last_line[p->section] : SIZE_MAX;
        snprintf(ins[nins].text, sizeof ins[nins].text, "%d %s = %s", (int)p->section, strchr(p->key, '.') + 1, v);
        nins++;
    }
    for (size_t r = 0; meta && r < nparams && r < TT_SPREAD_MAX_KEYS; r++) {
        if (spread_present[r] || meta->spreads.sd[r] <= 0.0)
            continue;
        char v[128];
        file_spread(&meta->spreads, r, v, sizeof v);
        ins[nins].line = has_section[SEC_UNCERTAINTY] ? last_line[SEC_UNCERTAINTY] : SIZE_MAX;
        snprintf(ins[nins].text, sizeof ins[nins].text, "%d %s = %s", SEC_UNCERTAINTY, t[r].key, v);
        nins++;
    }

    text_buf b = { 0 };
    for (size_t i = 0; i < nlines; i++) {
        const line_info *l = &lines[i];
        size_t line_start = l->start;
        if (comment_out[i]) {
            size_t first = line_start;
            while (first < l->end && is_blank(old[first]))
                first++;
            tb_put(&b, old + line_start, first - line_start);
            tb_put(&b, "# ", 2);
            tb_put(&b, old + first, l->end - first + l->eol);
        } else if (replace[i]) {
            size_t tail = l->end - l->value_end;
            if (l->value_start - line_start + strlen(repl[i]) + tail > TT_PRESET_MAX_LINE) {
                /* the new value would push the line past the limit: its
                 * comment moves onto a line of its own above it */
                size_t c = l->value_end, ind = line_start;
                while (c < l->end && is_blank(old[c]))
                    c++;
                while (ind < l->name_start && is_blank(old[ind]))
                    ind++;
                if (c < l->end) {
                    tb_put(&b, old + line_start, ind - line_start);
                    tb_put(&b, old + c, l->end - c);
                    tb_put(&b, eol, strlen(eol));
                }
                tail = 0;
            }
            tb_put(&b, old + line_start, l->value_start - line_start);
            tb_put(&b, repl[i], strlen(repl[i]));
            tb_put(&b, old + l->value_end, tail);
            tb_put(&b, old + l->end, l->eol);
        } else {
            tb_put(&b, old + line_start, l->end - line_start + l->eol);
        }
        bool eol_written = l->eol > 0;
        for (size_t k = 0; k < nins; k++) {
            if (ins[k].line != i)
                continue;
            if (!eol_written) {
                tb_put(&b, eol, strlen(eol));
                eol_written = true;
            }
            tb_printf(&b, "%s%s", strchr(ins[k].text, ' ') + 1, eol);
        }
    }
    /* keys of sections the file lacks: new sections at the end */
    for (int sec = 0; sec < SEC_KNOWN; sec++) {
        bool header = false;
        for (size_t k = 0; k < nins; k++) {
            if (ins[k].line != SIZE_MAX || atoi(ins[k].text) != sec)
                continue;
            if (!header) {
                if (b.len && b.data[b.len - 1] != '\n')
                    tb_put(&b, eol, strlen(eol));
                tb_printf(&b, "%s[%s]%s", eol, sec == SEC_SCENARIO      ? "scenario"
                                               : sec == SEC_UNCERTAINTY ? "uncertainty"
                                                                        : tt_section_name((tt_section)sec),
                          eol);
                header = true;
            }
            tb_printf(&b, "%s%s", strchr(ins[k].text, ' ') + 1, eol);
        }
    }
    if (!b.data && !b.failed)
        tb_put(&b, "", 0);
    st = tb_finish(&b, text, len);

done:
    free(lines);
    free(repl);
    free(replace);
    free(comment_out);
    free(ins);
    return st;
}

tt_status tt_preset_save_as(const char *path, const tt_scenario *s, const tt_preset_meta *meta,
                            const tt_file_stamp *expect, char *err, size_t errlen)
{
    char *text = NULL;
    size_t len = 0;
    tt_status st = tt_preset_format_canonical(s, meta, &text, &len);
    if (st != TT_OK) {
        snprintf(err, errlen, "cannot save '%s': %s", path, tt_strerror(st));
        return st;
    }
    st = tt_outfile_write(path, text, len, expect, err, errlen);
    free(text);
    return st;
}

/* Whether a file read back carries exactly the spreads that were saved. */
static bool same_spreads(const tt_spread_set *read, const tt_spread_set *saved)
{
    for (size_t r = 0; r < TT_SPREAD_MAX_KEYS; r++) {
        const double sd = saved ? saved->sd[r] : 0.0;
        if ((read->sd[r] > 0.0 || sd > 0.0) &&
            (read->sd[r] != sd || read->kind[r] != (saved ? saved->kind[r] : 0)))
            return false;
    }
    return true;
}

tt_status tt_preset_save(const char *path, const tt_scenario *s, const tt_preset_meta *meta,
                         const tt_file_stamp *expect, bool *patched, char *err, size_t errlen)
{
    if (patched)
        *patched = false;
    tt_file_stamp read_at;
    tt_file_stamp_of(path, &read_at);
    if (expect && !tt_file_stamp_same(expect, &read_at)) {
        tt_errorf(err, errlen, "not saved: %s %s since it was loaded; nothing was changed", path,
                  read_at.exists ? "changed on disk" : "was removed");
        return TT_ERR_CONFLICT;
    }
    if (!read_at.exists)
        return tt_preset_save_as(path, s, meta, &read_at, err, errlen);
    char *old = NULL, why[TT_PRESET_MESSAGE];
    size_t oldlen = 0;
    tt_status st = tt_textfile_read(path, TT_PRESET_MAX_BYTES, &old, &oldlen, why, sizeof why);
    if (st != TT_OK) {
        tt_errorf(err, errlen, "cannot save: %s", why);
        return st;
    }
    char *text = NULL;
    size_t len = 0;
    st = tt_preset_patch_text(old, oldlen, s, meta, &text, &len);
    free(old);
    if (st != TT_OK) {
        tt_errorf(err, errlen, "cannot save %s: %s", path, tt_strerror(st));
        return st;
    }
    /* keep the patch only if it reads back as exactly this scenario */
    tt_preset *check = malloc(sizeof *check);
    tt_preset_errors *why_not = malloc(sizeof *why_not);
    bool good = check && why_not && tt_preset_parse(text, len, path, check, why_not) == TT_OK &&
                tt_preset_same_scenario(&check->scenario, s) &&
                same_spreads(&check->meta.spreads, meta ? &meta->spreads : NULL);
    if (!good) {
        /* never fall back to a canonical file silently: that drops every
         * comment; the caller asks first (tt_preset_save_as) */
        tt_errorf(err, errlen, "not saved: the comments and layout of %s cannot be kept (%s)", path,
                  !check || !why_not ? "out of memory"
                  : why_not->count  ? why_not->message[0]
                                    : "the patched file does not read back as this scenario");
        free(check);
        free(why_not);
        free(text);
        return TT_ERR_FORMAT;
    }
    free(check);
    free(why_not);
    st = tt_outfile_write(path, text, len, &read_at, err, errlen);
    free(text);
    if (st == TT_OK && patched)
        *patched = true;
    return st;
}

/* ---- where presets are ------------------------------------------------------------- */

bool tt_preset_is_path(const char *ref)
{
    if (!ref)
        return false;
    size_t n = strlen(ref);
    return strchr(ref, '/') != NULL || (n >= 4 && strcmp(ref + n - 4, ".ini") == 0);
}

/* Why path cannot be read as a preset ("" when it can; NULL when there is
 * nothing there at all). */
static const char *unusable_file(const char *path)
{
    struct stat sb;
    if (stat(path, &sb) != 0) {
        struct stat lb;
        if (lstat(path, &lb) == 0 && S_ISLNK(lb.st_mode))
            return "a symbolic link to nothing";
        return errno == ENOENT || errno == ENOTDIR ? NULL : strerror(errno);
    }
    if (S_ISDIR(sb.st_mode)) return "a folder, not a file";
    if (S_ISFIFO(sb.st_mode)) return "a FIFO (named pipe), not a regular file";
    if (S_ISCHR(sb.st_mode) || S_ISBLK(sb.st_mode)) return "a device, not a regular file";
    if (S_ISSOCK(sb.st_mode)) return "a socket, not a regular file";
    if (!S_ISREG(sb.st_mode)) return "not a regular file";
    if (access(path, R_OK) != 0) return strerror(errno);
    return "";
}

static bool is_readable_file(const char *path)
{
    const char *why = unusable_file(path);
    return why && !why[0];
}

tt_status tt_preset_resolve(const char *ref, const char *user_dir, const char *shipped_dir, char *path,
                            size_t pathlen, char *err, size_t errlen)
{
    if (!ref || !ref[0]) {
        snprintf(err, errlen, "empty preset name");
        return TT_ERR_IO;
    }
    if (tt_preset_is_path(ref)) {
        const char *why = unusable_file(ref);
        if (!why || why[0]) {
            snprintf(err, errlen, "%s: %s", ref, why ? why : strerror(ENOENT));
            return TT_ERR_IO;
        }
        snprintf(path, pathlen, "%s", ref);
        return TT_OK;
    }
    const size_t np = sizeof TT_PRESET_SHIPPED_PREFIX - 1;
    const bool shipped_only = strncmp(ref, TT_PRESET_SHIPPED_PREFIX, np) == 0;
    const char *name = shipped_only ? ref + np : ref;
    if (!name[0] || tt_preset_is_path(name)) {
        snprintf(err, errlen, "%s: give a preset name after '%s'", ref, TT_PRESET_SHIPPED_PREFIX);
        return TT_ERR_IO;
    }
    const char *dirs[2] = { shipped_only ? NULL : user_dir, shipped_dir };
    char odd[4096 + 80] = "";      /* a file of that name that cannot be a preset: said, not "not found" */
    for (int i = 0; i < 2; i++) {
        if (!dirs[i] || !dirs[i][0])
            continue;
        char candidate[4096];
        int w = snprintf(candidate, sizeof candidate, "%s/%s.ini", dirs[i], name);
        if (w < 0 || (size_t)w >= sizeof candidate || (size_t)w >= pathlen)
            continue;
        const char *why = unusable_file(candidate);
        if (why && !why[0]) {
            snprintf(path, pathlen, "%s", candidate);
            return TT_OK;
        }
        if (why && !odd[0])
            snprintf(odd, sizeof odd, "%s is %s", candidate, why);
    }
    if (odd[0]) {
        snprintf(err, errlen, "preset '%s': %s", ref, odd);
        return TT_ERR_IO;
    }
    if (shipped_only)
        snprintf(err, errlen, "no shipped preset '%s' (looked in %s)", name,
                 shipped_dir && shipped_dir[0] ? shipped_dir : "(no shipped folder)");
    else
        snprintf(err, errlen, "preset '%s' not found (looked in %s and %s)", ref,
                 user_dir && user_dir[0] ? user_dir : "(no user folder)",
                 shipped_dir && shipped_dir[0] ? shipped_dir : "(no shipped folder)");
    return TT_ERR_IO;
}

bool tt_preset_shadows(const char *ref, const char *user_dir, const char *shipped_dir)
{
    if (!ref || !ref[0] || !user_dir || !user_dir[0] || !shipped_dir || !shipped_dir[0] ||
        tt_preset_is_path(ref) || strncmp(ref, TT_PRESET_SHIPPED_PREFIX, sizeof TT_PRESET_SHIPPED_PREFIX - 1) == 0)
        return false;
    char u[4096], sh[4096];
    const int a = snprintf(u, sizeof u, "%s/%s.ini", user_dir, ref);
    const int b = snprintf(sh, sizeof sh, "%s/%s.ini", shipped_dir, ref);
    return a > 0 && (size_t)a < sizeof u && b > 0 && (size_t)b < sizeof sh && is_readable_file(u) &&
           is_readable_file(sh);
}
