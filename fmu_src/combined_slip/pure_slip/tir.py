"""Magic Formula tyre property files (.tir) as a pure-slip source.

Two parts: :func:`read_tir`, a reader for the ADAMS/TYDEX property-file
format, and :class:`TirTire`, the pure-slip curves of an MF 5.2 (PAC2002,
MF-Tyre 5.x) or MF 6.1/6.2 file behind the
:class:`~combined_slip.pure_slip.PureSlipModel` protocol. The native FMU has
the same reader and curves in C (``fmu_src/native/tir.c``), written with the
same formulas in the same order, and the same error messages.

The file format
---------------
``[SECTION]`` headers, ``KEY = value`` lines, ``$`` and ``!`` comments
(whole-line and trailing), quoted strings ``'...'`` or ``"..."``, numbers
with an optional exponent (``1.75e+005``, ``9.9376e-006``; a Fortran ``D``
exponent is accepted). Sections whose first line is a ``{column names}``
header or a row of numbers, like ``[SHAPE]``, are tables, kept as
:class:`TirTable` (not unit-converted). Section and key names are case
insensitive and stored upper case; a repeated key overrides the earlier one.

Failures raise :class:`TirError` (a ``ValueError``) worded
``"<file>: line <n>: <key>: <what>"``: a line without ``=`` in a key
section, a value that is not a number where a number is needed (``inf`` and
``nan`` are not numbers), a missing or unterminated value, a required
coefficient or section that is missing (a truncated file), a section header
with nothing after it at the end of the file, an unknown unit, and
coefficients out of range (FNOMIN, LFZO, UNLOADED_RADIUS and LONGVL must be
> 0; PKY2 and LMUY nonzero). A line is at most :data:`MAX_LINE_LENGTH`
characters. An unknown ``FITTYP`` or ``PROPERTY_FILE_FORMAT`` only warns
(:class:`TirWarning`) and the file is loaded as MF 6.1 if its lateral
coefficients include PKY4, else as MF 5.2.

Units
-----
``[UNITS]`` (LENGTH, FORCE, ANGLE, MASS, TIME; SI when absent) is honoured
for the keys whose dimension is known (:data:`DIMENSIONS`: FNOMIN is a
force, VERTICAL_STIFFNESS a force per length, UNLOADED_RADIUS a length,
LONGVL a speed, ALPMIN an angle, ...); their values are stored in SI. The
Magic Formula coefficients (P*, Q*, R*, S*, L*) are dimensionless by the
MF's own normalisation (forces by Fz, lengths by R0, angles in rad) and are
never converted. Unit names are those of ADAMS and their abbreviations
(``'mm'``, ``'millimeter'``, ``'kN'``, ``'deg'``, ``'degree'``, ``'gram'``,
``'lbf'``, ``'pound_force'``, ``'inch'``, ...), see :data:`UNITS`.

Sign convention
---------------
A .tir file describes the tyre in ISO 8855/TYDEX axes. :class:`TirTire`
converts once, at its interface, with the map of
:mod:`combined_slip.conventions`: the report's slips go in through
``to_iso`` (κ = −λ, α_ISO = −α) and the ISO forces come out through
``from_iso`` (Fx unchanged, Fy = −Fy_ISO, Mz = −Mz_ISO). Everything
between is the Magic Formula exactly as Pacejka writes it in ISO axes. So
in report axes braking (λ > 0) gives Fx < 0, α > 0 gives Fy < 0 and
Mz > 0 at small α. The stiffnesses are the slopes in report axes,
Cλ = −∂F0x/∂λ = ∂Fx/∂κ, Cα = −∂F0y/∂α = −∂Fy_ISO/∂α_ISO and
Cz = ∂M0z/∂α = ∂Mz_ISO/∂α_ISO, all > 0 for a normal tyre.

Equations
---------
Pacejka, *Tire and Vehicle Dynamics*, 2nd ed. (2006), Section 4.3.2, the MF
5.2 set; MF 6.1 after the 3rd ed. (2012, with Besselink) and Besselink,
Schmeitz and Pacejka (2010). Evaluated at zero camber (γ = 0), nominal
inflation pressure (dpi = 0), free rolling speed effects off (λμV = 0) and
steady state (cos'α = cos α), so that all ζ factors are 1:

* load: Fz0' = LFZO·FNOMIN, dfz = (Fz − Fz0')/Fz0', (4.E1), (4.E2a);
  Fz < 0 is treated as Fz = 0 (the wheel is off the ground: no force);
* slip: κ, and α* = tan α_ISO, (4.E3);
* Fx0, (4.E9)-(4.E18): Kx = Fz(PKX1 + PKX2 dfz)exp(PKX3 dfz)·LKX,
  Dx = (PDX1 + PDX2 dfz)·LMUX·Fz, Ex ≤ 1 with the PEX4 sgn(κx) term;
* Fy0, (4.E19)-(4.E30): Ky = PKY1·Fz0'·sin(p·arctan(Fz/(PKY2·Fz0')))·LKY
  with p = 2 in MF 5.2 and p = PKY4 in MF 6.1, Ey ≤ 1 with PEY3 sgn(αy);
* Mz0 = −t·Fy0 + Mzr, (4.E31)-(4.E49), with the pneumatic trail
  t = Dt cos[Ct arctan(Bt αt − Et(Bt αt − arctan Bt αt))] cos α,
  Bt = (QBZ1 + QBZ2 dfz + QBZ3 dfz²)·LKY/LMUY, Ct = QCZ1,
  Dt = Fz(QDZ1 + QDZ2 dfz)(R0/Fz0')·LTR, αt = α* + SHt,
  SHt = QHZ1 + QHZ2 dfz, Et ≤ 1 with its QEZ4 arctan(Bt Ct αt) term,
  and the residual torque
  Mzr = Dr cos[arctan(Br αr)] cos α, Br = QBZ9·LKY/LMUY + QBZ10·By·Cy,
  Dr = Fz(QDZ6 + QDZ7 dfz)·LRES·R0·LMUY, αr = α* + SHf, SHf = SHy + SVy/Ky.

MF-Tyre 5.x files (PROPERTY_FILE_FORMAT 'MF_05', FITTYP 5) are evaluated
with the MF 5.2 equations above. Some of them, like the truck file shipped
here, give PDY1 < 0 (and so Dy < 0); the lateral curve is the same either
way because By = Ky/(Cy·Dy) changes sign with Dy, and the peaks use |Dy|.
Its Cy = 0.548 < 1, so its lateral peak is |Dy|·sin(Cy·π/2), see
:meth:`TirTire.peaks`.

Scaling factors used: LFZO, LCX, LMUX, LEX, LKX, LHX, LVX, LCY, LMUY, LEY,
LKY, LHY, LVY, LTR, LRES (absent ones are 1). The camber and pressure
factors (LGAX, LGAY, LGAZ, LKYC, LKZC and the PPX/PPY/PPZ terms) have no
effect at γ = 0 and dpi = 0. The vertical shifts take the friction scaling
as λ'μ: MF 5.2 as in the PAC2002 documentation, λ'μ = λμ; MF 6.1 the
degressive λ'μ = Aμλμ/(1 + (Aμ − 1)λμ) with Aμ = 10, (4.E8). Both are equal
for λμ = 1. The divisions of the MF carry its small ε: B = K/(C·D ± ε) and
SHf's SVy/(Ky ± ε), with ε = :data:`EPSILON` N taking the sign of the
denominator, so that a negative peak factor (PDY1 < 0, as in some MF-Tyre
5.0 files) is handled and Fz → 0 gives zero force, never NaN.

Shifts
------
With ``shifts=True`` (default) the curves reproduce the file, with their
horizontal and vertical shifts: SHx, SVx, SHy, SVy (ply-steer, conicity),
the trail shift SHt and the residual torque Mzr (with its shift SHf). Then
F0x(0), F0y(0) and M0z(0) need not be zero; :meth:`TirTire.offsets` gives
them. ``shifts=False`` sets SHx = SVx = SHy = SVy = SHt = 0 and Mzr = 0, and
nothing else: the curves then pass through the origin as the report
assumes. They stay slightly asymmetric where the file's curvature factors
depend on the sign of the slip (PEX4, PEY3, QEZ4), which are shape, not
shift, terms.

The combined model and nonzero offsets
--------------------------------------
:class:`~combined_slip.CombinedSlip` calls ``offsets`` and applies the
semi-empirical construction to the curves less their zero-slip values,
adding each offset back weighted by the adhesive fraction in the other
direction; see "Curves that do not pass through the origin" in
:mod:`combined_slip.combined`. Pure slip is reproduced exactly either way.
"""

