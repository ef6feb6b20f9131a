/* test_uncertainty.c — the random numbers (core/rng.c: published splitmix64
 * values, xoshiro256** against an independent implementation, the normal
 * quantile against erfc, fixed bits on every machine), the spreads' text
 * (core/spread.c) and the Monte Carlo (core/uncertainty.c): zero spreads,
 * a result linear in its input (M_d in c) with exact mean, sd and
 * quantiles, truncation, reproducibility, failed samples counted, and the
 * linearised estimate. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include <cmocka.h>

#include "rng.h"
#include "spread.h"
#include "uncertainty.h"

#define DEG (M_PI / 180.0)

static tt_uncertainty_run R, R2;
static tt_uncertainty_summary U;
static tt_sensitivity S;

/* ---- rng ---------------------------------------------------------------------- */

static void splitmix64_published_values(void **state)
{
    (void)state;
    /* Vigna's splitmix64.c from state 0 */
    uint64_t st = 0;
    assert_true(tt_rng_splitmix64(&st) == 0xe220a8397b1dcdafULL);
    assert_true(tt_rng_splitmix64(&st) == 0x6e789e6aa1b965f4ULL);
    assert_true(tt_rng_splitmix64(&st) == 0x06c45d188009454fULL);
}

static void xoshiro_against_independent_implementation(void **state)
{
    (void)state;
    /* computed with a separate Python implementation of xoshiro256**
     * seeded by splitmix64(12345) (arbitrary precision integers) */
    tt_rng g;
    tt_rng_seed(&g, 12345);
    assert_true(tt_rng_next(&g) == 13720838825685603483ULL);
    assert_true(tt_rng_next(&g) == 2398916695208396998ULL);
    assert_true(tt_rng_next(&g) == 17770384849984869256ULL);
    /* a stream is the same as seeding with the skipped splitmix64 state */
    tt_rng a, b;
    tt_rng_seed_stream(&a, 777, 5);
    uint64_t st = 777;
    for (int i = 0; i < 20; i++)
        tt_rng_splitmix64(&st);
    tt_rng_seed(&b, st);
    assert_memory_equal(&a, &b, sizeof a);
    /* uniforms are inside (0, 1) */
    for (int i = 0; i < 100000; i++) {
        const double u = tt_rng_uniform(&g);
        assert_true(u > 0.0 && u < 1.0);
    }
}

static void logarithm_within_two_ulp(void **state)
{
    (void)state;
    tt_rng g;
    tt_rng_seed(&g, 3);
    double worst = 0.0;
    for (int i = 0; i < 200000; i++) {
        const double x = i % 2 ? ldexp(tt_rng_uniform(&g), -(i % 1000)) : 0.5 + tt_rng_uniform(&g);
        const double a = tt_rng_log(x), b = log(x);
        if (b == 0.0)
            continue;
        const double ulp = nextafter(fabs(b), INFINITY) - fabs(b);
        worst = fmax(worst, fabs(a - b) / ulp);
    }
    assert_true(worst <= 2.0);
    assert_true(tt_rng_log(1.0) == 0.0);
    assert_true(isnan(tt_rng_log(-1.0)) && tt_rng_log(0.0) == -INFINITY);
}

static void normal_quantile_inverts_the_cdf(void **state)
{
    (void)state;
    assert_true(tt_rng_normal_quantile(0.5) == 0.0);
    assert_true(fabs(tt_rng_normal_quantile(0.95) - 1.6448536269514722) < 2e-15);
    assert_true(fabs(tt_rng_normal_quantile(0.975) - 1.9599639845400542) < 2e-15);
    assert_true(tt_rng_normal_quantile(0.0625) == -tt_rng_normal_quantile(0.9375));   /* 1 - p exact */
    for (int i = 1; i < 400; i++) {
        const double p = i < 200 ? pow(10.0, -i * 0.1) : (double)(i - 199) / 202.0;
        const double z = tt_rng_normal_quantile(p);
        const double back = 0.5 * erfc(-z / M_SQRT2);
        assert_true(fabs(back - p) <= 1e-13 * p);   /* z to ~1e-16, erfc to its own ulps */
    }
    assert_true(isnan(tt_rng_normal_quantile(1.5)) && tt_rng_normal_quantile(0.0) == -INFINITY);
}

