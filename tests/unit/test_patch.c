/* test_patch.c — the patch integrals against closed forms (docs/model.md §9, checks (a)-(c), (e)),
 * and against the slow independent reference over a randomised box. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <cmocka.h>

#include "reference.h"
#include "patch.h"

static tt_patch_input spinning(double tau, double b, double L)
{
    /* locked track (U = 0) with its centre line still (v = 0): it spins
     * about its own centre with the shear fully mobilised */
    tt_patch_input in = {.length = L, .width = b, .belt_speed = 0.0, .ground_speed = 0.0,
                         .yaw_rate = 0.4, .shear_law = TT_LAW_JANOSI_HANAMOTO,
                         .tau_max = tau, .tau_max_long = tau, .shear_modulus = 0.025,
                         .tolerance = 1e-6};
    return in;
}

static double finite_spin_moment(double tau, double b, double L)
{
    /* docs/model.md §9, check (b) */
    const double a = 0.5 * b, c = 0.5 * L, d = sqrt(a * a + c * c);
    return tau * ((2.0 / 3.0) * a * c * d + (4.0 / 3.0) * c * c * c * log((a + d) / c) -
                  (2.0 / 3.0) * a * a * a * asinh(c / a));
}

static void check_a_narrow_track(void **state)
{
    (void)state;
    tt_patch_input in = spinning(10e3, 0.005, 1.5);
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    /* b -> 0: M_T = tau b L^2/4 = 28.125 N m; b = 5 mm is within 0.01 % */
    assert_true(fabs(r.MT - 28.125) / 28.125 < 1e-4);
    /* and the finite-width closed form to the tolerance */
    const double exact = finite_spin_moment(10e3, 0.005, 1.5);
    assert_true(fabs(r.MT - exact) / exact < 1e-6);
    assert_true(r.MT < 28.125);  /* finite width lowers the arm */
}

static void check_b_finite_width(void **state)
{
    (void)state;
    tt_patch_input in = spinning(10e3, 0.45, 1.5);
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    const double exact = finite_spin_moment(10e3, 0.45, 1.5);
    assert_true(fabs(exact - 2398.35) < 0.005);
    assert_true(fabs(r.MT - exact) / exact < 1e-6);
    assert_true(fabs(r.MT - exact) <= r.err_MT);   /* the estimate bounds the error */
    /* spinning about its centre: no net force */
    assert_true(fabs(r.Fx) < 1e-6 * 10e3 * 0.45 * 1.5);
    assert_true(fabs(r.Fy) < 1e-6 * 10e3 * 0.45 * 1.5);
}

static void check_c_straight_thrust(void **state)
{
    (void)state;
    const double tau = 10e3, b = 0.45, L = 1.5, K = 0.025, i = 0.2;
    tt_patch_input in = {.length = L, .width = b, .belt_speed = 1.0, .ground_speed = 1.0 - i,
                         .yaw_rate = 0.0, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = tau,
                         .tau_max_long = tau, .shear_modulus = K, .tolerance = 1e-6};
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    const double F = b * L * tau * (1.0 - (K / (i * L)) * (1.0 - exp(-i * L / K)));
    assert_true(fabs(F - 6187.50) < 0.005);
    assert_true(fabs(r.Fy - F) / F < 1e-6);
    assert_true(r.MT == 0.0 && r.Fx == 0.0);
    /* the straight limit is continuous: a barely turning track gives the same thrust */
    in.yaw_rate = 1e-9;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    assert_true(fabs(r.Fy - F) / F < 1e-6);
    assert_true(r.MT >= 0.0 && r.MT < 1e-3);
}

static void check_e_coulomb_spin(void **state)
{
    (void)state;
    /* Chinese crawler combine: mu = 0.7, W = 27 440 N, L = 1.35 m. A narrow
     * track spinning about its own centre under Coulomb friction gives
     * mu W_j L/4; both tracks together mu W L/4 = 6482.7 N m. */
    const double mu = 0.7, W = 27440.0, L = 1.35, b = 0.001;
    const double p = 0.5 * W / (b * L);
    tt_patch_input in = spinning(p * mu, b, L);
    in.shear_law = TT_LAW_COULOMB;
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    assert_true(fabs(2.0 * r.MT - 6482.7) / 6482.7 < 1e-5);
}

