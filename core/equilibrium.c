/* equilibrium.c — extension E4: Wong's full steady-state equilibrium of a
 * skid-steered vehicle ("predicted" kinematics). Not the paper's model:
 * the paper imposes measured slip and skid and puts the turning centre
 * level with the vehicle centre (s0 = 0).
 *
 * Unknowns: the ground speeds V_o, V_i of the track centre lines and the
 * fore-aft offset s0 of the turning centre (patch coordinate y = s0).
 * Inputs: the sprocket speeds, hence the belt speeds U_o, U_i (14)-(15).
 * Equations (derived in docs/extensions.md, all in a LEFT turn; a right
 * turn is its mirror image and is solved as such):
 *
 *  (E4.1) lateral:      Fx_o + Fx_i + Fb_o + Fb_i + m w^2 R_s = 0
 *  (E4.2) longitudinal: Fy_o + Fy_i - R_o sg(V_o) - R_i sg(V_i) - m w^2 s0 = 0
 *  (E4.3) yaw about C:  B/2 (Fy_o - Fy_i) + Ml_o + Ml_i - Mx_o - Mx_i
 *                       - Md_o - Md_i - B/2 R_o sg(V_o) + B/2 R_i sg(V_i) = 0
 *
 * with w = (V_o - V_i)/B (17), w R_s = (V_o + V_i)/2 (16), the shear
 * integrals Fx, Fy, Mx = integral of y tau_x, Ml = integral of x tau_y of
 * core/patch.c, the bulldozing reaction on the side faces (18) with the
 * sliding direction changing at y = s0: Fb = -2 a F_p, Md = F_p (L^2/4 - a^2),
 * a = s0 clipped to the patch, and the motion resistance R (E1/E2)
 * opposing each track's travel. The centrifugal terms are present only when
 * model.centrifugal is on.
 *
 * Scaled unknowns (V/U_ref, s0/L) and scaled balances (forces / shear
 * capacity tau b L, the moment / (capacity B/2)). The patch integrals are
 * the whole cost, and it roughly doubles per digit of their tolerance, so:
 *  - fast path: Newton from a nearby solution (tt_equilibrium_solve_near,
 *    or a sweep's secant through its last two points); the Jacobian from
 *    the patch integrals' derivatives, which come from the same cubature
 *    pass as the values (patch.h), with the other terms differenced on
 *    the integrals to first order (no extra integral); each step's
 *    residual integrated only as accurately as that step can use, the
 *    tight (1e-8) integrals for the last steps, stopping at a computed
 *    relative residual of 4e-9; from tight integrals the last step is
 *    taken to first order when that adds little to their errors, so a
 *    sweep point costs one cheap evaluation with derivatives and one
 *    tight one; a pivot turn is first solved in its point-symmetric form
 *    (one unknown, one patch);
 *  - search, when the fast path fails: from each start a dog-leg on cheap
 *    (1e-5) integrals, a root that clearly is no steady turn set aside,
 *    then the same Newton, else GSL's hybrid (Powell dog-leg) solver at
 *    1e-7 and a chord-Newton polish;
 *  - every solve spends from a work budget (budget.h) and stops with
 *    TT_ERR_BUDGET or TT_ERR_CANCELLED when it runs out or is cancelled. */
#include "equilibrium.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

#include "bekker.h"
#include "bulldoze.h"
#include "patch.h"
#include "shear.h"
#include "track.h"

/* Accuracies, chosen on the measured cost (tests/unit/test_equilibrium.c
 * checks the residuals independently): the search only has to get near the
 * root; the final integrals at 1e-8 are in error by ~5e-11 of F_y (1e-9:
 * ~2e-12, at twice the cost), so residuals come out ~1e-10, inside the
 * accepted 1e-8 with a margin of 100. */
#define EQ_PATCH_TOL 1e-8         /* patch accuracy inside the solver (final stage) */
#define EQ_PATCH_TOL_COARSE 1e-7  /* patch accuracy while searching (FD Jacobian ~1 %) */
#define EQ_FD_STEP 1e-5           /* finite-difference step, scaled unknowns */
#define EQ_GOAL_COARSE 1e-7       /* search until sum |scaled residual| < this */
#define EQ_GOAL_TIGHT 1e-10       /* polish until below this */
#define EQ_RESIDUAL_ACCEPT 1e-8   /* accepted: residuals <= 1e-8 relative (docs/extensions.md) */
#define EQ_MAX_ITER 80
#define EQ_POLISH_ITER 4          /* chord-Newton steps of the polish */
#define EQ_SIGN_EPS 1e-3          /* smoothing of sg(V), relative to U_ref */
#define EQ_STRAIGHT_ITER 200      /* Brent steps of straight running */
#define EQ_TOL_LOOSEST 1e-5      /* loosest integrals of a Newton step's residual */
#define EQ_PATCH_SHARE 8          /* one patch integral may take 1/8 of the budget */
/* A coarse root this far outside what a steady turn allows (scaled
 * unknowns) is not polished: the tight integrals could not bring it back. */
#define EQ_CLEAR_REJECT 1e-3
/* A last Newton step from tight integrals may be taken to first order
 * (docs/extensions.md, E4 numerics), with derivatives from an evaluation
 * at most EQ_TAYLOR_NEAR away (scaled unknowns: their change over that
 * distance is second order), if the error it adds to any integral (its
 * derivatives' error estimates times the step) stays below EQ_TAYLOR_SHARE
 * of that integral's own estimate. */
#define EQ_TAYLOR_SHARE 0.25
#define EQ_TAYLOR_NEAR 1e-3       /* J's derivatives from at most this far (scaled unknowns) */

/* Why a root of the balances is no steady turn (docs/extensions.md, E4). */
static const char WHY_TURNS_AWAY[] =
    "the balances only close with the vehicle turning away from the slower track";
static const char WHY_FULL_SLIP[] =
    "the outer track would have to slip 100 % (the soil cannot give the thrust this turn needs)";
static const char WHY_SLIDES_OUT[] =
    "the turning centre would lie beyond the track ends (the vehicle slides out sideways)";

/* The terms of the three balances at one trial point. */
typedef struct {
    double f[3];            /* residuals, N and N*m */
    double mag[3];          /* sum of |terms| of each balance (relative residual) */
    double slip_o, slip_i;
    tt_status status;
    tt_patch_input in_o, in_i;    /* the patch integrals of this point and their inputs */
    tt_patch_result po, pi;
    bool reflected;               /* pi is po's point reflection (in_i unset) */
    double V_o, V_i, s0;          /* the point */
} eq_terms;

typedef struct {
    const tt_scenario *s;
    double U_o, U_i;        /* belt speeds (14)-(15), left-turn frame */
    double U_ref;           /* |U_o|: speed scale */
    double p;               /* the paper's mean pressure W/(2 b L): the force scale */
    tt_tip tipped;          /* the last trial point whose loads were impossible, and why */
    double cap;             /* shear capacity tau_max b L of one track: force scale */
    double tol;             /* patch tolerance */
    double user_tol;        /* model.tolerance: what the reported integrals must meet */
    tt_status patch_status; /* worst patch status seen at the last evaluation */
    size_t evaluations;
    tt_budget *budget;      /* the solve's work allowance (never NULL here) */
    size_t patch_cap;       /* most evaluations one patch integral may take */
    bool sinkage_failed;    /* the Bekker sinkage (E2) was not finite at some trial point */
    gsl_matrix *frozen;     /* Jacobian kept from the search for the polish */
    double fd_step;         /* finite-difference step of balances_df, scaled unknowns */
    bool derivs;            /* ask the patch integrals for their derivatives (the Jacobian) */
    bool loads_move;        /* the loads follow the kinematics (load transfer from a CG
                               height): the integrals' derivatives miss that, so none */
    bool straight;          /* equal belt speeds: straight running */
    bool pivot;             /* pivot turn: the inner track is driven in reverse at -U_o */
    double tight;           /* the tight patch tolerance */
    tt_equilibrium_memory memory;   /* where the tight and the cheap integrals of each track
                                       start from and leave their final boxes (entries NULL:
                                       none) */
    bool differencing;      /* a Jacobian by differences: its integrals all from the cells'
                               own first boxes, so that they share one partition */
    /* the last evaluation: GSL asks for f at a point whose Jacobian it then
     * wants (balances_df starts there again), and the polish re-checks its
     * last iterate, so each point would otherwise be integrated twice */
    struct { bool valid, derivs; double V_o, V_i, s0, tol; eq_terms t; } last;
} eq_ctx;


/* A patch status whose values can be used (TT_ERR_ACCURACY keeps them). */
static bool usable(tt_status st)
{
    return st == TT_OK || st == TT_ERR_ACCURACY;
}

