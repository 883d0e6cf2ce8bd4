"""FMU simulations as tasks: each FMU extracted once per process, one master loop per case.

A task gets FMUs by their digest, never by path: :class:`FmuPlugin` ships
the bytes of each FMU once to every worker (also to workers that join
later) and extracts them there, and :func:`local_extraction` does the same
in this process for a serial run. Every case then only instantiates the FMU
from the extracted folder, with the model description read once. An SSP
archive is shipped the same way but kept whole, as one file, since its
masters open the archive itself.

A kind of simulation is a :class:`Simulation` in :data:`SIMULATIONS`: the
FMU roles it needs, the case fields it accepts, the scalar results it
returns, and a function ``run(case, fmu_folders) -> (results, trajectory)``:
``"quarter_car"`` (the quarter-car loop under fmpy, here) and ``"vehicle"``
(the vehicle SSP under libcosim, :mod:`~combined_slip.sweep.vehicle_tasks`).
"""

import contextlib
import dataclasses
import hashlib
import io
import math
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from distributed import WorkerPlugin

from ..fmi.fmpy_tire import FmuTire
from ..vehicle import quarter_car  # the quarter-car master loop
from .cases import TIRE_PARAMETERS, tire_parameters
from .simulation import Simulation
from .vehicle_tasks import VEHICLE_MANOEUVRES

_extracted = {}  # digest -> folder of this process's extraction
_descriptions = {}  # folder -> its model description, read once
_extractions = 0


def fmu_digest(data):
    """Content digest naming an FMU's bytes (the first 16 hex digits of SHA-256)."""
    return hashlib.sha256(data).hexdigest()[:16]


def is_ssp(data):
    """Whether the archive ``data`` is an SSP (it has a SystemStructure.ssd), not an FMU."""
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        return "SystemStructure.ssd" in archive.namelist()


def extract_fmu(digest, data, root):
    """Folder of the FMU ``data`` named ``digest``, extracted under ``root`` unless this process has it.

    An SSP is written whole instead, as ``root/digest/system.ssp``, and that file is returned.
    """
    global _extractions
    from fmpy import extract, read_model_description

    location = _extracted.get(digest)
    if location is not None and location.exists():
        return location
    folder = Path(root) / digest
    if is_ssp(data):
        folder.mkdir(parents=True, exist_ok=True)
        location = folder / "system.ssp"
        location.write_bytes(data)
    else:
        location = folder
        extract(io.BytesIO(data), folder)
        _descriptions[folder] = read_model_description(folder)
    _extracted[digest] = location
    _extractions += 1
    return location


def extracted_fmu(digest):
    """Folder of an FMU (file of an SSP) extracted in this process; RuntimeError if it was never shipped."""
    location = _extracted.get(digest)
    if location is None or not location.exists():
        raise RuntimeError(f"FMU {digest} was not extracted in this process; register FmuPlugin first")
    return location


def extraction_count():
    """How many FMUs this process has extracted (once per FMU, whatever the number of cases)."""
    return _extractions


class FmuPlugin(WorkerPlugin):
    """Ships FMUs to every worker and extracts each there once, into the worker's local directory.

    Parameters
    ----------
    fmus : dict of str to bytes
        Digest (:func:`fmu_digest`) -> the FMU file's bytes.
    """

    idempotent = True  # registering the same FMUs again keeps the workers' extractions

    def __init__(self, fmus):
        self.fmus = dict(fmus)
        self.name = "combined-slip-fmus-" + "-".join(sorted(self.fmus))

    def setup(self, worker):
        root = Path(worker.local_directory) / "fmus"
        for digest, data in self.fmus.items():
            extract_fmu(digest, data, root)


@contextlib.contextmanager
def local_extraction(fmus):
    """Extract ``fmus`` (digest -> bytes) in this process for the duration of the block."""
    with tempfile.TemporaryDirectory(prefix="combined-slip-fmus-") as root:
        shadowed = {digest: _extracted.pop(digest) for digest in fmus if digest in _extracted}
        try:
            for digest, data in fmus.items():
                extract_fmu(digest, data, root)
            yield
        finally:
            for digest in fmus:
                _descriptions.pop(_extracted.pop(digest, None), None)
            _extracted.update(shadowed)


def point_mass_path(trajectory, mass, slip_angle, step):
    """Heading and lateral offset of the quarter mass if the tire's force across its travel bent its path.

    The quarter car runs straight at a fixed slip angle α; the component of
    the tire force across the direction of travel, Fy cos α − Fx sin α, would
    turn a point mass ``mass`` at the rate (F⊥/m)/v. Integrated with the
    master's step, this gives the heading (rad) and the lateral offset (m, y
    to the right) at each communication point: how much the braking tire
    still turns the car.
    """
    across = (trajectory.Fy * math.cos(slip_angle) - trajectory.Fx * math.sin(slip_angle)) / mass
    speed = trajectory.speed
    heading_rate = np.divide(across, speed, out=np.zeros_like(across), where=speed > 0.0)
    heading = np.cumsum(step * heading_rate)
    offset = np.cumsum(step * speed * np.sin(heading))
    return heading, offset


MANOEUVRE_FIELDS = frozenset(field.name for field in dataclasses.fields(quarter_car.Manoeuvre))
CAR_FIELDS = frozenset(field.name for field in dataclasses.fields(quarter_car.QuarterCar))
MAX_STEPS = 1e7  # a bound on one case's master loop: minutes, not days
QUARTER_CAR_RESULTS = (
    "stopped",
    "stopping_distance",
    "stopping_time",
    "peak_Fx",
    "peak_Fy",
    "peak_Mz",
    "min_Fz",
    "max_Fz",
    "heading_change",
    "lateral_offset",
)