import math
import os
import re
import warnings
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from ..conventions import from_iso, to_iso

__all__ = [
    "TirError",
    "TirWarning",
    "TirEntry",
    "TirTable",
    "TirFile",
    "TirTire",
    "read_tir",
    "MF52",
    "MF61",
]

MF52 = "MF 5.2"
MF61 = "MF 6.1"
MAX_LINE_LENGTH = 4000  # characters per line, without the line end
SHOWN = 40  # characters of a value or key quoted in a message
EPSILON = 1e-9  # N, the MF's ε in B = K/(C·D + ε) and SVy/(Ky + ε)
A_MU = 10.0  # Aμ of the degressive friction scaling λ'μ, (4.E8)
TWO_OVER_PI = 2.0 / math.pi

# FITTYP codes: MF-Tyre 5.x / MF 5.2 (5, 6, 21, 51, 52) and MF 6.1/6.2.
FITTYP_FAMILIES = {5: MF52, 6: MF52, 21: MF52, 51: MF52, 52: MF52, 61: MF61, 62: MF61}
# PROPERTY_FILE_FORMAT values; USER (MF-Tyre's own) leaves the version to FITTYP.
PROPERTY_FILE_FORMATS = {
    "PAC2002": MF52,
    "MF_05": MF52,
    "MF_52": MF52,
    "MF_61": MF61,
    "MF_62": MF61,
    "USER": None,
}

UNIT_KINDS = ("LENGTH", "FORCE", "ANGLE", "MASS", "TIME")
# Unit names (lower case) and their size in SI units.
UNITS = {
    "LENGTH": {
        **dict.fromkeys(("meter", "meters", "metre", "metres", "m"), 1.0),
        **dict.fromkeys(("millimeter", "millimeters", "millimetre", "millimetres", "mm"), 1e-3),
        **dict.fromkeys(("centimeter", "centimeters", "centimetre", "centimetres", "cm"), 1e-2),
        **dict.fromkeys(("kilometer", "kilometers", "kilometre", "kilometres", "km"), 1e3),
        **dict.fromkeys(("inch", "inches", "in"), 0.0254),
        **dict.fromkeys(("foot", "feet", "ft"), 0.3048),
        **dict.fromkeys(("mile", "miles", "mi"), 1609.344),
    },
    "FORCE": {
        **dict.fromkeys(("newton", "newtons", "n"), 1.0),
        **dict.fromkeys(("kilonewton", "kilonewtons", "kn"), 1e3),
        **dict.fromkeys(("millinewton", "millinewtons", "mn"), 1e-3),
        **dict.fromkeys(("pound_force", "pounds_force", "lbf"), 4.4482216152605),
        **dict.fromkeys(("kpound_force", "kip", "kips"), 4448.2216152605),
        **dict.fromkeys(("kilogram_force", "kgf"), 9.80665),
        **dict.fromkeys(("ounce_force", "ozf"), 0.27801385095378125),
        **dict.fromkeys(("dyne", "dynes", "dyn"), 1e-5),
    },
    "ANGLE": {
        **dict.fromkeys(("radian", "radians", "rad"), 1.0),
        **dict.fromkeys(("degree", "degrees", "deg"), math.pi / 180.0),
    },
    "MASS": {
        **dict.fromkeys(("kilogram", "kilograms", "kg"), 1.0),
        **dict.fromkeys(("gram", "grams", "g"), 1e-3),
        **dict.fromkeys(("megagram", "megagrams", "tonne", "tonnes", "t"), 1e3),
        **dict.fromkeys(("pound_mass", "pounds_mass", "lbm"), 0.45359237),
        **dict.fromkeys(("kpound_mass",), 453.59237),
        **dict.fromkeys(("ounce_mass", "oz"), 0.028349523125),
        **dict.fromkeys(("slug", "slugs"), 14.593902937206364),
    },
    "TIME": {
        **dict.fromkeys(("second", "seconds", "sec", "s"), 1.0),
        **dict.fromkeys(("millisecond", "milliseconds", "msec", "ms"), 1e-3),
        **dict.fromkeys(("minute", "minutes", "min"), 60.0),
        **dict.fromkeys(("hour", "hours", "hr", "h"), 3600.0),
    },
}

