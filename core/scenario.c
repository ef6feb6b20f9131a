/* scenario.c — the built-in default, the parameter key table, per-field
 * parsing/checking/formatting and whole-scenario validation (docs/model.md §2).
 *
 * One table drives every front end: the UI's fields, ":set", batch
 * "--set", preset files and the docs all read the same rows, so a key,
 * its unit, its range and its hint cannot drift apart. */
#include "scenario.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "kinematics.h"
#include "track.h"

#define DEG (3.14159265358979323846 / 180.0)

/* ---- the built-in default (docs/model.md §7) -------------------------------- */

void tt_scenario_default(tt_scenario *s)
{
    memset(s, 0, sizeof *s);
    s->vehicle.mass = 3400.0;
    s->vehicle.track_length = 1.5;
    s->vehicle.track_width = 0.45;
    s->vehicle.tread = 1.35;
    s->vehicle.sprocket_radius = 0.17;

    s->soil.cohesion = 4140.0;
    s->soil.friction_angle = 13.0 * DEG;
    s->soil.shear_modulus = 0.025;
    /* wet unit weight from dry density and water content: rho_d (1 + w) g */
    s->soil.unit_weight = 1300.0 * (1.0 + 0.389) * TT_GRAVITY;
    s->soil.friction_coefficient = 0.5;
    s->soil.sinkage_exponent = 0.5;
    s->soil.k_c = 13190.0;
    s->soil.k_phi = 692150.0;
    s->soil.sinkage_exponent_slip = 0.0;

    s->turn.mode = TT_MODE_BRAKE;
    s->turn.direction = TT_DIR_LEFT;
    s->turn.brake_by = TT_BRAKE_BY_SPEED;
    s->turn.sprocket_speed_outer = 5.882;
    s->turn.sprocket_speed_inner = 2.0;
    s->turn.slip_outer = 0.45;
    s->turn.skid_inner = 0.2;
    s->turn.inner_ground_speed = 0.05;
    s->turn.radius = 1.5;
    s->turn.sinkage = 0.08;
    s->turn.sinkage_inner = 0.08;
    s->turn.sinkage_inner_given = false;

    s->model.shear_law = TT_LAW_JANOSI_HANAMOTO;
    s->model.tolerance = 1e-6;
    s->model.kinematics = TT_KIN_IMPOSED;
    s->model.sinkage_source = TT_SINKAGE_GIVEN;
    s->model.running_gear_coefficient = 0.0;
    s->model.motion_resistance = false;
    s->model.centrifugal = false;
    s->model.pressure = TT_PRESSURE_UNIFORM;
}

/* ---- the key table ---------------------------------------------------------- */

static const char *const MODE_CHOICES[] = { "brake", "pivot", "general", "straight", NULL };
static const char *const DIR_CHOICES[] = { "left", "right", NULL };
static const char *const BRAKE_BY_CHOICES[] = { "speed", "radius", NULL };
static const char *const LAW_CHOICES[] = { "janosi-hanamoto", "wong", "coulomb", "kitano-jyozaki", NULL };
static const char *const KIN_CHOICES[] = { "imposed", "predicted", NULL };
static const char *const SINKAGE_CHOICES[] = { "given", "bekker", NULL };
static const char *const PRESSURE_CHOICES[] = { "uniform", "linear", "wheels", NULL };
static const char *const BOOL_CHOICES[] = { "off", "on", NULL };

#define OFF(f) offsetof(tt_scenario, f)
#define EXT TT_PARAM_EXTENSION

/* A numeric row: key, section, label, symbol, quantity, unit, min, max,
 * min_open, max_open, step, coarse, digits, hint, note, offset, flags. */
#define NUM(k, sec, lab, sym, q, u, lo, hi, lo_open, hi_open, st, co, dg, hint, note, field, fl) \
    { k, sec, lab, sym, q, u, lo, hi, lo_open, hi_open, st, co, dg, hint, note, NULL, OFF(field), fl }
#define CHOICE(k, sec, lab, sym, ch, n, hint, note, field, fl) \
    { k, sec, lab, sym, TT_Q_CHOICE, "", 0, (double)((n) - 1), false, false, 1, 1, 0, hint, note, ch, \
      OFF(field), TT_PARAM_INT | (fl) }
#define BOOLEAN(k, sec, lab, sym, hint, note, field, fl) \
    { k, sec, lab, sym, TT_Q_CHOICE, "", 0, 1, false, false, 1, 1, 0, hint, note, BOOL_CHOICES, \
      OFF(field), TT_PARAM_BOOL | (fl) }

#define V TT_SECTION_VEHICLE
#define S TT_SECTION_SOIL
#define T TT_SECTION_TURN
#define M TT_SECTION_MODEL

static const char THAI38[] = "Wong Table 2.3, clayey soil (Thailand) 38 %";

