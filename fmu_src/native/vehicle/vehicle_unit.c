/* The planar vehicle of planar_vehicle.h as the unit of fmi/unit.h: the PlanarVehicle FMU. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/plain_state.h"
#include "fmi/unit.h"
#include "vehicle/parameter_rules.h"
#include "vehicle/planar_vehicle.h"

static const ValueReference DRIVE[WHEEL_COUNT] = {VR_drive_torque_fl, VR_drive_torque_fr, VR_drive_torque_rl,
                                                  VR_drive_torque_rr};
static const ValueReference BRAKE[WHEEL_COUNT] = {VR_brake_torque_fl, VR_brake_torque_fr, VR_brake_torque_rl,
                                                  VR_brake_torque_rr};
static const ValueReference FX[WHEEL_COUNT] = {VR_Fx_fl, VR_Fx_fr, VR_Fx_rl, VR_Fx_rr};
static const ValueReference FY[WHEEL_COUNT] = {VR_Fy_fl, VR_Fy_fr, VR_Fy_rl, VR_Fy_rr};
static const ValueReference MZ[WHEEL_COUNT] = {VR_Mz_fl, VR_Mz_fr, VR_Mz_rl, VR_Mz_rr};
static const ValueReference LAMBDA[WHEEL_COUNT] = {VR_lambda_fl, VR_lambda_fr, VR_lambda_rl, VR_lambda_rr};
static const ValueReference ALPHA[WHEEL_COUNT] = {VR_alpha_fl, VR_alpha_fr, VR_alpha_rl, VR_alpha_rr};
static const ValueReference SPEED[WHEEL_COUNT] = {VR_v_fl, VR_v_fr, VR_v_rl, VR_v_rr};
static const ValueReference FZ[WHEEL_COUNT] = {VR_Fz_fl, VR_Fz_fr, VR_Fz_rl, VR_Fz_rr};
static const ValueReference OMEGA[WHEEL_COUNT] = {VR_omega_fl, VR_omega_fr, VR_omega_rl, VR_omega_rr};

/* Everything a rollback needs. */
struct UnitState {
    double real[VARIABLE_COUNT];
    int initialized;
    VehicleState state;
};

struct Unit {
    struct UnitState values;
    PlanarVehicle vehicle;
    UnitLogger log;
    void *log_context;
};

static void report(const Unit *unit, UnitStatus status, const char *format, const char *name, double value,
                   const char *reason)
{
    char message[256];
    snprintf(message, sizeof message, format, name, value, reason);
    unit->log(unit->log_context, status, message);
}

int unit_reset(Unit *unit)
{
    memset(&unit->values, 0, sizeof unit->values);
    for (int vr = 0; vr < VARIABLE_COUNT; vr++)
        unit->values.real[vr] = VARIABLE_INFO[vr].start_real;
    return 0;
}

Unit *unit_create(const char *resources, UnitLogger log, void *log_context)
{
    Unit *unit = malloc(sizeof *unit);
    (void)resources;
    if (!unit)
        return NULL;
    unit->log = log, unit->log_context = log_context;
    unit_reset(unit);
    return unit;
}

void unit_destroy(Unit *unit) { free(unit); }

/* The vehicle has Real variables only: the FMI layer calls the other kinds' functions for none. */
double unit_get_real(const Unit *unit, ValueReference vr) { return unit->values.real[vr]; }

int unit_get_integer(const Unit *unit, ValueReference vr)
{
    (void)unit, (void)vr;
    return 0;
}

const char *unit_get_string(const Unit *unit, ValueReference vr)
{
    (void)unit, (void)vr;
    return "";
}

void unit_set_real(Unit *unit, ValueReference vr, double value) { unit->values.real[vr] = value; }

void unit_set_integer(Unit *unit, ValueReference vr, int value) { (void)unit, (void)vr, (void)value; }

int unit_set_string(Unit *unit, ValueReference vr, const char *value)
{
    (void)unit, (void)vr, (void)value;
    return 0;
}

static PlanarVehicle parameters(const double *real)
{
    return (PlanarVehicle){
        .mass = real[VR_mass],
        .yaw_inertia = real[VR_yaw_inertia],
        .cog_height = real[VR_cog_height],
        .cog_to_front_axle = real[VR_cog_to_front_axle],
        .wheelbase = real[VR_wheelbase],
        .track_front = real[VR_track_front],
        .track_rear = real[VR_track_rear],
        .roll_stiffness_front = real[VR_roll_stiffness_front],
        .wheel_inertia = real[VR_wheel_inertia],
        .wheel_radius = real[VR_wheel_radius],
        .rolling_resistance = real[VR_rolling_resistance],
        .wheel_slip_stiffness = real[VR_wheel_slip_stiffness],
        .low_speed = real[VR_low_speed],
    };
}

