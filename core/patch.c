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
 * smooth integrands. Every cell is then integrated with the adaptive
 * Genz-Malik 7/5 rule (17 points per 2-D box, the degree-5 rule embedded
 * as error estimate), always subdividing the box with the worst error
 * until all four integrals meet the tolerance. */
#include "patch.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "shear.h"

#define NCOMP 4            /* Fx, Fy, y*tau_x, x*tau_y */
#define MAX_BREAKS (24 + TT_PRESSURE_MAX_CUTS)
#define NEAR 0.25        /* a singular point this close outside the patch (relative) still shapes it */
#define DEFAULT_MAX_EVALS 4000000u

/* ---- integrand ------------------------------------------------------------ */

/* A track in canonical form: belt speed U >= 0 (a reverse-driven track is
 * point-reflected, which leaves M_T and the moments unchanged and flips
 * the forces). */
typedef struct {
    double U, v, omega, s0, L, b;
    double tau_lat, tau_long, K;
    bool gradual, locked;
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

/* The integrand at (x, y) for a prepared line y = const (see shear.h). */
static void integrand_on_line(const canon *c, const tt_shear_line *line, double x, double y,
                              double f[NCOMP])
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
    if (line) {
        /* (5)/(11): 1 - e^(-j/K); expm1 only where the difference would
         * cancel (j < K/2: 1 - e^(-1/2) loses under one bit), since exp is
         * about half the cost and most of the patch is well mobilised */
        const double jk = tt_shear_line_displacement(line, wx) / c->K;
        mob = jk < 0.5 ? -expm1(-jk) : 1.0 - exp(-jk);
    }
    double tau_lat = c->tau_lat, tau_long = c->tau_long;
    if (c->varying)
        strength_at(c, y, &tau_lat, &tau_long);
    const double inv = 1.0 / sqrt(vs2);
    const double tx = tau_lat * mob * (-vsx) * inv;       /* tau cos(delta), (10) */
    const double ty = tau_long * mob * (-vsy) * inv;      /* tau sin(delta) */
    f[0] = tx;
    f[1] = ty;
    f[2] = y * tx;
    f[3] = x * ty;
}

/* NULL when the shear is fully mobilised everywhere (no displacement needed). */
static const tt_shear_line *prepare_line(const canon *c, double y, tt_shear_line *line)
{
    if (!c->gradual || c->locked)
        return NULL;
    tt_shear_line_init(line, c->U, c->omega, y - c->s0, c->y_edge - c->s0);
    return line;
}

static void integrand(const canon *c, double x, double y, double f[NCOMP])
{
    tt_shear_line line;
    integrand_on_line(c, prepare_line(c, y, &line), x, y, f);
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
    c->gradual = tt_shear_is_gradual(in->shear_law) && in->shear_modulus > 0.0;
    c->locked = (c->U == 0.0);   /* theta -> infinity: fully mobilised ((6)-(7)) */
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
    integrand(&c, flip * x, flip * y, f);
    *tau_x = flip * f[0];
    *tau_y = flip * f[1];
}

/* ---- regions ---------------------------------------------------------------- */

/* A cell of the partition: either a plain rectangle, or a triangle with
 * its singular vertex P Duffy-mapped from the unit square:
 *   (x, y) = P + u (A - P) + u s (B - A),  dA = u |det(A-P, B-A)| du ds. */
typedef struct {
    bool duffy;
    double px, py, ax, ay, dx, dy, jac;
} cell_map;

typedef struct {
    double c[2], h[2];            /* parameter-space box: centre, half widths */
    int map;                      /* index into the cell maps */
    int axis;                     /* axis to split next */
    double val[NCOMP], err[NCOMP];
    double key;                   /* weighted worst error (heap order) */
} region;

typedef struct {
    const canon *c;
    const cell_map *maps;
    double scale[NCOMP];          /* natural magnitudes, to weigh errors */
    size_t evals;
} integrator;

/* The 17 Genz-Malik points of a box in its parameter space (u, s), in the
 * order the rule combines them: centre, the two axes at +-l2 and +-l4,
 * the four corners at l4, the four corners at l5. */
enum { GM_POINTS = 17 };

/* Which of the 7 distinct values of u (resp. s) each point has, in the
 * point order above: 0 centre, 1-2 at +-l2, 3-4 at +-l4, 5-6 at +-l5. */
