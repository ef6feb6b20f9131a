/* units.c — "number unit" parsing and formatting per physical quantity.
 *
 * Numbers are read and written in the C locale whatever LC_NUMERIC says:
 * parsing uses strtod_l with a C locale object created for the call, and
 * formatting switches the calling thread (uselocale) to it for the one
 * snprintf. Nothing is global, so two threads cannot disturb each other. */
#define _GNU_SOURCE /* strtod_l */
#include "units.h"

#include <ctype.h>
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *name;
    double factor; /* one of these in SI */
} unit_def;

#define DEG (3.14159265358979323846 / 180.0)

/* The first entry of each list is the SI unit; the order is the order the
 * error message suggests them in. Aliases follow the names users type. */
static const unit_def RATIO_U[] = { { "", 1.0 }, { "%", 0.01 }, { NULL, 0 } };
static const unit_def LENGTH_U[] = { { "m", 1.0 }, { "mm", 1e-3 }, { "cm", 1e-2 }, { "km", 1e3 },
                                     { "in", 0.0254 }, { "ft", 0.3048 }, { NULL, 0 } };
static const unit_def MASS_U[] = { { "kg", 1.0 }, { "g", 1e-3 }, { "t", 1e3 }, { NULL, 0 } };
static const unit_def PRESSURE_U[] = { { "Pa", 1.0 }, { "kPa", 1e3 }, { "MPa", 1e6 },
                                       { "bar", 1e5 }, { "psi", 6894.757293168361 }, { NULL, 0 } };
static const unit_def ANGLE_U[] = { { "rad", 1.0 }, { "deg", DEG }, { "\xC2\xB0", DEG }, { NULL, 0 } };
static const unit_def ANGULAR_SPEED_U[] = { { "rad/s", 1.0 }, { "rpm", 2.0 * 3.14159265358979323846 / 60.0 },
                                            { "deg/s", DEG }, { NULL, 0 } };
static const unit_def SPEED_U[] = { { "m/s", 1.0 }, { "km/h", 1.0 / 3.6 }, { "mm/s", 1e-3 }, { NULL, 0 } };
static const unit_def UNIT_WEIGHT_U[] = { { "N/m3", 1.0 }, { "kN/m3", 1e3 }, { "N/m^3", 1.0 },
                                          { "kN/m^3", 1e3 }, { NULL, 0 } };
static const unit_def FORCE_U[] = { { "N", 1.0 }, { "kN", 1e3 }, { NULL, 0 } };
static const unit_def MOMENT_U[] = { { "N*m", 1.0 }, { "Nm", 1.0 }, { "N\xC2\xB7m", 1.0 }, { "kN*m", 1e3 },
                                     { "kNm", 1e3 }, { "kN\xC2\xB7m", 1e3 }, { NULL, 0 } };
static const unit_def POWER_U[] = { { "W", 1.0 }, { "kW", 1e3 }, { NULL, 0 } };
/* Bekker moduli: the exponent depends on n, so the unit is written out
 * symbolically; plain "N"/"kN" are accepted as shorthands. */
static const unit_def KC_U[] = { { "N/m^(n+1)", 1.0 }, { "kN/m^(n+1)", 1e3 }, { "N", 1.0 },
                                 { "kN", 1e3 }, { NULL, 0 } };
static const unit_def KPHI_U[] = { { "N/m^(n+2)", 1.0 }, { "kN/m^(n+2)", 1e3 }, { "N", 1.0 },
                                   { "kN", 1e3 }, { NULL, 0 } };
static const unit_def NO_U[] = { { NULL, 0 } };

static const unit_def *units_of(tt_quantity q)
{
    switch (q) {
    case TT_Q_RATIO:         return RATIO_U;
    case TT_Q_LENGTH:        return LENGTH_U;
    case TT_Q_MASS:          return MASS_U;
    case TT_Q_PRESSURE:      return PRESSURE_U;
    case TT_Q_ANGLE:         return ANGLE_U;
    case TT_Q_ANGULAR_SPEED: return ANGULAR_SPEED_U;
    case TT_Q_SPEED:         return SPEED_U;
    case TT_Q_UNIT_WEIGHT:   return UNIT_WEIGHT_U;
    case TT_Q_FORCE:         return FORCE_U;
    case TT_Q_MOMENT:        return MOMENT_U;
    case TT_Q_POWER:         return POWER_U;
    case TT_Q_KC:            return KC_U;
    case TT_Q_KPHI:          return KPHI_U;
    case TT_Q_CHOICE:
    case TT_Q_COUNT:         break;
    }
    return NO_U;
}