static void check_reverse_track_is_point_reflection(void **state)
{
    (void)state;
    /* the inner track of a pivot turn is the outer one seen from O rotated
     * by 180 deg. The fast path integrates a reversed track in that forward
     * form, so comparing its two results would only test the bookkeeping:
     * the reference integrates the reversed track as it is. */
    tt_patch_input o = {.length = 1.5, .width = 0.45, .belt_speed = 1.0, .ground_speed = 0.55,
                        .yaw_rate = 0.8148, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 9800,
                        .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-6};
    tt_patch_input i = o;
    i.belt_speed = -o.belt_speed;
    i.ground_speed = -o.ground_speed;
    tt_patch_result ri;
    assert_int_equal(tt_patch_integrate(&i, &ri), TT_OK);
    double ref_o[3], ref_i[3];
    assert_int_equal(reference_patch(&o, ref_o), 0);
    assert_int_equal(reference_patch(&i, ref_i), 0);
    const double F = o.tau_max * o.width * o.length;
    printf("reversed track: reference M_T %.12g / %.12g, F_y %.12g / %.12g\n", ref_o[2], ref_i[2],
           ref_o[1], ref_i[1]);
    /* the identity, from the reference alone: same moment, forces reversed */
    assert_true(fabs(ref_i[2] - ref_o[2]) <= 1e-9 * ref_o[2]);
    assert_true(fabs(ref_i[1] + ref_o[1]) <= 1e-9 * F && fabs(ref_i[0] + ref_o[0]) <= 1e-9 * F);
    /* and the fast path's reversed track to its tolerance */
    assert_true(fabs(ri.MT - ref_i[2]) <= 1e-6 * ref_i[2]);
    assert_true(fabs(ri.Fy - ref_i[1]) <= 1e-6 * F && fabs(ri.Fx - ref_i[0]) <= 1e-6 * F);
}

/* deterministic xorshift: the same box every run */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double uniform(double lo, double hi)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

#define REF_ACCURACY 1e-10   /* relative accuracy the reference integrates to (reference.h) */

/* One case of the randomised box: a brake turn's locked inner track, a
 * pivot's reverse-driven inner track, a general turn's skidding inner
 * track or the outer track of any of those, left or right, under the
 * Janosi-Hanamoto or the Coulomb law; L 0.6-3 m, b 0.1-0.8 m, K 5-60 mm. */
static tt_patch_input random_case(int n)
{
    const double L = uniform(0.6, 3.0), b = uniform(0.1, 0.8), B = b + uniform(0.3, 2.0);
    const double tau = uniform(2e3, 40e3), K = uniform(0.005, 0.06);
    const double Uo = uniform(0.3, 3.0), so = uniform(0.05, 0.9);
    const double Vo = Uo * (1 - so);
    double U, V, Vi;
    const int kind = n % 4;
    if (kind == 0) {            /* brake turn, locked inner track */
        Vi = uniform(0.0, 0.4) * Vo; U = 0.0; V = Vi;
    } else if (kind == 1) {     /* pivot: reverse-driven inner track */
        Vi = -Vo; U = -Uo; V = Vi;
    } else if (kind == 2) {     /* general: skidding inner track */
        const double si = uniform(0.02, 0.8);
        U = uniform(0.05, 0.8) * Vo * (1 - si); V = U / (1 - si); Vi = V;
    } else {                    /* the outer track of any of those */
        Vi = uniform(-1.0, 0.5) * Vo; U = Uo; V = Vo;
    }
    const double w = (Vo - Vi) / B;
    return (tt_patch_input){.length = L, .width = b, .belt_speed = U, .ground_speed = V,
                            .yaw_rate = (n % 8 < 4) ? w : -w,
                            .shear_law = (n % 5 == 0) ? TT_LAW_COULOMB : TT_LAW_JANOSI_HANAMOTO,
                            .tau_max = tau, .tau_max_long = tau, .shear_modulus = K, .tolerance = 1e-6};
}

typedef struct {
    int cases;
    double worst[3];       /* relative errors of Fx, Fy, M_T */
    int worst_case[3];
    size_t evals;
    double worst_ratio;    /* true error / estimated error */
    double worst_closed;   /* closed-form patches against the reference */
    int closed;
} box_stats;

/* The fast path's result r of case n against the reference ref. */
static void judge(const tt_patch_input *in, const tt_patch_result *pr, const double ref[3], int n,
                  box_stats *st)
{
    const tt_patch_result r = *pr;
    st->evals += r.evaluations;
    st->cases++;
    const double got[3] = {r.Fx, r.Fy, r.MT};
    /* the documented accuracy: relative for M_T and F_y (floors of 1 %
     * and 10 % of the natural scale for integrals that vanish by
     * symmetry), F_x to tol times tau b L */
    const double F = in->tau_max * in->width * in->length;
    const double floor_of[3] = {F, 0.1 * F, 0.01 * F * in->length / 4};
    for (int k = 0; k < 3; k++) {
        assert_true(isfinite(got[k]));
        const double e = fabs(got[k] - ref[k]) / fmax(fabs(ref[k]), floor_of[k]);
        if (e > st->worst[k]) { st->worst[k] = e; st->worst_case[k] = n; }
    }
    assert_true(r.MT >= 0.0);
    /* the estimate is what the tolerance is checked against: it must
     * bound the true error of every integral, not just on average. The
     * true error is known to the reference's accuracy (1e-10 relative,
     * REF_ACCURACY), which is what the closed form of a fully mobilised
     * patch (a locked belt, the Coulomb law) is checked to: its own
     * estimate is rounding, far below that. */
    const double est[3] = {r.err_Fx, r.err_Fy, r.err_MT};
    for (int k = 0; k < 3; k++) {
        const double e_ref = REF_ACCURACY * fmax(fabs(ref[k]), floor_of[k]);
        const double q = fmax(fabs(got[k] - ref[k]) - e_ref, 0.0) / est[k];
        if (q > st->worst_ratio) st->worst_ratio = q;
        if (r.evaluations == 0) {       /* the closed form */
            st->closed++;
            st->worst_closed = fmax(st->worst_closed, fabs(got[k] - ref[k]) / fmax(fabs(ref[k]), floor_of[k]));
        }
    }
}