static const int u_line[GM_POINTS] = {0, 1, 2, 3, 4, 0, 0, 0, 0, 4, 4, 3, 3, 6, 6, 5, 5};
static const int s_line[GM_POINTS] = {0, 0, 0, 0, 0, 1, 2, 3, 4, 4, 3, 4, 3, 6, 5, 6, 5};

/* Evaluate the integrand at the 17 points of one box. Points on one line
 * y = const share its shear geometry (contact time, hull rotation: a
 * sincos and a division, about a third of the cost of a point). In a plain
 * box the 17 points lie on 7 lines s = const, and so they do in a Duffy
 * triangle over a horizontal side (B - A along x, so y = P_y + u A_y
 * depends on u alone: 7 lines u = const); a triangle over a vertical side
 * has 17 distinct lines. The values are the same as point by point. */
static void eval_points(integrator *it, const cell_map *m, const double u[GM_POINTS],
                        const double s[GM_POINTS], double f[GM_POINTS][NCOMP])
{
    const canon *c = it->c;
    const int *shared = !m->duffy ? s_line : (m->dy == 0.0 ? u_line : NULL);
    tt_shear_line ln[7];
    const tt_shear_line *lp[7] = {NULL};
    bool ready[7] = {false};
    for (int q = 0; q < GM_POINTS; q++) {
        double x = u[q], y = s[q];
        if (m->duffy) {
            /* (x, y) = P + u (A - P) + u s (B - A) */
            x = m->px + u[q] * (m->ax + s[q] * m->dx);
            y = m->py + u[q] * (m->ay + s[q] * m->dy);
        }
        if (shared) {
            const int l = shared[q];
            if (!ready[l]) {
                lp[l] = prepare_line(c, y, &ln[l]);
                ready[l] = true;
            }
            integrand_on_line(c, lp[l], x, y, f[q]);
        } else {
            integrand(c, x, y, f[q]);
        }
        if (m->duffy) {
            const double w = u[q] * m->jac;        /* dA = u |det| du ds */
            for (int k = 0; k < NCOMP; k++)
                f[q][k] *= w;
        }
    }
}

/* Genz-Malik degree-7 rule with embedded degree-5 rule, 2-D (Genz & Malik
 * 1980; the weights as in Johnson's hcubature). */
static void genz_malik(integrator *it, region *r)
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
    const double u[GM_POINTS] = {
        cx,
        cx + hx * l2, cx - hx * l2, cx + hx * l4, cx - hx * l4,      /* axis 0 */
        cx, cx, cx, cx,                                              /* axis 1 */
        cx - hx * l4, cx - hx * l4, cx + hx * l4, cx + hx * l4,      /* corners l4 */
        cx - hx * l5, cx - hx * l5, cx + hx * l5, cx + hx * l5};     /* corners l5 */
    const double s[GM_POINTS] = {
        cy,
        cy, cy, cy, cy,
        cy + hy * l2, cy - hy * l2, cy + hy * l4, cy - hy * l4,
        cy - hy * l4, cy + hy * l4, cy - hy * l4, cy + hy * l4,
        cy - hy * l5, cy + hy * l5, cy - hy * l5, cy + hy * l5};
    double f[GM_POINTS][NCOMP];
    eval_points(it, m, u, s, f);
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
    double worst = 0.0;
    for (int k = 0; k < NCOMP; k++) {
        const double t2 = s2[0][k] + s2[1][k], t3 = s3[0][k] + s3[1][k];
        const double r7 = w1 * f0[k] + w2 * t2 + w3 * t3 + w4 * s4[k] + w5 * s5[k];
        const double r5 = e1 * f0[k] + e2 * t2 + e3 * t3 + e4 * s4[k];
        r->val[k] = vol * r7;
        r->err[k] = vol * fabs(r7 - r5);
        const double wk = r->err[k] / it->scale[k];
        if (wk > worst) worst = wk;
    }
    r->key = worst;

    /* Split where the fourth difference is largest (hcubature's choice),
     * weighing the components by their scales. */
    const double ratio = (l2 * l2) / (l4 * l4);
    double d[2] = {0, 0};
    for (int ax = 0; ax < 2; ax++)
        for (int k = 0; k < NCOMP; k++)
            d[ax] += fabs(s2[ax][k] - 2 * f0[k] - ratio * (s3[ax][k] - 2 * f0[k])) / it->scale[k];
    r->axis = (d[1] > d[0]) ? 1 : 0;
}