static void same_bits_on_every_machine(void **state)
{
    (void)state;
    /* The first normal deviates of stream 0 of family 2024, as hexadecimal
     * doubles: integer arithmetic, exact conversions, +-*÷, sqrt and the
     * file's own log only, so any IEEE-754 machine gives these bits (the
     * same as an independent Python implementation with its inv_cdf). */
    static const double expect[6] = { -0x1.9752b4e2212abp+0, 0x1.8f02c28af1652p-1, -0x1.75ed8c947b0e6p+0,
                                       -0x1.fdc2bbbf6e72ep-1, 0x1.8078ee4dfe7b3p-1, -0x1.61a57b7f98b45p-1 };
    tt_rng g;
    tt_rng_seed_stream(&g, 2024, 0);
    for (int i = 0; i < 6; i++) {
        const double z = tt_rng_normal(&g);
        if (z != expect[i])
            printf("normal %d: %a\n", i, z);
        assert_true(z == expect[i]);
    }
    assert_true(tt_rng_hash("soil.cohesion") == 0x065ec29ec0154d5cULL);
}

/* ---- spreads ---------------------------------------------------------------------- */

static void spread_text(void **state)
{
    (void)state;
    const tt_param *c = tt_param_find("soil.cohesion"), *K = tt_param_find("soil.shear_modulus");
    double sd;
    tt_spread_kind kind;
    char err[300], buf[96];
    assert_int_equal(tt_spread_parse(c, "0.5 kPa", &sd, &kind, err, sizeof err), TT_OK);
    assert_true(sd == 500.0 && kind == TT_SPREAD_NORMAL);
    assert_int_equal(tt_spread_parse(c, "0.5kPa,uniform", &sd, &kind, err, sizeof err), TT_OK);
    assert_true(sd == 500.0 && kind == TT_SPREAD_UNIFORM);
    assert_int_equal(tt_spread_parse(K, " 4 mm , Normal ", &sd, &kind, err, sizeof err), TT_OK);
    assert_true(sd == 0.004 && kind == TT_SPREAD_NORMAL);
    tt_spread_format(c, 500.0, TT_SPREAD_UNIFORM, buf, sizeof buf);
    assert_string_equal(buf, "0.5 kPa, uniform");
    tt_spread_format(K, 0.004, TT_SPREAD_NORMAL, buf, sizeof buf);
    assert_string_equal(buf, "0.4 cm");
    /* round trip of an awkward value */
    const double odd = 1234.5678901234567;
    tt_spread_format(c, odd, TT_SPREAD_NORMAL, buf, sizeof buf);
    assert_int_equal(tt_spread_parse(c, buf, &sd, &kind, err, sizeof err), TT_OK);
    assert_true(sd == odd);
    tt_spread_describe(c, 500.0, TT_SPREAD_UNIFORM, buf, sizeof buf);
    assert_string_equal(buf, "± 0.5 kPa uniform");

    assert_int_equal(tt_spread_parse(c, "-1 kPa", &sd, &kind, err, sizeof err), TT_ERR_RANGE);
    assert_string_equal(err, "soil.cohesion: spread -1 kPa out of range; allowed 0 ≤ sd ≤ 1000 kPa (the width of "
                             "its range)");
    assert_int_equal(tt_spread_parse(c, "0.5 kpa", &sd, &kind, err, sizeof err), TT_ERR_UNIT);
    assert_string_equal(err, "soil.cohesion: unknown unit 'kpa' for a pressure; use Pa, kPa, MPa, bar or psi (spread)");
    assert_int_equal(tt_spread_parse(c, "0.5 kPa, gauss", &sd, &kind, err, sizeof err), TT_ERR_PARSE);
    assert_string_equal(err, "soil.cohesion: unknown distribution 'gauss'; allowed normal (default), uniform");
    assert_int_equal(tt_spread_parse(tt_param_find("turn.mode"), "1", &sd, &kind, err, sizeof err), TT_ERR_INVALID);
    assert_string_equal(err, "turn.mode: a choice has no spread; spreads are for numeric inputs");
    assert_int_equal(tt_spread_parse(tt_param_find("model.tolerance"), "1e-7", &sd, &kind, err, sizeof err),
                     TT_ERR_INVALID);
    assert_string_equal(err, "model.tolerance: a numerical setting, not an uncertain input");

    tt_spread_set set;
    tt_spread_clear(&set);
    assert_int_equal(tt_spread_count(&set), 0);
    assert_int_equal(tt_spread_assign(&set, c, "0.5 kPa", err, sizeof err), TT_OK);
    assert_int_equal(tt_spread_assign(&set, c, "oops", err, sizeof err), TT_ERR_PARSE);
    assert_true(set.sd[tt_spread_row(c)] == 500.0);     /* unchanged by the error */
    assert_int_equal(tt_spread_count(&set), 1);
}