static const tt_param PARAMS[] = {
    NUM("vehicle.mass", V, "Mass", "m", TT_Q_MASS, "kg", 0, 1e6, true, false, 100, 1000, 5,
        "vehicle mass; its weight is shared by the tracks (half each in the paper)", "4LZ-4.0 spec sheet (docs/model.md §7)", vehicle.mass, 0),
    NUM("vehicle.track_length", V, "Track contact length", "L", TT_Q_LENGTH, "m", 0, 20, true, false, 0.05,
        0.25, 4, "ground-contact length of one track", "assumed: 1.35-1.6 m for this class (docs/model.md §7)",
        vehicle.track_length, 0),
    NUM("vehicle.track_width", V, "Track width", "b", TT_Q_LENGTH, "m", 0, 5, true, false, 0.01, 0.05, 4,
        "width of one track", "assumed: 450 mm tracks are common on this class (docs/model.md §7)",
        vehicle.track_width, 0),
    NUM("vehicle.tread", V, "Tread", "B", TT_Q_LENGTH, "m", 0, 20, true, false, 0.01, 0.1, 4,
        "distance between the track centre lines", "4LZ-4.0 spec sheet (docs/model.md §7)", vehicle.tread, 0),
    NUM("vehicle.sprocket_radius", V, "Sprocket radius", "r", TT_Q_LENGTH, "m", 0, 3, true, false, 0.005,
        0.02, 4, "pitch radius of the drive sprocket", "assumed: 0.15-0.19 m for this class (docs/model.md §7)",
        vehicle.sprocket_radius, 0),
    NUM("vehicle.cg_height", V, "CG height", "h", TT_Q_LENGTH, "m", 0, 20, false, false, 0.05, 0.25, 4,
        "centre of gravity above the track's contact plane: centrifugal load transfer to the outer track",
        "0: no load transfer (the paper)", vehicle.cg_height, EXT),
    NUM("vehicle.cg_offset", V, "CG offset", "d", TT_Q_LENGTH, "m", -10, 10, false, false, 0.01, 0.05, 4,
        "centre of gravity ahead of the track centres (- behind): fore-aft pressure trend",
        "0: centred (the paper)", vehicle.cg_offset, EXT),
    NUM("vehicle.road_wheels", V, "Road wheels per track", "n_w", TT_Q_RATIO, "", 0, TT_MAX_ROAD_WHEELS, false,
        false, 1, 1, 3, "road wheels under each track, a whole number: pressure peaks under them (model.pressure = wheels)",
        "0: not given, no peaks", vehicle.road_wheels, EXT | TT_PARAM_WHOLE),

    NUM("soil.cohesion", S, "Cohesion", "c", TT_Q_PRESSURE, "kPa", 0, 1e6, false, false, 100, 1000, 4,
        "soil cohesion (Mohr-Coulomb)", THAI38, soil.cohesion, 0),
    NUM("soil.friction_angle", S, "Friction angle", "φ", TT_Q_ANGLE, "deg", 0, 60 * DEG, false, true,
        1 * DEG, 5 * DEG, 4, "angle of internal shearing resistance", THAI38, soil.friction_angle, 0),
    NUM("soil.shear_modulus", S, "Shear deformation modulus", "K", TT_Q_LENGTH, "cm", 0, 1, true, false,
        0.001, 0.005, 4, "shear displacement to mobilise ~63 % of the strength",
        "assumed: Wong's 1-3 cm for saturated paddy (docs/model.md §7)", soil.shear_modulus, 0),
    NUM("soil.unit_weight", S, "Unit weight (wet)", "γ_s", TT_Q_UNIT_WEIGHT, "kN/m3", 0, 5e4, true, false,
        100, 1000, 4, "wet soil weight per volume, used by bulldozing (18)",
        "assumed: rho_d = 1.30 g/cm3 at w = 38.9 %, rho_d (1 + w) g", soil.unit_weight, 0),
    NUM("soil.friction_coefficient", S, "Friction coefficient", "μ", TT_Q_RATIO, "", 0, 2, false, false,
        0.05, 0.1, 3, "track-soil friction, Wong (5) and Coulomb laws only", "assumed (docs/model.md §7)",
        soil.friction_coefficient, 0),
    NUM("soil.sinkage_exponent", S, "Sinkage exponent", "n", TT_Q_RATIO, "", 0, 3, true, false, 0.05, 0.1, 3,
        "Bekker pressure-sinkage exponent (E2)", THAI38, soil.sinkage_exponent, EXT),
    NUM("soil.k_c", S, "Cohesive modulus", "k_c", TT_Q_KC, "kN/m^(n+1)", -1e8, 1e8, false, false, 1000,
        10000, 5, "Bekker cohesive modulus of deformation (E2)", THAI38, soil.k_c, EXT),
    NUM("soil.k_phi", S, "Frictional modulus", "k_φ", TT_Q_KPHI, "kN/m^(n+2)", 0, 1e9, false, false, 10000,
        100000, 5, "Bekker frictional modulus of deformation (E2)", THAI38, soil.k_phi, EXT),
    NUM("soil.sinkage_exponent_slip", S, "Slip-sinkage exponent", "n_1", TT_Q_RATIO, "", 0, 3, false, false,
        0.05, 0.1, 3, "n = n + n_1 slip (E3; 0 = off)", "off by default (extension E3)",
        soil.sinkage_exponent_slip, EXT),

    CHOICE("turn.mode", T, "Turning mode", "", MODE_CHOICES, TT_MODE_COUNT,
           "brake (inner locked), pivot, general or straight", "brake turn (docs/model.md §7)", turn.mode, 0),
    CHOICE("turn.direction", T, "Direction", "", DIR_CHOICES, TT_DIR_COUNT, "left or right turn",
           "left turn (docs/model.md §7)", turn.direction, 0),
    CHOICE("turn.brake_by", T, "Brake turn fixed by", "", BRAKE_BY_CHOICES, TT_BRAKE_BY_COUNT,
           "inner ground speed or turning radius closes the brake turn (docs/model.md §2)",
           "inner ground speed (docs/model.md §2)", turn.brake_by, 0),
    NUM("turn.sprocket_speed_outer", T, "Outer sprocket speed", "ω_o", TT_Q_ANGULAR_SPEED, "rad/s", 0, 100,
        true, false, 0.1, 1, 4, "outer sprocket angular speed (rpm accepted)",
        "U_o = r ω_o = 1.0 m/s (docs/model.md §7)", turn.sprocket_speed_outer, 0),
    NUM("turn.sprocket_speed_inner", T, "Inner sprocket speed", "ω_i", TT_Q_ANGULAR_SPEED, "rad/s", -100, 100,
        false, false, 0.1, 1, 4, "inner sprocket speed, general turn (negative = reverse)",
        "assumed (general turn only)", turn.sprocket_speed_inner, 0),
    NUM("turn.slip_outer", T, "Outer slip", "σ_o", TT_Q_RATIO, "", 0, 1, false, true, 0.01, 0.05, 3,
        "slip ratio of the outer track (12)", "the paper's mean slip at 38.9 % water content",
        turn.slip_outer, 0),
    NUM("turn.skid_inner", T, "Inner skid", "σ_i", TT_Q_RATIO, "", 0, 1, false, true, 0.01, 0.05, 3,
        "skid ratio of the inner track (13), general turn", "assumed (general turn only)",
        turn.skid_inner, 0),
    NUM("turn.inner_ground_speed", T, "Inner ground speed", "V_i", TT_Q_SPEED, "m/s", 0, 50, false, false,
        0.01, 0.05, 4, "ground speed of the locked inner track (brake turn)",
        "assumed small value (docs/model.md §2)", turn.inner_ground_speed, 0),
    NUM("turn.radius", T, "Turning radius", "R_s", TT_Q_LENGTH, "m", 0, 1e4, false, false, 0.1, 1, 4,
        "turning radius of the vehicle centre (brake turn by radius)", "assumed (brake by radius only)",
        turn.radius, 0),
    NUM("turn.sinkage", T, "Sinkage", "Z_0", TT_Q_LENGTH, "cm", 0, 2, false, false, 0.005, 0.02, 4,
        "track sinkage depth (both tracks unless the inner one is given)", "assumed (docs/model.md §7)",
        turn.sinkage, 0),
    NUM("turn.sinkage_inner", T, "Inner sinkage", "Z_0i", TT_Q_LENGTH, "cm", 0, 2, false, false, 0.005, 0.02,
        4, "inner track sinkage when it differs (optional)", "optional: same as turn.sinkage",
        turn.sinkage_inner, 0),

    CHOICE("model.shear_law", M, "Shear law", "", LAW_CHOICES, TT_LAW_COUNT,
           "janosi-hanamoto (11), wong (5), coulomb, kitano-jyozaki (1)", "the paper's law (11)",
           model.shear_law, 0),
    NUM("model.tolerance", M, "Tolerance", "tol", TT_Q_RATIO, "", 1e-12, 1e-2, false, false, 1e-6, 1e-5, 3,
        "relative accuracy of every integral", "1e-6 (docs/model.md §8)", model.tolerance, 0),
    CHOICE("model.kinematics", M, "Kinematics", "", KIN_CHOICES, TT_KIN_COUNT,
           "imposed slips (paper) or predicted from equilibrium (E4)", "the paper's: imposed",
           model.kinematics, EXT),
    CHOICE("model.sinkage_source", M, "Sinkage from", "", SINKAGE_CHOICES, TT_SINKAGE_COUNT,
           "given Z_0 (paper) or Bekker n, k_c, k_phi (E2)", "the paper's: given", model.sinkage_source, EXT),
    BOOLEAN("model.motion_resistance", M, "Motion resistance", "", "compaction and running gear in torques (E1)",
            "off (the paper's model)", model.motion_resistance, EXT),
    NUM("model.running_gear_coefficient", M, "Running-gear coefficient", "f", TT_Q_RATIO, "", 0, 1, false,
        false, 0.01, 0.05, 3, "running-gear resistance f W_j (E1)", "off (0)", model.running_gear_coefficient,
        EXT),
    BOOLEAN("model.centrifugal", M, "Centrifugal force", "", "include m ω_s² R_s in predicted turns (E4)",
            "off", model.centrifugal, EXT),
    CHOICE("model.pressure", M, "Pressure profile", "", PRESSURE_CHOICES, TT_PRESSURE_COUNT,
           "normal pressure along each track: uniform, linear from the load moment, or wheel peaks on it",
           "uniform (the paper)", model.pressure, EXT),
};

