/* The planar two-track vehicle: the C twin of combined_slip/vehicle/planar.py,
 * function by function. The Python module states the axes, the slips and the
 * integration scheme; the expressions keep its association order, so that
 * both agree to rounding. Wheels are indexed fl, fr, rl, rr. */
#ifndef COMBINED_SLIP_PLANAR_VEHICLE_H
#define COMBINED_SLIP_PLANAR_VEHICLE_H

#include <stddef.h>

#define WHEEL_COUNT 4
#define GRAVITY 9.81

typedef struct {
    double mass, yaw_inertia, cog_height, cog_to_front_axle, wheelbase, track_front, track_rear;
    double roll_stiffness_front, wheel_inertia, wheel_radius, rolling_resistance, wheel_slip_stiffness;
    double low_speed;
} PlanarVehicle;

typedef struct {
    double x, y, yaw, vx, vy, yaw_rate;
    double omega[WHEEL_COUNT];
    double ax, ay; /* the accelerations of the last step, which set the load transfer */
} VehicleState;

/* The inputs held over a step; Fx, Fy, Mz in the tire's (report) axes. */
typedef struct {
    double steer;
    double drive_torque[WHEEL_COUNT], brake_torque[WHEEL_COUNT];
    double Fx[WHEEL_COUNT], Fy[WHEEL_COUNT], Mz[WHEEL_COUNT];
} VehicleInputs;

/* What the tires get, in their axes. */
typedef struct {
    double lambda[WHEEL_COUNT], alpha[WHEEL_COUNT], v[WHEEL_COUNT], Fz[WHEEL_COUNT];
} TireInputs;

/* The rule that joins two parameters, which the declared per-parameter rules (checked first) cannot
 * state: the centre of gravity lies inside the wheelbase. 0, or -1 with the reason in ``message``. */
int planar_vehicle_check(const PlanarVehicle *vehicle, char *message, size_t message_size);
void planar_vehicle_initial_state(const PlanarVehicle *vehicle, double speed, VehicleState *state);
void planar_vehicle_normal_loads(const PlanarVehicle *vehicle, double ax, double ay, double Fz[WHEEL_COUNT]);
void planar_vehicle_step(const PlanarVehicle *vehicle, VehicleState *state, double h,
                         const VehicleInputs *inputs);
void planar_vehicle_tire_inputs(const PlanarVehicle *vehicle, const VehicleState *state, double steer,
                                TireInputs *tires);

#endif