def quarter_car_results(trajectory, car, manoeuvre):
    """Scalar results of a quarter-car run and its trajectory with the point-mass path added.

    A run that reached ``max_time`` while still moving did not stop: ``stopped``
    is False and its stopping distance and time are NaN, not those of a stop.
    """
    mass = car.sprung_mass + car.unsprung_mass
    heading, offset = point_mass_path(trajectory, mass, manoeuvre.slip_angle, manoeuvre.step)
    end_time = float(trajectory.time[-1] + manoeuvre.step)
    stopped = end_time < manoeuvre.max_time  # the loop ends at max_time only if the speed stayed up
    results = {
        "stopped": stopped,
        "stopping_distance": trajectory.stopping_distance if stopped else math.nan,
        "stopping_time": end_time if stopped else math.nan,
        "peak_Fx": float(np.max(np.abs(trajectory.Fx))),
        "peak_Fy": float(np.max(np.abs(trajectory.Fy))),
        "peak_Mz": float(np.max(np.abs(trajectory.Mz))),
        "min_Fz": float(np.min(trajectory.Fz)),
        "max_Fz": float(np.max(trajectory.Fz)),
        "heading_change": float(heading[-1]),
        "lateral_offset": float(offset[-1]),
    }
    return results, trajectory._asdict() | {"heading": heading, "lateral_offset": offset}


def simulate_quarter_car(case, fmus):
    """Quarter-car braking (:func:`combined_slip.vehicle.quarter_car.run`) with the FMU ``fmus["tire"]``."""
    manoeuvre = quarter_car.Manoeuvre(
        **{name: value for name, value in case.items() if name in MANOEUVRE_FIELDS}
    )
    car = quarter_car.QuarterCar(**{name: value for name, value in case.items() if name in CAR_FIELDS})
    if manoeuvre.controller not in ("locked", "slip"):
        raise ValueError(f"controller = {manoeuvre.controller!r} must be 'locked' or 'slip'")
    if not (manoeuvre.step > 0.0 and math.isfinite(manoeuvre.max_time)):
        raise ValueError(
            f"step = {manoeuvre.step!r} must be > 0 and max_time = {manoeuvre.max_time!r} finite"
        )
    if not (manoeuvre.initial_speed > manoeuvre.stop_speed and manoeuvre.max_time > 0.0):
        raise ValueError(
            f"the manoeuvre ends before its first step: initial_speed = {manoeuvre.initial_speed!r} must be "
            f"> stop_speed = {manoeuvre.stop_speed!r} and max_time = {manoeuvre.max_time!r} > 0"
        )
    if manoeuvre.max_time / manoeuvre.step > MAX_STEPS:
        raise ValueError(
            f"max_time / step = {manoeuvre.max_time / manoeuvre.step:.3g} steps is more than {MAX_STEPS:.0e}"
        )
    messages = []
    tire = FmuTire(
        fmus["tire"],
        tire_parameters(case),
        logger=lambda status, category, message: messages.append(message),
        description=_descriptions.get(fmus["tire"]),
    )
    try:
        trajectory = quarter_car.run(tire, car, manoeuvre)
    except Exception as error:
        logged = "; ".join(messages[-3:])
        raise RuntimeError(f"{error} The FMU logged: {logged}" if logged else str(error)) from error
    finally:
        tire.close()
    return quarter_car_results(trajectory, car, manoeuvre)


QUARTER_CAR = Simulation(
    fmus=("tire",),
    fields=frozenset(TIRE_PARAMETERS) | MANOEUVRE_FIELDS | CAR_FIELDS,
    results=QUARTER_CAR_RESULTS,
    run=simulate_quarter_car,
)

SIMULATIONS = {"quarter_car": QUARTER_CAR, "vehicle": VEHICLE_MANOEUVRES}


def trajectory_path(folder, case):
    """File of case number ``case``'s trajectory in ``folder``."""
    return Path(folder) / f"case-{case:06d}.parquet"


def write_trajectory(folder, case, trajectory):
    """One case's trajectory as a Parquet file, with a ``case`` column, so the folder reads as one table."""
    import pandas as pd

    table = pd.DataFrame({"case": np.full(len(trajectory["time"]), case, dtype=np.int64)} | trajectory)
    table.to_parquet(trajectory_path(folder, case), index=False)


def run_case(case_number, case, kind, fmus, trajectory_folder=None):
    """One result row: ``case``, the simulation's results, and ``error`` (None, or the failure's message).

    ``fmus`` maps the simulation's FMU roles to digests extracted in this process.
    Any failure of the case becomes its row's error, so one bad case never stops a sweep.
    """
    try:
        folders = {role: extracted_fmu(digest) for role, digest in fmus.items()}
        results, trajectory = SIMULATIONS[kind].run(case, folders)
        if trajectory_folder is not None:
            write_trajectory(trajectory_folder, case_number, trajectory)
    except Exception as error:
        return {"case": case_number, "error": f"{type(error).__name__}: {error}"}
    return {"case": case_number} | results | {"error": None}


def run_batch(batch, kind, fmus, trajectory_folder=None):
    """Result rows of a list of (case number, case): the task that a worker runs."""
    return [run_case(number, case, kind, fmus, trajectory_folder) for number, case in batch]
