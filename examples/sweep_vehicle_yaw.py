"""Which model variant and ρ change the vehicle's yaw response when it brakes in a turn, and by how much?

    python examples/sweep_vehicle_yaw.py [--ssp dist/CombinedSlipVehicle.ssp] [--scheduler ADDRESS |
                                          --workers N | --serial] [--out DIR]

A sweep on Dask of the vehicle SSP through libcosim: the car drives a
100 m circle at 80 km/h, and from 4 s on brakes with the steering wheel
held (``turn_braking``), moderately (the shipped 800/300 N·m per front/rear
wheel) and hard (twice that), over the three variants of the archive
(default: slip-velocity-invariant sliding; region: region-invariant;
friction_ellipse: the friction-ellipse combination) and ρ = ρx = ρy. The
yaw response is the yaw rate from the brake onset on; each case is compared
with the project's defaults (the default variant at ρ = 1) by the largest
difference of yaw rate while braking. Prints the answer and writes the
result table and a figure. Build the SSP first:
``python build_fmu.py && python build_ssp.py``.
"""

import argparse
import tempfile
from pathlib import Path

import numpy as np
from _common import EXAMPLES_DIR, FORMATS, plt, save

from combined_slip.sweep import read_trajectories, run_cases
from combined_slip.sweep.__main__ import dask_client
from combined_slip.vehicle import system

DIST = EXAMPLES_DIR.parent / "dist"
VARIANTS = tuple(system.VARIANTS)
RHO = (0.8, 1.0, 1.5, 2.0)
BRAKING = {"moderate": 1.0, "hard": 2.0}  # times the shipped brake torques of the manoeuvre
SHIPPED_TORQUES = {
    name: system.PARAMETER_SETS["driver_turn_braking.ssv"][1][name]
    for name in ("brake_torque_front", "brake_torque_rear")
}
BRAKE_START = system.PARAMETER_SETS["driver_turn_braking.ssv"][1]["brake_start"]
REFERENCE = ("default", 1.0)  # the project's defaults: what each case is compared with


def cases():
    """Every braking level × variant × ρ, as vehicle sweep cases with ``braking`` labels beside them."""
    labels, rows = [], []
    for label, scale in BRAKING.items():
        for variant in VARIANTS:
            for rho in RHO:
                labels.append(label)
                rows.append(
                    {"manoeuvre": "turn_braking", "variant": variant, "rho_x": rho, "rho_y": rho}
                    | {f"driver.{name}": scale * torque for name, torque in SHIPPED_TORQUES.items()}
                )
    return labels, rows


def case_of(table, braking, variant, rho):
    """The case number of one braking level, variant and ρ."""
    rows = table[(table["braking"] == braking) & (table["variant"] == variant) & (table["rho_x"] == rho)]
    return rows["case"].item()


def yaw_difference(trajectories, table, reference_of):
    """Per case, the largest |r − r_ref| while braking (rad/s); ref is the case ``reference_of(row)``."""
    yaw_rate = {case: run["yaw_rate"].to_numpy() for case, run in trajectories.groupby("case")}
    time = trajectories[trajectories["case"] == table["case"].iloc[0]]["time"].to_numpy()
    braking = time >= BRAKE_START
    return [
        float(np.max(np.abs(yaw_rate[row.case][braking] - yaw_rate[reference_of(row)][braking])))
        for row in table.itertuples()
    ]


def compute_sweep(ssp, client=None):
    """(result table with ``braking`` and ``yaw_departure`` columns, trajectories) of the sweep."""
    labels, rows = cases()
    with tempfile.TemporaryDirectory() as folder:
        table = run_cases(rows, {"ssp": ssp}, kind="vehicle", client=client, trajectory_folder=folder)
        trajectories = read_trajectories(folder)
    failed = table[table["error"].notna()]
    if len(failed):
        raise RuntimeError(f"{len(failed)} cases failed, e.g. {failed['error'].iloc[0]}")
    table.insert(1, "braking", labels)
    table["yaw_departure"] = yaw_difference(
        trajectories, table, lambda row: case_of(table, row.braking, *REFERENCE)
    )
    table["rho_effect"] = yaw_difference(
        trajectories, table, lambda row: case_of(table, row.braking, row.variant, REFERENCE[1])
    )
    return table, trajectories


