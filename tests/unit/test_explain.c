/* test_explain.c — the derivation pages of :explain and --explain
 * (tui/batch/explain.c) recomputed independently.
 *
 * For a set of scenarios (every turning mode, both directions, brake by
 * radius, predicted kinematics, Bekker and slip sinkage, motion
 * resistance, every shear law) and every result name, each line that
 * ends in a number is checked twice:
 *   - the number as printed (parsed back from the text, with its unit)
 *     equals the line's value to the digits shown;
 *   - the line's value equals what this test computes from the scenario
 *     alone: the closed forms (12)-(22), (18)-(19) written out here, and
 *     the patch integrals (9) from the slow GSL reference of
 *     tests/unit/reference.h (nothing shared with core/patch.c).
 * A step id the test does not know fails, so a new line in a page needs
 * its own independent check. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "batch_write.h"
#include "bekker.h"
#include "explain.h"
#include "model.h"
#include "reference.h"
#include "scenario.h"

/* ---- the printed number ------------------------------------------------------ */

static double unit_factor(const char *u)
{
    static const struct { const char *u; double f; } units[] = {
        { "", 1 }, { "m", 1 }, { "m/s", 1 }, { "rad/s", 1 }, { "rad", 1 }, { "kg", 1 }, { "N", 1 },
        { "N/m", 1 }, { "N·m", 1 }, { "kPa", 1e3 }, { "kN/m³", 1e3 }, { "kN/m^(n+1)", 1e3 },
        { "kN/m^(n+2)", 1e3 }, { "°", M_PI / 180.0 },
    };
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(units[i].u, u) == 0) return units[i].f;
    fail_msg("unknown unit '%s' on a step line", u);
    return NAN;
}

/* The number a step line ends with ("... = 922.3 N/m  (comment)"), in SI,
 * and the relative precision of its printed digits. */
static double printed_value(const char *text, double *precision)
{
    const char *eq = NULL;
    for (const char *p = strstr(text, " = "); p; p = strstr(p + 1, " = ")) eq = p;
    if (!eq) fail_msg("a step line without ' = ': %s", text);
    const char *num = eq + 3;
    char *end;
    double v = strtod(num, &end);
    if (end == num) fail_msg("no number after the last ' = ': %s", text);
    /* significant digits shown */
    int digits = 0;
    bool started = false;
    for (const char *p = num; p < end && *p != 'e' && *p != 'E'; p++) {
        if (*p >= '1' && *p <= '9') started = true;
        if (*p >= '0' && *p <= '9' && started) digits++;
    }
    *precision = digits > 0 ? 0.51 * pow(10.0, 1 - digits) : 1.0;
    char unit[32] = "";
    if (strncmp(end, "°", strlen("°")) == 0) {
        snprintf(unit, sizeof unit, "°");
    } else if (end[0] == ' ' && end[1] && end[1] != ' ' && end[1] != '(') {
        size_t n = strcspn(end + 1, " ");
        snprintf(unit, sizeof unit, "%.*s", (int)n, end + 1);
    }
    return v * unit_factor(unit);
}

/* ---- scenarios ------------------------------------------------------------------- */

typedef struct {
    const char *name;
    const char *sets[6];
} case_def;

static const case_def cases[] = {
    { "default brake turn", { NULL } },
    { "pivot", { "turn.mode=pivot", NULL } },
    { "general", { "turn.mode=general", NULL } },
    { "general, inner driven backwards", { "turn.mode=general", "turn.sprocket_speed_inner=-1.5", "turn.skid_inner=0.3", NULL } },
    { "right brake turn", { "turn.direction=right", NULL } },
    { "brake by radius", { "turn.brake_by=radius", "turn.radius=2m", NULL } },
    { "predicted (E4)", { "model.kinematics=predicted", NULL } },
    { "predicted pivot (E4)", { "model.kinematics=predicted", "turn.mode=pivot", NULL } },
    { "Bekker sinkage with slip sinkage (E2, E3)", { "model.sinkage_source=bekker", "soil.sinkage_exponent_slip=0.3", NULL } },
    { "motion resistance (E1)", { "model.motion_resistance=on", "model.running_gear_coefficient=0.04", NULL } },
    { "motion resistance in a pivot turn (E1)", { "model.motion_resistance=on", "turn.mode=pivot", NULL } },
    { "inner sinkage of its own", { "turn.sinkage_inner=5cm", "turn.slip_outer=0.3", NULL } },
    { "Wong's law (5)", { "model.shear_law=wong", NULL } },
    { "Coulomb law", { "model.shear_law=coulomb", NULL } },
    { "Kitano-Jyozaki law (1)", { "model.shear_law=kitano-jyozaki", NULL } },
    { "straight running", { "turn.mode=straight", "turn.slip_outer=0.2", NULL } },
};

