"""Adhesion/sliding partition of the brush model, Sections 2 and 3.1.

Functions of the normalised slip ψ (33), taken as saturated at 1: every
expression below is written for partial sliding and reaches its
full-sliding value at ψ = 1.
"""

from .settings import FRICTION_MODELS
from .slips import unit_vector


def adhesion_denominator(psi, rho):
    """p(ψ) = 3ρ(1 − ψ)² + ψ(3 − 2ψ), the denominator of (70)-(71).

    p(0) = 3ρ and p(1) = 1; it has no root in [0, 1] for ρ > 0 (Remark 3).
    """
    # Expanded about ψ = 0: 3ρ + (3 − 6ρ)ψ + (3ρ − 2)ψ².
    return 3.0 * rho + psi * ((3.0 - 6.0 * rho) + (3.0 * rho - 2.0) * psi)


def sliding_fraction(psi, rho):
    """Share θ of a pure-slip force carried by sliding friction, (70).

    Parameters
    ----------
    psi : array_like
        Normalised pure slip ψ(σx, 0) or ψ(0, σy), (33), saturated at 1.
    rho : float or array_like
        Ratio μa/μs of adhesive to sliding friction, > 0 (Property 3).

    Returns
    -------
    ndarray
        θ in [0, 1]; exactly 1 at ψ = 1.
    """
    return psi * (3.0 - 2.0 * psi) / adhesion_denominator(psi, rho)


def adhesion_fraction(psi, rho):
    """1 − θ, the share carried by adhesion, (71)."""
    return 3.0 * rho * (1.0 - psi) ** 2 / adhesion_denominator(psi, rho)


def sliding_load_fraction(psi):
    """Fsz/Fz = ψ²(3 − 2ψ), the normal load on the sliding region, (39), (49)."""
    return psi * psi * (3.0 - 2.0 * psi)


def adhesive_trail(psi, half_length):
    """t'a = (a/3)(4ψ − 1), the arm of the adhesive lateral force, (65a), (87)."""
    return half_length * (4.0 * psi - 1.0) / 3.0


def sliding_torque_polynomial(psi):
    """ψ³(10 − 15ψ + 6ψ²), the load integral of M''sz in (62)."""
    return psi * psi * psi * (10.0 - 15.0 * psi + 6.0 * psi * psi)  # products: a power costs far more


def sliding_direction(cos_beta, sin_beta, mu_x, mu_y, friction):
    """(cos βf, sin βf), the angle that sets the sliding force, (48)-(50).

    Parameters
    ----------
    cos_beta, sin_beta : array_like
        Direction of the slip velocity, (4).
    mu_x, mu_y : array_like
        Sliding friction coefficients (or any common multiple of them), > 0.
    friction : {"collinear", "projection", "mdr"}
        ``"collinear"``: β⁻ with tan β⁻ = (μsx/μsy) tan β, force anti-parallel
        to the slip velocity, (41)-(42). ``"projection"``: βf = β, (47).
        ``"mdr"``: β' with tan β' = (μsy/μsx) tan β, maximum dissipation
        rate, (44)-(45).
    """
    if friction == "projection":
        return cos_beta, sin_beta
    if friction == "collinear":
        wx, wy = mu_y * cos_beta, mu_x * sin_beta
    elif friction == "mdr":
        wx, wy = mu_x * cos_beta, mu_y * sin_beta
    else:
        raise ValueError(f"friction must be one of {FRICTION_MODELS}, got {friction!r}")
    cos_f, sin_f, _ = unit_vector(wx, wy)
    return cos_f, sin_f
