"""A planar two-track vehicle on four tires: the oracle of the PlanarVehicle FMU.

The body has longitudinal, lateral and yaw motion in its own axes (ISO 8855:
x forward, y left, z up, yaw positive to the left), four wheel-spin states,
quasi-static load transfer from the accelerations and steered front wheels.
Each wheel gives the tire (λ, α, v, Fz) in the tire's axes and sign
convention (the report's: y right, z down) and takes (Fx, Fy, Mz) back.
The native FMU (``fmu_src/native/vehicle/planar_vehicle.c``) repeats
:func:`step` operation for operation; stored vectors pin it to this module.

Integration scheme, over a communication step h with the inputs held:

* wheel spin, ``J dω/dt = T_drive − Re·Fx − T_resist·sign(ω)``, linearly
  implicit: the tire force is extrapolated with an estimate of its slope
  ``dFx/dω = k·Fz·Re/v_ref`` (``wheel_slip_stiffness`` k, per unit load), which
  keeps the loop stable where the explicit step is not (the wheel's slip
  time constant ``J·v/(Re²·k·Fz)`` is under a millisecond below a few m/s).
  The brake and rolling-resistance torque is Coulomb friction solved
  implicitly: if it can stop the wheel within the step, the wheel stops and
  sticks, so a locked wheel stays locked and a stopped car stays stopped;
* body velocities: the body-frame velocity is turned by −r·h (exact for the
  rotation of the axes) and the accelerations ΣF/m, ΣM/Iz of the held tire
  forces are added (semi-implicit Euler);
* pose: yaw and position from the new velocities.

The slips are taken against ``v_ref = max(|vx|, low_speed)``, so below
``low_speed`` the forces fade linearly with the sliding speed and a braked
vehicle comes to rest with the time constant ``low_speed/(k·g)``, about
5 ms with the defaults. With the default parameters and Magic Formula tire
the scheme brakes a car smoothly to rest at steps of 1 ms and 4 ms (tested);
the explicit wheel step (``wheel_slip_stiffness`` = 0) limit-cycles there
already at 0.5 ms. The manoeuvres use 1 ms. The scheme is first-order: the
implicit wheel term changes a gentle low-speed stop's distance by about 2 %
between 0.5 and 1 ms.
"""

import math
from dataclasses import dataclass, fields

import numpy as np

from ..model.rules import NON_NEGATIVE, POSITIVE, Interval

GRAVITY = 9.81  # m/s²
WHEELS = ("fl", "fr", "rl", "rr")


@dataclass(frozen=True)
class PlanarVehicle:
    """Parameters of a mid-size passenger car (SI); the FMU's parameter defaults."""

    mass: float = 1500.0  # kg
    yaw_inertia: float = 2500.0  # kg·m²
    cog_height: float = 0.55  # m
    cog_to_front_axle: float = 1.2  # m
    wheelbase: float = 2.7  # m
    track_front: float = 1.55  # m
    track_rear: float = 1.55  # m
    roll_stiffness_front: float = 0.7  # share of the lateral load transfer taken by the front axle
    wheel_inertia: float = 1.0  # kg·m², per wheel
    wheel_radius: float = 0.31  # m, effective rolling radius Re
    rolling_resistance: float = 0.01  # coefficient, resisting torque f·Fz·Re
    wheel_slip_stiffness: float = 20.0  # per unit load, the implicit wheel step's estimate of dFx/dλ / Fz
    low_speed: float = 1.0  # m/s, lower bound of the slip denominator

    def replace(self, **changes):
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(changes)
        return PlanarVehicle(**values)


# State: pose, body velocities, wheel speeds and the accelerations that set the load transfer.
STATE = ("x", "y", "yaw", "vx", "vy", "yaw_rate", "omega_fl", "omega_fr", "omega_rl", "omega_rr", "ax", "ay")


