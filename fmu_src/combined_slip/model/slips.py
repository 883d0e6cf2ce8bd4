"""Slip definitions, translations and the equivalent pure slips, (5), (7), (143)-(158).

Inputs are the longitudinal slip λ = κx = (vx − vc)/vx, (5b) and (6), and the
slip angle α in rad, with |λ| ≤ 1 and |α| ≤ π/2. Braking and left-hand
cornering give positive slip. The brush model works in the slip σ = v̄s/vc,
(5a), which is infinite at wheel lock, so everything here is written in
forms that stay finite at λ = 1: the translation (7a) is used as
σ̄ = s̄ / ((1 − λ) cos α), with s̄ = (λ cos α, sin α) from (7c) (errata 5), and
the normalised slip (33) as ψ = N/D with N = √((λ cos α/σx°)² + (sin α/σy°)²)
and D = (1 − λ) cos α, (144).

Equivalent pure slips come as λ0, the longitudinal pure slip for the F0x(λ)
curve, and :class:`LateralPureSlip` (α0 with sin α0 and cos α0), the slip
angle for the F0y(α) and M0z(α) curves. Where a velocity-invariant or
region-invariant pure slip falls outside the range of a pure-slip curve
(errata 4; λ0 ∉ [−1, 1] or |sin α0| > 1), it is saturated at the end of that
range: λ0 = ±1 (locked or spinning wheel) and α0 = ±π/2. Those pure slips
are already fully sliding, so the saturation holds the sliding friction at
its value at the end of the measured curve and keeps every force continuous.
"""

from typing import NamedTuple

import numpy as np

from .settings import SAFE_NORMS


class Kinematics(NamedTuple):
    """Slip quantities of a combined slip (λ, α) shared by all the properties."""

    lam: np.ndarray
    cos_alpha: np.ndarray
    sin_alpha: np.ndarray
    slip_x: np.ndarray  # λ cos α, (7c)
    numerator: np.ndarray  # N of ψ = N/D
    denominator: np.ndarray  # D = (1 − λ) cos α
    partial: np.ndarray  # ψ < 1, (144)
    psi: np.ndarray  # ψ saturated at 1, (33)
    sigma_x: np.ndarray  # σx where partial, else 0, (143a)
    sigma_y: np.ndarray  # σy where partial, else 0, (143b)
    slip_speed: np.ndarray  # |s̄| = vs/v, (128)
    cos_beta: np.ndarray  # slip-velocity direction, (4); 0 at zero slip
    sin_beta: np.ndarray


class LateralPureSlip(NamedTuple):
    """An equivalent pure slip angle α0 for F0y and M0z, with its sine and cosine."""

    alpha0: np.ndarray
    sin_alpha0: np.ndarray
    cos_alpha0: np.ndarray


def cos_sin(alpha):
    """(cos α, sin α) from t = tan(α/2), which is cheaper than cos and sin apart."""
    t = np.tan(0.5 * alpha)
    t2 = t * t
    inverse = 1.0 / (1.0 + t2)
    return (1.0 - t2) * inverse, 2.0 * t * inverse


def norm(x, y):
    """|(x, y)|: √(x² + y²), or ``hypot`` where that is outside :data:`SAFE_NORMS`.

    The squares underflow to 0 for components below about 1e-154, which would
    turn a tiny slip into no slip; ``hypot`` does not, but it is slower, so it
    only takes the few points that need it.
    """
    x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    result = np.sqrt(x * x + y * y)
    unsafe = ~((result >= SAFE_NORMS[0]) & (result <= SAFE_NORMS[1]))
    if unsafe.any():
        result = np.array(result)
        result[unsafe] = np.hypot(x[unsafe], y[unsafe])
    return result


def unit_vector(x, y):
    """(x, y)/|(x, y)| with its norm (:func:`norm`), and (0, 0) where the vector is zero."""
    norm_xy = norm(x, y)
    divisor = norm_xy + (norm_xy == 0.0)  # a quotient, not a reciprocal: 1/norm overflows if subnormal
    return x / divisor, y / divisor, norm_xy


def saturated_ratio(numerator, denominator):
    """min(numerator/denominator, 1) for numerator, denominator ≥ 0, not both 0.

    The normalised slips (33) are ratios whose denominators vanish at wheel
    lock or at α = ±π/2, where the slip is fully sliding; written as
    n / max(n, d) they stay finite and saturate at 1, the full-sliding value.
    """
    return numerator / np.maximum(numerator, denominator)


def kinematics(lam, alpha, limit_x, limit_y):
    """Combined-slip quantities for slip (λ, α) and limit slips (σx°, σy°), (4), (7), (33), (143)-(144)."""
    lam = np.asarray(lam, dtype=float)
    cos_alpha, sin_alpha = cos_sin(np.asarray(alpha, dtype=float))
    slip_x = lam * cos_alpha
    numerator = norm(slip_x / limit_x, sin_alpha / limit_y)
    denominator = (1.0 - lam) * cos_alpha
    partial = numerator < denominator
    saturating_denominator = np.maximum(numerator, denominator)
    adhesion_slip_factor = partial / saturating_denominator  # σ = s̄·factor where partial, else 0
    cos_beta, sin_beta, slip_speed = unit_vector(slip_x, sin_alpha)
    return Kinematics(
        lam=lam,
        cos_alpha=cos_alpha,
        sin_alpha=sin_alpha,
        slip_x=slip_x,
        numerator=numerator,
        denominator=denominator,
        partial=partial,
        psi=numerator / saturating_denominator,  # exactly 1 at full sliding
        sigma_x=slip_x * adhesion_slip_factor,
        sigma_y=sin_alpha * adhesion_slip_factor,
        slip_speed=slip_speed,
        cos_beta=cos_beta,
        sin_beta=sin_beta,
    )


