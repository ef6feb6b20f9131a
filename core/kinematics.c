/* kinematics.c — equations (12)-(17) for every turning mode (docs/model.md §2).
 *
 * Everything is expressed through ground speeds V_o, V_i and the yaw rate
 * omega_s = (V_o - V_i)/B, so that straight running (V_o = V_i) needs no
 * division by omega_s. The turning radius (16) is only formed when the
 * vehicle really turns. */
#include "kinematics.h"

#include <math.h>
#include <stdio.h>

static tt_status fail(char *err, size_t errlen, const char *msg)
{
    if (err && errlen)
        snprintf(err, errlen, "%s", msg);
    return TT_ERR_INVALID;
}

tt_status tt_kinematics_solve(const tt_scenario *s, tt_kinematics_state *k,
                              char *err, size_t errlen)
{
    const tt_turn *t = &s->turn;
    const double r = s->vehicle.sprocket_radius;
    const double B = s->vehicle.tread;
    double omega_i, sigma_i, V_i;

    /* (14) U_o = r omega_o; (12) V_o = U_o (1 - sigma_o) */
    const double U_o = r * t->sprocket_speed_outer;
    const double V_o = U_o * (1.0 - t->slip_outer);

    switch (t->mode) {
    case TT_MODE_BRAKE:
        /* Locked inner sprocket: omega_i = 0, sigma_i = 1 ("maximum value
         * of 1", (13)); sigma_i cannot fix V_i (0/0), so V_i or R_s is given. */
        omega_i = 0.0;
        sigma_i = 1.0;
        if (t->brake_by == TT_BRAKE_BY_RADIUS) {
            /* invert (16): V_i = V_o (2R_s - B)/(2R_s + B) */
            if (!(t->radius >= 0.5 * B))
                return fail(err, errlen, "turn.radius: a brake turn needs R_s >= B/2");
            V_i = V_o * (2.0 * t->radius - B) / (2.0 * t->radius + B);
        } else {
            V_i = t->inner_ground_speed;
        }
        break;
    case TT_MODE_PIVOT:
        /* Counter-rotation, the paper's definition: omega_i = -omega_o, sigma_i = sigma_o. */
        omega_i = -t->sprocket_speed_outer;
        sigma_i = t->slip_outer;
        V_i = r * omega_i * (1.0 - sigma_i);     /* reverse-driven track slips */
        break;
    case TT_MODE_GENERAL:
        omega_i = t->sprocket_speed_inner;
        sigma_i = t->skid_inner;
        if (omega_i == 0.0) {
            /* An inner sprocket at rest is a locked track: V_i = U_i/(1 - sigma_i)
             * = 0 whatever the skid, and the skid of a locked track is 1, as
             * in the brake turn (13); the input skid cannot act. */
            sigma_i = 1.0;
            V_i = 0.0;
        } else if (omega_i > 0.0)
            V_i = r * omega_i / (1.0 - sigma_i); /* (13) skid: V_i = U_i/(1 - sigma_i) */
        else
            V_i = r * omega_i * (1.0 - sigma_i); /* reverse drive: slip */
        break;
    case TT_MODE_STRAIGHT:
        /* Both tracks driven alike and slipping alike: omega_s = 0. */
        omega_i = t->sprocket_speed_outer;
        sigma_i = t->slip_outer;
        V_i = V_o;
        break;
    default:
        return fail(err, errlen, "turn.mode: unknown turning mode");
    }

    if (t->mode != TT_MODE_STRAIGHT && !(V_o > V_i)) {
        if (err && errlen)
            snprintf(err, errlen,
                     "the outer track must be faster over ground than the inner one for a turn "
                     "(V_o = %.4g m/s, V_i = %.4g m/s): lower turn.slip_outer or the inner speed",
                     V_o, V_i);
        return TT_ERR_INVALID;
    }

    const double sign = (t->direction == TT_DIR_RIGHT) ? -1.0 : 1.0;
    k->outer.belt_speed = U_o;
    k->outer.ground_speed = V_o;
    k->outer.slip = t->slip_outer;
    k->inner.belt_speed = r * omega_i;           /* (15) */
    k->inner.ground_speed = V_i;
    k->inner.slip = sigma_i;
    k->centre_speed = 0.5 * (V_o + V_i);
    k->straight = (V_o == V_i);
    k->yaw_rate = k->straight ? 0.0 : sign * (V_o - V_i) / B;   /* (17); +0 when straight */
    /* (16) R_s = (B/2)(V_o + V_i)/(V_o - V_i); only when turning */
    k->turning_radius = k->straight ? 0.0 : 0.5 * B * (V_o + V_i) / (V_o - V_i);
    return TT_OK;
}
