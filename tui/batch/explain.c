/* explain.c — the derivation of one result, equation by equation
 * (explain.h). Each page is built from the scenario and the core's result
 * the way the model computes it (docs/model.md): the inputs with their
 * keys, then every intermediate with the formula, the values substituted
 * and the number it gives. The numbers shown are the core's own where the
 * core computes them (the integrals, the sinkage, the strength); the few
 * closed forms in between are evaluated here exactly as the core does. */
#include "explain.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "batch_write.h"
#include "bekker.h"
#include "shear.h"
#include "track.h"

/* ---- the page and its numbers ------------------------------------------------ */

#define EX_NUMBERS 48
#define EX_NUMBER_LEN 48

typedef struct {
    explain_page *pg;
    const tt_scenario *s;
    const tt_result *r;
    const char *command;   /* what opens another result's page: ":explain" or "--explain" */
    char num[EX_NUMBERS][EX_NUMBER_LEN];   /* ring of formatted numbers for one line */
    unsigned next;
} ex_ctx;

static char *slot(ex_ctx *c)
{
    char *b = c->num[c->next % EX_NUMBERS];
    c->next++;
    return b;
}

/* A computed value: four significant digits (trailing zeros kept: 1.580),
 * exponent form outside 1e-3 .. 1e5. */
static const char *v4(ex_ctx *c, double v)
{
    char *b = slot(c);
    double av = fabs(v);
    if (v == 0.0 || !isfinite(v)) {
        snprintf(b, EX_NUMBER_LEN, isfinite(v) ? "0" : "-");
        return b;
    }
    if (av < 1e-3 || av >= 1e5) {
        snprintf(b, EX_NUMBER_LEN, "%.3e", v);
        return b;
    }
    int dec = 3 - (int)floor(log10(av));
    if (dec < 0) dec = 0;
    snprintf(b, EX_NUMBER_LEN, "%.*f", dec, v);
    /* 9.9996 rounds to "10.000": one digit too many */
    if (dec > 0 && fabs(strtod(b, NULL)) >= pow(10.0, 4 - dec))
        snprintf(b, EX_NUMBER_LEN, "%.*f", dec - 1, v);
    return b;
}

/* An input as the user typed it, near enough: up to four significant digits. */
static const char *vin(ex_ctx *c, double v)
{
    char *b = slot(c);
    snprintf(b, EX_NUMBER_LEN, "%.4g", v);
    return b;
}

/* An error estimate or a tolerance: two digits. */
static const char *v2(ex_ctx *c, double v)
{
    char *b = slot(c);
    snprintf(b, EX_NUMBER_LEN, "%.2g", v);
    return b;
}

/* A value inside a product, in parentheses when negative: "(-5.882 rad/s)". */
static const char *vp(ex_ctx *c, const char *num, const char *unit)
{
    char n[24];
    snprintf(n, sizeof n, "%.23s", num);   /* num is one of the ring's own slots */
    char *b = slot(c);
    bool neg = n[0] == '-';
    snprintf(b, EX_NUMBER_LEN, "%s%s%s%s%s", neg ? "(" : "", n, unit[0] ? " " : "", unit, neg ? ")" : "");
    return b;
}

__attribute__((format(printf, 5, 6)))
static void add(ex_ctx *c, explain_kind kind, const char *id, double value, const char *fmt, ...)
{
    explain_page *pg = c->pg;
    if (pg->n >= EXPLAIN_MAX_LINES) return;
    explain_line *l = &pg->line[pg->n++];
    l->kind = kind;
    snprintf(l->id, sizeof l->id, "%s", id ? id : "");
    l->value = kind == EXPLAIN_STEP ? value : NAN;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(l->text, sizeof l->text, fmt, ap);
    va_end(ap);
}

#define HEAD(c, ...) add((c), EXPLAIN_HEADING, NULL, NAN, __VA_ARGS__)
#define TEXT(c, ...) add((c), EXPLAIN_TEXT, NULL, NAN, __VA_ARGS__)
/* a step "EQ  ... = VALUE UNIT": EQ is the equation number, "" for none */
#define STEP(c, id, value, eq, fmt, ...) \
    add((c), EXPLAIN_STEP, (id), (value), "  %-10s" fmt, (eq), __VA_ARGS__)

static void blank(ex_ctx *c) { TEXT(c, "%s", ""); }

/* ---- the inputs ---------------------------------------------------------------- */

static double deg(double rad) { return rad * 180.0 / M_PI; }

/* "c = 4.14 kPa  (soil.cohesion)" as a step with the SI value */
static void input(ex_ctx *c, const char *sym, double si, double per, const char *unit, const char *key)
{
    STEP(c, key, si, "", "%s = %s%s%s  (%s)", sym, vin(c, si / per), unit[0] ? " " : "", unit, key);
}

/* ---- kinematics, (12)-(17) and E4 ------------------------------------------- */

static bool predicted(const ex_ctx *c) { return c->r->predicted; }