typedef struct {
    tt_scenario s;
    tt_result r;
    /* independent values */
    double U[2], V[2], w, Rs, s0;   /* [0] outer, [1] inner */
    double p, W;
    double tau[2], tau_long[2];      /* per track (Kitano's longitudinal one depends on slip) */
    double z[2], Fp[2], Md[2];
    double ref[2][3];                /* reference Fx, Fy, MT */
    double Rres[2];                  /* E1 motion resistance */
    bool have_ref;
} indep;

static void set_all(tt_scenario *s, const char *const *sets)
{
    for (size_t i = 0; sets[i]; i++) {
        char key[64], err[256];
        const char *eq = strchr(sets[i], '=');
        snprintf(key, sizeof key, "%.*s", (int)(eq - sets[i]), sets[i]);
        const tt_param *p = tt_param_find(key);
        assert_non_null(p);
        if (tt_param_assign(s, p, eq + 1, err, sizeof err) != TT_OK) fail_msg("%s: %s", sets[i], err);
    }
}

/* The kinematics (12)-(17) written out for each mode. */
static void kinematics(indep *t)
{
    const tt_scenario *s = &t->s;
    const tt_turn *tu = &s->turn;
    const double r = s->vehicle.sprocket_radius, B = s->vehicle.tread;
    const double Uo = r * tu->sprocket_speed_outer;
    if (s->model.kinematics == TT_KIN_PREDICTED) {   /* the equilibrium's speeds, not re-solved here */
        t->U[0] = Uo;
        t->V[0] = t->r.outer.ground_speed;
        t->U[1] = tu->mode == TT_MODE_BRAKE ? 0.0 : tu->mode == TT_MODE_PIVOT ? -Uo : r * tu->sprocket_speed_inner;
        t->V[1] = t->r.inner.ground_speed;
        t->s0 = t->r.offset_s0;
    } else {
        const double Vo = Uo * (1.0 - tu->slip_outer);
        double Ui = 0, Vi = 0;
        switch (tu->mode) {
        case TT_MODE_BRAKE:
            Vi = tu->brake_by == TT_BRAKE_BY_RADIUS ? Vo * (2 * tu->radius - B) / (2 * tu->radius + B)
                                                    : tu->inner_ground_speed;
            break;
        case TT_MODE_PIVOT: Ui = -Uo; Vi = Ui * (1.0 - tu->slip_outer); break;
        case TT_MODE_GENERAL:
            Ui = r * tu->sprocket_speed_inner;
            Vi = Ui >= 0 ? Ui / (1.0 - tu->skid_inner) : Ui * (1.0 - tu->skid_inner);
            break;
        default: Ui = Uo; Vi = Vo; break;
        }
        t->U[0] = Uo; t->V[0] = Vo; t->U[1] = Ui; t->V[1] = Vi;
        t->s0 = 0.0;
    }
    const double sign = tu->direction == TT_DIR_RIGHT ? -1.0 : 1.0;
    t->w = t->V[0] == t->V[1] ? 0.0 : sign * (t->V[0] - t->V[1]) / B;
    t->Rs = t->V[0] == t->V[1] ? 0.0 : 0.5 * B * (t->V[0] + t->V[1]) / (t->V[0] - t->V[1]);
}

static double inner_slip_of(const indep *t)
{
    if (t->s.model.kinematics != TT_KIN_PREDICTED) {
        int m = t->s.turn.mode;
        return m == TT_MODE_BRAKE ? 1.0 : m == TT_MODE_GENERAL ? t->s.turn.skid_inner : t->s.turn.slip_outer;
    }
    const double U = t->U[1], V = t->V[1];
    if (t->s.turn.mode == TT_MODE_BRAKE || U == 0.0) return 1.0;
    return U < 0.0 ? 1.0 - V / U : 1.0 - U / V;
}

static double slip_of(const indep *t, int k)
{
    return k == 0 ? 1.0 - t->V[0] / t->U[0] : inner_slip_of(t);
}