/* The embedded estimate |R7 - R5| is the error of the degree-5 rule, far
 * above that of the degree-7 result we keep. After a split, the change
 * |R7(parent) - R7(children)| measures the parent's degree-7 error, which
 * bounds the children's once the rule converges. Use it when it is
 * smaller (shared in proportion to the children's own estimates), but
 * never claim more than SHARPEN_LIMIT times better than the embedded rule.
 * The randomised comparison with the independent reference (tests) checks
 * that the estimate stays above the true error. */
#define SHARPEN_LIMIT 4.0

static void sharpen_error(const integrator *it, const region *parent, region *a, region *b)
{
    double worst_a = 0.0, worst_b = 0.0;
    for (int k = 0; k < NCOMP; k++) {
        const double change = fabs(parent->val[k] - (a->val[k] + b->val[k]));
        const double sum = a->err[k] + b->err[k];
        if (sum > 0.0 && change < sum) {
            const double ea = fmax(change * a->err[k] / sum, a->err[k] / SHARPEN_LIMIT);
            const double eb = fmax(change * b->err[k] / sum, b->err[k] / SHARPEN_LIMIT);
            a->err[k] = ea;
            b->err[k] = eb;
        }
        worst_a = fmax(worst_a, a->err[k] / it->scale[k]);
        worst_b = fmax(worst_b, b->err[k] / it->scale[k]);
    }
    a->key = worst_a;
    b->key = worst_b;
}

/* ---- a max-heap of regions by key ------------------------------------------- */

typedef struct {
    region *r;
    size_t n, cap;
} heap;

static bool heap_push(heap *h, const region *r)
{
    if (h->n == h->cap) {
        const size_t cap = h->cap ? 2 * h->cap : 256;
        region *p = realloc(h->r, cap * sizeof *p);
        if (!p)
            return false;
        h->r = p;
        h->cap = cap;
    }
    size_t i = h->n++;
    while (i > 0) {
        const size_t parent = (i - 1) / 2;
        if (h->r[parent].key >= r->key)
            break;
        h->r[i] = h->r[parent];
        i = parent;
    }
    h->r[i] = *r;
    return true;
}

static region heap_pop(heap *h)
{
    region top = h->r[0];
    const region last = h->r[--h->n];
    size_t i = 0;
    for (;;) {
        size_t child = 2 * i + 1;
        if (child >= h->n)
            break;
        if (child + 1 < h->n && h->r[child + 1].key > h->r[child].key)
            child++;
        if (last.key >= h->r[child].key)
            break;
        h->r[i] = h->r[child];
        i = child;
    }
    if (h->n > 0)
        h->r[i] = last;
    return top;
}

