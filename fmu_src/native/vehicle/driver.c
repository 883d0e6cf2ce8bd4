/* The driver and brake controller; see driver.h. */
#include "vehicle/driver.h"

#include <math.h>

static double clip(double value, double low, double high) { return fmin(fmax(value, low), high); }

/* The fraction of a step by which the driver's time may fall short of an instant and still have reached
 * it. The time is the sum of the master's steps: a master that adds h at every step is a few ulps below
 * k*h after k steps (3.9999999999996705 after 4000 steps of 1 ms), one that counts the time in integers
 * is on it, and both must see an instant on the step grid on the same step. */
#define TIME_TOLERANCE 1e-3

/* Whether the time t at the end of a step of h has reached the instant ``at``. */
static int reached(double t, double at, double h) { return t >= at - TIME_TOLERANCE * h; }

/* The lane change's lateral offset at ground x: a quintic from 0 to lane_offset, flat at both ends. */
static double lane_change_y(const Driver *d, double x)
{
    double u = clip((x - d->lane_change_start) / d->lane_change_length, 0.0, 1.0);
    return d->lane_offset * u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/* The pure-pursuit steer angle towards the path point one look-ahead distance ahead. */
static double pursuit(const Driver *d, const DriverInputs *in)
{
    double preview = fmax(d->preview_time * fabs(in->vx), d->min_preview);
    double target_x, target_y;
    if (d->steer_mode == STEER_CIRCLE) {
        double R = d->path_radius;
        double angle = atan2(in->x, R - in->y) + preview / R;
        target_x = R * sin(angle), target_y = R - R * cos(angle);
    } else {
        target_x = in->x + preview;
        target_y = lane_change_y(d, target_x);
    }
    double bearing = atan2(target_y - in->y, target_x - in->x) - in->yaw;
    double distance = hypot(target_x - in->x, target_y - in->y);
    return atan(2.0 * d->wheelbase * sin(bearing) / distance);
}

void driver_step(const Driver *d, DriverState *s, double h, const DriverInputs *in)
{
    double t = s->time + h;
    int braking =
        (d->brake_torque_front > 0.0 || d->brake_torque_rear > 0.0) && reached(t, d->brake_start, h);

    if (braking && d->hold_steer_when_braking && !s->steer_held)
        s->steer_held = 1, s->held_steer = s->steer;
    if (s->steer_held)
        s->steer = s->held_steer;
    else if (d->steer_mode == STEER_OPEN_LOOP)
        s->steer = d->steer_angle * clip(t / d->steer_ramp_time, 0.0, 1.0);
    else
        s->steer = pursuit(d, in);
    s->steer = clip(s->steer, -d->max_steer, d->max_steer);

    double drive = 0.0;
    if (d->target_speed > 0.0 && !braking)
        drive = clip(d->speed_gain * (d->target_speed - in->vx), 0.0, d->max_drive_torque);
    double ramp = braking ? clip((t - d->brake_start) / d->brake_rise_time, 0.0, 1.0) : 0.0;
    for (int i = 0; i < WHEEL_COUNT; i++) {
        double demand = ramp * (i < 2 ? d->brake_torque_front : d->brake_torque_rear);
        s->drive_torque[i] = i < 2 ? drive : 0.0;
        if (d->abs && in->vx > d->abs_min_speed) {
            double rate = in->lambda[i] > d->abs_target_slip ? -d->abs_release_rate : d->abs_apply_rate;
            s->brake_torque[i] = clip(s->brake_torque[i] + rate * h, 0.0, demand);
        } else {
            s->brake_torque[i] = demand;
        }
    }
    s->time = t;
}
