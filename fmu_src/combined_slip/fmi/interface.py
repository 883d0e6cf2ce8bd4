"""The FMU interface, declared once.

Every FMU variable is listed here with its name, causality, variability,
type, unit, range, start value and description. The modelDescription.xml of
both FMUs, the pythonfmu slave's registrations, the native FMU's C header and
the README's interface table are all generated from :data:`VARIABLES`.
Value references are the 0-based positions in that list.

The other FMUs on the same FMI layer (the planar vehicle and its driver,
:mod:`combined_slip.vehicle.interfaces`) are :class:`Declaration` s of
:class:`Variable` s too, written out by the same :func:`model_description`.
"""

import hashlib
import math
import uuid
from dataclasses import dataclass
from xml.dom import minidom
from xml.etree import ElementTree

from .._version import __version__
from ..model.rules import NON_NEGATIVE, POSITIVE, Between, Bound, OneOf
from ..pure_slip.magic_formula_coefficients import COEFFICIENT_RULES, DEFAULT_COEFFICIENTS

MODEL_NAME = "CombinedSlipTire"
FMI_VERSION = "2.0"
DESCRIPTION = (
    "Gäfvert–Svendenius semi-empirical combined-slip tire model (Lund 2003, "
    "ISRN LUTFD2/TFRT--7606--SE): Fx, Fy and Mz from pure-slip Magic Formula curves "
    "through the brush model. Report axes (x forward, y right, z down; lambda > 0 braking) unless "
    "parameter axes = iso (ISO 8855 / TYDEX)."
)
LICENSE = "BSD-3-Clause"
VERSION = __version__

# Unit definitions: name -> (SI base-unit exponents, display units {name: factor}).
UNITS = {
    "1": ({}, {}),
    "rad": ({"rad": 1}, {"deg": 180.0 / math.pi}),
    "m": ({"m": 1}, {"mm": 1000.0}),
    "m/s": ({"m": 1, "s": -1}, {"km/h": 3.6}),
    "N": ({"kg": 1, "m": 1, "s": -2}, {"kN": 0.001}),
    "N.m": ({"kg": 1, "m": 2, "s": -2}, {}),
    "kg": ({"kg": 1}, {}),
    "kg.m2": ({"kg": 1, "m": 2}, {}),
    "rad/s": ({"rad": 1, "s": -1}, {"deg/s": 180.0 / math.pi}),
    "m/s2": ({"m": 1, "s": -2}, {}),
    "s": ({"s": 1}, {}),
    "N.m/s": ({"kg": 1, "m": 2, "s": -3}, {}),
}

# Real type definitions: name -> (quantity, unit, display unit).
REAL_TYPES = {
    "Slip": ("Slip", "1", None),
    "Ratio": ("Ratio", "1", None),
    "Angle": ("Angle", "rad", "deg"),
    "Velocity": ("Velocity", "m/s", None),
    "Force": ("Force", "N", None),
    "Torque": ("Torque", "N.m", None),
    "Length": ("Length", "m", None),
    "Coefficient": (None, "1", None),
    "Mass": ("Mass", "kg", None),
    "Inertia": ("MomentOfInertia", "kg.m2", None),
    "AngularVelocity": ("AngularVelocity", "rad/s", "deg/s"),
    "Acceleration": ("Acceleration", "m/s2", None),
    "Time": ("Time", "s", None),
    "TorqueRate": (None, "N.m/s", None),
}

# Enumeration types: name -> [(item name, value, description)].
ENUMERATIONS = {
    "AdhesionModel": [
        ("deformation", 1, "deformation-invariant pure slips, Property 5"),
        ("region", 2, "region-invariant pure slips, Property 8"),
    ],
    "SlidingModel": [
        ("deformation", 1, "deformation-invariant pure slips, Property 6 (projection friction only)"),
        ("region", 2, "region-invariant pure slips, Property 9"),
        ("velocity", 3, "slip-velocity-invariant pure slips, Property 11"),
        (
            "velocity_component",
            4,
            "slip-velocity-component-invariant pure slips, Property 13 (projection friction only)",
        ),
    ],
    "FrictionModel": [
        ("collinear", 1, "sliding force opposite to the slip velocity, (41)"),
        ("projection", 2, "slip projection, (47)"),
        ("mdr", 3, "maximum dissipation rate, (44)"),
    ],
    "DrivingCorrection": [
        ("auto", 1, "on for a pure-slip source valid for braking only, off for one with driving data"),
        ("on", 2, "driving side from the braking curve, (108)-(109)"),
        ("off", 3, "driving side from the curve as it is"),
    ],
    "CombinationModel": [
        ("semi_empirical", 1, "the report's semi-empirical model, Sections 3 and 4"),
        (
            "friction_ellipse",
            2,
            "the friction ellipse (13)-(14) on the same pure-slip curves, for comparison; "
            "it has no aligning moment or force parts, which are output as 0",
        ),
    ],
    "Axes": [
        ("report", 1, "the report's (SAE J670e): x forward, y right, z down; lambda > 0 braking"),
        (
            "iso",
            2,
            "ISO 8855 / TYDEX: x forward, y left, z up; the lambda input is kappa = -lambda (> 0 driving), "
            "alpha, Fy and Mz change sign",
        ),
    ],
}
# The CombinedSlip driving_correction of each DrivingCorrection item.
DRIVING_CORRECTIONS = {"auto": "auto", "on": True, "off": False}


