/* test_model.c — one operating point end to end: the default scenario's
 * numbers against hand formulas, docs/model.md §9 check (d), the trends of the paper's
 * Figs. 8-9, invariants (continuity, straight limit, mirror symmetry),
 * finiteness over a randomised box, thread independence and sweeps. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <pthread.h>
#include <cmocka.h>

#include "model.h"
#include "reference.h"
#include "sweep.h"
#include "bulldoze.h"

#define DEG (M_PI / 180.0)

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

static void default_scenario_numbers(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    /* (12)-(17): U_o = 0.17*5.882, V_o = U_o(1-0.45), V_i = 0.05 */
    const double Uo = 0.17 * 5.882, Vo = Uo * 0.55, Vi = 0.05;
    assert_true(rel(r.yaw_rate, (Vo - Vi) / 1.35) < 1e-14);
    assert_true(rel(r.turning_radius, 0.675 * (Vo + Vi) / (Vo - Vi)) < 1e-14);
    assert_true(r.inner.belt_speed == 0.0 && r.inner.slip == 1.0);
    /* (18)-(19) by hand: N_phi = tan^2(45 + 6.5 deg) */
    const double gamma = 1300.0 * 1.389 * 9.80665, Z = 0.08;
    const double Nphi = pow(tan((45.0 + 6.5) * DEG), 2);
    const double Fp = 0.5 * gamma * Z * Z * Nphi + 2.0 * 4140.0 * Z * sqrt(Nphi);
    assert_true(rel(r.outer.Fp, Fp) < 1e-12);
    assert_true(rel(r.outer.Md, Fp * 1.5 * 1.5 / 4.0) < 1e-12);
    /* (20)-(22) */
    assert_true(rel(r.outer.M, r.outer.MT + r.outer.Md) < 1e-15);
    const double T = 0.17 * (r.outer.M + r.inner.M) / 1.35;
    assert_true(rel(r.outer.T, T) < 1e-14 && rel(r.inner.T, T) < 1e-14);
    /* brake turn: the locked inner track resists more than the slipping outer one */
    assert_true(r.inner.MT > r.outer.MT);
    assert_true(r.outer.Fy > 0.0 && r.inner.Fy < 0.0);   /* thrust outside, braking inside */
    assert_true(r.max_relative_error < 1e-6);
    /* E5 gap is the shear thrust minus the torque-implied force */
    assert_true(rel(r.outer.gap, fabs(r.outer.Fy) - T / 0.17) < 1e-12);
    printf("default: R_s %.4f m, M_T o/i %.2f/%.2f N m, M_d %.2f N m, T %.2f N m, err %.1e, evals %zu+%zu\n",
           r.turning_radius, r.outer.MT, r.inner.MT, r.outer.Md, r.outer.T, r.max_relative_error,
           r.outer.evaluations, r.inner.evaluations);
}

/* In a pivot turn the model takes the inner track's integrals from the
 * outer one's (the inner patch is the outer one turned 180 deg about O), and
 * the patch integrator turns any reversed track into that forward form, so
 * comparing r.inner with r.outer would only test the copy. The slow
 * reference integrates the reversed inner track as it is, from the speeds
 * the model reports and the strength (11) worked out here. */
static void pivot_inner_track_integrated_agrees(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_PIVOT;
    const double b = 0.45, L = 1.5;
    const double p = 0.5 * 3400 * 9.80665 / (b * L);
    const double tau = 4140.0 + p * tan(13.0 * DEG);
    for (double slip = 0.1; slip < 0.95; slip += 0.2) {
        s.turn.slip_outer = slip;
        tt_result r;
        assert_int_equal(tt_evaluate(&s, &r), TT_OK);
        assert_true(r.turning_radius == 0.0);
        assert_true(r.inner.belt_speed < 0.0 && r.inner.ground_speed < 0.0);  /* reversed */
        tt_patch_input in = {.length = L, .width = b, .belt_speed = r.inner.belt_speed,
                             .ground_speed = r.inner.ground_speed, .yaw_rate = r.yaw_rate,
                             .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = tau,
                             .tau_max_long = tau, .shear_modulus = 0.025, .tolerance = 1e-6};
        double ref[3];                      /* F_x, F_y, M_T */
        reference_patch(&in, ref);
        const double F = tau * b * L;       /* the scale of the forces */
        assert_true(rel(r.inner.MT, ref[2]) < 1e-6);
        assert_true(fabs(r.inner.Fy - ref[1]) < 1e-6 * F);
        assert_true(fabs(r.inner.Fx - ref[0]) < 1e-6 * F);
        assert_true(r.inner.Fy < 0.0);      /* the reversed track pushes backwards */
    }
}