/* ---- Monte Carlo -------------------------------------------------------------------- */

static void spreads_of(tt_spread_set *set, const char *const *assign)
{
    tt_spread_clear(set);
    char err[300];
    for (size_t i = 0; assign[i]; i += 2)
        assert_int_equal(tt_spread_assign(set, tt_param_find(assign[i]), assign[i + 1], err, sizeof err), TT_OK);
}

static void run_all(const tt_scenario *s, const tt_spread_set *set, size_t n, uint64_t seed)
{
    char err[300] = "";
    assert_int_equal(tt_uncertainty_begin(&R, s, set, n, seed, err, sizeof err), TT_OK);
    assert_int_equal(tt_uncertainty_finish(&R), TT_OK);
    assert_int_equal(tt_uncertainty_sensitivities(&R, &S), TT_OK);
    assert_int_equal(tt_uncertainty_summarise(&R, &S, &U), TT_OK);
}

static void zero_spreads_give_zero_width(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    tt_spread_clear(&set);
    set.sd[tt_spread_row(tt_param_find("soil.cohesion"))] = 0.0;   /* given as 0 */
    for (int e4 = 0; e4 < 2; e4++) {
        s.model.kinematics = e4 ? TT_KIN_PREDICTED : TT_KIN_IMPOSED;
        run_all(&s, &set, 200, 7);
        assert_int_equal(U.count[TT_UNCERTAINTY_SAMPLE_OK], 200);
        for (int k = 0; k < TT_OUT_COUNT; k++) {
            const tt_uncertainty_stat *st = &U.stat[k];
            if (!st->defined)
                continue;
            assert_int_equal(st->n, 200);
            assert_true(st->mean == st->nominal && st->q05 == st->nominal && st->q95 == st->nominal);
            assert_true(st->sd == 0.0 && st->se_mean == 0.0);
            assert_true(st->linearised && st->sd_lin == 0.0 && st->mean_lin == st->nominal);
        }
        tt_uncertainty_end(&R);
    }
}

/* M_d = F_p L^2/4 with F_p = gamma Z^2 N/2 + 2 c Z sqrt(N): linear in c. */
static void linear_result_has_exact_moments(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    const char *const spec[] = { "soil.cohesion", "0.6 kPa", NULL };
    spreads_of(&set, spec);
    const size_t n = 4000;
    run_all(&s, &set, n, 11);
    const double Z = s.turn.sinkage, L = s.vehicle.track_length, g = s.soil.unit_weight;
    const double N = pow(tan(M_PI / 4 + s.soil.friction_angle / 2), 2);
    const double A = 0.5 * g * Z * Z * N * L * L / 4, B = 2 * Z * sqrt(N) * L * L / 4;
    const double sigma = 600.0, mean = A + B * s.soil.cohesion, sd = B * sigma;   /* truncation at c = 0: 7 sd away */
    const tt_uncertainty_stat *st = &U.stat[TT_OUT_MD_OUTER];
    assert_int_equal(st->n, n);
    /* within 4 standard errors of the sampling */
    assert_true(fabs(st->mean - mean) <= 4 * sd / sqrt((double)n));
    assert_true(fabs(st->sd - sd) <= 4 * sd / sqrt(2.0 * (double)(n - 1)));
    /* the normal's quantiles, mean -/+ 1.6449 sd; the standard error of a
     * 5 % quantile is sqrt(0.05 0.95 / n) / phi(1.6449) sd = 2.12 sd / sqrt(n) */
    const double z95 = 1.6448536269514722, se_q = 2.12 * sd / sqrt((double)n);
    assert_true(fabs(st->q05 - (mean - z95 * sd)) <= 4 * se_q);
    assert_true(fabs(st->q95 - (mean + z95 * sd)) <= 4 * se_q);
    /* the linearised estimate is exact here */
    assert_true(fabs(st->sd_lin - sd) <= 1e-6 * sd);
    assert_true(fabs(st->mean_lin - mean) <= 1e-9 * mean);
    assert_true(st->share[tt_spread_row(tt_param_find("soil.cohesion"))] == 1.0);
    printf("M_d: mean %.3f (exact %.3f, se %.3f), sd %.3f (exact %.3f), q05 %.2f (%.2f), q95 %.2f (%.2f)\n",
           st->mean, mean, sd / sqrt((double)n), st->sd, sd, st->q05, mean - z95 * sd, st->q95, mean + z95 * sd);
    /* results that do not depend on c have no spread at all */
    assert_true(U.stat[TT_OUT_TURNING_RADIUS].sd == 0.0);
    tt_uncertainty_end(&R);
}