static void kinematics(ex_ctx *c)
{
    const tt_scenario *s = c->s;
    const tt_result *r = c->r;
    const tt_turn *t = &s->turn;
    const double rr = s->vehicle.sprocket_radius, B = s->vehicle.tread;
    const double U_o = r->outer.belt_speed, V_o = r->outer.ground_speed;
    const double U_i = r->inner.belt_speed, V_i = r->inner.ground_speed;
    HEAD(c, "Kinematics (12)-(17)%s", predicted(c) ? " with predicted ground speeds (E4)" : "");
    input(c, "r", rr, 1, "m", "vehicle.sprocket_radius");
    input(c, "B", B, 1, "m", "vehicle.tread");
    input(c, "ω_o", t->sprocket_speed_outer, 1, "rad/s", "turn.sprocket_speed_outer");
    STEP(c, "U_o", U_o, "(14)", "U_o = r ω_o = %s m · %s rad/s = %s m/s", vin(c, rr), vin(c, t->sprocket_speed_outer),
         v4(c, U_o));
    if (predicted(c)) {
        TEXT(c, "  %-10sV_o, V_i and s_0 solve the force and yaw-moment balances (E4.1)-(E4.3) of", "");
        TEXT(c, "  %-10sdocs/extensions.md; relative residual %s", "", v2(c, r->residual));
        STEP(c, "V_o", V_o, "E4", "V_o = %s m/s  (predicted)", v4(c, V_o));
        STEP(c, "sigma_o", r->outer.slip, "(12)", "σ_o = 1 − V_o/U_o = 1 − %s m/s / %s m/s = %s", v4(c, V_o),
             v4(c, U_o), v4(c, r->outer.slip));
    } else {
        input(c, "σ_o", t->slip_outer, 1, "", "turn.slip_outer");
        STEP(c, "V_o", V_o, "(12)", "V_o = U_o (1 − σ_o) = %s m/s · (1 − %s) = %s m/s", v4(c, U_o),
             vin(c, t->slip_outer), v4(c, V_o));
    }
    switch (t->mode) {
    case TT_MODE_BRAKE:
        TEXT(c, "  %-10sbrake turn: the inner sprocket is locked, ω_i and U_i are 0, σ_i is 1 (13)", "");
        if (predicted(c))
            STEP(c, "V_i", V_i, "E4", "V_i = %s m/s  (predicted)", v4(c, V_i));
        else if (t->brake_by == TT_BRAKE_BY_RADIUS) {
            input(c, "R_s", t->radius, 1, "m", "turn.radius");
            STEP(c, "V_i", V_i, "(16)", "V_i = V_o (2R_s − B)/(2R_s + B) = %s m/s · (%s m − %s m)/(%s m + %s m) = %s m/s",
                 v4(c, V_o), vin(c, 2 * t->radius), vin(c, B), vin(c, 2 * t->radius), vin(c, B), v4(c, V_i));
        } else {
            TEXT(c, "  %-10s(13) cannot fix V_i then (0/0): the inner ground speed is an input", "");
            input(c, "V_i", t->inner_ground_speed, 1, "m/s", "turn.inner_ground_speed");
        }
        break;
    case TT_MODE_PIVOT:
        STEP(c, "U_i", U_i, "(15)", "U_i = r ω_i = r (−ω_o) = %s m · (%s rad/s) = %s m/s", vin(c, rr),
             vin(c, -t->sprocket_speed_outer), v4(c, U_i));
        if (predicted(c)) {
            STEP(c, "V_i", V_i, "E4", "V_i = %s m/s  (predicted)", v4(c, V_i));
            STEP(c, "sigma_i", r->inner.slip, "(13)", "σ_i = 1 − V_i/U_i = 1 − %s / %s = %s", vp(c, v4(c, V_i), "m/s"),
                 vp(c, v4(c, U_i), "m/s"), v4(c, r->inner.slip));
        } else {
            TEXT(c, "  %-10spivot turn: the inner track is driven backwards, σ_i equals σ_o", "");
            STEP(c, "V_i", V_i, "(13)", "V_i = U_i (1 − σ_i) = %s · (1 − %s) = %s m/s", vp(c, v4(c, U_i), "m/s"),
                 vin(c, t->slip_outer), v4(c, V_i));
        }
        break;
    case TT_MODE_GENERAL:
        input(c, "ω_i", t->sprocket_speed_inner, 1, "rad/s", "turn.sprocket_speed_inner");
        STEP(c, "U_i", U_i, "(15)", "U_i = r ω_i = %s m · %s = %s m/s", vin(c, rr),
             vp(c, vin(c, t->sprocket_speed_inner), "rad/s"), v4(c, U_i));
        if (predicted(c)) {
            STEP(c, "V_i", V_i, "E4", "V_i = %s m/s  (predicted)", v4(c, V_i));
            if (U_i > 0.0)
                STEP(c, "sigma_i", r->inner.slip, "(13)", "σ_i = 1 − U_i/V_i = 1 − %s / %s = %s",
                     vp(c, v4(c, U_i), "m/s"), vp(c, v4(c, V_i), "m/s"), v4(c, r->inner.slip));
            else if (U_i < 0.0)
                STEP(c, "sigma_i", r->inner.slip, "(12)", "σ_i = 1 − V_i/U_i = 1 − %s / %s = %s",
                     vp(c, v4(c, V_i), "m/s"), vp(c, v4(c, U_i), "m/s"), v4(c, r->inner.slip));
        } else {
            input(c, "σ_i", t->skid_inner, 1, "", "turn.skid_inner");
            if (t->sprocket_speed_inner >= 0.0)
                STEP(c, "V_i", V_i, "(13)", "V_i = U_i/(1 − σ_i) = %s m/s / (1 − %s) = %s m/s", v4(c, U_i),
                     vin(c, t->skid_inner), v4(c, V_i));
            else
                STEP(c, "V_i", V_i, "(13)", "V_i = U_i (1 − σ_i) = %s · (1 − %s) = %s m/s  (driven backwards: slip)",
                     vp(c, v4(c, U_i), "m/s"), vin(c, t->skid_inner), v4(c, V_i));
        }
        break;
    case TT_MODE_STRAIGHT:
    default:
        STEP(c, "V_i", V_i, "", "V_i = %s m/s  (straight running: both tracks alike)", v4(c, V_i));
        break;
    }
    if (r->straight) {
        STEP(c, "omega_s", r->yaw_rate, "(17)", "ω_s = (V_o − V_i)/B = %s m/s / %s m = %s rad/s",
             v4(c, V_o - V_i), vin(c, B), v4(c, r->yaw_rate));
        TEXT(c, "  %-10sno yaw, no turning centre: R_s is infinite (straight running)", "");
        return;
    }
    bool right = t->direction == TT_DIR_RIGHT;
    STEP(c, "omega_s", r->yaw_rate, "(17)", "ω_s = %s(V_o − V_i)/B = %s(%s m/s − %s)/%s m = %s rad/s",
         right ? "−" : "", right ? "−" : "", v4(c, V_o), vp(c, v4(c, V_i), "m/s"), vin(c, B), v4(c, r->yaw_rate));
    if (right)
        TEXT(c, "  %-10sa right turn: the mirror image of the left one, ω_s < 0", "");
    STEP(c, "R_s", r->turning_radius, "(16)", "R_s = (B/2)(V_o + V_i)/(V_o − V_i) = %s m · %s m/s / %s m/s = %s m",
         vin(c, 0.5 * B), v4(c, V_o + V_i), v4(c, V_o - V_i), v4(c, r->turning_radius));
}

/* ---- one track -------------------------------------------------------------- */

typedef struct {
    bool inner;
    const char *word;            /* "outer" */
    const char *j;               /* subscript "o" / "i" */
    const tt_track_result *tr;
} ex_track;

static ex_track track_of(const ex_ctx *c, bool inner)
{
    return (ex_track){ inner, inner ? "inner" : "outer", inner ? "i" : "o", inner ? &c->r->inner : &c->r->outer };
}

/* The track's load and mean pressure: the paper's W/2, or with load
 * transfer (docs/model.md §12) the track's own share. */