static void sweep_slip(tt_scenario *s, size_t n, tt_sweep_point *pts)
{
    assert_int_equal(tt_sweep(s, tt_param_find("turn.slip_outer"), 0.05, 0.9, n, pts), TT_OK);
    for (size_t i = 0; i < n; i++)
        assert_int_equal(pts[i].status, TT_OK);
}

static void brake_turn_trends_fig8(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    /* the paper's range of slip (its mean slips 0.36 and 0.45); beyond
     * about 0.7 the fixed V_i = 0.05 m/s approaches V_o and R_s blows up */
    enum { N = 13 };
    tt_sweep_point pts[N];
    assert_int_equal(tt_sweep(&s, tt_param_find("turn.slip_outer"), 0.05, 0.65, N, pts), TT_OK);
    for (size_t i = 1; i < N; i++) {
        const tt_result *a = &pts[i - 1].result, *b = &pts[i].result;
        assert_true(b->outer.M < a->outer.M);                   /* M_o falls with sigma_o */
        assert_true(b->inner.M <= a->inner.M);                  /* M_i: slight fall (R_s grows) */
        assert_true(b->turning_radius > a->turning_radius);
        assert_true(b->inner.M > b->outer.M);                   /* M_i > M_o ... */
        assert_true(b->inner.M - b->outer.M > a->inner.M - a->outer.M); /* ... and the gap widens */
    }
    /* "almost constant": M_i changes far less than M_o over the sweep */
    const double dMi = pts[0].result.inner.M - pts[N - 1].result.inner.M;
    const double dMo = pts[0].result.outer.M - pts[N - 1].result.outer.M;
    assert_true(dMi < 0.25 * dMo);
    /* deeper sinkage, larger moment */
    tt_result shallow, deep;
    s.turn.sinkage = 0.04;
    assert_int_equal(tt_evaluate(&s, &shallow), TT_OK);
    s.turn.sinkage = 0.12;
    assert_int_equal(tt_evaluate(&s, &deep), TT_OK);
    assert_true(deep.outer.M > shallow.outer.M && deep.inner.M > shallow.inner.M);
}

static void pivot_turn_trends_fig9(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_PIVOT;
    enum { N = 12 };
    tt_sweep_point pts[N];
    sweep_slip(&s, N, pts);
    /* (M_i = M_o here is the model's reflection of one patch into the
     * other; pivot_inner_track_integrated_agrees checks that) */
    for (size_t i = 1; i < N; i++)
        assert_true(pts[i].result.outer.M < pts[i - 1].result.outer.M);
}

static void brake_turn_continuous_as_inner_speed_vanishes(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result r0, r1;
    s.turn.inner_ground_speed = 0.0;
    assert_int_equal(tt_evaluate(&s, &r0), TT_OK);
    assert_true(rel(r0.turning_radius, 0.675) < 1e-15);        /* R_s = B/2 whatever sigma_o */
    s.turn.inner_ground_speed = 1e-7;
    assert_int_equal(tt_evaluate(&s, &r1), TT_OK);
    assert_true(rel(r1.inner.MT, r0.inner.MT) < 1e-5);
    assert_true(rel(r1.outer.MT, r0.outer.MT) < 1e-5);
    /* spinning about its own centre line the locked track gives no net
     * longitudinal force: compare on the scale of the track's strength */
    assert_true(fabs(r1.inner.Fy - r0.inner.Fy) < 1e-5 * fabs(r0.outer.Fy));
}

