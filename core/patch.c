/* patch.c — integrals over one track's contact patch, (9)-(10), with the
 * error control of docs/model.md §8.
 *
 * Why the partition matters. The integrand is smooth except
 *   - at the point where the sliding velocity vanishes (V_s = 0: x = x*,
 *     y = s0): the direction of the stress jumps there;
 *   - at the point where the shear displacement returns to zero (j = 0)
 *     away from the leading edge: |j| has a cone there. Solving
 *     Rot(theta)(X, y - s0) = (X, y_e - s0) shows it lies on the line
 *     y = 2 s0 - y_e (the trailing edge when s0 = 0) at
 *     omega X0 = U phi / tan(phi), phi = omega (y_e - s0)/U;
 *   - in the boundary layer behind the leading edge, where the shear
 *     builds up over a length ~ K U/|V_s| (smooth but steep).
 * The patch is cut into cells (a cut between two singular points, a
 * geometric grading behind the leading edge). The cell holding a singular
 * point P is covered by a star of triangles with apex P, each Duffy-mapped
 * from the unit square, which turns the homogeneous singularities into
 * smooth integrands (around the j = 0 cone itself, with a map matched to
 * the cone: cone_map). Every cell is then integrated with the adaptive
 * Genz-Malik 7/5 rule (17 points per 2-D box, the degree-5 rule embedded
 * as error estimate), always subdividing the box with the worst error
 * until all four integrals meet the tolerance. An integral nearby (the
 * next point of a sweep) may start from the final boxes of this one
 * instead of the cells' first boxes (tt_patch_boxes, "the final boxes,
 * kept" below).
 *
 * The fully mobilised part in closed form. The stress is
 * tau (1 - e^(-j/K)) times the direction opposite V_s; the part tau times
 * the direction has a closed form over the rectangle (closed_form below),
 * so the cubature only integrates -tau e^(-j/K) times the direction, which
 * lives in the leading-edge layer and around the cone and is ~0 elsewhere:
 * the direction field's variation (steep near V_s = 0) no longer costs
 * cubature anywhere it is fully mobilised. Done where the ground path turns
 * less than once over the patch (omega L/U < 2 pi); beyond that j has a
 * valley per revolution, cut by the partition ("ridges"), and the whole
 * integrand is integrated.
 *
 * Derivatives. On request the integrals' derivatives with respect to the
 * ground speed v, the yaw rate omega and the offset s0 come from the same
 * points and partition (forward mode through the integrand, and the
 * derivative of the closed form): the integrand is continuous across the
 * cuts, which move with the parameters, so there are no boundary terms,
 * and the Duffy stars around V_s = 0 also absorb the 1/r of the
 * direction's derivative. Each gets the embedded rule's error estimate;
 * the refinement follows the values only. */
#include "patch.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "shear.h"

#define NCOMP 4            /* Fx, Fy, y*tau_x, x*tau_y */
#define NDIR 3             /* derivative directions: v, omega, s0 */
#define NDER (NDIR * NCOMP)
#define MAX_BREAKS (24 + TT_PRESSURE_MAX_CUTS)
#define NEAR 0.25        /* a singular point this close outside the patch (relative) still shapes it */
#define DEFAULT_MAX_EVALS 4000000u
#define TWO_PI 6.283185307179586
/* The remainder e^(-j/K) below this fraction of the tolerance is no
 * feature: a singular point or valley where it has died out needs no cell. */
#define REST_NEGLIGIBLE 1e-2
#define REST_OUTSIDE 1e2        /* the same for a V_s = 0 point outside the patch */
/* j below this fraction of K at a cone apex: the j = 0 cone itself */
#define CONE_J0 1e-3
#define CONE_G_MIN 0.05        /* least fitted fall of a ray (margin included) for the cone map */
#define RIDGE_CUT 0.9           /* of the ridge's line minimum of j behind the cone */
#define LAYER_MIDDLE 1.7320508075688772  /* sqrt(3): the geometric middle of a layer strip */
/* A remainder peak behind the layer this close to the trailing edge (of
 * b), with j/K there at most EDGE_RISE above the peak's, is taken on the
 * edge (rear_peak) */
#define EDGE_NEAR 0.125
#define EDGE_RISE 2.0
#define STAR_REACH 2.0          /* a remainder peak's star cell reaches this far (of b) along y */

/* ---- integrand ------------------------------------------------------------ */

/* A track in canonical form: belt speed U >= 0 (a reverse-driven track is
 * point-reflected, which leaves M_T and the moments unchanged and flips
 * the forces). */
typedef struct {
    double U, v, omega, s0, L, b;
    double tau_lat, tau_long, K;
    double inv_K;                 /* 1/K: the integrand multiplies (a division costs ~15 cycles) */
    tt_shear_belt belt;           /* for the lines y = const (shear.h); U > 0 */
    bool gradual, locked;
    bool rest;                    /* the cubature integrates -e^(-j/K) only: the fully
                                     mobilised part is in closed form */
    double y_edge;                /* leading edge: the front of the contact (L/2 when U > 0) */
    double ylo, yhi;              /* the contact (the patch unless an end is lifted) */
    bool varying;                 /* the pressure, hence the strength, varies along the track */
    tt_pressure pressure;         /* in the input's coordinates: shape at pflip * y */
    double pflip, tau_c;          /* +-1; the strength's pressure-free part */
} canon;

/* The strengths at y of a track whose pressure varies along it: the
 * pressure-free part (cohesion) plus the rest in proportion to p(y). */
static void strength_at(const canon *c, double y, double *tau_lat, double *tau_long)
{
    const double shape = tt_pressure_shape(&c->pressure, c->pflip * y);
    *tau_lat = c->tau_c + (c->tau_lat - c->tau_c) * shape;
    *tau_long = c->tau_c + (c->tau_long - c->tau_c) * shape;
}

/* The integrand at (x, y) for a prepared line y = const (see shear.h):
 * with rest, the remainder -tau e^(-j/K) times the direction only (c->rest:
 * the fully mobilised part is in closed form; then line != NULL and the
 * pressure uniform). Inlined into the rule's loop over its points with
 * rest a constant (gcc would call it, and test rest, the line and the
 * pressure at every point: together 7 % of the instructions of a point). */
__attribute__((always_inline)) static inline void
integrand_on_line(const canon *c, const tt_shear_line *line, double x, double y, double f[NCOMP],
                  bool rest)
{
    const double wx = c->v + c->omega * x;          /* omega*X: ground speed of the belt line */
    const double yr = y - c->s0;
    const double vsx = -c->omega * yr;              /* sliding velocity (docs/model.md §1) */
    const double vsy = wx - c->U;
    const double vs2 = vsx * vsx + vsy * vsy;
    if (vs2 == 0.0) {                               /* V_s = 0 contributes nothing */
        f[0] = f[1] = f[2] = f[3] = 0.0;
        return;
    }
    double mob = 1.0;                               /* rigid-plastic, or locked track */
    if (rest || line) {
        /* (5)/(11): 1 - e^(-j/K); expm1 only where the difference would
         * cancel (j < K/2: 1 - e^(-1/2) loses under one bit), since exp is
         * about half the cost and most of the patch is well mobilised. The
         * remainder (c->rest) is -e^(-j/K). */
        const double jk = tt_shear_line_displacement(line, wx) * c->inv_K;
        if (rest)
            mob = -exp(-jk);
        else
            mob = jk < 0.5 ? -expm1(-jk) : 1.0 - exp(-jk);
    }
    double tau_lat = c->tau_lat, tau_long = c->tau_long;
    if (!rest && c->varying)
        strength_at(c, y, &tau_lat, &tau_long);
    const double inv = 1.0 / sqrt(vs2);
    const double tx = tau_lat * mob * (-vsx) * inv;       /* tau cos(delta), (10) */
    const double ty = tau_long * mob * (-vsy) * inv;      /* tau sin(delta) */
    f[0] = tx;
    f[1] = ty;
    f[2] = y * tx;
    f[3] = x * ty;
}

/* The same with the derivatives df[k*NCOMP + i] of component i with
 * respect to v, omega, s0 (k = 0, 1, 2); the line prepared with
 * tt_shear_line_init_d. */
static void integrand_d_on_line(const canon *c, const tt_shear_line *line, double x, double y,
                                double f[NCOMP], double df[NDER])
{
    const double wx = c->v + c->omega * x;
    const double yr = y - c->s0;
    const double vsx = -c->omega * yr;
    const double vsy = wx - c->U;
    const double vs2 = vsx * vsx + vsy * vsy;
    if (vs2 == 0.0) {
        f[0] = f[1] = f[2] = f[3] = 0.0;
        memset(df, 0, NDER * sizeof *df);
        return;
    }
    double mob = 1.0, e = 0.0;
    double dj[NDIR] = {0.0, 0.0, 0.0};
    if (line) {
        const double jk = tt_shear_line_displacement_d(line, wx, x, dj) * c->inv_K;
        e = exp(-jk);
        mob = c->rest ? -e : (jk < 0.5 ? -expm1(-jk) : 1.0 - e);
    }
    double tau_lat = c->tau_lat, tau_long = c->tau_long;   /* (they do not move with v, omega, s0) */
    if (c->varying)
        strength_at(c, y, &tau_lat, &tau_long);
    const double inv = 1.0 / sqrt(vs2);
    const double ex = -vsx * inv, ey = -vsy * inv;  /* unit vector opposite V_s */
    const double tx = tau_lat * mob * ex;
    const double ty = tau_long * mob * ey;
    f[0] = tx;
    f[1] = ty;
    f[2] = y * tx;
    f[3] = x * ty;
    /* d V_s/d(v, omega, s0) = (0, 1), (-yr, x), (omega, 0); only its part
     * along the normal p = (-e_y, e_x) turns the unit vector:
     * de = (e_y, -e_x) (p . dV_s)/|V_s|; d mob = e^(-j/K) dj/K in both
     * forms of mob */
    const double q[NDIR] = {ex * inv, (ey * yr + ex * x) * inv, -ey * c->omega * inv};
    const double eK = e * c->inv_K;
    const double ax = tau_lat * ex * eK, bx = tau_lat * mob * ey;
    const double ay = tau_long * ey * eK, by = -tau_long * mob * ex;
    for (int k = 0; k < NDIR; k++) {
        const double dtx = ax * dj[k] + bx * q[k];
        const double dty = ay * dj[k] + by * q[k];
        double *d = df + k * NCOMP;
        d[0] = dtx;
        d[1] = dty;
        d[2] = y * dtx;
        d[3] = x * dty;
    }
}

/* NULL when the shear is fully mobilised everywhere (no displacement
 * needed); with derivatives, prepared for them. */
static const tt_shear_line *prepare_line(const canon *c, double y, bool derivs, tt_shear_line *line)
{
    if (!c->gradual || c->locked)
        return NULL;
    if (derivs)
        tt_shear_line_init_d(line, &c->belt, y - c->s0);
    else
        tt_shear_line_init(line, &c->belt, y - c->s0);
    return line;
}

/* The whole integrand at one point (with df, and its derivatives). */
static void integrand(const canon *c, double x, double y, double f[NCOMP], double *df)
{
    tt_shear_line line;
    const tt_shear_line *lp = prepare_line(c, y, df != NULL, &line);
    if (df)
        integrand_d_on_line(c, lp, x, y, f, df);
    else
        integrand_on_line(c, lp, x, y, f, false);
}