static void compute(indep *t)
{
    const tt_scenario *s = &t->s;
    const tt_soil *so = &s->soil;
    const double b = s->vehicle.track_width, L = s->vehicle.track_length;
    kinematics(t);
    t->W = s->vehicle.mass * 9.80665 / 2.0;
    t->p = t->W / (b * L);
    for (int k = 0; k < 2; k++) {
        const double sl = slip_of(t, k);
        switch (s->model.shear_law) {
        case TT_LAW_WONG_MU: case TT_LAW_COULOMB:
            t->tau[k] = t->tau_long[k] = t->p * so->friction_coefficient; break;
        case TT_LAW_KITANO_JYOZAKI:
            t->tau[k] = 0.44 * t->p;
            t->tau_long[k] = 0.44 * t->p * (1.0 - exp(-20.0 * sl));
            break;
        default: t->tau[k] = t->tau_long[k] = so->cohesion + t->p * tan(so->friction_angle); break;
        }
        if (s->model.sinkage_source == TT_SINKAGE_BEKKER) {
            double a = fabs(sl);
            if (a > 1) a = 1;
            const double n = so->sinkage_exponent + so->sinkage_exponent_slip * a;
            t->z[k] = pow(t->p / (so->k_c / b + so->k_phi), 1.0 / n);
        } else {
            t->z[k] = k == 1 && s->turn.sinkage_inner_given ? s->turn.sinkage_inner : s->turn.sinkage;
        }
        const double tq = tan(M_PI / 4 + so->friction_angle / 2), nphi = tq * tq;
        t->Fp[k] = 0.5 * so->unit_weight * t->z[k] * t->z[k] * nphi + 2 * so->cohesion * t->z[k] * sqrt(nphi);
        /* (19): no bulldozing moment when nothing turns (straight running) */
        t->Md[k] = s->turn.mode == TT_MODE_STRAIGHT ? 0.0 : t->Fp[k] * L * L / 4;
        t->Rres[0] = t->Rres[1] = 0.0;
    }
    if (s->model.motion_resistance)
        for (int k = 0; k < 2; k++) {
            double a = fabs(slip_of(t, k));
            if (a > 1) a = 1;
            const double n = so->sinkage_exponent + so->sinkage_exponent_slip * a;
            const double kk = so->k_c / b + so->k_phi;
            t->Rres[k] = b * kk * pow(t->z[k], n + 1) / (n + 1) + s->model.running_gear_coefficient * t->W;
        }
    t->have_ref = t->w != 0.0;
    for (int k = 0; k < 2 && t->have_ref; k++) {
        tt_patch_input in = { .length = L, .width = b, .belt_speed = t->U[k], .ground_speed = t->V[k],
                              .yaw_rate = t->w, .offset = t->s0, .shear_law = s->model.shear_law,
                              .tau_max = t->tau[k], .tau_max_long = t->tau_long[k],
                              .shear_modulus = so->shear_modulus, .tolerance = 1e-10 };
        reference_patch(&in, t->ref[k]);
    }
}

/* M_o, M_i and the torques from the reference integrals (20)-(22), E1. */
static double M_of(const indep *t, int k) { return t->ref[k][2] + t->Md[k]; }
static double turning_force(const indep *t) { return (M_of(t, 0) + M_of(t, 1)) / t->s.vehicle.tread; }
static double T_of(const indep *t, int k)
{
    const double r = t->s.vehicle.sprocket_radius;
    if (t->s.turn.mode == TT_MODE_STRAIGHT) return r * t->Rres[k];
    const double minus = k == 1 && t->s.turn.mode == TT_MODE_BRAKE ? -1.0 : 1.0;
    return r * (turning_force(t) + minus * t->Rres[k]);
}

/* The four ratios of rel_error's page, per track in page order. */
static double rel_ratio(const indep *t, int j, const char *id)
{
    const tt_track_result *q = j ? &t->r.inner : &t->r.outer;
    const double tj = fmax(fabs(t->tau[j]), fabs(t->tau_long[j]));
    const double Fj = tj * t->s.vehicle.track_width * t->s.vehicle.track_length;
    const double FLj = Fj * t->s.vehicle.track_length / 4;
    if (!strcmp(id, "rel_Fx")) return q->patch.err_Fx / fmax(fabs(q->patch.Fx), Fj);
    if (!strcmp(id, "rel_Fy")) return q->patch.err_Fy / fmax(fabs(q->patch.Fy), 0.1 * Fj);
    if (!strcmp(id, "rel_MT")) return q->patch.err_MT / fmax(fabs(q->patch.MT), 0.01 * FLj);
    return q->patch.err_Mlong / fmax(fabs(q->patch.Mlong), FLj);
}

