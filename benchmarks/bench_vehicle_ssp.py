"""Wall time per simulated second of the vehicle SSP (six FMUs) in fmpy and in libcosim, in one run.

    python benchmarks/bench_vehicle_ssp.py [--ssp dist/CombinedSlipVehicle.ssp] [--manoeuvre turn_braking]

Both masters run the same manoeuvre with the same 1 ms step. fmpy's
simulate_ssp records every connector at every step; libcosim records the same
vehicle signals in its time-series observer, read at the end of the run, so
both times include recording.
Build first: python build_fmu.py && python build_ssp.py
"""

import argparse
from pathlib import Path

from combined_slip.vehicle import masters, system

ROOT = Path(__file__).resolve().parents[1]
SIGNALS = [
    "vehicle.x",
    "vehicle.y",
    "vehicle.vx",
    "vehicle.yaw_rate",
    *(f"vehicle.lambda_{w}" for w in ("fl", "fr", "rl", "rr")),
]


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--ssp", type=Path, default=ROOT / "dist" / f"{system.SYSTEM_NAME}.ssp")
    parser.add_argument("--manoeuvre", choices=tuple(system.MANOEUVRES), default="turn_braking")
    args = parser.parse_args(argv)
    sets, stop_time = system.manoeuvre_sets(args.manoeuvre)
    runs = {
        "fmpy": masters.run_fmpy(args.ssp, stop_time, parameter_sets=sets),
        "libcosim": masters.run_libcosim(args.ssp, stop_time, parameter_sets=sets, signals=SIGNALS),
    }
    print(f"{args.manoeuvre}, {stop_time:g} s simulated with a {system.STEP_SIZE * 1e3:g} ms step:")
    for name, run in runs.items():
        per_second = run.wall_time_per_simulated_second
        print(f"  {name:9s} {run.wall_time:6.2f} s wall, {per_second:6.3f} s per simulated s")
    ratio = runs["fmpy"].wall_time / runs["libcosim"].wall_time
    print(f"  fmpy / libcosim: {ratio:.1f}")
    return runs


if __name__ == "__main__":
    main()