static void straight_running_limit(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_STRAIGHT;
    s.turn.slip_outer = 0.2;
    tt_result st;
    assert_int_equal(tt_evaluate(&s, &st), TT_OK);
    assert_true(st.straight && st.yaw_rate == 0.0);
    assert_true(st.outer.MT == 0.0 && st.inner.MT == 0.0);
    /* Janosi-Hanamoto thrust of a straight track, docs/model.md §9 check (c) */
    const double b = 0.45, L = 1.5, K = 0.025, i = 0.2;
    const double p = 0.5 * 3400 * 9.80665 / (b * L);
    const double tau = 4140.0 + p * tan(13.0 * DEG);
    const double F = b * L * tau * (1.0 - (K / (i * L)) * (1.0 - exp(-i * L / K)));
    assert_true(rel(st.outer.Fy, F) < 1e-6 && rel(st.inner.Fy, F) < 1e-6);
    /* a general turn whose inner track approaches the outer one tends to it */
    s.turn.mode = TT_MODE_GENERAL;
    s.turn.skid_inner = 0.0;
    const double Vo = 0.17 * 5.882 * 0.8;
    double prev = INFINITY;
    for (double eps = 1e-2; eps >= 1e-6; eps *= 0.1) {
        s.turn.sprocket_speed_inner = Vo * (1.0 - eps) / 0.17;
        tt_result g;
        assert_int_equal(tt_evaluate(&s, &g), TT_OK);
        const double d = rel(g.outer.Fy, F);
        assert_true(d < prev);
        prev = d;
        assert_true(g.outer.MT < 5e3 * eps);     /* the turning moment vanishes linearly */
    }
    assert_true(prev < 1e-5);
}

static void right_turn_mirrors_left(void **state)
{
    (void)state;
    const int modes[3] = {TT_MODE_BRAKE, TT_MODE_PIVOT, TT_MODE_GENERAL};
    for (int m = 0; m < 3; m++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = modes[m];
        tt_result left, right;
        assert_int_equal(tt_evaluate(&s, &left), TT_OK);
        s.turn.direction = TT_DIR_RIGHT;
        assert_int_equal(tt_evaluate(&s, &right), TT_OK);
        assert_true(right.yaw_rate == -left.yaw_rate);
        assert_true(rel(right.outer.MT, left.outer.MT) < 1e-12);
        assert_true(rel(right.inner.MT, left.inner.MT) < 1e-12);
        assert_true(rel(right.outer.Fy, left.outer.Fy) < 1e-12);
        assert_true(rel(right.outer.Fx, -left.outer.Fx) < 1e-9);
        assert_true(rel(right.outer.T, left.outer.T) < 1e-12);
    }
}