@dataclass(frozen=True)
class Variable:
    """One FMU variable.

    ``kind`` is Real, Integer, Boolean, String or Enumeration; ``type`` names a
    Real type of :data:`REAL_TYPES` or an enumeration of :data:`ENUMERATIONS`.
    ``rule`` (of :mod:`combined_slip.model.rules`) is what a parameter value must
    satisfy; the FMUs' parameter checks are generated from it.
    """

    name: str
    kind: str
    causality: str
    variability: str
    description: str
    start: object = None
    type: str | None = None
    min: float | None = None
    max: float | None = None
    rule: Bound | OneOf | Between | None = None

    @property
    def unit(self):
        if self.kind != "Real":
            return None
        return REAL_TYPES[self.type][1]

    @property
    def display_unit(self):
        if self.kind != "Real":
            return None
        return REAL_TYPES[self.type][2]

    @property
    def initial(self):
        """FMI 2.0 initial attribute: outputs are calculated, parameters exact."""
        return "calculated" if self.causality == "output" else None


def _input(name, type_, start, description, **limits):
    return Variable(name, "Real", "input", "continuous", description, start, type_, **limits)


def _output(name, type_, description):
    return Variable(name, "Real", "output", "continuous", description, None, type_)


def _tunable(name, type_, start, description, rule):
    """A tunable Real parameter; its declared min or max is the closed hull of ``rule``."""
    return Variable(
        name,
        "Real",
        "parameter",
        "tunable",
        description,
        float(start),
        type_,
        rule=rule,
        **rule.declared_range,
    )


def _choice(name, description, start, enumeration):
    """A fixed Enumeration parameter, valid for the items of ``enumeration``."""
    valid = OneOf(tuple(value for _, value, _ in ENUMERATIONS[enumeration]))
    return Variable(name, "Enumeration", "parameter", "fixed", description, start, enumeration, rule=valid)


def _mf(channel, mf, quantity):
    peak = "friction coefficient" if quantity == "force" else "length, Mz/Fz"
    return [
        _tunable(
            f"B{channel}",
            "Coefficient",
            mf.B,
            f"Magic Formula stiffness factor B of {channel} (12), > 0",
            COEFFICIENT_RULES["B"],
        ),
        _tunable(
            f"C{channel}",
            "Coefficient",
            mf.C,
            f"Magic Formula shape factor C of {channel} (12), > 0",
            COEFFICIENT_RULES["C"],
        ),
        _tunable(
            f"D{channel}",
            "Coefficient" if quantity == "force" else "Length",
            mf.D,
            f"Magic Formula peak factor D of {channel} per unit load ({peak}), > 0",
            COEFFICIENT_RULES["D"],
        ),
        _tunable(
            f"E{channel}",
            "Coefficient",
            mf.E,
            f"Magic Formula curvature factor E of {channel} (12), <= 1",
            COEFFICIENT_RULES["E"],
        ),
    ]


HALF_PI = math.pi / 2.0
# The model choices: Enumeration parameters, each with an Integer mirror <name>_code.
MODEL_CHOICES = (
    ("adhesion", "AdhesionModel"),
    ("sliding", "SlidingModel"),
    ("friction", "FrictionModel"),
    ("driving_correction", "DrivingCorrection"),
    ("combination", "CombinationModel"),
)


def _numbered(name, description, count):
    """A fixed Integer parameter from 0 to ``count``, 0 by default."""
    rule = Between(0, count)
    return Variable(name, "Integer", "parameter", "fixed", description, 0, rule=rule, **rule.declared_range)


def _mirror(name, enumeration):
    """The Integer mirror ``<name>_code`` of an Enumeration parameter, for importers that ignore those."""
    values = [value for _, value, _ in ENUMERATIONS[enumeration]]
    if values != list(range(1, len(values) + 1)):
        raise ValueError(f"{enumeration}: a mirror numbers items 1 to n, not {values}")
    return _numbered(
        f"{name}_code",
        f"Integer mirror of {name} for importers that ignore Enumerations (libcosim): 0 follows {name}, "
        f"another value of {enumeration} overrides it",
        len(values),
    )


