/* pressure.h — the normal pressure along one track's contact patch
 * (docs/model.md §12): the paper's uniform p = W_j/(b L); a linear
 * distribution from the track's fore-aft load moment, with partial contact
 * (the unloaded end lifted) once the pressure would turn negative; and
 * peaks under the road wheels on top of that trend (Wong's sinusoidal
 * multi-peak form).
 *
 * Along the track only: the track's links spread the load across its
 * width, so p(x, y) = p(y) on each track. The profile is a shape,
 * p(y) = p_m shape(y) with p_m = W_j/(b L) the paper's mean pressure, and
 * the shape satisfies, over the contact,
 *     integral shape(y) dy = L,     integral y shape(y) dy = L e,
 * e the fore-aft position of the track's load resultant (+ forward), so the
 * track carries W_j with the load moment W_j e exactly. */
#ifndef TT_PRESSURE_H
#define TT_PRESSURE_H

#include <stdbool.h>
#include "scenario.h"
#include "status.h"

/* Cuts tt_pressure_cuts() may return: every peak and trough of the wheel
 * form and the two ends of a partial contact. */
#define TT_PRESSURE_MAX_CUTS (2 * TT_MAX_ROAD_WHEELS + 2)

typedef struct {
    int model;          /* tt_pressure_model; uniform: shape 1, nothing else is read */
    double length;      /* L, m */
    double centre;      /* e, m: the load resultant's position the profile was solved for */
    double lo, hi;      /* contact [lo, hi] within [-L/2, L/2]; shape 0 outside (lifted) */
    double a, k, y0;    /* trend q(y) = a + k (y - y0) >= 0 on the contact */
    int wheels;         /* n road wheels: q(y) times 1 - cos(2 pi n (y + L/2)/L); 0 = none */
} tt_pressure;

/* The profile of one track with its load resultant at `centre` (m, from
 * the track centre, + forward) on a contact of length L:
 *  - uniform: shape 1 (the paper; centre must then be 0 to be consistent,
 *    but is not checked: the paper's model has no load moment);
 *  - linear: 1 + 12 e y/L^2 while |e| <= L/6, else the triangle on the
 *    contact length 3 (L/2 - |e|) with the far end lifted;
 *  - wheels: the linear trend, re-sloped so that the moment stays L e,
 *    times the peak form; n = 0 wheels is the linear form.
 * A linear or wheel-free profile with e = 0 IS the uniform one and is
 * returned as such (results bit-identical to the paper's). A profile with
 * centre -e is the exact mirror image (y -> -y) of the one with +e.
 * TT_ERR_RANGE when |e| >= L/2 (the load outside the track: it tips). */
tt_status tt_pressure_solve(int model, int wheels, double length, double centre, tt_pressure *out);

/* shape(y) = p(y)/p_m; 0 outside the contact (there is no contact there,
 * so no cohesion either: see tt_pressure_in_contact). */
double tt_pressure_shape(const tt_pressure *p, double y);

/* Whether the track touches the ground at y (a partial contact lifts an end). */
bool tt_pressure_in_contact(const tt_pressure *p, double y);

/* True when the shape is 1 everywhere (the paper's uniform pressure). */
bool tt_pressure_is_uniform(const tt_pressure *p);

/* True when a and b are the same profile. */
bool tt_pressure_same(const tt_pressure *a, const tt_pressure *b);

/* True when b is the mirror image y -> -y of a (same loads assumed). */
bool tt_pressure_is_mirror(const tt_pressure *a, const tt_pressure *b);

/* Lines y = const inside the contact where the integrand changes
 * character: the wheel form's peaks and troughs (between them the shape is
 * monotone, so a cubature cell never spans a period) and the lift-off
 * line. Writes at most max values in increasing order; returns how many. */
int tt_pressure_cuts(const tt_pressure *p, double *cuts, int max);

/* The largest shape value on the contact (for plots and scales). */
double tt_pressure_peak(const tt_pressure *p);

#endif
