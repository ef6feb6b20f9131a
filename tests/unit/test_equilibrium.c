/* test_equilibrium.c — extension E4 (predicted slip from the full steady
 * equilibrium): residuals recomputed independently from the patch
 * integrals, pivot symmetry, the narrow-track limit against the paper's
 * torque, mirror symmetry, continuity along sweeps, straight running
 * against the Janosi-Hanamoto closed form, the "cannot turn" case, and the
 * work budgets of every solve (budget.h), with GSL errors as statuses. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include <gsl/gsl_errno.h>

#include "bekker.h"
#include "bulldoze.h"
#include "equilibrium.h"
#include "fieldcheck.h"
#include "model.h"
#include "patch.h"
#include "shear.h"
#include "sweep.h"

static tt_scenario predicted(int mode)
{
    tt_scenario s;
    tt_scenario_default(&s);
    s.model.kinematics = TT_KIN_PREDICTED;
    s.turn.mode = mode;
    if (mode == TT_MODE_GENERAL) {
        s.turn.sprocket_speed_inner = 2.0;
        s.turn.skid_inner = 0.2;
    }
    return s;
}

static double pressure(const tt_scenario *s)
{
    return 0.5 * s->vehicle.mass * TT_GRAVITY / (s->vehicle.track_width * s->vehicle.track_length);
}

static void patch_at(const tt_scenario *s, const tt_track_kinematics *k, double w, double s0,
                     double slip, tt_patch_result *r)
{
    tt_patch_input in = {0};
    in.length = s->vehicle.track_length;
    in.width = s->vehicle.track_width;
    in.belt_speed = k->belt_speed;
    in.ground_speed = k->ground_speed;
    in.yaw_rate = w;
    in.offset = s0;
    in.shear_law = s->model.shear_law;
    tt_shear_strength(s, pressure(s), slip, &in.tau_max, &in.tau_max_long);
    in.shear_modulus = s->soil.shear_modulus;
    in.tolerance = 1e-11;
    tt_status st = tt_patch_integrate(&in, r);
    assert_true(st == TT_OK || st == TT_ERR_ACCURACY);
}

/* The three balances of docs/extensions.md (E4.1)-(E4.3) for a left turn
 * with given sinkage and no motion resistance, written out again here
 * from the patch integrals at the solver's answer: relative residuals. */
static void independent_residuals(const tt_scenario *s, const tt_equilibrium *eq, double res[3])
{
    const double w = eq->kin.yaw_rate, s0 = eq->offset_s0;
    const double B = s->vehicle.tread, L = s->vehicle.track_length, m = s->vehicle.mass;
    tt_patch_result o, i;
    patch_at(s, &eq->kin.outer, w, s0, eq->kin.outer.slip, &o);
    patch_at(s, &eq->kin.inner, w, s0, 1.0, &i);
    const double Fp = 2.0 * tt_bulldoze_force(s->soil.unit_weight, s->soil.cohesion,
                                              s->soil.friction_angle, s->turn.sinkage);
    const double cf = s->model.centrifugal ? 1.0 : 0.0;
    const double Vc = eq->kin.centre_speed;
    double f[3], mag[3];
    f[0] = o.Fx + i.Fx - 2.0 * s0 * Fp + cf * m * w * Vc;
    mag[0] = fabs(o.Fx) + fabs(i.Fx) + fabs(2.0 * s0 * Fp) + cf * m * w * Vc;
    f[1] = o.Fy + i.Fy - cf * m * w * w * s0;
    mag[1] = fabs(o.Fy) + fabs(i.Fy) + cf * m * w * w * fabs(s0);
    f[2] = 0.5 * B * (o.Fy - i.Fy) + o.Mlong + i.Mlong - o.MT - i.MT - Fp * (0.25 * L * L - s0 * s0);
    mag[2] = 0.5 * B * (fabs(o.Fy) + fabs(i.Fy)) + fabs(o.Mlong) + fabs(i.Mlong) + o.MT + i.MT
           + Fp * 0.25 * L * L;
    const double cap = (s->soil.cohesion + pressure(s) * tan(s->soil.friction_angle))
                     * s->vehicle.track_width * L;
    const double floor_[3] = {1e-3 * cap, 1e-3 * cap, 1e-3 * cap * 0.5 * B};
    for (int k = 0; k < 3; k++)
        res[k] = fabs(f[k]) / fmax(mag[k], floor_[k]);
}