static const char *quantity_name(tt_quantity q)
{
    switch (q) {
    case TT_Q_RATIO:         return "ratio";
    case TT_Q_LENGTH:        return "length";
    case TT_Q_MASS:          return "mass";
    case TT_Q_PRESSURE:      return "pressure";
    case TT_Q_ANGLE:         return "angle";
    case TT_Q_ANGULAR_SPEED: return "angular speed";
    case TT_Q_SPEED:         return "speed";
    case TT_Q_UNIT_WEIGHT:   return "unit weight";
    case TT_Q_FORCE:         return "force";
    case TT_Q_MOMENT:        return "moment";
    case TT_Q_POWER:         return "power";
    case TT_Q_KC:            return "Bekker k_c";
    case TT_Q_KPHI:          return "Bekker k_phi";
    case TT_Q_CHOICE:
    case TT_Q_COUNT:         break;
    }
    return "choice";
}

const char *tt_units_si_name(tt_quantity q)
{
    const unit_def *u = units_of(q);
    return u[0].name ? u[0].name : "";
}

tt_status tt_units_factor(tt_quantity q, const char *unit, double *factor)
{
    if (!unit)
        unit = "";
    for (const unit_def *u = units_of(q); u->name; u++) {
        if (strcmp(u->name, unit) == 0) {
            if (factor)
                *factor = u->factor;
            return TT_OK;
        }
    }
    return TT_ERR_UNIT;
}

/* "Pa, kPa, MPa, bar or psi" ("no unit" for the SI "" of a ratio). */
static void unit_list(tt_quantity q, char *buf, size_t len)
{
    if (!len)
        return;
    const unit_def *u = units_of(q);
    size_t n = 0;
    while (u[n].name)
        n++;
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < n && used < len; i++) {
        const char *name = u[i].name[0] ? u[i].name : "no unit";
        const char *sep = i == 0 ? "" : (i + 1 == n ? " or " : ", ");
        int w = snprintf(buf + used, len - used, "%s%s", sep, name);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* Length of a plain decimal number at s ([sign] digits [. digits] [e [sign] digits]);
 * 0 when there is none. Checked by hand so that strtod's extras (hex
 * floats, "inf", "nan", locale digits) never get in. */
