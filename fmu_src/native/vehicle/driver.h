/* The driver and brake controller of the VehicleDriver FMU (see combined_slip/vehicle/interfaces.py):
 * open-loop or pure-pursuit steering, a speed holder, a brake ramp and a per-wheel ABS. */
#ifndef COMBINED_SLIP_DRIVER_H
#define COMBINED_SLIP_DRIVER_H

#include "vehicle/planar_vehicle.h"

enum { STEER_OPEN_LOOP = 0, STEER_CIRCLE = 1, STEER_LANE_CHANGE = 2 };

typedef struct {
    int steer_mode;
    double steer_angle, steer_ramp_time;
    double path_radius, lane_offset, lane_change_start, lane_change_length;
    double preview_time, min_preview, max_steer;
    int hold_steer_when_braking;
    double target_speed, speed_gain, max_drive_torque;
    double brake_start, brake_torque_front, brake_torque_rear, brake_rise_time;
    int abs;
    double abs_target_slip, abs_apply_rate, abs_release_rate, abs_min_speed;
    double wheelbase; /* of the pure-pursuit law */
} Driver;

typedef struct {
    double x, y, yaw, vx;
    double lambda[WHEEL_COUNT];
} DriverInputs;

typedef struct {
    double time; /* since initialisation */
    double steer, held_steer;
    int steer_held;
    double drive_torque[WHEEL_COUNT], brake_torque[WHEEL_COUNT];
} DriverState;

/* One step of h: the outputs at the step's end, from the inputs at its start. */
void driver_step(const Driver *driver, DriverState *state, double h, const DriverInputs *inputs);

#endif