static void check_residuals(int mode, bool centrifugal)
{
    tt_scenario s = predicted(mode);
    s.model.centrifugal = centrifugal;
    tt_equilibrium eq;
    char err[256];
    assert_int_equal(tt_equilibrium_solve(&s, &eq, err, sizeof err), TT_OK);
    double res[3];
    independent_residuals(&s, &eq, res);
    printf("    E4 mode %d centrifugal %d: slip_o %.6f slip_i %.6f R_s %.6f m s0 %.3e m; "
           "solver residual %.2e, recomputed %.2e %.2e %.2e\n",
           mode, centrifugal, eq.kin.outer.slip, eq.kin.inner.slip, eq.kin.turning_radius,
           eq.offset_s0, eq.residual, res[0], res[1], res[2]);
    assert_true(eq.residual <= 1e-8);
    for (int k = 0; k < 3; k++)
        assert_true(res[k] <= 1e-8);
    /* a real turn: outer faster over ground, slip in (0, 1), centre within the tracks' length */
    assert_true(eq.kin.outer.ground_speed > eq.kin.inner.ground_speed);
    assert_true(eq.kin.outer.slip > 0.0 && eq.kin.outer.slip < 1.0);
    assert_true(fabs(eq.offset_s0) < 0.5 * s.vehicle.track_length);
    /* (16)-(17) hold for the reported state */
    const double B = s.vehicle.tread;
    const double Vo = eq.kin.outer.ground_speed, Vi = eq.kin.inner.ground_speed;
    assert_true(fabs(eq.kin.yaw_rate - (Vo - Vi) / B) <= 1e-15 * fabs(eq.kin.yaw_rate) + 1e-300);
    assert_true(fabs(eq.kin.turning_radius - 0.5 * B * (Vo + Vi) / (Vo - Vi)) <= 1e-12 * B);
}

/* The balances with load transfer (docs/model.md §12), written out again
 * from the solver's answer: the loads from the d'Alembert force at the CG
 * (W_o - W/2 = m w V_c h/B, e = d + h w^2 (d - s0)/g), each track's wheel
 * profile and strength, patch integrals at 1e-11, and the centrifugal
 * force m w^2 (R_s, d - s0) with its moment -d m w^2 R_s about C. */
static void test_residuals_with_load_transfer(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_BRAKE);
    s.model.centrifugal = true;
    s.turn.sprocket_speed_outer = 12.0;
    s.vehicle.cg_height = 1.2;
    s.vehicle.cg_offset = 0.12;
    s.vehicle.road_wheels = 5;
    s.model.pressure = TT_PRESSURE_WHEELS;
    tt_equilibrium eq;
    char err[256];
    assert_int_equal(tt_equilibrium_solve(&s, &eq, err, sizeof err), TT_OK);
    const double w = eq.kin.yaw_rate, s0 = eq.offset_s0, Vc = eq.kin.centre_speed;
    const double B = s.vehicle.tread, L = s.vehicle.track_length, b = s.vehicle.track_width, m = s.vehicle.mass;
    const double h = s.vehicle.cg_height, d = s.vehicle.cg_offset, W = m * TT_GRAVITY;
    const double Wo = 0.5 * W + m * w * Vc * h / B, Wi = W - Wo;
    const double e = d + h * w * w * (d - s0) / TT_GRAVITY;
    tt_patch_result pr[2];
    const tt_track_kinematics *k[2] = {&eq.kin.outer, &eq.kin.inner};
    const double load[2] = {Wo, Wi};
    for (int j = 0; j < 2; j++) {
        tt_patch_input in = {.length = L, .width = b, .belt_speed = k[j]->belt_speed,
                             .ground_speed = k[j]->ground_speed, .yaw_rate = w, .offset = s0,
                             .shear_law = s.model.shear_law, .shear_modulus = s.soil.shear_modulus,
                             .tolerance = 1e-11, .tau_cohesion = s.soil.cohesion};
        const double p = load[j] / (b * L);
        in.tau_max = in.tau_max_long = s.soil.cohesion + p * tan(s.soil.friction_angle);
        assert_int_equal(tt_pressure_solve(TT_PRESSURE_WHEELS, 5, L, e, &in.pressure), TT_OK);
        const tt_status st = tt_patch_integrate(&in, &pr[j]);
        assert_true(st == TT_OK || st == TT_ERR_ACCURACY);
    }
    const tt_patch_result *o = &pr[0], *i = &pr[1];
    const double Fp = 2.0 * tt_bulldoze_force(s.soil.unit_weight, s.soil.cohesion, s.soil.friction_angle,
                                              s.turn.sinkage);
    const double Cx = m * w * Vc, Cy = m * w * w * (d - s0);
    double f[3], mag[3];
    f[0] = o->Fx + i->Fx - 2.0 * s0 * Fp + Cx;
    mag[0] = fabs(o->Fx) + fabs(i->Fx) + fabs(2.0 * s0 * Fp) + fabs(Cx);
    f[1] = o->Fy + i->Fy + Cy;
    mag[1] = fabs(o->Fy) + fabs(i->Fy) + fabs(Cy);
    f[2] = 0.5 * B * (o->Fy - i->Fy) + o->Mlong + i->Mlong - o->MT - i->MT - Fp * (0.25 * L * L - s0 * s0) - d * Cx;
    mag[2] = 0.5 * B * (fabs(o->Fy) + fabs(i->Fy)) + fabs(o->Mlong) + fabs(i->Mlong) + o->MT + i->MT +
             Fp * 0.25 * L * L + fabs(d * Cx);
    printf("    E4 with load transfer: slip_o %.6f s0 %.4f m W_o/W %.4f e %.4f m; residuals %.2e %.2e %.2e\n",
           eq.kin.outer.slip, s0, Wo / W, e, fabs(f[0]) / mag[0], fabs(f[1]) / mag[1], fabs(f[2]) / mag[2]);
    for (int j = 0; j < 3; j++)
        assert_true(fabs(f[j]) <= 1e-8 * mag[j]);
    assert_true(Wo > 0.5 * W && s0 > 0.0);
    /* and tt_evaluate reports those loads */
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(fabs(r.outer.normal_load - Wo) <= 1e-6 * W && fabs(r.loads.centre - e) <= 1e-6 * L);
}

