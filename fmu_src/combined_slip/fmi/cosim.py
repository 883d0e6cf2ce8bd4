"""One tire as a co-simulation unit: parameters, input conditioning, slip lag, one step.

This is what the FMUs do, apart from moving values across the FMI boundary;
the pythonfmu slave delegates to it and the native FMU implements the same
contract in C.

Contract
--------
* Parameters are checked when initialisation ends and before the first step
  after one of them is set.
  A bad value (non-finite, ρ ≤ 0, a Magic Formula B, C or D ≤ 0 or E > 1,
  negative v0, limit slips or relaxation lengths, an unknown model
  choice, a combination the report does not define, an unreadable
  ``tir_file``) is an error that names the variable and the value. At the
  end of initialisation it is logged and initialisation fails; every step
  after a failed initialisation is rejected. After initialisation a bad
  tunable value rejects the step until the value is fixed.
* An input that is NaN or ±inf rejects the step with an error naming it.
* A rejected step is an error (fmi2Error), never fmi2Discard: no smaller
  step can fix a bad input or parameter, and a master that retries a
  discarded step would spin.
* λ outside [−1, 1], |α| > π/2 and v < 0 are saturated to the nearest valid
  value, with a warning the first time, once per input and instance (the FMUs
  log it with debug logging off too).
* Fz ≤ 0 is a wheel off the ground: zero forces, no message. A load outside
  the range of a ``tir_file``'s curves (FZMIN, FZMAX) is read at the nearest
  end and the forces scaled by the load, with a warning once per instance.
* A step whose outputs would not be finite (only extreme parameters can do
  that) is rejected too. A rejected step leaves the outputs and the state as
  they were, so outputs are always finite.
* The state is the lagged slips (λ', α') of the relaxation (11), started at
  the inputs when initialisation ends; with zero relaxation lengths they
  follow the inputs. A state handed back (:meth:`TireCoSimulation.restore`)
  is checked in full first; a bad one is an error and changes nothing.
* Model Exchange (FMI 3.0): the lagged slips are continuous states that the
  importer integrates; :meth:`TireCoSimulation.evaluate_continuous` gives the
  outputs at them, with the same checks and messages as a step, and
  :meth:`TireCoSimulation.derivatives` their derivatives. A zero relaxation
  length makes its state inert (derivative 0) and the model sees the input.
* ``axes`` = iso takes the slip inputs and gives the outputs in ISO 8855
  axes (:mod:`combined_slip.conventions`): inputs are conditioned and lagged
  as given, and the model evaluates with ``axes="iso"``. The saturation ranges
  and the lag are symmetric, so this is the report path with the map applied.
"""

import math
from operator import itemgetter
from pathlib import Path
from urllib.parse import unquote, urlparse

from ..conventions import ISO_NEGATED
from ..model.point import fmu_point_model
from ..model.relaxation import relaxation_rate, relaxed_slip
from ..model.result import CombinedSlipResult
from ..pure_slip.tir_parameters import TirParameters
from . import interface

OK, WARNING, DISCARD, ERROR = "ok", "warning", "discard", "error"  # discard: Model Exchange evaluations only

MF_PARAMETERS = tuple(f"{factor}{channel}" for channel in "xyz" for factor in "BCDE")
MODEL_PARAMETERS = MF_PARAMETERS + (
    "rho_x",
    "rho_y",
    "v0",
    "limit_slip_x",
    "limit_slip_y",
    "adhesion",
    "sliding",
    "friction",
    "driving_correction",
    "carcass_compensation",
    "tir_file",
    "combination",
    *(f"{name}_code" for name, _ in interface.MODEL_CHOICES),
    "tir_resource",
)
MODEL_CHOICES = interface.MODEL_CHOICES
CHECKED_PARAMETERS = MODEL_PARAMETERS + ("relaxation_length_x", "relaxation_length_y", "axes", "axes_code")
RULED_PARAMETERS = tuple(v for v in interface.VARIABLES if v.causality == "parameter" and v.rule is not None)
INPUTS = tuple(v.name for v in interface.VARIABLES if v.causality == "input")
OUTPUTS = tuple(v.name for v in interface.VARIABLES if v.causality == "output")
# Getters run on every step: the checked parameters' values, the outputs from a result.
CHECKED_VALUES = itemgetter(*CHECKED_PARAMETERS)
AXES_ISO = interface.enumeration_value("Axes", "iso")
OUTPUT_PARTS = itemgetter(*(CombinedSlipResult._fields.index(name) for name in OUTPUTS))
HALF_PI = 0.5 * math.pi
INPUT_RANGES = {"lambda": (-1.0, 1.0), "alpha": (-HALF_PI, HALF_PI), "v": (0.0, math.inf)}