/* The work is to stop: the budget is spent or the front end cancelled. */
static bool stopped(const eq_ctx *c)
{
    return c->budget->stop != TT_OK;
}

/* Direction factor of a motion resistance, which opposes the track's
 * travel. The outer track (and both in straight running) must travel
 * forwards for a solution to count, so it gets the full resistance; the
 * inner track of a brake turn may barely move over ground, where the
 * resistance is static and anything between -R and R: there the sign is
 * smoothed over EQ_SIGN_EPS*U_ref so the residual stays continuous. The
 * inner track of a pivot turn is driven in reverse as fast as the outer one
 * forwards, so it travels backwards whenever the outer track travels
 * forwards: the full resistance, which also keeps the pivot balances
 * exactly point-symmetric (V_i = -V_o, s0 = 0 is then an exact root). */
static double resistance_sign(const eq_ctx *c, bool inner, double v)
{
    if (!inner || c->straight || c->pivot)
        return v < 0.0 ? -1.0 : 1.0;
    const double e = EQ_SIGN_EPS * c->U_ref;
    return v / sqrt(v * v + e * e);
}

/* Inner-track slip per (13) as the program reports it: 1 when locked,
 * skid 1 - U/V when driven forward slower than it travels, slip 1 - V/U
 * when driven in reverse. */
static double inner_slip(int mode, double U_i, double V_i)
{
    if (mode == TT_MODE_STRAIGHT)
        return U_i != 0.0 ? 1.0 - V_i / U_i : 0.0;   /* like the outer track (12) */
    if (mode == TT_MODE_BRAKE || U_i == 0.0)
        return 1.0;
    if (U_i < 0.0)
        return 1.0 - V_i / U_i;
    return V_i != 0.0 ? 1.0 - U_i / V_i : 1.0;
}

/* Slip magnitude for E3 and Kitano-Jyozaki, kept in [0, 1]. */
static double slip_magnitude(double slip)
{
    double a = fabs(slip);
    return (a <= 1.0) ? a : 1.0;
}

static tt_status track_terms(eq_ctx *c, const tt_track_state *ts, bool inner, double U, double V,
                             double w, double s0, double slip, tt_patch_input *in, tt_patch_result *pr,
                             double *Fp, double *R)
{
    const tt_scenario *s = c->s;
    const double sl = slip_magnitude(slip);
    double z0 = 0.0;
    tt_status st = tt_track_sinkage(s, ts, inner, sl, &z0);
    if (st != TT_OK) {
        c->sinkage_failed = true;    /* the scenario, not the search: said at the end */
        return st;
    }
    *Fp = tt_bulldoze_force(s->soil.unit_weight, s->soil.cohesion, s->soil.friction_angle, z0);
    *R = 0.0;
    if (s->model.motion_resistance)       /* E1: compaction (E2) + running gear */
        *R = tt_bekker_compaction_resistance(&s->soil, s->vehicle.track_width, z0, sl)
           + s->model.running_gear_coefficient * ts->load;

    if (!pr)                          /* the caller has the patch integrals already */
        return TT_OK;
    tt_track_patch_input(s, ts, U, V, sl, w, s0, in);
    in->tolerance = c->tol;
    in->budget = c->budget;
    in->max_evaluations = c->patch_cap;
    in->derivatives = c->derivs && !c->loads_move;
    /* the tight and the cheapest integrals from the last ones' boxes (those
     * of the previous point of a sweep, or of this solve) */
    in->reuse = c->differencing ? NULL
              : c->tol <= c->tight ? c->memory.tight[inner]
              : c->tol == EQ_TOL_LOOSEST ? c->memory.cheap[inner] : NULL;
    const tt_status st_p = tt_patch_integrate(in, pr);
    in->reuse = NULL;           /* the inputs are kept with the result (eq->outer_input): they
                                   must not point into a memory that the caller frees */
    return st_p;
}

/* The inner patch is the outer one turned 180 degrees about O when the
 * inner track runs exactly backwards (U_i = -U_o, V_i = -V_o, the same
 * slip) about a turning centre level with the track centres (s0 = 0) and
 * carries the same load, its pressure the outer's mirrored fore and aft:
 * its integrals are the outer ones with the forces reversed (the moments
 * keep their sign). model.c uses the same identity in the paper's mode. */
static bool inner_is_reflection(const eq_ctx *c, double V_o, double V_i, double s0,
                                const eq_terms *t, const tt_track_state *o,
                                const tt_track_state *i)
{
    return s0 == 0.0 && c->U_i == -c->U_o && V_i == -V_o && t->slip_i == t->slip_o &&
           o->load == i->load && tt_pressure_is_mirror(&o->profile, &i->profile);
}

/* The balances (E4.1)-(E4.3) at (V_o, V_i, s0) from the patch integrals
 * po, pi and each track's bulldozing force and motion resistance. */
static void assemble(const eq_ctx *c, double V_o, double V_i, double s0, const tt_patch_result *po,
                     const tt_patch_result *pi, double Fp_o, double Fp_i, double R_o, double R_i,
                     eq_terms *t)
{
    const tt_scenario *s = c->s;
    const double B = s->vehicle.tread, L = s->vehicle.track_length;
    const double w = (V_o - V_i) / B;              /* (17) */
    const double wRs = 0.5 * (V_o + V_i);          /* w R_s from (16), no division */
    const double m = s->vehicle.mass, d = s->vehicle.cg_offset;

    /* signed moment of the lateral forces about each track centre:
     * patch.c reports M_T = sg(w) * integral(y tau_x) >= 0 */
    const double sgw = (w < 0.0) ? -1.0 : 1.0;
    const double Mx_o = sgw * po->MT, Mx_i = sgw * pi->MT;

    /* bulldozing (18) with the sliding direction changing at y = s0; the
     * passive pressure is rigid-plastic, so it acts in full against any
     * yaw and not at all in straight running */
    const double sgb = (w > 0.0) ? 1.0 : (w < 0.0 ? -1.0 : 0.0);
    const double a = fmax(-0.5 * L, fmin(0.5 * L, s0));
    const double Fb = -2.0 * a * (Fp_o + Fp_i) * sgb;
    const double Md = (Fp_o + Fp_i) * (0.25 * L * L - a * a) * sgb;

    /* the d'Alembert force m w^2 (CG - O) = m w^2 (R_s, d - s0) at the CG,
     * which lies d ahead of C: a moment -d Cx about C */
    const double cf = s->model.centrifugal ? 1.0 : 0.0;
    const double Cx = cf * m * w * wRs;            /* m w^2 R_s, outwards */
    const double Cy = -cf * m * w * w * (s0 - d);  /* its fore-aft part */
    const double Mc = (d != 0.0) ? -d * Cx : 0.0;
    const double Ro = R_o * resistance_sign(c, false, V_o), Ri = R_i * resistance_sign(c, true, V_i);

    t->f[0] = po->Fx + pi->Fx + Fb + Cx;                                      /* (E4.1) */
    t->mag[0] = fabs(po->Fx) + fabs(pi->Fx) + fabs(Fb) + fabs(Cx);
    t->f[1] = po->Fy + pi->Fy - Ro - Ri + Cy;                                 /* (E4.2) */
    t->mag[1] = fabs(po->Fy) + fabs(pi->Fy) + fabs(Ro) + fabs(Ri) + fabs(Cy);
    const double hB = 0.5 * B;
    t->f[2] = hB * (po->Fy - pi->Fy) + po->Mlong + pi->Mlong - Mx_o - Mx_i - Md
            - hB * Ro + hB * Ri;                                              /* (E4.3) */
    t->mag[2] = hB * (fabs(po->Fy) + fabs(pi->Fy)) + fabs(po->Mlong) + fabs(pi->Mlong)
              + fabs(Mx_o) + fabs(Mx_i) + fabs(Md) + hB * (fabs(Ro) + fabs(Ri));
    if (Mc != 0.0) {
        t->f[2] += Mc;
        t->mag[2] += fabs(Mc);
    }
}

/* The inner patch as the point reflection of the outer one: the forces
 * reversed, the moments kept; as functions of (v, omega, s0) the inner's
 * are the outer's at (-v, omega, -s0), which turns the derivatives. */
static void reflect_patch(const tt_patch_result *po, tt_patch_result *pi)
{
    *pi = *po;
    pi->Fx = -po->Fx;
    pi->Fy = -po->Fy;
    pi->evaluations = 0;
    static const double odd[TT_PATCH_NDIR] = {-1.0, 1.0, -1.0};   /* v, omega, s0 */
    for (int k = 0; k < TT_PATCH_NDIR; k++) {
        pi->dFx[k] = -odd[k] * po->dFx[k];
        pi->dFy[k] = -odd[k] * po->dFy[k];
        pi->dMT[k] = odd[k] * po->dMT[k];
        pi->dMlong[k] = odd[k] * po->dMlong[k];
    }
}