static void load_and_pressure(ex_ctx *c, const ex_track *k)
{
    const tt_vehicle *v = &c->s->vehicle;
    const double W = k->tr->normal_load, p = k->tr->pressure;
    input(c, "m", v->mass, 1, "kg", "vehicle.mass");
    input(c, "b", v->track_width, 1, "m", "vehicle.track_width");
    input(c, "L", v->track_length, 1, "m", "vehicle.track_length");
    if (!tt_track_loads_in_play(c->s)) {
        STEP(c, "W_j", W, "", "W_j = m g/2 = %s kg · 9.80665 m/s²/2 = %s N  (no load transfer)", vin(c, v->mass),
             v4(c, W));
    } else {
        input(c, "h", v->cg_height, 1, "m", "vehicle.cg_height");
        STEP(c, "W_j", W, "", "W_%s = m g/2 %s m a_y h/B = %s N  (a_y = |ω_s| V_c = %s m/s², docs/model.md §12)",
             k->j, k->inner ? "−" : "+", v4(c, W), v4(c, c->r->loads.lateral_accel));
        if (!tt_pressure_is_uniform(&k->tr->state.profile))
            TEXT(c, "  %-10sp varies along the track, p(y) = p·shape(y), resultant %s cm ahead (§12);"
                    " τ_max below is at the mean p", "", v4(c, 100 * c->r->loads.centre));
    }
    STEP(c, "p", p, "(11)", "p = W_j/(b L) = %s N / (%s m · %s m) = %s kPa", v4(c, W), vin(c, v->track_width),
         vin(c, v->track_length), v4(c, p / 1e3));
}

/* The shear strength of (1), (5), (11) at the track's pressure. */
static void strength(ex_ctx *c, const ex_track *k, double *tau_lat, double *tau_long)
{
    const tt_scenario *s = c->s;
    const double p = k->tr->pressure;
    tt_shear_strength(s, p, k->tr->slip, tau_lat, tau_long);
    switch (s->model.shear_law) {
    case TT_LAW_WONG_MU:
    case TT_LAW_COULOMB:
        input(c, "μ", s->soil.friction_coefficient, 1, "", "soil.friction_coefficient");
        STEP(c, "tau_max", *tau_lat, s->model.shear_law == TT_LAW_WONG_MU ? "(5)" : "",
             "τ_max = p μ = %s kPa · %s = %s kPa", v4(c, p / 1e3), vin(c, s->soil.friction_coefficient),
             v4(c, *tau_lat / 1e3));
        break;
    case TT_LAW_KITANO_JYOZAKI:
        STEP(c, "tau_max", *tau_lat, "(1)", "τ_x,max = p E1 = %s kPa · 0.44 = %s kPa  (lateral: full sliding)",
             v4(c, p / 1e3), v4(c, *tau_lat / 1e3));
        STEP(c, "tau_long", *tau_long, "(1)", "τ_y,max = p E1 (1 − e^(−E2 i)) = %s kPa · 0.44 · (1 − e^(−20 · %s)) = %s kPa",
             v4(c, p / 1e3), v4(c, k->tr->slip), v4(c, *tau_long / 1e3));
        break;
    default:
        input(c, "c", s->soil.cohesion, 1e3, "kPa", "soil.cohesion");
        STEP(c, "phi", s->soil.friction_angle, "", "φ = %s°  (soil.friction_angle)", vin(c, deg(s->soil.friction_angle)));
        STEP(c, "tau_max", *tau_lat, "(11)", "τ_max = c + p tan φ = %s kPa + %s kPa · tan %s° = %s kPa",
             vin(c, s->soil.cohesion / 1e3), v4(c, p / 1e3), vin(c, deg(s->soil.friction_angle)),
             v4(c, *tau_lat / 1e3));
        break;
    }
    if (tt_shear_is_gradual(s->model.shear_law))
        input(c, "K", s->soil.shear_modulus, 1, "m", "soil.shear_modulus");
}

/* Where a point (x, y) of track coordinates lies against the patch. */
static void where(ex_ctx *c, char *buf, size_t len, double x, double y)
{
    const double hb = 0.5 * c->s->vehicle.track_width, hl = 0.5 * c->s->vehicle.track_length;
    if (fabs(x) <= hb && fabs(y) <= hl) {
        snprintf(buf, len, "inside the patch (|x| ≤ b/2 = %s m)", vin(c, hb));
        return;
    }
    if (fabs(y) <= hl)
        snprintf(buf, len, "outside the patch, %s m beyond its side x = %sb/2", v4(c, fabs(x) - hb),
                 x > 0 ? "+" : "−");
    else
        snprintf(buf, len, "outside the patch (|y| > L/2 = %s m)", vin(c, hl));
}

/* The kinematics of one track as the patch integrator sees them, and the
 * points where its integrand is not smooth (docs/model.md §8). */
static void track_geometry(ex_ctx *c, const ex_track *k)
{
    const tt_result *r = c->r;
    const double U = k->tr->belt_speed, V = k->tr->ground_speed, w = r->yaw_rate;
    const double s0 = r->predicted ? r->offset_s0 : 0.0;
    const double L = c->s->vehicle.track_length;
    HEAD(c, "The %s track's patch", k->word);
    STEP(c, "U", U, "(14)-(15)", "U_%s = %s m/s  (belt speed)", k->j, v4(c, U));
    STEP(c, "V", V, "(12)-(13)", "V_%s = %s m/s  (ground speed of the track's centre line)", k->j, v4(c, V));
    if (r->predicted)
        STEP(c, "s_0", s0, "E4", "s_0 = %s m  (fore-aft offset of the turning centre O, predicted)", v4(c, s0));
    if (r->straight || w == 0.0) {
        TEXT(c, "  %-10sω_s is 0: the sliding velocity V_s = (0, V − U) is the same everywhere, there", "");
        TEXT(c, "  %-10sis no turning centre and no point where V_s vanishes", "");
        return;
    }
    STEP(c, "X_c", V / w, "", "X_c = V_%s/ω_s = %s m/s / %s rad/s = %s m  (the centre line from O%s)", k->j,
         v4(c, V), vp(c, v4(c, w), ""), v4(c, V / w),
         c->s->turn.direction == TT_DIR_RIGHT ? "; right turn" : k->inner ? "; R_s − B/2" : "; R_s + B/2");
    const double xs = (U - V) / w;
    char at[160];
    where(c, at, sizeof at, xs, s0);
    TEXT(c, "  %-10ssliding-velocity pole, V_s = 0 where ω_s X = U and y = s_0:", "");
    STEP(c, "x_pole", xs, "(10)", "x* = (U − V)/ω_s = (%s m/s − %s)/%s rad/s = %s m", v4(c, U), vp(c, v4(c, V), "m/s"),
         vp(c, v4(c, w), ""), v4(c, xs));
    TEXT(c, "  %-10s%s; the stress direction jumps there", "", at);
    const bool gradual = tt_shear_is_gradual(c->s->model.shear_law) && c->s->soil.shear_modulus > 0.0;
    if (!gradual) {
        TEXT(c, "  %-10sthe shear law is rigid-plastic: τ = τ_max wherever the element slides (no j)", "");
        return;
    }
    if (U == 0.0) {
        TEXT(c, "  %-10slocked sprocket: the hull turns while the element rests on the ground, so", "");
        TEXT(c, "  %-10sthe shear is fully mobilised everywhere (θ → ∞ in (6)-(8)): no j = 0 line", "");
        return;
    }
    const double ye = (U > 0 ? 0.5 : -0.5) * L;
    const double h = w * (ye - s0) / U;
    const double th = tan(h);
    TEXT(c, "  %-10sj = 0 line: the element's ground path returns to its touchdown point on", "");
    TEXT(c, "  %-10sy = 2 s_0 − y_e, the leading edge y_e = %s m (%s)", "", vin(c, ye), U > 0 ? "front" : "rear: driven backwards");
    STEP(c, "y_j0", 2 * s0 - ye, "(6)-(8)", "y = 2 s_0 − y_e = %s m", v4(c, 2 * s0 - ye));
    STEP(c, "h", h, "", "h = ω_s (y_e − s_0)/U = %s rad/s · %s m / %s = %s rad", v4(c, w), v4(c, ye - s0),
         vp(c, v4(c, U), "m/s"), v4(c, h));
    if (fabs(th) > 1e-300) {
        const double hcot = fabs(h) < 1e-6 ? 1.0 - h * h / 3.0 : h / th;
        const double x0 = (U * hcot - V) / w;
        STEP(c, "x_j0", x0, "", "x_0 = (U h/tan h − V)/ω_s = (%s m/s · %s − %s)/%s rad/s = %s m", v4(c, U), v4(c, hcot),
             vp(c, v4(c, V), "m/s"), vp(c, v4(c, w), ""), v4(c, x0));
        where(c, at, sizeof at, x0, 2 * s0 - ye);
        TEXT(c, "  %-10s%s; |j| has a cone there", "", at);
    }
}