#define PARAM_COUNT (sizeof PARAMS / sizeof PARAMS[0])

const tt_param *tt_param_table(size_t *count)
{
    if (count)
        *count = PARAM_COUNT;
    return PARAMS;
}

const tt_param *tt_param_find(const char *key)
{
    if (!key)
        return NULL;
    for (size_t i = 0; i < PARAM_COUNT; i++)
        if (strcmp(PARAMS[i].key, key) == 0)
            return &PARAMS[i];
    return NULL;
}

const char *tt_section_name(tt_section section)
{
    switch (section) {
    case TT_SECTION_VEHICLE: return "vehicle";
    case TT_SECTION_SOIL:    return "soil";
    case TT_SECTION_TURN:    return "turn";
    case TT_SECTION_MODEL:   return "model";
    case TT_SECTION_COUNT:   break;
    }
    return "";
}

/* ---- get / set ---------------------------------------------------------------- */

static bool is_sinkage_inner(const tt_param *p)
{
    return p->offset == OFF(turn.sinkage_inner);
}

double tt_param_get(const tt_scenario *s, const tt_param *p)
{
    const char *base = (const char *)s + p->offset;
    if (p->flags & TT_PARAM_BOOL) {
        bool b;
        memcpy(&b, base, sizeof b);
        return b ? 1.0 : 0.0;
    }
    if (p->flags & TT_PARAM_INT) {
        int i;
        memcpy(&i, base, sizeof i);
        return (double)i;
    }
    /* Until it is given, the inner track sinks like the outer one: show
     * the value the model really uses. */
    if (is_sinkage_inner(p) && !s->turn.sinkage_inner_given)
        return s->turn.sinkage;
    double d;
    memcpy(&d, base, sizeof d);
    return d;
}