static size_t number_span(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (is_digit(s[i])) { i++; digits++; }
    if (s[i] == '.') {
        i++;
        while (is_digit(s[i])) { i++; digits++; }
    }
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (is_digit(s[j])) {
            while (is_digit(s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

static int starts_with_nonfinite(const char *s)
{
    if (*s == '+' || *s == '-')
        s++;
    return strncasecmp(s, "nan", 3) == 0 || strncasecmp(s, "inf", 3) == 0;
}

tt_status tt_units_parse(tt_quantity q, const char *text, double *value_si, char *err, size_t errlen)
{
    char units[160];
    if (err && errlen)
        err[0] = '\0';
    if (!text)
        text = "";
    while (is_blank(*text))
        text++;
    size_t end = strlen(text);
    while (end > 0 && is_blank(text[end - 1]))
        end--;
    if (end == 0) {
        unit_list(q, units, sizeof units);
        tt_errorf(err, errlen, "empty value; expected a number with an optional unit (%s)", units);
        return TT_ERR_PARSE;
    }
    if (end >= 256) {
        tt_errorf(err, errlen, "value too long (at most 255 characters)");
        return TT_ERR_PARSE;
    }
    char copy[256];
    memcpy(copy, text, end);
    copy[end] = '\0';

    if (starts_with_nonfinite(copy)) {
        tt_errorf(err, errlen, "'%s' is not a finite number", copy);
        return TT_ERR_PARSE;
    }
    size_t span = number_span(copy);
    if (span == 0) {
        tt_errorf(err, errlen, "'%s' is not a number", copy);
        return TT_ERR_PARSE;
    }
    char number[256];
    memcpy(number, copy, span);
    number[span] = '\0';

    const char *unit = copy + span;
    while (is_blank(*unit))
        unit++;
    double factor = 1.0; /* no unit: the value is in SI */
    /* two spellings that read as a number and a strange unit: say what they are */
    if ((unit[0] == 'x' || unit[0] == 'X') && span >= 1 && copy[span - 1] == '0' &&
        (span == 1 || !is_digit(copy[span - 2])) && isxdigit((unsigned char)unit[1])) {
        tt_errorf(err, errlen, "'%s' is hexadecimal; write the value in decimal", copy);
        return TT_ERR_PARSE;
    }
    if (unit[0] == ',' && is_digit(unit[1])) {
        tt_errorf(err, errlen, "'%s': write the decimal separator as a point ('.'), not a comma", copy);
        return TT_ERR_PARSE;
    }
    if (unit[0] && tt_units_factor(q, unit, &factor) != TT_OK) {
        unit_list(q, units, sizeof units);
        char what[64];
        snprintf(what, sizeof what, "%s", quantity_name(q));
        if (err && errlen)
            snprintf(err, errlen, "unknown unit '%s' for a %s; use %s", unit, what, units);
        return TT_ERR_UNIT;
    }

    locale_t c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (c_locale == (locale_t)0) {
        tt_errorf(err, errlen, "out of memory while reading '%s'", copy);
        return TT_ERR_NO_MEMORY;
    }
    errno = 0;
    char *stop = NULL;
    double v = strtod_l(number, &stop, c_locale);
    int range_error = errno == ERANGE;
    freelocale(c_locale);
    if (stop != number + span) {
        tt_errorf(err, errlen, "'%s' is not a number", copy);
        return TT_ERR_PARSE;
    }
    /* Underflow gives 0 or a subnormal, which is a fine value; overflow is not. */
    if (!isfinite(v) || (range_error && fabs(v) > 1.0)) {
        tt_errorf(err, errlen, "'%s' is too large to be a number here", copy);
        return TT_ERR_RANGE;
    }
    double si = v * factor;
    if (!isfinite(si)) {
        tt_errorf(err, errlen, "'%s' is too large to be a number here", copy);
        return TT_ERR_RANGE;
    }
    if (si == 0.0)
        si = 0.0;   /* "-0" is zero: a signed zero would print as "0" and read back different */
    if (value_si)
        *value_si = si;
    return TT_OK;
}

/* snprintf("%.*g") with the calling thread temporarily in the C locale. */
static int format_c(char *buf, size_t len, int digits, double v)
{
    locale_t c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    locale_t old = (locale_t)0;
    if (c_locale != (locale_t)0)
        old = uselocale(c_locale);
    int n = snprintf(buf, len, "%.*g", digits, v);
    if (c_locale != (locale_t)0) {
        uselocale(old);
        freelocale(c_locale);
    }
    return n;
}

static int append_unit(char *buf, size_t len, int n, const char *unit)
{
    if (n < 0 || !unit || !unit[0])
        return n;
    size_t used = (size_t)n < len ? (size_t)n : (len ? len - 1 : 0);
    /* ISO 80000: a space before every unit ("45 %") except the degree sign. */
    const char *sep = strcmp(unit, "\xC2\xB0") == 0 ? "" : " ";
    int w = snprintf(len ? buf + used : NULL, len ? len - used : 0, "%s%s", sep, unit);
    return w < 0 ? w : n + w;
}

int tt_units_format(char *buf, size_t len, tt_quantity q, double value_si, const char *unit, int digits)
{
    double factor = 1.0;
    if (unit && unit[0] && tt_units_factor(q, unit, &factor) != TT_OK)
        unit = NULL, factor = 1.0;
    if (!unit || !unit[0])
        unit = tt_units_si_name(q);
    if (!isfinite(value_si))
        return snprintf(buf, len, "n/a");
    if (digits < 1)
        digits = 1;
    if (digits > 17)
        digits = 17;
    double v = value_si / factor;
    if (v == 0.0)
        v = 0.0; /* no "-0" */
    int n = format_c(buf, len, digits, v);
    return append_unit(buf, len, n, unit);
}

int tt_units_format_exact(char *buf, size_t len, tt_quantity q, double value_si)
{
    if (!isfinite(value_si))
        return snprintf(buf, len, "n/a");
    char tmp[64];
    /* The shortest of 15, 16, 17 digits that reads back as the same double:
     * "0.45", not "0.45000000000000001". */
    for (int digits = 15; digits <= 17; digits++) {
        format_c(tmp, sizeof tmp, digits, value_si);
        locale_t c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
        if (c_locale == (locale_t)0)
            break;
        double back = strtod_l(tmp, NULL, c_locale);
        freelocale(c_locale);
        if (back == value_si)
            break;
    }
    if (strcmp(tmp, "-0") == 0)
        snprintf(tmp, sizeof tmp, "0");
    int n = snprintf(buf, len, "%s", tmp);
    return append_unit(buf, len, n, tt_units_si_name(q));
}

int tt_units_list(tt_quantity q, char *buf, size_t len)
{
    char tmp[256];
    unit_list(q, tmp, sizeof tmp);
    return snprintf(buf, len, "%s", tmp);
}

int tt_units_format_roundtrip(char *buf, size_t len, tt_quantity q, double v, const char *unit)
{
    if (!unit || !unit[0] || !isfinite(v))
        return tt_units_format_exact(buf, len, q, v);
    for (int digits = 15; digits <= 17; digits++) {
        char tmp[96];
        tt_units_format(tmp, sizeof tmp, q, v, unit, digits);
        double back;
        if (tt_units_parse(q, tmp, &back, NULL, 0) == TT_OK && back == v)
            return snprintf(buf, len, "%s", tmp);
    }
    return tt_units_format_exact(buf, len, q, v);
}

/* ---- a number written without its unit ------------------------------------ */

bool tt_units_written(const char *text, char *unit, size_t len)
{
    if (len)
        unit[0] = '\0';
    if (!text)
        return false;
    while (is_blank(*text))
        text++;
    const size_t span = number_span(text);
    if (span == 0)
        return false;
    const char *u = text + span;
    while (is_blank(*u))
        u++;
    size_t n = strlen(u);
    while (n > 0 && is_blank(u[n - 1]))
        n--;
    if (len)
        snprintf(unit, len, "%.*s", (int)n, u);
    return true;
}

/* Long names of the display units, for the note on a bare number. */
static const char *unit_long_name(const char *unit)
{
    static const struct { const char *u, *name; } names[] = {
        { "kPa", "kilopascal" }, { "MPa", "megapascal" }, { "cm", "centimetres" },
        { "mm", "millimetres" }, { "deg", "degrees" }, { "t", "tonnes" }, { "rpm", "rpm" },
        { "kN/m3", "kilonewton per cubic metre" }, { "km/h", "km/h" }, { "kN", "kilonewton" },
        { "kN/m^(n+1)", "kN/m^(n+1)" }, { "kN/m^(n+2)", "kN/m^(n+2)" },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(names[i].u, unit) == 0)
            return names[i].name;
    return unit;
}

bool tt_units_no_unit_hint(tt_quantity q, const char *unit, const char *typed, char *buf, size_t len)
{
    if (len)
        buf[0] = '\0';
    if (q == TT_Q_CHOICE || !unit || !unit[0])
        return false;
    double f = 0.0;
    if (strcmp(unit, tt_units_si_name(q)) == 0 || (tt_units_factor(q, unit, &f) == TT_OK && f == 1.0))
        return false;   /* the shown unit is SI: a bare number means what it shows */
    /* the unit to type: the shown one if the parser takes it, else its short form */
    char to_type[32];
    snprintf(to_type, sizeof to_type, "%s", unit);
    if (tt_units_factor(q, to_type, &f) != TT_OK) {
        char *slash = strchr(to_type, '/');
        if (slash)
            *slash = '\0';
    }
    const char *longname = unit_long_name(unit);
    const bool same = strcmp(longname, unit) == 0;
    snprintf(buf, len, "no unit given: read as SI; type %s%s%s%s", typed ? typed : "", to_type,
             same ? "" : " for ", same ? "" : longname);
    return true;
}

bool tt_units_bare_number_note(tt_quantity q, const char *unit, const char *text, char *buf, size_t len)
{
    if (len)
        buf[0] = '\0';
    char written[64];
    double v;
    if (!tt_units_written(text, written, sizeof written) || written[0] ||
        tt_units_parse(q, text, &v, NULL, 0) != TT_OK || v == 0.0)
        return false;   /* (every unit here is a factor: 0 is 0 in all of them) */
    while (is_blank(*text))
        text++;
    char typed[64];
    snprintf(typed, sizeof typed, "%.*s", (int)number_span(text), text);
    char hint[160];
    if (!tt_units_no_unit_hint(q, unit, typed, hint, sizeof hint))
        return false;
    char shown[64];
    tt_units_format(shown, sizeof shown, q, v, NULL, 6);
    snprintf(buf, len, "%s (%s)", shown, hint);
    return true;
}
