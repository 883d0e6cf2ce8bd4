"""Constant-coefficient Magic Formula, (12).

One channel is ``y(x) = Fz·D·sin(C·arctan(B·x − E·(B·x − arctan(B·x))))``.
D is normalised by the load: a friction coefficient for the forces, metres
for the aligning moment, as in Simscape's constant-coefficient Magic Formula
tire. The slope at zero is B·C·D·Fz.

The report prints (12) as ``D sin(C arctan((1 − E)x + (E/B) arctan(Bx)))``,
which drops a factor B inside the outer arctan; Section 4.3 states the slope
as BCD, which holds for the standard form used here.
"""

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .magic_formula_coefficients import COEFFICIENT_RULES, DEFAULT_COEFFICIENTS


@dataclass(frozen=True)
class MagicFormula:
    """One Magic Formula channel with load-normalised peak factor D.

    Parameters
    ----------
    B : float
        Stiffness factor, > 0, per unit of the slip x (1 for λ, 1/rad for α).
    C : float
        Shape factor, > 0.
    D : float
        Peak factor per unit load, > 0: μ for forces, metres for Mz.
    E : float
        Curvature factor, ≤ 1.
    """

    B: float
    C: float
    D: float
    E: float

    def __post_init__(self):
        for name, rule in COEFFICIENT_RULES.items():
            rule.require(f"Magic Formula {name}", getattr(self, name))

    def __call__(self, x, Fz):
        """Channel value y(x) in N (forces) or N·m (moment), (12)."""
        bx = self.B * np.asarray(x, dtype=float)
        phase = self.C * np.arctan(bx - self.E * (bx - np.arctan(bx)))
        return (self.D * Fz) * np.sin(phase)

    def slope(self, Fz):
        """dy/dx at x = 0: B·C·D·Fz."""
        return (self.B * self.C * self.D) * np.asarray(Fz, dtype=float)

    def peak(self, Fz):
        """max |y| over x ≥ 0: D·Fz when C ≥ 1, else D·sin(Cπ/2)·Fz (reached as x → ∞)."""
        shape = 1.0 if self.C >= 1.0 else np.sin(0.5 * np.pi * self.C)
        return (self.D * shape) * np.asarray(Fz, dtype=float)


# The default passenger-car tire (see magic_formula_coefficients).
DEFAULT_X = MagicFormula(*DEFAULT_COEFFICIENTS["x"])
DEFAULT_Y = MagicFormula(*DEFAULT_COEFFICIENTS["y"])
DEFAULT_Z = MagicFormula(*DEFAULT_COEFFICIENTS["z"])


@dataclass(frozen=True)
class MagicFormulaTire:
    """Pure-slip tire from three constant Magic Formula channels.

    F0x(λ) = −x(λ), F0y(α) = −y(α) and M0z(α) = +z(α), so that forces oppose
    the slip and Mz has the sign of α at small slip (report convention).
    All curves are odd and pass through the origin. Its driving side is the
    braking side mirrored: valid for braking only (``driving_data`` False),
    as the report uses it (Section 4.4).
    """

    driving_data: ClassVar[bool] = False

    x: MagicFormula = DEFAULT_X
    y: MagicFormula = DEFAULT_Y
    z: MagicFormula = DEFAULT_Z

    def fx0(self, lam, Fz):
        """F0x(λ) in N, (12)."""
        return -self.x(lam, Fz)

    def fy0(self, alpha, Fz):
        """F0y(α) in N, α in rad, (12)."""
        return -self.y(alpha, Fz)

    def mz0(self, alpha, Fz):
        """M0z(α) in N·m, α in rad, (12)."""
        return self.z(alpha, Fz)

    def stiffness(self, Fz):
        """(Cλ, Cα, Cz) = ((BCD)x, (BCD)y, (BCD)z)·Fz, Section 4.3."""
        return self.x.slope(Fz), self.y.slope(Fz), self.z.slope(Fz)

    def peaks(self, Fz):
        """Peak force magnitudes (Dx·Fz, Dy·Fz) for C ≥ 1, Section 4.3."""
        return self.x.peak(Fz), self.y.peak(Fz)