/* The two tracks' loads and states at a trial point: the loads follow the
 * trial kinematics, so solving for the speeds and s0 solves for the load
 * transfer with them. False (t says so) where the vehicle tips. */
static bool trial_states(eq_ctx *c, double V_o, double V_i, double s0, eq_terms *t,
                         tt_track_state *so, tt_track_state *si)
{
    const tt_scenario *s = c->s;
    const double w = (V_o - V_i) / s->vehicle.tread, wRs = 0.5 * (V_o + V_i);
    tt_loads loads;
    t->status = tt_track_loads(s, w, wRs, s0, &loads);
    if (t->status == TT_OK)
        t->status = tt_track_state_of(s, &loads, false, so);
    if (t->status == TT_OK)
        t->status = tt_track_state_of(s, &loads, true, si);
    if (t->status == TT_OK)
        return true;
    /* the vehicle tips at this trial point: no balance to evaluate */
    c->tipped = loads.tip != TT_TIP_NONE ? loads.tip : TT_TIP_PITCH;
    t->status = TT_ERR_NO_SOLUTION;
    for (int k = 0; k < 3; k++) {
        t->f[k] = NAN;
        t->mag[k] = 1.0;
    }
    return false;
}

/* Evaluate the balances (E4.1)-(E4.3) at (V_o, V_i, s0) with the patch
 * integrals at tolerance c->tol (and their derivatives if c->derivs). */
static void balances_at(eq_ctx *c, double V_o, double V_i, double s0, eq_terms *t)
{
    const tt_scenario *s = c->s;
    const double B = s->vehicle.tread;
    const double w = (V_o - V_i) / B;              /* (17) */
    tt_patch_result po = {0}, pi = {0};
    double Fp_o = 0.0, Fp_i = 0.0, R_o = 0.0, R_i = 0.0;

    t->slip_o = c->U_o != 0.0 ? 1.0 - V_o / c->U_o : 0.0;   /* (12) */
    t->slip_i = inner_slip(s->turn.mode, c->U_i, V_i);
    t->V_o = V_o;
    t->V_i = V_i;
    t->s0 = s0;
    t->reflected = false;
    memset(&t->po, 0, sizeof t->po);
    memset(&t->pi, 0, sizeof t->pi);
    tt_track_state so, si;
    if (!trial_states(c, V_o, V_i, s0, t, &so, &si))
        return;
    memset(&t->in_o, 0, sizeof t->in_o);
    t->status = track_terms(c, &so, false, c->U_o, V_o, w, s0, t->slip_o, &t->in_o, &po, &Fp_o, &R_o);
    tt_status st;
    memset(&t->in_i, 0, sizeof t->in_i);
    t->reflected = inner_is_reflection(c, V_o, V_i, s0, t, &so, &si);
    if (t->reflected) {
        st = track_terms(c, &si, true, c->U_i, V_i, w, s0, t->slip_i, NULL, NULL, &Fp_i, &R_i);
        reflect_patch(&po, &pi);     /* half the cost of a symmetric pivot point */
    } else {
        st = track_terms(c, &si, true, c->U_i, V_i, w, s0, t->slip_i, &t->in_i, &pi, &Fp_i, &R_i);
    }
    t->po = po;
    t->pi = pi;
    if (st != TT_OK && (t->status == TT_OK || t->status == TT_ERR_ACCURACY))
        t->status = st;
    c->evaluations += po.evaluations + pi.evaluations;
    assemble(c, V_o, V_i, s0, &po, &pi, Fp_o, Fp_i, R_o, R_i, t);
}

/* One track's patch integrals at (v, w, s0) to first order: the values p0
 * of the point in0 plus the derivatives of pd (p0's own, or those of an
 * evaluation nearby) times the step, whose error (the derivatives' error
 * estimates times the step) joins the values' error estimates; *change
 * gets the largest share it adds to one of them. A strength that depends
 * on the slip (the Kitano-Jyozaki law) scales its integrals. */
static void linear_patch(const eq_ctx *c, const tt_track_state *ts, const tt_patch_input *in0,
                         const tt_patch_result *p0, const tt_patch_result *pd, double U, double v,
                         double w, double s0, double slip, tt_patch_result *p, double *change)
{
    const double d[TT_PATCH_NDIR] = {v - in0->ground_speed, w - in0->yaw_rate, s0 - in0->offset};
    double dFx = 0.0, dFy = 0.0, dMT = 0.0, dMl = 0.0, eFx = 0.0, eFy = 0.0, eMT = 0.0, eMl = 0.0;
    for (int k = 0; k < TT_PATCH_NDIR; k++) {
        dFx += pd->dFx[k] * d[k];
        dFy += pd->dFy[k] * d[k];
        dMT += pd->dMT[k] * d[k];
        dMl += pd->dMlong[k] * d[k];
        eFx += pd->err_dFx[k] * fabs(d[k]);
        eFy += pd->err_dFy[k] * fabs(d[k]);
        eMT += pd->err_dMT[k] * fabs(d[k]);
        eMl += pd->err_dMlong[k] * fabs(d[k]);
    }
    *p = *p0;
    p->Fx += dFx;
    p->Fy += dFy;
    p->MT += dMT;
    p->Mlong += dMl;
    p->err_Fx += eFx;
    p->err_Fy += eFy;
    p->err_MT += eMT;
    p->err_Mlong += eMl;
    p->evaluations = 0;
    *change = fmax(fmax(eFx / p0->err_Fx, eFy / p0->err_Fy), fmax(eMT / p0->err_MT, eMl / p0->err_Mlong));
    if (!isfinite(*change))
        *change = INFINITY;
    p->rel_error = p0->rel_error * (1.0 + *change);     /* an upper bound of the new ratio */
    if (c->s->model.shear_law == TT_LAW_KITANO_JYOZAKI && in0->tau_max_long != 0.0) {
        tt_patch_input in;
        tt_track_patch_input(c->s, ts, U, v, slip_magnitude(slip), w, s0, &in);
        const double q = in.tau_max_long / in0->tau_max_long;
        p->Fy *= q;
        p->Mlong *= q;
    }
}

/* One track's patch integrals near the point (in0, p0) for balances_linear:
 * to first order with pd's derivatives, and the inputs they belong to (the
 * model reuses them); a patch in closed form (no evaluations) is simply
 * computed again, at p0's tolerance. */
static void linear_track(eq_ctx *c, const tt_track_state *ts, bool inner, double U, double V, double w,
                         double s0, double slip, const tt_patch_input *in0, const tt_patch_result *p0,
                         const tt_patch_result *pd, tt_patch_input *in, tt_patch_result *p, double *Fp,
                         double *R, double *change)
{
    if (p0->evaluations == 0) {
        c->tol = in0->tolerance;
        track_terms(c, ts, inner, U, V, w, s0, slip, in, p, Fp, R);
        return;
    }
    linear_patch(c, ts, in0, p0, pd, U, V, w, s0, slip, p, change);
    tt_track_patch_input(c->s, ts, U, V, slip_magnitude(slip), w, s0, in);
    in->tolerance = in0->tolerance;
}

/* The balances at (V_o, V_i, s0) near the point of t0: the patch integrals
 * to first order from t0's values and td's derivatives (td = t0, or a
 * nearby evaluation with derivatives; both of the same form, reflected or
 * not), everything else (the bulldozing, the sinkage that may follow the
 * slip, the resistances, the centrifugal force) computed. Cheap: no
 * integral. t gets the linearised patch results with their inputs, as an
 * evaluation would, and *change the largest change of an integral over its
 * error estimate (see linear_patch). False if a sinkage cannot be
 * computed, the vehicle tips there, or the loads move with the kinematics
 * (the patch integrals' derivatives do not follow the pressure). */