typedef enum { INTEGRAL_MT, INTEGRAL_FX, INTEGRAL_FY } ex_integral;

static void integral_page(ex_ctx *c, bool inner, ex_integral which)
{
    const tt_scenario *s = c->s;
    const ex_track k = track_of(c, inner);
    const tt_patch_result *pr = &k.tr->patch;
    const double b = s->vehicle.track_width, L = s->vehicle.track_length;
    static const char *const sym[] = { "M_T", "F_x", "F_y" };
    const char *S = sym[which];
    if (which == INTEGRAL_MT)
        TEXT(c, "(9)  M_T = ∫∫ y τ cos δ dA   (with the sign of ω_s: M_T ≥ 0 resists the yaw)");
    else if (which == INTEGRAL_FX)
        TEXT(c, "(9)  F_x = ∫∫ τ cos δ dA   (the lateral shear force on the track)");
    else
        TEXT(c, "(E5) F_y = ∫∫ τ sin δ dA   (longitudinal: + thrust, − braking; companion of (9))");
    TEXT(c, "     over the patch −b/2 ≤ x ≤ b/2, −L/2 ≤ y ≤ L/2 (x lateral, away from O; y forward),");
    if (tt_shear_is_gradual(s->model.shear_law))
        TEXT(c, "     τ = τ_max (1 − e^(−j/K)) %s, j the shear displacement (6)-(8),",
             s->model.shear_law == TT_LAW_WONG_MU ? "(5)" : "(11)");
    else
        TEXT(c, "     τ = τ_max where the element slides,");
    TEXT(c, "     cos δ = ω_s (y − s_0)/|V_s|, sin δ = (U − ω_s X)/|V_s| (10),");
    TEXT(c, "     V_s = (−ω_s (y − s_0), ω_s X − U), ω_s X = V + ω_s x");
    blank(c);
    HEAD(c, "Load and shear strength");
    load_and_pressure(c, &k);
    double tl = 0, tg = 0;
    strength(c, &k, &tl, &tg);
    blank(c);
    kinematics(c);
    blank(c);
    track_geometry(c, &k);
    blank(c);
    /* the inner patch of a pivot turn is the outer one point-reflected (model.c) */
    const tt_track_result *o = &c->r->outer;
    const bool reflected = inner && !c->r->predicted && s->turn.mode == TT_MODE_PIVOT &&
                           k.tr->belt_speed == -o->belt_speed && k.tr->ground_speed == -o->ground_speed;
    const bool closed = !reflected && k.tr->evaluations == 0 && pr->cells == 0;
    HEAD(c, "%s", closed ? "The integral, in closed form (§8)"
                         : "The integral (adaptive Genz-Malik cubature on Duffy-mapped cells, §8)");
    const double val = which == INTEGRAL_MT ? k.tr->MT : which == INTEGRAL_FX ? k.tr->Fx : k.tr->Fy;
    const double err = which == INTEGRAL_MT ? k.tr->err_MT : which == INTEGRAL_FX ? k.tr->err_Fx : k.tr->err_Fy;
    const char *unit = which == INTEGRAL_MT ? "N·m" : "N";
    STEP(c, "result", val, which == INTEGRAL_FY ? "E5" : "(9)", "%s(%s) = %s %s", S, k.j, v4(c, val), unit);
    STEP(c, "err", err, "", "estimated absolute error = %s %s", v2(c, err), unit);
    /* the measure the tolerance is met in (patch.h): err/max(|I|, floor) */
    const double tmax = fmax(fabs(tl), fabs(tg));
    const double F = (tmax > 0 ? tmax : 1.0) * b * L;
    const double floor_ = which == INTEGRAL_MT ? 0.01 * F * L / 4 : which == INTEGRAL_FY ? 0.1 * F : F;
    const char *floor_text = which == INTEGRAL_MT ? "1 % of τ_max b L²/4" : which == INTEGRAL_FY ? "10 % of τ_max b L"
                                                                                                  : "τ_max b L";
    STEP(c, "rel", err / fmax(fabs(val), floor_), "", "err/max(|%s|, %s) = %s  (model.tolerance %s)", S, floor_text,
         v2(c, err / fmax(fabs(val), floor_)), v2(c, s->model.tolerance));
    const double t_one = which == INTEGRAL_FY ? tg : tl;
    if (which == INTEGRAL_MT) {
        const double bound = fabs(t_one) * b * L * L / 4;
        STEP(c, "bound", bound, "", "bound |M_T| ≤ τ_max b L²/4 = %s kPa · %s m · (%s m)²/4 = %s N·m", v4(c, fabs(t_one) / 1e3),
             vin(c, b), vin(c, L), v4(c, bound));
        if (bound > 0)
            STEP(c, "ratio", val / bound, "", "M_T/bound = %s  (1: τ_max fully mobilised and cos δ ±1 everywhere)",
                 v4(c, val / bound));
    } else {
        const double bound = fabs(t_one) * b * L;
        STEP(c, "bound", bound, "", "bound |%s| ≤ τ_max b L = %s kPa · %s m · %s m = %s N", S, v4(c, fabs(t_one) / 1e3),
             vin(c, b), vin(c, L), v4(c, bound));
    }
    if (closed) {
        TEXT(c, "  %-10sthe shear is fully mobilised everywhere (%s), so τ is τ_max and only its", "",
             k.tr->belt_speed == 0.0 ? "a locked belt" : "a rigid-plastic law");
        TEXT(c, "  %-10sdirection varies: the integrals are antiderivatives taken at the patch's", "");
        TEXT(c, "  %-10scorners, no integrand evaluations; the error is the rounding of those terms", "");
    } else if (reflected) {
        TEXT(c, "  %-10sthe inner patch of a pivot turn is the outer one turned 180° about O: its", "");
        TEXT(c, "  %-10sintegrals are the outer track's with the forces reversed (docs/model.md §9 (d)),", "");
        TEXT(c, "  %-10sso it took no evaluations of its own (the outer one: %zu cells, %zu boxes,", "", pr->cells,
             pr->regions);
        TEXT(c, "  %-10s%zu integrand evaluations)", "", c->r->outer.evaluations);
    } else if (c->r->predicted && k.tr->evaluations == 0) {
        TEXT(c, "  %-10sthe equilibrium (E4) integrated this very patch last, to a tolerance at", "");
        TEXT(c, "  %-10sleast as tight, and its integrals are taken: %zu cells in the first partition,", "",
             pr->cells);
        TEXT(c, "  %-10s%zu boxes after refinement; the whole point took %zu integrand evaluations", "",
             pr->regions, c->r->evaluations);
    } else {
        TEXT(c, "  %-10swork: %zu cells in the first partition, %zu boxes after refinement,", "", pr->cells,
             pr->regions);
        TEXT(c, "  %-10s%zu integrand evaluations (17 points per box; split boxes included)%s", "", k.tr->evaluations,
             c->r->status == TT_ERR_ACCURACY ? "; the tolerance was NOT reached" : "");
    }
}

