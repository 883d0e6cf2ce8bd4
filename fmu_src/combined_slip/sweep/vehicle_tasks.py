"""Vehicle manoeuvres as sweep cases: the vehicle SSP through libcosim, one row per case.

A case names a manoeuvre of :data:`combined_slip.vehicle.system.MANOEUVRES`
(``manoeuvre``), the tire setup (``tire``: the constant coefficients or a
``.tir`` file) and the model variant (``variant``), all applied as the
archive's parameter sets, and may change any Real or Integer parameter on
top of them: tire parameters by their names (``rho_x``, ``rho_y``,
``tir_resource``, ``Bx``, …, the same on all four tires), vehicle and driver
parameters as ``vehicle.<name>`` and ``driver.<name>``. ``speed`` is the
start speed; in a manoeuvre whose driver holds a speed until it brakes
(``target_speed`` > 0: braking in a turn, the lane changes) it is also the
speed held. These values become ``.ssv`` files added to a copy of the
archive, so libcosim applies them like the shipped sets.

Every value is checked against the declared rules and ranges before
anything runs, and the run itself is in a child process
(:mod:`~combined_slip.sweep.libcosim_process`), because libcosim ends its
process when an FMU refuses what it is given: a bad case is a row with the
reason, never a lost worker.

The results of a run (:func:`vehicle_results`):

* ``stopped``: the speed fell below ``stop_speed`` before the run's end.
  Then ``stopping_distance`` is the path length travelled until then (not
  the straight-line distance from the start) and ``stopping_time`` the time;
  a run that reaches its stop time while moving has NaN for both.
* ``distance``, ``end_speed``: path length and speed at the end of the run.
* ``peak_yaw_rate``, ``peak_lateral_acceleration``: the largest |r| and |ay|.
* ``path_deviation``: the largest distance of the centre of gravity from
  the driver's reference path (the circle through the start, the lane
  change's quintic, or else the start heading's straight line), and
  ``left_lane``: whether it exceeded ``lane_margin``.
"""

import math
import numbers

import numpy as np

from ..fmi import interface
from ..vehicle import masters, system
from ..vehicle.interfaces import DRIVER
from ..vehicle.interfaces import VEHICLE as PLANAR_VEHICLE
from ..vehicle.planar import WHEELS
from .simulation import Simulation

MAX_STEPS = 1e7  # a bound on one case: minutes, not days
DEFAULTS = {
    "manoeuvre": "braking_abs",
    "tire": "constant",
    "variant": "default",
    "stop_speed": 0.01,  # m/s
    "lane_margin": 0.9,  # m: half of a 3.5 m lane less half of a 1.7 m wide car
    "timeout": 120.0,  # s of wall time
}
CASE_FIELDS = frozenset({*DEFAULTS, "speed", "stop_time", "step_size"})


def _settable(declaration):
    """The Real and Integer parameters of ``declaration`` (what libcosim and the .ssv files carry)."""
    return {
        variable.name: variable
        for variable in declaration.variables
        if variable.causality == "parameter" and variable.kind in ("Real", "Integer")
    }


TIRE_PARAMETERS = _settable(interface.TIRE)
COMPONENT_PARAMETERS = {
    "vehicle": {f"vehicle.{name}": variable for name, variable in _settable(PLANAR_VEHICLE).items()},
    "driver": {f"driver.{name}": variable for name, variable in _settable(DRIVER).items()},
}
FIELDS = CASE_FIELDS | frozenset(TIRE_PARAMETERS).union(*COMPONENT_PARAMETERS.values())
SIGNALS = tuple(
    f"vehicle.{name}"
    for name in ("x", "y", "yaw", "vx", "vy", "yaw_rate", "ax", "ay", *(f"lambda_{w}" for w in WHEELS))
)
RESULTS = (
    "stopped",
    "stopping_distance",
    "stopping_time",
    "distance",
    "end_speed",
    "peak_yaw_rate",
    "peak_lateral_acceleration",
    "path_deviation",
    "left_lane",
)


def _is_number(value):
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def parameter_value(name, value, variable):
    """``value`` typed for ``variable``; ValueError if it is of the wrong type or breaks its rule."""
    if variable.kind == "Integer":
        if not isinstance(value, numbers.Integral) or isinstance(value, (bool, np.bool_)):
            raise ValueError(f"{name} = {value!r} must be an integer")
        value = int(value)
    else:
        if not _is_number(value) or not math.isfinite(value):
            raise ValueError(f"{name} = {value!r} must be a finite number")
        value = float(value)
    # The declared min/max come from the rule (one source of truth), so the rule is the whole check.
    problem = variable.rule.problem(name, value) if variable.rule is not None else None
    if problem is not None:
        raise ValueError(problem)
    return value


def _choice(case, name, choices):
    value = case.get(name, DEFAULTS[name])
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} = {value!r} is not one of {sorted(choices)}")
    return value


def _positive(case, name, default):
    value = case.get(name, default)
    if not _is_number(value) or not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} = {value!r} must be a finite number > 0")
    return float(value)


def _listed(names):
    return [names] if isinstance(names, str) else list(names)


def _set_values(names):
    """The values that the parameter sets ``names`` give, later sets overriding earlier ones."""
    values = {}
    for name in names:
        values.update(system.PARAMETER_SETS[name][1])
    return values


