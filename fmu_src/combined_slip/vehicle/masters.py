"""Run the vehicle SSP with two independent co-simulation masters: fmpy and libcosim.

    run_fmpy(ssp, stop_time, parameter_sets={"driver": "driver_locked.ssv"})
    run_libcosim(ssp, stop_time, parameter_sets={...})

Both return a :class:`Trajectory`: the time at the end of each step and the
named signals (``"vehicle.vx"``, ``"tire_fl.Fx"``, ...) there.

Both masters are fixed-step and Jacobi: every component steps from t to
t + h with the inputs it got at t, then the outputs are passed on. They
differ in how they start: libcosim passes the outputs of the end of
initialisation to the connected inputs before the first step, fmpy starts
every connector at 0. So their trajectories agree to rounding when nothing
in the first step depends on those start values (a run that starts rolling
straight with the brake ramping from zero) and otherwise differ by a
one-step start transient (:func:`compare`).

``parameter_sets`` names, per component (or "tires" for all four), ``.ssv``
files in the archive's ``resources/`` applied on top of the ones the
``.ssd`` binds. Neither master offers to choose among parameter sets
(libcosimc has no call for it, fmpy applies none), so each is given them
through its own API: fmpy as its ``parameter_set`` argument (with the bound
sets, which it would otherwise ignore), libcosim as initial values.
"""

import math
import time as clock
from dataclasses import dataclass, field

import numpy as np

from ..extras import require
from .system import TIRES

NANOSECONDS = 1_000_000_000


@dataclass
class Trajectory:
    """Signals at the end of each step, and the wall time the master took."""

    time: np.ndarray
    signals: dict = field(default_factory=dict)
    wall_time: float = 0.0

    def __getitem__(self, name):
        return self.signals[name]

    @property
    def wall_time_per_simulated_second(self):
        return self.wall_time / float(self.time[-1])  # the runs start at t = 0


def _expanded(parameter_sets):
    sets = {}
    for component, names in (parameter_sets or {}).items():
        names = [names] if isinstance(names, str) else list(names)
        for target in TIRES if component == "tires" else (component,):
            sets.setdefault(target, []).extend(names)
    return sets


def _read_parameter_sets(ssp, parameter_sets):
    """{component: [(name, type, value)]} of the bound and the chosen .ssv files, in the order applied."""
    from fmpy.ssp.ssd import read_ssd, read_ssv

    ssd = read_ssd(str(ssp))
    values = {}
    for component in ssd.system.elements:
        entries = values.setdefault(component.name, [])
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                entries.extend((p.name, p.type, p.value) for p in parameter_set.parameters)
    for component, names in _expanded(parameter_sets).items():
        if component not in values:
            raise KeyError(f"the system has no component {component!r}")
        for name in names:
            parameter_set = read_ssv(str(ssp), resource=f"resources/{name}")
            values[component].extend((p.name, p.type, p.value) for p in parameter_set.parameters)
    return values


def run_fmpy(ssp, stop_time, step_size=1e-3, parameter_sets=None):
    """Simulate with ``fmpy.ssp.simulation.simulate_ssp``."""
    require("run_fmpy", "fmpy")
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    values = _read_parameter_sets(ssp, parameter_sets)
    parameters = ParameterSet(
        parameters=[
            Parameter(name=f"{component}.{name}", type=kind, value=value)
            for component, entries in values.items()
            for name, kind, value in entries
        ]
    )
    start = clock.perf_counter()
    rows = simulate_ssp(str(ssp), stop_time=stop_time, step_size=step_size, parameter_set=parameters)
    wall = clock.perf_counter() - start
    # fmpy labels each row with the step's start time, but records the values at its end.
    time = np.arange(1, len(rows) + 1) * step_size
    signals = {name: np.asarray(rows[name], dtype=float) for name in rows.dtype.names if name != "time"}
    return Trajectory(time, signals, wall)


def _libcosim_execution(ssp, step_size):
    """A fixed-step libcosim execution of the archive; RuntimeError with libcosim's reason if that fails."""
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimExecution import CosimExecution

    # libcosimpy takes the step in integer nanoseconds (a step in seconds would round to 0) and asserts
    # without the reason when loading fails.
    try:
        return CosimExecution.from_ssp_file(str(ssp), step_size=round(step_size * NANOSECONDS))
    except AssertionError:
        raise RuntimeError(f"libcosim could not load {ssp}: {get_last_error_message()}") from None


def run_libcosim(ssp, stop_time, step_size=1e-3, parameter_sets=None, signals=None):
    """Simulate with libcosim's fixed-step algorithm; ``signals`` ("component.variable") to record."""
    require("run_libcosim", "libcosimpy", "fmpy")
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    execution = _libcosim_execution(ssp, step_size)
    variables = {}
    for info in execution.slave_infos():
        index = execution.slave_index_from_instance_name(info.name.decode())
        for variable in execution.slave_variables(index):
            variables[f"{info.name.decode()}.{variable.name.decode()}"] = (index, variable)
    setters = {
        CosimVariableType.REAL.value: (execution.real_initial_value, float),
        CosimVariableType.INTEGER.value: (execution.integer_initial_value, int),
    }
    for component, names in _expanded(parameter_sets).items():
        for name in names:
            for parameter, _, value in _read_ssv_entries(ssp, name):
                index, variable = variables[f"{component}.{parameter}"]
                setter, convert = setters[variable.type]
                if not setter(index, variable.reference, convert(value)):
                    raise RuntimeError(f"libcosim refused {component}.{parameter} = {value}")

    output = CosimVariableCausality.OUTPUT.value
    names = signals or [
        name
        for name, (_, v) in variables.items()
        if v.type == CosimVariableType.REAL.value and v.causality == output
    ]
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    grouped = {}
    for name in names:
        index, variable = variables[name]
        grouped.setdefault(index, []).append((name, variable.reference))
    steps = round(stop_time / step_size)
    recorded = {name: np.empty(steps) for name in names}
    start = clock.perf_counter()
    for k in range(steps):
        if not execution.step():
            raise RuntimeError(f"libcosim failed at step {k}")
        for index, entries in grouped.items():
            values = observer.last_real_values(index, [reference for _, reference in entries])
            for (name, _), value in zip(entries, values, strict=True):
                recorded[name][k] = value
    wall = clock.perf_counter() - start
    time = np.arange(1, steps + 1) * step_size
    return Trajectory(time, recorded, wall)


def _read_ssv_entries(ssp, name):
    from fmpy.ssp.ssd import read_ssv

    return [(p.name, p.type, p.value) for p in read_ssv(str(ssp), resource=f"resources/{name}").parameters]


def compare(first, second, names):
    """max |a − b| per signal over the common steps."""
    count = min(len(first.time), len(second.time))
    return {name: float(np.max(np.abs(first[name][:count] - second[name][:count]))) for name in names}


def stopping_distance(trajectory):
    """Distance travelled until the speed first falls below 1 mm/s (math.inf if it never does)."""
    speed = np.hypot(trajectory["vehicle.vx"], trajectory["vehicle.vy"])
    stopped = np.flatnonzero(speed < 1e-3)
    if not stopped.size:
        return math.inf
    return float(np.hypot(trajectory["vehicle.x"][stopped[0]], trajectory["vehicle.y"][stopped[0]]))
