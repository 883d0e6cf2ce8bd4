"""The rules a parameter value must satisfy, declared once.

A rule is a small object with ``holds(value)``, ``problem(name, value)``
(the message of a violation or None) and ``require(name, value)`` (that
message as a ValueError). :mod:`combined_slip.fmi.interface` attaches
one to each FMU parameter (the FMU checks, in Python and in C, are generated
from there), and :class:`~combined_slip.pure_slip.MagicFormula` and
:class:`~combined_slip.model.combined.CombinedSlip` check their arguments with
the same objects:

========================  ===================================================
``POSITIVE``              ρ (Section 4.1) and the Magic Formula B, C and D (12)
``CURVATURE``             the Magic Formula E (12)
``NON_NEGATIVE``          v0, limit slips and relaxation lengths, where 0
                          means "derive it" or "no lag"
``OneOf(values)``         an enumeration parameter
``Between(low, high)``    an Integer that numbers a choice (the Enumerations'
                          Integer mirrors, ``tir_resource``)
``Interval(low, high)``   a Real with a physical range on both sides (the
                          vehicle's initial speed, a share in [0, 1])
========================  ===================================================

This module imports nothing of the package, so that every layer can use it.
"""

import math
from dataclasses import dataclass


class Rule:
    """What every rule does with its ``holds(value)`` and ``requirement``: the message of a violation."""

    def problem(self, name, value):
        """``"<name> = <value!r> must be ..."`` if ``value`` breaks the rule, else None."""
        return None if self.holds(value) else f"{name} = {value!r} {self.requirement}"

    def require(self, name, value):
        """ValueError ``"<name> must be ..., got <value!r>"`` if ``value`` breaks the rule."""
        if not self.holds(value):
            raise ValueError(f"{name} {self.requirement}, got {value!r}")


@dataclass(frozen=True)
class Bound(Rule):
    """A real value that is finite and on one side of ``bound``.

    Parameters
    ----------
    bound : float
        The limit.
    lower : bool
        True if values must lie above ``bound``, False if below it.
    closed : bool
        True if ``bound`` itself is allowed.
    """

    bound: float
    lower: bool
    closed: bool

    @property
    def operator(self):
        """The comparison a valid value satisfies: ">", ">=", "<" or "<="."""
        return (">" if self.lower else "<") + ("=" if self.closed else "")

    @property
    def requirement(self):
        """What the message says a value must be, e.g. "must be finite and > 0"."""
        return f"must be finite and {self.operator} {self.bound:g}"

    def holds(self, value):
        """Whether ``value`` (a real scalar) satisfies the rule; NaN and ±inf never do."""
        if not math.isfinite(value):
            return False
        if self.lower:
            return value >= self.bound if self.closed else value > self.bound
        return value <= self.bound if self.closed else value < self.bound

    @property
    def declared_range(self):
        """The closed ``min``/``max`` of a modelDescription that comes nearest the rule."""
        return {"min" if self.lower else "max": float(self.bound)}


@dataclass(frozen=True)
class OneOf(Rule):
    """A value from a fixed set, such as the items of an enumeration."""

    values: tuple

    @property
    def requirement(self):
        return f"must be one of {list(self.values)}"

    def holds(self, value):
        return value in self.values


@dataclass(frozen=True)
class Between(Rule):
    """An integer from ``low`` to ``high``, both included, such as a number that chooses among items."""

    low: int
    high: int

    @property
    def requirement(self):
        return f"must be an integer from {self.low} to {self.high}"

    def holds(self, value):
        return self.low <= value <= self.high

    @property
    def declared_range(self):
        """The modelDescription ``min`` and ``max``."""
        return {"min": self.low, "max": self.high}


@dataclass(frozen=True)
class Interval(Rule):
    """A real value that is finite and from ``low`` to ``high``, both included."""

    low: float
    high: float

    @property
    def requirement(self):
        return f"must be finite and in [{self.low:g}, {self.high:g}]"

    def holds(self, value):
        """Whether ``value`` lies in the interval; NaN never does."""
        return math.isfinite(value) and self.low <= value <= self.high

    @property
    def declared_range(self):
        """The modelDescription ``min`` and ``max``."""
        return {"min": float(self.low), "max": float(self.high)}


POSITIVE = Bound(0.0, lower=True, closed=False)
NON_NEGATIVE = Bound(0.0, lower=True, closed=True)
CURVATURE = Bound(1.0, lower=False, closed=True)