void tt_param_set(tt_scenario *s, const tt_param *p, double value)
{
    char *base = (char *)s + p->offset;
    if (p->flags & TT_PARAM_BOOL) {
        bool b = value != 0.0;
        memcpy(base, &b, sizeof b);
    } else if (p->flags & TT_PARAM_INT) {
        int i = isfinite(value) ? (int)lround(value) : 0;
        memcpy(base, &i, sizeof i);
    } else {
        memcpy(base, &value, sizeof value);
    }
    /* Setting the inner sinkage is what says the tracks sink differently. */
    if (is_sinkage_inner(p))
        s->turn.sinkage_inner_given = true;
}

/* ---- formatting ------------------------------------------------------------------ */

static size_t choice_count(const tt_param *p)
{
    size_t n = 0;
    if (p->choices)
        while (p->choices[n])
            n++;
    return n;
}

static bool is_choice(const tt_param *p)
{
    return (p->flags & (TT_PARAM_INT | TT_PARAM_BOOL)) != 0;
}

int tt_param_format_number(const tt_param *p, double value, char *buf, size_t len)
{
    if (is_choice(p)) {
        size_t n = choice_count(p);
        double r = isfinite(value) ? round(value) : -1;
        if (r >= 0 && r < (double)n)
            return snprintf(buf, len, "%s", p->choices[(size_t)r]);
        return snprintf(buf, len, "?");
    }
    /* a unit-less number in the display unit */
    char tmp[64];
    double factor = 1.0;
    if (tt_units_factor(p->quantity, p->unit, &factor) != TT_OK)
        factor = 1.0;
    tt_units_format(tmp, sizeof tmp, TT_Q_RATIO, value / factor, "", p->digits);
    return snprintf(buf, len, "%s", tmp);
}

/* The display unit's name ("" for a plain ratio). */
static const char *display_unit(const tt_param *p)
{
    return p->unit ? p->unit : "";
}

/* A number in display units with up to 10 significant digits: enough to tell
 * a just-out-of-range value from its bound in a message. */
static void message_number(const tt_param *p, double si, char *buf, size_t len)
{
    double factor = 1.0;
    if (tt_units_factor(p->quantity, display_unit(p), &factor) != TT_OK)
        factor = 1.0;
    tt_units_format(buf, len, TT_Q_RATIO, si / factor, "", 10);
}

static int with_unit(char *buf, size_t len, const char *number, const char *unit)
{
    return snprintf(buf, len, "%s%s%s", number, unit[0] ? " " : "", unit);
}

int tt_param_format(const tt_param *p, const tt_scenario *s, char *buf, size_t len)
{
    char num[64];
    tt_param_format_number(p, tt_param_get(s, p), num, sizeof num);
    if (is_choice(p))
        return snprintf(buf, len, "%s", num);
    return with_unit(buf, len, num, display_unit(p));
}

int tt_param_range_text(const tt_param *p, char *buf, size_t len)
{
    if (is_choice(p)) {
        int used = snprintf(buf, len, "one of");
        size_t n = choice_count(p);
        for (size_t i = 0; i < n && used >= 0; i++) {
            size_t at = (size_t)used < len ? (size_t)used : len;
            int w = snprintf(buf + at, len - at, "%s %s", i ? "," : "", p->choices[i]);
            if (w < 0)
                return w;
            used += w;
        }
        return used;
    }
    char lo[48], hi[48];
    message_number(p, p->min, lo, sizeof lo);
    message_number(p, p->max, hi, sizeof hi);
    const char *sym = p->symbol && p->symbol[0] ? p->symbol : "x";
    const char *unit = display_unit(p);
    return snprintf(buf, len, "%s %s %s %s %s%s%s", lo, p->min_open ? "<" : "≤", sym, p->max_open ? "<" : "≤",
                    hi, unit[0] ? " " : "", unit);
}

/* ---- checking and parsing ----------------------------------------------------------- */

/* The bare range test of tt_param_check, without any message. */
static bool tt_param_value_ok(const tt_param *p, double value)
{
    if (!isfinite(value))
        return false;
    if (is_choice(p))
        return value == round(value) && value >= 0 && value < (double)choice_count(p);
    const bool below = p->min_open ? value <= p->min : value < p->min;
    const bool above = p->max_open ? value >= p->max : value > p->max;
    return !below && !above && (!(p->flags & TT_PARAM_WHOLE) || value == floor(value));
}