/* ---- what each step must be ------------------------------------------------------ */

typedef enum { EXACT, INTEGRAL, CORE } how;   /* closed form, from the reference, the core's own */

static double expect(const indep *t, const char *page, const char *id, how *h)
{
    const tt_scenario *s = &t->s;
    const tt_result *r = &t->r;
    const int k = strstr(page, "_inner") || !strcmp(page, "skid_inner") ? 1 : 0;
    const tt_track_result *tr = k ? &r->inner : &r->outer;
    const double b = s->vehicle.track_width, L = s->vehicle.track_length, rr = s->vehicle.sprocket_radius;
    const bool mt = !strncmp(page, "MT_", 3), fx = !strncmp(page, "Fx_", 3);
    *h = EXACT;
    const tt_param *p = tt_param_find(id);
    if (p) {
        if (!strcmp(id, "turn.sinkage") || !strcmp(id, "turn.sinkage_inner")) return t->z[k];
        return tt_param_get(s, p);
    }
    if (!strcmp(id, "phi")) return s->soil.friction_angle;
    if (!strcmp(id, "U_o")) return t->U[0];
    if (!strcmp(id, "V_o")) return t->V[0];
    if (!strcmp(id, "U_i")) return t->U[1];
    if (!strcmp(id, "V_i")) return t->V[1];
    if (!strcmp(id, "sigma_o")) return slip_of(t, 0);
    if (!strcmp(id, "sigma_i")) return slip_of(t, 1);
    if (!strcmp(id, "omega_s")) return t->w;
    if (!strcmp(id, "R_s")) return t->Rs;
    if (!strcmp(id, "U")) return t->U[k];
    if (!strcmp(id, "V")) return t->V[k];
    if (!strcmp(id, "s_0")) return t->s0;
    if (!strcmp(id, "W_j")) return t->W;
    if (!strcmp(id, "p")) return t->p;
    if (!strcmp(id, "tau_max")) return t->tau[k];
    if (!strcmp(id, "tau_long")) return t->tau_long[k];
    if (!strcmp(id, "X_c")) return t->V[k] / t->w;
    if (!strcmp(id, "x_pole")) return (t->U[k] - t->V[k]) / t->w;
    const double ye = (t->U[k] > 0 ? 0.5 : -0.5) * L;
    const double hh = t->w * (ye - t->s0) / t->U[k];
    if (!strcmp(id, "y_j0")) return 2 * t->s0 - ye;
    if (!strcmp(id, "h")) return hh;
    if (!strcmp(id, "x_j0")) return (t->U[k] * hh / tan(hh) - t->V[k]) / t->w;
    /* bulldozing and sinkage */
    const tt_soil *so = &s->soil;
    const double tq = tan(M_PI / 4 + so->friction_angle / 2), nphi = tq * tq;
    if (!strcmp(id, "N_phi")) return nphi;
    if (!strcmp(id, "F_p.gamma")) return 0.5 * so->unit_weight * t->z[k] * t->z[k] * nphi;
    if (!strcmp(id, "F_p.c")) return 2 * so->cohesion * t->z[k] * sqrt(nphi);
    if (!strcmp(id, "F_p")) return t->Fp[k];
    if (!strcmp(id, "M_d")) return t->Md[k];
    if (!strcmp(id, "k_bekker")) return so->k_c / b + so->k_phi;
    if (!strcmp(id, "n")) {
        double a = fabs(slip_of(t, k));
        return so->sinkage_exponent + so->sinkage_exponent_slip * (a > 1 ? 1 : a);
    }
    if (!strcmp(id, "Z_0")) return t->z[k];
    if (!strcmp(id, "R")) return t->Rres[k];
    if (!strcmp(id, "R_c")) return t->Rres[k] - s->model.running_gear_coefficient * t->W;
    /* the bounds of the integrals */
    const double tl = t->tau[k], tg = t->tau_long[k];
    if (!strcmp(id, "bound")) return mt ? fabs(tl) * b * L * L / 4 : fx ? fabs(tl) * b * L : fabs(tg) * b * L;
    /* from the integrals */
    *h = INTEGRAL;
    if (!strcmp(id, "result")) return mt ? t->ref[k][2] : fx ? t->ref[k][0] : t->ref[k][1];
    if (!strcmp(id, "ratio")) return t->ref[k][2] / (fabs(tl) * b * L * L / 4);
    if (!strcmp(id, "M_T")) return t->ref[k][2];
    if (!strcmp(id, "M")) return M_of(t, k);
    if (!strcmp(id, "M_o")) return M_of(t, 0);
    if (!strcmp(id, "M_i")) return M_of(t, 1);
    if (!strcmp(id, "turning_force")) return turning_force(t);
    if (!strcmp(id, "T")) return T_of(t, k);
    if (!strcmp(id, "F_y")) return t->ref[k][1];
    if (!strcmp(id, "T/r")) return T_of(t, k) / rr;
    if (!strcmp(id, "gap")) return fabs(t->ref[k][1]) - T_of(t, k) / rr;
    if (!strcmp(id, "gap_rel")) return (fabs(t->ref[k][1]) - T_of(t, k) / rr) / (T_of(t, k) / rr);
    if (!strcmp(id, "T_eq")) return rr * fabs(t->ref[k][1]);
    /* the numerics: the core's error estimates, and the measure the tolerance is met in */
    *h = CORE;
    const double tmax = fmax(fabs(t->tau[k]), fabs(t->tau_long[k]));
    const double F = tmax * b * L, FL = F * L / 4;
    if (!strcmp(id, "err")) return mt ? tr->err_MT : fx ? tr->err_Fx : tr->err_Fy;
    if (!strcmp(id, "rel")) {
        if (mt) return tr->err_MT / fmax(fabs(tr->MT), 0.01 * FL);
        if (fx) return tr->err_Fx / fmax(fabs(tr->Fx), F);
        return tr->err_Fy / fmax(fabs(tr->Fy), 0.1 * F);
    }
    for (int j = 0; j < 2; j++)   /* rel_error's page: the worst of each track's four ratios */
        if (!strcmp(id, j ? "rel_inner" : "rel_outer"))
            return fmax(fmax(rel_ratio(t, j, "rel_Fx"), rel_ratio(t, j, "rel_Fy")),
                        fmax(rel_ratio(t, j, "rel_MT"), rel_ratio(t, j, "rel_Mlong")));
    if (!strcmp(id, "rel_error")) return r->max_relative_error;
    fail_msg("page %s: step id '%s' has no independent check in this test", page, id);
    return NAN;
}