# Exponents of (LENGTH, FORCE, ANGLE, MASS, TIME) of the keys with a known
# dimension. Keys not listed (all MF coefficients) are dimensionless.
_L, _F, _A, _M, _T, _SPEED = (1, 0, 0, 0, 0), (0, 1, 0, 0, 0), (0, 0, 1, 0, 0), (0, 0, 0, 1, 0), (0, 0, 0, 0, 1), (1, 0, 0, 0, -1)
DIMENSIONS = {
    "LONGVL": _SPEED,
    "VXLOW": _SPEED,
    "UNLOADED_RADIUS": _L,
    "WIDTH": _L,
    "RIM_RADIUS": _L,
    "RIM_WIDTH": _L,
    "BOTTOM_OFFST": _L,
    "ROAD_INCREMENT": _L,
    "FNOMIN": _F,
    "FZMIN": _F,
    "FZMAX": _F,
    "VERTICAL_STIFFNESS": (-1, 1, 0, 0, 0),
    "BOTTOM_STIFF": (-1, 1, 0, 0, 0),
    "LONGITUDINAL_STIFFNESS": (-1, 1, 0, 0, 0),
    "LATERAL_STIFFNESS": (-1, 1, 0, 0, 0),
    "YAW_STIFFNESS": (1, 1, -1, 0, 0),
    "VERTICAL_DAMPING": (-1, 1, 0, 0, 1),
    "ALPMIN": _A,
    "ALPMAX": _A,
    "CAMMIN": _A,
    "CAMMAX": _A,
    "INFLPRES": (-2, 1, 0, 0, 0),
    "NOMPRES": (-2, 1, 0, 0, 0),
    "PRESMIN": (-2, 1, 0, 0, 0),
    "PRESMAX": (-2, 1, 0, 0, 0),
    "MASS": _M,
    "BELT_MASS": _M,
    "MBELT": _M,
    "IXX": (2, 0, 0, 1, 0),
    "IYY": (2, 0, 0, 1, 0),
    "BELT_IXX": (2, 0, 0, 1, 0),
    "BELT_IYY": (2, 0, 0, 1, 0),
    "GRAVITY": (1, 0, 0, 0, -2),
    "HMAX_LOCAL": _T,
    "TIME_SWITCH_INTEG": _T,
    "FREQ_LONG": (0, 0, 0, 0, -1),
    "FREQ_LAT": (0, 0, 0, 0, -1),
    "FREQ_YAW": (0, 0, 0, 0, -1),
    "FREQ_WINDUP": (0, 0, 0, 0, -1),
}

_REQUIRED, _ONE, _ZERO = "required", 1.0, 0.0
_SCALING = "SCALING_COEFFICIENTS"
_LONG = "LONGITUDINAL_COEFFICIENTS"
_LAT = "LATERAL_COEFFICIENTS"
_ALIGN = "ALIGNING_COEFFICIENTS"
# The coefficients of the pure-slip curves: (key, section, default, family).
# Default "required" must be in the file, family None applies to all. The
# order is the order of the checks, the same in the C reader.
COEFFICIENTS = (
    ("LONGVL", "MODEL", _REQUIRED, None),
    ("UNLOADED_RADIUS", "DIMENSION", _REQUIRED, None),
    ("FNOMIN", "VERTICAL", _REQUIRED, None),
    *((name, _SCALING, _ONE, None) for name in (
        "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX",
        "LCY", "LMUY", "LEY", "LKY", "LHY", "LVY", "LTR", "LRES",
    )),
    *((name, _LONG, _REQUIRED, None) for name in (
        "PCX1", "PDX1", "PDX2", "PEX1", "PEX2", "PEX3", "PEX4",
        "PKX1", "PKX2", "PKX3", "PHX1", "PHX2", "PVX1", "PVX2",
    )),
    *((name, _LAT, _REQUIRED, None) for name in (
        "PCY1", "PDY1", "PDY2", "PEY1", "PEY2", "PEY3", "PKY1", "PKY2",
    )),
    ("PKY4", _LAT, _REQUIRED, MF61),
    *((name, _LAT, _REQUIRED, None) for name in ("PHY1", "PHY2", "PVY1", "PVY2")),
    *((name, _ALIGN, _REQUIRED, None) for name in ("QBZ1", "QBZ2", "QBZ3", "QBZ9")),
    ("QBZ10", _ALIGN, _ZERO, None),
    *((name, _ALIGN, _REQUIRED, None) for name in (
        "QCZ1", "QDZ1", "QDZ2", "QDZ6", "QDZ7", "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QHZ1", "QHZ2",
    )),
)
_POSITIVE = ("LONGVL", "UNLOADED_RADIUS", "FNOMIN", "LFZO")
_NONZERO = ("PKY2", "LMUY")