tt_status tt_param_check(const tt_param *p, double value, char *err, size_t errlen)
{
    /* The range text is only formatted on failure: validation runs on
     * every evaluation (the redraw path), so the passing case must be cheap. */
    char range[160] = "";
    if (err && errlen && !tt_param_value_ok(p, value))
        tt_param_range_text(p, range, sizeof range);
    if (!isfinite(value)) {
        tt_errorf(err, errlen, "%s: not a finite number; allowed %s", p->key, range);
        return TT_ERR_RANGE;
    }
    if (is_choice(p)) {
        if (value != round(value) || value < 0 || value >= (double)choice_count(p)) {
            tt_errorf(err, errlen, "%s = %g: not a valid choice; allowed %s", p->key, value, range);
            return TT_ERR_RANGE;
        }
        return TT_OK;
    }
    bool below = p->min_open ? value <= p->min : value < p->min;
    bool above = p->max_open ? value >= p->max : value > p->max;
    if (below || above) {
        char num[48], shown[96];
        message_number(p, value, num, sizeof num);
        with_unit(shown, sizeof shown, num, display_unit(p));
        tt_errorf(err, errlen, "%s = %s: out of range; allowed %s", p->key, shown, range);
        return TT_ERR_RANGE;
    }
    if ((p->flags & TT_PARAM_WHOLE) && value != floor(value)) {
        char num[48], shown[96];
        message_number(p, value, num, sizeof num);
        with_unit(shown, sizeof shown, num, display_unit(p));
        tt_errorf(err, errlen, "%s = %s: not a whole number; allowed %s, whole numbers only", p->key, shown,
                  range);
        return TT_ERR_RANGE;
    }
    return TT_OK;
}

static const char *const TRUE_WORDS[] = { "on", "yes", "true", "1", NULL };
static const char *const FALSE_WORDS[] = { "off", "no", "false", "0", NULL };

static bool word_in(const char *w, const char *const *list)
{
    for (size_t i = 0; list[i]; i++)
        if (strcasecmp(w, list[i]) == 0)
            return true;
    return false;
}

tt_status tt_param_parse(const tt_param *p, const char *text, double *value, char *err, size_t errlen)
{
    if (err && errlen)
        err[0] = '\0';
    if (!text)
        text = "";
    if (!is_choice(p)) {
        char why[200];
        double v;
        tt_status st = tt_units_parse(p->quantity, text, &v, why, sizeof why);
        if (st != TT_OK) {
            tt_errorf(err, errlen, "%s: %s", p->key, why);
            return st;
        }
        if (value)
            *value = v;
        return TT_OK;
    }
    /* a word: trim blanks, compare without case */
    while (*text == ' ' || *text == '\t')
        text++;
    char word[64];
    size_t n = strlen(text);
    while (n > 0 && (text[n - 1] == ' ' || text[n - 1] == '\t' || text[n - 1] == '\r' || text[n - 1] == '\n'))
        n--;
    char range[160];
    tt_param_range_text(p, range, sizeof range);
    if (n == 0 || n >= sizeof word) {
        tt_errorf(err, errlen, "%s: %s; allowed %s", p->key, n == 0 ? "empty value" : "value too long", range);
        return TT_ERR_PARSE;
    }
    memcpy(word, text, n);
    word[n] = '\0';
    if (p->flags & TT_PARAM_BOOL) {
        if (word_in(word, TRUE_WORDS) || word_in(word, FALSE_WORDS)) {
            if (value)
                *value = word_in(word, TRUE_WORDS) ? 1.0 : 0.0;
            return TT_OK;
        }
        tt_errorf(err, errlen, "%s = %s: not a choice; allowed on, off (also yes/no, true/false)", p->key, word);
        return TT_ERR_PARSE;
    }
    size_t count = choice_count(p);
    for (size_t i = 0; i < count; i++) {
        if (strcasecmp(word, p->choices[i]) == 0) {
            if (value)
                *value = (double)i;
            return TT_OK;
        }
    }
    /* the paper's fifth law is named there but its form is not: say why it
     * is not offered, rather than "not a choice" (docs/model.md §3) */
    if (p->offset == OFF(model.shear_law) && strcasecmp(word, "crosheck") == 0) {
        tt_errorf(err, errlen, "%s = %s: the paper's Crosheck form (eqs 2-4) is not recoverable from the "
                  "available text, so it is not offered; allowed %s", p->key, word, range);
        return TT_ERR_PARSE;
    }
    tt_errorf(err, errlen, "%s = %s: not a choice; allowed %s", p->key, word, range);
    return TT_ERR_PARSE;
}

tt_status tt_param_check_typed(const tt_param *p, const char *text, double value, char *err, size_t errlen)
{
    const tt_status st = tt_param_check(p, value, err, errlen);
    char note[200], hint[200], typed[64];
    if (st == TT_OK || !err || !text || p->quantity == TT_Q_CHOICE ||
        !tt_units_bare_number_note(p->quantity, p->unit, text, note, sizeof note))
        return st;
    while (*text == ' ' || *text == '\t')
        text++;
    snprintf(typed, sizeof typed, "%s", text);
    for (size_t n = strlen(typed); n > 0 && (typed[n - 1] == ' ' || typed[n - 1] == '\t'); n--)
        typed[n - 1] = '\0';
    if (tt_units_no_unit_hint(p->quantity, p->unit, typed, hint, sizeof hint)) {
        const size_t used = strlen(err);
        snprintf(err + used, errlen - used, " (%s)", hint);
    }
    return st;
}

tt_status tt_param_assign(tt_scenario *s, const tt_param *p, const char *text, char *err, size_t errlen)
{
    double v;
    tt_status st = tt_param_parse(p, text, &v, err, errlen);
    if (st != TT_OK)
        return st;
    st = tt_param_check_typed(p, text, v, err, errlen);
    if (st != TT_OK)
        return st;
    tt_param_set(s, p, v);
    return TT_OK;
}

/* ---- which parameters matter --------------------------------------------------------- */

/* Whether a track can have any sinkage: bulldozing (18) and compaction
 * resistance (E1/E2) vanish without one. */
static bool any_sinkage(const tt_scenario *s)
{
    const tt_turn *t = &s->turn;
    return s->model.sinkage_source == TT_SINKAGE_BEKKER || t->sinkage != 0.0 ||
           (t->sinkage_inner_given && t->sinkage_inner != 0.0);
}