static void same_seed_same_bits(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    const char *const spec[] = { "soil.cohesion", "0.8 kPa", "soil.friction_angle", "2 deg", "soil.shear_modulus",
                                 "0.5 cm, uniform", NULL };
    spreads_of(&set, spec);
    char err[300];
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, 300, 42, err, sizeof err), TT_OK);
    assert_int_equal(tt_uncertainty_finish(&R), TT_OK);
    /* the same plan stepped in uneven chunks */
    assert_int_equal(tt_uncertainty_begin(&R2, &s, &set, 300, 42, err, sizeof err), TT_OK);
    while (R2.done < R2.samples)
        tt_uncertainty_step(&R2, 1 + R2.done % 7);
    assert_memory_equal(R.values, R2.values, 300 * TT_OUT_COUNT * sizeof(double));
    tt_uncertainty_end(&R2);
    /* another seed differs */
    assert_int_equal(tt_uncertainty_begin(&R2, &s, &set, 300, 43, err, sizeof err), TT_OK);
    assert_int_equal(tt_uncertainty_finish(&R2), TT_OK);
    assert_true(memcmp(R.values, R2.values, 300 * TT_OUT_COUNT * sizeof(double)) != 0);
    tt_uncertainty_end(&R2);
    /* an input's values do not depend on other inputs carrying spreads,
     * nor on the number of samples */
    tt_spread_set only_c;
    const char *const spec_c[] = { "soil.cohesion", "0.8 kPa", NULL };
    spreads_of(&only_c, spec_c);
    assert_int_equal(tt_uncertainty_begin(&R2, &s, &only_c, 50, 42, err, sizeof err), TT_OK);
    for (size_t i = 0; i < 50; i++) {
        tt_scenario a, b;
        tt_uncertainty_draw(&R, i, &a);
        tt_uncertainty_draw(&R2, i, &b);
        assert_true(a.soil.cohesion == b.soil.cohesion);
        assert_true(a.soil.friction_angle != s.soil.friction_angle && b.soil.friction_angle == s.soil.friction_angle);
    }
    tt_uncertainty_end(&R2);
    tt_uncertainty_end(&R);
}

static void truncation_respected(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    s.soil.cohesion = 300.0;
    s.soil.friction_angle = 1.0 * DEG;
    tt_spread_set set;
    const char *const spec[] = { "soil.cohesion", "2 kPa", "soil.friction_angle", "5 deg", "soil.shear_modulus",
                                 "2 cm, uniform", NULL };
    spreads_of(&set, spec);
    char err[300];
    const size_t n = 20000;
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, n, 5, err, sizeof err), TT_OK);
    const tt_uncertainty_input *ic = NULL, *iK = NULL;
    for (size_t j = 0; j < R.inputs; j++) {
        if (!strcmp(R.input[j].param->key, "soil.cohesion"))
            ic = &R.input[j];
        if (!strcmp(R.input[j].param->key, "soil.shear_modulus"))
            iK = &R.input[j];
    }
    assert_non_null(ic);
    assert_non_null(iK);
    if (!ic || !iK)
        return;
    /* the uniform's interval is x -/+ sqrt(3) sd, cut at K > 0 */
    assert_true(iK->lo == 0.0 && fabs(iK->hi - (0.025 + sqrt(3.0) * 0.02)) < 1e-15);
    double sum_c = 0, ss_c = 0, sum_K = 0, ss_K = 0;
    for (size_t i = 0; i < n; i++) {
        tt_scenario d;
        tt_uncertainty_draw(&R, i, &d);
        assert_true(d.soil.cohesion >= 0.0);
        assert_true(d.soil.friction_angle >= 0.0 && d.soil.friction_angle < 60 * DEG);
        assert_true(d.soil.shear_modulus > 0.0 && d.soil.shear_modulus <= iK->hi);
        assert_int_equal(tt_scenario_validate(&d, NULL, 0), 0);
        sum_c += d.soil.cohesion;
        ss_c += d.soil.cohesion * d.soil.cohesion;
        sum_K += d.soil.shear_modulus;
        ss_K += d.soil.shear_modulus * d.soil.shear_modulus;
    }
    const double mc = sum_c / (double)n, sc = sqrt(ss_c / (double)n - mc * mc);
    const double mK = sum_K / (double)n, sK = sqrt(ss_K / (double)n - mK * mK);
    /* the drawn values follow the truncated distributions the run reports */
    assert_true(fabs(mc - ic->mean) < 4 * ic->sd_eff / sqrt((double)n));
    assert_true(fabs(sc - ic->sd_eff) < 4 * ic->sd_eff / sqrt(2.0 * (double)n));
    assert_true(ic->mean > 300.0 + 1000.0);   /* half-normal-like: the mean moves up */
    assert_true(fabs(mK - iK->mean) < 4 * iK->sd_eff / sqrt((double)n));
    assert_true(fabs(sK - iK->sd_eff) < 4 * iK->sd_eff / sqrt(2.0 * (double)n));
    tt_uncertainty_end(&R);
}