/* The fast path against the reference for case n. */
static void compare_with_reference(const tt_patch_input *in, int n, box_stats *st)
{
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(in, &r), TT_OK);
    double ref[3];
    assert_int_equal(reference_patch(in, ref), 0);
    judge(in, &r, ref, n, st);
}

static void report_box(const char *what, const box_stats *st)
{
    printf("%s over %d cases: worst relative error Fx %.2e (case %d), "
           "Fy %.2e (case %d), M_T %.2e (case %d); mean %zu evaluations\n",
           what, st->cases, st->worst[0], st->worst_case[0], st->worst[1], st->worst_case[1], st->worst[2],
           st->worst_case[2], st->evals / (size_t)st->cases);
    printf("%s: worst true/estimated error ratio %.3f\n", what, st->worst_ratio);
    for (int k = 0; k < 3; k++)
        assert_true(st->worst[k] <= 1e-6);
    assert_true(st->worst_ratio <= 1.0);
}

static void fast_path_matches_reference(void **state)
{
    (void)state;
    box_stats st = {0};
    for (int n = 0; n < 240; n++) {
        const tt_patch_input in = random_case(n);
        compare_with_reference(&in, n, &st);
    }
    report_box("patch vs reference", &st);
    printf("%d closed-form patches (locked belt or Coulomb law): worst relative difference from "
           "the reference %.2e\n", st.closed / 3, st.worst_closed);
    assert_true(st.closed > 0 && st.worst_closed <= 10 * REF_ACCURACY);
}

/* Fully mobilised patches (a locked belt, the Coulomb and Kitano-Jyozaki
 * laws) are integrated in closed form: against the reference for all four
 * integrals, with the turning centre ahead of or behind the track centre,
 * V_s = 0 inside, on the edge and outside the patch, either yaw sense, and
 * the anisotropic Kitano-Jyozaki strengths; and V_s = 0 so far outside that
 * the corner terms cancel (the cubature takes over, as accurate). */
static void closed_form_matches_reference(void **state)
{
    (void)state;
    static const struct { double U, v, w, s0; int law; double tl; } cases[] = {
        {0.0, 0.05, 0.37, 0.0, TT_LAW_JANOSI_HANAMOTO, 1.0},    /* brake inner track */
        {0.0, 0.05, 0.37, 0.21, TT_LAW_JANOSI_HANAMOTO, 1.0},   /* E4: centre ahead */
        {0.0, -0.04, -0.9, -0.3, TT_LAW_WONG_MU, 1.0},           /* right turn, centre behind */
        {0.0, 0.2, 0.8898, 0.1, TT_LAW_JANOSI_HANAMOTO, 1.0},   /* V_s = 0 on the edge */
        {0.0, 0.6, 0.37, 0.0, TT_LAW_JANOSI_HANAMOTO, 1.0},     /* V_s = 0 outside */
        {1.0, 0.55, 0.37, 0.05, TT_LAW_COULOMB, 1.0},            /* driven belt, Coulomb */
        {-1.0, -0.7, 1.04, 0.0, TT_LAW_COULOMB, 1.0},            /* pivot inner, Coulomb */
        {1.0, 0.8, 0.3, 0.02, TT_LAW_KITANO_JYOZAKI, 0.55},      /* anisotropic */
        {0.0, 400.0, 0.37, 0.0, TT_LAW_JANOSI_HANAMOTO, 1.0},   /* far outside: cubature */
    };
    for (size_t n = 0; n < sizeof cases / sizeof cases[0]; n++) {
        tt_patch_input in = {.length = 1.5, .width = 0.45, .belt_speed = cases[n].U,
                             .ground_speed = cases[n].v, .yaw_rate = cases[n].w,
                             .offset = cases[n].s0, .shear_law = cases[n].law, .tau_max = 9800,
                             .tau_max_long = 9800 * cases[n].tl, .shear_modulus = 0.025,
                             .tolerance = 1e-6};
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        double ref[4];
        assert_int_equal(reference_patch_n(&in, ref, 4), 0);
        const double got[4] = {r.Fx, r.Fy, r.MT, r.Mlong};
        const double est[4] = {r.err_Fx, r.err_Fy, r.err_MT, r.err_Mlong};
        const double F = 9800 * 0.45 * 1.5;
        const double floor_of[4] = {F, 0.1 * F, 0.01 * F * 1.5 / 4, F * 1.5 / 4};
        double worst = 0.0;
        for (int k = 0; k < 4; k++) {
            const double e = fabs(got[k] - ref[k]) / fmax(fabs(ref[k]), floor_of[k]);
            worst = fmax(worst, e);
            assert_true(fabs(got[k] - ref[k]) <= est[k] + REF_ACCURACY * fmax(fabs(ref[k]), floor_of[k]));
        }
        printf("    case %zu: %zu evaluations, worst relative difference %.1e\n", n, r.evaluations,
               worst);
        assert_true(worst <= (r.evaluations == 0 ? 10 * REF_ACCURACY : 1e-6));
        assert_true((r.evaluations == 0) == (n + 1 < sizeof cases / sizeof cases[0]));
    }
}

