"""Magic Formula pure-slip curves of a .tir property file.

:class:`TirTire` gives the pure-slip curves of an MF 5.2 (PAC2002, MF-Tyre
5.x) or MF 6.1/6.2 file, read by :func:`~combined_slip.pure_slip.tir_file.read_tir`,
behind the :class:`~combined_slip.pure_slip.PureSlipModel` protocol, and its
Magic Formula in ISO axes (:meth:`TirTire.fx_iso`, :meth:`TirTire.fy_iso`,
:meth:`TirTire.mz_iso` with the per-load factors they use) for models built
on the same file, such as the MF 5.2 combined-slip weighting. The native FMU
has the same curves in C, written with the same formulas in the same order.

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
:mod:`combined_slip.model.combined`. Pure slip is reproduced exactly either way.
"""

import math
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from ..conventions import from_iso, to_iso
from .tir_parameters import EPSILON, TWO_OVER_PI, TirParameters

__all__ = ["EPSILON", "AligningFactors", "LateralFactors", "LongitudinalFactors", "TirTire"]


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


class LongitudinalFactors(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the sgn(κx) factor and LEX
    SH: np.ndarray
    SV: np.ndarray


class LateralFactors(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the sgn(αy) factor and LEY
    K: np.ndarray
    SH: np.ndarray
    SV: np.ndarray


class AligningFactors(NamedTuple):
    B: np.ndarray
    C: float
    D: np.ndarray
    E: np.ndarray  # before the arctan(Bt Ct αt) factor
    SH: np.ndarray
    Br: np.ndarray
    Dr: np.ndarray
    SHf: np.ndarray


class TirTire(TirParameters):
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
    driving_data : bool
        True: the file's longitudinal curve is fitted to driving as well as
        braking (PEX4 and the shifts make the sides differ), so the combined
        model uses it as it is by default.
    """

    def __repr__(self):
        return f"TirTire({self.path!r}, shifts={self.shifts})"

    @property
    def coefficients(self):
        """The file's coefficients used by the curves, absent ones at their defaults (read-only)."""
        return MappingProxyType(self._c)

    # Per-load factors and the curves in ISO axes: the Magic Formula as Pacejka
    # writes it, public for models built on the same file (MagicFormulaCombined).

    def load(self, Fz):
        """Fz ≥ 0 (Fz < 0 taken as 0) and dfz, (4.E2a)."""
        Fz = np.asarray(Fz, dtype=float)
        Fz = np.where(Fz < 0.0, 0.0, Fz)
        fz0 = self.nominal_load
        return Fz, (Fz - fz0) / fz0

    def longitudinal_factors(self, Fz):
        """Bx, Cx, Dx, Ex (base), SHx, SVx of (4.E11)-(4.E18)."""
        c = self._c
        Fz, dfz = self.load(Fz)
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
        return LongitudinalFactors(B, C, D, E, SH, SV)

    def lateral_factors(self, Fz):
        """By, Cy, Dy, Ey (base), Ky, SHy, SVy of (4.E21)-(4.E30), γ = 0."""
        c = self._c
        Fz, dfz = self.load(Fz)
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
        return LateralFactors(B, C, D, E, K, SH, SV)

    def aligning_factors(self, Fz, lateral):
        """Bt, Ct, Dt, Et (base), SHt and Br, Dr, SHf of (4.E33)-(4.E49), γ = 0."""
        c = self._c
        Fz, dfz = self.load(Fz)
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
        return AligningFactors(B, C, D, E, SH, Br, Dr, SHf)

    def fx_iso(self, kappa, Fz):
        """Fx0(κ), (4.E9)-(4.E10), (4.E14)."""
        x = self.longitudinal_factors(Fz)
        kx = kappa + x.SH
        E = _clamp_curvature(x.E * (1.0 - self._c["PEX4"] * _sign(kx)) * self._c["LEX"])
        return _magic(x.B, x.C, x.D, E, kx) + x.SV

    def fy_iso_from_factors(self, alpha_iso, y):
        """Fy0(α*) from the lateral factors ``y`` of :meth:`lateral_factors`, (4.E19)-(4.E20)."""
        ay = np.tan(alpha_iso) + y.SH
        E = _clamp_curvature(y.E * (1.0 - self._c["PEY3"] * _sign(ay)) * self._c["LEY"])
        return _magic(y.B, y.C, y.D, E, ay) + y.SV

    def fy_iso(self, alpha_iso, Fz):
        """Fy0(α*), α* = tan α, (4.E19)-(4.E20), (4.E24)."""
        return self.fy_iso_from_factors(alpha_iso, self.lateral_factors(Fz))

    def mz_iso(self, alpha_iso, Fz):
        """Mz0 = −t·Fy0 + Mzr, (4.E31)-(4.E35)."""
        y = self.lateral_factors(Fz)
        z = self.aligning_factors(Fz, y)
        fy = self.fy_iso_from_factors(alpha_iso, y)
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
        return from_iso(kappa, 0.0, self.fx_iso(kappa, Fz), 0.0, 0.0)[2]

    def fy0(self, alpha, Fz):
        """Pure lateral force F0y(α) in N, α in rad."""
        alpha_iso = to_iso(0.0, np.asarray(alpha, dtype=float), 0.0, 0.0, 0.0)[1]
        return from_iso(0.0, alpha_iso, 0.0, self.fy_iso(alpha_iso, Fz), 0.0)[3]

    def mz0(self, alpha, Fz):
        """Pure aligning moment M0z(α) in N·m, α in rad."""
        alpha_iso = to_iso(0.0, np.asarray(alpha, dtype=float), 0.0, 0.0, 0.0)[1]
        return from_iso(0.0, alpha_iso, 0.0, 0.0, self.mz_iso(alpha_iso, Fz))[4]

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
        x = self.longitudinal_factors(Fz)
        Ex = _clamp_curvature(x.E * (1.0 - c["PEX4"] * _sign(x.SH)) * c["LEX"])
        c_lambda = _magic_slope(x.B, x.C, x.D, Ex, x.SH)

        y = self.lateral_factors(Fz)
        Ey = _clamp_curvature(y.E * (1.0 - c["PEY3"] * _sign(y.SH)) * c["LEY"])
        fy_slope = _magic_slope(y.B, y.C, y.D, Ey, y.SH)
        fy_zero = _magic(y.B, y.C, y.D, Ey, y.SH) + y.SV

        z = self.aligning_factors(Fz, y)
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
        x = self.longitudinal_factors(Fz)
        y = self.lateral_factors(Fz)
        return (
            np.abs(x.D) * (1.0 if x.C >= 1.0 else math.sin(0.5 * math.pi * x.C)),
            np.abs(y.D) * (1.0 if y.C >= 1.0 else math.sin(0.5 * math.pi * y.C)),
        )

    def offsets(self, Fz):
        """(F0x(0), F0y(0), M0z(0)) of the curves as evaluated; zero with shifts=False."""
        return self.fx0(0.0, Fz), self.fy0(0.0, Fz), self.mz0(0.0, Fz)