static void failed_samples_are_counted(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    /* V_i spread past V_o = 0.55 m/s: part of the samples cannot turn */
    tt_spread_set set;
    const char *const spec[] = { "turn.inner_ground_speed", "0.4 m/s", NULL };
    spreads_of(&set, spec);
    run_all(&s, &set, 400, 9);
    const size_t bad = U.count[TT_UNCERTAINTY_SAMPLE_INVALID];
    assert_true(bad > 10 && bad < 300);
    assert_int_equal(U.count[TT_UNCERTAINTY_SAMPLE_OK] + bad, 400);
    assert_int_equal(U.stat[TT_OUT_T_OUTER].n, 400 - bad);
    for (size_t i = 0; i < 400; i++) {
        tt_scenario d;
        tt_uncertainty_draw(&R, i, &d);
        const bool invalid = tt_scenario_validate(&d, NULL, 0) != 0;
        assert_int_equal(invalid, R.outcome[i] == TT_UNCERTAINTY_SAMPLE_INVALID);
        assert_int_equal(invalid, isnan(R.values[i * TT_OUT_COUNT + TT_OUT_T_OUTER]));
    }
    tt_uncertainty_end(&R);

    /* E4: a running-gear resistance beyond the shear capacity has no steady turn */
    s.model.kinematics = TT_KIN_PREDICTED;
    s.model.motion_resistance = true;
    s.model.sinkage_source = TT_SINKAGE_BEKKER;     /* (the given 8 cm would need too much compaction) */
    s.model.running_gear_coefficient = 0.15;         /* a steady turn up to f = 0.25 */
    const char *const spec_f[] = { "model.running_gear_coefficient", "0.1", NULL };
    spreads_of(&set, spec_f);
    run_all(&s, &set, 24, 3);
    assert_true(U.count[TT_UNCERTAINTY_SAMPLE_NO_TURN] > 0);
    assert_int_equal(U.count[TT_UNCERTAINTY_SAMPLE_OK] + U.count[TT_UNCERTAINTY_SAMPLE_ACCURACY] +
                         U.count[TT_UNCERTAINTY_SAMPLE_NO_TURN] + U.count[TT_UNCERTAINTY_SAMPLE_INVALID] +
                         U.count[TT_UNCERTAINTY_SAMPLE_FAILED],
                     24);
    assert_int_equal(U.stat[TT_OUT_SLIP_OUTER].n,
                     U.count[TT_UNCERTAINTY_SAMPLE_OK] + U.count[TT_UNCERTAINTY_SAMPLE_ACCURACY]);
    tt_uncertainty_end(&R);
}

static void linearised_agrees_for_small_spreads(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    const char *const spec[] = { "soil.cohesion", "0.04 kPa", "soil.friction_angle", "0.1 deg", "vehicle.mass",
                                 "30 kg", "turn.slip_outer", "0.005", NULL };
    spreads_of(&set, spec);
    const size_t n = 2000;
    run_all(&s, &set, n, 21);
    for (int k = TT_OUT_MT_OUTER; k <= TT_OUT_T_INNER; k++) {
        const tt_uncertainty_stat *st = &U.stat[k];
        assert_true(st->linearised);
        /* ~1 % spreads: the model is linear to ~1e-2 of the spread */
        assert_true(fabs(st->sd - st->sd_lin) <= 4 * st->sd_lin / sqrt(2.0 * (double)n) + 0.02 * st->sd_lin);
        assert_true(fabs(st->mean - st->mean_lin) <= 4 * st->sd / sqrt((double)n) + 0.02 * st->sd_lin);
        double share = 0;
        for (size_t j = 0; j < TT_SPREAD_MAX_KEYS; j++)
            share += st->share[j];
        assert_true(fabs(share - 1.0) < 1e-12);
    }
    tt_uncertainty_end(&R);
}