static void test_brake_residuals(void **state)
{
    (void)state;
    check_residuals(TT_MODE_BRAKE, false);
    check_residuals(TT_MODE_BRAKE, true);
}

static void test_general_residuals(void **state)
{
    (void)state;
    check_residuals(TT_MODE_GENERAL, true);
}

/* Centred load, counter-rotating sprockets: the solution is symmetric,
 * V_i = -V_o, R_s = 0 and s0 = 0, with or without the centrifugal term
 * (m w^2 R_s vanishes at R_s = 0). */
static void test_pivot_symmetric(void **state)
{
    (void)state;
    for (int cf = 0; cf < 2; cf++) {
        tt_scenario s = predicted(TT_MODE_PIVOT);
        s.model.centrifugal = cf;
        tt_equilibrium eq;
        assert_int_equal(tt_equilibrium_solve(&s, &eq, NULL, 0), TT_OK);
        const double Vo = eq.kin.outer.ground_speed, Vi = eq.kin.inner.ground_speed;
        printf("    pivot: V_o %.9f V_i %.9f s0 %.2e residual %.2e\n", Vo, Vi, eq.offset_s0,
               eq.residual);
        /* the solver tries the symmetric form (V_i = -V_o, s0 = 0, one
         * unknown) first, so the symmetry itself is by construction; what
         * is tested is that it satisfies all three balances */
        assert_true(eq.residual <= 1e-8);
        assert_true(Vo > 0.0 && Vo < s.vehicle.sprocket_radius * s.turn.sprocket_speed_outer);
    }
}

/* With the centrifugal term off and narrow tracks the moment of the
 * longitudinal forces about each track's centre line vanishes (~ b^2), and
 * the equilibrium thrust r F_y of the outer track tends to the paper's
 * torque (21) r (M_o + M_i)/B evaluated at the predicted kinematics. */
static void test_narrow_track_limit(void **state)
{
    (void)state;
    const double widths[3] = {0.45, 0.1, 0.02};
    double gap[3];
    for (int k = 0; k < 3; k++) {
        tt_scenario s = predicted(TT_MODE_PIVOT);
        s.model.centrifugal = false;
        s.vehicle.track_width = widths[k];
        tt_equilibrium eq;
        assert_int_equal(tt_equilibrium_solve(&s, &eq, NULL, 0), TT_OK);
        const double w = eq.kin.yaw_rate, r = s.vehicle.sprocket_radius, L = s.vehicle.track_length;
        tt_patch_result o, i, o0, i0;
        patch_at(&s, &eq.kin.outer, w, eq.offset_s0, 0.0, &o);
        patch_at(&s, &eq.kin.outer, w, 0.0, 0.0, &o0);   /* the paper's s0 = 0 */
        patch_at(&s, &eq.kin.inner, w, 0.0, 0.0, &i0);
        (void)i;
        const double Md = tt_bulldoze_moment(tt_bulldoze_force(s.soil.unit_weight, s.soil.cohesion,
                                                               s.soil.friction_angle, s.turn.sinkage), L);
        const double paper = r * (o0.MT + Md + i0.MT + Md) / s.vehicle.tread;
        gap[k] = fabs(r * o.Fy - paper) / paper;
        printf("    b = %.2f m: r F_y = %.6g N m, paper (21) = %.6g N m, gap %.2e\n", widths[k],
               r * o.Fy, paper, gap[k]);
    }
    assert_true(gap[0] > gap[1] && gap[1] > gap[2]);
    assert_true(gap[2] < 2e-4);
}

/* A right turn is the mirror image of the left one. */
static void test_right_turn_mirrors_left(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_GENERAL);
    tt_equilibrium left, right;
    assert_int_equal(tt_equilibrium_solve(&s, &left, NULL, 0), TT_OK);
    s.turn.direction = TT_DIR_RIGHT;
    assert_int_equal(tt_equilibrium_solve(&s, &right, NULL, 0), TT_OK);
    assert_true(fabs(right.kin.yaw_rate + left.kin.yaw_rate) <= 1e-12 * fabs(left.kin.yaw_rate));
    assert_true(right.kin.outer.slip == left.kin.outer.slip);
    assert_true(right.offset_s0 == left.offset_s0);
}