# The .tir files the FMUs ship in resources/, numbered from 1 by the tir_resource parameter.
TIR_RESOURCES = (
    "PacejkaBook_Defaults_mf61.tir",
    "mf_185_80R14.tir",
    "sedan_245_40R18_pac2002.tir",
    "truck_335_65R22_5_G275MSA_95psi.tir",
)

VARIABLES = [
    _input(
        "lambda",
        "Slip",
        0.0,
        "Longitudinal slip (vx - Omega*Re)/vx, > 0 braking, 1 locked wheel (axes = iso: kappa = -lambda); "
        "saturated to [-1, 1]",
        min=-1.0,
        max=1.0,
    ),
    _input(
        "alpha",
        "Angle",
        0.0,
        "Slip angle, tan(alpha) = vy/vx, > 0 when the wheel moves to its right (axes = iso: to its left); "
        "saturated to [-pi/2, pi/2]",
        min=-HALF_PI,
        max=HALF_PI,
    ),
    _input("v", "Velocity", 0.0, "Wheel-centre speed, >= 0; negative values are saturated to 0", min=0.0),
    _input(
        "Fz", "Force", 0.0, "Normal load; Fz <= 0 is a wheel off the ground and gives zero forces", min=0.0
    ),
    _output("Fx", "Force", "Longitudinal force, opposite in sign to lambda"),
    _output("Fy", "Force", "Lateral force, opposite in sign to alpha"),
    _output("Mz", "Torque", "Aligning moment Mz' + Mz'', with the sign of alpha at small slip"),
    _output("Fx_adhesion", "Force", "Adhesive part of Fx, Property 5 or 8"),
    _output("Fx_sliding", "Force", "Sliding part of Fx, Property 6, 9, 11 or 13"),
    _output("Fy_adhesion", "Force", "Adhesive part of Fy, Property 5 or 8"),
    _output("Fy_sliding", "Force", "Sliding part of Fy, Property 6, 9, 11 or 13"),
    _output("Mz_lateral", "Torque", "Mz' from the lateral force distribution, Property 14"),
    _output("Mz_deformation", "Torque", "Mz'' from the tread deformation, (61)-(62)"),
    _output("psi", "Ratio", "Normalised slip psi (33), saturated at 1 (full sliding)"),
    _tunable(
        "rho_x",
        "Ratio",
        1.0,
        "Ratio of adhesive to sliding friction, longitudinal, > 0 (Section 4.1)",
        POSITIVE,
    ),
    _tunable(
        "rho_y", "Ratio", 1.0, "Ratio of adhesive to sliding friction, lateral, > 0 (Section 4.1)", POSITIVE
    ),
    *_mf("x", DEFAULT_COEFFICIENTS["x"], "force"),
    *_mf("y", DEFAULT_COEFFICIENTS["y"], "force"),
    *_mf("z", DEFAULT_COEFFICIENTS["z"], "moment"),
    _tunable(
        "v0",
        "Velocity",
        0.0,
        "Speed at which the pure-slip curves hold (Section 5.3); 0 takes the tir_file's LONGVL, or 10 m/s "
        "for the constant coefficients",
        NON_NEGATIVE,
    ),
    _tunable(
        "limit_slip_x", "Slip", 0.0, "Longitudinal limit slip sigma_x0; 0 derives it by (94a)", NON_NEGATIVE
    ),
    _tunable(
        "limit_slip_y",
        "Slip",
        0.0,
        "Lateral limit slip sigma_y0; 0 derives it by (94b), or (105) with carcass_compensation",
        NON_NEGATIVE,
    ),
    _tunable(
        "relaxation_length_x",
        "Length",
        0.0,
        "Longitudinal relaxation length of the slip lag (11); 0 is steady state",
        NON_NEGATIVE,
    ),
    _tunable(
        "relaxation_length_y",
        "Length",
        0.0,
        "Lateral relaxation length of the slip lag (11); 0 is steady state",
        NON_NEGATIVE,
    ),
    _choice("adhesion", "Equivalent pure slip of the adhesion forces", 1, "AdhesionModel"),
    _choice("sliding", "Equivalent pure slip of the sliding forces", 3, "SlidingModel"),
    _choice("friction", "Sliding-friction direction (48)-(50)", 1, "FrictionModel"),
    _choice(
        "driving_correction",
        "Build the driving side from the braking curve, Section 4.4: auto applies it to the constant "
        "coefficients (valid for braking only) and not to a tir_file (its own driving data)",
        1,
        "DrivingCorrection",
    ),
    Variable(
        "carcass_compensation",
        "Boolean",
        "parameter",
        "fixed",
        "Flexible-carcass limit slip (105) instead of (94b)",
        False,
    ),
    Variable(
        "tir_file",
        "String",
        "parameter",
        "fixed",
        "Pure-slip curves from this .tir file (MF 5.2/PAC2002 or MF 6.1) instead of the constant "
        "Magic Formula coefficients, which are then ignored; a relative name resolves in the FMU's "
        "resources, an absolute path or file:// URI is used as given; empty uses the coefficients",
        "",
    ),
    _choice(
        "combination",
        "How the pure-slip curves combine: the report's model or the friction ellipse",
        1,
        "CombinationModel",
    ),
    *(_mirror(name, enumeration) for name, enumeration in MODEL_CHOICES),
    _numbered(
        "tir_resource",
        "A shipped .tir file by number, for importers that cannot set Strings (fmpy's SSP master): 0 none, "
        + ", ".join(f"{number} {name}" for number, name in enumerate(TIR_RESOURCES, start=1))
        + "; setting both tir_resource and tir_file is an error",
        len(TIR_RESOURCES),
    ),
    # Appended last, so that the value references above stay.
    _choice("axes", "Axes of the slip inputs and of the outputs; iso reads lambda as kappa", 1, "Axes"),
    _mirror("axes", "Axes"),
]