static bool balances_linear(eq_ctx *c, const eq_terms *t0, const eq_terms *td, double V_o,
                            double V_i, double s0, eq_terms *t, double *change)
{
    const tt_scenario *s = c->s;
    const double w = (V_o - V_i) / s->vehicle.tread;
    double Fp_o, Fp_i, R_o, R_i, ch_o, ch_i;
    memset(t, 0, sizeof *t);
    t->status = t0->status;
    t->slip_o = c->U_o != 0.0 ? 1.0 - V_o / c->U_o : 0.0;
    t->slip_i = inner_slip(s->turn.mode, c->U_i, V_i);
    tt_track_state so, si;
    if (c->loads_move || !trial_states(c, V_o, V_i, s0, t, &so, &si))
        return false;
    if (track_terms(c, &so, false, c->U_o, V_o, w, s0, t->slip_o, NULL, NULL, &Fp_o, &R_o) != TT_OK ||
        track_terms(c, &si, true, c->U_i, V_i, w, s0, t->slip_i, NULL, NULL, &Fp_i, &R_i) != TT_OK)
        return false;
    const double tol = c->tol;
    const bool derivs = c->derivs;
    c->derivs = false;
    ch_o = ch_i = 0.0;
    linear_track(c, &so, false, c->U_o, V_o, w, s0, t->slip_o, &t0->in_o, &t0->po, &td->po, &t->in_o,
                 &t->po, &Fp_o, &R_o, &ch_o);
    t->reflected = t0->reflected;
    if (t0->reflected) {
        /* the inner input is the outer's reflection: (-v, w, -s0) */
        tt_patch_input in_i = t0->in_o;
        in_i.ground_speed = -t0->in_o.ground_speed;
        in_i.offset = -t0->in_o.offset;
        linear_patch(c, &si, &in_i, &t0->pi, &td->pi, c->U_i, V_i, w, s0, t->slip_i, &t->pi, &ch_i);
    } else {
        linear_track(c, &si, true, c->U_i, V_i, w, s0, t->slip_i, &t0->in_i, &t0->pi, &td->pi, &t->in_i,
                     &t->pi, &Fp_i, &R_i, &ch_i);
    }
    c->tol = tol;
    c->derivs = derivs;
    *change = fmax(ch_o, ch_i);
    t->V_o = V_o;
    t->V_i = V_i;
    t->s0 = s0;
    assemble(c, V_o, V_i, s0, &t->po, &t->pi, Fp_o, Fp_i, R_o, R_i, t);
    return true;
}

/* The last point's balances at c->tol (with derivatives if c->derivs). */
static void remember(eq_ctx *c, double V_o, double V_i, double s0, const eq_terms *t)
{
    c->last.valid = true;
    c->last.V_o = V_o;
    c->last.V_i = V_i;
    c->last.s0 = s0;
    c->last.tol = c->tol;
    c->last.derivs = c->derivs;
    c->last.t = *t;
}

/* A Jacobian by differences follows: its integrals all start from the
 * cells' own first boxes (the base point's too, if it may have started from
 * kept ones), so that they share one partition and differ smoothly. */
static void start_differencing(eq_ctx *c)
{
    c->differencing = true;
    for (int k = 0; k < 2; k++)
        if (c->memory.tight[k] || c->memory.cheap[k])
            c->last.valid = false;
}

/* balances_at, remembering the last point: the same point at the same
 * tolerance gives the same integrals, so it is not integrated again. */
static void balances(eq_ctx *c, double V_o, double V_i, double s0, eq_terms *t)
{
    if (c->last.valid && c->last.V_o == V_o && c->last.V_i == V_i && c->last.s0 == s0 &&
        c->last.tol == c->tol && (c->last.derivs || !c->derivs)) {
        *t = c->last.t;
        return;
    }
    if (!tt_budget_poll(c->budget)) {    /* each trial point is a stage: ask the front end */
        memset(t, 0, sizeof *t);
        t->status = c->budget->stop;
        return;
    }
    balances_at(c, V_o, V_i, s0, t);
    remember(c, V_o, V_i, s0, t);
}

/* Relative residual: each balance against the size of its own terms (with
 * a floor of 1e-3 of the shear capacity, so a balance of near-zero forces,
 * such as the lateral one of a pivot turn, is not divided by ~0). */
static double relative_residual(const eq_ctx *c, const eq_terms *t)
{
    const double hB = 0.5 * c->s->vehicle.tread;
    const double floor_[3] = {1e-3 * c->cap, 1e-3 * c->cap, 1e-3 * c->cap * hB};
    if (t->status != TT_OK && t->status != TT_ERR_ACCURACY)
        return INFINITY;                /* not evaluated (the vehicle tips there) */
    double worst = 0.0;
    for (int k = 0; k < 3; k++)
        worst = fmax(worst, fabs(t->f[k]) / fmax(t->mag[k], floor_[k]));
    return worst;
}

#define EQ_LINEAR_STEP 1e-7       /* step of the Jacobian on linearised integrals, scaled unknowns */

/* The unknowns of the fast path: n = 3, the scaled (V_o, V_i, s0); n = 1,
 * a pivot turn reduced by its point symmetry to V_o/U_o, with V_i = -V_o
 * and s0 = 0 (the lateral and longitudinal balances then hold exactly and
 * only the yaw balance is left, at one patch integral per evaluation). */
static void unpack(const eq_ctx *c, int n, const double *z, double *V_o, double *V_i, double *s0)
{
    *V_o = c->U_ref * z[0];
    *V_i = (n == 1) ? -*V_o : c->U_ref * z[1];
    *s0 = (n == 1) ? 0.0 : c->s->vehicle.track_length * z[2];
}

/* The n scaled balances of an evaluated (or linearised) point. */
static void scaled_balances(const eq_ctx *c, int n, const eq_terms *t, double *F)
{
    const double hB = 0.5 * c->s->vehicle.tread;
    if (n == 1) {
        F[0] = t->f[2] / (c->cap * hB);
        return;
    }
    F[0] = t->f[0] / c->cap;
    F[1] = t->f[1] / c->cap;
    F[2] = t->f[2] / (c->cap * hB);
}

/* The Jacobian at z from t, the evaluation at z, when its patch integrals
 * came with derivatives (docs/model.md §8): the balances at z + h e_j with
 * the integrals to first order and everything else computed
 * (balances_linear), so no integral beyond the one at z. False without
 * derivatives (they ran out of memory). */
static bool analytic_jacobian(eq_ctx *c, int n, const double z[3], const eq_terms *t,
                              double J[3][3])
{
    if (!t->po.has_derivatives || !t->pi.has_derivatives)
        return false;
    double F0[3], Fh[3], zh[3];
    scaled_balances(c, n, t, F0);
    for (int j = 0; j < n; j++) {
        double V_o, V_i, s0;
        eq_terms th;
        memcpy(zh, z, sizeof zh);
        zh[j] += EQ_LINEAR_STEP;
        unpack(c, n, zh, &V_o, &V_i, &s0);
        double change;
        if (!balances_linear(c, t, t, V_o, V_i, s0, &th, &change))
            return false;
        scaled_balances(c, n, &th, Fh);
        for (int i = 0; i < n; i++)
            J[i][j] = (Fh[i] - F0[i]) / EQ_LINEAR_STEP;
    }
    return true;
}

static int balances_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    eq_ctx *c = params;
    const double L = c->s->vehicle.track_length, hB = 0.5 * c->s->vehicle.tread;
    eq_terms t;
    balances(c, c->U_ref * gsl_vector_get(x, 0), c->U_ref * gsl_vector_get(x, 1),
             L * gsl_vector_get(x, 2), &t);
    if (!usable(t.status) || stopped(c))
        return GSL_EBADFUNC;
    gsl_vector_set(f, 0, t.f[0] / c->cap);
    gsl_vector_set(f, 1, t.f[1] / c->cap);
    gsl_vector_set(f, 2, t.f[2] / (c->cap * hB));
    for (int k = 0; k < 3; k++)
        if (!isfinite(gsl_vector_get(f, (size_t)k)))
            return GSL_EBADFUNC;
    return GSL_SUCCESS;
}

/* The Jacobian: from the patch integrals' derivatives at x (an
 * evaluation of x with them, then balances_linear), or where there are
 * none, forward differences of the scaled balances with an absolute step
 * (the scaled unknowns are O(1), s0/L is often ~0, where a relative step as
 * in gsl_multiroot_fdjacobian would drown in the integrals' noise); in the
 * polishing stage, the Jacobian frozen at the end of the search (a chord
 * Newton: each step costs one tight evaluation and gains several digits). */
static int balances_df(const gsl_vector *x, void *params, gsl_matrix *J)
{
    eq_ctx *c = params;
    if (c->frozen) {
        gsl_matrix_memcpy(J, c->frozen);
        return GSL_SUCCESS;
    }
    const double L = c->s->vehicle.track_length;
    const double z[3] = {gsl_vector_get(x, 0), gsl_vector_get(x, 1), gsl_vector_get(x, 2)};
    eq_terms t;
    double Ja[3][3];
    c->derivs = true;
    balances(c, c->U_ref * z[0], c->U_ref * z[1], L * z[2], &t);
    c->derivs = false;
    if (!usable(t.status) || stopped(c))
        return GSL_EBADFUNC;
    if (analytic_jacobian(c, 3, z, &t, Ja)) {
        for (size_t i = 0; i < 3; i++)
            for (size_t j = 0; j < 3; j++)
                gsl_matrix_set(J, i, j, Ja[i][j]);
        return GSL_SUCCESS;
    }
    double f0buf[3], f1buf[3], xbuf[3];
    gsl_vector_view f0 = gsl_vector_view_array(f0buf, 3), f1 = gsl_vector_view_array(f1buf, 3);
    gsl_vector_view xh = gsl_vector_view_array(xbuf, 3);
    start_differencing(c);
    int st = balances_f(x, c, &f0.vector);
    for (size_t j = 0; j < 3 && st == GSL_SUCCESS; j++) {
        gsl_vector_memcpy(&xh.vector, x);
        xbuf[j] += c->fd_step;
        st = balances_f(&xh.vector, c, &f1.vector);
        for (size_t i = 0; i < 3 && st == GSL_SUCCESS; i++)
            gsl_matrix_set(J, i, j, (f1buf[i] - f0buf[i]) / c->fd_step);
    }
    c->differencing = false;
    return st;
}

