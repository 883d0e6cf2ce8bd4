"""Run the vehicle SSP with three co-simulation masters: fmpy, libcosim and one of our own.

    run_fmpy(ssp, stop_time, parameter_sets={"driver": "driver_locked.ssv"})
    run_libcosim(ssp, stop_time, parameter_sets={...})
    run_jacobi(ssp, stop_time, parameter_sets={...}, timing="sum")

All return a :class:`Trajectory`: the time at the end of each step and the
named signals (``"vehicle.vx"``, ``"tire_fl.Fx"``, ...) there.

All are fixed-step and Jacobi: every component steps from t to t + h with
the inputs it got at t, then the outputs are passed on. They differ in how
they start and how they count time. libcosim passes the outputs of the end
of initialisation to the connected inputs before the first step and counts
time in integer nanoseconds; fmpy starts every connector at 0 and adds the
step to its time. :func:`run_jacobi` starts as libcosim does, on fmpy's
``FMU2Slave``, and counts time either way (``timing``), so that a test can
hold the FMUs to giving the same trajectory in both. The trajectories of
all agree to rounding when nothing in the first step depends on the start
values (a run that starts rolling straight with the brake ramping from
zero); fmpy's otherwise differs by a one-step start transient
(:func:`compare`).

Every master checks the parameter sets against the components' declared
rules before it starts (:func:`parameter_set_problems`), and raises
:class:`ParameterSetError` naming the component, the parameter and its
value: libcosim's Python binding would otherwise abort the process on an
FMU that fails to initialise. fmpy and :func:`run_jacobi` also raise the
FMUs' own error messages (:class:`FmuError`) when a call fails later.
libcosim's log goes to the console at the level the caller chooses
(``log_level``, by default warnings), without its warnings that the tire's
Enumerations are ignored: their Integer mirrors (``adhesion_code``, ...)
stand in for them.

``parameter_sets`` names, per component (or "tires" for all four), ``.ssv``
files in the archive's ``resources/`` applied on top of the ones the
``.ssd`` binds. libcosim and :func:`run_jacobi` apply the bound ones
themselves, fmpy none. Neither fmpy nor libcosim offers to choose among
parameter sets (libcosimc has no call for it), so each is given them
through its own API: fmpy as its ``parameter_set`` argument (with the bound
sets, which it would otherwise ignore), libcosim as initial values.
"""

import contextlib
import ctypes
import functools
import math
import os
import sys
import tempfile
import time as clock
from dataclasses import dataclass, field

import numpy as np

from ..extras import require
from ..fmi import cosim, interface
from . import interfaces
from .system import COMPONENTS, TIRES

NANOSECONDS = 1_000_000_000
FMI2_WARNING, FMI2_ERROR = 1, 3  # fmi2Status
LOG_LEVELS = ("trace", "debug", "info", "warning", "error", "fatal")  # libcosim's, in its order
# The tire's Enumerations libcosim ignores, each with an Integer mirror <name>_code that stands in for it.
MIRRORED_ENUMERATIONS = tuple(
    v.name
    for v in interface.TIRE.variables
    if v.kind == "Enumeration" and f"{v.name}_code" in interface.TIRE.by_name
)


class ParameterSetError(ValueError):
    """Parameter sets that break the components' declared rules; the message names each culprit."""


class FmuError(RuntimeError):
    """An FMU call that failed, with the error messages the FMUs logged."""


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


def _typed(kind, value):
    """An .ssv value (read as text) as the number it holds."""
    return int(value) if kind == "Integer" else float(value)


def component_problems(component, values):
    """The messages of the rules a component's parameter ``values`` ({name: value}) break; [] if none.

    The rules are those the component's FMU declares and checks at initialisation
    (:mod:`combined_slip.vehicle.interfaces`, and :func:`combined_slip.fmi.cosim.parameter_problems`
    for a tire); parameters that ``values`` leaves out keep their declared start values.
    """
    declaration = COMPONENTS[component][1]
    if declaration is interface.TIRE:
        defaults = {v.name: v.start for v in declaration.variables if v.causality == "parameter"}
        return cosim.parameter_problems(defaults | dict(values))
    return [f"parameter {problem}" for problem in interfaces.parameter_problems(declaration, values)]


