/* rng.h — reproducible random numbers for Monte Carlo (uncertainty.c).
 *
 * xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom number
 * generators", ACM TOMS 47(4), 2021), seeded with splitmix64 as its authors
 * recommend, and standard normal deviates by inversion with Wichura's
 * AS 241 (Applied Statistics 37(3), 1988, 477-484; PPND16, ~1e-16).
 *
 * Reproducible on every machine, not only from run to run: the integers
 * are exact, a uniform is (k + 1/2) 2^-53 for a 53-bit k, and the normal
 * uses only +, -, *, / and sqrt (correctly rounded in IEEE 754) and this
 * file's own logarithm (frexp and a series, no libm log whose last bit
 * may differ between libraries). That needs binary64 arithmetic without
 * excess precision (FLT_EVAL_METHOD 0: x86-64, aarch64, ...) and without
 * fused multiply-add contraction, which GCC does not do in ISO C mode
 * (-std=c17) and which rng.c switches off for clang. */
#ifndef TT_RNG_H
#define TT_RNG_H

#include <stdint.h>

typedef struct {
    uint64_t s[4];
} tt_rng;

/* One step of splitmix64 (Steele, Lea and Flood 2014; Vigna's reference code). */
uint64_t tt_rng_splitmix64(uint64_t *state);
/* The state is the next four splitmix64 outputs of `seed`. */
void tt_rng_seed(tt_rng *g, uint64_t seed);
/* Stream `index` of a family: seeded with splitmix64 outputs 4 index + 1 ...
 * 4 index + 4 of the sequence started at `family`, so the streams of one
 * family are disjoint pieces of one splitmix64 sequence and any one of them
 * can be started directly. */
void tt_rng_seed_stream(tt_rng *g, uint64_t family, uint64_t index);
uint64_t tt_rng_next(tt_rng *g);          /* xoshiro256** */
double tt_rng_uniform(tt_rng *g);         /* in (0, 1): (next >> 11 + 1/2) 2^-53 */
double tt_rng_normal(tt_rng *g);          /* standard normal: tt_rng_normal_quantile(uniform) */
/* The standard normal quantile Phi^-1(p) for 0 < p < 1 (AS 241); -inf/+inf at 0/1, NaN outside. */
double tt_rng_normal_quantile(double p);
/* Natural logarithm for x > 0 with only +, -, *, / (within 2 ulp of libm's);
 * NaN for x <= 0 or NaN. Public for the tests. */
double tt_rng_log(double x);
/* FNV-1a, 64 bits: a stable number from a text (a parameter key). */
uint64_t tt_rng_hash(const char *text);

#endif