/* Continuity: along a sweep of the sprocket speed (centrifugal on, so the
 * answer depends on speed) and of the mass, every interior solution lies
 * near the mean of its neighbours (a smooth branch: second differences
 * small against first differences), and slip changes monotonically. */
static void sweep_is_smooth(int which)
{
    enum { N = 5 };
    double slip[N], s0[N];
    for (int k = 0; k < N; k++) {
        tt_scenario s = predicted(TT_MODE_BRAKE);
        s.model.centrifugal = true;
        if (which == 0)
            s.turn.sprocket_speed_outer *= 1.0 + 0.25 * k;
        else
            s.vehicle.mass *= 0.8 + 0.1 * k;
        tt_equilibrium eq;
        assert_int_equal(tt_equilibrium_solve(&s, &eq, NULL, 0), TT_OK);
        slip[k] = eq.kin.outer.slip;
        s0[k] = eq.offset_s0;
    }
    printf("    sweep %s: slip_o", which == 0 ? "omega_o" : "mass");
    for (int k = 0; k < N; k++)
        printf(" %.6f", slip[k]);
    printf("; s0");
    for (int k = 0; k < N; k++)
        printf(" %.5f", s0[k]);
    printf("\n");
    for (int k = 1; k + 1 < N; k++) {
        const double d1s = fabs(slip[k + 1] - slip[k - 1]), d2s = fabs(slip[k + 1] - 2 * slip[k] + slip[k - 1]);
        const double d1o = fabs(s0[k + 1] - s0[k - 1]), d2o = fabs(s0[k + 1] - 2 * s0[k] + s0[k - 1]);
        assert_true(d2s <= 0.5 * d1s + 1e-9);
        assert_true(d2o <= 0.5 * d1o + 1e-9);
        assert_true((slip[k + 1] - slip[k]) * (slip[k] - slip[k - 1]) >= 0.0);
    }
}

static void test_continuity_sweeps(void **state)
{
    (void)state;
    sweep_is_smooth(0);
    sweep_is_smooth(1);
}

/* Straight running with a motion resistance R per track: the predicted
 * slip i must give the Janosi-Hanamoto thrust of docs/model.md §9, check (c),
 * F = b L tau [1 - K/(iL) (1 - e^(-iL/K))], equal to R. */
static void test_straight_against_closed_form(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_STRAIGHT);
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.05;
    s.model.centrifugal = false;
    s.turn.sinkage = 0.03;
    tt_equilibrium eq;
    assert_int_equal(tt_equilibrium_solve(&s, &eq, NULL, 0), TT_OK);
    const double b = s.vehicle.track_width, L = s.vehicle.track_length, K = s.soil.shear_modulus;
    const double W = 0.5 * s.vehicle.mass * TT_GRAVITY;
    const double R = tt_bekker_compaction_resistance(&s.soil, b, s.turn.sinkage, 0.0) + 0.05 * W;
    const double tau = s.soil.cohesion + pressure(&s) * tan(s.soil.friction_angle);
    const double i = eq.kin.outer.slip;
    const double F = b * L * tau * (1.0 - K / (i * L) * (1.0 - exp(-i * L / K)));
    printf("    straight: slip %.8f, thrust %.6f N, resistance %.6f N\n", i, F, R);
    assert_true(fabs(F - R) <= 1e-7 * R);    /* (no yaw, s0 = 0: how straight running is solved) */
}

/* With a tiny K the thrust rises so steeply with slip (slip ~1e-11 here)
 * that no double-precision speed balances the resistance to 1e-8: the
 * answer is flagged, not passed off as converged (found by the model
 * fuzzer). */
static void test_straight_unresolvable_is_flagged(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_STRAIGHT);
    s.vehicle.mass = 6.6714e5;
    s.soil.shear_modulus = 1.002e-9;
    s.model.motion_resistance = true;
    tt_equilibrium eq;
    char err[256] = "";
    const tt_status st = tt_equilibrium_solve(&s, &eq, err, sizeof err);
    printf("    %s: residual %.2e, slip %.3e: %s\n", tt_strerror(st), eq.residual,
           eq.kin.outer.slip, err);
    assert_true(st == TT_OK ? eq.residual <= 1e-8 : st == TT_ERR_ACCURACY);
    if (st == TT_ERR_ACCURACY)
        assert_non_null(strstr(err, "residual"));
}

/* A valid scenario whose Bekker sinkage (E2) overflows (n = 5e-9): the
 * point says so in plain words, imposed or predicted, straight or turning
 * (found by the model fuzzer). */