static void canonicalise(const tt_patch_input *in, canon *c, double *flip)
{
    const bool reverse = in->belt_speed < 0.0;
    *flip = reverse ? -1.0 : 1.0;
    c->U = fabs(in->belt_speed);
    c->v = reverse ? -in->ground_speed : in->ground_speed;
    c->s0 = reverse ? -in->offset : in->offset;
    c->omega = in->yaw_rate;
    c->L = in->length;
    c->b = in->width;
    c->tau_lat = in->tau_max;
    c->tau_long = in->tau_max_long;
    c->K = in->shear_modulus;
    c->inv_K = in->shear_modulus > 0.0 ? 1.0 / in->shear_modulus : 0.0;
    c->gradual = tt_shear_is_gradual(in->shear_law) && in->shear_modulus > 0.0;
    c->locked = (c->U == 0.0);   /* theta -> infinity: fully mobilised ((6)-(7)) */
    c->rest = false;
    c->varying = !tt_pressure_is_uniform(&in->pressure);
    c->pressure = in->pressure;
    c->pflip = *flip;
    c->tau_c = in->tau_cohesion;
    c->ylo = -0.5 * in->length;
    c->yhi = 0.5 * in->length;
    if (c->varying) {
        /* a lifted end is no contact at all; the belt meets the ground,
         * and starts to shear, at the front of the contact */
        c->ylo = reverse ? -in->pressure.hi : in->pressure.lo;
        c->yhi = reverse ? -in->pressure.lo : in->pressure.hi;
    }
    c->y_edge = c->yhi;
    tt_shear_belt_init(&c->belt, c->U, c->omega, c->y_edge - c->s0);
}

void tt_patch_stress(const tt_patch_input *in, double x, double y, double *tau_x, double *tau_y)
{
    canon c;
    double flip, f[NCOMP];
    canonicalise(in, &c, &flip);
    if (flip * y < c.ylo || flip * y > c.yhi) {      /* lifted off: no contact */
        *tau_x = *tau_y = 0.0;
        return;
    }
    integrand(&c, flip * x, flip * y, f, NULL);
    *tau_x = flip * f[0];
    *tau_y = flip * f[1];
}

/* ---- regions ---------------------------------------------------------------- */

/* fmax(a, b) (the other one where one is NaN), inline: gcc calls libm's
 * fmax, which the refinement loop would call for every box */
static inline double larger(double a, double b)
{
    return a > b || isnan(b) ? a : b;
}

/* The shape of a cone triangle's map in its unit square (cell_map). */
typedef struct {
    double h, tau_a, va, dv, dlen;
    double qa[5], qb[5];
} cone_shape;

/* A cell of the partition: either a plain rectangle, or a triangle with
 * its singular vertex P Duffy-mapped from the unit square:
 *   (x, y) = P + u (A - P) + u s (B - A),  dA = u |det(A-P, B-A)| du ds. */
typedef struct {
    bool duffy;
    int side;                     /* a triangle's side of its cell, 0-3 (kept boxes: cell_kind) */
    double px, py, ax, ay, dx, dy, jac;
    double kappa, ca;             /* radial_map of a remainder peak (kappa 0: none) */
    /* a triangle of the j = 0 cone (cone_ray_at): the side at nearly equal
     * angles seen from P, v = tan(phi/2) = va + t dv (h: P's distance from
     * the side's line, tau_a: A's place on it from the foot, dlen: the
     * side's length), and along the ray to t the fall G(u) = alpha u +
     * beta u^2 with alpha = D(t) qa(t), beta = D(t)^2 qb(t), D the ray's
     * length, qa and qb quartics in t (coefficients from t^0) */
    bool cone;
    cone_shape shape;
} cell_map;

/* ln(1 + a), a > -1, to an absolute error of about an ulp of 1 (not
 * relative to a small result, as log1p): enough for the cone's radial map
 * (cone_radial), whose u is then off by about 1e-16 of the ray's length
 * at any w, and a box's value by as little of the ray's integral. log
 * costs a third fewer instructions and time than log1p (glibc's has a
 * division). radial_map keeps log1p: there it would save 0.3 % of a pivot
 * point and move E4's slips near zero in the golden outputs by round-off
 * (docs/model.md §10). */
static inline double ln_1p(double a)
{
    return log(1.0 + a);
}

/* The radial map of a Duffy triangle whose apex is a peak of the
 * remainder e^(-j/K), which falls along each ray about as e^(-kappa u):
 * the integrand is then u e^(-kappa u) times a smooth function, which
 * bisection towards u = 0 resolves only level by level. The map
 *   x = kappa u = z + ln(1 + z/2),   z = -ln(1 - w (1 - e^(-A)))
 * (A such that x = kappa at w = 1) has du/dw = e^z (1 - e^(-A))
 * (1 + 1/(2 + z))/kappa, so u e^(-kappa u) du is a bounded multiple of
 * dw, linear at the apex and flat towards the side: no exponential is
 * left where the ray falls as assumed (see ray_decay). Returns u and
 * u du/dw for the parameter w in [0, 1]. */
static double radial_map(double kappa, double ca, double w, double *u_dudw)
{
    const double z = -log1p(-w * ca);     /* ca = 1 - e^(-A) */
    const double u = (z + log1p(0.5 * z)) / kappa;
    *u_dudw = u * ca / (kappa * (1.0 - w * ca)) * (1.0 + 1.0 / (2.0 + z));
    return u;
}

static double quartic(const double cf[5], double t)
{
    return cf[0] + t * (cf[1] + t * (cf[2] + t * (cf[3] + t * cf[4])));
}

/* One ray of a cone triangle: where it meets the side (s, and ds/dt of
 * the equal-angle parameter t), and its radial map. */
typedef struct {
    double s, ds_dt, alpha, beta, ca;
} cone_ray;

/* The map of a triangle around the j = 0 cone, a product rule matched to
 * it: |j| grows linearly from P along every ray, at a rate that varies
 * with the direction, and, over a long ray, saturates (the ground path's
 * return to zero is a tent in y). The side is parametrised at equal angles
 * (t), which removes the 1/(distance^2) peak of a side seen at a grazing
 * angle; along each ray the radial map of radial_map is taken in
 * x = G(u), the ray's own fitted fall, instead of kappa u, so that
 * u e^(-G(u)) du is a bounded multiple of dw on every ray. */
/* Where the ray at t meets the side's line: tau (from the foot), the
 * ray's length D and dtau/dt, by the half-angle v = tan(phi/2):
 * tan(phi) = 2v/(1 - v^2), sec(phi) = (1 + v^2)/(1 - v^2). */
static double cone_side(const cone_shape *m, double t, double *D, double *dtau_dt)
{
    const double v = m->va + t * m->dv, v2 = v * v, q = 1.0 / (1.0 - v2);
    *D = m->h * (1.0 + v2) * q;
    *dtau_dt = 2.0 * m->h * (1.0 + v2) * q * q * m->dv;
    return 2.0 * m->h * v * q;
}

static void cone_ray_at(const cone_shape *m, double t, cone_ray *r)
{
    double D, dtau;
    r->s = (cone_side(m, t, &D, &dtau) - m->tau_a) / m->dlen;
    r->ds_dt = dtau / m->dlen;
    const double alpha = D * quartic(m->qa, t), beta = D * D * quartic(m->qb, t);
    /* radial_map's A for x(1) = G(1), to first order; G is rescaled so
     * that x(w = 1) = G(1) exactly (the ray ends at the side) */
    const double G1 = alpha + beta, A = G1 - ln_1p(0.5 * G1);
    const double sc = (A + ln_1p(0.5 * A)) / G1;
    r->alpha = alpha * sc;
    r->beta = beta * sc;
    r->ca = -expm1(-A);
}

/* u and u du/dw at w on the ray: x(w) as in radial_map, u = G^-1(x). */
static double cone_radial(const cone_ray *r, double w, double *u_dudw)
{
    const double z = -ln_1p(-w * r->ca), x = z + ln_1p(0.5 * z);
    const double root = sqrt(r->alpha * r->alpha + 4.0 * r->beta * x);   /* G'(u) */
    const double u = 2.0 * x / (r->alpha + root);
    *u_dudw = u * r->ca / (1.0 - w * r->ca) * (1.0 + 1.0 / (2.0 + z)) / root;
    return u;
}

typedef struct {
    double c[2], h[2];            /* parameter-space box: centre, half widths */
    int map;                      /* index into the cell maps */
    int axis;                     /* axis to split next */
    int slot;                     /* its derivatives in the integrator's store (or -1) */
    int eslot;                    /* its signed R7 - R5 in the integrator's store (or -1) */
    double chg[NCOMP];            /* its share of its parent's change at the split (0: none) */
    double val[NCOMP], err[NCOMP];
    double key;                   /* weighted worst error (heap order) */
} region;

/* The 17 Genz-Malik points of a box in its parameter space (u, s), in the
 * order the rule combines them: centre, the two axes at +-l2 and +-l4,
 * the four corners at l4, the four corners at l5. */
enum { GM_POINTS = 17, GM_LINES = 7 };

typedef struct {
    const canon *c;
    const cell_map *maps;
    double scale[NCOMP];          /* natural magnitudes, to weigh errors */
    double inv_scale[NCOMP];      /* their reciprocals (the boxes' keys and axes multiply) */
    size_t evals;
    /* derivatives (NULL when not asked for): per region slot, the NDER
     * derivatives and their NDER error estimates; a split reuses the
     * parent's slot for one child */
    double (*dstore)[2 * NDER];
    size_t dcount, dcap;
    /* the radial map of the last mapped box: its map, parameters w, and
     * their u and u du/dw */
    const cell_map *map_of;
    double map_w[GM_LINES], map_u[GM_LINES], map_dudw[GM_LINES];
    /* the same for the rays of the last cone triangle's box: the two
     * children of a split along u have the same 7 rays */
    const cell_map *rays_of;
    double ray_t[GM_LINES];
    cone_ray ray[GM_LINES];
    /* when the final boxes are kept (tt_patch_boxes; else NULL): per region
     * slot, the embedded difference R7 - R5 with its sign, which a later
     * integral from the box needs; a split reuses the parent's slot */
    double (*estore)[NCOMP];
    size_t ecount, ecap;
    /* with estore, where a cell has the cone's map: per region slot, the
     * box's 17 points in its triangle's unit square (u, s) and their
     * weights u du/dw ds/dt, which a later integral from the box reuses
     * (kept_box) */
    double (*pstore)[GM_POINTS][3];
} integrator;

/* A slot for a new region's derivatives; -1 if none are kept or there is
 * no memory (then the integrator's dstore is freed and derivatives off). */
static int new_slot(integrator *it)
{
    if (!it->dstore)
        return -1;
    if (it->dcount == it->dcap) {
        const size_t cap = 2 * it->dcap;
        double (*p)[2 * NDER] = realloc(it->dstore, cap * sizeof *p);
        if (!p) {
            free(it->dstore);
            it->dstore = NULL;
            return -1;
        }
        it->dstore = p;
        it->dcap = cap;
    }
    return (int)it->dcount++;
}

/* The same for a region's signed embedded difference (estore). */
static int new_eslot(integrator *it)
{
    if (!it->estore)
        return -1;
    if (it->ecount == it->ecap) {
        double (*p)[NCOMP] = realloc(it->estore, 2 * it->ecap * sizeof *p);
        if (!p) {
            free(it->estore);
            it->estore = NULL;
            return -1;
        }
        it->estore = p;
        if (it->pstore) {
            double (*pp)[GM_POINTS][3] = realloc(it->pstore, 2 * it->ecap * sizeof *pp);
            if (!pp)
                free(it->pstore);
            it->pstore = pp;            /* NULL: no points kept, computed again */
        }
        it->ecap *= 2;
    }
    return (int)it->ecount++;
}

/* Which of the 7 distinct values of u (resp. s) each point has, in the
 * point order above: 0 centre, 1-2 at +-l2, 3-4 at +-l4, 5-6 at +-l5. */