static void write_outputs(Unit *unit)
{
    double *real = unit->values.real;
    const VehicleState *s = &unit->values.state;
    TireInputs tires;
    planar_vehicle_tire_inputs(&unit->vehicle, s, real[VR_steer], &tires);
    for (int i = 0; i < WHEEL_COUNT; i++) {
        real[LAMBDA[i]] = tires.lambda[i];
        real[ALPHA[i]] = tires.alpha[i];
        real[SPEED[i]] = tires.v[i];
        real[FZ[i]] = tires.Fz[i];
        real[OMEGA[i]] = s->omega[i];
    }
    real[VR_x] = s->x, real[VR_y] = s->y, real[VR_yaw] = s->yaw;
    real[VR_vx] = s->vx, real[VR_vy] = s->vy, real[VR_yaw_rate] = s->yaw_rate;
    real[VR_ax] = s->ax, real[VR_ay] = s->ay;
}

UnitStatus unit_initialize(Unit *unit)
{
    char message[256];
    unit->vehicle = parameters(unit->values.real);
    if (parameter_rules_check(unit->values.real, NULL, message, sizeof message)
        || planar_vehicle_check(&unit->vehicle, message, sizeof message)) {
        unit->log(unit->log_context, UNIT_ERROR, message);
        return UNIT_ERROR;
    }
    planar_vehicle_initial_state(&unit->vehicle, unit->values.real[VR_initial_speed], &unit->values.state);
    unit->values.initialized = 1;
    write_outputs(unit);
    return UNIT_OK;
}

static int state_is_finite(const VehicleState *s)
{
    int finite = isfinite(s->x) && isfinite(s->y) && isfinite(s->yaw) && isfinite(s->vx) && isfinite(s->vy)
                 && isfinite(s->yaw_rate) && isfinite(s->ax) && isfinite(s->ay);
    for (int i = 0; i < WHEEL_COUNT; i++)
        finite = finite && isfinite(s->omega[i]);
    return finite;
}

UnitStatus unit_step(Unit *unit, double step_size)
{
    const double *real = unit->values.real;
    VehicleState next = unit->values.state;
    VehicleInputs inputs = {.steer = real[VR_steer]};
    if (!unit->values.initialized) {
        unit->log(unit->log_context, UNIT_DISCARD, "the vehicle failed to initialise; no step is possible");
        return UNIT_DISCARD;
    }
    for (int vr = 0; vr < VARIABLE_COUNT; vr++)
        if (VARIABLE_INFO[vr].causality == CAUSALITY_INPUT && !isfinite(real[vr])) {
            report(unit, UNIT_DISCARD, "input %s = %.17g %s", VARIABLE_INFO[vr].name, real[vr],
                   "is not finite; step rejected");
            return UNIT_DISCARD;
        }
    for (int i = 0; i < WHEEL_COUNT; i++) {
        inputs.drive_torque[i] = real[DRIVE[i]], inputs.brake_torque[i] = real[BRAKE[i]];
        inputs.Fx[i] = real[FX[i]], inputs.Fy[i] = real[FY[i]], inputs.Mz[i] = real[MZ[i]];
    }
    planar_vehicle_step(&unit->vehicle, &next, step_size, &inputs);
    if (!state_is_finite(&next)) {
        char message[128];
        snprintf(message, sizeof message, "step rejected: a step of %.17g s would leave a non-finite state",
                 step_size);
        unit->log(unit->log_context, UNIT_DISCARD, message);
        return UNIT_DISCARD;
    }
    unit->values.state = next;
    write_outputs(unit);
    return UNIT_OK;
}

UnitState *unit_state_get(const Unit *unit) { return plain_state_copy(&unit->values, sizeof unit->values); }

UnitStatus unit_state_set(Unit *unit, const UnitState *state)
{
    unit->values = *state;
    if (state->initialized)
        unit->vehicle = parameters(state->real);
    return UNIT_OK;
}

void unit_state_free(UnitState *state) { free(state); }

int unit_state_initialized(const UnitState *state) { return state->initialized; }

size_t unit_state_serialized_size(const UnitState *state)
{
    (void)state;
    return sizeof *state;
}

void unit_state_serialize(const UnitState *state, unsigned char *bytes)
{
    memcpy(bytes, state, sizeof *state);
}

UnitState *unit_state_deserialize(const unsigned char *bytes, size_t size, char *message, size_t message_size)
{
    return plain_state_deserialize(bytes, size, sizeof(UnitState), "a vehicle", message, message_size);
}