static void test_sinkage_overflow_is_said(void **state)
{
    (void)state;
    const int modes[2] = {TT_MODE_PIVOT, TT_MODE_STRAIGHT};
    for (int m = 0; m < 2; m++)
        for (int kin = 0; kin < 2; kin++) {
            tt_scenario s = predicted(modes[m]);
            s.model.kinematics = kin ? TT_KIN_PREDICTED : TT_KIN_IMPOSED;
            s.model.sinkage_source = TT_SINKAGE_BEKKER;
            s.model.motion_resistance = true;
            s.vehicle.track_length = 1.061e-4;
            s.soil.sinkage_exponent = 5.02e-9;
            assert_int_equal(tt_scenario_validate(&s, NULL, 0), 0);
            tt_result r;
            assert_int_equal(tt_evaluate(&s, &r), TT_ERR_RANGE);
            assert_non_null(strstr(r.message, "Bekker sinkage"));
        }
}

/* Motion resistance beyond what the soil can give: no steady turn, and
 * the message says so in plain words. */
static void test_cannot_turn(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_BRAKE);
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.8;   /* 0.8 W per track >> c b L + W tan(phi) */
    tt_equilibrium eq;
    char err[256] = "";
    assert_int_equal(tt_equilibrium_solve(&s, &eq, err, sizeof err), TT_ERR_NO_SOLUTION);
    printf("    %s\n", err);
    assert_non_null(strstr(err, "thrust"));
    /* the reason alone: the front end says "the vehicle cannot turn here" */
    assert_null(strstr(err, "cannot turn here"));
    /* and tt_evaluate carries the same words in the result, from its one solve */
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_ERR_NO_SOLUTION);
    assert_int_equal(r.status, TT_ERR_NO_SOLUTION);
    assert_string_equal(r.message, err);
    s.turn.mode = TT_MODE_STRAIGHT;
    assert_int_equal(tt_equilibrium_solve(&s, &eq, err, sizeof err), TT_ERR_NO_SOLUTION);
    assert_non_null(strstr(err, "thrust"));
}

/* The UI's keystroke case: a small parameter change, solved from the
 * previous solution, lands on the same root as a cold solve, with the
 * residuals recomputed independently inside 1e-8 (the fast Newton path
 * stops on the solver's own residual). */
static void test_near_matches_cold(void **state)
{
    (void)state;
    const int modes[3] = {TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL};
    for (int m = 0; m < 3; m++) {
        for (int change = 0; change < 3; change++) {
            tt_scenario s = predicted(modes[m]);
            s.model.centrifugal = true;
            tt_equilibrium prev, near, cold;
            assert_int_equal(tt_equilibrium_solve(&s, &prev, NULL, 0), TT_OK);
            if (change == 0)
                s.soil.cohesion *= 1.03;
            else if (change == 1)
                s.vehicle.mass *= 0.96;
            else
                s.turn.sprocket_speed_outer *= 1.05;
            assert_int_equal(tt_equilibrium_solve_near(&s, &prev, &near, NULL, 0), TT_OK);
            assert_int_equal(tt_equilibrium_solve(&s, &cold, NULL, 0), TT_OK);
            const double Vo = cold.kin.outer.ground_speed;
            assert_true(fabs(near.kin.outer.ground_speed - Vo) <= 1e-8 * Vo);
            assert_true(fabs(near.kin.inner.ground_speed - cold.kin.inner.ground_speed) <= 1e-8 * Vo);
            assert_true(fabs(near.offset_s0 - cold.offset_s0) <= 1e-8 * s.vehicle.track_length);
            assert_true(near.residual <= 1e-8);
            if (modes[m] != TT_MODE_PIVOT) {   /* independent_residuals: inner track locked/skidding */
                double res[3];
                independent_residuals(&s, &near, res);
                for (int k = 0; k < 3; k++)
                    assert_true(res[k] <= 1e-8);
            }
        }
    }
}

/* Along a sweep every point starts from the previous one and stops at a
 * computed residual of 4e-9; recomputed independently from fresh 1e-11
 * integrals, every point's residual stays inside 1e-8. */