_WS = " \t\n\r\v\f"
_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eEdD][+-]?[0-9]+)?\Z")
_ROW_SEPARATORS = re.compile(r"[ \t\n\r\v\f,]+")
_ASCII_UPPER = str.maketrans("abcdefghijklmnopqrstuvwxyz", "ABCDEFGHIJKLMNOPQRSTUVWXYZ")
_ASCII_LOWER = str.maketrans("ABCDEFGHIJKLMNOPQRSTUVWXYZ", "abcdefghijklmnopqrstuvwxyz")
_UNKNOWN, _KEYS, _TABLE = 0, 1, 2


class TirError(ValueError):
    """A malformed or incomplete .tir file: ``"<file>: line <n>: <key>: <what>"``."""


class TirWarning(UserWarning):
    """A .tir file loaded with a guess, e.g. an unknown FITTYP."""


class TirEntry(NamedTuple):
    """One ``KEY = value``: the value (float in SI units, or str), its text and line."""

    value: object
    text: str
    line: int


class TirTable(NamedTuple):
    """A table section: column names from its ``{...}`` line and rows of numbers."""

    columns: tuple
    rows: tuple
    line: int


def _upper(text):
    return text.translate(_ASCII_UPPER)


def _lower(text):
    return text.translate(_ASCII_LOWER)


def _message(path, line, key, what):
    return f"{path}: line {line}: {key}: {what}"


def _number(text):
    """The float of a number token, or None; inf/nan and overflow are not numbers."""
    if not _NUMBER.match(text):
        return None
    value = float(text.replace("d", "e").replace("D", "e"))
    return value if math.isfinite(value) else None


def _first_token(text):
    """Key shown in a parse error: the text before '=' (or the line), first word."""
    eq = text.find("=")
    head = (text[:eq] if eq >= 0 else text).strip(_WS)
    for i, char in enumerate(head):
        if char in _WS:
            head = head[:i]
            break
    return head[:SHOWN] if head else "="


def _comment_start(text):
    """Index of the first '$' or '!', or len(text)."""
    cuts = [i for i in (text.find("$"), text.find("!")) if i >= 0]
    return min(cuts) if cuts else len(text)


class _Parser:
    """Line-by-line reader with the same states and checks as tir.c."""

    def __init__(self, path):
        self.path = path
        self.sections = {}
        self.headers = {}
        self.tables = {}
        self.order = []
        self.section = None
        self.kind = _UNKNOWN
        self.content = 0
        self.header_line = 0
        self.line = 0

    def fail(self, key, what, line=None):
        raise TirError(_message(self.path, self.line if line is None else line, key, what))

    def run(self, data):
        lines = data.split(b"\n")
        if lines and lines[-1] == b"":
            lines.pop()
        for self.line, raw in enumerate(lines, 1):
            if raw.endswith(b"\r"):
                raw = raw[:-1]
            if self.line == 1 and raw.startswith(b"\xef\xbb\xbf"):
                raw = raw[3:]
            text = raw.decode("latin-1")
            if len(raw) > MAX_LINE_LENGTH:
                self.fail(_first_token(text.strip(_WS)), f"line longer than {MAX_LINE_LENGTH} characters")
            self.parse_line(text.strip(_WS))
        if self.section is not None and self.content == 0:
            self.fail(f"[{self.section[:SHOWN]}]", "section header with nothing after it (truncated file?)", self.header_line)
        return len(lines)

    def parse_line(self, s):
        if not s or s[0] in "$!":
            return
        if s[0] == "[":
            self.start_section(s)
            return
        if self.section is None:
            self.fail(_first_token(s), "text before the first [SECTION] header")
        comment = _comment_start(s)
        eq = s.find("=")
        if 0 <= eq < comment:
            self.key_line(s, eq)
        elif s[0] == "{":
            if self.kind == _KEYS:
                self.missing_equals(s)
            self.kind = _TABLE
            self.content += 1
            end = s.find("}")
            names = s[1:end] if end >= 0 else s[1:]
            table = self.tables.setdefault(self.section, TirTable((), [], self.line))
            self.tables[self.section] = table._replace(columns=tuple(names.split()))
        else:
            tokens = [t for t in _ROW_SEPARATORS.split(s[:comment]) if t]
            values = [_number(t) for t in tokens]
            if self.kind == _KEYS or not tokens or any(v is None for v in values):
                self.missing_equals(s)
            self.kind = _TABLE
            self.content += 1
            self.tables.setdefault(self.section, TirTable((), [], self.line)).rows.append(tuple(values))

    def missing_equals(self, s):
        self.fail(_first_token(s), f"missing '=' in section [{self.section[:SHOWN]}] (expected KEY = value)")

    def start_section(self, s):
        end = s.find("]")
        if end < 0:
            self.fail(_first_token(s), "section header without closing ']'")
        name = _upper(s[1:end].strip(_WS))
        if not name:
            self.fail(_first_token(s), "empty section name")
        rest = s[end + 1:].strip(_WS)
        if rest and rest[0] not in "$!":
            self.fail(f"[{name[:SHOWN]}]", "unexpected text after the section header")
        self.section, self.kind, self.content, self.header_line = name, _UNKNOWN, 0, self.line
        if name not in self.sections:
            self.sections[name] = {}
            self.headers[name] = self.line
            self.order.append(name)

    def key_line(self, s, eq):
        key = s[:eq].strip(_WS)
        if not key or any(char in _WS for char in key):
            self.fail(_first_token(s), f"invalid key name '{key[:SHOWN]}'")
        shown = key[:SHOWN]
        if self.kind == _TABLE:
            self.fail(shown, f"KEY = value line in table section [{self.section[:SHOWN]}]")
        self.kind = _KEYS
        self.content += 1
        value, text = self.value(s[eq + 1:].strip(_WS), shown)
        self.sections[self.section][_upper(key)] = TirEntry(value, text, self.line)

    def value(self, v, key):
        if v[:1] in ("'", '"'):
            end = v.find(v[0], 1)
            if end < 0:
                self.fail(key, "unterminated quoted string")
            rest = v[end + 1:].strip(_WS)
            if rest and rest[0] not in "$!":
                self.fail(key, "unexpected text after the quoted value")
            return v[1:end], v[1:end]
        v = v[:_comment_start(v)].strip(_WS)
        if not v:
            self.fail(key, "missing value")
        number = _number(v)
        if number is not None:
            return number, v
        if v[0] in "0123456789+-.":
            self.fail(key, f"value '{v[:SHOWN]}' is not a number")
        return v, v