static int balances_fdf(const gsl_vector *x, void *params, gsl_vector *f, gsl_matrix *J)
{
    int st = balances_f(x, params, f);
    return st == GSL_SUCCESS ? balances_df(x, params, J) : st;
}

/* One solver run from (V_o, V_i, s0) until the sum of the scaled residuals
 * is below `goal`: GSL's hybridsj (Powell's dog-leg, robust from far) or
 * newton (for the polish with the frozen Jacobian). Returns true on
 * convergence and writes the root. */
static bool solve_from(eq_ctx *c, const gsl_multiroot_fdfsolver_type *type, double V_o,
                       double V_i, double s0, double out[3], unsigned *iterations, double goal,
                       unsigned max_iter)
{
    gsl_multiroot_function_fdf F = {.f = balances_f, .df = balances_df,
                                    .fdf = balances_fdf, .n = 3, .params = c};
    gsl_vector *x = gsl_vector_alloc(3);
    gsl_multiroot_fdfsolver *solver = gsl_multiroot_fdfsolver_alloc(type, 3);
    bool ok = false;
    *iterations = 0;
    if (!x || !solver)
        goto done;
    gsl_vector_set(x, 0, V_o / c->U_ref);
    gsl_vector_set(x, 1, V_i / c->U_ref);
    gsl_vector_set(x, 2, s0 / c->s->vehicle.track_length);
    if (gsl_multiroot_fdfsolver_set(solver, &F, x) != GSL_SUCCESS)
        goto done;
    ok = gsl_multiroot_test_residual(solver->f, goal) == GSL_SUCCESS;
    for (unsigned it = 1; it <= max_iter && !ok; it++) {
        int st = gsl_multiroot_fdfsolver_iterate(solver);
        *iterations = it;
        if (gsl_multiroot_test_residual(solver->f, goal) == GSL_SUCCESS)
            ok = true;
        else if (st != GSL_SUCCESS)
            break;
    }
    /* the last iterate, also when the goal was missed (the polish then
     * judges it by its relative residual) */
    out[0] = c->U_ref * gsl_vector_get(solver->x, 0);
    out[1] = c->U_ref * gsl_vector_get(solver->x, 1);
    out[2] = c->s->vehicle.track_length * gsl_vector_get(solver->x, 2);
    if (ok) {
        /* GSL's set does not always pass on a failed evaluation (a start
         * where the vehicle tips leaves f at zero, "converged"): the root
         * must be a point the balances can be evaluated at (the last
         * evaluation, remembered: no extra integral) */
        eq_terms t;
        balances(c, out[0], out[1], out[2], &t);
        ok = usable(t.status);
    }
done:
    gsl_multiroot_fdfsolver_free(solver);
    gsl_vector_free(x);
    return ok;
}

/* ---- straight running: V_o = V_i = V, s0 = 0, one equation ---------------- */

/* NaN where the balance cannot be evaluated (no sinkage, budget spent,
 * cancelled): the only way a gsl_function can stop GSL's root finder. It
 * then reports GSL_EBADFUNC (through GSL's error handler, which the core
 * switches off: tt_status_guard_gsl). */
static double straight_balance(double V, void *params)
{
    eq_ctx *c = params;
    eq_terms t;
    balances(c, V, V, 0.0, &t);
    if (!usable(t.status))
        return NAN;
    return t.f[1] / c->cap;
}

static bool solve_straight(eq_ctx *c, double *V)
{
    /* thrust minus resistance is largest at full slip (V -> 0) and <= 0 at
     * zero slip (V = U): bracket the root in (0, U] */
    const double U = c->U_o;
    double lo = 1e-9 * U, hi = U;
    double flo = straight_balance(lo, c), fhi = straight_balance(hi, c);
    if (!(flo > 0.0) || isnan(fhi))
        return false;
    if (fhi >= -1e-12) {        /* no resistance: no slip at all */
        *V = hi;
        return true;
    }
    gsl_function F = {.function = straight_balance, .params = c};
    gsl_root_fsolver *r = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!r)
        return false;
    bool ok = false;
    if (gsl_root_fsolver_set(r, &F, lo, hi) != GSL_SUCCESS) {
        gsl_root_fsolver_free(r);
        return false;
    }
    for (int it = 0; it < EQ_STRAIGHT_ITER; it++) {
        if (gsl_root_fsolver_iterate(r) != GSL_SUCCESS)
            break;
        lo = gsl_root_fsolver_x_lower(r);
        hi = gsl_root_fsolver_x_upper(r);
        if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS) {
            ok = true;
            break;
        }
    }
    *V = gsl_root_fsolver_root(r);
    gsl_root_fsolver_free(r);
    return ok;
}

/* ---- fast path: Newton with a cheap Jacobian and tightening integrals ------- */

/* The cost of a patch integral roughly doubles per digit of tolerance
 * (default brake turn, outer patch: 0.07 ms at 1e-5, 0.24 ms at 1e-7,
 * 0.50 ms at 1e-8, 1.1 ms at 1e-9), and its true error is ~0.1 of the
 * tolerance. So: the Jacobian by one-sided differences on cheap integrals
 * (nearby points share the integrator's cell partition, so the differences
 * are smooth far below the tolerance), each Newton step's residual only
 * as accurate as that step can use, and the tight integrals only for the
 * last step and the check. */
#define EQ_TOL_JACOBIAN 1e-5      /* integrals of the finite-difference Jacobian */
#define EQ_FD_STEP_FAST 1e-5      /* its step, scaled unknowns */
#define EQ_TOL_SEARCH 1e-5        /* integrals of the dog-leg search from a cold start */
#define EQ_GOAL_SEARCH 1e-4       /* sum |scaled residual| that hands over to Newton */
#define EQ_GOAL_FAST 4e-9         /* relative residual at which Newton stops */
#define EQ_NEWTON_MAX 12
#define EQ_CONTRACTION 1e-3       /* expected residual reduction of one Newton step */
#define EQ_GOAL_STALL 1e-9        /* accepted where the integrals' noise stops Newton */
#define EQ_SLOW_GAIN 0.1          /* a step that gains less than a digit: fresh Jacobian */
#define EQ_MAX_REFRESH 4
#define EQ_NOISE_MARGIN 100       /* a residual this many tolerances up is above the noise */

/* The n scaled balances at z with the integrals at tol; false if the point
 * cannot be evaluated (or, for n = 1, the turn is not symmetric after all,
 * e.g. unequal given sinkages with motion resistance). */
static bool fast_eval(eq_ctx *c, int n, const double *z, double tol, double *F, eq_terms *t)
{
    double V_o, V_i, s0;
    unpack(c, n, z, &V_o, &V_i, &s0);
    c->tol = tol;
    balances(c, V_o, V_i, s0, t);
    if (!usable(t->status) || stopped(c))
        return false;
    const double hB = 0.5 * c->s->vehicle.tread;
    if (n == 1) {
        if (fabs(t->f[0]) > 1e-14 * t->mag[0] || fabs(t->f[1]) > 1e-14 * t->mag[1])
            return false;
        F[0] = t->f[2] / (c->cap * hB);
    } else {
        F[0] = t->f[0] / c->cap;
        F[1] = t->f[1] / c->cap;
        F[2] = t->f[2] / (c->cap * hB);
    }
    for (int k = 0; k < n; k++)
        if (!isfinite(F[k]))
            return false;
    return true;
}

static double max_abs(int n, const double *v)
{
    double m = 0.0;
    for (int k = 0; k < n; k++)
        m = fmax(m, fabs(v[k]));
    return m;
}

/* Solve A x = b (n <= 3) by Gaussian elimination with partial pivoting;
 * A and b are overwritten. False if A is singular. */