BY_NAME = {variable.name: variable for variable in VARIABLES}
VALUE_REFERENCE = {variable.name: index for index, variable in enumerate(VARIABLES)}

# FMI 3.0 declares what FMI 2.0 co-simulation leaves implicit: the independent
# variable and, for Model Exchange, the lagged slips of (11) as continuous
# states with their derivatives. Their value references follow VARIABLES, so
# every variable above has the same value reference in all FMUs.
FMI3_VERSION = "3.0"
MODEL_EXCHANGE_UNITS = {
    "1/s": ({"s": -1}, {}),
    "rad/s": ({"rad": 1, "s": -1}, {"deg/s": 180.0 / math.pi}),
    "s": ({"s": 1}, {}),
}
MODEL_EXCHANGE_TYPES = {
    "SlipRate": ("SlipRate", "1/s", None),
    "AngularVelocity": ("AngularVelocity", "rad/s", "deg/s"),
    "Time": ("Time", "s", None),
}
CONTINUOUS_STATES = [
    Variable(
        "lambda_relaxed",
        "Real",
        "local",
        "continuous",
        "Lagged longitudinal slip lambda' of the relaxation (11), the slip the model sees when "
        "relaxation_length_x > 0; started at lambda when initialisation ends",
        None,
        "Slip",
    ),
    Variable(
        "alpha_relaxed",
        "Real",
        "local",
        "continuous",
        "Lagged slip angle alpha' of the relaxation (11), the angle the model sees when "
        "relaxation_length_y > 0; started at alpha when initialisation ends",
        None,
        "Angle",
    ),
]
STATE_DERIVATIVES = [
    Variable(
        "der(lambda_relaxed)",
        "Real",
        "local",
        "continuous",
        "v (lambda - lambda')/relaxation_length_x by (11); 0 when relaxation_length_x = 0",
        None,
        "SlipRate",
    ),
    Variable(
        "der(alpha_relaxed)",
        "Real",
        "local",
        "continuous",
        "v (alpha - alpha')/relaxation_length_y by (11); 0 when relaxation_length_y = 0",
        None,
        "AngularVelocity",
    ),
]
TIME = Variable("time", "Real", "independent", "continuous", "Simulation time", None, "Time")
FMI3_VARIABLES = VARIABLES + CONTINUOUS_STATES + STATE_DERIVATIVES + [TIME]
FMI3_VALUE_REFERENCE = {variable.name: index for index, variable in enumerate(FMI3_VARIABLES)}


@dataclass(frozen=True)
class Declaration:
    """One FMU's interface: its model name, description and variables (value reference = position).

    Units and types come from :data:`UNITS` and :data:`REAL_TYPES`; an FMU's
    modelDescription lists those its variables use. ``feedthrough`` maps each
    output to the inputs its value depends on directly in co-simulation (an
    output set only in doStep depends on none), ``initial_dependencies`` each
    output to the inputs and parameters it depends on when initialisation
    ends; without them the description declares no dependencies, which means
    every output depends on every input.
    """

    model_name: str
    description: str
    variables: tuple
    enumerations: dict
    feedthrough: dict | None = None
    initial_dependencies: dict | None = None

    def __post_init__(self):
        names = [variable.name for variable in self.variables]
        if len(set(names)) != len(names):
            raise ValueError(f"{self.model_name}: duplicate variable names")

    @property
    def by_name(self):
        return {variable.name: variable for variable in self.variables}

    @property
    def value_reference(self):
        return {variable.name: index for index, variable in enumerate(self.variables)}

    def real_types(self):
        """The REAL_TYPES entries the variables use, in REAL_TYPES order."""
        used = {variable.type for variable in self.variables if variable.kind == "Real"}
        return {name: value for name, value in REAL_TYPES.items() if name in used}

    def units(self):
        """The UNITS entries the used types name, in UNITS order."""
        used = {unit for _, unit, _ in self.real_types().values()}
        return {name: value for name, value in UNITS.items() if name in used}