static const int u_line[GM_POINTS] = {0, 1, 2, 3, 4, 0, 0, 0, 0, 4, 4, 3, 3, 6, 6, 5, 5};
static const int s_line[GM_POINTS] = {0, 0, 0, 0, 0, 1, 2, 3, 4, 4, 3, 4, 3, 6, 5, 6, 5};
/* The points line by line (u = const, resp. s = const): line l holds
 * by_u[u_start[l]] .. by_u[u_start[l + 1] - 1]. */
static const int by_u[GM_POINTS] = {0, 5, 6, 7, 8, 1, 2, 3, 11, 12, 4, 9, 10, 15, 16, 13, 14};
static const int u_start[GM_LINES + 1] = {0, 5, 6, 7, 10, 13, 15, 17};
static const int by_s[GM_POINTS] = {0, 1, 2, 3, 4, 5, 6, 7, 10, 12, 8, 9, 11, 14, 16, 13, 15};
static const int s_start[GM_LINES + 1] = {0, 5, 6, 7, 10, 13, 15, 17};
static const int by_point[GM_POINTS] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
static const int point_start[GM_POINTS + 1] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};

/* Evaluate the integrand at the 17 points of one box, whose 7 distinct
 * parameters u and s are u7 and s7 (and, with df, its derivatives).
 * Points on one line y = const share its shear geometry (contact time,
 * hull rotation: about a third of the cost of a point). In a plain box
 * the 17 points lie on 7 lines s = const, and so they do in a Duffy
 * triangle over a horizontal side (B - A along x, so y = P_y + u A_y
 * depends on u alone: 7 lines u = const); a triangle over a vertical side
 * has 17 distinct lines. The values are the same as point by point. */
static void eval_points(integrator *it, const cell_map *m, const double u7[GM_LINES],
                        const double s7[GM_LINES], double f[GM_POINTS][NCOMP],
                        double (*df)[NDER], const double (*known)[3], double (*save)[3])
{
    const canon *c = it->c;
    double x[GM_POINTS], y[GM_POINTS];
    double wt[GM_LINES];          /* the Duffy weight u du/dw |det| of each u */
    double wp[GM_POINTS];         /* a cone triangle's: each point its own */
    if (!m->duffy) {
        for (int q = 0; q < GM_POINTS; q++) {
            x[q] = u7[u_line[q]];
            y[q] = s7[s_line[q]];
        }
    } else if (m->cone) {
        /* the cone's map: each ray (7 distinct s) its own side parameter
         * and radial map, so every point has its own u and weight; a box
         * kept from an integral nearby knows them (the same map: kept_box) */
        double pts[GM_POINTS][3];
        if (!known) {
            /* the two children of a split along u have the same rays */
            bool same = it->rays_of == m;
            for (int l = 0; l < GM_LINES && same; l++)
                same = it->ray_t[l] == s7[l];
            if (!same) {
                for (int l = 0; l < GM_LINES; l++) {
                    it->ray_t[l] = s7[l];
                    cone_ray_at(&m->shape, s7[l], &it->ray[l]);
                }
                it->rays_of = m;
            }
            for (int q = 0; q < GM_POINTS; q++) {
                const cone_ray *r = &it->ray[s_line[q]];
                double w;
                pts[q][0] = cone_radial(r, u7[u_line[q]], &w);
                pts[q][1] = r->s;
                pts[q][2] = w * r->ds_dt;
            }
            known = (const double (*)[3])pts;
        }
        if (save && save != known)
            memcpy(save, known, sizeof pts);
        for (int q = 0; q < GM_POINTS; q++) {
            const double uq = known[q][0], sq = known[q][1];
            wp[q] = known[q][2] * m->jac;          /* dA = u |det| du ds */
            x[q] = m->px + uq * (m->ax + sq * m->dx);
            y[q] = m->py + uq * (m->ay + sq * m->dy);
        }
    } else {
        /* the Duffy parameter u and the weight u du/dw of each u (w is
         * the box's first coordinate) */
        double um[GM_LINES];
        if (m->kappa > 0.0) {
            /* the two children of a split along s have the same u: the
             * radial map (two log1p a value) is done once for both */
            bool same = it->map_of == m;
            for (int l = 0; l < GM_LINES && same; l++)
                same = it->map_w[l] == u7[l];
            if (!same) {
                for (int l = 0; l < GM_LINES; l++) {
                    it->map_w[l] = u7[l];
                    it->map_u[l] = radial_map(m->kappa, m->ca, u7[l], &it->map_dudw[l]);
                }
                it->map_of = m;
            }
            for (int l = 0; l < GM_LINES; l++) {
                um[l] = it->map_u[l];
                wt[l] = it->map_dudw[l] * m->jac;  /* dA = u |det| du ds */
            }
        } else {
            for (int l = 0; l < GM_LINES; l++) {
                um[l] = u7[l];
                wt[l] = u7[l] * m->jac;
            }
        }
        /* (x, y) = P + u (A - P) + u s (B - A) */
        for (int q = 0; q < GM_POINTS; q++) {
            const double uq = um[u_line[q]], sq = s7[s_line[q]];
            x[q] = m->px + uq * (m->ax + sq * m->dx);
            y[q] = m->py + uq * (m->ay + sq * m->dy);
        }
    }
    /* line by line: one line per point in a triangle over a vertical side */
    const bool own_lines = m->duffy && (m->dy != 0.0 || m->cone);
    const int *order = !m->duffy ? by_s : (own_lines ? by_point : by_u);
    const int *start = !m->duffy ? s_start : (own_lines ? point_start : u_start);
    const int nlines = own_lines ? GM_POINTS : GM_LINES;
    tt_shear_line ln;
    if (df) {
        for (int l = 0; l < nlines; l++) {
            const tt_shear_line *lp = prepare_line(c, y[order[start[l]]], true, &ln);
            for (int i = start[l]; i < start[l + 1]; i++) {
                const int q = order[i];
                integrand_d_on_line(c, lp, x[q], y[q], f[q], df[q]);
            }
        }
    } else {
        const bool rest = c->rest;
        for (int l = 0; l < nlines; l++) {
            const tt_shear_line *lp = prepare_line(c, y[order[start[l]]], false, &ln);
            for (int i = start[l]; i < start[l + 1]; i++) {
                const int q = order[i];
                if (rest)                       /* (a constant: two loops, one test) */
                    integrand_on_line(c, lp, x[q], y[q], f[q], true);
                else
                    integrand_on_line(c, lp, x[q], y[q], f[q], false);
            }
        }
    }
    if (m->duffy)
        for (int q = 0; q < GM_POINTS; q++) {
            const double w = m->cone ? wp[q] : wt[u_line[q]];
            for (int k = 0; k < NCOMP; k++)
                f[q][k] *= w;
            if (df)
                for (int k = 0; k < NDER; k++)
                    df[q][k] *= w;
        }
}

/* Genz-Malik degree-7 rule with embedded degree-5 rule, 2-D (Genz & Malik
 * 1980; the weights as in Johnson's hcubature). The derivatives, which
 * steer nothing, get the degree-7 sum only. */
static void genz_malik(integrator *it, region *r, const double (*known)[3])
{
    static const double l2 = 0.35856858280031809199;  /* sqrt(9/70) */
    static const double l4 = 0.94868329805051379960;  /* sqrt(9/10) */
    static const double l5 = 0.68824720161168529772;  /* sqrt(9/19) */
    static const double w1 = (12824.0 - 9120.0 * 2 + 400.0 * 4) / 19683.0;
    static const double w2 = 980.0 / 6561.0;
    static const double w3 = (1820.0 - 400.0 * 2) / 19683.0;
    static const double w4 = 200.0 / 19683.0;
    static const double w5 = 6859.0 / 19683.0 / 4.0;
    static const double e1 = (729.0 - 950.0 * 2 + 50.0 * 4) / 729.0;
    static const double e2 = 245.0 / 486.0;
    static const double e3 = (265.0 - 100.0 * 2) / 1458.0;
    static const double e4 = 25.0 / 729.0;
    const cell_map *m = &it->maps[r->map];
    const double cx = r->c[0], cy = r->c[1], hx = r->h[0], hy = r->h[1];
    /* the distinct coordinates, in the order of u_line and s_line */
    const double u7[GM_LINES] = {cx, cx + hx * l2, cx - hx * l2, cx + hx * l4, cx - hx * l4,
                                 cx + hx * l5, cx - hx * l5};
    const double s7[GM_LINES] = {cy, cy + hy * l2, cy - hy * l2, cy + hy * l4, cy - hy * l4,
                                 cy + hy * l5, cy - hy * l5};
    double f[GM_POINTS][NCOMP], df[GM_POINTS][NDER];
    const bool derivs = r->slot >= 0 && it->dstore;
    /* a cone triangle's points, kept with the box (kept_box) */
    double (*save)[3] = it->pstore && m->cone && r->eslot >= 0 ? it->pstore[r->eslot] : NULL;
    eval_points(it, m, u7, s7, f, derivs ? df : NULL, known, save);
    double f0[NCOMP], s2[2][NCOMP], s3[2][NCOMP], s4[NCOMP], s5[NCOMP];
    for (int k = 0; k < NCOMP; k++) {
        f0[k] = f[0][k];
        s2[0][k] = f[1][k] + f[2][k];
        s3[0][k] = f[3][k] + f[4][k];
        s2[1][k] = f[5][k] + f[6][k];
        s3[1][k] = f[7][k] + f[8][k];
        s4[k] = (f[9][k] + f[10][k]) + (f[11][k] + f[12][k]);
        s5[k] = (f[13][k] + f[14][k]) + (f[15][k] + f[16][k]);
    }
    it->evals += 17;

    const double vol = 4.0 * hx * hy;
    const bool keep = r->eslot >= 0 && it->estore;
    double worst = 0.0;
    for (int k = 0; k < NCOMP; k++) {
        const double t2 = s2[0][k] + s2[1][k], t3 = s3[0][k] + s3[1][k];
        const double r7 = w1 * f0[k] + w2 * t2 + w3 * t3 + w4 * s4[k] + w5 * s5[k];
        const double r5 = e1 * f0[k] + e2 * t2 + e3 * t3 + e4 * s4[k];
        r->val[k] = vol * r7;
        r->err[k] = vol * fabs(r7 - r5);
        if (keep)                       /* with its sign, for a later integral (keep_boxes) */
            it->estore[r->eslot][k] = vol * (r7 - r5);
        const double wk = r->err[k] * it->inv_scale[k];
        if (wk > worst) worst = wk;
    }
    r->key = worst;
    if (derivs) {
        double *d = it->dstore[r->slot];
        for (int k = 0; k < NDER; k++) {
            const double t2 = df[1][k] + df[2][k] + df[5][k] + df[6][k];
            const double t3 = df[3][k] + df[4][k] + df[7][k] + df[8][k];
            const double t4 = (df[9][k] + df[10][k]) + (df[11][k] + df[12][k]);
            const double t5 = (df[13][k] + df[14][k]) + (df[15][k] + df[16][k]);
            const double r7 = w1 * df[0][k] + w2 * t2 + w3 * t3 + w4 * t4 + w5 * t5;
            const double r5 = e1 * df[0][k] + e2 * t2 + e3 * t3 + e4 * t4;
            d[k] = vol * r7;
            d[NDER + k] = vol * fabs(r7 - r5);
        }
    }

    /* Split where the fourth difference is largest (hcubature's choice),
     * weighing the components by their scales. */
    const double ratio = (l2 * l2) / (l4 * l4);
    double d[2] = {0, 0};
    for (int ax = 0; ax < 2; ax++)
        for (int k = 0; k < NCOMP; k++)
            d[ax] += fabs(s2[ax][k] - 2 * f0[k] - ratio * (s3[ax][k] - 2 * f0[k])) * it->inv_scale[k];
    r->axis = (d[1] > d[0]) ? 1 : 0;
}