static bool solve_linear(int n, double A[3][3], double b[3], double x[3])
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[i][k]) > fabs(A[p][k]))
                p = i;
        if (!(fabs(A[p][k]) > 0.0))
            return false;
        if (p != k) {
            for (int j = 0; j < n; j++) {
                const double tmp = A[k][j];
                A[k][j] = A[p][j];
                A[p][j] = tmp;
            }
            const double tmp = b[k];
            b[k] = b[p];
            b[p] = tmp;
        }
        for (int i = k + 1; i < n; i++) {
            const double f = A[i][k] / A[k][k];
            for (int j = k; j < n; j++)
                A[i][j] -= f * A[k][j];
            b[i] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        double sum = b[k];
        for (int j = k + 1; j < n; j++)
            sum -= A[k][j] * x[j];
        x[k] = sum / A[k][k];
    }
    for (int k = 0; k < n; k++)
        if (!isfinite(x[k]))
            return false;
    return true;
}

/* The Jacobian at z, where t is the evaluation at tolerance tol: from the
 * derivatives when t has them, else by one-sided differences, all at tol
 * (the base point too: the differences are only smooth between integrals
 * on the same footing; F and t then get the base point anew). */
static bool jacobian_at(eq_ctx *c, int n, const double z[3], double tol, double F[3],
                        eq_terms *t, double J[3][3], bool *analytic)
{
    *analytic = analytic_jacobian(c, n, z, t, J);
    if (*analytic)
        return true;
    double zh[3], Fh[3];
    eq_terms th;
    const bool derivs = c->derivs;
    c->derivs = false;
    start_differencing(c);
    bool ok = fast_eval(c, n, z, tol, F, t);
    for (int j = 0; j < n && ok; j++) {
        memcpy(zh, z, sizeof zh);
        zh[j] += EQ_FD_STEP_FAST;
        ok = fast_eval(c, n, zh, tol, Fh, &th);
        for (int i = 0; i < n && ok; i++)
            J[i][j] = (Fh[i] - F[i]) / EQ_FD_STEP_FAST;
    }
    c->differencing = false;
    c->derivs = derivs;
    return ok;
}

/* An evaluation at z with its derivatives and the Jacobian from them (or
 * by differences); when from the derivatives, tJ and zJ remember the
 * evaluation and where, for a last step to first order. */
static bool fresh_jacobian(eq_ctx *c, int n, const double z[3], double tol, double F[3], eq_terms *t,
                           double J[3][3], bool *analytic, eq_terms *tJ, double zJ[3])
{
    c->derivs = true;
    if (!fast_eval(c, n, z, tol, F, t) || !jacobian_at(c, n, z, tol, F, t, J, analytic))
        return false;
    if (*analytic) {
        *tJ = *t;
        memcpy(zJ, z, 3 * sizeof *zJ);
    }
    return true;
}

/* Newton from z (n unknowns, see unpack). Each evaluation that is not yet
 * at the tight tolerance brings the Jacobian with it (the patch integrals'
 * derivatives from the same pass); a tight evaluation does not, since it is
 * the last one unless its residual is still too large, when the next step
 * reuses the Jacobian of the evaluation before (a chord step, a few 1e-4
 * off near the root) or, if that step gains less than a digit, takes a
 * fresh one. Each step's residual is integrated only as accurately as that
 * step can use. Steps that make the residual grow are halved. Returns true
 * with z at a point whose relative residual, at the tight integrals, is
 * <= EQ_GOAL_FAST (or <= EQ_GOAL_STALL where the integrals' noise stops
 * the progress); false if Newton does not get there, and the caller
 * searches. */
static bool newton_refine(eq_ctx *c, int n, double z[3], double tight, unsigned *iterations)
{
    double F[3], J[3][3];
    eq_terms t;
    double tol = fmax(tight, EQ_TOL_JACOBIAN);
    bool ok = false;
    /* the evaluation whose derivatives made J, and where (for a last step
     * taken to first order) */
    eq_terms tJ;
    double zJ[3] = {0.0, 0.0, 0.0};
    bool analytic = false;
    if (!fresh_jacobian(c, n, z, tol, F, &t, J, &analytic, &tJ, zJ))
        goto done;
    double fnorm = max_abs(n, F);
    bool j_here = true;             /* J was taken at z */
    unsigned refreshes = 0;
    for (unsigned it = 0; it < EQ_NEWTON_MAX; it++) {
        if (tol <= tight && relative_residual(c, &t) <= EQ_GOAL_FAST) {
            ok = true;
            goto done;
        }
        double A[3][3], b[3], dz[3];
        memcpy(A, J, sizeof A);
        for (int i = 0; i < n; i++)
            b[i] = -F[i];
        if (!solve_linear(n, A, b, dz))
            goto done;
        if (tol <= tight && analytic && tJ.reflected == t.reflected) {
            /* from tight integrals, the step to first order: the point's
             * integrals are these plus the derivatives times the step, if
             * that adds little to their errors and J's derivatives are from
             * close by */
            double zl[3], V_o, V_i, s0, change, far = 0.0;
            eq_terms tl;
            for (int k = 0; k < n; k++) {
                zl[k] = z[k] + dz[k];
                far = fmax(far, fabs(z[k] - zJ[k]));
            }
            unpack(c, n, zl, &V_o, &V_i, &s0);
            if (far <= EQ_TAYLOR_NEAR && balances_linear(c, &t, &tJ, V_o, V_i, s0, &tl, &change) &&
                change <= EQ_TAYLOR_SHARE && relative_residual(c, &tl) <= EQ_GOAL_FAST &&
                fmax(tl.po.rel_error, tl.pi.rel_error) <= c->user_tol) {
                *iterations += 1;
                memcpy(z, zl, (size_t)n * sizeof *z);
                c->derivs = false;              /* tl has no derivatives of its own */
                remember(c, V_o, V_i, s0, &tl);
                ok = true;
                goto done;
            }
        }
        /* the next residual should be ~EQ_CONTRACTION of this one: the
         * integrals need to resolve that, and no more */
        const double next_tol = fmin(fmax(EQ_CONTRACTION * fnorm, tight), EQ_TOL_LOOSEST);
        c->derivs = next_tol > tight;
        double zn[3], Fn[3];
        eq_terms tn;
        bool better = false;
        for (double lambda = 1.0; lambda > 0.1 && !better; lambda *= 0.5) {
            for (int k = 0; k < n; k++)
                zn[k] = z[k] + lambda * dz[k];
            better = fast_eval(c, n, zn, next_tol, Fn, &tn) && max_abs(n, Fn) < fnorm;
        }
        *iterations += 1;
        if (!better && !j_here && refreshes < EQ_MAX_REFRESH && !stopped(c)) {
            /* a chord step that failed: a Jacobian at z, then again */
            refreshes++;
            if (!fresh_jacobian(c, n, z, tol, F, &t, J, &analytic, &tJ, zJ))
                goto done;
            j_here = true;
            continue;
        }
        if (!better) {  /* no progress: at the integrals' noise, or lost */
            ok = tol <= tight && relative_residual(c, &t) <= EQ_GOAL_STALL;
            goto done;
        }
        const double gain = max_abs(n, Fn) / fnorm;
        if (tn.po.has_derivatives && analytic_jacobian(c, n, zn, &tn, J)) {
            j_here = analytic = true;
            tJ = tn;
            memcpy(zJ, zn, sizeof zJ);
        } else {
            j_here = false;
            /* slow progress means a poor Jacobian only while the residual is
             * well above the noise of the integrals it was measured with */
            if (gain > EQ_SLOW_GAIN && fnorm > EQ_NOISE_MARGIN * tol && refreshes < EQ_MAX_REFRESH) {
                refreshes++;
                if (!fresh_jacobian(c, n, zn, next_tol, Fn, &tn, J, &analytic, &tJ, zJ))
                    goto done;
                j_here = true;
            }
        }
        memcpy(z, zn, sizeof zn);
        memcpy(F, Fn, sizeof Fn);
        t = tn;
        tol = next_tol;
        fnorm = max_abs(n, F);
    }
    ok = tol <= tight && relative_residual(c, &t) <= EQ_GOAL_STALL;
done:
    c->derivs = false;
    return ok;
}

/* Why a root of the balances found on cheap integrals is clearly no
 * steady turn (NULL if it may be one; the tight check decides then). */
static const char *clearly_not_a_turn(const eq_ctx *c, const double x[3])
{
    const double L = c->s->vehicle.track_length;
    if ((x[0] - x[1]) / c->U_ref < -EQ_CLEAR_REJECT)
        return WHY_TURNS_AWAY;
    if (x[0] / c->U_ref < -EQ_CLEAR_REJECT)
        return WHY_FULL_SLIP;
    if (fabs(x[2]) / L > 0.5 + EQ_CLEAR_REJECT)
        return WHY_SLIDES_OUT;
    return NULL;
}

/* From a root y of the cheap search: the dog-leg with integrals at 1e-7,
 * then a chord-Newton polish with the tight ones; the polish starts within
 * the noise of the search and takes a few iterations. */
