"""What the constant Magic Formula's coefficients must be, and the default tire's, without numpy.

:class:`~combined_slip.pure_slip.MagicFormula` checks its coefficients with
:data:`COEFFICIENT_RULES`, and the FMU parameters Bx ... Ez carry the same
rules and start at :data:`DEFAULT_COEFFICIENTS`; the pythonfmu FMU reads both
from here.
"""

from typing import NamedTuple

from ..model.rules import CURVATURE, POSITIVE

COEFFICIENT_RULES = {"B": POSITIVE, "C": POSITIVE, "D": POSITIVE, "E": CURVATURE}


class Coefficients(NamedTuple):
    """(B, C, D, E) of one Magic Formula channel, D per unit load."""

    B: float
    C: float
    D: float
    E: float


# A passenger-car tire on dry asphalt. The longitudinal channel is the
# classic dry-tarmac set (Cλ = 19 Fz, peak at λ ≈ 0.18); the lateral one gives
# Cα = 13.6 Fz/rad with its peak μ = 0.95 at α ≈ 9.7°; the aligning channel
# gives a pneumatic trail of 20 mm at small α (contact half-length a = 3Cz/Cα
# = 61 mm, (142)) and a peak of 15 mm·Fz at α ≈ 4.7°, changing sign near 17°.
DEFAULT_COEFFICIENTS = {
    "x": Coefficients(B=10.0, C=1.9, D=1.0, E=0.97),
    "y": Coefficients(B=11.0, C=1.3, D=0.95, E=-1.0),
    "z": Coefficients(B=8.0, C=2.3, D=0.015, E=-2.0),
}