static uint64_t rng = 0x2545F4914F6CDD1Dull;
static double uniform(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

static void finite_over_randomised_box(void **state)
{
    (void)state;
    int valid = 0;
    for (int n = 0; n < 300; n++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.vehicle.mass = uniform(100, 40000);
        s.vehicle.track_length = uniform(0.3, 4);
        s.vehicle.track_width = uniform(0.05, 0.9);
        s.vehicle.tread = s.vehicle.track_width + uniform(0.05, 3);
        s.vehicle.sprocket_radius = uniform(0.05, 0.5);
        s.soil.cohesion = uniform(0, 70e3);
        s.soil.friction_angle = uniform(0, 45) * DEG;
        s.soil.shear_modulus = uniform(0.002, 0.08);
        s.soil.unit_weight = uniform(5e3, 22e3);
        s.turn.mode = n % 3;
        s.turn.sprocket_speed_outer = uniform(0.5, 20);
        s.turn.sprocket_speed_inner = uniform(-20, 20);
        s.turn.slip_outer = uniform(0, 0.95);
        s.turn.skid_inner = uniform(0, 0.95);
        s.turn.inner_ground_speed = uniform(0, 1);
        s.turn.sinkage = uniform(0, 0.3);
        s.model.shear_law = n % 7 == 0 ? TT_LAW_COULOMB : n % 7 == 1 ? TT_LAW_WONG_MU
                          : n % 7 == 2 ? TT_LAW_KITANO_JYOZAKI : TT_LAW_JANOSI_HANAMOTO;
        tt_result r;
        const tt_status st = tt_evaluate(&s, &r);
        if (tt_scenario_validate(&s, NULL, 0) != 0) {
            assert_int_equal(st, TT_ERR_INVALID);
            assert_true(r.outer.evaluations == 0);   /* never reached the integrals */
            continue;
        }
        valid++;
        assert_int_equal(st, TT_OK);
        const double v[] = {r.turning_radius, r.yaw_rate, r.outer.MT, r.inner.MT, r.outer.M,
                            r.inner.M, r.outer.T, r.inner.T, r.outer.Fx, r.inner.Fx, r.outer.Fy,
                            r.inner.Fy, r.outer.gap, r.inner.gap, r.outer.gap_relative,
                            r.max_relative_error, r.steering_power};
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
            assert_true(isfinite(v[k]));
        assert_true(r.outer.MT >= 0.0 && r.inner.MT >= 0.0);
        assert_true(r.max_relative_error <= 1e-6);
    }
    printf("randomised box: %d valid scenarios of 300, all finite\n", valid);
    assert_true(valid > 150);
}

typedef struct { tt_scenario s; tt_result r[20]; } job;
static void *run_job(void *p)
{
    job *j = p;
    for (int k = 0; k < 20; k++) {
        j->s.turn.slip_outer = 0.1 + 0.04 * k;
        tt_evaluate(&j->s, &j->r[k]);
    }
    return NULL;
}

static void two_threads_do_not_interfere(void **state)
{
    (void)state;
    static job a, b, a_seq, b_seq;
    tt_scenario_default(&a.s);
    tt_scenario_default(&b.s);
    b.s.turn.mode = TT_MODE_PIVOT;
    b.s.soil.cohesion = 12e3;
    a_seq = a;
    b_seq = b;
    run_job(&a_seq);
    run_job(&b_seq);
    pthread_t ta, tb;
    assert_int_equal(pthread_create(&ta, NULL, run_job, &a), 0);
    assert_int_equal(pthread_create(&tb, NULL, run_job, &b), 0);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    for (int k = 0; k < 20; k++) {
        assert_true(a.r[k].outer.M == a_seq.r[k].outer.M && a.r[k].inner.T == a_seq.r[k].inner.T);
        assert_true(b.r[k].outer.M == b_seq.r[k].outer.M && b.r[k].inner.T == b_seq.r[k].inner.T);
    }
}

static void sinkage_sweep_reuses_patches_exactly(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    enum { N = 5 };
    tt_sweep_point pts[N];
    assert_int_equal(tt_sweep(&s, tt_param_find("turn.sinkage"), 0.0, 0.2, N, pts), TT_OK);
    for (size_t i = 0; i < N; i++) {
        s.turn.sinkage = pts[i].value;
        tt_result full;
        assert_int_equal(tt_evaluate(&s, &full), TT_OK);
        assert_true(rel(pts[i].result.outer.M, full.outer.M) < 1e-15 || pts[i].result.outer.M == full.outer.M);
        assert_true(pts[i].result.inner.T == full.inner.T);
    }
    assert_true(pts[0].result.outer.Md == 0.0);     /* no sinkage, no bulldozing */
    /* out-of-range points are flagged, not computed */
    assert_int_equal(tt_sweep(&s, tt_param_find("turn.slip_outer"), 0.5, 1.5, N, pts), TT_OK);
    assert_int_equal(pts[0].status, TT_OK);
    assert_int_equal(pts[N - 1].status, TT_ERR_INVALID);
    assert_int_equal(tt_sweep(&s, tt_param_find("turn.mode"), 0, 1, 2, pts), TT_ERR_INVALID);
}

/* An imposed sweep starts each point's patch integrals from the previous
 * point's final boxes (docs/model.md §8): every point stays within its
 * stated error of integrals 1e5 times tighter, integrated afresh, and
 * where the steps are small (here) the sweep needs fewer evaluations than
 * the same points integrated afresh (at 61 slip steps over 0.05-0.9 it
 * needs about as many). */
static void imposed_sweep_from_kept_boxes_within_its_errors(void **state)
{
    (void)state;
    static const struct { int mode; const char *param; double from, to; } sweeps[] = {
        {TT_MODE_BRAKE, "turn.slip_outer", 0.05, 0.9},
        {TT_MODE_PIVOT, "turn.slip_outer", 0.05, 0.9},
        {TT_MODE_GENERAL, "soil.cohesion", 1000.0, 8000.0},
        {TT_MODE_PIVOT, "vehicle.track_width", 0.3, 0.8},
    };
    enum { N = 241, EVERY = 6 };      /* the reference at every sixth point */
    static tt_sweep_point pts[N];
    for (size_t k = 0; k < sizeof sweeps / sizeof sweeps[0]; k++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = sweeps[k].mode;
        const tt_param *p = tt_param_find(sweeps[k].param);
        assert_int_equal(tt_sweep(&s, p, sweeps[k].from, sweeps[k].to, N, pts), TT_OK);
        size_t kept = 0, fresh = 0;
        int valid = 0;
        for (size_t i = 0; i < N; i++) {
            if (pts[i].status != TT_OK)
                continue;
            valid++;
            tt_scenario t = s;
            tt_param_set(&t, p, pts[i].value);
            tt_result f, tight;
            assert_int_equal(tt_evaluate(&t, &f), TT_OK);
            kept += pts[i].result.evaluations;
            fresh += f.evaluations;
            if (i % EVERY != 0)
                continue;
            t.model.tolerance = 1e-11;
            assert_int_equal(tt_evaluate(&t, &tight), TT_OK);
            const tt_track_result *a[2] = {&pts[i].result.outer, &pts[i].result.inner};
            const tt_track_result *b[2] = {&tight.outer, &tight.inner};
            for (int j = 0; j < 2; j++) {
                assert_true(fabs(a[j]->MT - b[j]->MT) <= a[j]->err_MT + 1e-10 * fabs(b[j]->MT));
                assert_true(fabs(a[j]->Fy - b[j]->Fy) <= a[j]->err_Fy + 1e-10 * fabs(b[j]->Fy));
                assert_true(rel(a[j]->MT, b[j]->MT) <= 1e-6);
            }
        }
        assert_true(valid > N / 2);
        print_message("imposed %s sweep of %s: %zu evaluations from kept boxes, %zu afresh\n",
                      sweeps[k].mode == TT_MODE_BRAKE ? "brake" : sweeps[k].mode == TT_MODE_PIVOT ? "pivot" : "general",
                      sweeps[k].param, kept, fresh);
        assert_true(kept < fresh);
    }
}

/* A nearly still inner belt in a general turn: its ground path turns many
 * times over the patch (|omega| L/(2 pi |U|)), where the error estimate is
 * weak (docs/model.md §9); the default general turn is far from it, a
 * locked belt (brake turn) has no path at all. */
static void path_turns_flag_a_nearly_still_belt(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.turn.mode = TT_MODE_GENERAL;
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    bool inner;
    assert_true(tt_result_path_turns(&r, &inner) < TT_PATCH_TURNS_WEAK);
    s.turn.sprocket_speed_inner = -0.01;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    const double U = fabs(r.inner.belt_speed), L = s.vehicle.track_length;
    const double expect = fabs(r.yaw_rate) * L / (2.0 * M_PI * U);
    assert_true(rel(tt_result_path_turns(&r, &inner), expect) < 1e-12);
    assert_true(inner && expect > 50.0);
    s.turn.mode = TT_MODE_BRAKE;
    assert_int_equal(tt_evaluate(&s, &r), TT_OK);
    assert_true(r.inner.patch.turns == 0.0 && !(r.outer.patch.turns >= TT_PATCH_TURNS_WEAK));
}

/* Real scenarios whose stated error did not bound the true one (against
 * 1e-11 integrals): the cone of a pivot or brake turn just outside a rear
 * corner of a long track (docs/model.md §8, the remainder peak on the
 * trailing edge and the star cell no longer than 2b). Before, the outer
 * M_T of the first was 6543.7971 +- 0.0057 N m against 6543.83988 N m. */
static void errors_bound_the_error_at_a_rear_corner_cone(void **state)
{
    (void)state;
    static const struct {
        int mode;
        double length, slip, K, tol;
    } cases[] = {
        {TT_MODE_PIVOT, 3.2, 0.45, 0.025, 1e-6},   /* true/estimated was 7.5 */
        {TT_MODE_PIVOT, 3.2, 0.45, 0.005, 1e-6},   /* 5.3 */
        {TT_MODE_PIVOT, 3.2, 0.45, 0.005, 1e-7},   /* 5.3 */
        {TT_MODE_PIVOT, 2.2, 0.45, 0.010, 1e-5},   /* 4.2 */
        {TT_MODE_PIVOT, 2.6, 0.45, 0.005, 1e-7},   /* 2.3 (F_x) */
        {TT_MODE_BRAKE, 4.0, 0.30, 0.025, 1e-6},   /* 1.9 */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = cases[k].mode;
        tt_param_set(&s, tt_param_find("vehicle.track_length"), cases[k].length);
        tt_param_set(&s, tt_param_find("turn.slip_outer"), cases[k].slip);
        tt_param_set(&s, tt_param_find("soil.shear_modulus"), cases[k].K);
        s.model.tolerance = cases[k].tol;
        tt_scenario t = s;
        t.model.tolerance = 1e-11;
        tt_result r, tight;
        assert_int_equal(tt_evaluate(&s, &r), TT_OK);
        assert_int_equal(tt_evaluate(&t, &tight), TT_OK);
        const tt_track_result *a[2] = {&r.outer, &r.inner}, *b[2] = {&tight.outer, &tight.inner};
        double worst = 0.0;
        for (int j = 0; j < 2; j++) {
            const double got[3] = {a[j]->MT, a[j]->Fx, a[j]->Fy}, ref[3] = {b[j]->MT, b[j]->Fx, b[j]->Fy};
            const double est[3] = {a[j]->err_MT, a[j]->err_Fx, a[j]->err_Fy};
            for (int q = 0; q < 3; q++) {
                const double e = fabs(got[q] - ref[q]);
                worst = fmax(worst, e / est[q]);
                assert_true(e <= est[q] + 1e-10 * fabs(ref[q]));
            }
        }
        print_message("L %.1f m, K %.0f mm, tol %.0e: worst true/estimated error %.3f\n",
                      cases[k].length, 1e3 * cases[k].K, cases[k].tol, worst);
    }
}

static void other_laws_and_crosheck(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_result jh, coulomb;
    assert_int_equal(tt_evaluate(&s, &jh), TT_OK);
    s.model.shear_law = TT_LAW_COULOMB;
    s.soil.friction_coefficient = (4140.0 + jh.outer.pressure * tan(13 * DEG)) / jh.outer.pressure;
    assert_int_equal(tt_evaluate(&s, &coulomb), TT_OK);
    /* rigid-plastic is the K -> 0 limit: fully mobilised, so at least as large */
    assert_true(coulomb.outer.MT > jh.outer.MT);
    assert_true(rel(coulomb.inner.MT, jh.inner.MT) < 1e-6);  /* locked: already fully mobilised */
    s.model.shear_law = TT_LAW_JANOSI_HANAMOTO;
    s.soil.shear_modulus = 1e-5;
    tt_result small_k;
    assert_int_equal(tt_evaluate(&s, &small_k), TT_OK);
    assert_true(rel(small_k.outer.MT, coulomb.outer.MT) < 2e-3);
    s.model.shear_law = TT_LAW_COUNT;   /* not a law: refused, not guessed */
    tt_result r;
    assert_int_equal(tt_evaluate(&s, &r), TT_ERR_INVALID);
}

static void nearby_start_gives_the_same_equilibrium(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.model.kinematics = TT_KIN_PREDICTED;
    tt_result first, near, cold;
    assert_int_equal(tt_evaluate(&s, &first), TT_OK);
    s.soil.cohesion *= 1.05;            /* the next keystroke */
    assert_int_equal(tt_evaluate_near(&s, &first, &near), TT_OK);
    assert_int_equal(tt_evaluate(&s, &cold), TT_OK);
    assert_true(near.predicted && cold.predicted);
    assert_true(rel(near.outer.slip, cold.outer.slip) < 1e-8);
    assert_true(fabs(near.offset_s0 - cold.offset_s0) < 1e-8 * s.vehicle.track_length);
    assert_true(near.residual <= 1e-8 && cold.residual <= 1e-8);
    assert_true(rel(near.outer.slip, first.outer.slip) > 1e-6);   /* it did move */
    /* an imposed-kinematics "previous" is simply ignored */
    s.model.kinematics = TT_KIN_IMPOSED;
    tt_result imposed, again;
    assert_int_equal(tt_evaluate(&s, &imposed), TT_OK);
    assert_int_equal(tt_evaluate_near(&s, &near, &again), TT_OK);
    assert_true(again.outer.M == imposed.outer.M);
}

static void status_strings(void **state)
{
    (void)state;
    for (int k = 0; k < TT_STATUS_COUNT; k++) {
        assert_non_null(tt_strerror((tt_status)k));
        assert_true(strlen(tt_strerror((tt_status)k)) > 3);
        for (int m = 0; m < k; m++)
            assert_string_not_equal(tt_strerror((tt_status)k), tt_strerror((tt_status)m));
    }
}

/* E1: the inner track's force points backwards, so the resistance lowers
 * the torque of a forward-moving inner track (brake turn, general turn
 * with omega_i > 0: braked) and raises it for a reversed one (pivot,
 * omega_i < 0: driven); the steering power is T_o w_o - T_i w_i. Checked
 * against the formula and, independently, against the equilibrium (E4),
 * whose torque r |F_y| the paper-style torque follows within the wide
 * track's longitudinal-moment effect in every mode (a general turn with
 * the pivot form was off by 2.5x). */
static void e1_inner_torque_follows_the_inner_track(void **state)
{
    (void)state;
    static const struct { int mode; double w_i; } cases[] = {
        { TT_MODE_BRAKE, 0.0 }, { TT_MODE_GENERAL, 2.0 }, { TT_MODE_GENERAL, -2.0 }, { TT_MODE_PIVOT, 0.0 } };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        tt_scenario s;
        tt_scenario_default(&s);
        s.turn.mode = cases[k].mode;
        s.turn.sprocket_speed_inner = cases[k].w_i;
        s.model.motion_resistance = true;
        s.model.running_gear_coefficient = 0.05;
        s.turn.sinkage = 0.02;
        tt_result r;
        assert_int_equal(tt_evaluate(&s, &r), TT_OK);
        const double rr = s.vehicle.sprocket_radius, B = s.vehicle.tread;
        const double force = (r.outer.M + r.inner.M) / B, R_i = r.inner.motion_resistance;
        assert_true(R_i > 0.0);
        const bool forward = r.inner.ground_speed >= 0.0;
        assert_true(forward == (cases[k].mode == TT_MODE_BRAKE || cases[k].w_i > 0.0));
        const double want = rr * (forward ? force - R_i : force + R_i);
        assert_true(rel(r.inner.T, want) < 1e-12);
        const double w_o = r.outer.belt_speed / rr, w_i = r.inner.belt_speed / rr;
        assert_true(fabs(r.steering_power - (r.outer.T * w_o - r.inner.T * w_i)) <= 1e-9 * fabs(r.outer.T * w_o));
        if (cases[k].mode == TT_MODE_GENERAL && cases[k].w_i > 0.0)   /* braked: it gives power back; */
            assert_true((r.inner.T > 0.0) == (r.steering_power < r.outer.T * w_o));   /* T_i < 0 drives */

        s.model.kinematics = TT_KIN_PREDICTED;
        tt_result p;
        assert_int_equal(tt_evaluate(&s, &p), TT_OK);
        const double ratio = p.inner.T / p.inner.torque_from_shear;
        print_message("    mode %d, w_i %+.0f: T_i / T_eq,i = %.3f\n", cases[k].mode, cases[k].w_i, ratio);
        assert_true(ratio > 0.8 && ratio < 1.1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(e1_inner_torque_follows_the_inner_track),
        cmocka_unit_test(default_scenario_numbers),
        cmocka_unit_test(pivot_inner_track_integrated_agrees),
        cmocka_unit_test(brake_turn_trends_fig8),
        cmocka_unit_test(pivot_turn_trends_fig9),
        cmocka_unit_test(brake_turn_continuous_as_inner_speed_vanishes),
        cmocka_unit_test(straight_running_limit),
        cmocka_unit_test(right_turn_mirrors_left),
        cmocka_unit_test(finite_over_randomised_box),
        cmocka_unit_test(two_threads_do_not_interfere),
        cmocka_unit_test(sinkage_sweep_reuses_patches_exactly),
        cmocka_unit_test(imposed_sweep_from_kept_boxes_within_its_errors),
        cmocka_unit_test(path_turns_flag_a_nearly_still_belt),
        cmocka_unit_test(errors_bound_the_error_at_a_rear_corner_cone),
        cmocka_unit_test(other_laws_and_crosheck),
        cmocka_unit_test(nearby_start_gives_the_same_equilibrium),
        cmocka_unit_test(status_strings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