static void test_sweep_residuals(void **state)
{
    (void)state;
    const int modes[3] = {TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL};
    static tt_sweep_point pts[21];
    for (int m = 0; m < 3; m++) {
        tt_scenario s = predicted(modes[m]);
        s.model.centrifugal = true;
        assert_int_equal(tt_sweep(&s, tt_param_find("soil.cohesion"), 3000.0, 5000.0, 21, pts), TT_OK);
        double worst = 0.0, solver = 0.0, stated = 0.0;
        for (int k = 0; k < 21; k++) {
            assert_int_equal(pts[k].status, TT_OK);
            tt_scenario sk = s;
            sk.soil.cohesion = pts[k].value;
            tt_equilibrium eq = {0};
            eq.kin.outer.ground_speed = pts[k].result.outer.ground_speed;
            eq.kin.inner.ground_speed = pts[k].result.inner.ground_speed;
            eq.kin.outer.belt_speed = pts[k].result.outer.belt_speed;
            eq.kin.inner.belt_speed = pts[k].result.inner.belt_speed;
            eq.kin.outer.slip = pts[k].result.outer.slip;
            eq.kin.inner.slip = pts[k].result.inner.slip;
            eq.kin.yaw_rate = pts[k].result.yaw_rate;
            eq.kin.centre_speed = pts[k].result.centre_speed;
            eq.offset_s0 = pts[k].result.offset_s0;
            double res[3];
            independent_residuals(&sk, &eq, res);
            for (int j = 0; j < 3; j++)
                worst = fmax(worst, res[j]);
            solver = fmax(solver, pts[k].result.residual);
            /* the point's reported integrals (the last Newton step may have
             * been taken to first order) within their stated errors */
            const tt_track_result *tr[2] = {&pts[k].result.outer, &pts[k].result.inner};
            const tt_track_kinematics *tk[2] = {&eq.kin.outer, &eq.kin.inner};
            for (int j = 0; j < 2; j++) {
                tt_patch_result exact;
                patch_at(&sk, tk[j], eq.kin.yaw_rate, eq.offset_s0, tk[j]->slip, &exact);
                assert_true(fabs(tr[j]->MT - exact.MT) <= tr[j]->err_MT + 1e-11 * fabs(exact.MT));
                assert_true(fabs(tr[j]->Fy - exact.Fy) <= tr[j]->err_Fy + 1e-11 * fabs(exact.Fy));
                assert_true(fabs(tr[j]->Fx - exact.Fx) <= tr[j]->err_Fx + 1e-11 * fabs(exact.Fx) + 1e-9);
                stated = fmax(stated, tr[j]->patch.rel_error);
            }
        }
        printf("    cohesion sweep, mode %d: worst solver residual %.2e, recomputed %.2e; integrals "
               "within their estimates, the worst %.1e relative\n", modes[m], solver, worst, stated);
        assert_true(solver <= 4e-9);
        assert_true(worst <= 1e-8);
    }
}

/* With motion resistance on, the pivot turn is still exactly symmetric
 * (the reversed inner track gets the full resistance, as the outer one). */
static void test_pivot_symmetric_with_resistance(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_PIVOT);
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.05;
    s.turn.sinkage = 0.03;
    tt_equilibrium eq;
    assert_int_equal(tt_equilibrium_solve(&s, &eq, NULL, 0), TT_OK);
    const double Vo = eq.kin.outer.ground_speed, Vi = eq.kin.inner.ground_speed;
    printf("    pivot with resistance: V_o %.9f V_i %.9f s0 %.2e residual %.2e\n", Vo, Vi,
           eq.offset_s0, eq.residual);
    /* symmetric by construction (see test_pivot_symmetric): the point is
     * that the symmetric state balances with the resistance on */
    assert_true(eq.residual <= 1e-8);
    assert_true(Vo > 0.0);
}

/* A nearby guess does not hide that no steady turn exists. */
static void test_cannot_turn_near(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_BRAKE);
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.05;
    s.turn.sinkage = 0.03;
    tt_equilibrium prev, eq;
    assert_int_equal(tt_equilibrium_solve(&s, &prev, NULL, 0), TT_OK);
    s.model.running_gear_coefficient = 0.8;
    char err[256] = "";
    assert_int_equal(tt_equilibrium_solve_near(&s, &prev, &eq, err, sizeof err), TT_ERR_NO_SOLUTION);
    assert_non_null(strstr(err, "thrust"));
}


/* ---- budgets ------------------------------------------------------------ */

/* Scenarios that took 20 s to minutes before every solve had a budget: a
 * nearly still outer belt against a fast reversed inner one (the outer
 * patch's shear displacement loops thousands of times, so its integral
 * cannot be resolved at any tolerance). Each now ends within one point's
 * budget with a status that says what happened. */
static void test_hard_points_end_within_budget(void **state)
{
    (void)state;
    static const struct { double om_o, om_i, V_i; } cases[] = {
        {0.0033, -94.0, 0.05}, {0.0283222, -30.2019, 37.9501}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        tt_scenario s = predicted(TT_MODE_GENERAL);
        s.turn.sprocket_speed_outer = cases[k].om_o;
        s.turn.sprocket_speed_inner = cases[k].om_i;
        s.turn.inner_ground_speed = cases[k].V_i;
        tt_budget b;
        tt_budget_init(&b, TT_BUDGET_POINT, NULL, NULL);
        tt_result r;
        const tt_status st = tt_evaluate_with(&s, NULL, &b, &r);
        printf("    omega_o %g, omega_i %g: %s, %zu evaluations: %s\n", cases[k].om_o,
               cases[k].om_i, tt_strerror(st), b.used, r.message);
        assert_true(b.used <= TT_BUDGET_POINT);
        assert_true(r.evaluations == b.used);
        assert_true(st == TT_ERR_NO_SOLUTION || st == TT_ERR_BUDGET || st == TT_OK ||
                    st == TT_ERR_ACCURACY);
        if (st == TT_ERR_NO_SOLUTION || st == TT_ERR_BUDGET)
            assert_true(strlen(r.message) > 20);
        /* the default budget of tt_evaluate is the same one */
        tt_result again;
        assert_int_equal(tt_evaluate(&s, &again), st);
        assert_true(again.evaluations == r.evaluations);
    }
}

