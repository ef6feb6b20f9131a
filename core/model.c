/* model.c — one operating point: kinematics -> patch integrals of both
 * tracks -> bulldozing -> resultants (20) and torques (21)-(22), the
 * consistency gap (E5), and the extensions when they are switched on. */
#include "model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bekker.h"
#include "bulldoze.h"
#include "equilibrium.h"
#include "track.h"

/* The same patch integral: everything but the accuracy asked of it. */
static bool same_patch(const tt_patch_input *a, const tt_patch_input *b)
{
    return a->length == b->length && a->width == b->width && a->belt_speed == b->belt_speed &&
           a->ground_speed == b->ground_speed && a->yaw_rate == b->yaw_rate &&
           a->offset == b->offset && a->shear_law == b->shear_law && a->tau_max == b->tau_max &&
           a->tau_max_long == b->tau_max_long && a->shear_modulus == b->shear_modulus &&
           a->tau_cohesion == b->tau_cohesion && tt_pressure_same(&a->pressure, &b->pressure);
}

/* A track's kinematics and load state as the result reports them. */
static void set_track(const tt_track_kinematics *tk, const tt_track_state *ts, tt_track_result *tr)
{
    tr->belt_speed = tk->belt_speed;
    tr->ground_speed = tk->ground_speed;
    tr->slip = tk->slip;
    tr->state = *ts;
    tr->normal_load = ts->load;
    tr->pressure = ts->pressure;           /* p = W_j/(bL) */
}

/* The patch integrals of one track: everything that does not depend on
 * the sinkage (M_T does not; docs/model.md §4). `have` (may be NULL): the
 * same track's integrals from the equilibrium (E4), taken instead of
 * integrating again when they are of this very patch and at least as
 * accurate as the model's tolerance asks. */
static tt_status integrate_track(const tt_scenario *s, const tt_track_kinematics *tk,
                                 const tt_track_state *ts, double yaw_rate, double offset,
                                 tt_budget *budget, size_t cap, const tt_patch_input *have_in,
                                 const tt_patch_result *have, tt_patch_boxes *reuse,
                                 tt_track_result *tr)
{
    set_track(tk, ts, tr);
    tt_patch_input in;
    tt_track_patch_input(s, ts, tk->belt_speed, tk->ground_speed, tk->slip, yaw_rate, offset, &in);
    in.budget = budget;
    in.reuse = reuse;
    in.max_evaluations = cap;
    tt_status st = TT_OK;
    if (have && same_patch(&in, have_in) && have_in->tolerance <= in.tolerance) {
        tr->patch = *have;
        tr->patch.evaluations = 0;              /* counted by the equilibrium */
    } else {
        st = tt_patch_integrate(&in, &tr->patch);
    }
    tr->MT = tr->patch.MT;                  /* (9) */
    tr->Fx = tr->patch.Fx;
    tr->Fy = tr->patch.Fy;
    tr->err_MT = tr->patch.err_MT;
    tr->err_Fx = tr->patch.err_Fx;
    tr->err_Fy = tr->patch.err_Fy;
    tr->evaluations = tr->patch.evaluations;
    return st;
}

static bool is_point_reflection(const tt_track_kinematics *o, const tt_track_kinematics *i,
                                const tt_track_state *so, const tt_track_state *si, double offset)
{
    /* same slip too: the Kitano-Jyozaki strength depends on it; the same
     * load with the pressure mirrored fore and aft */
    return offset == 0.0 && i->belt_speed == -o->belt_speed && i->ground_speed == -o->ground_speed &&
           i->slip == o->slip && so->load == si->load &&
           tt_pressure_is_mirror(&so->profile, &si->profile);
}