/* The embedded estimate |R7 - R5| is the error of the degree-5 rule, far
 * above that of the degree-7 result we keep. After a split, the change
 * |R7(parent) - R7(children)| measures the parent's degree-7 error, which
 * bounds the children's once the rule converges. Use it when it is
 * smaller (shared in proportion to the children's own estimates), but
 * never claim more than SHARPEN_LIMIT times better than the embedded rule
 * — or SHARPEN_TRUSTED times where the ratio of successive changes shows
 * the convergence: the parent's own share of its parent's change was at
 * least 1/RHO_MAX times this change. Only for the remainder (c->rest),
 * whose boxes converge regularly; where the whole integrand is integrated
 * (paths that turn more than once) the trust let an estimate miss
 * (docs/model.md §10). The randomised comparison with the independent
 * reference (tests) checks that the estimate stays above the true error. */
#define SHARPEN_LIMIT 4.0
#define SHARPEN_TRUSTED 16.0
#define RHO_MAX 0.125

static void sharpen_error(const integrator *it, const region *parent, region *a, region *b)
{
    double worst_a = 0.0, worst_b = 0.0;
    for (int k = 0; k < NCOMP; k++) {
        const double change = fabs(parent->val[k] - (a->val[k] + b->val[k]));
        const double sum = a->err[k] + b->err[k];
        const double lim = it->c->rest && parent->chg[k] > 0.0 && change <= RHO_MAX * parent->chg[k]
                               ? SHARPEN_TRUSTED : SHARPEN_LIMIT;
        a->chg[k] = b->chg[k] = 0.0;
        if (sum > 0.0 && change < sum) {
            a->chg[k] = change * a->err[k] / sum;
            b->chg[k] = change * b->err[k] / sum;
            const double ea = larger(a->chg[k], a->err[k] / lim);
            const double eb = larger(b->chg[k], b->err[k] / lim);
            a->err[k] = ea;
            b->err[k] = eb;
        }
        worst_a = larger(worst_a, a->err[k] * it->inv_scale[k]);
        worst_b = larger(worst_b, b->err[k] * it->inv_scale[k]);
    }
    a->key = worst_a;
    b->key = worst_b;
}

/* ---- the regions, and a max-heap of them by key ------------------------------ */

/* The regions live in one array (a split overwrites the parent with one
 * child and appends the other); the heap orders (key, index) pairs, so
 * that its sifting moves 16 bytes, not a region. Every region is on the
 * heap at most once, so the heap never needs more room than the regions. */
typedef struct {
    double key;
    size_t at;                    /* index into the regions */
} heap_node;

typedef struct {
    heap_node *node;
    size_t n;
    region *reg;
    size_t nreg, cap;             /* regions, and room for them and for as many nodes */
} heap;

/* Room for cap regions and nodes; false without memory. */
static bool heap_reserve(heap *h, size_t cap)
{
    region *r = realloc(h->reg, cap * sizeof *r);
    if (!r)
        return false;
    h->reg = r;
    heap_node *nd = realloc(h->node, cap * sizeof *nd);
    if (!nd)
        return false;
    h->node = nd;
    h->cap = cap;
    return true;
}

/* A new region at the end of the array (its index), or SIZE_MAX without
 * memory. Pointers into the array do not survive it. */
static size_t new_region(heap *h)
{
    if (h->nreg == h->cap && !heap_reserve(h, 2 * h->cap))
        return SIZE_MAX;
    return h->nreg++;
}

static void heap_push(heap *h, size_t at)
{
    const heap_node nd = {h->reg[at].key, at};
    size_t i = h->n++;
    while (i > 0) {
        const size_t parent = (i - 1) / 2;
        if (h->node[parent].key >= nd.key)
            break;
        h->node[i] = h->node[parent];
        i = parent;
    }
    h->node[i] = nd;
}

/* The index of the region with the largest key, taken off the heap. */
static size_t heap_pop(heap *h)
{
    const size_t top = h->node[0].at;
    const heap_node last = h->node[--h->n];
    size_t i = 0;
    for (;;) {
        size_t child = 2 * i + 1;
        if (child >= h->n)
            break;
        if (child + 1 < h->n && h->node[child + 1].key > h->node[child].key)
            child++;
        if (last.key >= h->node[child].key)
            break;
        h->node[i] = h->node[child];
        i = child;
    }
    if (h->n > 0)
        h->node[i] = last;
    return top;
}

static void heap_free(heap *h)
{
    free(h->node);
    free(h->reg);
}

/* The totals: the closed-form part (zero unless c->rest) plus every region
 * (in the heap's order, which decides the rounding of the sums). */
static void sum_regions(const heap *h, const double base_val[NCOMP], const double base_err[NCOMP],
                        double val[NCOMP], double err[NCOMP])
{
    for (int k = 0; k < NCOMP; k++) {
        val[k] = base_val[k];
        err[k] = base_err[k];
    }
    for (size_t i = 0; i < h->n; i++) {
        const region *r = &h->reg[h->node[i].at];
        for (int k = 0; k < NCOMP; k++) {
            val[k] += r->val[k];
            err[k] += r->err[k];
        }
    }
}

/* ---- the partition ---------------------------------------------------------- */

typedef struct {
    double v[MAX_BREAKS];
    int n;
} breaks;

/* Add a cut; a value within `snap` of an existing one is not added again. */
static void add_break(breaks *br, double value, double snap)
{
    for (int i = 0; i < br->n; i++)
        if (fabs(br->v[i] - value) <= snap)
            return;
    if (br->n < MAX_BREAKS)
        br->v[br->n++] = value;
}

static void sort_breaks(breaks *br)
{
    for (int i = 1; i < br->n; i++) {       /* tiny arrays: insertion sort */
        const double v = br->v[i];
        int j = i - 1;
        while (j >= 0 && br->v[j] > v) {
            br->v[j + 1] = br->v[j];
            j--;
        }
        br->v[j + 1] = v;
    }
}

/* A singular point of the partition: V_s = 0, or where e^(-j/K) peaks
 * away from the leading edge (the j = 0 cone, or its stand-in). */
typedef enum { SING_DIRECTION, SING_CONE } sing_kind;
typedef struct { double x, y; sing_kind kind; } point;

/* ---- scales, tolerance, result ---------------------------------------------- */

/* Natural magnitudes of the four integrals: tau b L for the forces, a
 * quarter of that times L for the moments. */
static void natural_scales(const canon *c, double scale[NCOMP])
{
    const double tmax = fmax(fabs(c->tau_lat), fabs(c->tau_long));
    const double F = (tmax > 0 ? tmax : 1.0) * c->b * c->L;
    scale[0] = scale[1] = F;
    scale[2] = F * c->L * 0.25;
    scale[3] = F * c->L * 0.25;   /* it joins M_T in the yaw balance (E4) */
}

/* M_T and F_y are the results users read: relative accuracy (with a tiny
 * floor so that an exact zero, e.g. M_T when running straight,
 * terminates). F_x and the longitudinal moment are side results, often
 * near zero by symmetry: accurate to tol times their natural scale. */
static const double floor_fraction[NCOMP] = {1.0, 0.1, 1e-2, 1.0};  /* see patch.h */

static double relative_error(const double val[NCOMP], const double err[NCOMP],
                             const double scale[NCOMP])
{
    double rel = 0.0;
    for (int k = 0; k < NCOMP; k++)
        rel = larger(rel, err[k] / larger(fabs(val[k]), floor_fraction[k] * scale[k]));
    return rel;
}

/* The canonical integrals back in the track's own frame; with dval (the
 * canonical derivatives, [k][i]: direction k = v, omega, s0, integral i),
 * also their derivatives. The canonical v and s0 are flip times the
 * track's, omega is the same. */
static void store(const canon *c, double flip, const double val[NCOMP], const double err[NCOMP],
                  double rel_error, size_t evaluations, const double dval[NDIR][NCOMP],
                  tt_patch_result *out)
{
    out->Fx = flip * val[0];
    out->Fy = flip * val[1];
    out->turns = c->gradual && !c->locked ? fabs(c->omega) * (c->yhi - c->ylo) / (c->U * TWO_PI) : 0.0;
    /* resisting moment reported positive: sign of omega (docs/model.md §1) */
    const double sgn = c->omega < 0 ? -1.0 : 1.0;
    out->MT = sgn * val[2];
    out->Mlong = val[3];
    out->err_Fx = err[0];
    out->err_Fy = err[1];
    out->err_MT = err[2];
    out->err_Mlong = err[3];
    out->rel_error = rel_error;
    out->evaluations = evaluations;
    out->has_derivatives = dval != NULL;
    if (!dval)
        return;
    const double by[NDIR] = {flip, 1.0, flip};      /* d(canonical)/d(track's) */
    for (int k = 0; k < NDIR; k++) {
        out->dFx[k] = flip * by[k] * dval[k][0];
        out->dFy[k] = flip * by[k] * dval[k][1];
        out->dMT[k] = sgn * by[k] * dval[k][2];
        out->dMlong[k] = by[k] * dval[k][3];
    }
}

/* ---- fully mobilised patches: closed form ----------------------------------- */

/* asinh(b/|a|), which a^n (n >= 1) multiplies everywhere: 0 at a = 0,
 * where a^n asinh(b/|a|) tends to 0 */
static double asinh_over(double a, double b)
{
    return a == 0.0 ? 0.0 : asinh(b / fabs(a));
}

/* Where the shear is fully mobilised everywhere — a locked belt (U = 0:
 * the inner track of a brake turn) or a rigid-plastic law (Coulomb,
 * Kitano-Jyozaki) — the stress has a constant magnitude and the direction
 * opposite to the sliding velocity V_s = omega (-(y - s0), x - x*). With
 * X = x - x*, Y = y - s0, r = |(X, Y)| and sg the sign of omega,
 *   tau_x = sg tau_lat Y/r,   tau_y = -sg tau_long X/r,
 * so the four integrals need those of X/r, Y/r, X^2/r and Y^2/r over the
 * patch. Each has an antiderivative G with d^2G/dXdY = integrand:
 *   X/r:    X^2/2 asinh(Y/|X|) + Y r/2
 *   Y/r:    Y^2/2 asinh(X/|Y|) + X r/2
 *   X^2/r:  X^3/3 asinh(Y/|X|) + X Y r/6 - Y^3/6 asinh(X/|Y|)
 *   Y^2/r:  Y^3/3 asinh(X/|Y|) + X Y r/6 - X^3/6 asinh(Y/|X|)
 * (from ln(Y + r) = asinh(Y/|X|) + ln|X|, whose ln|X| part depends on X
 * alone and drops out of the difference over the four corners), and the
 * integral over the rectangle is G at its corners, + - - +. No cubature
 * at all, exact but for rounding; the rounding bound, 16 ulp of the sum
 * of the magnitudes of all the corner terms, is the reported error. When V_s = 0
 * lies far outside the patch the corner terms cancel (by (distance/size)^2)
 * and the bound may miss the tolerance: false, and the cubature does it.
 *
 * With dval, also the derivatives with respect to v, omega, s0: the
 * corners move with x* = (U - v)/omega and s0, and dG/dX, dG/dY are the
 * one-dimensional antiderivatives
 *   X/r:    X asinh(Y/|X|),              r
 *   Y/r:    r,                           Y asinh(X/|Y|)
 *   X^2/r:  X^2 asinh(Y/|X|),            (X r - Y^2 asinh(X/|Y|))/2
 *   Y^2/r:  (Y r - X^2 asinh(Y/|X|))/2,  Y^2 asinh(X/|Y|)
 * (each up to a function of the other variable, which the corners cancel). */