/* The derivatives with respect to the ground speed, the yaw rate and the
 * offset come from the same cubature as the values (docs/model.md §8):
 * against central differences of tight integrals, over the closed form
 * (a locked belt, the Coulomb law), the closed form plus the cubature of
 * e^(-j/K) (driven belts turning less than once), the whole integrand
 * (a belt whose ground path turns many times), a reverse-driven track, an
 * offset turning centre and a right turn. A wrong term is off by a
 * quantity of the order of the integral itself; the differences of
 * 1e-10 integrals over a step of 1e-5 are good to about 1e-5 of it. */
static void derivatives_match_differences(void **state)
{
    (void)state;
    static const struct { const char *what; double U, v, w, s0; int law; } cases[] = {
        {"brake outer, slip 0.45", 1.0, 0.55, 0.37, 0.0, TT_LAW_JANOSI_HANAMOTO},
        {"brake outer, slip 0.15, V_s = 0 near", 1.0, 0.85, 0.5926, 0.0, TT_LAW_JANOSI_HANAMOTO},
        {"pivot outer, cone inside, offset", 1.0, 0.7, 1.037, -0.03, TT_LAW_JANOSI_HANAMOTO},
        {"pivot inner, reverse-driven", -1.0, -0.7, 1.037, 0.0, TT_LAW_JANOSI_HANAMOTO},
        {"right turn, offset", 1.0, 0.55, -0.37, 0.04, TT_LAW_JANOSI_HANAMOTO},
        {"many turns of the ground path", 0.0257, 0.0452, 0.5156, 0.0, TT_LAW_JANOSI_HANAMOTO},
        {"locked belt, offset, right turn", 0.0, 0.05, -0.4, 0.1, TT_LAW_JANOSI_HANAMOTO},
        {"Coulomb, offset", 1.0, 0.55, 0.37, 0.05, TT_LAW_COULOMB},
    };
    const double h = 1e-5;
    for (size_t n = 0; n < sizeof cases / sizeof cases[0]; n++) {
        tt_patch_input in = {.length = 1.5, .width = 0.45, .belt_speed = cases[n].U,
                             .ground_speed = cases[n].v, .yaw_rate = cases[n].w,
                             .offset = cases[n].s0, .shear_law = cases[n].law, .tau_max = 9800,
                             .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-10,
                             .derivatives = true};
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        assert_true(r.has_derivatives);
        const double F = 9800 * 0.45 * 1.5, scale[4] = {F, F, F * 1.5, F * 1.5};
        double worst = 0.0;
        for (int k = 0; k < TT_PATCH_NDIR; k++) {
            tt_patch_input a = in, b = in;
            a.derivatives = b.derivatives = false;
            double *pa[3] = {&a.ground_speed, &a.yaw_rate, &a.offset};
            double *pb[3] = {&b.ground_speed, &b.yaw_rate, &b.offset};
            *pa[k] += h;
            *pb[k] -= h;
            tt_patch_result ra, rb;
            assert_int_equal(tt_patch_integrate(&a, &ra), TT_OK);
            assert_int_equal(tt_patch_integrate(&b, &rb), TT_OK);
            const double fd[4] = {(ra.Fx - rb.Fx) / (2 * h), (ra.Fy - rb.Fy) / (2 * h),
                                  (ra.MT - rb.MT) / (2 * h), (ra.Mlong - rb.Mlong) / (2 * h)};
            const double an[4] = {r.dFx[k], r.dFy[k], r.dMT[k], r.dMlong[k]};
            for (int i = 0; i < 4; i++) {
                assert_true(isfinite(an[i]));
                worst = fmax(worst, fabs(an[i] - fd[i]) / scale[i]);
            }
        }
        /* at a loose tolerance, the derivatives' error estimates bound
         * their error (against the tight ones, far more accurate) */
        tt_patch_input loose = in;
        loose.tolerance = 1e-5;
        tt_patch_result rl;
        assert_int_equal(tt_patch_integrate(&loose, &rl), TT_OK);
        double ratio = 0.0;
        for (int k = 0; k < TT_PATCH_NDIR; k++) {
            const double got[4] = {rl.dFx[k], rl.dFy[k], rl.dMT[k], rl.dMlong[k]};
            const double est[4] = {rl.err_dFx[k], rl.err_dFy[k], rl.err_dMT[k], rl.err_dMlong[k]};
            const double ref[4] = {r.dFx[k], r.dFy[k], r.dMT[k], r.dMlong[k]};
            for (int i = 0; i < 4; i++) {
                const double e = fmax(fabs(got[i] - ref[i]) - 1e-7 * scale[i], 0.0);
                ratio = fmax(ratio, e / fmax(est[i], 1e-300));
            }
        }
        printf("    %-38s %6zu evaluations, |derivative - difference| <= %.1e of the scale; at 1e-5 "
               "true/estimated derivative error %.3f\n", cases[n].what, r.evaluations, worst, ratio);
        assert_true(worst <= 1e-5);
        assert_true(ratio <= 1.0);
    }
    /* without asking, none */
    tt_patch_input in = {.length = 1.5, .width = 0.45, .belt_speed = 1.0, .ground_speed = 0.55,
                         .yaw_rate = 0.37, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 9800,
                         .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-6};
    tt_patch_result r;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    assert_false(r.has_derivatives);
}