/* Everything that follows from the patch integrals and the sinkage. */
static tt_status finish(const tt_scenario *s, tt_result *r)
{
    const tt_vehicle *v = &s->vehicle;
    tt_track_result *tracks[2] = {&r->outer, &r->inner};
    for (int k = 0; k < 2; k++) {
        tt_track_result *tr = tracks[k];
        const tt_status st = tt_track_sinkage(s, &tr->state, k == 1, tr->slip, &tr->sinkage); /* given, E2/E3 */
        if (st != TT_OK) {
            tt_track_sinkage_message(s, r->message, sizeof r->message);
            return st;
        }
        tr->Fp = tt_bulldoze_force(s->soil.unit_weight, s->soil.cohesion,
                                   s->soil.friction_angle, tr->sinkage);      /* (18) */
        /* (19) is the moment of the side faces about the track centre as the
         * hull turns; straight running turns nothing, so it pushes no soil
         * sideways and has no bulldozing moment (F_p stays: the pressure a
         * turn would meet) */
        tr->Md = r->straight ? 0.0 : tt_bulldoze_moment(tr->Fp, v->track_length);
        tr->M = tr->MT + tr->Md;                                              /* (20) */
        tr->motion_resistance = 0.0;
        if (s->model.motion_resistance)                                       /* E1 */
            tr->motion_resistance =
                tt_bekker_compaction_resistance(&s->soil, v->track_width, tr->sinkage, tr->slip) +
                s->model.running_gear_coefficient * tr->normal_load;
    }
    /* (21)-(22): hull moment balance about O2 and O1, track forces T/r on
     * the centre lines. E1 adds the longitudinal resistances. */
    const double turning_force = (r->outer.M + r->inner.M) / v->tread;
    const double R_o = r->outer.motion_resistance, R_i = r->inner.motion_resistance;
    r->outer.force_from_torque = turning_force + R_o;
    /* the inner track's force points backwards: it brakes a track that
     * moves forward (brake turn, a general turn with omega_i >= 0), whose
     * resistance helps to brake it, and drives one that moves backwards
     * (pivot, omega_i < 0), whose resistance it has to overcome too */
    if (r->inner.ground_speed >= 0.0)
        r->inner.force_from_torque = turning_force - R_i;
    else
        r->inner.force_from_torque = turning_force + R_i;
    if (s->turn.mode == TT_MODE_STRAIGHT) {
        /* no turning moment: each track only overcomes its own resistance */
        r->outer.force_from_torque = R_o;
        r->inner.force_from_torque = R_i;
    }
    r->max_relative_error = 0.0;
    for (int k = 0; k < 2; k++) {
        tt_track_result *tr = tracks[k];
        tr->T = v->sprocket_radius * tr->force_from_torque;
        /* E5: what the imposed slip makes the shear give, against what the
         * moment balance needs */
        tr->gap = fabs(tr->Fy) - tr->force_from_torque;
        tr->gap_relative = tr->force_from_torque != 0.0 ? tr->gap / tr->force_from_torque : 0.0;
        tr->torque_from_shear = v->sprocket_radius * fabs(tr->Fy);
        if (tr->patch.rel_error > r->max_relative_error)
            r->max_relative_error = tr->patch.rel_error;
    }
    const double omega_i = v->sprocket_radius > 0 ? r->inner.belt_speed / v->sprocket_radius : 0;
    const double omega_o = v->sprocket_radius > 0 ? r->outer.belt_speed / v->sprocket_radius : 0;
    /* E1 steering power: what the sprockets deliver to the tracks. The
     * inner torque points backwards (above), so its power is -T_i omega_i:
     * supplied when it drives a reversed track (pivot), taken back when it
     * brakes a forward one (a general turn; 0 for a locked track) */
    r->steering_power = r->outer.T * omega_o - r->inner.T * omega_i;
    return TT_OK;
}

double tt_result_path_turns(const tt_result *r, bool *inner)
{
    const double o = r->outer.patch.turns, i = r->inner.patch.turns;
    if (inner)
        *inner = i > o;
    return i > o ? i : o;
}

tt_status tt_evaluate(const tt_scenario *s, tt_result *r)
{
    return tt_evaluate_with(s, NULL, NULL, r);
}

tt_status tt_evaluate_near(const tt_scenario *s, const tt_result *previous, tt_result *r)
{
    return tt_evaluate_with(s, previous, NULL, r);
}

tt_status tt_evaluate_with(const tt_scenario *s, const tt_result *previous, tt_budget *budget,
                           tt_result *r)
{
    return tt_evaluate_reusing(s, previous, budget, NULL, r);
}

