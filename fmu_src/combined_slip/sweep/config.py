"""A sweep described in a TOML file: FMU simulation cases and a library grid.

::

    output = "output/sweep"                 # folder of the results, relative to this file

    [simulations]
    kind = "quarter_car"
    fmus = { tire = "../dist/CombinedSlipTireNative.fmu" }
    trajectories = true                     # one Parquet file per case
    batch_size = 1                          # cases per task
    fixed = { initial_speed = 25.0 }        # fields of every case

    [simulations.grid]                      # full factorial, the last axis fastest
    sliding = ["region", "velocity"]
    rho_x = [0.8, 1.0, 1.5]

    [[simulations.cases]]                   # explicit cases, after the grid's
    rho_x = 2.0

    [library_grid]
    parameters = { sliding = "velocity" }
    chunks = [101, 16, 3, 2]                # optional: block size along lambda, alpha, Fz, v

    [library_grid.axes]                     # a list, or start/stop/num (inclusive)
    lambda = { start = -1.0, stop = 1.0, num = 201 }
    alpha = { start = -0.3, stop = 0.3, num = 31 }
    Fz = [2000.0, 4000.0, 6000.0]
    v = [10.0, 20.0]

``kind = "vehicle"`` runs vehicle manoeuvres of the vehicle SSP through
libcosim instead (:mod:`combined_slip.sweep.vehicle_tasks`)::

    [simulations]
    kind = "vehicle"
    fmus = { ssp = "../dist/CombinedSlipVehicle.ssp" }

    [simulations.grid]
    manoeuvre = ["braking_abs", "turn_braking"]
    variant = ["default", "region"]
    rho_x = [1.0, 1.5]
    "driver.brake_torque_front" = [800.0, 1500.0]   # vehicle and driver parameters: quoted keys

Either section may be left out. Relative paths (``output``, ``fmus``, a
``tir_file``) resolve against the folder of the configuration file.
"""

import dataclasses
import tomllib
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..fmi.cosim import build_model
from .cases import TIRE_PARAMETERS, check_fields, grid, model_parameters
from .fmu_tasks import SIMULATIONS
from .library_grid import AXES, TIR_FOLDER, grid_chunks


@dataclasses.dataclass(frozen=True)
class SimulationConfig:
    """FMU simulations: the kind, FMU files by role, the cases, and how to store them."""

    kind: str
    fmus: dict
    cases: list
    trajectories: bool = False
    batch_size: int = 1


@dataclasses.dataclass(frozen=True)
class GridConfig:
    """A library grid: its axes, the FMU parameter values of the model, and the block size."""

    axes: dict
    parameters: dict
    chunks: tuple | None = None


@dataclasses.dataclass(frozen=True)
class SweepConfig:
    """A whole sweep: where results go, and its simulations and grid (either may be None)."""

    output: Path
    simulations: SimulationConfig | None
    library_grid: GridConfig | None


def _table(section, name, known=None):
    """The table ``section``; ValueError if it is none, or has a key not in ``known`` (a misspelt option)."""
    if not isinstance(section, Mapping):
        raise ValueError(f"[{name}] must be a table")
    unknown = [] if known is None else sorted(set(section) - set(known))
    if unknown:
        raise ValueError(f"[{name}] has unknown keys {unknown}; known are {sorted(known)}")
    return section


def _resolve_tir(fields, folder):
    """``fields`` with a relative ``tir_file`` that exists beside the configuration made absolute."""
    name = fields.get("tir_file")
    if isinstance(name, str) and name and not name.startswith("file:") and (folder / name).is_file():
        return fields | {"tir_file": str((folder / name).resolve())}
    return fields


def axis_values(spec, name):
    """An axis from a list of numbers or a ``{start, stop, num}`` table, as a float array."""
    if isinstance(spec, Mapping):
        _table(spec, f"library_grid.axes.{name}", ("start", "stop", "num"))
        if set(spec) != {"start", "stop", "num"} or not isinstance(spec["num"], int) or spec["num"] < 1:
            raise ValueError(f"axis {name}: needs start, stop and a positive integer num, got {dict(spec)}")
        values = np.linspace(float(spec["start"]), float(spec["stop"]), spec["num"])
    elif isinstance(spec, list) and spec and all(isinstance(x, (int, float)) for x in spec):
        values = np.asarray(spec, dtype=np.float64)
    else:
        raise ValueError(f"axis {name}: expected a non-empty list of numbers or start/stop/num, got {spec!r}")
    if not np.all(np.isfinite(values)):
        raise ValueError(f"axis {name}: values must be finite, got {values}")
    return values


