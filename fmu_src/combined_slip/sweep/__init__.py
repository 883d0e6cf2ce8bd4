"""Parameter and manoeuvre studies on Dask, from a laptop to a cluster.

Two kinds of work:

* **FMU simulations** (:func:`run_cases`): every case (FMU parameters,
  manoeuvre and vehicle fields, e.g. from :func:`grid`) runs the quarter-car
  master loop with the native tire FMU under fmpy, and becomes one row of a
  tidy pandas table with its scalar results, or its error; trajectories go
  to one Parquet file per case. Each FMU is shipped to and extracted on a
  worker once (:class:`FmuPlugin`), not per case. With ``kind="vehicle"``
  a case is a manoeuvre of the vehicle SSP (variant, ρ, start speed, tire
  setup or ``.tir``, any vehicle or driver parameter) run by libcosim in a
  child process of the worker (:mod:`~combined_slip.sweep.vehicle_tasks`),
  the archive shipped once per worker in the same way.
* **Library grids** (:func:`write_grid`): the numpy model over λ × α × Fz × v
  as Dask arrays, one ``map_blocks`` call per block, stored chunk by chunk
  in Zarr, so the grid may be far larger than memory.

Without a client everything runs serially in this process (the reference);
with a ``distributed.Client`` — an embedded ``LocalCluster`` or a scheduler
address — the same calls run on its workers and return the same table. The
command line ``python -m combined_slip.sweep CONFIG.toml`` runs a sweep
described in a TOML file (:mod:`combined_slip.sweep.config`).

This subpackage needs the ``sweep`` extra (``pip install -e ".[sweep]"``);
the rest of ``combined_slip`` does not import it.
"""

import importlib

# The public names and their modules, imported on first use: the package imports without the sweep extra,
# so that its command line can say what is missing instead of failing on an import.
_EXPORTS = {
    "SIMULATIONS": "fmu_tasks",
    "FmuPlugin": "fmu_tasks",
    "Simulation": "fmu_tasks",
    "grid": "cases",
    "grid_arrays": "library_grid",
    "read_config": "config",
    "read_trajectories": "run",
    "run_cases": "run",
    "write_grid": "library_grid",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
