/* rng.c — xoshiro256**, splitmix64 and AS 241 normal deviates (rng.h). */
#include "rng.h"

#include <math.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF   /* a fused a*b+c rounds differently: keep the bits */
#endif

#define GOLDEN_GAMMA 0x9e3779b97f4a7c15ULL   /* splitmix64's increment */

uint64_t tt_rng_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += GOLDEN_GAMMA);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

void tt_rng_seed(tt_rng *g, uint64_t seed)
{
    for (int i = 0; i < 4; i++)
        g->s[i] = tt_rng_splitmix64(&seed);
}

void tt_rng_seed_stream(tt_rng *g, uint64_t family, uint64_t index)
{
    /* splitmix64's state advances by GOLDEN_GAMMA per output (mod 2^64) */
    tt_rng_seed(g, family + 4u * index * GOLDEN_GAMMA);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

uint64_t tt_rng_next(tt_rng *g)
{
    uint64_t *s = g->s;
    const uint64_t result = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double tt_rng_uniform(tt_rng *g)
{
    /* 53 bits, shifted half a step off zero: never 0 or 1, symmetric about 1/2 */
    return ((double)(tt_rng_next(g) >> 11) + 0.5) * 0x1.0p-53;
}

double tt_rng_log(double x)
{
    if (!(x > 0.0))
        return x == 0.0 ? -INFINITY : NAN;
    if (isinf(x))
        return x;
    int e;
    double m = frexp(x, &e);                   /* exact: x = m 2^e, m in [1/2, 1) */
    if (m < 0.70710678118654752440) {          /* m in [sqrt(1/2), sqrt(2)) */
        m *= 2.0;
        e--;
    }
    /* log m = log(1 + f) = 2s + s R(s^2), s = f/(2 + f), |s| <= 0.1716, with
     * R = s^2 (2/3 + 2s^2/5 + 2s^4/7 + ...) converged to 1e-17 at s^24; and
     * since 2s = f - s f, log(1 + f) = f - (f^2/2 - s (f^2/2 + R)), the form
     * of fdlibm's e_log.c that keeps f's own bits in front */
    const double f = m - 1.0;                  /* exact (Sterbenz) */
    const double s = f / (2.0 + f), s2 = s * s;
    double sum = 0.0;
    for (int k = 25; k >= 3; k -= 2)
        sum = sum * s2 + 2.0 / (double)k;
    const double R = s2 * sum, hf = 0.5 * f * f;
    const double log_m = f - (hf - s * (hf + R));
    /* ln 2 split so that e * LN2_HI is exact for |e| < 2^11 */
    static const double LN2_HI = 6.93147180369123816490e-01, LN2_LO = 1.90821492927058770002e-10;
    return (double)e * LN2_HI + ((double)e * LN2_LO + log_m);
}

/* AS 241 (PPND16): rational approximations in |p - 1/2| <= 0.425 and in
 * r = sqrt(-log(min(p, 1 - p))) <= 5 and > 5; coefficients as published,
 * highest power first for Horner's rule. */
static double horner(const double *c, int n, double x)
{
    double v = c[0];
    for (int i = 1; i < n; i++)
        v = v * x + c[i];
    return v;
}

double tt_rng_normal_quantile(double p)
{
    static const double A[8] = { 2.5090809287301226727e+3, 3.3430575583588128105e+4, 6.7265770927008700853e+4,
                                 4.5921953931549871457e+4, 1.3731693765509461125e+4, 1.9715909503065514427e+3,
                                 1.3314166789178437745e+2, 3.3871328727963666080e+0 };
    static const double B[8] = { 5.2264952788528545610e+3, 2.8729085735721942674e+4, 3.9307895800092710610e+4,
                                 2.1213794301586595867e+4, 5.3941960214247511077e+3, 6.8718700749205790830e+2,
                                 4.2313330701600911252e+1, 1.0 };
    static const double C[8] = { 7.74545014278341407640e-4, 2.27238449892691845833e-2, 2.41780725177450611770e-1,
                                 1.27045825245236838258e+0, 3.64784832476320460504e+0, 5.76949722146069140550e+0,
                                 4.63033784615654529590e+0, 1.42343711074968357734e+0 };
    static const double D[8] = { 1.05075007164441684324e-9, 5.47593808499534494600e-4, 1.51986665636164571966e-2,
                                 1.48103976427480074590e-1, 6.89767334985100004550e-1, 1.67638483018380384940e+0,
                                 2.05319162663775882187e+0, 1.0 };
    static const double E[8] = { 2.01033439929228813265e-7, 2.71155556874348757815e-5, 1.24266094738807843860e-3,
                                 2.65321895265761230930e-2, 2.96560571828504891230e-1, 1.78482653991729133580e+0,
                                 5.46378491116411436990e+0, 6.65790464350110377720e+0 };
    static const double F[8] = { 2.04426310338993978564e-15, 1.42151175831644588870e-7, 1.84631831751005468180e-5,
                                 7.86869131145613259100e-4, 1.48753612908506148525e-2, 1.36929880922735805310e-1,
                                 5.99832206555887937690e-1, 1.0 };
    if (!(p >= 0.0 && p <= 1.0))
        return NAN;
    if (p == 0.0)
        return -INFINITY;
    if (p == 1.0)
        return INFINITY;
    const double q = p - 0.5;
    if (fabs(q) <= 0.425) {
        const double r = 0.180625 - q * q;
        return q * horner(A, 8, r) / horner(B, 8, r);
    }
    double r = sqrt(-tt_rng_log(q < 0.0 ? p : 1.0 - p));
    double x;
    if (r <= 5.0) {
        r -= 1.6;
        x = horner(C, 8, r) / horner(D, 8, r);
    } else {
        r -= 5.0;
        x = horner(E, 8, r) / horner(F, 8, r);
    }
    return q < 0.0 ? -x : x;
}

double tt_rng_normal(tt_rng *g)
{
    return tt_rng_normal_quantile(tt_rng_uniform(g));
}

uint64_t tt_rng_hash(const char *text)
{
    uint64_t h = 0xcbf29ce484222325ULL;           /* FNV-1a offset basis */
    for (const unsigned char *c = (const unsigned char *)text; c && *c; c++) {
        h ^= *c;
        h *= 0x100000001b3ULL;                    /* FNV prime */
    }
    return h;
}