/* ---- bulldozing, (18)-(19) --------------------------------------------------- */

/* Z_0 of one track: given, or E2/E3 from Bekker's law. */
static void sinkage(ex_ctx *c, const ex_track *k)
{
    const tt_scenario *s = c->s;
    const double z = k->tr->sinkage;
    if (s->model.sinkage_source != TT_SINKAGE_BEKKER) {
        bool own = k->inner && s->turn.sinkage_inner_given;
        input(c, "Z_0", z, 1, "m", own ? "turn.sinkage_inner" : "turn.sinkage");
        return;
    }
    const tt_soil *so = &s->soil;
    const double p = k->tr->state.contact_pressure, b = s->vehicle.track_width;
    const double kk = so->k_c / b + so->k_phi;
    double sl = fabs(k->tr->slip);
    if (!(sl <= 1.0)) sl = 1.0;
    const double n = so->sinkage_exponent + so->sinkage_exponent_slip * sl;
    TEXT(c, "  %-10sZ_0 from Bekker's p = (k_c/b + k_φ) Z_0^n (E2), at the mean pressure p:", "");
    input(c, "k_c", so->k_c, 1e3, "kN/m^(n+1)", "soil.k_c");
    input(c, "k_φ", so->k_phi, 1e3, "kN/m^(n+2)", "soil.k_phi");
    if (tt_track_loads_in_play(s))
        STEP(c, "p", p, "(11)", "p = W_%s/(b l_c) = %s kPa  (the track's load over its contact, §12)", k->j,
             v4(c, p / 1e3));
    else
        STEP(c, "p", p, "(11)", "p = m g/2/(b L) = %s kPa", v4(c, p / 1e3));
    STEP(c, "k_bekker", kk, "E2", "k_c/b + k_φ = %s/%s + %s = %s kN/m^(n+2)", vin(c, so->k_c / 1e3), vin(c, b),
         vin(c, so->k_phi / 1e3), v4(c, kk / 1e3));
    if (so->sinkage_exponent_slip != 0.0)
        STEP(c, "n", n, "E3", "n = n_0 + n_1 |σ| = %s + %s · %s = %s", vin(c, so->sinkage_exponent),
             vin(c, so->sinkage_exponent_slip), v4(c, sl), v4(c, n));
    else
        input(c, "n", n, 1, "", "soil.sinkage_exponent");
    STEP(c, "Z_0", z, "E2", "Z_0 = (p/(k_c/b + k_φ))^(1/n) = (%s/%s)^(1/%s) m = %s m", v4(c, p / 1e3), v4(c, kk / 1e3),
         v4(c, n), v4(c, z));
    char note[400];
    if (tt_bekker_sinkage_note(z, note, sizeof note) > 0)
        TEXT(c, "  %-10snote (E2): %s", "", note);
}

static void bulldozing(ex_ctx *c, const ex_track *k)
{
    const tt_scenario *s = c->s;
    const tt_soil *so = &s->soil;
    const double L = s->vehicle.track_length, z = k->tr->sinkage;
    HEAD(c, "Inputs");
    input(c, "γ_s", so->unit_weight, 1e3, "kN/m³", "soil.unit_weight");
    input(c, "c", so->cohesion, 1e3, "kPa", "soil.cohesion");
    STEP(c, "phi", so->friction_angle, "", "φ = %s°  (soil.friction_angle)", vin(c, deg(so->friction_angle)));
    sinkage(c, k);
    input(c, "L", L, 1, "m", "vehicle.track_length");
    blank(c);
    HEAD(c, "Rankine passive earth pressure on the side faces (smooth vertical wall, plane strain)");
    const double half = 45.0 + 0.5 * deg(so->friction_angle);
    const double tq = tan(M_PI / 4.0 + 0.5 * so->friction_angle), nphi = tq * tq;
    STEP(c, "N_phi", nphi, "(18)", "N_φ = tan²(45° + φ/2) = tan²(%s°) = %s", vin(c, half), v4(c, nphi));
    TEXT(c, "  %-10sF_p = ½ γ_s Z_0² N_φ + 2 c Z_0 √(N_φ)", "(18)");
    const double fg = 0.5 * so->unit_weight * z * z * nphi, fc = 2.0 * so->cohesion * z * sqrt(nphi);
    STEP(c, "F_p.gamma", fg, "", "½ γ_s Z_0² N_φ = ½ · %s kN/m³ · (%s m)² · %s = %s N/m", vin(c, so->unit_weight / 1e3),
         vin(c, z), v4(c, nphi), v4(c, fg));
    STEP(c, "F_p.c", fc, "", "2 c Z_0 √(N_φ) = 2 · %s kPa · %s m · √(%s) = %s N/m", vin(c, so->cohesion / 1e3), vin(c, z),
         v4(c, nphi), v4(c, fc));
    STEP(c, "F_p", k->tr->Fp, "(18)", "F_p = %s N/m + %s N/m = %s N/m", v4(c, fg), v4(c, fc), v4(c, k->tr->Fp));
    if (c->r->straight) {
        STEP(c, "M_d", k->tr->Md, "(19)", "M_d = %s N·m  (straight running does not turn: the side faces push "
             "no soil sideways)", v4(c, k->tr->Md));
        return;
    }
    STEP(c, "M_d", k->tr->Md, "(19)", "M_d = F_p L²/4 = %s N/m · (%s m)²/4 = %s N·m", v4(c, k->tr->Fp), vin(c, L),
         v4(c, k->tr->Md));
    TEXT(c, "  %-10swith s_0 = 0 the front half of each side face pushes towards O and the rear", "");
    TEXT(c, "  %-10shalf away from it, so the moments of both halves add: 2∫₀^(L/2) F_p y dy", "");
    if (c->r->predicted)
        TEXT(c, "  %-10s(the equilibrium of E4 itself uses F_p (L²/4 − s_0²); M_d shown is (19))", "");
}