class TirFile:
    """A parsed .tir file: sections of ``KEY = value`` entries and tables.

    Numbers are floats in SI units (see :data:`DIMENSIONS`), strings are str.
    ``tir["LONGITUDINAL_COEFFICIENTS"]["PKX1"]`` reads a value,
    ``tir.value("PKX1")`` finds it in whichever section holds it and
    ``tir.entry(section, key)`` gives its text and line as well.

    Attributes
    ----------
    path : str
        The file as given to :func:`read_tir`.
    name : str
        Its base name.
    family : {"MF 5.2", "MF 6.1"}
        Magic Formula version the curves are evaluated with.
    fittyp : int or None
        FITTYP from [MODEL], if it is given.
    property_file_format : str or None
        PROPERTY_FILE_FORMAT from [MODEL], upper case, if it is given.
    units : dict
        Unit kind → (name as written, size in SI units).
    tables : dict
        Section name → :class:`TirTable`, for table sections such as [SHAPE].
    line_count : int
        Number of lines in the file.
    """

    def __init__(self, path, sections, headers, order, tables, line_count):
        self.path = path
        self.name = os.path.basename(path)
        self._entries = sections
        self._headers = headers
        self.sections = tuple(order)
        self.tables = {name: TirTable(t.columns, tuple(t.rows), t.line) for name, t in tables.items()}
        self.line_count = line_count
        self._views = {
            name: MappingProxyType({key: entry.value for key, entry in entries.items()})
            for name, entries in sections.items()
        }
        self.units = {}
        self.family = MF52
        self.fittyp = None
        self.property_file_format = None

    def __repr__(self):
        return f"TirFile({self.path!r}, family={self.family!r})"

    def __getitem__(self, section):
        return self._views[_upper(section)]

    def __contains__(self, section):
        return _upper(section) in self._views

    def entry(self, section, key):
        """The :class:`TirEntry` of ``key`` in ``section``; KeyError if absent."""
        return self._entries[_upper(section)][_upper(key)]

    def header_line(self, section):
        """Line of the first ``[section]`` header."""
        return self._headers[_upper(section)]

    def value(self, key, section=None, default=KeyError):
        """The value of ``key``, from ``section`` or from the one section that has it.

        Raises KeyError when it is absent and no default is given, and
        TirError when several sections hold it and none is named.
        """
        key = _upper(key)
        if section is not None:
            entries = self._entries.get(_upper(section), {})
            if key in entries:
                return entries[key].value
        else:
            holders = [name for name in self.sections if key in self._entries[name] and name != "UNITS"]
            if len(holders) > 1:
                raise TirError(
                    f"{self.path}: {key} is in sections {', '.join(holders)}; name the section"
                )
            if holders:
                return self._entries[holders[0]][key].value
        if default is KeyError:
            raise KeyError(f"{key} not in {self.path}" + (f" [{section}]" if section else ""))
        return default

    def number(self, key, section):
        """A coefficient that must be a number: TirError naming its line if it is not."""
        entry = self.entry(section, key)
        if not isinstance(entry.value, float):
            raise TirError(_message(self.path, entry.line, key, f"value '{entry.text[:SHOWN]}' is not a number"))
        return entry.value

    # Checks after parsing, in the order of tir.c.

    def _apply_units(self):
        units = self._entries.get("UNITS", {})
        for kind in UNIT_KINDS:
            if kind not in units:
                self.units[kind] = (None, 1.0)
                continue
            entry = units[kind]
            size = UNITS[kind].get(_lower(entry.text.strip(_WS)))
            if size is None:
                raise TirError(_message(self.path, entry.line, kind, f"unknown unit '{entry.text[:SHOWN]}'"))
            self.units[kind] = (entry.text, size)
        sizes = [self.units[kind][1] for kind in UNIT_KINDS]
        for name, entries in self._entries.items():
            if name == "UNITS":
                continue
            for key, entry in entries.items():
                exponents = DIMENSIONS.get(key)
                if exponents is None or not isinstance(entry.value, float):
                    continue
                scale = (
                    math.pow(sizes[0], exponents[0]) * math.pow(sizes[1], exponents[1])
                    * math.pow(sizes[2], exponents[2]) * math.pow(sizes[3], exponents[3])
                    * math.pow(sizes[4], exponents[4])
                )
                entries[key] = entry._replace(value=entry.value * scale)
        self._views = {
            name: MappingProxyType({key: entry.value for key, entry in entries.items()})
            for name, entries in self._entries.items()
        }

    def _resolve_family(self):
        model = self._entries.get("MODEL", {})
        model_line = self._headers.get("MODEL", 0)
        family, notes = None, []
        fittyp = model.get("FITTYP")
        if fittyp is not None:
            if not isinstance(fittyp.value, float):
                raise TirError(_message(self.path, fittyp.line, "FITTYP", f"value '{fittyp.text[:SHOWN]}' is not a number"))
            code = fittyp.value
            if code == math.floor(code) and int(code) in FITTYP_FAMILIES:
                self.fittyp = int(code)
                family = FITTYP_FAMILIES[self.fittyp]
            else:
                notes.append((fittyp.line, "FITTYP", fittyp.text))
        pff = model.get("PROPERTY_FILE_FORMAT")
        if pff is not None:
            self.property_file_format = _upper(pff.text.strip(_WS))
            if self.property_file_format in PROPERTY_FILE_FORMATS:
                family = family or PROPERTY_FILE_FORMATS[self.property_file_format]
            else:
                notes.append((pff.line, "PROPERTY_FILE_FORMAT", pff.text))
        if family is None:
            family = MF61 if "PKY4" in self._entries.get(_LAT, {}) else MF52
        self.family = family
        messages = [
            _message(self.path, line, key, f"unknown value '{text[:SHOWN]}'; loading as {family}")
            for line, key, text in notes
        ]
        if fittyp is None and pff is None:
            messages.append(
                _message(self.path, model_line, "FITTYP", f"no FITTYP or PROPERTY_FILE_FORMAT; loading as {family}")
            )
        return messages

    def _check_coefficients(self):
        for key, section, default, family in COEFFICIENTS:
            if family is not None and family != self.family:
                continue
            entries = self._entries.get(section)
            if entries is None or key not in entries:
                if default is not _REQUIRED:
                    continue
                if entries is None:
                    raise TirError(_message(self.path, self.line_count, f"[{section}]", "missing required section (truncated file?)"))
                raise TirError(_message(
                    self.path, self._headers[section], key, f"missing required coefficient in section [{section}]"
                ))
            value = self.number(key, section)
            entry = entries[key]
            if key in _POSITIVE and not value > 0.0:
                raise TirError(_message(self.path, entry.line, key, f"must be > 0, got '{entry.text[:SHOWN]}'"))
            if key in _NONZERO and value == 0.0:
                raise TirError(_message(self.path, entry.line, key, f"must be nonzero, got '{entry.text[:SHOWN]}'"))

    def coefficient(self, key):
        """A pure-slip coefficient from its home section (see :data:`COEFFICIENTS`), or its default."""
        for name, section, default, _ in COEFFICIENTS:
            if name == key:
                entries = self._entries.get(section, {})
                return entries[key].value if key in entries else float(default)
        raise KeyError(key)