# The rule of each parameter (combined_slip.model.rules), which the FMU declares and checks too.
PARAMETER_RULES = {
    "mass": POSITIVE,
    "yaw_inertia": POSITIVE,
    "cog_height": NON_NEGATIVE,
    "cog_to_front_axle": POSITIVE,
    "wheelbase": POSITIVE,
    "track_front": POSITIVE,
    "track_rear": POSITIVE,
    "roll_stiffness_front": Interval(0.0, 1.0),
    "wheel_inertia": POSITIVE,
    "wheel_radius": POSITIVE,
    "rolling_resistance": NON_NEGATIVE,
    "wheel_slip_stiffness": NON_NEGATIVE,
    "low_speed": POSITIVE,
}
# The start speed: a car driving forward, at most 360 km/h.
INITIAL_SPEED_RULE = Interval(0.0, 100.0)


def parameter_problems(vehicle):
    """The messages of the parameters for which ``vehicle`` is undefined, in field order; [] if none.

    Each parameter's own rule (:data:`PARAMETER_RULES`), then the one rule
    that joins two: the centre of gravity lies inside the wheelbase.
    """
    problems = [
        problem
        for name, rule in PARAMETER_RULES.items()
        if (problem := rule.problem(name, getattr(vehicle, name))) is not None
    ]
    if not problems and not vehicle.cog_to_front_axle < vehicle.wheelbase:
        problems.append(
            f"cog_to_front_axle = {vehicle.cog_to_front_axle!r} must be < wheelbase = {vehicle.wheelbase!r}"
        )
    return problems


def check_parameters(vehicle):
    """A ValueError naming the first parameter for which the vehicle is undefined."""
    problems = parameter_problems(vehicle)
    if problems:
        raise ValueError(problems[0])


def wheel_positions(vehicle):
    """Wheel-centre coordinates (x forward, y left) from the centre of gravity, in WHEELS order."""
    a = vehicle.cog_to_front_axle
    b = vehicle.wheelbase - a
    half_front = 0.5 * vehicle.track_front
    half_rear = 0.5 * vehicle.track_rear
    return np.array([a, a, -b, -b]), np.array([half_front, -half_front, half_rear, -half_rear])


def initial_state(vehicle, speed):
    """Straight running at ``speed`` with free-rolling wheels."""
    state = dict.fromkeys(STATE, 0.0)
    state["vx"] = float(speed)
    for wheel in WHEELS:
        state[f"omega_{wheel}"] = float(speed) / vehicle.wheel_radius
    return state


def normal_loads(vehicle, ax, ay):
    """Quasi-static wheel loads Fz from the body accelerations, clipped at zero (a lifted wheel).

    Static axle loads m·g·b/L and m·g·a/L; longitudinal transfer m·ax·h/L
    between the axles; lateral transfer m·ay·h split between the axles by
    ``roll_stiffness_front`` and divided by each track width.
    """
    m, L, h = vehicle.mass, vehicle.wheelbase, vehicle.cog_height
    a = vehicle.cog_to_front_axle
    b = L - a
    front = 0.5 * (m * GRAVITY * b / L - m * ax * h / L)
    rear = 0.5 * (m * GRAVITY * a / L + m * ax * h / L)
    lateral_front = vehicle.roll_stiffness_front * m * ay * h / vehicle.track_front
    lateral_rear = (1.0 - vehicle.roll_stiffness_front) * m * ay * h / vehicle.track_rear
    loads = np.array([front - lateral_front, front + lateral_front, rear - lateral_rear, rear + lateral_rear])
    return np.maximum(loads, 0.0)


def wheel_velocities(vehicle, vx, vy, yaw_rate, steer):
    """Wheel-centre velocity in each wheel's heading (forward, left): the front wheels turned by ``steer``."""
    x, y = wheel_positions(vehicle)
    forward = vx - yaw_rate * y
    left = vy + yaw_rate * x
    angle = np.array([steer, steer, 0.0, 0.0])
    cos, sin = np.cos(angle), np.sin(angle)
    return forward * cos + left * sin, -forward * sin + left * cos


def slip_reference_speed(vehicle, forward):
    """The slip denominator max(|vx|, low_speed)."""
    return np.maximum(np.abs(forward), vehicle.low_speed)