def parameter_set_problems(ssp, parameter_sets=None):
    """``"component: problem"`` for each rule broken by the bound and chosen parameter sets of ``ssp``."""
    problems = []
    for component, entries in _read_parameter_sets(ssp, parameter_sets).items():
        values = {name: _typed(kind, value) for name, kind, value in entries}
        problems.extend(f"{component}: {problem}" for problem in component_problems(component, values))
    return problems


def check_parameter_sets(ssp, parameter_sets=None):
    """ParameterSetError listing :func:`parameter_set_problems`, if there are any."""
    problems = parameter_set_problems(ssp, parameter_sets)
    if problems:
        raise ParameterSetError("; ".join(problems))


def _logging_slave_class(messages):
    """fmpy's FMU2Slave, with the instance's log messages appended to ``messages`` as (instance, status,
    text), and those of a warning or worse printed to stderr, as fmpy's own logger would."""
    from fmpy.fmi2 import FMU2Slave

    from ..fmi.fmpy_tire import logging_callbacks, release_logging_callbacks

    class FMU2LoggingSlave(FMU2Slave):  # fmpy binds the C functions by the class name's FMU2 prefix
        def instantiate(self, visible=False, callbacks=None, loggingOn=False):
            name = self.instanceName

            def log(status, category, message):
                messages.append((name, status, message))
                if status >= FMI2_WARNING:
                    print(f"[{name}] {category}: {message}", file=sys.stderr)

            callbacks, self._logger = logging_callbacks(log)
            super().instantiate(visible, callbacks, loggingOn)

        def freeInstance(self):
            super().freeInstance()
            release_logging_callbacks(self._logger)

    return FMU2LoggingSlave


@contextlib.contextmanager
def _fmu_errors(messages):
    """An FMICallException raised as FmuError with the error messages the FMUs logged before it."""
    from fmpy.fmi1 import FMICallException

    try:
        yield
    except FMICallException as error:
        logged = [f"{name}: {text}" for name, status, text in messages if status >= FMI2_ERROR]
        raise FmuError("; ".join([str(error), *logged])) from None


def run_fmpy(ssp, stop_time, step_size=1e-3, parameter_sets=None):
    """Simulate with ``fmpy.ssp.simulation.simulate_ssp``."""
    require("run_fmpy", "fmpy")
    from fmpy.ssp import simulation
    from fmpy.ssp.ssd import Parameter, ParameterSet

    check_parameter_sets(ssp, parameter_sets)
    values = _read_parameter_sets(ssp, parameter_sets)
    parameters = ParameterSet(
        parameters=[
            Parameter(name=f"{component}.{name}", type=kind, value=value)
            for component, entries in values.items()
            for name, kind, value in entries
        ]
    )
    messages = []
    start = clock.perf_counter()
    # simulate_ssp instantiates its FMUs with fmpy's printing logger; ours keeps their messages.
    original, simulation.FMU2Slave = simulation.FMU2Slave, _logging_slave_class(messages)
    try:
        with _fmu_errors(messages):
            rows = simulation.simulate_ssp(
                str(ssp), stop_time=stop_time, step_size=step_size, parameter_set=parameters
            )
    finally:
        simulation.FMU2Slave = original
    wall = clock.perf_counter() - start
    # fmpy labels each row with the step's start time, but records the values at its end.
    time = np.arange(1, len(rows) + 1) * step_size
    signals = {name: np.asarray(rows[name], dtype=float) for name in rows.dtype.names if name != "time"}
    return Trajectory(time, signals, wall)