/* ---- a pressure varying along the track (docs/model.md §12) ---------------- */

static tt_pressure profile(int model, int wheels, double L, double e)
{
    tt_pressure p;
    assert_int_equal(tt_pressure_solve(model, wheels, L, e, &p), TT_OK);
    return p;
}

/* Full slip in straight running under a Coulomb law: every element slides
 * backwards at the belt speed, so the thrust is mu times the load carried,
 * whatever its distribution: F_y = mu p_m b L = mu W_j. */
static void coulomb_thrust_is_mu_times_load(void **state)
{
    (void)state;
    const double L = 1.5, b = 0.45, mu = 0.6, pm = 24.7e3;
    const struct { int model, wheels; double e; } cases[] = {
        {TT_PRESSURE_LINEAR, 0, 0.2},    /* full contact */
        {TT_PRESSURE_LINEAR, 0, -0.5},   /* front lifted */
        {TT_PRESSURE_LINEAR, 0, 0.4},    /* rear lifted */
        {TT_PRESSURE_WHEELS, 5, 0.0},
        {TT_PRESSURE_WHEELS, 4, 0.1},
        {TT_PRESSURE_WHEELS, 6, -0.45},  /* wheels, partial contact */
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        tt_patch_input in = {.length = L, .width = b, .belt_speed = 1.0, .ground_speed = 0.0,
                             .yaw_rate = 0.0, .shear_law = TT_LAW_COULOMB, .tau_max = mu * pm,
                             .tau_max_long = mu * pm, .tolerance = 1e-8,
                             .pressure = profile(cases[k].model, cases[k].wheels, L, cases[k].e)};
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        assert_true(fabs(r.Fy - mu * pm * b * L) <= 1e-8 * mu * pm * b * L);
        /* its moment about the track's lateral axis: the load moment, mu W e */
        assert_true(fabs(r.Mlong) <= 1e-7 * mu * pm * b * L * b);
    }
}

/* Janosi-Hanamoto thrust of a straight-running track under a linear
 * pressure, in closed form: with j = i (y_e - y) and t = y_e - y over the
 * contact length l, lambda = K/i, tau(y) = alpha + beta y,
 *   F = b [ (alpha + beta y_e)(l - lambda (1 - e^(-l/lambda)))
 *           - beta (l^2/2 - lambda^2 + lambda (l + lambda) e^(-l/lambda)) ]. */
static void janosi_thrust_under_linear_pressure(void **state)
{
    (void)state;
    const double L = 1.5, b = 0.45, K = 0.025, i = 0.2, c = 4140.0, pm = 24.7e3, tf = tan(13.0 * M_PI / 180);
    const double es[] = {0.2, -0.2, 0.4, -0.4};   /* full contact both ways; rear, front lifted */
    for (size_t k = 0; k < sizeof es / sizeof es[0]; k++) {
        const tt_pressure pr = profile(TT_PRESSURE_LINEAR, 0, L, es[k]);
        tt_patch_input in = {.length = L, .width = b, .belt_speed = 1.0, .ground_speed = 1.0 - i,
                             .yaw_rate = 0.0, .shear_law = TT_LAW_JANOSI_HANAMOTO,
                             .tau_max = c + pm * tf, .tau_max_long = c + pm * tf, .shear_modulus = K,
                             .tolerance = 1e-9, .pressure = pr, .tau_cohesion = c};
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        /* tau(y) = c + pm tan(phi) (a + k (y - y0)) */
        const double beta = pm * tf * pr.k, alpha = c + pm * tf * (pr.a - pr.k * pr.y0);
        const double ye = pr.hi, l = pr.hi - pr.lo, lam = K / i, ex = exp(-l / lam);
        const double F = b * ((alpha + beta * ye) * (l - lam * (1.0 - ex)) -
                              beta * (0.5 * l * l - lam * lam + lam * (l + lam) * ex));
        assert_true(fabs(r.Fy - F) <= 2e-9 * F);
        assert_true(fabs(r.Fy - F) <= r.err_Fy);
    }
    /* a front-loaded track pulls less than a rear-loaded one: its most
     * loaded part has slid the least (Wong's result for the tractive effort) */
    tt_patch_result fr, rr;
    tt_patch_input in = {.length = L, .width = b, .belt_speed = 1.0, .ground_speed = 1.0 - i,
                         .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = c + pm * tf,
                         .tau_max_long = c + pm * tf, .shear_modulus = K, .tolerance = 1e-8,
                         .tau_cohesion = c};
    in.pressure = profile(TT_PRESSURE_LINEAR, 0, L, 0.2);
    assert_int_equal(tt_patch_integrate(&in, &fr), TT_OK);
    in.pressure = profile(TT_PRESSURE_LINEAR, 0, L, -0.2);
    assert_int_equal(tt_patch_integrate(&in, &rr), TT_OK);
    assert_true(fr.Fy < rr.Fy);
}