static void sum_regions(const heap *h, double val[NCOMP], double err[NCOMP])
{
    for (int k = 0; k < NCOMP; k++)
        val[k] = err[k] = 0.0;
    for (size_t i = 0; i < h->n; i++)
        for (int k = 0; k < NCOMP; k++) {
            val[k] += h->r[i].val[k];
            err[k] += h->r[i].err[k];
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

typedef struct { double x, y; } point;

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
        rel = fmax(rel, err[k] / fmax(fabs(val[k]), floor_fraction[k] * scale[k]));
    return rel;
}

/* The canonical integrals back in the track's own frame. */
static void store(const canon *c, double flip, const double val[NCOMP], const double err[NCOMP],
                  double rel_error, size_t evaluations, tt_patch_result *out)
{
    out->Fx = flip * val[0];
    out->Fy = flip * val[1];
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
}

/* ---- fully mobilised patches: closed form ----------------------------------- */

/* a^n asinh(b/|a|), which tends to 0 with a (n >= 2) */
static double pow_asinh(double a, int n, double b)
{
    if (a == 0.0)
        return 0.0;
    const double an = (n == 2) ? a * a : a * a * a;
    return an * asinh(b / fabs(a));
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
 * and the bound may miss the tolerance: false, and the cubature does it. */
static bool closed_form(const canon *c, double tol, double val[NCOMP], double err[NCOMP],
                        double *rel_error)
{
    const double px = (c->U - c->v) / c->omega, py = c->s0;
    const double xs[2] = {-0.5 * c->b - px, 0.5 * c->b - px};
    const double ys[2] = {-0.5 * c->L - py, 0.5 * c->L - py};
    double I[4] = {0, 0, 0, 0}, A[4] = {0, 0, 0, 0};   /* X/r, Y/r, X^2/r, Y^2/r; magnitudes */
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            const double X = xs[i], Y = ys[j], r = hypot(X, Y);
            const double sgn = (i == j) ? 1.0 : -1.0;            /* + - - + */
            const double x2 = pow_asinh(X, 2, Y), y2 = pow_asinh(Y, 2, X);
            const double x3 = pow_asinh(X, 3, Y), y3 = pow_asinh(Y, 3, X), xyr = X * Y * r;
            I[0] += sgn * (0.5 * x2 + 0.5 * Y * r);
            I[1] += sgn * (0.5 * y2 + 0.5 * X * r);
            I[2] += sgn * (x3 / 3.0 + xyr / 6.0 - y3 / 6.0);
            I[3] += sgn * (y3 / 3.0 + xyr / 6.0 - x3 / 6.0);
            /* magnitudes of every term: what the rounding is relative to */
            A[0] += 0.5 * (fabs(x2) + fabs(Y * r));
            A[1] += 0.5 * (fabs(y2) + fabs(X * r));
            A[2] += fabs(x3) / 3.0 + fabs(xyr) / 6.0 + fabs(y3) / 6.0;
            A[3] += fabs(y3) / 3.0 + fabs(xyr) / 6.0 + fabs(x3) / 6.0;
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
    double scale[NCOMP];
    natural_scales(c, scale);
    *rel_error = relative_error(val, err, scale);
    for (int k = 0; k < NCOMP; k++)
        if (!isfinite(val[k]) || !isfinite(err[k]))
            return false;
    return *rel_error <= tol;
}

/* ---- the driver ------------------------------------------------------------- */

tt_status tt_patch_integrate(const tt_patch_input *in, tt_patch_result *out)
{
    canon c;
    double flip;
    canonicalise(in, &c, &flip);
    memset(out, 0, sizeof *out);
    const double tol = in->tolerance > 0 ? in->tolerance : 1e-6;

    /* (a pressure varying along the track breaks the constant magnitude:
     * the cubature below) */
    if ((!c.gradual || c.locked) && c.omega != 0.0 && !c.varying) {
        double val[NCOMP], err[NCOMP], rel;
        if (closed_form(&c, tol, val, err, &rel)) {
            store(&c, flip, val, err, rel, 0, out);
            return TT_OK;
        }
    }

    const double hb = 0.5 * c.b;
    breaks bx = {.n = 0}, by = {.n = 0};
    add_break(&bx, -hb, 0);
    add_break(&bx, hb, 0);
    add_break(&by, c.ylo, 0);
    add_break(&by, c.yhi, 0);
    if (c.varying) {
        /* the pressure's lift-off line and wheel peaks and troughs: no
         * cell spans a kink or a period of the pressure */
        double cuts[TT_PRESSURE_MAX_CUTS];
        const int ncuts = tt_pressure_cuts(&in->pressure, cuts, TT_PRESSURE_MAX_CUTS);
        for (int k = 0; k < ncuts; k++)
            add_break(&by, flip * cuts[k], 0);
    }

    point sing[2];
    int nsing = 0;
    if (c.omega != 0.0) {
        /* V_s = 0 at x* = (U - v)/omega, y = s0 */
        sing[nsing].x = (c.U - c.v) / c.omega;
        sing[nsing].y = c.s0;
        nsing++;
        /* j = 0 again at y = 2 s0 - y_e, omega X0 = U phi/tan(phi) */
        if (c.gradual && !c.locked) {
            const double phi = c.omega * (c.y_edge - c.s0) / c.U;
            const double tp = tan(phi);
            if (fabs(tp) > 1e-300) {
                const double phicot = fabs(phi) < 1e-6 ? 1.0 - phi * phi / 3.0 : phi / tp;
                sing[nsing].x = (c.U * phicot - c.v) / c.omega;
                sing[nsing].y = 2.0 * c.s0 - c.y_edge;
                nsing++;
            }
        }
    }
    /* Keep the singular points that matter: inside the patch, or close
     * outside it — then the nearest boundary point stands in for them, since
     * the integrand varies steeply there. */
    int nkeep = 0;
    for (int q = 0; q < nsing; q++) {
        const double px = fmin(fmax(sing[q].x, -hb), hb), py = fmin(fmax(sing[q].y, c.ylo), c.yhi);
        const double dx = (sing[q].x - px) / c.b, dy = (sing[q].y - py) / c.L;
        if (!isfinite(sing[q].x) || !isfinite(sing[q].y) || dx * dx + dy * dy > NEAR * NEAR)
            continue;
        sing[nkeep].x = px;
        sing[nkeep].y = py;
        nkeep++;
    }
    nsing = nkeep;

    /* Grade the shear build-up behind the leading edge: j ~ d |V_s|/U,
     * so 1 - e^(-j/K) changes over d ~ K U/|V_s|. */
    if (c.gradual && !c.locked) {
        double vmax = 0.0;
        for (int e = -1; e <= 1; e += 2) {
            const double wx = c.v + c.omega * e * hb;
            const double vsx = c.omega * (c.y_edge - c.s0), vsy = wx - c.U;
            const double vsn = sqrt(vsx * vsx + vsy * vsy);
            if (vsn > vmax) vmax = vsn;
        }
        if (vmax > 0.0) {
            double w = c.K * c.U / vmax;
            for (int k = 0; k < 12 && w < c.yhi - c.ylo; k++, w *= 3.0)
            {
                /* a grading line close to a singular point would make the
                 * star cell around it thin and its neighbour nearly singular */
                const double yb = c.y_edge - w;
                bool near_singular = false;
                for (int q = 0; q < nsing; q++)
                    near_singular = near_singular || fabs(yb - sing[q].y) < 0.75 * c.b;
                if (!near_singular)
                    add_break(&by, yb, 0.02 * w);
            }
        }
    }
    /* Two singular points never share a cell: cut between them. */
    if (nsing == 2) {
        /* cut across the larger separation, which keeps both cells squarer */
        const double dx = fabs(sing[0].x - sing[1].x), dy = fabs(sing[0].y - sing[1].y);
        if (dx > dy)
            add_break(&bx, 0.5 * (sing[0].x + sing[1].x), 0.0);
        else if (dy > 0)
            add_break(&by, 0.5 * (sing[0].y + sing[1].y), 0.0);
        else
            nsing = 1;                      /* the same point */
    }
    sort_breaks(&bx);
    sort_breaks(&by);

    /* cells -> maps and initial regions */
    const int ncx = bx.n - 1, ncy = by.n - 1;
    /* at most four triangles per cell (a star), one map for a plain cell */
    cell_map *maps = malloc(sizeof *maps * (size_t)(4 * (ncx > 0 ? ncx : 1) * (ncy > 0 ? ncy : 1)));
    int nmaps = 0;
    heap h = {0};
    if (!maps)
        return TT_ERR_NO_MEMORY;
    integrator it = {.c = &c, .maps = maps, .evals = 0};
    natural_scales(&c, it.scale);
    /* The cells' first regions, all evaluated before any refinement: a
     * budget that cannot pay for them gets nothing done (TT_ERR_BUDGET),
     * so a solve never spends more than its budget. */
    region *first = malloc(sizeof *first * (size_t)(4 * (ncx > 0 ? ncx : 1) * (ncy > 0 ? ncy : 1)));
    if (!first)
        goto nomem;
    for (int i = 0; i < ncx; i++)
        for (int j = 0; j < ncy; j++) {
            const double x0 = bx.v[i], x1 = bx.v[i + 1], y0 = by.v[j], y1 = by.v[j + 1];
            if (x1 <= x0 || y1 <= y0)
                continue;
            int inside = -1;
            for (int q = 0; q < nsing; q++)
                if (sing[q].x >= x0 && sing[q].x <= x1 && sing[q].y >= y0 && sing[q].y <= y1)
                    inside = q;
            if (inside < 0) {
                maps[nmaps] = (cell_map){.duffy = false};
                first[nmaps] = (region){.c = {0.5 * (x0 + x1), 0.5 * (y0 + y1)},
                                        .h = {0.5 * (x1 - x0), 0.5 * (y1 - y0)}, .map = nmaps};
                nmaps++;
                continue;
            }
            /* Star decomposition from the singular point P: triangles
             * P-C_k-C_{k+1} over the cell's four sides, each Duffy-mapped,
             * so the singularity sits at u = 0 of every triangle. */
            const point P = sing[inside];
            const point C[5] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
            const double cell_area = (x1 - x0) * (y1 - y0);
            for (int t = 0; t < 4; t++) {
                cell_map m = {.duffy = true, .px = P.x, .py = P.y,
                              .ax = C[t].x - P.x, .ay = C[t].y - P.y,
                              .dx = C[t + 1].x - C[t].x, .dy = C[t + 1].y - C[t].y};
                m.jac = fabs(m.ax * m.dy - m.ay * m.dx);
                if (m.jac <= 1e-12 * cell_area)
                    continue;                   /* P on this side: no triangle */
                maps[nmaps] = m;
                first[nmaps] = (region){.c = {0.5, 0.5}, .h = {0.5, 0.5}, .map = nmaps};
                nmaps++;
            }
        }

    tt_budget *budget = in->budget;
    const size_t left = budget ? tt_budget_left(budget) : SIZE_MAX;
    if ((size_t)nmaps * GM_POINTS > left) {
        free(first);
        free(maps);
        if (budget)
            tt_budget_exhaust(budget);
        return budget && budget->stop == TT_ERR_CANCELLED ? TT_ERR_CANCELLED : TT_ERR_BUDGET;
    }
    for (int k = 0; k < nmaps; k++) {
        genz_malik(&it, &first[k]);
        if (!heap_push(&h, &first[k])) {
            free(first);
            goto nomem;
        }
    }
    free(first);

    const size_t own_cap = in->max_evaluations ? in->max_evaluations : DEFAULT_MAX_EVALS;
    const size_t cap = own_cap < left ? own_cap : left;
    double val[NCOMP], err[NCOMP], rel_error = 0.0;
    bool converged = false, cancelled = false;
    size_t recorded = 0;          /* evaluations already spent from the budget */
    /* Refine the worst box, one at a time, keeping running totals; when
     * they say the tolerance is met, sum afresh (the running error total
     * drifts by cancellation) and decide on that. */
    sum_regions(&h, val, err);
    bool fresh = true;
    for (;;) {
        rel_error = relative_error(val, err, it.scale);
        converged = rel_error <= tol;
        if (converged || cancelled || it.evals + 2 * GM_POINTS > cap || h.n == 0) {
            if (fresh)
                break;
            sum_regions(&h, val, err);              /* confirm on exact totals */
            fresh = true;
            continue;
        }
        if (budget && it.evals - recorded >= TT_BUDGET_POLL) {
            /* long work: let the front end stop it */
            cancelled = !tt_budget_spend(budget, it.evals - recorded);
            recorded = it.evals;
            continue;
        }
        const region parent = heap_pop(&h);
        region r = parent, r2 = parent;
        const int a = r.axis;
        r.h[a] *= 0.5;
        r2.h[a] *= 0.5;
        r.c[a] -= r.h[a];
        r2.c[a] += r2.h[a];
        genz_malik(&it, &r);
        genz_malik(&it, &r2);
        sharpen_error(&it, &parent, &r, &r2);
        if (!heap_push(&h, &r) || !heap_push(&h, &r2)) goto nomem;
        for (int k = 0; k < NCOMP; k++) {
            val[k] += r.val[k] + r2.val[k] - parent.val[k];
            err[k] += r.err[k] + r2.err[k] - parent.err[k];
        }
        fresh = false;
    }
    if (budget) {
        tt_budget_spend(budget, it.evals - recorded);
        if (!converged && cap < own_cap && it.evals + 2 * GM_POINTS > cap)
            tt_budget_exhaust(budget);          /* it was the budget that ran out */
    }
    const size_t nregions = h.n;
    free(h.r);
    free(maps);

    store(&c, flip, val, err, rel_error, it.evals, out);
    out->cells = (size_t)nmaps;
    out->regions = nregions;
    out->capped = !converged && it.evals + 2 * GM_POINTS > cap;
    if (budget && budget->stop == TT_ERR_CANCELLED)
        return TT_ERR_CANCELLED;
    return converged ? TT_OK : TT_ERR_ACCURACY;

nomem:
    free(h.r);
    free(maps);
    return TT_ERR_NO_MEMORY;
}