/* ---- pages -------------------------------------------------------------------- */

static void page_kinematics(ex_ctx *c, bool radius)
{
    TEXT(c, "%s", radius ? "(16)  R_s = (B/2)(V_o + V_i)/(V_o − V_i): the turning radius of the vehicle centre C"
                         : "(17)  ω_s = (V_o − V_i)/B: the yaw rate, + left turn");
    blank(c);
    kinematics(c);
    if (radius && !c->r->straight) {
        blank(c);
        TEXT(c, "  %-10sthe track centre lines are at R_s + B/2 and R_s − B/2 from O;", "");
        TEXT(c, "  %-10sV_i = 0 puts O on the inner centre line (R_s = B/2), V_i = −V_o at C (R_s = 0)", "");
    }
}

static void page_bulldozing(ex_ctx *c, bool inner)
{
    const ex_track k = track_of(c, inner);
    TEXT(c, "(18)-(19)  the %s track's side faces push soil as it sinks Z_0 and turns", k.word);
    blank(c);
    bulldozing(c, &k);
}

static void page_resultant(ex_ctx *c, bool inner)
{
    const ex_track k = track_of(c, inner);
    TEXT(c, "(20)  M = M_T + M_d: the %s track's turning resistance", k.word);
    blank(c);
    STEP(c, "M_T", k.tr->MT, "(9)", "M_T = %s N·m  (%s MT_%s)", v4(c, k.tr->MT), c->command, k.word);
    STEP(c, "M_d", k.tr->Md, "(19)", "M_d = %s N·m  (%s Md_%s)", v4(c, k.tr->Md), c->command, k.word);
    STEP(c, "M", k.tr->M, "(20)", "M_%s = M_T + M_d = %s N·m + %s N·m = %s N·m", k.j, v4(c, k.tr->MT), v4(c, k.tr->Md),
         v4(c, k.tr->M));
}

/* E1: R_j = R_c + f W_j */
static void motion_resistance(ex_ctx *c, const ex_track *k)
{
    const tt_scenario *s = c->s;
    const double b = s->vehicle.track_width, f = s->model.running_gear_coefficient;
    const double W = k->tr->normal_load, z = k->tr->sinkage;
    const double Rc = tt_bekker_compaction_resistance(&s->soil, b, z, k->tr->slip);
    STEP(c, "R_c", Rc, "E1/E2", "R_c,%s = b (k_c/b + k_φ) Z_0^(n+1)/(n+1) = %s N  (Bekker compaction)", k->j, v4(c, Rc));
    STEP(c, "R", k->tr->motion_resistance, "E1", "R_%s = R_c + f W_j = %s N + %s · %s N = %s N", k->j, v4(c, Rc), vin(c, f),
         v4(c, W), v4(c, k->tr->motion_resistance));
}

static void page_torque(ex_ctx *c, bool inner)
{
    const tt_scenario *s = c->s;
    const tt_result *r = c->r;
    const ex_track k = track_of(c, inner);
    const double rr = s->vehicle.sprocket_radius, B = s->vehicle.tread;
    const bool e1 = s->model.motion_resistance;
    TEXT(c, "(21)-(22)  the %s sprocket's torque, from the hull's moment balance about each", k.word);
    TEXT(c, "           track's centre line, the track forces T/r acting on the centre lines");
    blank(c);
    HEAD(c, "Inputs");
    input(c, "r", rr, 1, "m", "vehicle.sprocket_radius");
    input(c, "B", B, 1, "m", "vehicle.tread");
    blank(c);
    if (s->turn.mode == TT_MODE_STRAIGHT) {
        HEAD(c, "Straight running: no turning moment");
        if (e1) motion_resistance(c, &k);
        STEP(c, "T", k.tr->T, "E1", "T_%s = r R_%s = %s m · %s N = %s N·m", k.j, k.j, vin(c, rr),
             v4(c, k.tr->motion_resistance), v4(c, k.tr->T));
        if (!e1) TEXT(c, "  %-10swithout motion resistance (E1 off) straight running needs no torque", "");
        return;
    }
    HEAD(c, "The resultants (20) of both tracks");
    STEP(c, "M_o", r->outer.M, "(20)", "M_o = M_T(o) + M_d(o) = %s N·m + %s N·m = %s N·m", v4(c, r->outer.MT),
         v4(c, r->outer.Md), v4(c, r->outer.M));
    STEP(c, "M_i", r->inner.M, "(20)", "M_i = M_T(i) + M_d(i) = %s N·m + %s N·m = %s N·m", v4(c, r->inner.MT),
         v4(c, r->inner.Md), v4(c, r->inner.M));
    blank(c);
    HEAD(c, "The torque");
    const double force = (r->outer.M + r->inner.M) / B;
    STEP(c, "turning_force", force, "(21)", "(M_o + M_i)/B = (%s N·m + %s N·m)/%s m = %s N", v4(c, r->outer.M),
         v4(c, r->inner.M), vin(c, B), v4(c, force));
    if (!e1) {
        STEP(c, "T", k.tr->T, inner ? "(22)" : "(21)", "T_%s = r (M_o + M_i)/B = %s m · %s N = %s N·m", k.j, vin(c, rr),
             v4(c, force), v4(c, k.tr->T));
        TEXT(c, "  %-10swithout motion resistance the paper's model has T_o = T_i;", "");
        TEXT(c, "  %-10sT_i %s", "", s->turn.mode == TT_MODE_BRAKE ? "brakes the locked inner sprocket"
                                     : r->inner.ground_speed >= 0.0 ? "brakes the inner sprocket (the inner track "
                                                                      "skids forward)"
                                                                    : "drives the inner track backwards");
        return;
    }
    motion_resistance(c, &k);
    /* the inner track's force points backwards: braking a track that moves
     * forward, which its resistance helps; driving one that moves back */
    const bool minus = inner && r->inner.ground_speed >= 0.0;
    STEP(c, "T", k.tr->T, "E1", "T_%s = r ((M_o + M_i)/B %s R_%s) = %s m · (%s N %s %s N) = %s N·m", k.j, minus ? "−" : "+",
         k.j, vin(c, rr), v4(c, force), minus ? "−" : "+", v4(c, k.tr->motion_resistance), v4(c, k.tr->T));
    TEXT(c, "  %-10sE1 (docs/extensions.md): %s", "", minus ? "the resistance helps to brake the inner track"
                                                            : "the track also overcomes its motion resistance");
    if (minus && k.tr->T < 0.0)
        TEXT(c, "  %-10sT_i < 0: the resistance is more than the turn needs to brake the inner track, so its "
                "sprocket drives it forward", "");
}

