"""The ADAMS/TYDEX tyre property-file (.tir) reader.

:func:`read_tir` reads a file into a :class:`TirFile`: its sections, values
in SI units, tables, and the Magic Formula family it is evaluated with. The
curves themselves are :class:`~combined_slip.pure_slip.tir_tire.TirTire`.
The native FMU has the same reader in C, with the same error messages.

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
> 0; PKY2 and LMUY nonzero; every one at most :data:`MAX_COEFFICIENT` in
magnitude), and coefficients whose curves overflow within the file's load
and slip ranges (:func:`~combined_slip.pure_slip.tir_parameters.curve_problem`:
the curves, their stiffnesses, peaks and offsets must stay finite and at most
1e15 there), so that no accepted file makes the model return NaN. A line is at most :data:`MAX_LINE_LENGTH`
characters and a file at most :data:`MAX_FILE_SIZE` bytes; anything but a
regular file (a FIFO, ``/dev/zero``, a directory) is refused, and so is a
line with a NUL byte. An unknown ``FITTYP`` or ``PROPERTY_FILE_FORMAT`` only
warns (:class:`TirWarning`) and the file is loaded as MF 6.1 if its lateral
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
"""

import math
import os
import re
import stat
import warnings
from types import MappingProxyType
from typing import NamedTuple

__all__ = [
    "MF52",
    "MF61",
    "TirEntry",
    "TirError",
    "TirFile",
    "TirTable",
    "TirWarning",
    "read_tir",
]