class ParameterError(ValueError):
    """A parameter value for which the model is undefined."""


def resolve_tir_path(name, resources):
    """Path of a ``tir_file`` value: file:// URIs and absolute paths as given, else in ``resources``.

    ValueError for a name that holds a NUL character, also one spelled %00 in a URI: a C path ends there.
    """
    if name.startswith("file:"):
        name = unquote(urlparse(name).path)
    if "\0" in name:
        raise ValueError("the file name contains a NUL character")
    path = Path(name)
    if path.is_absolute() or resources is None:
        return path
    return Path(resources) / path


def parameter_problems(values):
    """Messages for the parameter values that break their interface rule, in interface order; [] if none.

    Besides the rules, ``tir_file`` and ``tir_resource`` must not both choose a file.
    """
    problems = (variable.rule.problem(variable.name, values[variable.name]) for variable in RULED_PARAMETERS)
    messages = [f"parameter {problem}" for problem in problems if problem is not None]
    if values["tir_resource"] and values["tir_file"]:
        messages.append(
            f"parameters tir_file = {values['tir_file']!r} and tir_resource = {values['tir_resource']!r} "
            "both choose a .tir file; set one of them"
        )
    return messages


def model_choice(values, name):
    """A model choice's value: its Integer mirror ``<name>_code`` if that is not 0, else its Enumeration."""
    return values[f"{name}_code"] or values[name]


def tir_name(values):
    """The chosen .tir file: ``tir_file``, or the shipped one ``tir_resource`` numbers; '' if none."""
    if values["tir_resource"]:
        return interface.TIR_RESOURCES[values["tir_resource"] - 1]
    return values["tir_file"]


def _model_parameters(values, resources, source_class):
    """(pure-slip source, model choices, explicit limit slips) of a parameter set; ParameterError if invalid.

    The source is ``source_class`` of the chosen .tir file, or None for the
    constant Magic Formula of the parameters Bx ... Ez.
    """
    problems = parameter_problems(values)
    if problems:
        raise ParameterError("; ".join(problems))
    source = None
    tir = tir_name(values)
    if tir:
        variable = "tir_resource" if values["tir_resource"] else "tir_file"
        try:
            source = source_class(resolve_tir_path(tir, resources))
        except (OSError, ValueError) as error:
            raise ParameterError(f"parameter {variable} = {values[variable]!r}: {error}") from error
    choices = {
        name: interface.enumeration_item(enumeration, model_choice(values, name))
        for name, enumeration in MODEL_CHOICES
    }
    choices["driving_correction"] = interface.DRIVING_CORRECTIONS[choices["driving_correction"]]
    limits = tuple(values[name] or None for name in ("limit_slip_x", "limit_slip_y"))
    return source, choices, limits


def _refused_choices(choices, error):
    """The ParameterError of model choices the model refuses, named as the numpy builder names them."""
    named = {name: choices[name] for name in ("adhesion", "sliding", "friction")}
    return ParameterError(f"parameters {named}: {error}")


