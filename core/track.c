/* track.c — one track's load, pressure, sinkage and patch input (track.h). */
#include "track.h"

#include <math.h>
#include <stdio.h>

#include "bekker.h"
#include "shear.h"

bool tt_track_loads_in_play(const tt_scenario *s)
{
    return s->vehicle.cg_height != 0.0 || s->vehicle.cg_offset != 0.0 || s->model.pressure != TT_PRESSURE_UNIFORM;
}

bool tt_track_centrifugal(const tt_scenario *s)
{
    return s->model.kinematics != TT_KIN_PREDICTED || s->model.centrifugal;
}

tt_status tt_track_loads(const tt_scenario *s, double yaw_rate, double centre_speed, double offset,
                         tt_loads *out)
{
    const tt_vehicle *v = &s->vehicle;
    const double W = v->mass * TT_GRAVITY;
    const double half = 0.5 * v->mass * TT_GRAVITY;                 /* W/2: the paper's */
    *out = (tt_loads){.outer = half, .inner = half, .tip = TT_TIP_NONE};
    if (tt_track_centrifugal(s)) {
        /* d'Alembert force m w^2 (CG - O) = m w^2 (R_s, d - s0); w^2 R_s = |w| V_c
         * needs no radius (straight running: w = 0) */
        out->lateral_accel = fabs(yaw_rate) * centre_speed;
        out->longitudinal_accel = yaw_rate * yaw_rate * (v->cg_offset - offset);
    }
    /* moments about the contact plane, where the shear and the motion
     * resistance act and so move no load: roll over the tread B, pitch
     * over each track's length */
    const double transfer = v->mass * out->lateral_accel * v->cg_height / v->tread;
    if (transfer >= 0.0) {
        out->outer = half + transfer;
        out->inner = W - out->outer;     /* exact (Sterbenz): W_o + W_i == W */
    } else {
        out->inner = half - transfer;
        out->outer = W - out->inner;
    }
    /* the uniform pressure (the paper's) puts each resultant at its track's
     * centre whatever the CG: only the other models place it */
    out->centre = (s->model.pressure == TT_PRESSURE_UNIFORM)
                      ? 0.0
                      : v->cg_offset + v->cg_height * out->longitudinal_accel / TT_GRAVITY;
    if (!(out->inner > 0.0 && out->outer > 0.0)) {
        out->tip = TT_TIP_ROLL;
        return TT_ERR_RANGE;
    }
    if (!(fabs(out->centre) < 0.5 * v->track_length)) {
        out->tip = TT_TIP_PITCH;
        return TT_ERR_RANGE;
    }
    return TT_OK;
}

static void state_with(const tt_scenario *s, double load, tt_track_state *out)
{
    out->load = load;
    out->pressure = load / (s->vehicle.track_width * s->vehicle.track_length);   /* p = W_j/(bL) */
    out->contact_pressure = out->pressure;
}

tt_status tt_track_state_of(const tt_scenario *s, const tt_loads *loads, bool inner, tt_track_state *out)
{
    const tt_vehicle *v = &s->vehicle;
    state_with(s, inner ? loads->inner : loads->outer, out);
    const tt_status st = tt_pressure_solve(s->model.pressure, (int)v->road_wheels, v->track_length,
                                           loads->centre, &out->profile);
    if (st != TT_OK)
        return st;
    const double contact = out->profile.hi - out->profile.lo;
    if (contact < v->track_length)                  /* partial contact: an end lifted */
        out->contact_pressure = out->load / (v->track_width * contact);
    return TT_OK;
}

void tt_track_state_paper(const tt_scenario *s, tt_track_state *out)
{
    state_with(s, 0.5 * s->vehicle.mass * TT_GRAVITY, out);
    tt_pressure_solve(TT_PRESSURE_UNIFORM, 0, s->vehicle.track_length, 0.0, &out->profile);
}

tt_status tt_track_sinkage(const tt_scenario *s, const tt_track_state *t, bool inner, double slip,
                           double *sinkage)
{
    if (!s || !t || !sinkage)
        return TT_ERR_INVALID;
    if (s->model.sinkage_source != TT_SINKAGE_BEKKER) {
        *sinkage = (inner && s->turn.sinkage_inner_given) ? s->turn.sinkage_inner : s->turn.sinkage;
        return TT_OK;
    }
    return tt_bekker_sinkage(&s->soil, t->contact_pressure, s->vehicle.track_width, slip, sinkage);
}

void tt_track_patch_input(const tt_scenario *s, const tt_track_state *t, double belt_speed,
                          double ground_speed, double slip, double yaw_rate, double offset,
                          tt_patch_input *in)
{
    const tt_vehicle *v = &s->vehicle;
    *in = (tt_patch_input){
        .length = v->track_length, .width = v->track_width,
        .belt_speed = belt_speed, .ground_speed = ground_speed,
        .yaw_rate = yaw_rate, .offset = offset,
        .shear_law = s->model.shear_law, .shear_modulus = s->soil.shear_modulus,
        .tolerance = s->model.tolerance, .pressure = t->profile,
    };
    tt_shear_strength(s, t->pressure, slip, &in->tau_max, &in->tau_max_long);
    if (!tt_pressure_is_uniform(&t->profile)) {
        /* the part of the strength that does not grow with p: c of the
         * Mohr-Coulomb law (11), 0 for the friction laws (5), (1) */
        double c_lat, c_long;
        tt_shear_strength(s, 0.0, slip, &c_lat, &c_long);
        in->tau_cohesion = c_lat;
    }
}

void tt_track_sinkage_message(const tt_scenario *s, char *buf, size_t len)
{
    snprintf(buf, len, "the Bekker sinkage (E2) is not a finite number for these soil values: "
             "(p/(k_c/b + k_phi))^(1/n) with n = %.3g overflows", s->soil.sinkage_exponent);
}