def wheel_slips(vehicle, forward, left, omega):
    """(λ, α, v) per wheel in the tire's convention.

    λ = (vx − Ω·Re)/max(|vx|, low_speed) (5b), saturated to [−1, 1];
    tan α = v_right/max(|vx|, low_speed) (1), with v_right = −v_left the
    wheel's velocity to its right; v the wheel-centre speed.
    """
    reference = slip_reference_speed(vehicle, forward)
    lam = np.clip((forward - omega * vehicle.wheel_radius) / reference, -1.0, 1.0)
    alpha = np.arctan(-left / reference)
    return lam, alpha, np.hypot(forward, left)


def body_forces(vehicle, Fx, Fy, Mz, steer):
    """ΣFx, ΣFy (body axes, ISO) and the yaw moment ΣMz about the centre of gravity.

    The tire's Fy and Mz (report axes: y right, z down) change sign into
    ISO axes; the front wheels' forces turn by ``steer``.
    """
    x, y = wheel_positions(vehicle)
    angle = np.array([steer, steer, 0.0, 0.0])
    cos, sin = np.cos(angle), np.sin(angle)
    lateral = -np.asarray(Fy, dtype=float)
    body_x = Fx * cos - lateral * sin
    body_y = Fx * sin + lateral * cos
    moment = x * body_y - y * body_x - np.asarray(Mz, dtype=float)
    return float(np.sum(body_x)), float(np.sum(body_y)), float(np.sum(moment))


def wheel_spin(vehicle, omega, Fx, Fz, forward, drive_torque, brake_torque, h):
    """Wheel speeds after one step: linearly implicit tire torque, Coulomb brake and rolling resistance."""
    R = vehicle.wheel_radius
    reference = slip_reference_speed(vehicle, forward)
    inertia = vehicle.wheel_inertia + h * R * R * vehicle.wheel_slip_stiffness * Fz / reference
    free = omega + h * (drive_torque - R * np.asarray(Fx, dtype=float)) / inertia
    resisting = np.maximum(brake_torque, 0.0) + vehicle.rolling_resistance * Fz * R
    impulse = h * resisting / inertia
    return np.where(np.abs(free) <= impulse, 0.0, free - np.sign(free) * impulse)


def step(vehicle, state, h, steer, drive_torque, brake_torque, Fx, Fy, Mz):
    """The state after one communication step h with the inputs held (see the module's scheme)."""
    omega = np.array([state[f"omega_{wheel}"] for wheel in WHEELS])
    Fz = normal_loads(vehicle, state["ax"], state["ay"])
    forward, _ = wheel_velocities(vehicle, state["vx"], state["vy"], state["yaw_rate"], steer)
    omega = wheel_spin(
        vehicle,
        omega,
        Fx,
        Fz,
        forward,
        np.asarray(drive_torque, dtype=float),
        np.asarray(brake_torque, dtype=float),
        h,
    )

    force_x, force_y, moment = body_forces(vehicle, Fx, Fy, Mz, steer)
    ax, ay = force_x / vehicle.mass, force_y / vehicle.mass
    turn = -state["yaw_rate"] * h
    vx = math.cos(turn) * state["vx"] - math.sin(turn) * state["vy"] + h * ax
    vy = math.sin(turn) * state["vx"] + math.cos(turn) * state["vy"] + h * ay
    yaw_rate = state["yaw_rate"] + h * moment / vehicle.yaw_inertia
    yaw = state["yaw"] + h * yaw_rate
    x = state["x"] + h * (math.cos(yaw) * vx - math.sin(yaw) * vy)
    y = state["y"] + h * (math.sin(yaw) * vx + math.cos(yaw) * vy)

    new = {"x": x, "y": y, "yaw": yaw, "vx": vx, "vy": vy, "yaw_rate": yaw_rate, "ax": ax, "ay": ay}
    new.update({f"omega_{wheel}": float(value) for wheel, value in zip(WHEELS, omega, strict=True)})
    return new


def tire_inputs(vehicle, state, steer):
    """The tires' inputs (λ, α, v, Fz) per wheel at ``state``: what the FMU outputs."""
    omega = np.array([state[f"omega_{wheel}"] for wheel in WHEELS])
    forward, left = wheel_velocities(vehicle, state["vx"], state["vy"], state["yaw_rate"], steer)
    lam, alpha, v = wheel_slips(vehicle, forward, left, omega)
    return lam, alpha, v, normal_loads(vehicle, state["ax"], state["ay"])