static bool search_and_polish(eq_ctx *c, const double y[3], double tight_tol, double x[3],
                              unsigned *total)
{
    unsigned iters = 0;
    eq_terms t;
    c->tol = fmax(tight_tol, EQ_PATCH_TOL_COARSE);
    const bool found = solve_from(c, gsl_multiroot_fdfsolver_hybridsj, y[0], y[1], y[2], x,
                                  &iters, EQ_GOAL_COARSE, EQ_MAX_ITER);
    *total += iters;
    if (found && !stopped(c)) {
        /* the Jacobian at the coarse root, for the chord-Newton polish */
        gsl_vector_view xv = gsl_vector_view_array((double[3]){x[0] / c->U_ref, x[1] / c->U_ref,
                                                               x[2] / c->s->vehicle.track_length}, 3);
        gsl_matrix *J = gsl_matrix_alloc(3, 3);   /* c->frozen is NULL here: a fresh FD Jacobian */
        if (J && balances_df(&xv.vector, c, J) == GSL_SUCCESS)
            c->frozen = J;
        else
            gsl_matrix_free(J);
    }
    c->tol = tight_tol;
    if (found && c->frozen) {
        double z[3];
        solve_from(c, gsl_multiroot_fdfsolver_newton, x[0], x[1], x[2], z, &iters,
                   EQ_GOAL_TIGHT, EQ_POLISH_ITER);
        *total += iters;
        balances(c, z[0], z[1], z[2], &t);
        if (relative_residual(c, &t) <= EQ_RESIDUAL_ACCEPT)
            memcpy(x, z, 3 * sizeof *x);
        else if (!stopped(c)) {    /* the chord steps stalled: search again, tightly */
            gsl_matrix_free(c->frozen);
            c->frozen = NULL;
            solve_from(c, gsl_multiroot_fdfsolver_hybridsj, x[0], x[1], x[2], x, &iters,
                       EQ_GOAL_TIGHT, EQ_MAX_ITER);
            *total += iters;
        }
    }
    gsl_matrix_free(c->frozen);
    c->frozen = NULL;
    return found && !stopped(c);
}

/* The search, when Newton from a nearby solution fails or there is none:
 * from each start, the dog-leg on cheap integrals; a root that is clearly
 * no steady turn is set aside (its reason kept in *why) and the next start
 * tried; else Newton with tightening integrals, and if that fails the
 * dog-leg at 1e-7 and the chord polish. So "no steady turn" is only said
 * after every start was tried, and never costs the tight integrals of a
 * root that cannot count. */
static bool full_search(eq_ctx *c, const double starts[][3], int nstarts, double tight_tol,
                        double x[3], unsigned *total, const char **why)
{
    const double L = c->s->vehicle.track_length;
    for (int k = 0; k < nstarts && !stopped(c); k++) {
        double y[3], z[3];
        unsigned it = 0;
        c->tol = fmax(tight_tol, EQ_TOL_SEARCH);
        c->fd_step = EQ_FD_STEP_FAST;   /* the search's integrals are noisier */
        const bool ok = solve_from(c, gsl_multiroot_fdfsolver_hybridsj, starts[k][0], starts[k][1],
                                   starts[k][2], y, &it, EQ_GOAL_SEARCH, EQ_MAX_ITER);
        c->fd_step = EQ_FD_STEP;
        *total += it;
        if (!ok || stopped(c))
            continue;
        const char *no = clearly_not_a_turn(c, y);
        if (no) {
            if (!*why)
                *why = no;
            continue;
        }
        z[0] = y[0] / c->U_ref;
        z[1] = y[1] / c->U_ref;
        z[2] = y[2] / L;
        if (newton_refine(c, 3, z, tight_tol, total)) {
            unpack(c, 3, z, &x[0], &x[1], &x[2]);
            return true;
        }
        if (!stopped(c) && search_and_polish(c, y, tight_tol, x, total))
            return true;
    }
    return false;
}

/* The fast path: Newton from a nearby solution (a pivot turn tries its
 * symmetric one-unknown form first). */
static bool fast_solve(eq_ctx *c, const double *near, const double *paper, double tight,
                       double x[3], unsigned *iterations)
{
    const double L = c->s->vehicle.track_length;
    double z[3];
    const double *from = near ? near : paper;
    if (c->pivot && from && from[0] > 0.0) {
        z[0] = from[0] / c->U_ref;
        if (newton_refine(c, 1, z, tight, iterations)) {
            unpack(c, 1, z, &x[0], &x[1], &x[2]);
            return true;
        }
    }
    if (near && !stopped(c)) {
        z[0] = near[0] / c->U_ref;
        z[1] = near[1] / c->U_ref;
        z[2] = near[2] / L;
        if (newton_refine(c, 3, z, tight, iterations)) {
            unpack(c, 3, z, &x[0], &x[1], &x[2]);
            return true;
        }
    }
    return false;
}

/* ---- driver ------------------------------------------------------------------ */

/* What the model can reuse: the patch integrals at the root with their
 * inputs (the model's own integrals of this point, when the inputs agree,
 * at a tighter tolerance than it asks for). */
static void keep_solution(const eq_terms *t, tt_equilibrium *eq)
{
    if (t->status != TT_OK)
        return;
    eq->outer_input = t->in_o;
    eq->outer_patch = t->po;
    eq->inner_input = t->in_i;
    eq->inner_patch = t->pi;
    eq->outer_input.budget = eq->inner_input.budget = NULL;   /* the solve's, gone after it */
    eq->patches = true;
}

static tt_status no_solution(char *err, size_t errlen, const char *why)
{
    if (err && errlen)
        snprintf(err, errlen, "%s", why);
    return TT_ERR_NO_SOLUTION;
}

static void fill_state(const eq_ctx *c, double V_o, double V_i, tt_equilibrium *eq)
{
    const tt_scenario *s = c->s;
    const double B = s->vehicle.tread;
    const double sign = (s->turn.direction == TT_DIR_RIGHT) ? -1.0 : 1.0;
    tt_kinematics_state *k = &eq->kin;
    memset(k, 0, sizeof *k);
    k->outer.belt_speed = c->U_o;
    k->outer.ground_speed = V_o;
    k->outer.slip = c->U_o != 0.0 ? 1.0 - V_o / c->U_o : 0.0;     /* (12) */
    k->inner.belt_speed = c->U_i;
    k->inner.ground_speed = V_i;
    k->inner.slip = inner_slip(s->turn.mode, c->U_i, V_i);       /* (13) */
    k->centre_speed = 0.5 * (V_o + V_i);
    k->straight = (V_o == V_i);
    k->yaw_rate = k->straight ? 0.0 : sign * (V_o - V_i) / B;     /* (17); +0 when straight */
    k->turning_radius = k->straight ? 0.0 : 0.5 * B * (V_o + V_i) / (V_o - V_i); /* (16) */
}

tt_status tt_equilibrium_solve(const tt_scenario *s, tt_equilibrium *eq, char *err, size_t errlen)
{
    return tt_equilibrium_solve_with(s, NULL, NULL, eq, err, errlen);
}

tt_status tt_equilibrium_solve_near(const tt_scenario *s, const tt_equilibrium *guess,
                                    tt_equilibrium *eq, char *err, size_t errlen)
{
    return tt_equilibrium_solve_with(s, guess, NULL, eq, err, errlen);
}

/* The solve stopped before an answer: say so, and how far it got. */
static tt_status out_of_budget(const eq_ctx *c, char *err, size_t errlen)
{
    const tt_budget *b = c->budget;
    if (err && errlen) {
        if (b->stop == TT_ERR_CANCELLED)
            snprintf(err, errlen, "the search for a steady turn was cancelled");
        else
            snprintf(err, errlen, "no steady turn found within the work budget (%zu evaluations "
                     "of the shear integrals): the integrals are too costly for these inputs",
                     b->limit);
    }
    return b->stop;
}

tt_status tt_equilibrium_solve_with(const tt_scenario *s, const tt_equilibrium *guess,
                                    tt_budget *budget, tt_equilibrium *eq, char *err,
                                    size_t errlen)
{
    return tt_equilibrium_solve_reusing(s, guess, budget, NULL, eq, err, errlen);
}

bool tt_equilibrium_memory_init(tt_equilibrium_memory *m)
{
    bool ok = true;
    for (int k = 0; k < 2; k++) {
        m->tight[k] = tt_patch_boxes_new();
        m->cheap[k] = tt_patch_boxes_new();
        ok = ok && m->tight[k] && m->cheap[k];
    }
    return ok;
}