tt_status tt_evaluate_reusing(const tt_scenario *s, const tt_result *previous, tt_budget *budget,
                              tt_equilibrium_memory *memory, tt_result *r)
{
    /* the guess is read before r is cleared: previous may be r itself */
    tt_equilibrium guess;
    const bool have_guess = previous && previous->predicted && previous->status == TT_OK;
    if (have_guess) {
        memset(&guess, 0, sizeof guess);
        guess.kin.outer.ground_speed = previous->outer.ground_speed;
        guess.kin.inner.ground_speed = previous->inner.ground_speed;
        guess.offset_s0 = previous->offset_s0;
    }
    memset(r, 0, sizeof *r);
    if (tt_scenario_validate(s, NULL, 0) != 0) {
        r->status = TT_ERR_INVALID;
        return TT_ERR_INVALID;
    }
    tt_budget own;
    if (!budget) {
        tt_budget_init(&own, TT_BUDGET_POINT, NULL, NULL);
        budget = &own;
    }
    const size_t used_before = budget->used;
    tt_kinematics_state k;
    double offset = 0.0;
    tt_status eq_status = TT_OK;
    tt_equilibrium eq = {0};
    if (s->model.kinematics == TT_KIN_PREDICTED) {          /* E4 */
        const tt_status st = tt_equilibrium_solve_reusing(s, have_guess ? &guess : NULL, budget,
                                                          memory, &eq, r->message, sizeof r->message);
        r->evaluations = budget->used - used_before;
        if (st != TT_OK && st != TT_ERR_ACCURACY) {
            if (st == TT_ERR_NO_SOLUTION && !r->message[0])
                snprintf(r->message, sizeof r->message, "no steady turn exists (the soil cannot give "
                         "the thrust the turn needs)");
            r->status = st;
            return st;
        }
        eq_status = st;             /* TT_ERR_ACCURACY: a result, flagged */
        k = eq.kin;
        offset = eq.offset_s0;
        r->predicted = true;
        r->offset_s0 = eq.offset_s0;
        r->residual = eq.residual;
    } else if (tt_kinematics_solve(s, &k, NULL, 0) != TT_OK) {
        r->status = TT_ERR_INVALID;
        return TT_ERR_INVALID;
    }
    r->straight = k.straight;
    r->turning_radius = k.turning_radius;
    r->yaw_rate = k.yaw_rate;
    r->centre_speed = k.centre_speed;

    /* the loads at these kinematics (docs/model.md §12); validation has
     * refused imposed turns that tip, the equilibrium predicted ones */
    tt_track_state so, si;
    tt_status st = tt_track_loads(s, k.yaw_rate, k.centre_speed, offset, &r->loads);
    if (st == TT_OK)
        st = tt_track_state_of(s, &r->loads, false, &so);
    if (st == TT_OK)
        st = tt_track_state_of(s, &r->loads, true, &si);
    if (st != TT_OK) {
        r->status = TT_ERR_INVALID;
        return TT_ERR_INVALID;
    }
    /* the outer patch may take half of what is left, so the inner one is
     * never starved by it */
    /* with imposed kinematics the point's own integrals start from the
     * boxes the last point nearby left (E4 keeps its own in the equilibrium) */
    const bool keep = memory && s->model.kinematics == TT_KIN_IMPOSED;
    st = integrate_track(s, &k.outer, &so, k.yaw_rate, offset, budget, tt_budget_left(budget) / 2,
                         &eq.outer_input, eq.patches ? &eq.outer_patch : NULL,
                         keep ? memory->tight[0] : NULL, &r->outer);
    tt_status st_inner;
    if (is_point_reflection(&k.outer, &k.inner, &so, &si, offset)) {
        /* pivot turn: the inner patch is the outer one turned 180 deg about
         * O, so its integrals are the same with the forces reversed
         * (docs/model.md §9, check (d)); the patch integrator gives
         * bit-identical values anyway */
        st_inner = st;
        r->inner = r->outer;
        set_track(&k.inner, &si, &r->inner);
        r->inner.patch.Fx = -r->outer.patch.Fx;
        r->inner.patch.Fy = -r->outer.patch.Fy;
        r->inner.Fx = -r->outer.Fx;
        r->inner.Fy = -r->outer.Fy;
        r->inner.evaluations = r->inner.patch.evaluations = 0;   /* none were needed */
    } else {
        st_inner = integrate_track(s, &k.inner, &si, k.yaw_rate, offset, budget, tt_budget_left(budget),
                                   &eq.inner_input, eq.patches ? &eq.inner_patch : NULL,
                                   keep ? memory->tight[1] : NULL, &r->inner);
    }
    r->evaluations = budget->used - used_before;
    /* a patch cut short by its share of the budget: the point ran out of
     * budget (its values are kept, flagged TT_ERR_ACCURACY) */
    if (r->outer.patch.capped || r->inner.patch.capped)
        tt_budget_exhaust(budget);
    if (st == TT_OK)
        st = st_inner;
    if (st == TT_OK)
        st = eq_status;
    if (st != TT_OK && st != TT_ERR_ACCURACY) {
        if (st == TT_ERR_CANCELLED)
            snprintf(r->message, sizeof r->message, "the evaluation was cancelled");
        else if (st == TT_ERR_BUDGET)
            snprintf(r->message, sizeof r->message, "the shear integrals did not fit in the work "
                     "budget (%zu evaluations)", budget->limit);
        r->status = st;
        return st;
    }
    const tt_status fin = finish(s, r);
    if (fin != TT_OK)
        st = fin;
    r->status = st;
    return st;
}

tt_status tt_evaluate_sinkage_only(const tt_scenario *s, const tt_result *previous, tt_result *r)
{
    if (s->model.kinematics == TT_KIN_PREDICTED || s->model.sinkage_source == TT_SINKAGE_BEKKER)
        return tt_evaluate(s, r);            /* the sinkage feeds back: no shortcut */
    if (tt_scenario_validate(s, NULL, 0) != 0) {
        memset(r, 0, sizeof *r);
        r->status = TT_ERR_INVALID;
        return TT_ERR_INVALID;
    }
    *r = *previous;
    const tt_status fin = finish(s, r);
    if (fin != TT_OK)
        r->status = fin;
    return r->status;
}