def answer(table):
    """The printed answer: the largest departure per braking level, and what ρ and the variant each do."""
    lines = []
    for level in BRAKING:
        rows = table[table["braking"] == level]
        top = rows.sort_values("yaw_departure", ascending=False).iloc[0]
        lines.append(
            f"{level} braking in the turn: the yaw rate departs most from the default variant at rho = 1 "
            f"with {top['variant']} at rho = {top['rho_x']:g}, "
            f"by {np.degrees(top['yaw_departure']):.1f} deg/s"
        )
        for variant in VARIANTS:
            part = rows[rows["variant"] == variant]
            at_one = part[part["rho_x"] == REFERENCE[1]]["yaw_departure"].item()
            lines.append(
                f"  {variant:17s} rho {RHO[0]:g}-{RHO[-1]:g} moves it by up to "
                f"{np.degrees(part['rho_effect'].max()):5.2f} deg/s, the variant at rho = 1 by "
                f"{np.degrees(at_one):5.2f} deg/s; off the circle {part['path_deviation'].min():.2f}-"
                f"{part['path_deviation'].max():.2f} m, out of the lane in {int(part['left_lane'].sum())} of "
                f"{len(part)}"
            )
    return "\n".join(lines)


def plot(table, trajectories):
    figure, axes = plt.subplots(2, 2, figsize=(13, 8.5), gridspec_kw={"width_ratios": (1.6, 1.0)})
    colours = dict(zip(VARIANTS, ("C0", "C1", "C2"), strict=True))
    styles = dict(zip(RHO, (":", "-", "--", "-."), strict=False))
    for row, level in enumerate(BRAKING):
        traces, bars = axes[row]
        rows = table[table["braking"] == level]
        for case, variant, rho in zip(rows["case"], rows["variant"], rows["rho_x"], strict=True):
            run = trajectories[(trajectories["case"] == case) & (trajectories["time"] >= BRAKE_START - 1.0)]
            traces.plot(
                run["time"],
                np.degrees(run["yaw_rate"]),
                color=colours[variant],
                linestyle=styles.get(rho, "-"),
                label=f"{variant}, ρ = {rho:g}",
            )
        traces.axvline(BRAKE_START, color="0.5", linewidth=0.8)
        traces.set_title(f"{level} braking from {BRAKE_START:g} s, steering wheel held")
        traces.set_xlabel("time (s)")
        traces.set_ylabel("yaw rate (deg/s)")
        traces.grid(True, alpha=0.3)
        width = 0.8 / len(RHO)
        for index, rho in enumerate(RHO):
            part = rows[rows["rho_x"] == rho].set_index("variant").loc[list(VARIANTS)]
            bars.bar(
                np.arange(len(VARIANTS)) + (index - (len(RHO) - 1) / 2) * width,
                np.degrees(part["yaw_departure"]),
                width,
                label=f"ρ = {rho:g}",
            )
        bars.set_xticks(np.arange(len(VARIANTS)), VARIANTS)
        bars.set_ylabel("largest yaw-rate difference (deg/s)")
        bars.set_title("against the default variant at ρ = 1 (0 there)")
        bars.grid(True, axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=3)
    axes[0][1].legend(fontsize=8)
    figure.suptitle("Braking in a 100 m turn from 80 km/h: the vehicle SSP through libcosim, swept on Dask")
    figure.tight_layout()
    return figure


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--ssp", type=Path, default=DIST / f"{system.SYSTEM_NAME}.ssp")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--workers", type=int, help="worker processes of the embedded LocalCluster")
    where.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--out", type=Path, default=EXAMPLES_DIR / "output" / "sweep_vehicle_yaw")
    parser.add_argument(
        "--format", choices=FORMATS, default="png", help="file format of the figure (default: png)"
    )
    args = parser.parse_args(argv)
    if not args.ssp.is_file():
        parser.error(
            f"--ssp: {args.ssp}: no such file; build it with `python build_fmu.py && python build_ssp.py`"
        )
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers {args.workers} must be at least 1")
    with dask_client(args.scheduler, args.workers, args.serial) as client:
        table, trajectories = compute_sweep(args.ssp, client)
    print(answer(table))
    args.out.mkdir(parents=True, exist_ok=True)
    table_path = args.out / "cases.parquet"
    table.to_parquet(table_path, index=False)
    print(f"wrote {table_path}")
    return [
        table_path,
        save(plot(table, trajectories), args.out, "sweep_vehicle_yaw", file_format=args.format),
    ]


if __name__ == "__main__":
    main()