static bool closed_form(const canon *c, double tol, double val[NCOMP], double err[NCOMP],
                        double *rel_error, double dval[NDIR][NCOMP])
{
    const double px = (c->U - c->v) / c->omega, py = c->s0;
    const double xs[2] = {-0.5 * c->b - px, 0.5 * c->b - px};
    const double ys[2] = {-0.5 * c->L - py, 0.5 * c->L - py};
    double I[4] = {0, 0, 0, 0}, A[4] = {0, 0, 0, 0};   /* X/r, Y/r, X^2/r, Y^2/r; magnitudes */
    double IX[4] = {0, 0, 0, 0}, IY[4] = {0, 0, 0, 0}; /* their d/dX, d/dY summed over corners */
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            const double X = xs[i], Y = ys[j], r = hypot(X, Y);
            const double sgn = (i == j) ? 1.0 : -1.0;            /* + - - + */
            const double ax = asinh_over(X, Y), ay = asinh_over(Y, X);
            const double x2 = X * X * ax, y2 = Y * Y * ay;
            const double x3 = X * x2, y3 = Y * y2, xyr = X * Y * r;
            I[0] += sgn * (0.5 * x2 + 0.5 * Y * r);
            I[1] += sgn * (0.5 * y2 + 0.5 * X * r);
            I[2] += sgn * (x3 / 3.0 + xyr / 6.0 - y3 / 6.0);
            I[3] += sgn * (y3 / 3.0 + xyr / 6.0 - x3 / 6.0);
            /* magnitudes of every term: what the rounding is relative to */
            A[0] += 0.5 * (fabs(x2) + fabs(Y * r));
            A[1] += 0.5 * (fabs(y2) + fabs(X * r));
            A[2] += fabs(x3) / 3.0 + fabs(xyr) / 6.0 + fabs(y3) / 6.0;
            A[3] += fabs(y3) / 3.0 + fabs(xyr) / 6.0 + fabs(x3) / 6.0;
            if (dval) {
                const double x1 = X * ax, y1 = Y * ay;
                IX[0] += sgn * x1;
                IY[0] += sgn * r;
                IX[1] += sgn * r;
                IY[1] += sgn * y1;
                IX[2] += sgn * x2;
                IY[2] += sgn * 0.5 * (X * r - y2);
                IX[3] += sgn * 0.5 * (Y * r - x2);
                IY[3] += sgn * y2;
            }
        }
    const double sg = c->omega < 0 ? -1.0 : 1.0;
    const double eps16 = 16.0 * 2.220446049250313e-16;
    val[0] = sg * c->tau_lat * I[1];
    val[1] = -sg * c->tau_long * I[0];
    val[2] = sg * c->tau_lat * (I[3] + py * I[1]);     /* integral of y tau_x */
    val[3] = -sg * c->tau_long * (I[2] + px * I[0]);   /* integral of x tau_y */
    err[0] = eps16 * fabs(c->tau_lat) * A[1];
    err[1] = eps16 * fabs(c->tau_long) * A[0];
    err[2] = eps16 * fabs(c->tau_lat) * (A[3] + fabs(py) * A[1]);
    err[3] = eps16 * fabs(c->tau_long) * (A[2] + fabs(px) * A[0]);
    if (dval) {
        /* X = corner - px, Y = corner - py: d/dpx = -d/dX, d/dpy = -d/dY */
        const double vx[NCOMP] = {-sg * c->tau_lat * IX[1], sg * c->tau_long * IX[0],
                                  -sg * c->tau_lat * (IX[3] + py * IX[1]),
                                  -sg * c->tau_long * (I[0] - IX[2] - px * IX[0])};
        const double vy[NCOMP] = {-sg * c->tau_lat * IY[1], sg * c->tau_long * IY[0],
                                  sg * c->tau_lat * (I[1] - IY[3] - py * IY[1]),
                                  sg * c->tau_long * (IY[2] + px * IY[0])};
        for (int k = 0; k < NCOMP; k++) {
            dval[0][k] = -vx[k] / c->omega;            /* dpx/dv = -1/omega */
            dval[1][k] = -vx[k] * px / c->omega;       /* dpx/domega = -px/omega */
            dval[2][k] = vy[k];                        /* dpy/ds0 = 1 */
        }
    }
    double scale[NCOMP];
    natural_scales(c, scale);
    *rel_error = relative_error(val, err, scale);
    for (int k = 0; k < NCOMP; k++)
        if (!isfinite(val[k]) || !isfinite(err[k]))
            return false;
    return *rel_error <= tol;
}

/* ---- the partition ---------------------------------------------------------- */

/* The smallest shear displacement j on the line y over the patch width:
 * on a line, j^2 is a quadratic in omega X (shear.h), least at
 * omega X_m = U h cot h, h = omega t/2, clamped to the patch. *x_at gets
 * where (may be NULL). */
static double line_minimum_j(const canon *c, double y, double *x_at)
{
    tt_shear_line line;
    tt_shear_line_init(&line, &c->belt, y - c->s0);
    const double hb = 0.5 * c->b, h = 0.5 * c->omega * line.t;
    double xm = (line.S == 0.0) ? (line.C * c->omega > 0.0 ? hb : -hb)   /* X_m at infinity */
                                : (c->U * h * line.C / line.S - c->v) / c->omega;
    xm = fmin(fmax(xm, -hb), hb);
    if (x_at)
        *x_at = xm;
    return tt_shear_line_displacement(&line, c->v + c->omega * xm);
}

/* Golden-section search for a minimum of line_minimum_j in [a, b]. */
static double valley(const canon *c, double a, double b, int steps)
{
    const double gr = 0.6180339887498949;
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
    double f1 = line_minimum_j(c, x1, NULL), f2 = line_minimum_j(c, x2, NULL);
    for (int k = 0; k < steps; k++) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            f1 = line_minimum_j(c, x1, NULL);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            f2 = line_minimum_j(c, x2, NULL);
        }
    }
    return 0.5 * (a + b);
}

/* Where e^(-j/K) is largest behind the leading-edge layer of a patch whose
 * cone lies outside it: the least line minimum of j between the trailing
 * edge and the largest line minimum (sampled, then searched). False when
 * j only grows towards the trailing edge or e^(-j/K) is negligible there. */
static bool rear_peak(const canon *c, double tol, point *p)
{
    enum { NS = 9 };
    const double hl = 0.5 * c->L;
    double J[NS], Y[NS];
    int imax = 0;
    for (int i = 0; i < NS; i++) {
        Y[i] = -hl + c->L * i / (NS - 1);
        J[i] = line_minimum_j(c, Y[i], NULL);
        if (J[i] > J[imax])
            imax = i;
    }
    int imin = 0;
    for (int i = 1; i <= imax; i++)
        if (J[i] < J[imin])
            imin = i;
    if (imin == imax)
        return false;
    double y = valley(c, Y[imin > 0 ? imin - 1 : 0], Y[imin + 1], 12), x;
    double j = line_minimum_j(c, y, &x);
    /* A peak a few mm off the trailing edge (the cone just outside a rear
     * corner) would make the triangle of its star over the edge a sliver,
     * across which e^(-j/K) falls steeply along the edge but barely along
     * the ray to it (no radial map): one box, and its embedded estimate
     * missed the error 40-fold (docs/model.md §8). Where the edge is nearly
     * as high, it is the apex. */
    if (imin == 0 && (J[0] <= j || (y + hl < EDGE_NEAR * c->b && J[0] - j <= EDGE_RISE * c->K))) {
        y = -hl;
        j = line_minimum_j(c, y, &x);
    }
    if (exp(-j / c->K) < REST_NEGLIGIBLE * tol)
        return false;
    *p = (point){x, y, SING_CONE};
    return true;
}

typedef struct {
    breaks bx, by;
    point sing[2];
    int nsing;
} partition;

/* The shear displacement j at (x, y). */
static double displacement_at(const canon *c, double x, double y)
{
    tt_shear_line line;
    tt_shear_line_init(&line, &c->belt, y - c->s0);
    return tt_shear_line_displacement(&line, c->v + c->omega * x);
}

/* Is p the j = 0 cone itself (j = 0 there), not a stand-in peak? */
static bool is_cone_itself(const canon *c, point p)
{
    return p.kind == SING_CONE && displacement_at(c, p.x, p.y) <= CONE_J0 * c->K;
}