/* The moment of a linearly varying Coulomb friction over a narrow track
 * that turns about the point y = s0 on it (locked, its centre line still):
 * tau_x = tau(y) sign(y - s0), so with tau = mu p_m (1 + k y)
 *   M_T = mu p_m b [F(L/2) + F(-L/2) - 2 F(s0)],  F(y) = y^2/2 + k y^3/3
 *       = mu p_m b (L^2/4 - s0^2 - 2 k s0^3/3).
 * About the centre (s0 = 0) the linear part cancels: the uniform value. */
static void coulomb_moment_of_linear_friction(void **state)
{
    (void)state;
    const double L = 1.5, b = 0.001, mu = 0.5, pm = 24.7e3;
    const double offsets[] = {0.0, 0.3, -0.25};
    for (size_t k = 0; k < sizeof offsets / sizeof offsets[0]; k++) {
        const double s0 = offsets[k];
        const tt_pressure pr = profile(TT_PRESSURE_LINEAR, 0, L, 0.2);
        tt_patch_input in = {.length = L, .width = b, .belt_speed = 0.0, .ground_speed = 0.0,
                             .yaw_rate = 0.4, .offset = s0, .shear_law = TT_LAW_COULOMB,
                             .tau_max = mu * pm, .tau_max_long = mu * pm, .tolerance = 1e-9,
                             .pressure = pr};
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        const double M = mu * pm * b * (0.25 * L * L - s0 * s0 - 2.0 * pr.k * s0 * s0 * s0 / 3.0);
        assert_true(fabs(r.MT - M) <= 1e-5 * M);     /* b = 1 mm: the narrow-track limit */
    }
}

/* A profile with a vanishing load moment is the uniform one, continuously:
 * e = 1e-12 L changes M_T and F_y by O(1e-12). */
static void linear_pressure_tends_to_uniform(void **state)
{
    (void)state;
    tt_patch_input in = {.length = 1.5, .width = 0.45, .belt_speed = 1.0, .ground_speed = 0.55,
                         .yaw_rate = 0.37, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 9800,
                         .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-6,
                         .tau_cohesion = 4140};
    tt_patch_result u, l;
    assert_int_equal(tt_patch_integrate(&in, &u), TT_OK);
    in.pressure = profile(TT_PRESSURE_LINEAR, 0, 1.5, 1.5e-12);
    assert_false(tt_pressure_is_uniform(&in.pressure));
    assert_int_equal(tt_patch_integrate(&in, &l), TT_OK);
    /* the uniform patch takes the fully mobilised part in closed form
     * (docs/model.md §8), the varying one the cubature of all of it: they
     * agree inside each other's error estimates, and to the tolerance */
    assert_true(fabs(l.MT - u.MT) <= l.err_MT + u.err_MT);
    assert_true(fabs(l.Fy - u.Fy) <= l.err_Fy + u.err_Fy);
    assert_true(fabs(l.MT - u.MT) <= 1e-6 * u.MT);
    assert_true(fabs(l.Fy - u.Fy) <= 1e-6 * fabs(u.Fy));
    /* and e = 0 is the uniform profile itself */
    in.pressure = profile(TT_PRESSURE_LINEAR, 0, 1.5, 0.0);
    assert_true(tt_pressure_is_uniform(&in.pressure));
}

/* The pivot turn's inner track is the outer one turned about O: with the
 * loads' resultants both ahead (a CG offset) the inner track at +e is the
 * outer one at -e, bit for bit. */
static void reverse_track_mirrors_its_pressure(void **state)
{
    (void)state;
    tt_patch_input o = {.length = 1.5, .width = 0.45, .belt_speed = 1.0, .ground_speed = 0.55,
                        .yaw_rate = 0.8148, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 9800,
                        .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-6,
                        .tau_cohesion = 4140};
    tt_patch_input i = o;
    i.belt_speed = -o.belt_speed;
    i.ground_speed = -o.ground_speed;
    for (int model = TT_PRESSURE_LINEAR; model <= TT_PRESSURE_WHEELS; model++) {
        o.pressure = profile(model, 5, 1.5, -0.3);
        i.pressure = profile(model, 5, 1.5, 0.3);
        tt_patch_result ro, ri, rf;
        assert_int_equal(tt_patch_integrate(&o, &ro), TT_OK);
        assert_int_equal(tt_patch_integrate(&i, &ri), TT_OK);
        assert_true(ro.MT == ri.MT && ro.Fy == -ri.Fy && ro.Fx == -ri.Fx);
        /* the same load ahead on both tracks is not symmetric */
        o.pressure = i.pressure;
        assert_int_equal(tt_patch_integrate(&o, &rf), TT_OK);
        assert_true(fabs(rf.MT - ri.MT) > 1e-4 * ri.MT);
    }
}