static void page_gap(ex_ctx *c, bool inner)
{
    const ex_track k = track_of(c, inner);
    const double rr = c->s->vehicle.sprocket_radius;
    TEXT(c, "E5  gap = |F_y| − T/r: how far the imposed slips are from a steady turn");
    TEXT(c, "    (the shear thrust the slips give, against the force the moment balance needs)");
    blank(c);
    STEP(c, "F_y", k.tr->Fy, "E5", "F_y = %s N  (%s Fy_%s)", v4(c, k.tr->Fy), c->command, k.word);
    STEP(c, "T", k.tr->T, "(21)-(22)", "T_%s = %s N·m  (%s T_%s)", k.j, v4(c, k.tr->T), c->command, k.word);
    STEP(c, "T/r", k.tr->force_from_torque, "", "T/r = %s N·m / %s m = %s N", v4(c, k.tr->T), vin(c, rr),
         v4(c, k.tr->force_from_torque));
    STEP(c, "gap", k.tr->gap, "E5", "gap = |F_y| − T/r = %s N − %s N = %s N", v4(c, fabs(k.tr->Fy)),
         v4(c, k.tr->force_from_torque), v4(c, k.tr->gap));
    if (k.tr->force_from_torque != 0.0)
        STEP(c, "gap_rel", k.tr->gap_relative, "E5", "gap/(T/r) = %s N / %s N = %s", v4(c, k.tr->gap),
             v4(c, k.tr->force_from_torque), v4(c, k.tr->gap_relative));
    TEXT(c, "  %-10smodel.kinematics = predicted (E4) finds the slips that close the gap", "");
}

static void rel_track(ex_ctx *c, const ex_track *k)
{
    const tt_patch_result *p = &k->tr->patch;
    double tl = 0, tg = 0;
    tt_shear_strength(c->s, k->tr->pressure, k->tr->slip, &tl, &tg);
    const double tmax = fmax(fabs(tl), fabs(tg));
    const double F = (tmax > 0 ? tmax : 1.0) * c->s->vehicle.track_width * c->s->vehicle.track_length;
    const double FL = F * c->s->vehicle.track_length / 4;
    HEAD(c, "The %s track", k->word);
    STEP(c, "rel_Fx", p->err_Fx / fmax(fabs(p->Fx), F), "", "F_x: %s N / max(|F_x|, τ_max b L) = %s", v2(c, p->err_Fx),
         v2(c, p->err_Fx / fmax(fabs(p->Fx), F)));
    STEP(c, "rel_Fy", p->err_Fy / fmax(fabs(p->Fy), 0.1 * F), "", "F_y: %s N / max(|F_y|, 10 %% of τ_max b L) = %s",
         v2(c, p->err_Fy), v2(c, p->err_Fy / fmax(fabs(p->Fy), 0.1 * F)));
    STEP(c, "rel_MT", p->err_MT / fmax(fabs(p->MT), 0.01 * FL), "", "M_T: %s N·m / max(|M_T|, 1 %% of τ_max b L²/4) = %s",
         v2(c, p->err_MT), v2(c, p->err_MT / fmax(fabs(p->MT), 0.01 * FL)));
    STEP(c, "rel_Mlong", p->err_Mlong / fmax(fabs(p->Mlong), FL), "",
         "longitudinal moment (E4): %s N·m / max(|M|, τ_max b L²/4) = %s", v2(c, p->err_Mlong),
         v2(c, p->err_Mlong / fmax(fabs(p->Mlong), FL)));
    STEP(c, k->inner ? "rel_inner" : "rel_outer", p->rel_error, "", "worst of the four = %s", v2(c, p->rel_error));
}

static void page_rel_error(ex_ctx *c)
{
    TEXT(c, "rel_error: the worst estimated relative error of the patch integrals (§8)");
    TEXT(c, "  each integral stops when err ≤ tol · max(|I|, floor); the ratios:");
    blank(c);
    ex_track o = track_of(c, false), i = track_of(c, true);
    rel_track(c, &o);
    blank(c);
    rel_track(c, &i);
    blank(c);
    STEP(c, "rel_error", c->r->max_relative_error, "", "rel_error = max(outer, inner) = %s  (model.tolerance %s)",
         v2(c, c->r->max_relative_error), v2(c, c->s->model.tolerance));
}

static void page_e4(ex_ctx *c, const char *name)
{
    const tt_result *r = c->r;
    const double rr = c->s->vehicle.sprocket_radius;
    if (!strcmp(name, "offset_s0")) {
        TEXT(c, "E4  s_0: the fore-aft offset of the turning centre O (+ ahead of the vehicle centre C),");
        TEXT(c, "    one of the three unknowns of the balances (E4.1)-(E4.3) (docs/extensions.md)");
        blank(c);
        kinematics(c);
        STEP(c, "s_0", r->offset_s0, "E4", "s_0 = %s m  (relative residual %s)", v4(c, r->offset_s0), v2(c, r->residual));
        return;
    }
    if (!strncmp(name, "T_eq", 4)) {
        const ex_track k = track_of(c, !strcmp(name, "T_eq_inner"));
        TEXT(c, "E4  T_eq = r |F_y|: the torque the %s track's own shear thrust gives in the predicted", k.word);
        TEXT(c, "    steady turn (the equilibrium torque)");
        blank(c);
        kinematics(c);
        blank(c);
        STEP(c, "F_y", k.tr->Fy, "E5", "F_y = %s N  (%s Fy_%s)", v4(c, k.tr->Fy), c->command, k.word);
        STEP(c, "T_eq", k.tr->torque_from_shear, "E4", "T_eq = r |F_y| = %s m · %s N = %s N·m", vin(c, rr),
             v4(c, fabs(k.tr->Fy)), v4(c, k.tr->torque_from_shear));
        return;
    }
    TEXT(c, "E4  the %s predicted from the steady-state equilibrium (E4.1)-(E4.3)",
         !strcmp(name, "slip_outer") ? "outer track's slip" : "inner track's skid (or slip)");
    blank(c);
    kinematics(c);
}

/* ---- the table of pages ------------------------------------------------------- */

typedef enum {
    P_RADIUS, P_YAW, P_MT, P_MD, P_M, P_T, P_FX, P_FY, P_GAP, P_REL, P_E4
} ex_page_kind;

typedef struct {
    const char *name;
    ex_page_kind kind;
    bool inner;
    const char *what;
} ex_entry;