# In co-simulation the tire's outputs are computed in doStep only, from the inputs set before it; in Model
# Exchange they follow the inputs and states at once (continuous_dependencies).
TIRE = Declaration(
    MODEL_NAME,
    DESCRIPTION,
    tuple(VARIABLES),
    ENUMERATIONS,
    feedthrough={v.name: () for v in VARIABLES if v.causality == "output"},
)
# The modelName a tool's library browser lists, by modelIdentifier: the three tire FMUs share one
# interface, so each names its implementation (the identifier, which names the binary, stays).
TIRE_MODEL_NAMES = {
    MODEL_NAME: f"{MODEL_NAME} (Python, pythonfmu)",
    f"{MODEL_NAME}Native": f"{MODEL_NAME}Native (C, FMI 2.0)",
    f"{MODEL_NAME}Native3": f"{MODEL_NAME}Native3 (C, FMI 3.0)",
}


def model_name(model_identifier, declaration=TIRE):
    """The modelName attribute of the FMU ``model_identifier``: :data:`TIRE_MODEL_NAMES` for a tire FMU,
    else the declaration's name."""
    if declaration is TIRE:
        return TIRE_MODEL_NAMES.get(model_identifier, declaration.model_name)
    return declaration.model_name


def enumeration_value(enumeration, item):
    """The integer of an enumeration item, e.g. ("SlidingModel", "velocity") -> 3."""
    for name, value, _ in ENUMERATIONS[enumeration]:
        if name == item:
            return value
    raise KeyError(f"{enumeration} has no item {item!r}")


def enumeration_item(enumeration, value):
    """The item name of an enumeration integer; KeyError if there is none."""
    for name, number, _ in ENUMERATIONS[enumeration]:
        if number == value:
            return name
    raise KeyError(f"{enumeration} has no value {value!r}")


def _format(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def interface_digest(declaration=TIRE):
    """A hash of the declared interface, the seed of each FMU's GUID."""
    text = repr(
        (
            list(declaration.variables),
            declaration.units(),
            declaration.real_types(),
            declaration.enumerations,
            declaration.model_name,
            VERSION,
        )
    )
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def guid(model_identifier, declaration=TIRE):
    """A GUID fixed by the interface and the model identifier."""
    digest = interface_digest(declaration)
    return "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"{model_identifier}:{digest}")) + "}"


# Model Exchange: nominal values of the continuous states, the typical slip and slip angle (rad).
STATE_NOMINALS = {"lambda_relaxed": 0.1, "alpha_relaxed": 0.1}


def continuous_dependencies(variable):
    """Names of the inputs and states a tire output or state derivative depends on in continuous time.

    Outputs depend on every input (v and Fz directly, lambda and alpha
    through the model when a relaxation length is 0) and on both lagged
    slips; the lag (11) of one slip on that slip, its input and the speed.
    """
    if variable in STATE_DERIVATIVES:
        state = CONTINUOUS_STATES[STATE_DERIVATIVES.index(variable)].name
        return [state.removesuffix("_relaxed"), "v", state]
    return [v.name for v in VARIABLES if v.causality == "input"] + [v.name for v in CONTINUOUS_STATES]