/* The same box with the pressure varying along the track: linear up to
 * well into partial contact, or 1-8 road wheels on a trend, with 0-80 % of
 * the strength from cohesion. */
static void fast_path_matches_reference_with_varying_pressure(void **state)
{
    (void)state;
    box_stats st = {0};
    int partial = 0;
    for (int n = 0; n < 120; n++) {
        tt_patch_input in = random_case(n);
        const int model = (n % 3 == 0) ? TT_PRESSURE_LINEAR : TT_PRESSURE_WHEELS;
        const int wheels = 1 + (int)uniform(0.0, 8.0);
        in.pressure = profile(model, wheels, in.length, uniform(-0.35, 0.35) * in.length);
        in.tau_cohesion = in.shear_law == TT_LAW_COULOMB ? 0.0 : uniform(0.0, 0.8) * in.tau_max;
        partial += in.pressure.hi - in.pressure.lo < in.length;
        compare_with_reference(&in, n, &st);
    }
    printf("varying pressure: %d of %d cases in partial contact\n", partial, st.cases);
    assert_true(partial > 10);
    report_box("varying pressure, patch vs reference", &st);
}

static void tighter_tolerance_is_honoured(void **state)
{
    (void)state;
    tt_patch_input in = {.length = 1.5, .width = 0.45, .belt_speed = 1.0, .ground_speed = 0.55,
                         .yaw_rate = 0.37, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 9800,
                         .tau_max_long = 9800, .shear_modulus = 0.025, .tolerance = 1e-9};
    tt_patch_result r;
    double ref[3];
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    assert_int_equal(reference_patch(&in, ref), 0);
    assert_true(fabs(r.MT - ref[2]) / ref[2] < 1e-9);
    assert_true(fabs(r.Fy - ref[1]) / ref[1] < 1e-9);
    /* and a cap too small to reach the tolerance says so, keeping the estimate */
    in.max_evaluations = 100;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_ERR_ACCURACY);
    assert_true(r.err_MT > 0.0 && isfinite(r.MT));
}

/* An integral started from the final boxes of one at nearby inputs
 * (tt_patch_input.reuse): over the randomised box, each case integrated
 * afresh, then twice more from the boxes it left, at inputs moved as a
 * sweep moves them (the speed, yaw rate, strength and, but for a
 * reverse-driven track, the offset by up to 2e-3) and then further
 * (2e-2). Wherever the integral from the cells' own boxes at the moved
 * inputs is within the tolerance of the reference and its estimate bounds
 * its true error, so is and does the one from the kept boxes (a moved case
 * is a new case: there the fresh one may miss, as in the draws of
 * docs/model.md §10); the kept boxes are used (fewer evaluations than
 * afresh) in most cases; boxes of another tolerance are not, and the result
 * is then the fresh one, bit for bit. */
static void moved(tt_patch_input *in, double d)
{
    in->ground_speed *= 1.0 + uniform(-d, d);
    in->yaw_rate *= 1.0 + uniform(-d, d);
    const double ds = uniform(-d, d) * in->length;
    if (in->belt_speed >= 0.0)  /* (the reference misses its accuracy for a reverse-driven track
                                   with an offset) */
        in->offset += ds;
    const double q = 1.0 + uniform(-d, d);
    in->tau_max *= q;
    in->tau_max_long *= q;
}

/* Kept boxes never take an integral past its cap: where the cap cannot pay
 * for all of them and a split, the integral starts from the cells' own first
 * boxes, exactly as without them (the same value and evaluations), and is cut
 * short with its value (TT_ERR_ACCURACY), not refused. */
static void kept_boxes_stay_within_the_cap(void **state)
{
    (void)state;
    tt_patch_input in = {.length = 2.5, .width = 0.5, .belt_speed = 1.0, .ground_speed = 0.55,
                         .yaw_rate = 0.8, .shear_law = TT_LAW_JANOSI_HANAMOTO, .tau_max = 20e3,
                         .tau_max_long = 20e3, .shear_modulus = 0.025, .tolerance = 1e-8};
    tt_patch_boxes *boxes = tt_patch_boxes_new();
    assert_non_null(boxes);
    tt_patch_result r;
    /* from the smallest cap that pays for the cells' first boxes (a cap
     * below it is spent on them anyway: the budget is the hard limit) */
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    const size_t first = r.cells * 17;
    for (size_t cap = first; cap <= first + 2040; cap += 340) {
        in.ground_speed = 0.55;
        in.reuse = boxes;
        in.max_evaluations = 0;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        const size_t kept = r.regions;
        assert_true(kept * 17 > first);           /* more boxes than the smallest cap can pay */
        in.ground_speed = 0.55 * 1.001;
        in.max_evaluations = cap;
        tt_patch_input fresh = in;
        fresh.reuse = NULL;
        tt_patch_result f, k;
        const tt_status sf = tt_patch_integrate(&fresh, &f);
        const tt_status sk = tt_patch_integrate(&in, &k);
        assert_true(k.evaluations <= cap);
        assert_true(sk == TT_OK || sk == TT_ERR_ACCURACY);
        if ((kept + 2) * 17 > cap) {              /* the kept boxes do not fit: afresh */
            assert_int_equal(sk, sf);
            assert_true(k.MT == f.MT && k.evaluations == f.evaluations);
        }
    }
    tt_patch_boxes_free(boxes);
}