/* The cuts and singular points of the patch (see the top of this file). */
static void build_partition(const canon *c, double tol, partition *pt)
{
    const double hb = 0.5 * c->b;
    breaks *bx = &pt->bx, *by = &pt->by;
    bx->n = by->n = 0;
    add_break(bx, -hb, 0);
    add_break(bx, hb, 0);
    add_break(by, c->ylo, 0);
    add_break(by, c->yhi, 0);
    if (c->varying) {
        /* the pressure's lift-off line and wheel peaks and troughs: no
         * cell spans a kink or a period of the pressure */
        double cuts[TT_PRESSURE_MAX_CUTS];
        const int ncuts = tt_pressure_cuts(&c->pressure, cuts, TT_PRESSURE_MAX_CUTS);
        for (int k = 0; k < ncuts; k++)
            add_break(by, c->pflip * cuts[k], 0);
    }

    point sing[3];
    int nsing = 0;
    if (c->omega != 0.0) {
        /* V_s = 0 at x* = (U - v)/omega, y = s0 */
        sing[nsing++] = (point){(c->U - c->v) / c->omega, c->s0, SING_DIRECTION};
        /* j = 0 again at y = 2 s0 - y_e, omega X0 = U phi/tan(phi) */
        if (c->gradual && !c->locked) {
            const double phi = c->omega * (c->y_edge - c->s0) / c->U;
            const double tp = tan(phi);
            if (fabs(tp) > 1e-300) {
                const double phicot = fabs(phi) < 1e-6 ? 1.0 - phi * phi / 3.0 : phi / tp;
                sing[nsing++] = (point){(c->U * phicot - c->v) / c->omega, 2.0 * c->s0 - c->y_edge,
                                        SING_CONE};
            }
            /* the remainder peaks where j is least behind the layer: at the
             * cone, or (the cone outside) where the patch comes closest */
            const bool cone_inside = nsing == 2 && fabs(sing[1].x) <= hb && sing[1].y >= c->ylo &&
                                     sing[1].y <= c->yhi;
            point q;
            if (c->rest && !cone_inside && rear_peak(c, tol, &q)) {
                sing[1] = q;
                nsing = 2;
            } else if (c->rest && !cone_inside) {
                nsing = 1;
            }
        }
    }
    /* Keep the singular points that matter: inside the patch, or close
     * outside it — then the nearest boundary point stands in for them, since
     * the integrand varies steeply there. For the remainder, a jump of
     * V_s's direction only matters where e^(-j/K) has not died out, and the
     * peak found behind the layer always does. */
    int nkeep = 0;
    for (int q = 0; q < nsing; q++) {
        if (!isfinite(sing[q].x) || !isfinite(sing[q].y))
            continue;
        const double px = fmin(fmax(sing[q].x, -hb), hb), py = fmin(fmax(sing[q].y, c->ylo), c->yhi);
        const double dx = (sing[q].x - px) / c->b, dy = (sing[q].y - py) / c->L;
        const bool near = dx * dx + dy * dy <= NEAR * NEAR;
        if (!near && !(c->rest && sing[q].kind == SING_CONE))
            continue;
        if (c->rest && sing[q].kind == SING_DIRECTION) {
            tt_shear_line line;
            tt_shear_line_init(&line, &c->belt, py - c->s0);
            const double jk = tt_shear_line_displacement(&line, c->v + c->omega * px) / c->K;
            /* outside the patch the jump is not in it: the direction only
             * varies steeply near the edge, which matters where the
             * remainder there is well above the tolerance */
            const bool outside = px != sing[q].x || py != sing[q].y;
            if (exp(-jk) < (outside ? REST_OUTSIDE : REST_NEGLIGIBLE) * tol)
                continue;
        }
        sing[nkeep++] = (point){px, py, sing[q].kind};
    }
    nsing = nkeep;

    /* Grade the shear build-up behind the leading edge: j ~ d |V_s|/U,
     * so 1 - e^(-j/K) changes over d ~ K U/|V_s|. */
    if (c->gradual && !c->locked) {
        double vmax = 0.0;
        for (int e = -1; e <= 1; e += 2) {
            const double wx = c->v + c->omega * e * hb;
            const double vsx = c->omega * (c->y_edge - c->s0), vsy = wx - c->U;
            const double vsn = sqrt(vsx * vsx + vsy * vsy);
            if (vsn > vmax) vmax = vsn;
        }
        /* a grading line close to a singular point would make the star cell
         * around it thin and its neighbour nearly singular; the remainder
         * lives in the layer, whose tail must not end up in a large star */
        const double keep_off = (c->rest ? 0.25 : 0.75) * c->b;
        if (vmax > 0.0) {
            /* The remainder's strip from 9 to 27 times the first depth
             * (e^(-j/K) falling from about e^-9 to e^-27: the deepest one
             * that still matters) is also cut at its geometric middle: one
             * box cannot follow a fall of e^18, and its embedded estimate
             * misjudged it (docs/model.md §10). */
            double w = c->K * c->U / vmax;
            for (int k = 0; k < 12 && w < c->yhi - c->ylo; k++, w *= 3.0) {
                const double depth[2] = {w, LAYER_MIDDLE * w};
                for (int d = 0; d < (c->rest && k == 2 ? 2 : 1); d++) {
                    const double yb = c->y_edge - depth[d];
                    bool near_singular = false;
                    for (int q = 0; q < nsing; q++)
                        near_singular = near_singular || fabs(yb - sing[q].y) < keep_off;
                    if (!near_singular && depth[d] < c->yhi - c->ylo)
                        add_break(by, yb, 0.02 * w);
                }
            }
        }
    }
    /* Ridges: a belt element whose ground path turns more than once comes
     * back near its touchdown point once per revolution, so j has a valley
     * along a line y there. Sample the line minimum of j (about 16 samples
     * a revolution) and cut at each valley where e^(-j/K) matters, graded
     * by K over its slope, keeping room for the cut between singular points. */
    if (c->gradual && !c->locked && c->omega != 0.0 && fabs(c->omega) * c->L / c->U >= TWO_PI) {
        enum { NS_MAX = 1024 };
        const double turns = fabs(c->omega) * c->L / (c->U * TWO_PI);
        const int ns = (int)fmin(NS_MAX, fmax(64.0, 32.0 * turns));
        double J[NS_MAX], Y[NS_MAX];
        const double span = c->yhi - c->ylo;
        for (int i = 0; i < ns; i++) {
            Y[i] = c->ylo + span * i / (ns - 1);
            J[i] = line_minimum_j(c, Y[i], NULL);
        }
        for (int i = 1; i + 1 < ns && by->n + 3 <= MAX_BREAKS - 4; i++) {
            if (!(J[i] <= J[i - 1] && J[i] < J[i + 1]))
                continue;
            const double yk = valley(c, Y[i - 1], Y[i + 1], 30);
            const double Jk = line_minimum_j(c, yk, NULL);
            if (exp(-Jk / c->K) < REST_NEGLIGIBLE * tol)
                continue;
            const double slope = fmax(fabs(J[i + 1] - Jk) / (Y[i + 1] - yk + 1e-300),
                                      fabs(J[i - 1] - Jk) / (yk - Y[i - 1] + 1e-300));
            add_break(by, yk, 0.0);
            const double reach = 2.0 * span / (ns - 1);
            for (double d = c->K / fmax(slope, 1e-300); d < reach && by->n + 2 <= MAX_BREAKS - 4;
                 d *= 3.0) {
                if (yk - d > c->ylo)
                    add_break(by, yk - d, 0.0);
                if (yk + d < c->yhi)
                    add_break(by, yk + d, 0.0);
            }
        }
    }
    /* The ridge behind the j = 0 cone: where the ground path loops back
     * to its touchdown point (a pivot turn at low slip), j along the track
     * is a tent, zero at the cone and at the leading edge, and the
     * remainder may matter over the whole patch. A star reaching over the
     * ridge sees rays whose fall stops growing (no cone's map: cone_map);
     * cut at 9/10 of the ridge's height, so that the star's rays keep
     * growing and the cell beyond covers the flat top alone. */
    for (int q = 0; q < nsing; q++) {
        if (!c->rest || !is_cone_itself(c, sing[q]))
            continue;
        enum { NR = 16 };
        const double y0 = sing[q].y;
        double jr = 0.0, yr = y0;
        for (int i = 1; i < NR; i++) {
            const double y = y0 + (c->yhi - y0) * i / NR, j = line_minimum_j(c, y, NULL);
            if (j > jr) {
                jr = j;
                yr = y;
            }
        }
        if (!(jr > 0.0) || exp(-jr / c->K) < REST_NEGLIGIBLE * tol)
            continue;
        double lo = y0, hi = yr;
        for (int it = 0; it < 16; it++) {
            const double mid = 0.5 * (lo + hi);
            if (line_minimum_j(c, mid, NULL) < RIDGE_CUT * jr)
                lo = mid;
            else
                hi = mid;
        }
        add_break(by, 0.5 * (lo + hi), 0.0);
    }
    /* A remainder peak's star cell reaches at most 2b along the track
     * (unless the cut between two singular points ends it first): on a
     * long track its triangles over the long sides are slivers whose rays
     * fall very differently, which one kappa per triangle does not follow,
     * and the rays of the cone's own star saturate (no cone map): the
     * embedded estimates missed by up to 4x (docs/model.md §8). The plain
     * cell beyond carries the remainder's smooth tail. Kept off the other
     * cuts by b/4, as the layer's are kept off the singular points. */
    for (int q = 0; q < nsing; q++) {
        if (!c->rest || sing[q].kind != SING_CONE)
            continue;
        for (int e = -1; e <= 1; e += 2) {
            const double yc = sing[q].y + e * STAR_REACH * c->b;
            /* (the cut between two singular points already ends it there) */
            bool beyond_other = false;
            for (int o = 0; o < nsing; o++)
                beyond_other = beyond_other || (o != q && e * (sing[o].y - sing[q].y) > 0.0 &&
                                                e * (yc - sing[o].y) >= 0.0);
            if (!beyond_other && yc > c->ylo + 0.25 * c->b && yc < c->yhi - 0.25 * c->b)
                add_break(by, yc, 0.25 * c->b);
        }
    }
    /* Two singular points never share a cell: cut between them. */
    if (nsing == 2) {
        /* cut across the larger separation, which keeps both cells squarer */
        const double dx = fabs(sing[0].x - sing[1].x), dy = fabs(sing[0].y - sing[1].y);
        if (dx > dy)
            add_break(bx, 0.5 * (sing[0].x + sing[1].x), 0.0);
        else if (dy > 0)
            add_break(by, 0.5 * (sing[0].y + sing[1].y), 0.0);
        else
            nsing = 1;                      /* the same point */
    }
    sort_breaks(bx);
    sort_breaks(by);
    pt->sing[0] = sing[0];
    pt->sing[1] = sing[1];
    pt->nsing = nsing;
}

/* The radial map of a Duffy triangle of the remainder (radial_map): kappa
 * is half the least fall of j/K from the apex to the far side (over the
 * side's samples), so that after the map the integrand still falls, as
 * e^(-kappa u), to about zero at the side; a map as steep as the fall
 * (or steeper, where a ray falls slower than sampled) leaves a kink at
 * w = 1 that the embedded error estimate misjudges (measured:
 * docs/model.md §10). No map below kappa = 1. */
#define RAY_SAMPLES 5
#define RAY_MARGIN 0.5
#define RAY_KAPPA_MIN 1.0
#define RAY_KAPPA_MAX 60.0
/* The quartic through g[k] at t = k/4, k = 0..4 (Newton's divided
 * differences, then expanded). */
static void interpolate_quartic(const double g[RAY_SAMPLES], double cf[RAY_SAMPLES])
{
    double dd[RAY_SAMPLES];
    memcpy(dd, g, sizeof dd);
    for (int j = 1; j < RAY_SAMPLES; j++)
        for (int k = RAY_SAMPLES - 1; k >= j; k--)
            dd[k] = (dd[k] - dd[k - 1]) / ((double)j / (RAY_SAMPLES - 1));
    for (int e = 0; e < RAY_SAMPLES; e++)
        cf[e] = 0.0;
    for (int k = RAY_SAMPLES - 1; k >= 0; k--) {       /* cf = cf (t - t_k) + dd[k] */
        const double tk = (double)k / (RAY_SAMPLES - 1);
        for (int e = RAY_SAMPLES - 1; e > 0; e--)
            cf[e] = cf[e - 1] - tk * cf[e];
        cf[0] = dd[k] - tk * cf[0];
    }
}

/* The map of a triangle of the j = 0 cone itself (cone_ray_at): j and
 * j at half way along 5 rays at equal angles give alpha and beta of each
 * ray's fall, RAY_MARGIN of j/K as in ray_decay; their quartics in t
 * (over D and D^2, which vary smoothly with the angle) carry them to
 * every ray. False, and no such map, where a fall is not a cone's — not
 * growing along the whole ray (G' at the side at least a tenth of its
 * value at P), or too flat or too steep for the radial map. */
static bool cone_map(const canon *c, cell_map *m)
{
    const double dl = hypot(m->dx, m->dy), h = m->jac / dl;
    const double tau_a = (m->ax * m->dx + m->ay * m->dy) / dl;
    const double ta = tau_a / h, tb = (tau_a + dl) / h;      /* tan(phi) at A and B */
    cone_shape *sh = &m->shape;
    sh->h = h;
    sh->tau_a = tau_a;
    sh->va = ta / (1.0 + sqrt(1.0 + ta * ta));
    sh->dv = tb / (1.0 + sqrt(1.0 + tb * tb)) - sh->va;
    sh->dlen = dl;
    double ga[RAY_SAMPLES], gb[RAY_SAMPLES];
    for (int k = 0; k < RAY_SAMPLES; k++) {
        const double t = (double)k / (RAY_SAMPLES - 1);
        double D, dtau;
        const double S = (cone_side(sh, t, &D, &dtau) - tau_a) / dl;
        const double qx = m->ax + S * m->dx, qy = m->ay + S * m->dy;
        const double g1 = RAY_MARGIN * displacement_at(c, m->px + qx, m->py + qy) / c->K;
        const double gh = RAY_MARGIN * displacement_at(c, m->px + 0.5 * qx, m->py + 0.5 * qy) / c->K;
        const double beta = 2.0 * g1 - 4.0 * gh, alpha = g1 - beta;   /* G(1/2) = gh, G(1) = g1 */
        if (!(g1 >= CONE_G_MIN && alpha > 0.0 && alpha + 2.0 * beta > 0.1 * alpha))
            return false;
        ga[k] = alpha / D;
        gb[k] = beta / (D * D);
    }
    interpolate_quartic(ga, sh->qa);
    interpolate_quartic(gb, sh->qb);
    double gmax = 0.0;
    for (int k = 0; k <= 32; k++) {
        const double t = k / 32.0;
        double D, dtau;
        cone_side(sh, t, &D, &dtau);
        const double alpha = D * quartic(sh->qa, t), beta = D * D * quartic(sh->qb, t);
        if (!(alpha > 0.0 && alpha + 2.0 * beta > 0.1 * alpha && alpha + beta >= CONE_G_MIN))
            return false;
        gmax = fmax(gmax, alpha + beta);
    }
    if (!(gmax >= RAY_KAPPA_MIN && gmax <= 2.0 * RAY_KAPPA_MAX))
        return false;
    m->cone = true;
    return true;
}