def model_description(
    model_identifier,
    generation_tool,
    needs_execution_tool,
    source_files=(),
    declaration=TIRE,
    model_exchange=False,
):
    """The modelDescription.xml text for one FMU built from a :class:`Declaration`, by default the tire's.

    The pythonfmu and the native tire FMU differ only in ``model_identifier``
    (and with it the GUID), ``generation_tool``, ``needs_execution_tool`` (the
    pythonfmu binary needs a Python), the C ``source_files`` the native FMU
    ships, and ``model_exchange``: the native tire FMU's Model Exchange
    interface (pythonfmu is co-simulation only), with the lagged slips of (11)
    as continuous states, their derivatives and units, and the ModelStructure
    that lists them, value references as in FMI 3.0.
    """
    root = ElementTree.Element(
        "fmiModelDescription",
        {
            "fmiVersion": FMI_VERSION,
            "modelName": model_name(model_identifier, declaration),
            "guid": guid(model_identifier, declaration),
            "description": declaration.description,
            "version": VERSION,
            "license": LICENSE,
            "generationTool": generation_tool,
            "variableNamingConvention": "flat",
            "numberOfEventIndicators": "0",
        },
    )
    capabilities = {
        "canBeInstantiatedOnlyOncePerProcess": "false",
        "canNotUseMemoryManagementFunctions": "true",
        "canGetAndSetFMUstate": "true",
        "canSerializeFMUstate": "true",
        "providesDirectionalDerivative": "false",
    }
    interfaces = []
    if model_exchange:
        exchange = {"modelIdentifier": model_identifier, "needsExecutionTool": _format(needs_execution_tool)}
        exchange["completedIntegratorStepNotNeeded"] = "true"
        interfaces.append(ElementTree.SubElement(root, "ModelExchange", {**exchange, **capabilities}))
    cosim = ElementTree.SubElement(
        root,
        "CoSimulation",
        {
            "modelIdentifier": model_identifier,
            "needsExecutionTool": _format(needs_execution_tool),
            "canHandleVariableCommunicationStepSize": "true",
            "canInterpolateInputs": "false",
            **capabilities,
        },
    )
    interfaces.append(cosim)
    for element in interfaces if source_files else ():
        files = ElementTree.SubElement(element, "SourceFiles")
        for name in source_files:
            ElementTree.SubElement(files, "File", {"name": name})

    exchange_only = CONTINUOUS_STATES + STATE_DERIVATIVES if model_exchange else []
    rates = ("1/s", "rad/s") if model_exchange else ()
    rate_types = ("SlipRate", "AngularVelocity") if model_exchange else ()
    _unit_definitions(root, {**declaration.units(), **{name: MODEL_EXCHANGE_UNITS[name] for name in rates}})
    types = ElementTree.SubElement(root, "TypeDefinitions")
    real_types = {**declaration.real_types(), **{name: MODEL_EXCHANGE_TYPES[name] for name in rate_types}}
    for name, (quantity, unit, display) in real_types.items():
        simple = ElementTree.SubElement(types, "SimpleType", {"name": name})
        ElementTree.SubElement(simple, "Real", _real_type_attributes(quantity, unit, display))
    for name, items in declaration.enumerations.items():
        simple = ElementTree.SubElement(types, "SimpleType", {"name": name})
        _enumeration_items(ElementTree.SubElement(simple, "Enumeration"), items)
    _log_categories_and_experiment(root)

    variables = ElementTree.SubElement(root, "ModelVariables")
    references = {v.name: k for k, v in enumerate(declaration.variables)}
    references.update({v.name: FMI3_VALUE_REFERENCE[v.name] for v in exchange_only})
    for variable in [*declaration.variables, *exchange_only]:
        reference = references[variable.name]
        attributes = {
            "name": variable.name,
            "valueReference": str(reference),
            "description": variable.description,
            "causality": variable.causality,
            "variability": variable.variability,
        }
        if variable.initial or variable.causality == "local":
            attributes["initial"] = variable.initial or "calculated"
        scalar = ElementTree.SubElement(variables, "ScalarVariable", attributes)
        typed = {}
        if variable.type:
            typed["declaredType"] = variable.type
        if variable.min is not None:
            typed["min"] = _limit_text(variable, variable.min)
        if variable.max is not None:
            typed["max"] = _limit_text(variable, variable.max)
        if variable in exchange_only and variable.name in STATE_NOMINALS:
            typed["nominal"] = repr(STATE_NOMINALS[variable.name])
        if variable.start is not None:
            typed["start"] = _format(variable.start)
        if variable in STATE_DERIVATIVES:  # the 1-based index of the state's ScalarVariable
            state = CONTINUOUS_STATES[STATE_DERIVATIVES.index(variable)]
            typed["derivative"] = str(references[state.name] + 1)
        ElementTree.SubElement(scalar, variable.kind, typed)

    # Without a dependencies attribute an unknown depends on every known: in co-simulation the outputs,
    # and always the initial unknowns (they depend on parameters too).
    structure = ElementTree.SubElement(root, "ModelStructure")
    outputs = ElementTree.SubElement(structure, "Outputs")
    derivatives = ElementTree.SubElement(structure, "Derivatives") if model_exchange else None
    initial_unknowns = ElementTree.SubElement(structure, "InitialUnknowns")
    for variable in [*declaration.variables, *exchange_only]:
        index = {"index": str(references[variable.name] + 1)}
        initial = {"index": index["index"]}
        if model_exchange:
            index = {**index, "dependencies": _indices(references, continuous_dependencies(variable))}
        elif declaration.feedthrough is not None and variable.causality == "output":
            index = {**index, "dependencies": _indices(references, declaration.feedthrough[variable.name])}
        if declaration.initial_dependencies is not None and variable.causality == "output":
            initial["dependencies"] = _indices(references, declaration.initial_dependencies[variable.name])
        if variable.causality == "output":
            ElementTree.SubElement(outputs, "Unknown", index)
        if variable in STATE_DERIVATIVES:
            ElementTree.SubElement(derivatives, "Unknown", index)
        if variable.causality in ("output", "local"):
            ElementTree.SubElement(initial_unknowns, "Unknown", initial)

    return _pretty(root)


def _indices(references, names):
    """The dependencies attribute: the sorted 1-based indices of the variables ``names``."""
    return " ".join(map(str, sorted(references[name] + 1 for name in names)))