def read_tir(path):
    """Read a .tir property file.

    Parameters
    ----------
    path : str or os.PathLike
        The file. Error messages name it as given.

    Returns
    -------
    TirFile
        Its sections, values in SI units and tables, with the Magic Formula
        family it is evaluated with.

    Raises
    ------
    TirError
        On a malformed or incomplete file, with file, line and key; also
        when the file cannot be opened.

    Warns
    -----
    TirWarning
        On an unknown FITTYP or PROPERTY_FILE_FORMAT, or when neither is given.
    """
    path = os.fspath(path)
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError as error:
        raise TirError(_message(path, 0, "-", f"cannot open file ({os.strerror(error.errno or 0)})")) from error
    parser = _Parser(path)
    line_count = parser.run(data)
    tir = TirFile(path, parser.sections, parser.headers, parser.order, parser.tables, line_count)
    tir._apply_units()
    messages = tir._resolve_family()
    tir._check_coefficients()
    for message in messages:  # only for a file that loads, as in tir.c
        warnings.warn(message, TirWarning, stacklevel=2)
    return tir


# ---------------------------------------------------------------------------
# Magic Formula, in ISO axes.


def _sign(x):
    return np.sign(x)


def _guarded(x):
    """x + ε with the sign of x: the MF's guard against division by zero."""
    return x + np.copysign(EPSILON, x)


def _clamp_curvature(e):
    """E ≤ 1, as the MF prescribes for its curvature factors."""
    return np.minimum(e, 1.0)


def _magic(B, C, D, E, x):
    """D sin[C arctan{Bx − E(Bx − arctan Bx)}], (4.E9), (4.E19)."""
    bx = B * x
    return D * np.sin(C * np.arctan(bx - E * (bx - np.arctan(bx))))


def _magic_slope(B, C, D, E, x):
    """d/dx of :func:`_magic` at x, for E constant near x."""
    bx = B * x
    phi = bx - E * (bx - np.arctan(bx))
    return D * np.cos(C * np.arctan(phi)) * C / (1.0 + phi * phi) * (B * (1.0 - E + E / (1.0 + bx * bx)))