static void inactive_spreads_are_listed_not_sampled(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    const char *const spec[] = { "turn.skid_inner", "0.05", NULL };    /* a brake turn has no skid input */
    spreads_of(&set, spec);
    run_all(&s, &set, 50, 1);
    assert_int_equal(R.inputs, 1);
    assert_false(R.input[0].active);
    assert_true(U.stat[TT_OUT_T_OUTER].sd == 0.0);
    assert_int_equal(U.count[TT_UNCERTAINTY_SAMPLE_OK], 50);
    tt_uncertainty_end(&R);
}

static void plan_errors(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    tt_spread_clear(&set);
    char err[300];
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, 0, 1, err, sizeof err), TT_ERR_RANGE);
    assert_string_equal(err, "samples = 0: out of range; allowed 1 ≤ N ≤ 100000");
    assert_null(R.values);
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, TT_UNCERTAINTY_MAX_SAMPLES + 1, 1, err, sizeof err),
                     TT_ERR_RANGE);
    set.sd[tt_spread_row(tt_param_find("soil.cohesion"))] = -5;
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, 10, 1, err, sizeof err), TT_ERR_RANGE);
    assert_string_equal(err, "soil.cohesion: spread -0.005 kPa out of range; allowed 0 ≤ sd ≤ 1000 kPa (the width of "
                             "its range)");
    tt_spread_clear(&set);
    s.vehicle.track_width = 3.0;
    assert_int_equal(tt_uncertainty_begin(&R, &s, &set, 10, 1, err, sizeof err), TT_ERR_INVALID);
    assert_null(R.values);
}

static void quantile_type_7(void **state)
{
    (void)state;
    const double v[5] = { 1, 2, 3, 4, 10 };
    assert_true(tt_uncertainty_quantile(v, 5, 0.0) == 1 && tt_uncertainty_quantile(v, 5, 1.0) == 10);
    assert_true(tt_uncertainty_quantile(v, 5, 0.5) == 3);
    assert_true(fabs(tt_uncertainty_quantile(v, 5, 0.95) - 8.8) < 1e-12);   /* R: quantile(c(1,2,3,4,10), 0.95) */
    assert_true(fabs(tt_uncertainty_quantile(v, 5, 0.05) - 1.2) < 1e-12);
    assert_true(isnan(tt_uncertainty_quantile(v, 0, 0.5)));
}

/* One sample has a mean but no spread: sd, standard error and quantiles
 * are unknown (NaN), never a confident 0; two samples have them. */
static void one_sample_has_no_spread(void **state)
{
    (void)state;
    tt_scenario s;
    tt_scenario_default(&s);
    tt_spread_set set;
    const char *const spec[] = { "soil.cohesion", "0.8 kPa", NULL };
    spreads_of(&set, spec);
    run_all(&s, &set, 1, 1);
    const tt_uncertainty_stat *t = &U.stat[TT_OUT_T_OUTER];
    assert_int_equal(t->n, 1);
    assert_true(isfinite(t->mean));
    assert_true(isnan(t->sd) && isnan(t->se_mean) && isnan(t->q05) && isnan(t->q95));
    assert_true(t->sd_lin > 0.0);                       /* the linearised estimate stands */
    tt_uncertainty_end(&R);
    run_all(&s, &set, 2, 1);
    t = &U.stat[TT_OUT_T_OUTER];
    assert_true(t->sd > 0.0 && t->q05 < t->q95);
    tt_uncertainty_end(&R);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(one_sample_has_no_spread),
        cmocka_unit_test(splitmix64_published_values),
        cmocka_unit_test(xoshiro_against_independent_implementation),
        cmocka_unit_test(logarithm_within_two_ulp),
        cmocka_unit_test(normal_quantile_inverts_the_cdf),
        cmocka_unit_test(same_bits_on_every_machine),
        cmocka_unit_test(spread_text),
        cmocka_unit_test(zero_spreads_give_zero_width),
        cmocka_unit_test(linear_result_has_exact_moments),
        cmocka_unit_test(same_seed_same_bits),
        cmocka_unit_test(truncation_respected),
        cmocka_unit_test(failed_samples_are_counted),
        cmocka_unit_test(linearised_agrees_for_small_spreads),
        cmocka_unit_test(inactive_spreads_are_listed_not_sampled),
        cmocka_unit_test(plan_errors),
        cmocka_unit_test(quantile_type_7),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