def normalised_slip_direction(kin, limit_x, limit_y):
    """(cos β°, sin β°), the direction of the normalised slip, (34), (162)-(163); both ≥ 0."""
    cos_n, sin_n, _ = unit_vector(np.abs(kin.slip_x) / limit_x, np.abs(kin.sin_alpha) / limit_y)
    return cos_n, sin_n


def pure_normalised_slip_x(lam0, limit_x):
    """ψ(σ0x, 0) = |σ0x|/σx° for σ0x = λ0/(1 − λ0), saturated at 1, (33), (151a)."""
    return saturated_ratio(np.abs(lam0), limit_x * (1.0 - lam0))


def pure_normalised_slip_y(sin_alpha0, cos_alpha0, limit_y):
    """ψ(0, σ0y) = |tan α0|/σy°, saturated at 1, (33), (151b)."""
    return saturated_ratio(np.abs(sin_alpha0), limit_y * cos_alpha0)


def _lateral_pure_slip(opposite, adjacent):
    """LateralPureSlip with tan α0 = opposite/adjacent (adjacent ≥ 0).

    0/0, which the deformation-invariant slip meets at wheel lock with α = 0,
    gives α0 = 0: the limit along α = 0. With :func:`norm` and quotients a
    subnormal α at wheel lock still gives α0 = ±π/2 with sin α0 = ±1.
    """
    norm_oa = norm(opposite, adjacent)
    degenerate = norm_oa == 0.0
    divisor = norm_oa + degenerate
    sin_alpha0, cos_alpha0 = opposite / divisor, (adjacent + degenerate) / divisor
    return LateralPureSlip(np.arctan2(opposite, adjacent), sin_alpha0, cos_alpha0)


def _lateral_pure_slip_from_sine(sin0):
    """LateralPureSlip with sin α0 given, |sin α0| ≤ 1."""
    cos0 = np.sqrt(1.0 - sin0 * sin0)
    return LateralPureSlip(np.arctan2(sin0, cos0), sin0, cos0)


def deformation_invariant_slip_x(kin):
    """λ0 = λ, the bristle deformation of (λ, α) in pure braking, (149a), (150a)."""
    return kin.lam


def deformation_invariant_slip_y(kin):
    """α0 with tan α0 = tan α/(1 − λ), (149b), (150b); ±π/2 at wheel lock."""
    return _lateral_pure_slip(kin.sin_alpha, kin.denominator)


def region_invariant_slip_x(kin, limit_x):
    """λ0 for σ0x = σx°ψ sgn λ, the adhesion region of (λ, α), (77a), (153a).

    On the driving side σ0x < −1/2 would need λ0 < −1, so λ0 saturates at −1
    there (module docstring).
    """
    region_slip = limit_x * kin.numerator  # σ0x·D = σx°·ψ·D
    braking = region_slip / (kin.denominator + region_slip)
    driving = region_slip / np.maximum(kin.denominator - region_slip, region_slip)
    return braking * (kin.lam > 0.0) - driving * (kin.lam < 0.0)


def region_invariant_slip_y(kin, limit_y):
    """α0 for σ0y = σy°ψ sgn α, the adhesion region of (λ, α), (77b), (153b)."""
    return _lateral_pure_slip(np.copysign(limit_y * kin.numerator, kin.sin_alpha), kin.denominator)


def _velocity_invariant_magnitude(kin, speed_ratio):
    """min((v/v0)|s̄|, 1), the magnitude of the velocity-invariant pure slips (155)."""
    return np.minimum(speed_ratio * kin.slip_speed, 1.0)


def velocity_invariant_slip_x(kin, speed_ratio):
    """λ0 = (v/v0)|s̄| sgn λ, the slip-velocity magnitude of (λ, α) at v0, (155a).

    ``speed_ratio`` is v/v0; λ0 saturates at ±1 (module docstring).
    """
    return np.sign(kin.lam) * _velocity_invariant_magnitude(kin, speed_ratio)


def velocity_invariant_slip_y(kin, speed_ratio):
    """α0 with sin α0 = (v/v0)|s̄| sgn α, saturated at ±π/2, (155b)."""
    return _lateral_pure_slip_from_sine(
        np.copysign(_velocity_invariant_magnitude(kin, speed_ratio), kin.sin_alpha)
    )


def velocity_component_invariant_slip_x(kin, speed_ratio):
    """λ0 = (v/v0) λ cos α, the longitudinal slip velocity of (λ, α) at v0, (158a)."""
    return np.clip(speed_ratio * kin.slip_x, -1.0, 1.0)


def velocity_component_invariant_slip_y(kin, speed_ratio):
    """α0 with sin α0 = (v/v0) sin α, the lateral slip velocity at v0, (158b)."""
    return _lateral_pure_slip_from_sine(np.clip(speed_ratio * kin.sin_alpha, -1.0, 1.0))