/* Whether motion resistance (E1) can be nonzero: compaction needs a
 * sinkage, running-gear resistance a coefficient. */
static bool resistance_acts(const tt_scenario *s)
{
    return any_sinkage(s) || s->model.running_gear_coefficient != 0.0;
}

static bool uses_bekker(const tt_scenario *s)
{
    return s->model.sinkage_source == TT_SINKAGE_BEKKER || (s->model.motion_resistance && any_sinkage(s));
}

/* Whether a track's load resultant can lie off its centre (docs/model.md
 * §12): a CG offset, or the fore-aft d'Alembert force of a predicted turn
 * whose centre moves off the track centres (s0 != 0; a pivot turn about a
 * centred CG stays symmetric). */
static bool load_moment_possible(const tt_scenario *s)
{
    const int mode = s->turn.mode;
    return s->vehicle.cg_offset != 0.0 ||
           (s->model.kinematics == TT_KIN_PREDICTED && tt_track_centrifugal(s) && mode != TT_MODE_STRAIGHT &&
            mode != TT_MODE_PIVOT && s->vehicle.cg_height != 0.0);
}

/* Whether every track's pressure is the uniform one (a linear or wheel-free
 * model with no load moment is: core/pressure.c). */
static bool pressure_uniform(const tt_scenario *s)
{
    return s->model.pressure == TT_PRESSURE_UNIFORM ||
           (s->vehicle.road_wheels == 0.0 && !load_moment_possible(s));
}

/* Why an input of the load transfer or the pressure distribution does not
 * act, or NULL. */
static const char *load_inactive_reason(const tt_scenario *s, size_t o)
{
    const int mode = s->turn.mode;
    const bool predicted = s->model.kinematics == TT_KIN_PREDICTED;
    const bool uniform = s->model.pressure == TT_PRESSURE_UNIFORM;
    if (o == OFF(vehicle.cg_height)) {
        if (mode == TT_MODE_STRAIGHT)
            return "straight running has no centrifugal force to move load (turn.mode = straight)";
        if (!tt_track_centrifugal(s))
            return "the centrifugal force is off (model.centrifugal = off), and only it moves load with the "
                   "CG height";
        if (mode == TT_MODE_PIVOT && s->vehicle.cg_offset == 0.0)
            return "a pivot turn spins a centred CG on the spot: no centrifugal force (vehicle.cg_offset = 0)";
        if (mode == TT_MODE_PIVOT && !predicted && uniform)
            return "in a pivot turn the centrifugal force on an offset CG only moves load fore and aft, which "
                   "the uniform pressure does not see (model.pressure = uniform)";
    }
    if (o == OFF(vehicle.cg_offset) && uniform &&
        !(predicted && s->model.centrifugal && mode != TT_MODE_STRAIGHT))
        return "the pressure is uniform (model.pressure = uniform): where the CG lies fore and aft does not "
               "enter";
    if (o == OFF(vehicle.road_wheels) && s->model.pressure != TT_PRESSURE_WHEELS)
        return "only model.pressure = wheels puts peaks under the road wheels";
    if (o == OFF(model.pressure) && s->vehicle.road_wheels == 0.0 && !load_moment_possible(s))
        return "with no fore-aft load moment (vehicle.cg_offset = 0) and no road wheels every pressure "
               "model is the uniform one";
    return NULL;
}