def _simulations(section, folder):
    _table(section, "simulations", ("kind", "fmus", "trajectories", "batch_size", "fixed", "grid", "cases"))
    trajectories = section.get("trajectories", False)
    if not isinstance(trajectories, bool):
        raise ValueError(f"simulations.trajectories = {trajectories!r} must be true or false")
    batch_size = section.get("batch_size", 1)
    if not isinstance(batch_size, int) or batch_size < 1:
        raise ValueError(f"simulations.batch_size = {batch_size!r} must be a positive integer")
    fmus = _table(section.get("fmus", {}), "simulations.fmus")
    fixed = dict(_table(section.get("fixed", {}), "simulations.fixed"))
    axes = dict(_table(section.get("grid", {}), "simulations.grid"))
    explicit = section.get("cases", [])
    if not isinstance(explicit, list) or not all(isinstance(case, Mapping) for case in explicit):
        raise ValueError("[[simulations.cases]] must be an array of tables")
    cases = (grid(axes, fixed) if axes else []) + [fixed | dict(case) for case in explicit]
    cases = [_resolve_tir(case, folder) for case in cases]
    if not cases:
        raise ValueError("[simulations] defines no case: give a grid, cases, or both")
    kind = section.get("kind", "quarter_car")
    if kind not in SIMULATIONS:
        raise ValueError(f"simulations.kind = {kind!r} is not one of {sorted(SIMULATIONS)}")
    check_fields(cases, SIMULATIONS[kind].fields)
    paths = {role: (folder / path).resolve() for role, path in fmus.items()}
    missing = [role for role in SIMULATIONS[kind].fmus if role not in paths or not paths[role].is_file()]
    if missing:
        raise ValueError(f"{kind} needs the FMU files of {missing} in [simulations.fmus], got {fmus}")
    return SimulationConfig(
        kind=kind,
        fmus=paths,
        cases=cases,
        trajectories=trajectories,
        batch_size=batch_size,
    )


def _library_grid(section, folder):
    _table(section, "library_grid", ("axes", "parameters", "chunks"))
    axes = _table(section.get("axes", {}), "library_grid.axes", AXES)
    missing = [name for name in AXES if name not in axes]
    if missing:
        raise ValueError(f"[library_grid.axes] misses {missing}")
    chunks = section.get("chunks")
    parameters = _resolve_tir(
        dict(_table(section.get("parameters", {}), "library_grid.parameters", TIRE_PARAMETERS)), folder
    )
    build_model(model_parameters(parameters), TIR_FOLDER)
    values = {name: axis_values(axes[name], name) for name in AXES}
    if chunks is not None:
        if not isinstance(chunks, list):
            raise ValueError(
                f"library_grid.chunks = {chunks!r} must be a list of one block size per axis {AXES}"
            )
        chunks = grid_chunks(tuple(values[name].size for name in AXES), tuple(chunks))
    return GridConfig(axes=values, parameters=parameters, chunks=chunks)


def read_config(path):
    """The :class:`SweepConfig` of a TOML file; ValueError with the reason if it is not valid."""
    path = Path(path)
    with path.open("rb") as file:
        try:
            document = tomllib.load(file)
        except tomllib.TOMLDecodeError as error:
            raise ValueError(f"{path}: {error}") from error
    folder = path.resolve().parent
    _table(document, "top level", ("output", "simulations", "library_grid"))
    output = document.get("output", "sweep_output")
    if not isinstance(output, str):
        raise ValueError(f"output = {output!r} must be a folder name")
    simulations = document.get("simulations")
    library_grid = document.get("library_grid")
    if simulations is None and library_grid is None:
        raise ValueError(f"{path}: needs a [simulations] or a [library_grid] section")
    return SweepConfig(
        output=folder / output,
        simulations=None if simulations is None else _simulations(simulations, folder),
        library_grid=None if library_grid is None else _library_grid(library_grid, folder),
    )
