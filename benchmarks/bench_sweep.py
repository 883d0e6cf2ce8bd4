"""Cases per second of an FMU sweep, serially and on LocalClusters of 1 and 2 workers; overhead per task.

    python benchmarks/bench_sweep.py [--fmu dist/CombinedSlipTireNative.fmu] [--cases 48] [--tasks 1000]
                                     [--repeat 3]
    python benchmarks/bench_sweep.py --vehicle [--ssp dist/CombinedSlipVehicle.ssp] [--cases 12]

The cases are quarter-car ABS stops at a 4° slip angle from 25 m/s (about
2700 steps of 1 ms each) through the native FMU, over ρ and the sliding
variant. Each cluster has single-threaded worker processes and is started
before its clock starts; each time is the best of ``--repeat`` runs. The
overhead per task is Dask's own: the time per task of ``--tasks`` trivial
tasks on one worker. Also printed: what setting up the FMU costs a case,
from the worker's one extraction (and its model description read once)
against extracting the .fmu for every case. Build the FMU first:
python build_fmu.py --native

``--vehicle`` measures vehicle cases instead: braking in a turn (6 s of
1 ms steps) through libcosim over the variant and ρ, serially and on 1 and 2
workers, and the wall and CPU time per simulated second of one case: the
whole ``run_libcosim`` call (loading the archive, libcosim's run recording
the case's signals, reading them), libcosim stepping alone without recording
(the bound), and one case as the sweep runs it (in its child process). On a
shared machine the CPU time is the figure that the load does not inflate.
Build the SSP first:
python build_fmu.py && python build_ssp.py
"""

import argparse
import logging
import math
import os
import platform
import tempfile
import time
from pathlib import Path

from distributed import Client, LocalCluster, wait

from combined_slip.fmi.fmpy_tire import FmuTire
from combined_slip.sweep import grid, run_cases
from combined_slip.sweep.vehicle_tasks import SIGNALS
from combined_slip.vehicle import masters, system

ROOT = Path(__file__).resolve().parents[1]


def cpu_model():
    """The processor's model name, from /proc/cpuinfo where there is one."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def benchmark_cases(count):
    """``count`` ABS stops in a turn over ρ (the fastest axis) and two sliding variants."""
    rhos = [0.5 + 1.5 * i / max(count // 2 - 1, 1) for i in range(math.ceil(count / 2))]
    fixed = {
        "controller": "slip",
        "target_slip": 0.18,
        "slip_angle": math.radians(4.0),
        "initial_speed": 25.0,
    }
    return grid({"sliding": ["region", "velocity"], "rho_x": rhos}, fixed)[:count]


def timed(function, *args, repeat=1, **kwargs):
    """(best wall time of ``repeat`` calls, the last result): the best run is the one least disturbed."""
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        result = function(*args, **kwargs)
        best = min(best, time.perf_counter() - start)
    return best, result


def setup_costs(fmu, repeats=20):
    """Seconds to instantiate, initialise and free the tire FMU: from the .fmu file, and as a case does."""
    from combined_slip.sweep.fmu_tasks import _descriptions, extract_fmu, fmu_digest

    def instance(path, description=None):
        tire = FmuTire(path, description=description)
        tire.initialize(0.1, 0.0, 25.0, 4000.0)
        tire.close()

    data = Path(fmu).read_bytes()
    with tempfile.TemporaryDirectory() as root:
        folder = extract_fmu(fmu_digest(data), data, root)
        from_file, _ = timed(lambda: [instance(fmu) for _ in range(repeats)])
        from_folder, _ = timed(lambda: [instance(folder, _descriptions[folder]) for _ in range(repeats)])
    return from_file / repeats, from_folder / repeats


def on_cluster(workers, cases, fmu, tasks, repeat):
    """(seconds for the sweep, for the sweep in batches of 8, per trivial task) on ``workers`` workers."""
    with (
        LocalCluster(
            n_workers=workers, threads_per_worker=1, dashboard_address=None, silence_logs=logging.CRITICAL
        ) as cluster,
        Client(cluster) as client,
    ):
        run_cases(cases[:workers], {"tire": fmu}, client=client)  # ship and extract the FMU, warm the workers
        sweep, table = timed(run_cases, cases, {"tire": fmu}, client=client, repeat=repeat)
        batched, batched_table = timed(
            run_cases, cases, {"tire": fmu}, client=client, batch_size=8, repeat=repeat
        )
        trivial, _ = timed(lambda: wait(client.map(abs, range(-tasks, 0), pure=False)), repeat=repeat)
    if table["error"].notna().any() or not table.equals(batched_table):
        raise RuntimeError("the cluster's runs failed or disagree")
    return sweep, batched, trivial / tasks


def vehicle_cases(count):
    """``count`` braking-in-a-turn cases over the variant and ρ (the fastest axis)."""
    variants = list(system.VARIANTS)
    rhos = [1.0 + 0.5 * i for i in range(math.ceil(count / len(variants)))]
    return grid({"variant": variants, "rho_x": rhos}, {"manoeuvre": "turn_braking"})[:count]


def vehicle_on_cluster(workers, cases, ssp, repeat):
    """Seconds for the vehicle cases on ``workers`` workers, each worker's libcosim process started first."""
    with (
        LocalCluster(
            n_workers=workers, threads_per_worker=1, dashboard_address=None, silence_logs=logging.CRITICAL
        ) as cluster,
        Client(cluster) as client,
    ):
        warm = [{**case, "stop_time": 0.01} for case in cases[: 2 * workers]]
        run_cases(warm, {"ssp": ssp}, kind="vehicle", client=client)
        elapsed, table = timed(run_cases, cases, {"ssp": ssp}, kind="vehicle", client=client, repeat=repeat)
    if table["error"].notna().any():
        raise RuntimeError(f"vehicle cases failed: {table['error'].dropna().tolist()}")
    return elapsed


