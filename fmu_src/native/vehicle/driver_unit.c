/* The driver of driver.h as the unit of fmi/unit.h: the VehicleDriver FMU. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/plain_state.h"
#include "fmi/unit.h"
#include "vehicle/driver.h"
#include "vehicle/parameter_rules.h"

static const ValueReference LAMBDA[WHEEL_COUNT] = {VR_lambda_fl, VR_lambda_fr, VR_lambda_rl, VR_lambda_rr};
static const ValueReference DRIVE[WHEEL_COUNT] = {VR_drive_torque_fl, VR_drive_torque_fr, VR_drive_torque_rl,
                                                  VR_drive_torque_rr};
static const ValueReference BRAKE[WHEEL_COUNT] = {VR_brake_torque_fl, VR_brake_torque_fr, VR_brake_torque_rl,
                                                  VR_brake_torque_rr};

/* Everything a rollback needs. */
struct UnitState {
    double real[VARIABLE_COUNT];
    int integer[VARIABLE_COUNT];
    int initialized;
    DriverState state;
};

struct Unit {
    struct UnitState values;
    Driver driver;
    UnitLogger log;
    void *log_context;
};

int unit_reset(Unit *unit)
{
    memset(&unit->values, 0, sizeof unit->values);
    for (int vr = 0; vr < VARIABLE_COUNT; vr++) {
        unit->values.real[vr] = VARIABLE_INFO[vr].start_real;
        unit->values.integer[vr] = VARIABLE_INFO[vr].start_integer;
    }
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

/* The driver has Real and Integer variables. */
double unit_get_real(const Unit *unit, ValueReference vr) { return unit->values.real[vr]; }

int unit_get_integer(const Unit *unit, ValueReference vr) { return unit->values.integer[vr]; }

const char *unit_get_string(const Unit *unit, ValueReference vr)
{
    (void)unit, (void)vr;
    return "";
}

void unit_set_real(Unit *unit, ValueReference vr, double value) { unit->values.real[vr] = value; }

void unit_set_integer(Unit *unit, ValueReference vr, int value) { unit->values.integer[vr] = value; }

int unit_set_string(Unit *unit, ValueReference vr, const char *value)
{
    (void)unit, (void)vr, (void)value;
    return 0;
}

static Driver parameters(const struct UnitState *values)
{
    const double *r = values->real;
    const int *n = values->integer;
    return (Driver){
        .steer_mode = n[VR_steer_mode],
        .steer_angle = r[VR_steer_angle],
        .steer_ramp_time = r[VR_steer_ramp_time],
        .path_radius = r[VR_path_radius],
        .lane_offset = r[VR_lane_offset],
        .lane_change_start = r[VR_lane_change_start],
        .lane_change_length = r[VR_lane_change_length],
        .preview_time = r[VR_preview_time],
        .min_preview = r[VR_min_preview],
        .max_steer = r[VR_max_steer],
        .hold_steer_when_braking = n[VR_hold_steer_when_braking],
        .target_speed = r[VR_target_speed],
        .speed_gain = r[VR_speed_gain],
        .max_drive_torque = r[VR_max_drive_torque],
        .brake_start = r[VR_brake_start],
        .brake_torque_front = r[VR_brake_torque_front],
        .brake_torque_rear = r[VR_brake_torque_rear],
        .brake_rise_time = r[VR_brake_rise_time],
        .abs = n[VR_abs],
        .abs_target_slip = r[VR_abs_target_slip],
        .abs_apply_rate = r[VR_abs_apply_rate],
        .abs_release_rate = r[VR_abs_release_rate],
        .abs_min_speed = r[VR_abs_min_speed],
        .wheelbase = r[VR_wheelbase],
    };
}

static void write_outputs(Unit *unit)
{
    double *real = unit->values.real;
    const DriverState *s = &unit->values.state;
    real[VR_steer] = s->steer;
    for (int i = 0; i < WHEEL_COUNT; i++)
        real[DRIVE[i]] = s->drive_torque[i], real[BRAKE[i]] = s->brake_torque[i];
}

UnitStatus unit_initialize(Unit *unit)
{
    char message[256];
    if (parameter_rules_check(unit->values.real, unit->values.integer, message, sizeof message)) {
        unit->log(unit->log_context, UNIT_ERROR, message);
        return UNIT_ERROR;
    }
    unit->driver = parameters(&unit->values);
    memset(&unit->values.state, 0, sizeof unit->values.state);
    unit->values.initialized = 1;
    write_outputs(unit);
    return UNIT_OK;
}

UnitStatus unit_step(Unit *unit, double step_size)
{
    const double *real = unit->values.real;
    char message[256];
    if (!unit->values.initialized) {
        unit->log(unit->log_context, UNIT_DISCARD, "the driver failed to initialise; no step is possible");
        return UNIT_DISCARD;
    }
    for (int vr = 0; vr < VARIABLE_COUNT; vr++)
        if (VARIABLE_INFO[vr].causality == CAUSALITY_INPUT && !isfinite(real[vr])) {
            snprintf(message, sizeof message, "input %s = %.17g is not finite; step rejected",
                     VARIABLE_INFO[vr].name, real[vr]);
            unit->log(unit->log_context, UNIT_DISCARD, message);
            return UNIT_DISCARD;
        }
    DriverInputs inputs = {.x = real[VR_x], .y = real[VR_y], .yaw = real[VR_yaw], .vx = real[VR_vx]};
    for (int i = 0; i < WHEEL_COUNT; i++)
        inputs.lambda[i] = real[LAMBDA[i]];
    driver_step(&unit->driver, &unit->values.state, step_size, &inputs);
    write_outputs(unit);
    return UNIT_OK;
}

UnitState *unit_state_get(const Unit *unit) { return plain_state_copy(&unit->values, sizeof unit->values); }

UnitStatus unit_state_set(Unit *unit, const UnitState *state)
{
    unit->values = *state;
    if (state->initialized)
        unit->driver = parameters(state);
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
    return plain_state_deserialize(bytes, size, sizeof(UnitState), "a driver", message, message_size);
}