/* A budget too small for the equilibrium: TT_ERR_BUDGET in plain words,
 * never more spent than allowed, and the same answer every time (the
 * budget counts evaluations, not seconds). */
static void test_budget_spent_says_so(void **state)
{
    (void)state;
    const int modes[3] = {TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL};
    for (int m = 0; m < 3; m++) {
        tt_scenario s = predicted(modes[m]);
        tt_result full;
        assert_int_equal(tt_evaluate(&s, &full), TT_OK);
        assert_true(full.evaluations > 0 && full.evaluations <= TT_BUDGET_POINT);
        const size_t limits[] = {0, 100, 1000, full.evaluations / 3, full.evaluations - 1};
        for (size_t k = 0; k < sizeof limits / sizeof limits[0]; k++) {
            tt_budget b, b2;
            tt_result r, r2;
            tt_budget_init(&b, limits[k], NULL, NULL);
            const tt_status st = tt_evaluate_with(&s, NULL, &b, &r);
            assert_true(b.used <= limits[k]);
            /* a patch that ran into the budget keeps its value, flagged;
             * a budget just short of the full solve's may also steer it
             * onto a cheaper path (each patch may take a share of the
             * limit: a capped integral in the cheap search stage is
             * flagged, not fatal), and then the answer is the same turn */
            if (st == TT_OK) {
                assert_true(limits[k] > full.evaluations / 2);
                assert_true(fabs(r.turning_radius - full.turning_radius) <= 1e-6 * full.turning_radius);
                assert_true(fabs(r.outer.T - full.outer.T) <= 1e-6 * fabs(full.outer.T));
            } else {
                assert_true(st == TT_ERR_BUDGET || st == TT_ERR_ACCURACY);
            }
            if (st == TT_ERR_BUDGET)
                assert_non_null(strstr(r.message, "work budget"));
            tt_budget_init(&b2, limits[k], NULL, NULL);
            assert_int_equal(tt_evaluate_with(&s, NULL, &b2, &r2), st);
            assert_true(b2.used == b.used);
        }
        /* and the imposed model: the first partition does not fit in 10 */
        s.model.kinematics = TT_KIN_IMPOSED;
        tt_budget b;
        tt_budget_init(&b, 10, NULL, NULL);
        tt_result r;
        assert_int_equal(tt_evaluate_with(&s, NULL, &b, &r), TT_ERR_BUDGET);
        assert_true(b.used == 0 && strlen(r.message) > 0);
    }
}

static bool cancel_on_call(void *ctx)
{
    int *calls = ctx;
    return --*calls <= 0;
}

/* The front end's cancel callback stops an equilibrium, an imposed sweep
 * and a fit, which say TT_ERR_CANCELLED. */
static void test_cancel_stops_the_work(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_GENERAL);
    int calls = 3;
    tt_budget b;
    tt_budget_init(&b, TT_BUDGET_POINT, cancel_on_call, &calls);
    tt_result r, full;
    assert_int_equal(tt_evaluate_with(&s, NULL, &b, &r), TT_ERR_CANCELLED);
    assert_non_null(strstr(r.message, "cancelled"));
    assert_int_equal(tt_evaluate(&s, &full), TT_OK);
    assert_true(b.used < full.evaluations);

    /* an imposed brake sweep of 101 points (about 45 000 evaluations, a
     * poll every 8192), cancelled at the third poll */
    s = predicted(TT_MODE_BRAKE);
    s.model.kinematics = TT_KIN_IMPOSED;
    static tt_sweep_point pts[101];
    calls = 3;
    tt_budget_init(&b, TT_BUDGET_UNLIMITED, cancel_on_call, &calls);
    assert_int_equal(tt_sweep_with(&s, tt_param_find("turn.slip_outer"), 0.05, 0.9, 101, &b, pts),
                     TT_OK);
    size_t done = 0;
    while (done < 101 && pts[done].status == TT_OK)
        done++;
    printf("    sweep cancelled after %zu of 101 points\n", done);
    assert_true(done > 0 && done < 100);
    for (size_t k = done + 1; k < 101; k++)
        assert_int_equal(pts[k].status, TT_ERR_CANCELLED);
    assert_int_equal(b.stop, TT_ERR_CANCELLED);
}