/* ---- the check ------------------------------------------------------------------- */

static size_t steps_checked, integral_steps;

static void check_page(const indep *t, const char *name, const explain_page *pg, const char *case_name)
{
    int rel_track = 0;   /* rel_error's page: the ratio lines come per track */
    for (size_t i = 0; i < pg->n; i++) {
        const explain_line *l = &pg->line[i];
        assert_true(strlen(l->text) < EXPLAIN_LINE_MAX - 1);   /* never cut */
        if (l->kind != EXPLAIN_STEP) continue;
        double prec;
        const double shown = printed_value(l->text, &prec);
        /* what is printed is the value, to the digits printed */
        if (!(fabs(shown - l->value) <= prec * fabs(l->value) + 1e-300))
            fail_msg("%s, %s: '%s' prints %.17g for %.17g", case_name, name, l->text, shown, l->value);
        how h;
        double want;
        if (!strncmp(l->id, "rel_", 4) && strcmp(l->id, "rel_outer") && strcmp(l->id, "rel_inner") &&
            strcmp(l->id, "rel_error")) {
            want = rel_ratio(t, rel_track, l->id);
            h = CORE;
            if (!strcmp(l->id, "rel_Mlong")) rel_track++;
        } else {
            want = expect(t, name, l->id, &h);
        }
        double tol;
        if (h == INTEGRAL) {
            if (!t->have_ref) continue;   /* straight running: checked in closed form below */
            /* the documented accuracy of the fast path against the reference */
            const int k = strstr(name, "_inner") ? 1 : 0;
            const double scale = fmax(t->tau[k], t->tau_long[k]) * t->s.vehicle.track_width * t->s.vehicle.track_length;
            /* (patch.h: floors of 10 % of tau b L for F_y, 100 % for F_x) */
            const double force_floor = !strncmp(name, "Fx_", 3) ? 1.0 : 0.1;
            const double floor_ = strstr(l->id, "M") || !strcmp(l->id, "T") || !strcmp(l->id, "T_eq") ||
                                  !strcmp(l->id, "turning_force") || !strcmp(l->id, "ratio")
                                      ? 1e-6 * fabs(want) : 1e-6 * scale * force_floor;
            tol = 3e-6 * fabs(want) + floor_;
            integral_steps++;
        } else {
            tol = 1e-10 * fabs(want) + 1e-13;
        }
        if (!(fabs(l->value - want) <= tol))
            fail_msg("%s, %s: step %s '%s': value %.12g, independent %.12g", case_name, name, l->id, l->text,
                     l->value, want);
        steps_checked++;
    }
}