static void kept_boxes_start_a_later_integral(void **state)
{
    (void)state;
    box_stats st = {0};
    tt_patch_boxes *boxes = tt_patch_boxes_new();
    assert_non_null(boxes);
    int used = 0, later = 0, fresh_missed = 0;
    size_t fresh_evals = 0, kept_evals = 0;
    for (int n = 0; n < 240; n++) {
        tt_patch_input in = random_case(n);
        in.reuse = boxes;
        tt_patch_result r;
        assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
        for (int step = 0; step < 2; step++) {
            moved(&in, step == 0 ? 2e-3 : 2e-2);
            tt_patch_input fresh = in;
            fresh.reuse = NULL;
            tt_patch_result f, k;
            assert_int_equal(tt_patch_integrate(&fresh, &f), TT_OK);
            assert_int_equal(tt_patch_integrate(&in, &k), TT_OK);
            double ref[3];
            assert_int_equal(reference_patch(&in, ref), 0);
            box_stats fs = {0}, ks = {0};
            judge(&fresh, &f, ref, n, &fs);
            judge(&in, &k, ref, n, &ks);
            const size_t evals = ks.evals;
            const bool fresh_holds = fs.worst_ratio <= 1.0 && fmax(fmax(fs.worst[0], fs.worst[1]), fs.worst[2]) <= in.tolerance;
            if (!fresh_holds) {
                fresh_missed++;
                printf("    case %d, move %d: afresh true/estimated %.3f, from kept boxes %.3f\n", n,
                       step, fs.worst_ratio, ks.worst_ratio);
                continue;
            }
            /* the worst of those kept */
            st.cases++;
            st.evals += ks.evals;
            for (int j = 0; j < 3; j++)
                if (ks.worst[j] > st.worst[j]) {
                    st.worst[j] = ks.worst[j];
                    st.worst_case[j] = n;
                }
            st.worst_ratio = fmax(st.worst_ratio, ks.worst_ratio);
            if (f.evaluations > 0) {
                later++;
                used += evals < f.evaluations;
                fresh_evals += f.evaluations;
                kept_evals += evals;
            }
        }
    }
    report_box("from kept boxes, patch vs reference", &st);
    printf("from kept boxes: fewer evaluations than afresh in %d of %d cubatures (%zu against %zu); "
           "%d moved cases missed afresh\n", used, later, kept_evals, fresh_evals, fresh_missed);
    assert_true(2 * used > later && kept_evals < fresh_evals && fresh_missed < 10);

    /* boxes of another tolerance do not fit: the fresh result */
    tt_patch_input in = random_case(3);
    in.reuse = boxes;
    tt_patch_result r, f;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    in.tolerance = 1e-7;
    assert_int_equal(tt_patch_integrate(&in, &r), TT_OK);
    tt_patch_input fresh = in;
    fresh.reuse = NULL;
    assert_int_equal(tt_patch_integrate(&fresh, &f), TT_OK);
    assert_true(r.evaluations == f.evaluations && r.MT == f.MT && r.Fy == f.Fy && r.Fx == f.Fx &&
                r.Mlong == f.Mlong && r.err_MT == f.err_MT);
    tt_patch_boxes_free(boxes);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(check_a_narrow_track),
        cmocka_unit_test(check_b_finite_width),
        cmocka_unit_test(check_c_straight_thrust),
        cmocka_unit_test(check_e_coulomb_spin),
        cmocka_unit_test(check_reverse_track_is_point_reflection),
        cmocka_unit_test(tighter_tolerance_is_honoured),
        cmocka_unit_test(fast_path_matches_reference),
        cmocka_unit_test(closed_form_matches_reference),
        cmocka_unit_test(derivatives_match_differences),
        cmocka_unit_test(coulomb_thrust_is_mu_times_load),
        cmocka_unit_test(janosi_thrust_under_linear_pressure),
        cmocka_unit_test(coulomb_moment_of_linear_friction),
        cmocka_unit_test(linear_pressure_tends_to_uniform),
        cmocka_unit_test(reverse_track_mirrors_its_pressure),
        cmocka_unit_test(fast_path_matches_reference_with_varying_pressure),
        cmocka_unit_test(kept_boxes_start_a_later_integral),
        cmocka_unit_test(kept_boxes_stay_within_the_cap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