def build_model(values, resources=None):
    """The numpy CombinedSlip (or FrictionEllipseTire) of a parameter set; ParameterError naming the culprit.

    The library's model for arrays of points; a co-simulation step takes :func:`build_point_model`.
    """
    from ..model.combined import CombinedSlip  # numpy, which the pythonfmu FMU does without
    from ..pure_slip import MagicFormula, MagicFormulaTire
    from ..pure_slip.tir_tire import TirTire

    source, choices, limits = _model_parameters(values, resources, TirTire)
    if source is None:
        source = MagicFormulaTire(
            *(MagicFormula(*(values[f"{factor}{channel}"] for factor in "BCDE")) for channel in "xyz")
        )
    if choices["combination"] == "friction_ellipse":
        return FrictionEllipseTire(source, bool(values["carcass_compensation"]), limits)
    try:
        return CombinedSlip(
            source,
            rho_x=values["rho_x"],
            rho_y=values["rho_y"],
            v0=values["v0"] or None,
            driving_correction=choices["driving_correction"],
            carcass_compensation=bool(values["carcass_compensation"]),
            limit_slips=limits,
            adhesion=choices["adhesion"],
            sliding=choices["sliding"],
            friction=choices["friction"],
        )
    except ValueError as error:
        raise _refused_choices(choices, error) from error


def build_point_model(values, resources=None):
    """The float model of a parameter set, which the pythonfmu FMU steps without numpy; ParameterError if bad.

    :func:`~combined_slip.model.point.fmu_point_model` of the parameters: the
    same model as :func:`build_model`, one point at a time.
    """
    source, choices, limits = _model_parameters(values, resources, TirParameters)
    if source is None:
        source = tuple(tuple(values[f"{factor}{channel}"] for factor in "BCDE") for channel in "xyz")
    try:
        return fmu_point_model(
            choices,
            source,
            bool(values["carcass_compensation"]),
            limits,
            (values["rho_x"], values["rho_y"]),
            values["v0"] or None,
        )
    except ValueError as error:
        raise _refused_choices(choices, error) from error


class FrictionEllipseTire:
    """The friction ellipse (13)-(14) behind the FMU's outputs: Fx and Fy; Mz and the parts are 0.

    The ellipse models no aligning moment (Section 1.6) and splits nothing into
    adhesion and sliding; the FMU outputs 0 for those, as its interface says.
    """

    def __init__(self, pure_slip, carcass_compensation, limit_slips):
        from ..comparison.baselines import FrictionEllipse  # numpy, as build_model

        self.ellipse = FrictionEllipse(pure_slip, carcass_compensation, limit_slips)

    def limit_slips_at(self, Fz):
        return self.ellipse.limit_slips_at(Fz)

    def load_range_message(self, Fz):
        """As :meth:`CombinedSlip.load_range_message`: the ellipse reads its curves in the same range."""
        from ..model.combined import load_range_message

        return load_range_message(self.ellipse.pure_slip, Fz)

    def evaluate(self, lam, alpha, v, Fz):
        import numpy as np

        forces = self.ellipse.evaluate(lam, alpha, v, Fz)
        zero = np.zeros_like(forces.Fx)
        parts = dict.fromkeys(CombinedSlipResult._fields, zero)
        return CombinedSlipResult(**{**parts, "Fx": forces.Fx, "Fy": forces.Fy})


