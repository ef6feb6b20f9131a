/* patch.h — integrals of the shear stress over one track's contact patch,
 * equations (5)-(11) and the numerics of docs/model.md §8.
 *
 * Track-local coordinates: x lateral in [-b/2, b/2] (same direction as the
 * ground X axis), y longitudinal in [-L/2, L/2]. The patch integrator only
 * needs the belt speed U, the ground speed v of the track centre line, the
 * yaw rate omega (omega*X = v + omega*x never needs X itself, so straight
 * running is fine) and the fore-aft offset s0 of the turning centre
 * (0 in the paper's model; extension E4 uses it). */
#ifndef TT_PATCH_H
#define TT_PATCH_H

#include <stdbool.h>
#include <stddef.h>
#include "budget.h"
#include "pressure.h"
#include "status.h"
#include "scenario.h"

/* The final boxes of an integral, which a later integral at nearby inputs
 * may start from instead of the cells' first boxes (docs/model.md §8):
 * caller-owned, empty when new; tt_patch_integrate reads and rewrites it. */
typedef struct tt_patch_boxes tt_patch_boxes;

typedef struct {
    double length, width;   /* L, b (m) */
    double belt_speed;      /* U, m/s signed */
    double ground_speed;    /* v, m/s: ground speed of the track centre line */
    double yaw_rate;        /* omega_s, rad/s signed */
    double offset;          /* s0, m: turning centre at y = s0 (0 in the paper) */
    int shear_law;          /* tt_shear_law */
    double tau_max;         /* c + p tan(phi) (11) or p*mu (5) at the mean pressure p, Pa;
                               lateral for Kitano */
    double tau_max_long;    /* longitudinal strength (Kitano-Jyozaki mu_y(i)*p), else = tau_max */
    tt_pressure pressure;   /* the pressure along the track, p(y) = p shape(y); zero-initialised =
                               uniform (the paper): the strengths above everywhere. Otherwise the
                               strength at y is tau_cohesion + (tau_max - tau_cohesion) shape(y),
                               and there is no contact (no stress) where an end is lifted */
    double tau_cohesion;    /* the part of both strengths that does not grow with p (c of (11)) */
    double shear_modulus;   /* K, m (ignored by the Coulomb-type laws) */
    double tolerance;       /* relative accuracy goal */
    size_t max_evaluations; /* refinement cap of this integral; 0 = default (4e6) */
    tt_budget *budget;      /* NULL, or the solve's budget: the integral spends from it, never
                               beyond it, and polls its cancel callback (budget.h) */
    bool derivatives;       /* also the integrals' derivatives (tt_patch_result.dFx ...) */
    tt_patch_boxes *reuse;  /* NULL, or boxes to start from where they fit this integral's cells
                               (same cells, tolerance and form), which then get its final boxes
                               (emptied if it did not converge or needed no cubature) */
} tt_patch_input;

/* The directions of the derivatives in tt_patch_result: with respect to
 * ground_speed, yaw_rate and offset (the other inputs fixed). */
enum { TT_PATCH_D_SPEED, TT_PATCH_D_YAW, TT_PATCH_D_OFFSET, TT_PATCH_NDIR };

/* A ground path that turns this many times over the patch has valleys of
 * the shear displacement the partition may not all resolve: measured, the
 * error estimate then misses the error in some cases (docs/model.md §9). */
#define TT_PATCH_TURNS_WEAK 2.0

typedef struct {
    double Fx;          /* lateral force on the track, N (9) */
    double Fy;          /* longitudinal force, N: + thrust, - braking */
    double MT;          /* moment of lateral shear resistance about the track centre, >= 0 (9) */
    double Mlong;       /* moment of the longitudinal forces about the track centre line,
                           signed like omega_s (E4 yaw balance) */
    double err_Fx, err_Fy, err_MT, err_Mlong; /* absolute error estimates */
    double rel_error;   /* worst of err/max(|value|, floor) over the four integrals: the
                           measure the tolerance is met in (floors: 1 % of tau b L^2/4 for
                           M_T, 10 % of tau b L for F_y, 100 % for F_x and Mlong) */
    size_t evaluations; /* integrand evaluations used */
    bool capped;        /* stopped short of the tolerance at max_evaluations or the budget */
    double turns;       /* revolutions of a belt element's ground path over the contact,
                           |omega| L/(2 pi |U|) (0 for a locked belt or a rigid-plastic law);
                           from TT_PATCH_TURNS_WEAK on, the error estimate may be too small
                           (docs/model.md §9) */
    size_t cells;       /* cells of the first partition (a star of up to four Duffy triangles
                           around a singular point counts each triangle); 0 in closed form */
    size_t regions;     /* boxes at the end of the adaptive refinement; 0 in closed form */
    /* with input.derivatives: d/d(ground_speed, yaw_rate, offset) of each
     * integral, from the same points and partition as the values, and
     * their absolute error estimates (the embedded rule's, unsharpened; 0
     * for a closed form, exact but for rounding). The refinement follows the
     * values only. has_derivatives is false when they were not asked for or
     * there was no memory. At yaw_rate = 0, dMT is a left turn's. */
    bool has_derivatives;
    double dFx[TT_PATCH_NDIR], dFy[TT_PATCH_NDIR], dMT[TT_PATCH_NDIR], dMlong[TT_PATCH_NDIR];
    double err_dFx[TT_PATCH_NDIR], err_dFy[TT_PATCH_NDIR], err_dMT[TT_PATCH_NDIR],
           err_dMlong[TT_PATCH_NDIR];
} tt_patch_result;

/* Fast adaptive path: Genz-Malik cubature on a partition that puts every
 * non-smooth point at a cell corner (Duffy-mapped) and grades the shear
 * build-up near the leading edge. TT_ERR_ACCURACY if the tolerance was not
 * reached within the evaluation cap or the budget (the result and its
 * error are still set; a budget that ran out says TT_ERR_BUDGET in its
 * stop field); TT_ERR_BUDGET, nothing computed, if the budget cannot pay
 * for the first partition; TT_ERR_CANCELLED if the cancel callback said so. */
tt_status tt_patch_integrate(const tt_patch_input *in, tt_patch_result *out);

/* Empty boxes (NULL: no memory), and their release (NULL is fine). */
tt_patch_boxes *tt_patch_boxes_new(void);
void tt_patch_boxes_free(tt_patch_boxes *b);

/* One evaluation of the integrand at (x, y): out = {tau_x, tau_y, y*tau_x,
 * x*tau_y} (force per area components and their moments). Exposed for the
 * tests' independent reference and for the shear-field plot. */
void tt_patch_stress(const tt_patch_input *in, double x, double y, double *tau_x, double *tau_y);

#endif