static void test_every_page_recomputed(void **state)
{
    (void)state;
    static indep t;
    static explain_page pg;
    size_t nn = 0;
    const char *const *names = explain_names(&nn);
    assert_true(nn >= 22);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        memset(&t, 0, sizeof t);
        tt_scenario_default(&t.s);
        set_all(&t.s, cases[c].sets);
        tt_status st = tt_evaluate(&t.s, &t.r);
        if (st != TT_OK && st != TT_ERR_ACCURACY) fail_msg("%s: %s", cases[c].name, tt_strerror(st));
        compute(&t);
        for (size_t i = 0; i < nn; i++) {
            char err[600];
            st = explain_build(&t.s, &t.r, names[i], "--explain", &pg, err, sizeof err);
            bool e4 = i >= nn - 5;
            if (e4 && !t.r.predicted) {
                assert_int_equal(st, TT_ERR_UNSUPPORTED);
                assert_non_null(strstr(err, "predicted"));
                continue;
            }
            if (st != TT_OK) fail_msg("%s, %s: %s", cases[c].name, names[i], err);
            assert_string_equal(pg.name, names[i]);
            assert_true(pg.n > 3);
            check_page(&t, names[i], &pg, cases[c].name);
        }
        if (!t.have_ref) {
            /* straight running: no yaw, so M_T = F_x = 0, and the thrust of
             * Janosi-Hanamoto in closed form (docs/model.md §9 check (c)) */
            assert_true(fabs(t.r.outer.MT) <= 1e-6 * t.tau[0] * t.s.vehicle.track_width * 2);
            const double U = t.U[0], V = t.V[0], K = t.s.soil.shear_modulus, L = t.s.vehicle.track_length;
            const double Fy = t.tau[0] * t.s.vehicle.track_width *
                              (L - U * K / (U - V) * (1 - exp(-(U - V) * L / (U * K))));
            assert_true(fabs(t.r.outer.Fy - Fy) <= 2e-6 * Fy);
        }
    }
    print_message("explain: %zu steps recomputed independently (%zu from the reference integrals)\n",
                  steps_checked, integral_steps);
    assert_true(integral_steps > 100);
}

/* The lines the teacher reads, as the issue gives them, for the default. */
static void test_default_text(void **state)
{
    (void)state;
    static explain_page pg;
    tt_scenario s;
    tt_result r;
    tt_scenario_default(&s);
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    char err[256];
    assert_int_equal(explain_build(&s, &r, "Md_outer", "--explain", &pg, err, sizeof err), TT_OK);
    size_t len;
    char *text = explain_text(&pg, &len);
    assert_non_null(text);
    assert_non_null(strstr(text, "N_φ = tan²(45° + φ/2) = tan²(51.5°) = 1.580"));
    assert_non_null(strstr(text, "½ γ_s Z_0² N_φ = ½ · 17.71 kN/m³ · (0.08 m)² · 1.580 = "));
    assert_non_null(strstr(text, "M_d = F_p L²/4 = 922.3 N/m · (1.5 m)²/4 = 518.8 N·m"));
    free(text);
    assert_int_equal(explain_build(&s, &r, "mt_OUTER", "--explain", &pg, err, sizeof err), TT_OK);   /* any case */
    assert_string_equal(pg.name, "MT_outer");
    text = explain_text(&pg, &len);
    assert_non_null(strstr(text, "τ_max = c + p tan φ = 4.14 kPa + 24.70 kPa · tan 13° = 9.842 kPa"));
    assert_non_null(strstr(text, "R_s = (B/2)(V_o + V_i)/(V_o − V_i)"));
    assert_non_null(strstr(text, "outside the patch"));
    char work[64];
    snprintf(work, sizeof work, "%zu integrand evaluations", r.outer.evaluations);
    assert_non_null(strstr(text, work));
    snprintf(work, sizeof work, "%zu cells", r.outer.patch.cells);
    assert_non_null(strstr(text, work));
    free(text);
    /* the inner track of the default turn has the pole inside its patch */
    assert_int_equal(explain_build(&s, &r, "MT_inner", "--explain", &pg, err, sizeof err), TT_OK);
    text = explain_text(&pg, &len);
    assert_non_null(strstr(text, "inside the patch"));
    assert_non_null(strstr(text, "locked sprocket"));
    assert_non_null(strstr(text, "in closed form"));   /* a locked belt: no cubature */
    free(text);
}