class TireCoSimulation:
    """The tire's values, lag state and step, as both FMUs expose them.

    Parameters
    ----------
    log : callable(status, message)
        Receives every message; status is "warning", "discard" (Model Exchange) or "error".
    resources : path, optional
        Folder that relative ``tir_file`` names resolve in.
    """

    def __init__(self, log, resources=None):
        self.log = log
        self.resources = resources
        self.reset()

    def reset(self):
        """Back to the start values, before initialisation."""
        self.values = {v.name: v.start for v in interface.VARIABLES}
        for name in OUTPUTS:
            self.values[name] = 0.0
        self.lagged = None
        self.saturated = {name: False for name in INPUT_RANGES}
        self.load_range_warned = False
        self._model = None
        self._model_key = None

    @property
    def initialized(self):
        """True once initialisation has ended."""
        return self.lagged is not None

    def _model_for_step(self):
        """The float model (:func:`build_point_model`) of the current parameters, rebuilt when they change."""
        key = CHECKED_VALUES(self.values)
        if key != self._model_key:
            self._model = build_point_model(self.values, self.resources)
            self._model_key = key
        return self._model

    def _conditioned_inputs(self):
        """Inputs with saturation applied; ValueError naming a non-finite one."""
        inputs = {}
        for name in INPUTS:
            value = float(self.values[name])
            if not math.isfinite(value):
                raise ValueError(f"input {name} = {value!r} is not finite")
            if name in INPUT_RANGES:
                low, high = INPUT_RANGES[name]
                clipped = min(max(value, low), high)
                outside = clipped != value
                if outside and not self.saturated[name]:
                    self.log(
                        WARNING,
                        f"input {name} = {value!r} outside [{low!r}, {high!r}]; saturated to {clipped!r}",
                    )
                    self.saturated[name] = True  # warned: once per input and instance
                value = clipped
            inputs[name] = value
        return inputs

    def _evaluate(self, model, lam, alpha, inputs):
        """Outputs at the given slips; ValueError, outputs untouched, if any is not finite."""
        if not self.load_range_warned:
            message = model.load_range_message(inputs["Fz"])
            if message:
                self.load_range_warned = True
                self.log(WARNING, message)
        iso = model_choice(self.values, "axes") == AXES_ISO
        result = model.evaluate(-lam if iso else lam, -alpha if iso else alpha, inputs["v"], inputs["Fz"])
        outputs = dict(zip(OUTPUTS, map(float, OUTPUT_PARTS(result))))
        if iso:
            outputs.update((name, -outputs[name]) for name in ISO_NEGATED)
        if not all(map(math.isfinite, outputs.values())):
            bad = [name for name, value in outputs.items() if not math.isfinite(value)]
            raise ValueError(f"outputs {bad} not finite at lambda={lam!r}, alpha={alpha!r}, inputs {inputs}")
        self.values.update(outputs)

    def initialize(self):
        """End of initialisation: check parameters, start the lag at the inputs, compute outputs.

        Raises ParameterError or ValueError (after logging it) if that fails.
        """
        try:
            model = self._model_for_step()
            inputs = self._conditioned_inputs()
            self._evaluate(model, inputs["lambda"], inputs["alpha"], inputs)
        except ValueError as error:
            self.log(ERROR, f"initialisation failed: {error}")
            raise
        self.lagged = (inputs["lambda"], inputs["alpha"])

    def step(self, step_size):
        """Advance by ``step_size`` with the inputs held; False, an error logged, if the step is rejected."""
        if not self.initialized:
            self.log(ERROR, "step rejected: initialisation did not complete (see the error logged then)")
            return False
        try:
            if not (math.isfinite(step_size) and step_size >= 0.0):
                raise ValueError(f"step size {step_size!r} must be finite and >= 0")
            model = self._model_for_step()
            inputs = self._conditioned_inputs()
            speed = inputs["v"]
            lagged = (
                relaxed_slip(
                    self.lagged[0], inputs["lambda"], speed, step_size, self.values["relaxation_length_x"]
                ),
                relaxed_slip(
                    self.lagged[1], inputs["alpha"], speed, step_size, self.values["relaxation_length_y"]
                ),
            )
            self._evaluate(model, *lagged, inputs)
        except ValueError as error:
            self.log(ERROR, f"step rejected: {error}")
            return False
        self.lagged = lagged
        return True

    def model_slips(self, inputs):
        """Model Exchange: the slips the model sees, the lagged ones where a relaxation length is set."""
        lengths = (self.values["relaxation_length_x"], self.values["relaxation_length_y"])
        slips = (inputs["lambda"], inputs["alpha"])
        chosen = zip(self.lagged, slips, lengths, strict=True)
        return tuple(lagged if length > 0.0 else slip for lagged, slip, length in chosen)

    def evaluate_continuous(self):
        """Model Exchange: the outputs at the current inputs and lagged slips.

        False (logged as a discard), outputs unchanged, where a step would be rejected.
        """
        if not self.initialized:
            self.log(DISCARD, "evaluation rejected: initialisation did not complete (see the error logged)")
            return False
        try:
            model = self._model_for_step()
            inputs = self._conditioned_inputs()
            self._evaluate(model, *self.model_slips(inputs), inputs)
        except ValueError as error:
            self.log(DISCARD, f"evaluation rejected: {error}")
            return False
        return True

    def derivatives(self):
        """(dλ'/dt, dα'/dt) of (11) at the current inputs, saturated, and lagged slips.

        ValueError naming an input that is not finite.
        """
        inputs = {}
        for name in ("lambda", "alpha", "v"):
            value = float(self.values[name])
            if not math.isfinite(value):
                raise ValueError(f"input {name} = {value!r} is not finite")
            low, high = INPUT_RANGES[name]
            inputs[name] = min(max(value, low), high)
        speed = inputs["v"]
        return (
            relaxation_rate(self.lagged[0], inputs["lambda"], speed, self.values["relaxation_length_x"]),
            relaxation_rate(self.lagged[1], inputs["alpha"], speed, self.values["relaxation_length_y"]),
        )

    def state(self):
        """Everything a rollback needs, as JSON-compatible data."""
        return {
            "values": dict(self.values),
            "lagged": self.lagged,
            "saturated": dict(self.saturated),
            "load_range_warned": self.load_range_warned,
        }

    def restore(self, state):
        """Return to a :meth:`state`; ValueError, and nothing changed, if it is not a valid one."""
        values, lagged, saturated, warned = checked_state(state)
        self.values = values
        self.lagged = lagged
        self.saturated = saturated
        self.load_range_warned = warned