const char *tt_param_inactive_reason(const tt_scenario *s, const tt_param *p)
{
    const tt_turn *t = &s->turn;
    const bool predicted = s->model.kinematics == TT_KIN_PREDICTED;
    const bool straight = t->mode == TT_MODE_STRAIGHT;
    const int law = s->model.shear_law;
    const bool bekker_z = s->model.sinkage_source == TT_SINKAGE_BEKKER;
    const size_t o = p->offset;
    /* The imposed kinematics' inputs: with predicted kinematics (E4) the
     * equilibrium gives the slips and the inner ground speed itself. */
    if (predicted && (o == OFF(turn.slip_outer) || o == OFF(turn.skid_inner) || o == OFF(turn.brake_by) ||
                      o == OFF(turn.inner_ground_speed) || o == OFF(turn.radius)))
        return "the slips come from the equilibrium with predicted kinematics (model.kinematics = predicted, "
               "E4)";
    if (o == OFF(turn.skid_inner) && t->mode != TT_MODE_GENERAL)
        return "only a general turn has an inner skid of its own (brake: locked, 1; pivot: = outer slip; "
               "straight: none)";
    if (o == OFF(turn.skid_inner) && t->sprocket_speed_inner == 0.0)
        return "the inner sprocket is at rest (turn.sprocket_speed_inner = 0): the inner track is locked, "
               "skid 1 and ground speed 0, as in a brake turn";
    if (o == OFF(turn.sprocket_speed_inner) && t->mode != TT_MODE_GENERAL)
        return "only a general turn has an inner sprocket speed of its own (brake: 0; pivot: -omega_o; "
               "straight: omega_o)";
    if (o == OFF(turn.brake_by) && t->mode != TT_MODE_BRAKE)
        return "only a brake turn needs it (turn.mode is not brake)";
    if (o == OFF(turn.inner_ground_speed) && (t->mode != TT_MODE_BRAKE || t->brake_by != TT_BRAKE_BY_SPEED))
        return t->mode != TT_MODE_BRAKE ? "only a brake turn needs it (turn.mode is not brake)"
                                        : "the turning radius fixes the brake turn (turn.brake_by = radius)";
    if (o == OFF(turn.radius) && (t->mode != TT_MODE_BRAKE || t->brake_by != TT_BRAKE_BY_RADIUS))
        return t->mode != TT_MODE_BRAKE ? "only a brake turn takes its radius as an input (turn.mode is not "
                                          "brake)"
                                        : "the inner ground speed fixes the brake turn (turn.brake_by = speed)";
    if ((o == OFF(turn.direction) || o == OFF(vehicle.tread)) && straight)
        return "straight running does not turn (turn.mode = straight): each track runs on its own";
    if (o == OFF(model.centrifugal)) {
        if (!predicted)
            return "only the equilibrium of predicted kinematics has the switch (model.kinematics = imposed); "
                   "imposed turns always move load with it (vehicle.cg_height)";
        if (straight || (t->mode == TT_MODE_PIVOT && s->vehicle.cg_offset == 0.0))
            return "the CG does not move on a circle here (a pivot turn about a centred CG, or no turn): no "
                   "centrifugal force";
    }
    const char *load_reason = load_inactive_reason(s, o);
    if (load_reason)
        return load_reason;
    /* The tolerance of the integrals: the rigid-plastic laws are fully
     * mobilised everywhere, integrated in closed form (docs/model.md §8);
     * the equilibrium (E4) integrates to 1e-8 whatever a looser tolerance
     * asks, and reports those integrals. */
    if (o == OFF(model.tolerance)) {
        if ((law == TT_LAW_COULOMB || law == TT_LAW_KITANO_JYOZAKI) && pressure_uniform(s))
            return "the coulomb and kitano-jyozaki laws are fully mobilised everywhere: the integrals "
                   "are in closed form, exact (docs/model.md §8)";
        if (predicted && s->model.tolerance >= 1e-8)
            return "with predicted kinematics (E4) the integrals are computed to 1e-8 for the "
                   "equilibrium, tighter than this tolerance (it acts below 1e-8)";
    }
    if (o == OFF(soil.friction_coefficient) && law != TT_LAW_WONG_MU && law != TT_LAW_COULOMB)
        return "only the wong and coulomb shear laws use mu (model.shear_law)";
    if (o == OFF(soil.shear_modulus) && law != TT_LAW_JANOSI_HANAMOTO && law != TT_LAW_WONG_MU)
        return "the coulomb and kitano-jyozaki laws have no shear deformation modulus (model.shear_law)";
    if ((o == OFF(soil.sinkage_exponent) || o == OFF(soil.k_c) || o == OFF(soil.k_phi) ||
         o == OFF(soil.sinkage_exponent_slip)) && !uses_bekker(s))
        return "only Bekker sinkage (model.sinkage_source = bekker, E2) and the compaction resistance of a "
               "sinking track (model.motion_resistance, E1) use it";
    if ((o == OFF(turn.sinkage) || o == OFF(turn.sinkage_inner)) && bekker_z)
        return "the sinkage comes from Bekker's equation (model.sinkage_source = bekker, E2)";
    if (o == OFF(turn.sinkage_inner) && !t->sinkage_inner_given)
        return "the inner track sinks like the outer one until an inner sinkage is given";
    if (o == OFF(model.running_gear_coefficient) && !s->model.motion_resistance)
        return "motion resistance is off (model.motion_resistance = off, E1)";
    if (o == OFF(model.motion_resistance) && !resistance_acts(s))
        return "with no sinkage and no running-gear coefficient there is no motion resistance (E1)";
    /* Bulldozing (18) is the only use of the unit weight, and of c and phi
     * outside the Janosi-Hanamoto law: with no sinkage nothing is pushed. */
    if (!any_sinkage(s)) {
        if (o == OFF(soil.unit_weight))
            return "the unit weight only enters the bulldozing force (18), and the sinkage is 0";
        if ((o == OFF(soil.cohesion) || o == OFF(soil.friction_angle)) && law != TT_LAW_JANOSI_HANAMOTO)
            return "with this shear law c and phi only enter the bulldozing force (18), and the sinkage is 0";
    }
    return NULL;
}

bool tt_param_is_active(const tt_scenario *s, const tt_param *p)
{
    return tt_param_inactive_reason(s, p) == NULL;
}

/* ---- validation ------------------------------------------------------------------------ */

typedef struct {
    tt_issue *issues;
    size_t max, count;
} issue_list;

__attribute__((format(printf, 4, 5)))
static void add_issue(issue_list *l, const tt_param *p, double value, const char *fmt, ...)
{
    if (l->count < l->max) {
        tt_issue *is = &l->issues[l->count];
        is->param = p;
        is->value = value;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(is->message, sizeof is->message, fmt, ap);
        va_end(ap);
    }
    l->count++;
}

/* "0.45 m" of a field, in its display unit ("?" for a key missing from the
 * table, which the checks below look up by name). */
static void shown_value(const tt_param *p, double si, char *buf, size_t len)
{
    if (!p) {
        snprintf(buf, len, "?");
        return;
    }
    char num[48];
    message_number(p, si, num, sizeof num);
    with_unit(buf, len, num, display_unit(p));
}

/* A CG that tips the vehicle over a track end at rest, or (imposed
 * kinematics: the turn is known here) over the inner track or a track end
 * in the turn (docs/model.md §12). Checked only where the input acts. */