def set_libcosim_log_level(level="warning"):
    """Let libcosim print its messages of ``level`` (one of :data:`LOG_LEVELS`) and above only."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    if level not in LOG_LEVELS:
        raise ValueError(f"log_level = {level!r} must be one of {list(LOG_LEVELS)}")
    log_output_level(CosimLogLevel[level.upper()])


def _ignored_mirrored_enumeration(line):
    """Whether a libcosim log line warns that it ignores a tire Enumeration that has an Integer mirror."""
    return "Enumeration variable type not supported" in line and any(
        f"variable with name {name} will be ignored" in line for name in MIRRORED_ENUMERATIONS
    )


@contextlib.contextmanager
def _console_without(unwanted):
    """Run the block with the process's standard output (where libcosim logs) passed on without the lines
    for which ``unwanted(line)`` is true."""
    sys.stdout.flush()
    libc = ctypes.CDLL(None)
    saved = os.dup(1)
    with tempfile.TemporaryFile() as captured:
        os.dup2(captured.fileno(), 1)
        try:
            yield
        finally:
            libc.fflush(None)
            os.dup2(saved, 1)
            os.close(saved)
            captured.seek(0)
            lines = captured.read().decode(errors="replace").splitlines(True)
            sys.stdout.write("".join(line for line in lines if not unwanted(line)))
            sys.stdout.flush()


def _libcosim_execution(ssp, step_size):
    """A fixed-step libcosim execution of the archive; RuntimeError with libcosim's reason if that fails."""
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimExecution import CosimExecution

    # libcosimpy takes the step in integer nanoseconds (a step in seconds would round to 0) and asserts
    # without the reason when loading fails.
    try:
        with _console_without(_ignored_mirrored_enumeration):
            return CosimExecution.from_ssp_file(str(ssp), step_size=round(step_size * NANOSECONDS))
    except AssertionError:
        raise RuntimeError(f"libcosim could not load {ssp}: {get_last_error_message()}") from None


def _libcosim_case(ssp, step_size, parameter_sets):
    """(libcosim's execution of the archive with ``parameter_sets`` as initial values, its variables as
    {"component.variable": (slave index, variable)})."""
    from libcosimpy.CosimEnums import CosimVariableType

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
    return execution, variables


def run_libcosim(ssp, stop_time, step_size=1e-3, parameter_sets=None, signals=None, log_level="warning"):
    """Simulate with libcosim's fixed-step algorithm; ``signals`` ("component.variable") to record.

    ``log_level`` is the least severe of libcosim's messages printed (:data:`LOG_LEVELS`).
    """
    require("run_libcosim", "libcosimpy", "fmpy")
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    set_libcosim_log_level(log_level)
    check_parameter_sets(ssp, parameter_sets)
    execution, variables = _libcosim_case(ssp, step_size, parameter_sets)

    output = CosimVariableCausality.OUTPUT.value
    names = signals or [
        name
        for name, (_, v) in variables.items()
        if v.type == CosimVariableType.REAL.value and v.causality == output
    ]
    steps = round(stop_time / step_size)
    # libcosim records the signals at every step itself, and all the steps are one call: the samples are
    # read once, at the end, instead of from Python after every step.
    observer = CosimObserver.create_time_series(buffer_size=steps + 1)  # the start's sample and every step's
    execution.add_observer(observer)
    observed = set()
    for name in names:
        index, variable = variables[name]
        if (index, variable.reference) not in observed:
            if not observer.start_time_series(index, variable.reference, CosimVariableType.REAL):
                raise RuntimeError(f"libcosim cannot record {name}: {get_last_error_message()}")
            observed.add((index, variable.reference))
    start = clock.perf_counter()
    if steps and not execution.step(steps):
        reached = execution.status().current_time / NANOSECONDS
        raise RuntimeError(f"libcosim failed at t = {reached:g} s: {get_last_error_message()}")
    read = _real_samples_function()
    recorded = {name: _recorded_samples(read, observer, *variables[name], steps, step_size) for name in names}
    wall = clock.perf_counter() - start
    time = np.arange(1, steps + 1) * step_size
    return Trajectory(time, recorded, wall)


