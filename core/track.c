/* track.c — one track's load, pressure, sinkage and patch input (track.h). */
#include "track.h"

#include "bekker.h"
#include "shear.h"

double tt_track_load(const tt_scenario *s)
{
    return 0.5 * s->vehicle.mass * TT_GRAVITY;                      /* W/2: no load transfer */
}

double tt_track_pressure(const tt_scenario *s)
{
    return tt_track_load(s) / (s->vehicle.track_width * s->vehicle.track_length);
}

tt_status tt_track_sinkage(const tt_scenario *s, bool inner, double slip, double *sinkage)
{
    if (!s || !sinkage)
        return TT_ERR_INVALID;
    if (s->model.sinkage_source != TT_SINKAGE_BEKKER) {
        *sinkage = (inner && s->turn.sinkage_inner_given) ? s->turn.sinkage_inner : s->turn.sinkage;
        return TT_OK;
    }
    return tt_bekker_sinkage(&s->soil, tt_track_pressure(s), s->vehicle.track_width, slip, sinkage);
}

void tt_track_patch_input(const tt_scenario *s, double belt_speed, double ground_speed,
                          double slip, double yaw_rate, double offset, tt_patch_input *in)
{
    const tt_vehicle *v = &s->vehicle;
    *in = (tt_patch_input){
        .length = v->track_length, .width = v->track_width,
        .belt_speed = belt_speed, .ground_speed = ground_speed,
        .yaw_rate = yaw_rate, .offset = offset,
        .shear_law = s->model.shear_law, .shear_modulus = s->soil.shear_modulus,
        .tolerance = s->model.tolerance,
    };
    tt_shear_strength(s, tt_track_pressure(s), slip, &in->tau_max, &in->tau_max_long);
}