class _Longitudinal(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the sgn(κx) factor and LEX
    SH: np.ndarray
    SV: np.ndarray


class _Lateral(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the sgn(αy) factor and LEY
    K: np.ndarray
    SH: np.ndarray
    SV: np.ndarray


class _Aligning(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the arctan(Bt Ct αt) factor
    SH: np.ndarray
    Br: np.ndarray
    Dr: np.ndarray
    SHf: np.ndarray


class TirTire:
    """Pure-slip MF 5.2 / MF 6.1 curves of a .tir file, in the report's axes.

    Parameters
    ----------
    source : str, os.PathLike or TirFile
        The property file, or one already read by :func:`read_tir`.
    shifts : bool
        Keep the file's horizontal and vertical shifts and residual torque
        (True) or drop them so that the curves pass through the origin
        (False); see the module docstring for exactly what is dropped.

    Attributes
    ----------
    tir : TirFile
        The file.
    path, name : str
        The file's path as given and its base name.
    family : {"MF 5.2", "MF 6.1"}
        Equations the curves are evaluated with.
    shifts : bool
    nominal_load : float
        Fz0' = LFZO·FNOMIN in N.
    unloaded_radius : float
        R0 in m.
    reference_speed : float
        LONGVL in m/s, the default v0 of :class:`~combined_slip.CombinedSlip`.
    """

    def __init__(self, source, shifts=True):
        self.tir = source if isinstance(source, TirFile) else read_tir(source)
        self.path = self.tir.path
        self.name = self.tir.name
        self.family = self.tir.family
        self.shifts = bool(shifts)
        c = {key: self.tir.coefficient(key) for key, _, _, family in COEFFICIENTS if family in (None, self.family)}
        self._c = c
        self.nominal_load = c["FNOMIN"] * c["LFZO"]
        self.unloaded_radius = c["UNLOADED_RADIUS"]
        self.reference_speed = c["LONGVL"]
        self._ky_power = 2.0 if self.family == MF52 else c["PKY4"]
        if self.family == MF52:
            self._lmux_v, self._lmuy_v = c["LMUX"], c["LMUY"]
        else:
            self._lmux_v = A_MU * c["LMUX"] / (1.0 + (A_MU - 1.0) * c["LMUX"])
            self._lmuy_v = A_MU * c["LMUY"] / (1.0 + (A_MU - 1.0) * c["LMUY"])

    def __repr__(self):
        return f"TirTire({self.path!r}, shifts={self.shifts})"

    # Per-load factors.

    def _load(self, Fz):
        """Fz ≥ 0 (Fz < 0 taken as 0) and dfz, (4.E2a)."""
        Fz = np.asarray(Fz, dtype=float)
        Fz = np.where(Fz < 0.0, 0.0, Fz)
        fz0 = self.nominal_load
        return Fz, (Fz - fz0) / fz0

    def _longitudinal(self, Fz):
        """Bx, Cx, Dx, Ex (base), SHx, SVx of (4.E11)-(4.E18)."""
        c = self._c
        Fz, dfz = self._load(Fz)
        C = c["PCX1"] * c["LCX"]
        D = (c["PDX1"] + c["PDX2"] * dfz) * c["LMUX"] * Fz
        K = Fz * (c["PKX1"] + c["PKX2"] * dfz) * np.exp(c["PKX3"] * dfz) * c["LKX"]
        B = K / _guarded(C * D)
        E = c["PEX1"] + c["PEX2"] * dfz + c["PEX3"] * dfz * dfz
        if self.shifts:
            SH = (c["PHX1"] + c["PHX2"] * dfz) * c["LHX"]
            SV = Fz * (c["PVX1"] + c["PVX2"] * dfz) * c["LVX"] * self._lmux_v
        else:
            SH = SV = np.zeros_like(Fz)
        return _Longitudinal(B, C, D, E, SH, SV)

    def _lateral(self, Fz):
        """By, Cy, Dy, Ey (base), Ky, SHy, SVy of (4.E21)-(4.E30), γ = 0."""
        c = self._c
        Fz, dfz = self._load(Fz)
        fz0 = self.nominal_load
        C = c["PCY1"] * c["LCY"]
        D = (c["PDY1"] + c["PDY2"] * dfz) * c["LMUY"] * Fz
        K = c["PKY1"] * fz0 * np.sin(self._ky_power * np.arctan(Fz / (c["PKY2"] * fz0))) * c["LKY"]
        B = K / _guarded(C * D)
        E = c["PEY1"] + c["PEY2"] * dfz
        if self.shifts:
            SH = (c["PHY1"] + c["PHY2"] * dfz) * c["LHY"]
            SV = Fz * (c["PVY1"] + c["PVY2"] * dfz) * c["LVY"] * self._lmuy_v
        else:
            SH = SV = np.zeros_like(Fz)
        return _Lateral(B, C, D, E, K, SH, SV)

    def _aligning(self, Fz, lateral):
        """Bt, Ct, Dt, Et (base), SHt and Br, Dr, SHf of (4.E33)-(4.E49), γ = 0."""
        c = self._c
        Fz, dfz = self._load(Fz)
        B = (c["QBZ1"] + c["QBZ2"] * dfz + c["QBZ3"] * dfz * dfz) * c["LKY"] / c["LMUY"]
        C = c["QCZ1"]
        D = Fz * (c["QDZ1"] + c["QDZ2"] * dfz) * (self.unloaded_radius / self.nominal_load) * c["LTR"]
        E = c["QEZ1"] + c["QEZ2"] * dfz + c["QEZ3"] * dfz * dfz
        Br = c["QBZ9"] * c["LKY"] / c["LMUY"] + c["QBZ10"] * lateral.B * lateral.C
        Dr = Fz * (c["QDZ6"] + c["QDZ7"] * dfz) * c["LRES"] * self.unloaded_radius * c["LMUY"]
        if self.shifts:
            SH = c["QHZ1"] + c["QHZ2"] * dfz
            SHf = lateral.SH + lateral.SV / _guarded(lateral.K)
        else:
            SH = SHf = np.zeros_like(Fz)
        return _Aligning(B, C, D, E, SH, Br, Dr, SHf)

    # The curves in ISO axes.

    def _fx_iso(self, kappa, Fz):
        """Fx0(κ), (4.E9)-(4.E10), (4.E14)."""
        x = self._longitudinal(Fz)
        kx = kappa + x.SH
        E = _clamp_curvature(x.E * (1.0 - self._c["PEX4"] * _sign(kx)) * self._c["LEX"])
        return _magic(x.B, x.C, x.D, E, kx) + x.SV

    def _fy_iso_terms(self, alpha_iso, y):
        ay = np.tan(alpha_iso) + y.SH
        E = _clamp_curvature(y.E * (1.0 - self._c["PEY3"] * _sign(ay)) * self._c["LEY"])
        return _magic(y.B, y.C, y.D, E, ay) + y.SV

    def _fy_iso(self, alpha_iso, Fz):
        """Fy0(α*), α* = tan α, (4.E19)-(4.E20), (4.E24)."""
        return self._fy_iso_terms(alpha_iso, self._lateral(Fz))

    def _mz_iso(self, alpha_iso, Fz):
        """Mz0 = −t·Fy0 + Mzr, (4.E31)-(4.E35)."""
        y = self._lateral(Fz)
        z = self._aligning(Fz, y)
        fy = self._fy_iso_terms(alpha_iso, y)
        a = np.tan(alpha_iso)
        cos_alpha = np.cos(alpha_iso)
        at = a + z.SH
        bt_at = z.B * at
        E = _clamp_curvature(z.E * (1.0 + self._c["QEZ4"] * TWO_OVER_PI * np.arctan(z.B * z.C * at)))
        trail = z.D * np.cos(z.C * np.arctan(bt_at - E * (bt_at - np.arctan(bt_at)))) * cos_alpha
        if self.shifts:
            ar = a + z.SHf
            residual = z.Dr * np.cos(np.arctan(z.Br * ar)) * cos_alpha
        else:
            residual = 0.0
        return -trail * fy + residual

    # The protocol, in the report's axes.

    def fx0(self, lam, Fz):
        """Pure longitudinal force F0x(λ) in N, λ > 0 braking."""
        kappa = to_iso(np.asarray(lam, dtype=float), 0.0, 0.0, 0.0, 0.0)[0]
        return from_iso(kappa, 0.0, self._fx_iso(kappa, Fz), 0.0, 0.0)[2]

    def fy0(self, alpha, Fz):
        """Pure lateral force F0y(α) in N, α in rad."""
        alpha_iso = to_iso(0.0, np.asarray(alpha, dtype=float), 0.0, 0.0, 0.0)[1]
        return from_iso(0.0, alpha_iso, 0.0, self._fy_iso(alpha_iso, Fz), 0.0)[3]

    def mz0(self, alpha, Fz):
        """Pure aligning moment M0z(α) in N·m, α in rad."""
        alpha_iso = to_iso(0.0, np.asarray(alpha, dtype=float), 0.0, 0.0, 0.0)[1]
        return from_iso(0.0, alpha_iso, 0.0, 0.0, self._mz_iso(alpha_iso, Fz))[4]

    def stiffness(self, Fz):
        """(Cλ, Cα, Cz): exact slopes of the curves at zero slip, report axes.

        The chain rule through the MF at the shifted origin: Cλ = ∂Fx/∂κ at
        κx = SHx, Cα = −∂Fy_ISO/∂α* at αy = SHy, and Cz = ∂Mz_ISO/∂α* =
        −t'·Fy0(0) − t(0)·Fy0'(0) + Mzr'(0) at αt = SHt, αr = SHf (with
        Et's own dependence on αt); dα*/dα = 1 and d cos α/dα = 0 at α = 0.
        With ``shifts=False`` these are Kx (4.E15) and −Ky (4.E25), up to
        the MF's ε, and Cz = Dt·Cα.

        With shifts, the residual torque's slope (∝ Fz) outweighs the
        trail's (∝ Fz²) at very small loads, where Cz can then be ≤ 0
        (below about 8 N for mf_185_80R14.tir). Extrapolated far beyond
        FZMAX, Dt or Bt can change sign and Cz with them. Nothing is
        clamped: these are the file's curves.
        """
        c = self._c
        x = self._longitudinal(Fz)
        Ex = _clamp_curvature(x.E * (1.0 - c["PEX4"] * _sign(x.SH)) * c["LEX"])
        c_lambda = _magic_slope(x.B, x.C, x.D, Ex, x.SH)

        y = self._lateral(Fz)
        Ey = _clamp_curvature(y.E * (1.0 - c["PEY3"] * _sign(y.SH)) * c["LEY"])
        fy_slope = _magic_slope(y.B, y.C, y.D, Ey, y.SH)
        fy_zero = _magic(y.B, y.C, y.D, Ey, y.SH) + y.SV

        z = self._aligning(Fz, y)
        at = z.SH
        bt_at = z.B * at
        bct = z.B * z.C
        raw = z.E * (1.0 + c["QEZ4"] * TWO_OVER_PI * np.arctan(bct * at))
        Et = _clamp_curvature(raw)
        dEt = np.where(raw <= 1.0, z.E * c["QEZ4"] * TWO_OVER_PI * bct / (1.0 + (bct * at) * (bct * at)), 0.0)
        u = bt_at - np.arctan(bt_at)
        phi = bt_at - Et * u
        dphi = z.B - dEt * u - Et * (z.B - z.B / (1.0 + bt_at * bt_at))
        trail = z.D * np.cos(z.C * np.arctan(phi))
        trail_slope = -z.D * np.sin(z.C * np.arctan(phi)) * z.C / (1.0 + phi * phi) * dphi
        if self.shifts:
            br_ar = z.Br * z.SHf
            residual_slope = -z.Dr * np.sin(np.arctan(br_ar)) * z.Br / (1.0 + br_ar * br_ar)
        else:
            residual_slope = 0.0
        c_z = -trail_slope * fy_zero - trail * fy_slope + residual_slope
        return c_lambda, -fy_slope, c_z

    def peaks(self, Fz):
        """(max |F0x|, max |F0y|) from the peak factors: |Dx|, |Dy| in N.

        For a shape factor C < 1 the curve never reaches D and its supremum
        |D|·sin(Cπ/2) is returned instead, as
        :meth:`~combined_slip.MagicFormula.peak` does. The vertical shifts
        are not included.
        """
        x = self._longitudinal(Fz)
        y = self._lateral(Fz)
        return (
            np.abs(x.D) * (1.0 if x.C >= 1.0 else math.sin(0.5 * math.pi * x.C)),
            np.abs(y.D) * (1.0 if y.C >= 1.0 else math.sin(0.5 * math.pi * y.C)),
        )

    def offsets(self, Fz):
        """(F0x(0), F0y(0), M0z(0)) of the curves as evaluated; zero with shifts=False."""
        return self.fx0(0.0, Fz), self.fy0(0.0, Fz), self.mz0(0.0, Fz)