def best_run(function, repeat):
    """(best wall time, best CPU time of this process) of ``repeat`` calls of ``function``."""
    wall = cpu = math.inf
    for _ in range(repeat):
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall = min(wall, time.perf_counter() - start_wall)
        cpu = min(cpu, time.process_time() - start_cpu)
    return wall, cpu


def libcosim_alone(ssp, stop_time):
    """libcosim's own stepping of the archive's bound run, without recording: the bound on a case's speed."""
    from libcosimpy.CosimExecution import CosimExecution

    execution = CosimExecution.from_ssp_file(str(ssp), step_size=round(system.STEP_SIZE * 1e9))
    if not execution.simulate_until(round(stop_time * 1e9)):
        raise RuntimeError("libcosim failed")


def vehicle_main(args):
    """The vehicle benchmark (module docstring)."""
    ssp = args.ssp
    cases = vehicle_cases(args.cases)
    sets, stop_time = system.manoeuvre_sets("turn_braking")
    singles = {
        "run_libcosim, in this process": best_run(
            lambda: masters.run_libcosim(ssp, stop_time, parameter_sets=sets, signals=list(SIGNALS)),
            args.repeat,
        ),
        "libcosim alone, no recording": best_run(lambda: libcosim_alone(ssp, stop_time), args.repeat),
    }
    run_cases(cases[:1], {"ssp": ssp}, kind="vehicle")  # start this process's libcosim process
    singles["one case of the sweep, serial"] = (
        timed(run_cases, cases[:1], {"ssp": ssp}, kind="vehicle", repeat=args.repeat)[0],
        math.nan,  # its CPU time is the child process's
    )
    serial, table = timed(run_cases, cases, {"ssp": ssp}, kind="vehicle", repeat=args.repeat)
    if table["error"].notna().any():
        raise RuntimeError(f"vehicle cases failed: {table['error'].dropna().tolist()}")
    one = vehicle_on_cluster(1, cases, ssp, args.repeat)
    two = vehicle_on_cluster(2, cases, ssp, args.repeat)

    print(
        f"machine: {cpu_model()}, {os.cpu_count()} cores, "
        f"load average {os.getloadavg()[0]:.1f}; Python {platform.python_version()}"
    )
    print(
        f"{len(cases)} vehicle cases: braking in a turn, "
        f"{stop_time:g} s of {system.STEP_SIZE * 1e3:g} ms steps; per simulated second of one case:"
    )
    for name, (wall, cpu) in singles.items():
        cpu_text = (
            "" if math.isnan(cpu) else f", CPU {cpu / stop_time * 1e3:6.1f} ms ({stop_time / cpu:5.1f}x)"
        )
        print(
            f"  {name:31s} wall {wall / stop_time * 1e3:6.1f} ms "
            f"({stop_time / wall:5.1f}x real time){cpu_text}"
        )
    print(f"serial, in this process   {len(cases) / serial:7.2f} cases/s")
    for workers, elapsed in ((1, one), (2, two)):
        print(
            f"LocalCluster, {workers} worker{'s' if workers > 1 else ' '}  "
            f"{len(cases) / elapsed:7.2f} cases/s"
        )
    print(f"2 workers / 1 worker: {one / two:.2f}x")


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--fmu", type=Path, default=ROOT / "dist" / "CombinedSlipTireNative.fmu")
    parser.add_argument("--vehicle", action="store_true", help="vehicle cases through libcosim instead")
    parser.add_argument("--ssp", type=Path, default=ROOT / "dist" / f"{system.SYSTEM_NAME}.ssp")
    parser.add_argument("--cases", type=int, help="cases of the sweep (default: 48, or 12 with --vehicle)")
    parser.add_argument("--tasks", type=int, default=1000, help="trivial tasks for the overhead per task")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each measurement; the best counts")
    args = parser.parse_args(argv)
    if args.vehicle:
        if not args.ssp.is_file():
            parser.error(
                f"{args.ssp} not found; build it first with `python build_fmu.py && python build_ssp.py`"
            )
        args.cases = args.cases or 12
        vehicle_main(args)
        return
    args.cases = args.cases or 48
    if not args.fmu.is_file():
        parser.error(f"{args.fmu} not found; build it first with `python build_fmu.py --native`")
    cases = benchmark_cases(args.cases)

    run_cases(cases[:2], {"tire": args.fmu})  # imports and caches, off the clock
    serial, table = timed(run_cases, cases, {"tire": args.fmu}, repeat=args.repeat)
    steps = table["stopping_time"].sum() / 1e-3
    from_file, from_folder = setup_costs(args.fmu)
    one, one_batched, overhead = on_cluster(1, cases, args.fmu, args.tasks, args.repeat)
    two, two_batched, _ = on_cluster(2, cases, args.fmu, args.tasks, args.repeat)

    print(
        f"machine: {cpu_model()}, {os.cpu_count()} cores, "
        f"load average {os.getloadavg()[0]:.1f}; Python {platform.python_version()}"
    )
    print(
        f"{len(cases)} cases, {steps / len(cases):.0f} steps each, "
        f"{serial / steps * 1e6:.1f} us per step serially"
    )
    print(f"serial, in this process   {len(cases) / serial:7.1f} cases/s")
    for workers, elapsed, batched in ((1, one, one_batched), (2, two, two_batched)):
        print(
            f"LocalCluster, {workers} worker{'s' if workers > 1 else ' '}  "
            f"{len(cases) / elapsed:7.1f} cases/s, "
            f"{len(cases) / batched:7.1f} cases/s in batches of 8"
        )
    print(f"2 workers / 1 worker: {one / two:.2f}x; 1 worker / serial: {serial / one:.2f}x")
    print(
        f"Dask overhead per task: {overhead * 1e3:.2f} ms, {overhead / (serial / len(cases)):.1%} of a case"
    )
    print(
        f"FMU setup per case: {from_folder * 1e3:.2f} ms from the worker's extraction, "
        f"{from_file * 1e3:.2f} ms "
        f"extracting the .fmu each time ({from_file / from_folder:.1f}x)"
    )


if __name__ == "__main__":
    main()
