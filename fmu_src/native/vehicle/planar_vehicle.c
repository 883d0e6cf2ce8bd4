/* The planar two-track vehicle; see planar_vehicle.h and planar.py. */
#include "vehicle/planar_vehicle.h"

#include <math.h>
#include <stdio.h>

int planar_vehicle_check(const PlanarVehicle *v, char *message, size_t message_size)
{
    if (!(v->cog_to_front_axle < v->wheelbase)) {
        snprintf(message, message_size, "parameter cog_to_front_axle = %.17g must be < wheelbase = %.17g",
                 v->cog_to_front_axle, v->wheelbase);
        return -1;
    }
    return 0;
}

static void wheel_positions(const PlanarVehicle *v, double x[WHEEL_COUNT], double y[WHEEL_COUNT])
{
    double a = v->cog_to_front_axle;
    double b = v->wheelbase - a;
    double half_front = 0.5 * v->track_front;
    double half_rear = 0.5 * v->track_rear;
    x[0] = a, x[1] = a, x[2] = -b, x[3] = -b;
    y[0] = half_front, y[1] = -half_front, y[2] = half_rear, y[3] = -half_rear;
}

void planar_vehicle_initial_state(const PlanarVehicle *v, double speed, VehicleState *state)
{
    *state = (VehicleState){0};
    state->vx = speed;
    for (int i = 0; i < WHEEL_COUNT; i++)
        state->omega[i] = speed / v->wheel_radius;
}

void planar_vehicle_normal_loads(const PlanarVehicle *v, double ax, double ay, double Fz[WHEEL_COUNT])
{
    double m = v->mass, L = v->wheelbase, h = v->cog_height;
    double a = v->cog_to_front_axle;
    double b = L - a;
    double front = 0.5 * (m * GRAVITY * b / L - m * ax * h / L);
    double rear = 0.5 * (m * GRAVITY * a / L + m * ax * h / L);
    double lateral_front = v->roll_stiffness_front * m * ay * h / v->track_front;
    double lateral_rear = (1.0 - v->roll_stiffness_front) * m * ay * h / v->track_rear;
    double loads[WHEEL_COUNT] = {front - lateral_front, front + lateral_front, rear - lateral_rear,
                                 rear + lateral_rear};
    for (int i = 0; i < WHEEL_COUNT; i++)
        Fz[i] = fmax(loads[i], 0.0);
}

/* Wheel-centre velocity along each wheel's heading (forward) and to its left. */
static void wheel_velocities(const PlanarVehicle *v, double vx, double vy, double yaw_rate, double steer,
                             double forward[WHEEL_COUNT], double left[WHEEL_COUNT])
{
    double x[WHEEL_COUNT], y[WHEEL_COUNT];
    wheel_positions(v, x, y);
    for (int i = 0; i < WHEEL_COUNT; i++) {
        double body_forward = vx - yaw_rate * y[i];
        double body_left = vy + yaw_rate * x[i];
        double angle = i < 2 ? steer : 0.0;
        double c = cos(angle), s = sin(angle);
        forward[i] = body_forward * c + body_left * s;
        left[i] = -body_forward * s + body_left * c;
    }
}

static double slip_reference_speed(const PlanarVehicle *v, double forward)
{
    return fmax(fabs(forward), v->low_speed);
}

static double clip(double value, double low, double high) { return fmin(fmax(value, low), high); }

static double sign(double value) { return (value > 0.0) - (value < 0.0); }

void planar_vehicle_tire_inputs(const PlanarVehicle *v, const VehicleState *state, double steer,
                                TireInputs *tires)
{
    double forward[WHEEL_COUNT], left[WHEEL_COUNT];
    wheel_velocities(v, state->vx, state->vy, state->yaw_rate, steer, forward, left);
    planar_vehicle_normal_loads(v, state->ax, state->ay, tires->Fz);
    for (int i = 0; i < WHEEL_COUNT; i++) {
        double reference = slip_reference_speed(v, forward[i]);
        tires->lambda[i] = clip((forward[i] - state->omega[i] * v->wheel_radius) / reference, -1.0, 1.0);
        tires->alpha[i] = atan(-left[i] / reference);
        tires->v[i] = hypot(forward[i], left[i]);
    }
}

/* ΣFx, ΣFy in body axes and the yaw moment about the centre of gravity (ISO axes). */
static void body_forces(const PlanarVehicle *v, const VehicleInputs *in, double *force_x, double *force_y,
                        double *moment)
{
    double x[WHEEL_COUNT], y[WHEEL_COUNT];
    wheel_positions(v, x, y);
    *force_x = *force_y = *moment = 0.0;
    for (int i = 0; i < WHEEL_COUNT; i++) {
        double angle = i < 2 ? in->steer : 0.0;
        double c = cos(angle), s = sin(angle);
        double lateral = -in->Fy[i];
        double body_x = in->Fx[i] * c - lateral * s;
        double body_y = in->Fx[i] * s + lateral * c;
        *force_x += body_x;
        *force_y += body_y;
        *moment += x[i] * body_y - y[i] * body_x - in->Mz[i];
    }
}

void planar_vehicle_step(const PlanarVehicle *v, VehicleState *state, double h, const VehicleInputs *in)
{
    double Fz[WHEEL_COUNT], forward[WHEEL_COUNT], left[WHEEL_COUNT];
    double R = v->wheel_radius;
    planar_vehicle_normal_loads(v, state->ax, state->ay, Fz);
    wheel_velocities(v, state->vx, state->vy, state->yaw_rate, in->steer, forward, left);
    for (int i = 0; i < WHEEL_COUNT; i++) {
        double reference = slip_reference_speed(v, forward[i]);
        double inertia = v->wheel_inertia + h * R * R * v->wheel_slip_stiffness * Fz[i] / reference;
        double free = state->omega[i] + h * (in->drive_torque[i] - R * in->Fx[i]) / inertia;
        double resisting = fmax(in->brake_torque[i], 0.0) + v->rolling_resistance * Fz[i] * R;
        double impulse = h * resisting / inertia;
        state->omega[i] = fabs(free) <= impulse ? 0.0 : free - sign(free) * impulse;
    }

    double force_x, force_y, moment;
    body_forces(v, in, &force_x, &force_y, &moment);
    double ax = force_x / v->mass, ay = force_y / v->mass;
    double turn = -state->yaw_rate * h;
    double vx = cos(turn) * state->vx - sin(turn) * state->vy + h * ax;
    double vy = sin(turn) * state->vx + cos(turn) * state->vy + h * ay;
    double yaw_rate = state->yaw_rate + h * moment / v->yaw_inertia;
    double yaw = state->yaw + h * yaw_rate;
    state->x += h * (cos(yaw) * vx - sin(yaw) * vy);
    state->y += h * (sin(yaw) * vx + cos(yaw) * vy);
    state->yaw = yaw, state->vx = vx, state->vy = vy, state->yaw_rate = yaw_rate;
    state->ax = ax, state->ay = ay;
}