VALUE_TYPES = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": bool, "String": str}


def checked_state(state):
    """(values, lagged, saturated, load_range_warned) of a :meth:`TireCoSimulation.state`, checked in full.

    ValueError naming the first problem: a missing or unknown entry, a value of
    the wrong type, a non-finite real, an Integer or Enumeration outside its
    rule (``tir_resource = 99``), a lagged slip that is not two finite numbers
    with |λ'| ≤ 1 and |α'| ≤ π/2.
    """
    if not isinstance(state, dict) or set(state) != {"values", "lagged", "saturated", "load_range_warned"}:
        raise ValueError("the state is not a tire state (wrong entries)")
    values = state["values"]
    if not isinstance(values, dict) or set(values) != {v.name for v in interface.VARIABLES}:
        raise ValueError("the state's values do not name exactly the FMU's variables")
    checked = {}
    for variable in interface.VARIABLES:
        value = values[variable.name]
        kind = VALUE_TYPES[variable.kind]
        if variable.kind == "Real" and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
            raise ValueError(f"state value {variable.name} = {value!r} is not of type {variable.kind}")
        if variable.kind == "Real" and not math.isfinite(value):
            raise ValueError(f"state value {variable.name} = {value!r} is not finite")
        if variable.kind in ("Integer", "Enumeration") and variable.rule is not None:
            problem = variable.rule.problem(variable.name, value)  # as the C unit's restore checks it
            if problem is not None:
                raise ValueError(f"state value {problem}")
        checked[variable.name] = value
    lagged = state["lagged"]
    if lagged is not None:
        if not isinstance(lagged, (list, tuple)) or len(lagged) != 2:
            raise ValueError(f"state lagged slips {lagged!r} are not two numbers")
        for name, value in zip(("lambda", "alpha"), lagged):
            low, high = INPUT_RANGES[name]
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
                raise ValueError(f"state lagged {name} = {value!r} is outside [{low!r}, {high!r}]")
        lagged = (float(lagged[0]), float(lagged[1]))
    saturated = state["saturated"]
    if not isinstance(saturated, dict) or set(saturated) != set(INPUT_RANGES):
        raise ValueError("the state's saturation flags do not name the saturated inputs")
    if not all(isinstance(flag, bool) for flag in saturated.values()):
        raise ValueError(f"the state's saturation flags {saturated!r} are not booleans")
    warned = state["load_range_warned"]
    if not isinstance(warned, bool):
        raise ValueError(f"the state's load-range flag {warned!r} is not a boolean")
    return checked, lagged, dict(saturated), warned