/* The field-check fit spends from one budget for all its runs. */
static void test_fit_budget(void **state)
{
    (void)state;
    static const char csv[] =
        "run,mode,slip_outer,sinkage,T_outer,T_inner\n"
        "a,brake,0.30,8 cm,520,510\n"
        "b,brake,0.45,8 cm,560,540\n"
        "c,pivot,0.35,6 cm,700,690\n";
    tt_fieldcheck_data d;
    char err[320];
    assert_int_equal(tt_fieldcheck_parse(csv, sizeof csv - 1, &d, err, sizeof err), TT_OK);
    tt_scenario base;
    tt_scenario_default(&base);
    tt_fieldcheck_calibration cal;
    tt_budget b;
    tt_budget_init(&b, TT_BUDGET_UNLIMITED, NULL, NULL);
    assert_int_equal(tt_fieldcheck_calibrate_with(&d, &base, TT_FIELDCHECK_FIT_C, &b, &cal, NULL, err, sizeof err),
                     TT_OK);
    const size_t needed = b.used;
    tt_budget_init(&b, needed / 2, NULL, NULL);
    assert_int_equal(tt_fieldcheck_calibrate_with(&d, &base, TT_FIELDCHECK_FIT_C, &b, &cal, NULL, err, sizeof err),
                     TT_ERR_BUDGET);
    printf("    fit of c: %zu evaluations; with half of them: %s\n", needed, err);
    assert_true(b.used <= needed / 2);
    assert_non_null(strstr(err, "work budget"));
    tt_fieldcheck_free(&d);
}

/* GSL's default error handler aborts. A straight-running equilibrium whose
 * budget runs out inside Brent's method makes the balance NaN, on which
 * GSL raises GSL_EBADFUNC ("function value is not finite") — shown first
 * with a recording handler that a cancel callback installs from inside the
 * solve (the core switches the handler off on entry). Then with GSL's
 * aborting handler installed by the caller: the core must give a tt_status
 * back, not abort the process. */
static int gsl_errors;
static int gsl_last_errno;

static void record_gsl_error(const char *reason, const char *file, int line, int gsl_errno)
{
    (void)reason, (void)file, (void)line;
    gsl_errors++;
    gsl_last_errno = gsl_errno;
}

static bool install_recorder(void *ctx)
{
    (void)ctx;
    gsl_set_error_handler(record_gsl_error);
    return false;
}

static void test_gsl_error_gives_status(void **state)
{
    (void)state;
    tt_scenario s = predicted(TT_MODE_STRAIGHT);
    s.model.motion_resistance = true;
    s.model.running_gear_coefficient = 0.05;
    s.turn.sinkage = 0.03;
    tt_equilibrium eq;
    tt_budget b;
    tt_budget_init(&b, TT_BUDGET_POINT, NULL, NULL);
    assert_int_equal(tt_equilibrium_solve_with(&s, NULL, &b, &eq, NULL, 0), TT_OK);
    const size_t half = b.used / 2;     /* past the bracket, inside Brent's iterations */

    gsl_errors = 0;
    tt_budget_init(&b, half, install_recorder, NULL);
    char err[256] = "";
    assert_int_equal(tt_equilibrium_solve_with(&s, NULL, &b, &eq, err, sizeof err), TT_ERR_BUDGET);
    assert_true(gsl_errors >= 1);
    assert_int_equal(gsl_last_errno, GSL_EBADFUNC);

    gsl_set_error_handler(NULL);        /* GSL's own: abort() */
    tt_budget_init(&b, half, NULL, NULL);
    err[0] = '\0';
    assert_int_equal(tt_equilibrium_solve_with(&s, NULL, &b, &eq, err, sizeof err), TT_ERR_BUDGET);
    assert_non_null(strstr(err, "work budget"));
    printf("    %s\n", err);
    gsl_set_error_handler(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_brake_residuals),
        cmocka_unit_test(test_general_residuals),
        cmocka_unit_test(test_residuals_with_load_transfer),
        cmocka_unit_test(test_pivot_symmetric),
        cmocka_unit_test(test_narrow_track_limit),
        cmocka_unit_test(test_right_turn_mirrors_left),
        cmocka_unit_test(test_continuity_sweeps),
        cmocka_unit_test(test_straight_against_closed_form),
        cmocka_unit_test(test_straight_unresolvable_is_flagged),
        cmocka_unit_test(test_sinkage_overflow_is_said),
        cmocka_unit_test(test_cannot_turn),
        cmocka_unit_test(test_near_matches_cold),
        cmocka_unit_test(test_sweep_residuals),
        cmocka_unit_test(test_pivot_symmetric_with_resistance),
        cmocka_unit_test(test_cannot_turn_near),
        cmocka_unit_test(test_hard_points_end_within_budget),
        cmocka_unit_test(test_budget_spent_says_so),
        cmocka_unit_test(test_cancel_stops_the_work),
        cmocka_unit_test(test_fit_budget),
        cmocka_unit_test(test_gsl_error_gives_status),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