def vehicle_plan(case):
    """What a case runs: a dict of the run_libcosim arguments, the added ``.ssv`` files and the settings.

    Keys: ``parameter_sets``, ``resources`` (file name -> text), ``stop_time``,
    ``step_size``, ``driver`` (the driver's parameter values, for its
    reference path), ``stop_speed``, ``lane_margin`` and ``timeout``.
    ValueError naming the first bad value.
    """
    manoeuvre = _choice(case, "manoeuvre", system.MANOEUVRES)
    tire = _choice(case, "tire", system.TIRE_SETUPS)
    variant = _choice(case, "variant", system.VARIANTS)
    sets, stop_time = system.manoeuvre_sets(manoeuvre, tire, variant)
    sets = {component: _listed(names) for component, names in sets.items()}
    stop_time = _positive(case, "stop_time", stop_time)
    step_size = _positive(case, "step_size", system.STEP_SIZE)
    if stop_time / step_size > MAX_STEPS:
        raise ValueError(
            f"stop_time / step_size = {stop_time / step_size:.3g} steps is more than {MAX_STEPS:.0e}"
        )
    if round(stop_time / step_size) < 1:
        raise ValueError(f"stop_time = {stop_time!r} is shorter than one step of {step_size!r} s")

    changes = {"tires": {}, "vehicle": {}, "driver": {}}
    driver = _set_values(sets["driver"])
    if "speed" in case:
        speed = _positive(case, "speed", None)
        changes["vehicle"]["initial_speed"] = speed
        if driver["target_speed"] > 0.0:
            changes["driver"]["target_speed"] = speed
    for name, value in case.items():
        if name in TIRE_PARAMETERS:
            changes["tires"][name] = parameter_value(name, value, TIRE_PARAMETERS[name])
        for component, parameters in COMPONENT_PARAMETERS.items():
            if name in parameters:
                changes[component][name.split(".", 1)[1]] = parameter_value(name, value, parameters[name])
    driver.update(changes["driver"])

    resources = {}
    declarations = {"tires": interface.TIRE, "vehicle": PLANAR_VEHICLE, "driver": DRIVER}
    for component, values in changes.items():
        if values:
            name = f"case_{component}.ssv"
            resources[name] = system.parameter_set_xml(name[:-4], values, declarations[component])
            sets[component].append(name)
    return {
        "parameter_sets": sets,
        "resources": resources,
        "stop_time": stop_time,
        "step_size": step_size,
        "driver": driver,
        "stop_speed": _positive(case, "stop_speed", DEFAULTS["stop_speed"]),
        "lane_margin": _positive(case, "lane_margin", DEFAULTS["lane_margin"]),
        "timeout": _positive(case, "timeout", DEFAULTS["timeout"]),
    }


def lane_change_y(driver, x):
    """The lane change's lateral offset at ground x: the driver's quintic from 0 to lane_offset."""
    u = np.clip((x - driver["lane_change_start"]) / driver["lane_change_length"], 0.0, 1.0)
    return driver["lane_offset"] * u**3 * (10.0 + u * (-15.0 + 6.0 * u))


def reference_deviation(x, y, driver):
    """Distance of (x, y) from the path the driver follows (its ``steer_mode``), m.

    The left circle of ``path_radius`` through the start, centred at (0, R);
    the lane change (the lateral distance to its quintic, which is gentle
    enough that this is the normal distance to within a few per cent); or,
    open loop, the straight line of the start heading.
    """
    mode = driver["steer_mode"]
    if mode == 1:
        radius = driver["path_radius"]
        return np.abs(np.hypot(x, y - radius) - radius)
    if mode == 2:
        return np.abs(y - lane_change_y(driver, x))
    return np.abs(y)


def vehicle_results(time, signals, driver, stop_speed, lane_margin):
    """The scalar results of a vehicle run (module docstring) and its trajectory table."""
    x, y = signals["vehicle.x"], signals["vehicle.y"]
    speed = np.hypot(signals["vehicle.vx"], signals["vehicle.vy"])
    length = masters.travelled(x, y)
    deviation = reference_deviation(x, y, driver)
    below = np.flatnonzero(speed < stop_speed)
    stopped = bool(below.size)
    results = {
        "stopped": stopped,
        "stopping_distance": float(length[below[0]]) if stopped else math.nan,
        "stopping_time": float(time[below[0]]) if stopped else math.nan,
        "distance": float(length[-1]),
        "end_speed": float(speed[-1]),
        "peak_yaw_rate": float(np.max(np.abs(signals["vehicle.yaw_rate"]))),
        "peak_lateral_acceleration": float(np.max(np.abs(signals["vehicle.ay"]))),
        "path_deviation": float(np.max(deviation)),
        "left_lane": bool(np.max(deviation) > lane_margin),
    }
    trajectory = {"time": time} | {name.split(".", 1)[1]: values for name, values in signals.items()}
    trajectory |= {"speed": speed, "path_length": length, "deviation": deviation}
    return results, trajectory


def simulate_vehicle(case, fmus):
    """One manoeuvre of the vehicle SSP ``fmus["ssp"]`` through libcosim, in this process's child."""
    from .libcosim_process import shared_process  # not at import: the child runs that module as __main__

    plan = vehicle_plan(case)
    request = {
        "ssp": str(fmus["ssp"]),
        "resources": plan["resources"],
        "stop_time": plan["stop_time"],
        "step_size": plan["step_size"],
        "parameter_sets": plan["parameter_sets"],
        "signals": list(SIGNALS),
    }
    reply = shared_process().run(request, plan["timeout"])
    if reply[0] != "ok":
        raise RuntimeError(reply[1])
    _, time, signals, _ = reply
    return vehicle_results(time, signals, plan["driver"], plan["stop_speed"], plan["lane_margin"])


VEHICLE_MANOEUVRES = Simulation(fmus=("ssp",), fields=FIELDS, results=RESULTS, run=simulate_vehicle)