static void ray_decay(const canon *c, cell_map *m)
{
    const double jp = displacement_at(c, m->px, m->py);
    double jmin = INFINITY;
    for (int k = 0; k < RAY_SAMPLES; k++) {
        const double s = (double)k / (RAY_SAMPLES - 1);
        jmin = fmin(jmin, displacement_at(c, m->px + m->ax + s * m->dx, m->py + m->ay + s * m->dy));
    }
    const double kappa = fmin(RAY_MARGIN * (jmin - jp) / c->K, RAY_KAPPA_MAX);
    if (!(kappa >= RAY_KAPPA_MIN))
        return;
    /* A + ln(1 + A/2) = kappa, by Newton from A = kappa (above the root) */
    double A = kappa;
    for (int k = 0; k < 30; k++) {
        const double dA = (A + log1p(0.5 * A) - kappa) / (1.0 + 1.0 / (2.0 + A));
        A -= dA;
        if (!(fabs(dA) > 1e-15 * A))
            break;
    }
    m->kappa = kappa;
    m->ca = -expm1(-A);
}

/* ---- the final boxes, kept for a later integral nearby ---------------------- */

/* A box of a cell in the cell's own coordinates (t in [-1, 1] across the
 * cell's first box, w its half width there), with what the rule said of it
 * at the point where it was last evaluated: its signed embedded difference
 * and its error estimate (docs/model.md §8, "a later integral nearby"). */
typedef struct {
    int map;
    double t[2], w[2];
    double emb[NCOMP], est[NCOMP];
    /* a box of a cone triangle: its points (u, s, weight u du/dw ds/dt).
     * A later integral keeps the shape of the cone's map (cone_shape) for
     * as long as it starts from kept boxes, so the points stay the same in
     * the unit square; the cone's map costs about half as much as the
     * integrand at every point (the rays' side parameters and radial maps,
     * two log and an expm1 a ray, two log and a square root a point) */
    bool has_points;
    double pt[GM_POINTS][3];
} kept_box;

struct tt_patch_boxes {
    kept_box *box;
    size_t n, cap;                /* n = 0: nothing kept */
    size_t n_fresh;               /* boxes of the last integral from the cells' first boxes */
    /* what the boxes belong to: the cells' form, and what scales the estimates */
    double tol, flip, tau_lat, tau_long;
    bool rest;
    int ncx, ncy, nmaps;
    unsigned char *kind;          /* per cell: bit 0 Duffy, bit 1 radial map, bit 2 cone map,
                                     bits 3-4 a triangle's side of its cell */
    size_t kind_cap;
    cone_shape *cone;             /* per cell: the shape of a cone's map (kept_box) */
};

tt_patch_boxes *tt_patch_boxes_new(void)
{
    return calloc(1, sizeof(tt_patch_boxes));
}

void tt_patch_boxes_free(tt_patch_boxes *b)
{
    if (!b)
        return;
    free(b->box);
    free(b->kind);
    free(b->cone);
    free(b);
}

static unsigned char cell_kind(const cell_map *m)
{
    return (unsigned char)((m->duffy ? 1 : 0) | (m->kappa > 0.0 ? 2 : 0) | (m->cone ? 4 : 0) |
                           (m->duffy ? m->side << 3 : 0));
}

/* Kept boxes that have grown by more than this over those of the last
 * integral that started from the cells' own first boxes are not used: each
 * start from kept boxes carries their estimates, plus the change's, and
 * refines a little where they no longer suffice, so the boxes only grow
 * along a sweep; a fresh start costs less than boxes grown beyond this
 * (101-point predicted sweeps: 1.03 to 1.4 measured, docs/model.md §10). */
#define BOXES_GROWN 1.15

/* Do the kept boxes belong to cells of this form (the same cells in the
 * same order, at the same tolerance, the same part integrated)? */
static bool boxes_fit(const tt_patch_boxes *b, const canon *c, double flip, double tol, int ncx,
                      int ncy, const cell_map *maps, int nmaps)
{
    if (!b || b->n == 0 || b->tol != tol || b->flip != flip || b->rest != c->rest ||
        b->ncx != ncx || b->ncy != ncy || b->nmaps != nmaps)
        return false;
    if ((double)b->n > BOXES_GROWN * (double)b->n_fresh)
        return false;
    for (int k = 0; k < nmaps; k++)
        if (b->kind[k] != cell_kind(&maps[k]))
            return false;
    return true;
}

/* The first regions from kept boxes, each evaluated afresh. Its error
 * estimate: with I, Q the integral and the rule's value and E = I - Q,
 * for any constant q
 *     E_now = q E_then + E(f_now - q f_then),
 * the box the same in its cell's coordinates; |E_then| is bounded by the
 * estimate kept, and E of the difference is estimated by the embedded rule
 * on the difference, R7 - R5 now minus q times then (the same 17 points),
 * taken CHANGE_MARGIN times. q is the ratio of the strengths (the integrand
 * scales with them), fixed by the inputs, not by the cubature. Never below
 * 1/SHARPEN_TRUSTED of the embedded estimate (by induction: the kept
 * estimate is not). The parent's change is not known, so the box's
 * children are sharpened by at most SHARPEN_LIMIT. */
#define CHANGE_MARGIN 4.0
static bool seed_regions(integrator *it, const tt_patch_boxes *b, const region *first, heap *h)
{
    const canon *c = it->c;
    const double ql = b->tau_lat != 0.0 ? c->tau_lat / b->tau_lat : 0.0;
    const double qg = b->tau_long != 0.0 ? c->tau_long / b->tau_long : 0.0;
    const double q[NCOMP] = {ql, qg, ql, qg};     /* tau_x, tau_y, y tau_x, x tau_y */
    for (size_t i = 0; i < b->n; i++) {
        const kept_box *k = &b->box[i];
        const region *f = &first[k->map];
        region r = {.map = k->map, .slot = new_slot(it), .eslot = new_eslot(it)};
        for (int a = 0; a < 2; a++) {
            r.c[a] = f->c[a] + k->t[a] * f->h[a];
            r.h[a] = k->w[a] * f->h[a];
        }
        genz_malik(it, &r, k->has_points ? (const double (*)[3])k->pt : NULL);
        if (r.eslot < 0 || !it->estore)
            return false;               /* no memory for what the box needs */
        const double *emb = it->estore[r.eslot];
        double worst = 0.0;
        for (int j = 0; j < NCOMP; j++) {
            r.err[j] = fabs(q[j]) * k->est[j] + CHANGE_MARGIN * fabs(emb[j] - q[j] * k->emb[j]);
            worst = larger(worst, r.err[j] * it->inv_scale[j]);
        }
        r.key = worst;
        const size_t at = new_region(h);
        if (at == SIZE_MAX)
            return false;
        h->reg[at] = r;
        heap_push(h, at);
    }
    return true;
}

/* Keep the final boxes (false: no memory, nothing kept). */
static bool keep_boxes(tt_patch_boxes *b, const integrator *it, double flip, double tol, int ncx,
                       int ncy, int nmaps, const region *first, const heap *h, bool seeded)
{
    const canon *c = it->c;
    const cell_map *maps = it->maps;
    b->n = 0;
    if (!it->estore)
        return false;
    if (!seeded)
        b->n_fresh = h->n;
    if (h->n > b->cap) {
        kept_box *p = realloc(b->box, h->n * sizeof *p);
        if (!p)
            return false;
        b->box = p;
        b->cap = h->n;
    }
    if ((size_t)nmaps > b->kind_cap) {
        unsigned char *p = realloc(b->kind, (size_t)nmaps);
        if (!p)
            return false;
        b->kind = p;
        cone_shape *q = realloc(b->cone, (size_t)nmaps * sizeof *q);
        if (!q)
            return false;
        b->cone = q;
        b->kind_cap = (size_t)nmaps;
    }
    for (int k = 0; k < nmaps; k++) {
        b->kind[k] = cell_kind(&maps[k]);
        if (maps[k].cone)
            b->cone[k] = maps[k].shape;
    }
    for (size_t i = 0; i < h->n; i++) {
        const region *r = &h->reg[h->node[i].at];
        const region *f = &first[r->map];
        kept_box *k = &b->box[i];
        k->map = r->map;
        for (int a = 0; a < 2; a++) {
            k->t[a] = (r->c[a] - f->c[a]) / f->h[a];
            k->w[a] = r->h[a] / f->h[a];
        }
        if (r->eslot < 0)
            return false;
        memcpy(k->emb, it->estore[r->eslot], sizeof k->emb);
        memcpy(k->est, r->err, sizeof k->est);
        k->has_points = it->pstore && maps[r->map].cone;
        if (k->has_points)
            memcpy(k->pt, it->pstore[r->eslot], sizeof k->pt);
    }
    b->tol = tol;
    b->flip = flip;
    b->tau_lat = c->tau_lat;
    b->tau_long = c->tau_long;
    b->rest = c->rest;
    b->ncx = ncx;
    b->ncy = ncy;
    b->nmaps = nmaps;
    b->n = h->n;
    return true;
}

/* The cells of the partition, each a plain rectangle or, around a
 * singular point, a star of Duffy-mapped triangles (see the top of this
 * file), with their first regions (maps[k] and first[k]); returns their
 * number. *any_cone: a triangle has the cone's map. */