void tt_equilibrium_memory_free(tt_equilibrium_memory *m)
{
    for (int k = 0; k < 2; k++) {
        tt_patch_boxes_free(m->tight[k]);
        tt_patch_boxes_free(m->cheap[k]);
        m->tight[k] = m->cheap[k] = NULL;
    }
}

tt_status tt_equilibrium_solve_reusing(const tt_scenario *s, const tt_equilibrium *guess,
                                       tt_budget *budget, tt_equilibrium_memory *memory,
                                       tt_equilibrium *eq, char *err, size_t errlen)
{
    if (!s || !eq)
        return TT_ERR_INVALID;
    memset(eq, 0, sizeof *eq);
    if (err && errlen)
        err[0] = '\0';
    tt_status_guard_gsl();
    tt_budget own;
    if (!budget) {
        tt_budget_init(&own, TT_BUDGET_POINT, NULL, NULL);
        budget = &own;
    }
    const size_t used_before = budget->used;

    eq_ctx c = {.s = s, .fd_step = EQ_FD_STEP, .budget = budget,
                .patch_cap = budget->limit / EQ_PATCH_SHARE};
    const double r = s->vehicle.sprocket_radius;
    const double om_o = s->turn.sprocket_speed_outer;
    double om_i;
    switch (s->turn.mode) {
    case TT_MODE_BRAKE:    om_i = 0.0; break;           /* locked inner sprocket */
    case TT_MODE_PIVOT:    om_i = -om_o; break;         /* counter-rotation */
    case TT_MODE_STRAIGHT: om_i = om_o; break;
    case TT_MODE_GENERAL:  om_i = s->turn.sprocket_speed_inner; break;
    default:
        if (err && errlen)
            snprintf(err, errlen, "turn.mode: unknown turning mode");
        return TT_ERR_INVALID;
    }
    c.U_o = r * om_o;                                   /* (14) */
    c.U_i = r * om_i;                                   /* (15) */
    c.U_ref = fabs(c.U_o);
    c.pivot = (s->turn.mode == TT_MODE_PIVOT);
    if (!(c.U_o > 0.0)) {
        if (err && errlen)
            snprintf(err, errlen, "turn.sprocket_speed_outer must be > 0 to predict a turn");
        return TT_ERR_INVALID;
    }
    if (!(c.U_o >= c.U_i))
        return no_solution(err, errlen, "the inner sprocket turns faster than the outer one");
    tt_track_state even;
    tt_track_state_paper(s, &even);
    c.p = even.pressure;                               /* scales only: W/2 uniform */
    /* a CG height moves load with the centrifugal force (docs/model.md §12) */
    c.loads_move = s->vehicle.cg_height != 0.0 && tt_track_centrifugal(s);
    double tl, tlong;
    tt_shear_strength(s, c.p, 1.0, &tl, &tlong);
    c.cap = fmax(tl, tlong) * s->vehicle.track_width * s->vehicle.track_length;
    const double tight_tol = fmin(EQ_PATCH_TOL, s->model.tolerance > 0 ? s->model.tolerance : EQ_PATCH_TOL);
    c.user_tol = s->model.tolerance > 0 ? s->model.tolerance : 1e-6;
    c.tol = c.tight = tight_tol;
    if (memory)
        c.memory = *memory;
    if (!(c.cap > 0.0))
        return no_solution(err, errlen, "the soil has no shear strength");

    eq_terms t;
    c.straight = (s->turn.mode == TT_MODE_STRAIGHT || c.U_i == c.U_o);
    if (c.straight) {
        double V = 0.0;
        const bool ok = solve_straight(&c, &V);
        eq->evaluations = budget->used - used_before;
        if (stopped(&c))
            return out_of_budget(&c, err, errlen);
        if (!ok && c.sinkage_failed) {
            if (err && errlen)
                tt_track_sinkage_message(s, err, errlen);
            return TT_ERR_RANGE;
        }
        if (!ok)
            return no_solution(err, errlen,
                               "the soil cannot give the thrust that the motion resistance needs");
        balances(&c, V, V, 0.0, &t);
        keep_solution(&t, eq);
        fill_state(&c, V, V, eq);
        eq->offset_s0 = 0.0;
        eq->residual = relative_residual(&c, &t);
        eq->iterations = 1;
        if (!(eq->residual <= EQ_RESIDUAL_ACCEPT)) {
            /* e.g. a tiny K: the thrust rises so steeply with slip that no
             * double-precision speed balances it more closely */
            if (err && errlen)
                snprintf(err, errlen, "straight running found only to a relative residual of "
                         "%.2g", eq->residual);
            return TT_ERR_ACCURACY;
        }
        return t.status == TT_ERR_ACCURACY ? TT_ERR_ACCURACY : TT_OK;
    }

    /* Starting points: a nearby solution first (it keeps sweeps on one
     * branch), then a few generic slips, the first of them (0.45, the
     * paper's mean slip) for the fast path. The imposed slips are NOT a
     * start: with predicted kinematics they do not act, so the answer must
     * not depend on them. */
    double starts[6][3];
    int nstarts = 0;
    const double *near = NULL, *paper = NULL;
    if (guess && guess->kin.outer.ground_speed > guess->kin.inner.ground_speed &&
        fabs(guess->offset_s0) < 0.5 * s->vehicle.track_length) {
        near = starts[nstarts];
        starts[nstarts][0] = guess->kin.outer.ground_speed;   /* a nearby solution first */
        starts[nstarts][1] = guess->kin.inner.ground_speed;
        starts[nstarts][2] = guess->offset_s0;
        nstarts++;
    }
    const double generic[3] = {0.45, 0.2, 0.7};
    for (int g = 0; g < 3; g++) {
        double so = generic[g];
        starts[nstarts][0] = c.U_o * (1.0 - so);
        starts[nstarts][1] = (c.U_i < 0.0) ? c.U_i * (1.0 - so)
                            : (c.U_i > 0.0 ? c.U_i / (1.0 - 0.5 * so) : 0.05 * c.U_o);
        starts[nstarts][2] = 0.0;
        if (g == 0)
            paper = starts[nstarts];
        nstarts++;
    }

    double x[3] = {0};
    unsigned total = 0;
    const char *why = NULL;
    bool found = fast_solve(&c, near, paper, tight_tol, x, &total);
    if (!found && !stopped(&c))
        found = full_search(&c, starts, nstarts, tight_tol, x, &total, &why);
    c.tol = tight_tol;      /* the reported residual: the tight integrals */
    eq->iterations = total;
    if (stopped(&c)) {
        eq->evaluations = budget->used - used_before;
        return out_of_budget(&c, err, errlen);
    }
    if (!found && c.sinkage_failed) {
        eq->evaluations = budget->used - used_before;
        if (err && errlen)
            tt_track_sinkage_message(s, err, errlen);
        return TT_ERR_RANGE;
    }
    if (!found) {
        eq->evaluations = budget->used - used_before;
        if (!why && c.tipped == TT_TIP_ROLL)
            why = "no steady turn satisfies the force and moment balances; the search met turns in "
                  "which the centrifugal force lifts the inner track (vehicle.cg_height)";
        if (!why && c.tipped == TT_TIP_PITCH)
            why = "no steady turn satisfies the force and moment balances; the search met turns in "
                  "which the load leaves a track end (vehicle.cg_offset, vehicle.cg_height)";
        return no_solution(err, errlen, why ? why
                           : "no steady turn satisfies the force and moment balances "
                             "(the soil cannot give the thrust this turn needs)");
    }
    balances(&c, x[0], x[1], x[2], &t);
    eq->evaluations = budget->used - used_before;
    if (stopped(&c))
        return out_of_budget(&c, err, errlen);
    keep_solution(&t, eq);
    eq->residual = relative_residual(&c, &t);
    eq->offset_s0 = x[2];
    fill_state(&c, x[0], x[1], eq);

    const double L = s->vehicle.track_length;
    if (!(x[0] > x[1]))
        return no_solution(err, errlen, WHY_TURNS_AWAY);
    if (!(x[0] > 0.0))
        return no_solution(err, errlen, WHY_FULL_SLIP);
    if (!(fabs(x[2]) < 0.5 * L))
        return no_solution(err, errlen, WHY_SLIDES_OUT);
    if (!(eq->residual <= EQ_RESIDUAL_ACCEPT)) {
        if (err && errlen)
            snprintf(err, errlen, "steady turn found only to a relative residual of %.2g", eq->residual);
        return TT_ERR_ACCURACY;
    }
    if (t.status == TT_ERR_ACCURACY) {
        /* the residual is only as good as integrals that missed their
         * tolerance (their evaluation cap was reached) */
        if (err && errlen)
            snprintf(err, errlen, "steady turn found, but its shear integrals did not reach "
                     "their tolerance");
        return TT_ERR_ACCURACY;
    }
    return TT_OK;
}