def _real_samples_function():
    """libcosimc's ``cosim_observer_slave_get_real_samples``, writing into numpy arrays.

    libcosimpy's ``time_series_real_samples`` turns every sample into a Python object, which costs more
    than the stepping when there are many signals; this is the same C function with numpy's buffers. It is
    a function object of its own (``CDLL[name]``), so libcosimpy's is left as it is.
    """
    from libcosimpy._internal import libcosimc
    from libcosimpy.CosimObserver import CosimObserver

    function = libcosimc()["cosim_observer_slave_get_real_samples"]
    function.restype = ctypes.c_int64
    buffer = functools.partial(np.ctypeslib.ndpointer, flags=("C_CONTIGUOUS", "WRITEABLE"))
    function.argtypes = [
        ctypes.POINTER(CosimObserver),
        ctypes.c_int,  # slave index
        ctypes.c_uint32,  # value reference
        ctypes.c_int64,  # first step number
        ctypes.c_size_t,  # samples to read
        buffer(np.float64),  # values
        buffer(np.int64),  # step numbers
        buffer(np.int64),  # time points, in nanoseconds
    ]
    return function


def _recorded_samples(read, observer, index, variable, steps, step_size):
    """The values a time-series observer recorded of ``variable`` at the end of steps 1 .. ``steps``; a
    RuntimeError if it holds any other steps or times."""
    values = np.empty(steps)
    numbers = np.empty(steps, dtype=np.int64)
    times = np.empty(steps, dtype=np.int64)
    count = read(observer.ptr(), index, variable.reference, 1, steps, values, numbers, times) if steps else 0
    expected = np.arange(1, steps + 1, dtype=np.int64)
    if count != steps or not (
        np.array_equal(numbers, expected) and np.array_equal(times, expected * round(step_size * NANOSECONDS))
    ):
        raise RuntimeError(f"libcosim recorded {variable.name.decode()} at other steps than 1 .. {steps}")
    return values


TIMINGS = ("count", "sum")


def _step_times(steps, step_size, timing):
    """The communication points t_0 .. t_steps: k·h ("count", as libcosim counts them in integer
    nanoseconds) or the running sum of h ("sum", as fmpy and many simple masters do)."""
    if timing == "count":
        return [k * step_size for k in range(steps + 1)]
    if timing != "sum":
        raise ValueError(f"timing = {timing!r} must be one of {list(TIMINGS)}")
    times = [0.0]
    for _ in range(steps):
        times.append(times[-1] + step_size)
    return times


def _instantiated(slave_class, fmu, folder, name, entries):
    """An initialised FMU2Slave of ``fmu`` named ``name`` with the parameters ``entries`` set, and its
    value references by variable name."""
    from fmpy import extract, read_model_description

    description = read_model_description(fmu)
    references = {v.name: v.valueReference for v in description.modelVariables}
    slave = slave_class(
        guid=description.guid,
        unzipDirectory=extract(fmu, os.path.join(folder, name)),
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName=name,
    )
    slave.instantiate()
    try:
        slave.setupExperiment(startTime=0.0)
        for parameter, kind, value in entries:
            setter = slave.setInteger if kind == "Integer" else slave.setReal
            setter([references[parameter]], [_typed(kind, value)])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
    except Exception:
        slave.freeInstance()
        raise
    return slave, references


class _Wiring:
    """What a Jacobi step reads and passes on, as one getReal per component and one setReal per component.

    ``reads[component]`` are the value references read at each step's end: the recorded signals and the
    connections' starts; ``recorded`` locates each signal in them, ``passes[component]`` the inputs a
    component gets and where in the reads their values are.
    """

    def __init__(self, names, links, references):
        self.reads = {component: [] for component in references}

        def position(component, variable):
            reference = references[component][variable]
            if reference not in self.reads[component]:
                self.reads[component].append(reference)
            return component, self.reads[component].index(reference)

        self.recorded = [(name, *position(*name.split(".", 1))) for name in names]
        self.passes = {component: ([], []) for component in references}
        for start, start_variable, end, end_variable in links:
            inputs, sources = self.passes[end]
            inputs.append(references[end][end_variable])
            sources.append(position(start, start_variable))

    def read(self, slaves):
        return {name: slaves[name].getReal(vrs) if vrs else [] for name, vrs in self.reads.items()}

    def transfer(self, slaves, values):
        for component, (inputs, sources) in self.passes.items():
            if inputs:
                slaves[component].setReal(inputs, [values[start][i] for start, i in sources])