static void test_no_result_and_errors(void **state)
{
    (void)state;
    static explain_page pg;
    tt_scenario s;
    tt_scenario_default(&s);
    char err[600];
    /* an unknown name lists the names */
    assert_int_equal(explain_build(&s, NULL, "MT_middle", "--explain", &pg, err, sizeof err), TT_ERR_UNKNOWN_KEY);
    assert_non_null(strstr(err, "MT_middle"));
    assert_non_null(strstr(err, "turning_radius"));
    assert_non_null(strstr(err, "T_eq_inner"));
    assert_null(explain_find("MT_middle"));
    assert_string_equal(explain_find("t_outer"), "T_outer");
    /* an invalid scenario: the page says why */
    s.soil.cohesion = -1;
    assert_int_equal(explain_build(&s, NULL, "T_outer", "--explain", &pg, err, sizeof err), TT_OK);
    char *text = explain_text(&pg, NULL);
    assert_non_null(strstr(text, "No results"));
    assert_non_null(strstr(text, "soil.cohesion"));
    free(text);
    /* no steady turn (E4) */
    tt_scenario_default(&s);
    s.model.kinematics = TT_KIN_PREDICTED;
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.9;
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_ERR_NO_SOLUTION);
    assert_int_equal(explain_build(&s, &r, "MT_outer", "--explain", &pg, err, sizeof err), TT_OK);
    text = explain_text(&pg, NULL);
    assert_non_null(strstr(text, "cannot turn here"));
    assert_non_null(strstr(text, r.message));
    free(text);
}

/* Every name is a CSV column and has a page (the list is batch_write's). */
static void test_names_are_columns(void **state)
{
    (void)state;
    size_t n = 0, nc = 0;
    const char *const *names = explain_names(&n);
    const char *const *cols = batch_result_columns(&nc);
    assert_int_equal(n, nc);
    for (size_t i = 0; i < n; i++) {
        assert_string_equal(names[i], cols[i]);
        assert_non_null(explain_find(names[i]));
    }
}

/* A step taken from another page names that page's command in the front
 * end that shows it: --explain in batch, :explain in the calculator. */
static void test_cross_reference_names_the_command(void **state)
{
    (void)state;
    static explain_page pg;
    tt_scenario s;
    tt_result r;
    tt_scenario_default(&s);
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    char err[256];
    static const struct { const char *page, *see; } refs[] = {
        { "gap_outer", "Fy_outer" }, { "gap_inner", "T_inner" }, { "M_outer", "MT_outer" }, { "M_inner", "Md_inner" },
    };
    for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++) {
        for (int front = 0; front < 2; front++) {
            const char *cmd = front ? ":explain" : "--explain", *other = front ? "--explain" : ":explain";
            assert_int_equal(explain_build(&s, &r, refs[i].page, cmd, &pg, err, sizeof err), TT_OK);
            size_t len;
            char *text = explain_text(&pg, &len);
            assert_non_null(text);
            char want[64], not[64];
            snprintf(want, sizeof want, "  (%s %s)\n", cmd, refs[i].see);
            snprintf(not, sizeof not, "(%s ", other);
            assert_non_null(strstr(text, want));
            assert_true(front || strstr(text, not) == NULL);   /* ":explain" is no part of "--explain" */
            if (front)
                assert_null(strstr(text, "--explain"));
            free(text);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_are_columns),
        cmocka_unit_test(test_default_text),
        cmocka_unit_test(test_cross_reference_names_the_command),
        cmocka_unit_test(test_no_result_and_errors),
        cmocka_unit_test(test_every_page_recomputed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
