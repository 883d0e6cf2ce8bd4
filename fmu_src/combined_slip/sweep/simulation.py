"""What a kind of FMU simulation declares to the sweep."""

import dataclasses
from collections.abc import Callable


@dataclasses.dataclass(frozen=True)
class Simulation:
    """A kind of FMU simulation that a case can run.

    ``fmus`` are the roles of the files it needs (shipped to every worker
    once), ``fields`` the case fields it accepts and ``results`` the scalar
    columns of its rows. ``run(case, fmu_folders)`` returns (results,
    trajectory): a dict of the ``results`` scalars and a dict of equally long
    1-d arrays.
    """

    fmus: tuple
    fields: frozenset
    results: tuple
    run: Callable