def run_jacobi(ssp, stop_time, step_size=1e-3, parameter_sets=None, signals=None, timing="count"):
    """Simulate with a fixed-step Jacobi master of our own on fmpy's FMU2Slave.

    It reads the components, connections and bound parameter sets from the
    ``.ssd``, applies the bound sets and ``parameter_sets``, passes the outputs
    of the end of initialisation on before the first step (as libcosim does)
    and steps every component from t_k to t_k+1, with t_k counted as ``timing``
    says: "count" (k·h; each step t_k+1 − t_k long, as libcosim's) or "sum"
    (t += h; each step h long). ``signals`` ("component.variable", by default
    every connected variable) are recorded at each step's end, the inputs as
    the step used them.
    """
    require("run_jacobi", "fmpy")
    from fmpy import extract
    from fmpy.ssp.ssd import read_ssd

    check_parameter_sets(ssp, parameter_sets)
    ssd = read_ssd(str(ssp))
    parameters = _read_parameter_sets(ssp, parameter_sets)
    links = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]
    names = signals or sorted({f"{c}.{v}" for link in links for c, v in (link[:2], link[2:])})
    steps = round(stop_time / step_size)
    times = _step_times(steps, step_size, timing)
    recorded = {name: np.empty(steps) for name in names}
    messages = []
    slave_class = _logging_slave_class(messages)
    slaves, references = {}, {}
    with tempfile.TemporaryDirectory() as folder:
        try:
            with _fmu_errors(messages):
                archive = extract(str(ssp), os.path.join(folder, "ssp"))
                for element in ssd.system.elements:
                    fmu = os.path.join(archive, element.source)
                    slaves[element.name], references[element.name] = _instantiated(
                        slave_class, fmu, folder, element.name, parameters[element.name]
                    )
                wiring = _Wiring(names, links, references)
                wiring.transfer(slaves, wiring.read(slaves))
                start = clock.perf_counter()
                for k in range(steps):
                    for slave in slaves.values():
                        slave.doStep(times[k], times[k + 1] - times[k] if timing == "count" else step_size)
                    values = wiring.read(slaves)
                    for name, component, position in wiring.recorded:
                        recorded[name][k] = values[component][position]
                    wiring.transfer(slaves, values)
                wall = clock.perf_counter() - start
        finally:
            for slave in slaves.values():
                slave.freeInstance()
    return Trajectory(np.array(times[1:]), recorded, wall)


def _read_ssv_entries(ssp, name):
    from fmpy.ssp.ssd import read_ssv

    return [(p.name, p.type, p.value) for p in read_ssv(str(ssp), resource=f"resources/{name}").parameters]


def compare(first, second, names):
    """max |a − b| per signal over the common steps."""
    count = min(len(first.time), len(second.time))
    return {name: float(np.max(np.abs(first[name][:count] - second[name][:count]))) for name in names}


def travelled(x, y):
    """Length of the path from the start (the vehicle starts at the origin) through the points (x, y), at
    each point, m: the running sum of the distances between the recorded positions."""
    return np.cumsum(np.hypot(np.diff(x, prepend=0.0), np.diff(y, prepend=0.0)))


def path_length(trajectory, until=None):
    """Length of the path of the centre of gravity from the start to step ``until`` (the last by default)."""
    end = len(trajectory.time) if until is None else until + 1
    return float(travelled(trajectory["vehicle.x"][:end], trajectory["vehicle.y"][:end])[-1])


def stopping_distance(trajectory):
    """Path length travelled until the speed first falls below 1 mm/s (math.inf if it never does)."""
    speed = np.hypot(trajectory["vehicle.vx"], trajectory["vehicle.vy"])
    stopped = np.flatnonzero(speed < 1e-3)
    if not stopped.size:
        return math.inf
    return path_length(trajectory, int(stopped[0]))