def _limit_text(variable, limit):
    """A min or max attribute: a float's repr for a Real, an integer for an Integer."""
    return repr(float(limit)) if variable.kind == "Real" else str(int(limit))


def _unit_definitions(root, units):
    element = ElementTree.SubElement(root, "UnitDefinitions")
    for name, (exponents, display_units) in units.items():
        unit = ElementTree.SubElement(element, "Unit", {"name": name})
        ElementTree.SubElement(unit, "BaseUnit", {key: str(value) for key, value in exponents.items()})
        for display, factor in display_units.items():
            ElementTree.SubElement(unit, "DisplayUnit", {"name": display, "factor": repr(factor)})


def _real_type_attributes(quantity, unit, display):
    attributes = {"unit": unit}
    if quantity:
        attributes["quantity"] = quantity
    if display:
        attributes["displayUnit"] = display
    return attributes


def _enumeration_items(parent, items):
    for item, value, description in items:
        attributes = {"name": item, "value": str(value), "description": description}
        ElementTree.SubElement(parent, "Item", attributes)


def _log_categories_and_experiment(root):
    categories = ElementTree.SubElement(root, "LogCategories")
    for name, description in LOG_CATEGORIES.items():
        ElementTree.SubElement(categories, "Category", {"name": name, "description": description})
    experiment = {"startTime": "0.0", "stopTime": "1.0", "stepSize": "0.001"}
    ElementTree.SubElement(root, "DefaultExperiment", experiment)


def _pretty(root):
    text = ElementTree.tostring(root, encoding="unicode")
    return minidom.parseString(text).toprettyxml(indent="  ", encoding="UTF-8").decode("utf-8")


def instantiation_token(model_identifier):
    """The FMI 3.0 instantiationToken: a GUID fixed by the FMI 3.0 interface and the model identifier."""
    text = repr((interface_digest(), CONTINUOUS_STATES, STATE_DERIVATIVES, TIME, MODEL_EXCHANGE_TYPES))
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    return "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"{model_identifier}:fmi3:{digest}")) + "}"


FMI3_ELEMENT = {
    "Real": "Float64",
    "Integer": "Int32",
    "Enumeration": "Enumeration",
    "Boolean": "Boolean",
    "String": "String",
}


def _fmi3_variable(parent, reference, variable):
    """One FMI 3.0 variable element: Float64, Int32, Enumeration, Boolean or String."""
    attributes = {
        "name": variable.name,
        "valueReference": str(reference),
        "description": variable.description,
        "causality": variable.causality,
        "variability": variable.variability,
    }
    if variable.causality == "output" or variable.causality == "local":
        attributes["initial"] = "calculated"
    if variable.type:
        attributes["declaredType"] = variable.type
    if variable.min is not None:
        attributes["min"] = _limit_text(variable, variable.min)
    if variable.max is not None:
        attributes["max"] = _limit_text(variable, variable.max)
    if variable in STATE_DERIVATIVES:
        state = CONTINUOUS_STATES[STATE_DERIVATIVES.index(variable)]
        attributes["derivative"] = str(FMI3_VALUE_REFERENCE[state.name])
    if variable.start is not None and variable.kind != "String":
        attributes["start"] = _format(variable.start)
    element = ElementTree.SubElement(parent, FMI3_ELEMENT[variable.kind], attributes)
    if variable.kind == "String":
        ElementTree.SubElement(element, "Start", {"value": variable.start})