MF52 = "MF 5.2"
MF61 = "MF 6.1"
MAX_LINE_LENGTH = 4000  # characters per line, without the line end
MAX_FILE_SIZE = 4 * 1024 * 1024  # bytes; real .tir files are a few kB, so this only stops runaway reads
SHOWN = 40  # characters of a value or key quoted in a message
MAX_COEFFICIENT = 1e15  # in SI units; real coefficients are below 1e7, and products of a few stay finite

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
_L, _F, _A, _M, _T, _SPEED = (
    (1, 0, 0, 0, 0),
    (0, 1, 0, 0, 0),
    (0, 0, 1, 0, 0),
    (0, 0, 0, 1, 0),
    (0, 0, 0, 0, 1),
    (1, 0, 0, 0, -1),
)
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
    *(
        (name, _SCALING, _ONE, None)
        for name in (
            "LFZO",
            "LCX",
            "LMUX",
            "LEX",
            "LKX",
            "LHX",
            "LVX",
            "LCY",
            "LMUY",
            "LEY",
            "LKY",
            "LHY",
            "LVY",
            "LTR",
            "LRES",
        )
    ),
    *(
        (name, _LONG, _REQUIRED, None)
        for name in (
            "PCX1",
            "PDX1",
            "PDX2",
            "PEX1",
            "PEX2",
            "PEX3",
            "PEX4",
            "PKX1",
            "PKX2",
            "PKX3",
            "PHX1",
            "PHX2",
            "PVX1",
            "PVX2",
        )
    ),
    *(
        (name, _LAT, _REQUIRED, None)
        for name in (
            "PCY1",
            "PDY1",
            "PDY2",
            "PEY1",
            "PEY2",
            "PEY3",
            "PKY1",
            "PKY2",
        )
    ),
    ("PKY4", _LAT, _REQUIRED, MF61),
    *((name, _LAT, _REQUIRED, None) for name in ("PHY1", "PHY2", "PVY1", "PVY2")),
    *((name, _ALIGN, _REQUIRED, None) for name in ("QBZ1", "QBZ2", "QBZ3", "QBZ9")),
    ("QBZ10", _ALIGN, _ZERO, None),
    *(
        (name, _ALIGN, _REQUIRED, None)
        for name in (
            "QCZ1",
            "QDZ1",
            "QDZ2",
            "QDZ6",
            "QDZ7",
            "QEZ1",
            "QEZ2",
            "QEZ3",
            "QEZ4",
            "QHZ1",
            "QHZ2",
        )
    ),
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
    """``path: line N: KEY: what``, without ``line 0:`` (the file as a whole) and ``-:`` (no key)."""
    where = f" line {line}:" if line else ""
    named = f" {key}:" if key != "-" else ""
    return f"{path}:{where}{named} {what}"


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
            if "\0" in text:  # C strings end there: refused rather than read differently
                self.fail("-", "line contains a NUL byte")
            self.parse_line(text.strip(_WS))
        if self.section is not None and self.content == 0:
            self.fail(
                f"[{self.section[:SHOWN]}]",
                "section header with nothing after it (truncated file?)",
                self.header_line,
            )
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
        rest = s[end + 1 :].strip(_WS)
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
        value, text = self.value(s[eq + 1 :].strip(_WS), shown)
        self.sections[self.section][_upper(key)] = TirEntry(value, text, self.line)

    def value(self, v, key):
        if v[:1] in ("'", '"'):
            end = v.find(v[0], 1)
            if end < 0:
                self.fail(key, "unterminated quoted string")
            rest = v[end + 1 :].strip(_WS)
            if rest and rest[0] not in "$!":
                self.fail(key, "unexpected text after the quoted value")
            return v[1:end], v[1:end]
        v = v[: _comment_start(v)].strip(_WS)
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
                raise TirError(f"{self.path}: {key} is in sections {', '.join(holders)}; name the section")
            if holders:
                return self._entries[holders[0]][key].value
        if default is KeyError:
            raise KeyError(f"{key} not in {self.path}" + (f" [{section}]" if section else ""))
        return default

    def number(self, key, section):
        """A coefficient that must be a number: TirError naming its line if it is not."""
        entry = self.entry(section, key)
        if not isinstance(entry.value, float):
            raise TirError(
                _message(self.path, entry.line, key, f"value '{entry.text[:SHOWN]}' is not a number")
            )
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
                    math.pow(sizes[0], exponents[0])
                    * math.pow(sizes[1], exponents[1])
                    * math.pow(sizes[2], exponents[2])
                    * math.pow(sizes[3], exponents[3])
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
                raise TirError(
                    _message(
                        self.path, fittyp.line, "FITTYP", f"value '{fittyp.text[:SHOWN]}' is not a number"
                    )
                )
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
                _message(
                    self.path, model_line, "FITTYP", f"no FITTYP or PROPERTY_FILE_FORMAT; loading as {family}"
                )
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
                    raise TirError(
                        _message(
                            self.path,
                            self.line_count,
                            f"[{section}]",
                            "missing required section (truncated file?)",
                        )
                    )
                raise TirError(
                    _message(
                        self.path,
                        self._headers[section],
                        key,
                        f"missing required coefficient in section [{section}]",
                    )
                )
            value = self.number(key, section)
            entry = entries[key]
            if key in _POSITIVE and not value > 0.0:
                raise TirError(
                    _message(self.path, entry.line, key, f"must be > 0, got '{entry.text[:SHOWN]}'")
                )
            if key in _NONZERO and value == 0.0:
                raise TirError(
                    _message(self.path, entry.line, key, f"must be nonzero, got '{entry.text[:SHOWN]}'")
                )
            if not abs(value) <= MAX_COEFFICIENT:
                raise TirError(
                    _message(
                        self.path,
                        entry.line,
                        key,
                        f"must be at most {MAX_COEFFICIENT:g} in magnitude, got '{entry.text[:SHOWN]}'",
                    )
                )

    def coefficient(self, key):
        """A pure-slip coefficient from its home section (see :data:`COEFFICIENTS`), or its default."""
        for name, section, default, _ in COEFFICIENTS:
            if name == key:
                entries = self._entries.get(section, {})
                return entries[key].value if key in entries else float(default)
        raise KeyError(key)


def read_tir(path: str | os.PathLike) -> TirFile:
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
        when the file cannot be opened, and when its coefficients overflow
        the curves within its load and slip ranges.

    Warns
    -----
    TirWarning
        On an unknown FITTYP or PROPERTY_FILE_FORMAT, or when neither is given.
    """
    path = os.fspath(path)
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):  # before opening: a FIFO would block the open
            raise TirError(_message(path, 0, "-", "not a regular file"))
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_SIZE + 1)
    except OSError as error:
        raise TirError(
            _message(path, 0, "-", f"cannot open file ({os.strerror(error.errno or 0)})")
        ) from error
    if len(data) > MAX_FILE_SIZE:
        raise TirError(_message(path, 0, "-", f"file larger than {MAX_FILE_SIZE} bytes"))
    parser = _Parser(path)
    line_count = parser.run(data)
    tir = TirFile(path, parser.sections, parser.headers, parser.order, parser.tables, line_count)
    tir._apply_units()
    messages = tir._resolve_family()
    tir._check_coefficients()
    from .tir_parameters import curve_problem  # the curves' module imports this one

    problem = curve_problem(tir)
    if problem is not None:
        raise TirError(_message(path, 0, "-", problem))
    for message in messages:  # only for a file that loads, as in tir.c
        warnings.warn(message, TirWarning, stacklevel=2)
    return tir
