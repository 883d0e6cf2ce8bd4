"""Run a sweep from a TOML file.

    python -m combined_slip.sweep CONFIG.toml [--scheduler ADDRESS | --workers N | --serial] [--output DIR]

By default an embedded LocalCluster with one single-threaded worker process
per core runs the sweep; ``--scheduler tcp://host:8786`` runs it on an
existing Dask cluster instead (the workers need this package, and, for
trajectories and grids, the output folder), and ``--serial`` runs it in
this process without Dask. Writes ``cases.parquet`` (one row per case,
failed cases with their error), ``trajectories/`` and ``grid.zarr`` into
the output folder. See :mod:`combined_slip.sweep.config` for the file.
"""

import argparse
import contextlib
import os
import sys
import time
from pathlib import Path

from ..extras import command_line, require

PROGRAM = "python -m combined_slip.sweep"
with command_line(PROGRAM):  # before the imports that need the extra: one line, not their traceback
    require("the sweep", "dask", "distributed", "pandas", "pyarrow", "zarr")

from .config import read_config  # noqa: E402
from .library_grid import write_grid  # noqa: E402
from .run import run_cases  # noqa: E402


@contextlib.contextmanager
def dask_client(scheduler=None, workers=None, serial=False):
    """A Client of ``scheduler``, or of a LocalCluster with ``workers`` processes; None if serial."""
    if serial:
        yield None
        return
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler)
        except (OSError, TimeoutError) as error:
            raise ConnectionError(f"cannot reach the Dask scheduler at {scheduler}: {error}") from error
        with client:
            yield client
        return
    with (
        LocalCluster(
            n_workers=workers or os.cpu_count(), threads_per_worker=1, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client


def run_simulations(simulations, output, client, progress):
    """Run the configured cases and write ``cases.parquet``; returns the result table."""
    trajectory_folder = output / "trajectories" if simulations.trajectories else None
    start = time.perf_counter()
    table = run_cases(
        simulations.cases,
        simulations.fmus,
        kind=simulations.kind,
        client=client,
        trajectory_folder=trajectory_folder,
        batch_size=simulations.batch_size,
        progress=progress,
    )
    elapsed = time.perf_counter() - start
    path = output / "cases.parquet"
    table.to_parquet(path, index=False)
    failed = table[table["error"].notna()]
    print(f"{simulations.kind}: {len(table)} cases, {len(failed)} failed, {elapsed:.1f} s -> {path}")
    for case, error in zip(failed["case"], failed["error"], strict=True):
        print(f"  case {case} failed: {error}")
    if trajectory_folder is not None:
        print(f"  trajectories -> {trajectory_folder}")
    return table


def run_library_grid(library_grid, output, client, progress):
    """Evaluate the configured grid into ``grid.zarr``; returns its Zarr group."""
    path = output / "grid.zarr"
    start = time.perf_counter()
    group = write_grid(
        path,
        library_grid.axes,
        library_grid.parameters,
        library_grid.chunks,
        client=client,
        progress=progress,
    )
    shape = " x ".join(str(group[name].shape[0]) for name in ("lambda", "alpha", "Fz", "v"))
    print(f"library grid: {shape} points, {time.perf_counter() - start:.1f} s -> {path}")
    return group


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("config", type=Path, help="the sweep's TOML file")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786")
    where.add_argument(
        "--workers", type=int, help="worker processes of the embedded cluster (default: one per core)"
    )
    where.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--output", type=Path, help="output folder (default: the configuration's `output`)")
    parser.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="progress bar (default: on a terminal)",
    )
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers {args.workers} must be at least 1")
    try:
        config = read_config(args.config)
    except (OSError, ValueError) as error:
        parser.error(str(error))
    output = (args.output or config.output).resolve()
    output.mkdir(parents=True, exist_ok=True)
    progress = sys.stdout.isatty() if args.progress is None else args.progress
    results = {}
    try:
        with dask_client(args.scheduler, args.workers, args.serial) as client:
            if config.simulations is not None:
                results["cases"] = run_simulations(config.simulations, output, client, progress)
            if config.library_grid is not None:
                results["library_grid"] = run_library_grid(config.library_grid, output, client, progress)
    except ConnectionError as error:
        parser.error(str(error))
    return results


if __name__ == "__main__":
    main()