def model_description_3(model_identifier, generation_tool):
    """The FMI 3.0 modelDescription.xml text of the native FMU, Model Exchange and co-simulation.

    The same variables, units, types and log categories as
    :func:`model_description`, in FMI 3.0's form, with the continuous states
    of Model Exchange and the independent variable ``time`` added.
    """
    root = ElementTree.Element(
        "fmiModelDescription",
        {
            "fmiVersion": FMI3_VERSION,
            "modelName": model_name(model_identifier),
            "instantiationToken": instantiation_token(model_identifier),
            "description": DESCRIPTION,
            "version": VERSION,
            "license": LICENSE,
            "generationTool": generation_tool,
            "variableNamingConvention": "flat",
        },
    )
    shared = {
        "modelIdentifier": model_identifier,
        "needsExecutionTool": "false",
        "canBeInstantiatedOnlyOncePerProcess": "false",
        "canGetAndSetFMUState": "true",
        "canSerializeFMUState": "true",
        "providesDirectionalDerivatives": "false",
        "providesAdjointDerivatives": "false",
    }
    ElementTree.SubElement(root, "ModelExchange", dict(shared, needsCompletedIntegratorStep="false"))
    ElementTree.SubElement(
        root,
        "CoSimulation",
        dict(
            shared,
            canHandleVariableCommunicationStepSize="true",
            maxOutputDerivativeOrder="0",
            providesIntermediateUpdate="false",
            mightReturnEarlyFromDoStep="false",
            canReturnEarlyAfterIntermediateUpdate="false",
            hasEventMode="false",
        ),
    )
    _unit_definitions(root, TIRE.units() | MODEL_EXCHANGE_UNITS)
    types = ElementTree.SubElement(root, "TypeDefinitions")
    for name, (quantity, unit, display) in (TIRE.real_types() | MODEL_EXCHANGE_TYPES).items():
        attributes = {"name": name, **_real_type_attributes(quantity, unit, display)}
        ElementTree.SubElement(types, "Float64Type", attributes)
    for name, items in ENUMERATIONS.items():
        _enumeration_items(ElementTree.SubElement(types, "EnumerationType", {"name": name}), items)
    _log_categories_and_experiment(root)

    variables = ElementTree.SubElement(root, "ModelVariables")
    _fmi3_variable(variables, FMI3_VALUE_REFERENCE[TIME.name], TIME)
    for reference, variable in enumerate(FMI3_VARIABLES[:-1]):
        _fmi3_variable(variables, reference, variable)

    structure = ElementTree.SubElement(root, "ModelStructure")
    outputs = [FMI3_VALUE_REFERENCE[v.name] for v in VARIABLES if v.causality == "output"]
    states = [FMI3_VALUE_REFERENCE[v.name] for v in CONTINUOUS_STATES]
    derivatives = [FMI3_VALUE_REFERENCE[v.name] for v in STATE_DERIVATIVES]
    by_reference = {FMI3_VALUE_REFERENCE[v.name]: v for v in FMI3_VARIABLES}
    for element, references in (("Output", outputs), ("ContinuousStateDerivative", derivatives)):
        for reference in references:
            known = sorted(
                FMI3_VALUE_REFERENCE[name] for name in continuous_dependencies(by_reference[reference])
            )
            attributes = {"valueReference": str(reference), "dependencies": " ".join(map(str, known))}
            ElementTree.SubElement(structure, element, attributes)
    for reference in outputs + states + derivatives:
        ElementTree.SubElement(structure, "InitialUnknown", {"valueReference": str(reference)})
    return _pretty(root)


TERMINAL_INPUTS = ("lambda", "alpha", "v", "Fz")
TERMINAL_OUTPUTS = ("Fx", "Fy", "Mz")


def terminals_and_icons():
    """terminalsAndIcons.xml: the slip inputs and force outputs as one tire terminal (a signal bus)."""
    root = ElementTree.Element("fmiTerminalsAndIcons", {"fmiVersion": FMI3_VERSION})
    terminals = ElementTree.SubElement(root, "Terminals")
    terminal = ElementTree.SubElement(
        terminals,
        "Terminal",
        {
            "name": "tire",
            "matchingRule": "bus",
            "description": "Slips, speed and load in; forces and aligning moment out (report axes)",
        },
    )
    for name in TERMINAL_INPUTS + TERMINAL_OUTPUTS:
        ElementTree.SubElement(
            terminal,
            "TerminalMemberVariable",
            {"variableName": name, "memberName": name, "variableKind": "signal"},
        )
    return _pretty(root)


# Log categories, shared by all FMUs.
LOG_CATEGORIES = {
    "logStatusWarning": "Saturated inputs and other fmi2Warning messages",
    "logStatusDiscard": "Rejected Model Exchange evaluations and status queries without an answer (Discard)",
    "logStatusError": "Rejected steps, invalid inputs, parameters, states and calls (fmi2Error)",
    "logStatusFatal": "Unrecoverable failures (fmi2Fatal)",
    "logAll": "All messages",
}


def interface_table(declaration=TIRE):
    """The README's Markdown table of the FMU variables."""
    rows = [
        "| name | causality | variability | type | unit | range | start | description |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for variable in declaration.variables:
        unit = variable.unit or ""
        if variable.display_unit:
            unit += f" (display {variable.display_unit})"
        low = "" if variable.min is None else f"{variable.min:g}"
        high = "" if variable.max is None else f"{variable.max:g}"
        span = f"[{low}, {high}]" if (low or high) else ""
        kind = variable.type if variable.kind == "Enumeration" else variable.kind
        start = "" if variable.start is None else _format(variable.start)
        if variable.kind == "Enumeration":
            start = f"{start} ({enumeration_item(variable.type, variable.start)})"
        rows.append(
            f"| `{variable.name}` | {variable.causality} | {variable.variability} | {kind} | {unit} "
            f"| {span} | {start} | {variable.description} |"
        )
    return "\n".join(rows)


def enumeration_table():
    """Markdown list of the enumeration values."""
    lines = []
    for name, items in ENUMERATIONS.items():
        values = ", ".join(f"{value} = `{item}` ({description})" for item, value, description in items)
        lines.append(f"- `{name}`: {values}")
    return "\n".join(lines)