static void check_tipping(issue_list *l, const tt_scenario *s, const tt_kinematics_state *k)
{
    const tt_param *ph = tt_param_find("vehicle.cg_height"), *pd = tt_param_find("vehicle.cg_offset");
    const double L = s->vehicle.track_length, d = s->vehicle.cg_offset;
    char shown[64], limit[64];
    if (!tt_param_is_active(s, pd))
        pd = NULL;
    if (pd && !(fabs(d) < 0.5 * L)) {
        shown_value(pd, d, shown, sizeof shown);
        shown_value(pd, 0.5 * L, limit, sizeof limit);
        add_issue(l, pd, d, "vehicle.cg_offset = %s: beyond the track ends, the vehicle tips; allowed |d| < L/2 = %s",
                  shown, limit);
        return;
    }
    if (!k)
        return;
    tt_loads loads;
    if (tt_track_loads(s, k->yaw_rate, k->centre_speed, 0.0, &loads) == TT_OK)
        return;
    if (loads.tip == TT_TIP_ROLL && loads.lateral_accel != 0.0) {
        /* W/2 = m a h/B at the limit */
        shown_value(ph, s->vehicle.cg_height, shown, sizeof shown);
        shown_value(ph, TT_GRAVITY * s->vehicle.tread / (2.0 * fabs(loads.lateral_accel)), limit, sizeof limit);
        add_issue(l, ph, s->vehicle.cg_height,
                  "vehicle.cg_height = %s: the centrifugal force (%.3g m/s2) lifts the inner track; allowed h < %s "
                  "in this turn", shown, fabs(loads.lateral_accel), limit);
    } else if (loads.tip == TT_TIP_PITCH && pd) {
        /* e = d (1 + h w^2/g) with s0 = 0 */
        const double grow = 1.0 + s->vehicle.cg_height * k->yaw_rate * k->yaw_rate / TT_GRAVITY;
        shown_value(pd, d, shown, sizeof shown);
        shown_value(pd, 0.5 * L / grow, limit, sizeof limit);
        add_issue(l, pd, d, "vehicle.cg_offset = %s: the load leaves the track end in this turn; allowed |d| < %s",
                  shown, limit);
    }
}

size_t tt_scenario_validate(const tt_scenario *s, tt_issue *issues, size_t max_issues)
{
    issue_list l = { issues, issues ? max_issues : 0, 0 };
    bool fields_ok = true;
    for (size_t i = 0; i < PARAM_COUNT; i++) {
        const tt_param *p = &PARAMS[i];
        if (is_sinkage_inner(p) && !s->turn.sinkage_inner_given)
            continue;
        char msg[256];
        double v = tt_param_get(s, p);
        if (!tt_param_value_ok(p, v) && tt_param_check(p, v, msg, sizeof msg) != TT_OK) {
            add_issue(&l, p, v, "%s", msg);
            fields_ok = false;
        }
    }

    const tt_param *pb = tt_param_find("vehicle.track_width");
    if (s->vehicle.track_width >= s->vehicle.tread && s->turn.mode != TT_MODE_STRAIGHT) {
        char b[64], B[64];
        shown_value(pb, s->vehicle.track_width, b, sizeof b);
        shown_value(tt_param_find("vehicle.tread"), s->vehicle.tread, B, sizeof B);
        add_issue(&l, pb, s->vehicle.track_width,
                  "vehicle.track_width = %s: the tracks overlap; allowed b < B (vehicle.tread = %s)", b, B);
        fields_ok = false;
    }

    if (s->turn.mode == TT_MODE_BRAKE && s->turn.brake_by == TT_BRAKE_BY_RADIUS &&
        s->model.kinematics == TT_KIN_IMPOSED && isfinite(s->vehicle.tread) &&
        s->turn.radius < s->vehicle.tread / 2) {
        const tt_param *pr = tt_param_find("turn.radius");
        char r[64], half[64];
        shown_value(pr, s->turn.radius, r, sizeof r);
        shown_value(pr, s->vehicle.tread / 2, half, sizeof half);
        add_issue(&l, pr, s->turn.radius,
                  "turn.radius = %s: inside the inner track; allowed R_s ≥ B/2 = %s in a brake turn", r, half);
        fields_ok = false;
    }

    if (uses_bekker(s) && isfinite(s->soil.k_c) && s->vehicle.track_width > 0 &&
        !(s->soil.k_c / s->vehicle.track_width + s->soil.k_phi > 0)) {
        const tt_param *pk = tt_param_find("soil.k_phi");
        char kphi[64], kc[64], b[64];
        shown_value(pk, s->soil.k_phi, kphi, sizeof kphi);
        shown_value(tt_param_find("soil.k_c"), s->soil.k_c, kc, sizeof kc);
        shown_value(pb, s->vehicle.track_width, b, sizeof b);
        add_issue(&l, pk, s->soil.k_phi,
                  "soil.k_phi = %s: Bekker sinkage needs k_c/b + k_phi > 0 (soil.k_c = %s, b = %s)", kphi, kc, b);
        fields_ok = false;
    }

    /* Only a scenario whose fields are each sensible can be asked whether
     * its turn exists; otherwise the kinematics message would be noise. */
    if (fields_ok && s->model.kinematics == TT_KIN_PREDICTED)
        check_tipping(&l, s, NULL);          /* at rest; the equilibrium checks the turn */
    if (fields_ok && s->model.kinematics == TT_KIN_IMPOSED) {
        /* With predicted kinematics (E4) the imposed slips do not act: the
         * equilibrium finds the speeds, or says there is no steady turn. */
        tt_kinematics_state k;
        char why[200];
        if (tt_kinematics_solve(s, &k, why, sizeof why) != TT_OK) {
            const tt_param *ps = tt_param_find("turn.slip_outer");
            char sig[64];
            shown_value(ps, s->turn.slip_outer, sig, sizeof sig);
            add_issue(&l, ps, s->turn.slip_outer, "turn.slip_outer = %s: %s", sig, why);
        } else {
            check_tipping(&l, s, &k);
        }
    }
    return l.count;
}