static const ex_entry ex_entries[] = {
    { "turning_radius", P_RADIUS, false, "turning radius R_s of the vehicle centre (16)" },
    { "yaw_rate",       P_YAW,    false, "yaw rate ω_s (17)" },
    { "MT_outer",       P_MT,     false, "moment of lateral shear resistance M_T of the outer track (9)" },
    { "MT_inner",       P_MT,     true,  "moment of lateral shear resistance M_T of the inner track (9)" },
    { "Md_outer",       P_MD,     false, "bulldozing moment M_d of the outer track (18)-(19)" },
    { "Md_inner",       P_MD,     true,  "bulldozing moment M_d of the inner track (18)-(19)" },
    { "M_outer",        P_M,      false, "turning resistance M = M_T + M_d of the outer track (20)" },
    { "M_inner",        P_M,      true,  "turning resistance M = M_T + M_d of the inner track (20)" },
    { "T_outer",        P_T,      false, "sprocket torque T of the outer track (21)-(22)" },
    { "T_inner",        P_T,      true,  "sprocket torque T of the inner track (21)-(22)" },
    { "Fx_outer",       P_FX,     false, "lateral shear force F_x of the outer track (9)" },
    { "Fx_inner",       P_FX,     true,  "lateral shear force F_x of the inner track (9)" },
    { "Fy_outer",       P_FY,     false, "longitudinal shear force F_y of the outer track (E5)" },
    { "Fy_inner",       P_FY,     true,  "longitudinal shear force F_y of the inner track (E5)" },
    { "gap_outer",      P_GAP,    false, "consistency gap |F_y| − T/r of the outer track (E5)" },
    { "gap_inner",      P_GAP,    true,  "consistency gap |F_y| − T/r of the inner track (E5)" },
    { "rel_error",      P_REL,    false, "worst estimated relative error of the integrals" },
    { "slip_outer",     P_E4,     false, "predicted slip σ_o of the outer track (E4)" },
    { "skid_inner",     P_E4,     true,  "predicted skid σ_i of the inner track (E4)" },
    { "offset_s0",      P_E4,     false, "predicted offset s_0 of the turning centre (E4)" },
    { "T_eq_outer",     P_E4,     false, "equilibrium torque r |F_y| of the outer track (E4)" },
    { "T_eq_inner",     P_E4,     true,  "equilibrium torque r |F_y| of the inner track (E4)" },
};
#define EX_N (sizeof ex_entries / sizeof ex_entries[0])

const char *const *explain_names(size_t *count)
{
    size_t n = 0;
    const char *const *cols = batch_result_columns(&n);
    *count = n;
    return cols;
}

static const ex_entry *entry(const char *name)
{
    for (size_t i = 0; i < EX_N; i++)
        if (strcasecmp(ex_entries[i].name, name) == 0) return &ex_entries[i];
    return NULL;
}

const char *explain_find(const char *name)
{
    const ex_entry *e = name ? entry(name) : NULL;
    return e ? e->name : NULL;
}

/* No numbers: say why. */
static void page_no_result(ex_ctx *c)
{
    const tt_result *r = c->r;
    if (r && r->status == TT_ERR_NO_SOLUTION) {
        HEAD(c, "The vehicle cannot turn here:");
        TEXT(c, "  %s", r->message[0] ? r->message : "no steady turn exists");
        blank(c);
        TEXT(c, "  predicted kinematics (E4) found no steady turn, so there is no number to derive;");
        TEXT(c, "  model.kinematics = imposed gives the paper's model at the form's slips");
        return;
    }
    tt_issue issues[6];
    size_t n = tt_scenario_validate(c->s, issues, 6);
    HEAD(c, "No results: nothing to derive");
    if (n == 0) {
        TEXT(c, "  the model could not be evaluated: %s",
             r && r->message[0] ? r->message : r ? tt_strerror(r->status) : "no result");
        return;
    }
    for (size_t i = 0; i < n && i < 6; i++) TEXT(c, "  %s", issues[i].message);
    if (n > 6) TEXT(c, "  and %zu more problems", n - 6);
}

tt_status explain_build(const tt_scenario *s, const tt_result *r, const char *name, const char *command,
                        explain_page *pg, char *err, size_t errlen)
{
    const ex_entry *e = name ? entry(name) : NULL;
    if (!e) {
        char names[512] = "";
        size_t used = 0;
        for (size_t i = 0; i < EX_N && used < sizeof names; i++)
            used += (size_t)snprintf(names + used, sizeof names - used, "%s%s", i ? " " : "", ex_entries[i].name);
        tt_errorf(err, errlen, "'%s' is not a result; explain one of: %s", name ? name : "", names);
        return TT_ERR_UNKNOWN_KEY;
    }
    ex_ctx c0;
    ex_ctx *c = &c0;
    memset(c, 0, sizeof *c);
    c->pg = pg;
    c->s = s;
    c->r = r;
    c->command = command;
    pg->n = 0;
    snprintf(pg->name, sizeof pg->name, "%s", e->name);
    snprintf(pg->title, sizeof pg->title, "%s — %s", e->name, e->what);
    bool have = r && (r->status == TT_OK || r->status == TT_ERR_ACCURACY);
    if (!have) {
        page_no_result(c);
        return TT_OK;
    }
    if (e->kind == P_E4 && !r->predicted) {
        tt_errorf(err, errlen, "%s is predicted only with model.kinematics = predicted (E4); with imposed "
                  "kinematics the slips are inputs (turn.slip_outer, turn.skid_inner)", e->name);
        return TT_ERR_UNSUPPORTED;
    }
    switch (e->kind) {
    case P_RADIUS: page_kinematics(c, true); break;
    case P_YAW:    page_kinematics(c, false); break;
    case P_MT:     integral_page(c, e->inner, INTEGRAL_MT); break;
    case P_FX:     integral_page(c, e->inner, INTEGRAL_FX); break;
    case P_FY:     integral_page(c, e->inner, INTEGRAL_FY); break;
    case P_MD:     page_bulldozing(c, e->inner); break;
    case P_M:      page_resultant(c, e->inner); break;
    case P_T:      page_torque(c, e->inner); break;
    case P_GAP:    page_gap(c, e->inner); break;
    case P_REL:    page_rel_error(c); break;
    case P_E4:     page_e4(c, e->name); break;
    }
    if (r->status == TT_ERR_ACCURACY) {
        blank(c);
        TEXT(c, "note: the integrals did not reach model.tolerance %s (reached %s)", v2(c, s->model.tolerance),
             v2(c, r->max_relative_error));
    }
    return TT_OK;
}

char *explain_text(const explain_page *pg, size_t *len)
{
    size_t cap = strlen(pg->title) + 2;
    for (size_t i = 0; i < pg->n; i++) cap += strlen(pg->line[i].text) + 1;
    char *out = malloc(cap + 1);
    if (!out) return NULL;
    size_t n = (size_t)snprintf(out, cap + 1, "%s\n", pg->title);
    for (size_t i = 0; i < pg->n; i++) {
        size_t l = strlen(pg->line[i].text);
        memcpy(out + n, pg->line[i].text, l);
        n += l;
        out[n++] = '\n';
    }
    out[n] = '\0';
    if (len) *len = n;
    return out;
}