static int make_cells(const canon *c, const partition *pt, integrator *it, cell_map *maps,
                      region *first, bool *any_cone)
{
    const breaks *bx = &pt->bx, *by = &pt->by;
    const point *sing = pt->sing;
    const int nsing = pt->nsing, ncx = bx->n - 1, ncy = by->n - 1;
    int nmaps = 0;
    *any_cone = false;
    for (int i = 0; i < ncx; i++)
        for (int j = 0; j < ncy; j++) {
            const double x0 = bx->v[i], x1 = bx->v[i + 1], y0 = by->v[j], y1 = by->v[j + 1];
            if (x1 <= x0 || y1 <= y0)
                continue;
            int inside = -1;
            for (int q = 0; q < nsing; q++)
                if (sing[q].x >= x0 && sing[q].x <= x1 && sing[q].y >= y0 && sing[q].y <= y1)
                    inside = q;
            if (inside < 0) {
                maps[nmaps] = (cell_map){.duffy = false};
                first[nmaps] = (region){.c = {0.5 * (x0 + x1), 0.5 * (y0 + y1)},
                                        .h = {0.5 * (x1 - x0), 0.5 * (y1 - y0)}, .map = nmaps,
                                        .slot = new_slot(it), .eslot = new_eslot(it)};
                nmaps++;
                continue;
            }
            /* Star decomposition from the singular point P: triangles
             * P-C_k-C_{k+1} over the cell's four sides, each Duffy-mapped,
             * so the singularity sits at u = 0 of every triangle. */
            const point P = sing[inside];
            const double C[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
            const double cell_area = (x1 - x0) * (y1 - y0);
            for (int t = 0; t < 4; t++) {
                cell_map m = {.duffy = true, .side = t, .px = P.x, .py = P.y,
                              .ax = C[t][0] - P.x, .ay = C[t][1] - P.y,
                              .dx = C[t + 1][0] - C[t][0], .dy = C[t + 1][1] - C[t][1]};
                m.jac = fabs(m.ax * m.dy - m.ay * m.dx);
                if (m.jac <= 1e-12 * cell_area)
                    continue;                   /* P on this side: no triangle */
                /* the j = 0 cone itself (j = 0 at P; not a stand-in peak) */
                if (c->rest && !(is_cone_itself(c, P) && cone_map(c, &m)))
                    ray_decay(c, &m);
                *any_cone = *any_cone || m.cone;
                maps[nmaps] = m;
                first[nmaps] = (region){.c = {0.5, 0.5}, .h = {0.5, 0.5}, .map = nmaps,
                                        .slot = new_slot(it), .eslot = new_eslot(it)};
                nmaps++;
            }
        }
    return nmaps;
}

/* Everything an integral allocated, freed. */
static void release(heap *h, cell_map *maps, region *cell_box, integrator *it)
{
    free(cell_box);
    heap_free(h);
    free(maps);
    free(it->dstore);
    free(it->estore);
    free(it->pstore);
}

/* ---- the driver ------------------------------------------------------------- */

tt_status tt_patch_integrate(const tt_patch_input *in, tt_patch_result *out)
{
    canon c;
    double flip;
    canonicalise(in, &c, &flip);
    memset(out, 0, sizeof *out);
    const double tol = in->tolerance > 0 ? in->tolerance : 1e-6;
    /* derivatives: the closed form's (base_d) plus the cubature's */
    double dval[NDIR][NCOMP], base_d[NDIR][NCOMP];
    double (*want_d)[NCOMP] = in->derivatives ? dval : NULL;
    memset(base_d, 0, sizeof base_d);

    /* (a pressure varying along the track breaks the constant magnitude:
     * the cubature below) */
    if ((!c.gradual || c.locked) && c.omega != 0.0 && !c.varying) {
        double val[NCOMP], err[NCOMP], rel;
        if (closed_form(&c, tol, val, err, &rel, want_d)) {
            store(&c, flip, val, err, rel, 0, want_d, out);
            if (in->reuse)
                in->reuse->n = 0;       /* no boxes: the next integral starts afresh */
            return TT_OK;
        }
    }
    /* the fully mobilised part in closed form, the rest by cubature, where
     * the ground path turns less than once over the patch */
    double base_val[NCOMP] = {0, 0, 0, 0}, base_err[NCOMP] = {0, 0, 0, 0};
    if (c.gradual && !c.locked && c.omega != 0.0 && !c.varying &&
        fabs(c.omega) * c.L / c.U < TWO_PI) {
        double rel;
        if (closed_form(&c, 0.1 * tol, base_val, base_err, &rel, want_d ? base_d : NULL))
            c.rest = true;
        else {
            memset(base_val, 0, sizeof base_val);
            memset(base_err, 0, sizeof base_err);
            memset(base_d, 0, sizeof base_d);
        }
    }

    partition pt;
    build_partition(&c, tol, &pt);
    /* cells -> maps and initial regions */
    const int ncx = pt.bx.n - 1, ncy = pt.by.n - 1;
    /* at most four triangles per cell (a star), one map for a plain cell */
    const size_t nmax = (size_t)(4 * (ncx > 0 ? ncx : 1) * (ncy > 0 ? ncy : 1));
    cell_map *maps = malloc(sizeof *maps * nmax);
    int nmaps = 0;
    heap h = {0};
    if (!maps)
        return TT_ERR_NO_MEMORY;
    integrator it = {.c = &c, .maps = maps, .evals = 0};
    natural_scales(&c, it.scale);
    for (int k = 0; k < NCOMP; k++)
        it.inv_scale[k] = 1.0 / it.scale[k];
    if (want_d) {
        it.dcap = 2 * nmax + 64;
        it.dstore = malloc(it.dcap * sizeof *it.dstore);   /* NULL: no derivatives after all */
    }
    if (in->reuse) {
        it.ecap = 2 * nmax + 64;
        it.estore = malloc(it.ecap * sizeof *it.estore);   /* NULL: nothing kept after all */
    }
    /* The cells' first regions, all evaluated before any refinement: a
     * budget that cannot pay for them gets nothing done (TT_ERR_BUDGET),
     * so a solve never spends more than its budget. */
    region *cell_box = NULL;      /* with in->reuse: the cells' first boxes, kept */
    if (!heap_reserve(&h, nmax))
        goto nomem;
    region *first = h.reg;
    bool any_cone;                /* a triangle with the cone's map */
    nmaps = make_cells(&c, &pt, &it, maps, first, &any_cone);

    /* a cone triangle's boxes keep their points too (kept_box) */
    if (any_cone && it.estore)
        it.pstore = malloc(it.ecap * sizeof *it.pstore);       /* NULL: no points kept */
    if (in->reuse) {
        cell_box = malloc((size_t)(nmaps > 0 ? nmaps : 1) * sizeof *cell_box);
        if (!cell_box)
            goto nomem;
        memcpy(cell_box, first, (size_t)nmaps * sizeof *cell_box);
    }
    /* the final boxes of an integral nearby, where they fit these cells */
    tt_budget *budget = in->budget;
    const size_t left = budget ? tt_budget_left(budget) : SIZE_MAX;
    const size_t own_cap = in->max_evaluations ? in->max_evaluations : DEFAULT_MAX_EVALS;
    const size_t cap = own_cap < left ? own_cap : left;
    if ((size_t)nmaps * GM_POINTS > left) {
        release(&h, maps, cell_box, &it);
        if (in->reuse)
            in->reuse->n = 0;           /* (they would not fit the next budget either) */
        if (budget)
            tt_budget_exhaust(budget);
        return budget && budget->stop == TT_ERR_CANCELLED ? TT_ERR_CANCELLED : TT_ERR_BUDGET;
    }
    /* the final boxes of an integral nearby, where they fit these cells and
     * the cap can pay for all of them and a split (else the cells' own
     * first boxes, which any budget that got this far can pay for) */
    bool seeded = it.estore && boxes_fit(in->reuse, &c, flip, tol, ncx, ncy, maps, nmaps) &&
                  (in->reuse->n + 2) * GM_POINTS <= cap;
    /* a cone triangle keeps the shape of the map its boxes were kept in,
     * so that their points stay the same in its unit square (kept_box); any
     * such shape is a valid map, so a fall-back to the first boxes below
     * may keep it */
    if (seeded && any_cone)
        for (int k = 0; k < nmaps; k++)
            if (maps[k].cone)
                maps[k].shape = in->reuse->cone[k];
    if (seeded) {
        /* the kept boxes replace the cells' first boxes, which stay known
         * (cell_box) to place them; without memory for them, those */
        h.nreg = 0;
        if (!seed_regions(&it, in->reuse, cell_box, &h)) {
            seeded = false;
            h.n = 0;
            memcpy(h.reg, cell_box, (size_t)nmaps * sizeof *h.reg);
        }
    }
    if (!seeded) {
        h.nreg = (size_t)nmaps;
        for (int k = 0; k < nmaps; k++) {
            genz_malik(&it, &h.reg[k], NULL);   /* (seed_regions may have moved the array) */
            heap_push(&h, (size_t)k);
        }
    }

    double val[NCOMP], err[NCOMP], rel_error = 0.0;
    bool converged = false, cancelled = false;
    size_t recorded = 0;          /* evaluations already spent from the budget */
    /* Refine the worst box, one at a time, keeping running totals; when
     * they say the tolerance is met, sum afresh (the running error total
     * drifts by cancellation) and decide on that. */
    sum_regions(&h, base_val, base_err, val, err);
    bool fresh = true;
    for (;;) {
        rel_error = relative_error(val, err, it.scale);
        converged = rel_error <= tol;
        if (converged || cancelled || it.evals + 2 * GM_POINTS > cap || h.n == 0) {
            if (fresh)
                break;
            sum_regions(&h, base_val, base_err, val, err);   /* confirm on exact totals */
            fresh = true;
            continue;
        }
        if (budget && it.evals - recorded >= TT_BUDGET_POLL) {
            /* long work: let the front end stop it */
            cancelled = !tt_budget_spend(budget, it.evals - recorded);
            recorded = it.evals;
            continue;
        }
        /* the first child takes the parent's place, the second a new one */
        const size_t at = heap_pop(&h), at2 = new_region(&h);
        if (at2 == SIZE_MAX)
            goto nomem;
        const region parent = h.reg[at];
        region *r = &h.reg[at], *r2 = &h.reg[at2];
        *r2 = parent;
        const int a = parent.axis;
        r->h[a] *= 0.5;
        r2->h[a] *= 0.5;
        r->c[a] -= r->h[a];
        r2->c[a] += r2->h[a];
        /* the parent's slot serves the first child (derivatives are
         * summed at the end) */
        if (parent.slot >= 0)
            r2->slot = new_slot(&it);
        if (parent.eslot >= 0)
            r2->eslot = new_eslot(&it);
        genz_malik(&it, r, NULL);
        genz_malik(&it, r2, NULL);
        sharpen_error(&it, &parent, r, r2);
        heap_push(&h, at);
        heap_push(&h, at2);
        for (int k = 0; k < NCOMP; k++) {
            val[k] += r->val[k] + r2->val[k] - parent.val[k];
            err[k] += r->err[k] + r2->err[k] - parent.err[k];
        }
        fresh = false;
    }
    if (budget) {
        tt_budget_spend(budget, it.evals - recorded);
        if (!converged && cap < own_cap && it.evals + 2 * GM_POINTS > cap)
            tt_budget_exhaust(budget);          /* it was the budget that ran out */
    }
    /* the derivatives: the closed form's plus every region's */
    bool have_d = false;
    double derr[NDIR][NCOMP];
    memset(derr, 0, sizeof derr);
    if (want_d && it.dstore) {
        memcpy(dval, base_d, sizeof dval);
        for (size_t i = 0; i < h.n; i++) {
            const int slot = h.reg[h.node[i].at].slot;
            if (slot >= 0)
                for (int k = 0; k < NDIR; k++)
                    for (int q = 0; q < NCOMP; q++) {
                        dval[k][q] += it.dstore[slot][k * NCOMP + q];
                        derr[k][q] += it.dstore[slot][NDER + k * NCOMP + q];
                    }
        }
        have_d = true;
    }
    const size_t nregions = h.n;
    if (in->reuse &&
        !(converged && keep_boxes(in->reuse, &it, flip, tol, ncx, ncy, nmaps, cell_box, &h, seeded)))
        in->reuse->n = 0;        /* nothing to start from next time */
    release(&h, maps, cell_box, &it);

    store(&c, flip, val, err, rel_error, it.evals, have_d ? dval : NULL, out);
    if (have_d)
        for (int k = 0; k < NDIR; k++) {
            out->err_dFx[k] = derr[k][0];
            out->err_dFy[k] = derr[k][1];
            out->err_dMT[k] = derr[k][2];
            out->err_dMlong[k] = derr[k][3];
        }
    out->cells = (size_t)nmaps;
    out->regions = nregions;
    out->capped = !converged && it.evals + 2 * GM_POINTS > cap;
    if (budget && budget->stop == TT_ERR_CANCELLED)
        return TT_ERR_CANCELLED;
    return converged ? TT_OK : TT_ERR_ACCURACY;

nomem:
    if (in->reuse)
        in->reuse->n = 0;
    release(&h, maps, cell_box, &it);
    return TT_ERR_NO_MEMORY;
}
