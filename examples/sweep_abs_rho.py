"""How do ABS stopping distance and braking in a turn depend on ρ and the sliding variant?

    python examples/sweep_abs_rho.py [--fmu dist/CombinedSlipTireNative.fmu] [--scheduler ADDRESS |
                                      --workers N | --serial] [--out DIR]

A sweep on Dask over ρ = ρx = ρy and the four sliding variants (region- and
slip-velocity-invariant with collinear friction, deformation- and
velocity-component-invariant with projection friction), each in three
quarter-car stops from 25 m/s through the native FMU: ABS (a slip
controller at the peak of the longitudinal curve) in a straight line, ABS at
a 4° slip angle, and a locked wheel at 4°. The deviation in the turn is the
lateral offset of the point-mass path (combined_slip.sweep.fmu_tasks
.point_mass_path): how far the tire's force across the travel turns the car
while it brakes. Writes the result table and a figure.
"""

import argparse
import math
from pathlib import Path

from _common import EXAMPLES_DIR, FORMATS, plt, save

from combined_slip.sweep import run_cases
from combined_slip.sweep.__main__ import dask_client

DIST = EXAMPLES_DIR.parent / "dist"
RHO = (0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0)
VARIANTS = {  # sliding -> the friction law it is defined for (docs/library.md: "Choosing the variant and ρ")
    "region": "collinear",
    "velocity": "collinear",
    "deformation": "projection",
    "velocity_component": "projection",
}
PEAK_SLIP = 0.18  # λ at the peak of the default longitudinal curve, where the ABS holds the wheel
MANOEUVRES = {
    "ABS, straight": {"controller": "slip", "slip_angle": 0.0},
    "ABS, 4° turn": {"controller": "slip", "slip_angle": math.radians(4.0)},
    "locked, 4° turn": {"controller": "locked", "slip_angle": math.radians(4.0)},
}


def cases():
    """Every manoeuvre × variant × ρ, with a ``manoeuvre`` label kept beside the table."""
    labels, rows = [], []
    for label, manoeuvre in MANOEUVRES.items():
        for sliding, friction in VARIANTS.items():
            for rho in RHO:
                labels.append(label)
                rows.append(
                    manoeuvre
                    | {"sliding": sliding, "friction": friction, "rho_x": rho, "rho_y": rho}
                    | {"target_slip": PEAK_SLIP, "initial_speed": 25.0}
                )
    return labels, rows


def compute_sweep(fmu, client=None):
    """The result table, one row per case, with the manoeuvre label."""
    labels, rows = cases()
    table = run_cases(rows, {"tire": fmu}, client=client)
    table.insert(1, "manoeuvre", labels)
    failed = table[table["error"].notna()]
    if len(failed):
        raise RuntimeError(f"{len(failed)} cases failed, e.g. {failed['error'].iloc[0]}")
    return table


def plot(table):
    """Stopping distances and the turn of the path against ρ, a line per sliding variant.

    The table's ``lateral_offset`` is in the tire's report axes, y to the right,
    so a car bent into the 4° turn (α > 0: a left turn) has a negative offset;
    the figure plots its opposite, the distance the path is bent to the left.
    """
    panels = [
        ("ABS, straight", "stopping_distance", 1.0, "stopping distance (m)", "ABS, straight"),
        (
            "ABS, 4° turn",
            "stopping_distance",
            1.0,
            "stopping distance (m)",
            "4° turn: ABS, and locked (dashed)",
        ),
        (
            "ABS, 4° turn",
            "lateral_offset",
            -1.0,
            "path bent into the turn, to the left (m)",
            "4° turn: how far the braking car still turns",
        ),
    ]
    figure, axes = plt.subplots(1, 3, figsize=(14, 5.2), layout="constrained")
    for ax, (manoeuvre, column, sign, label, title) in zip(axes, panels, strict=True):
        for sliding in VARIANTS:
            rows = table[(table["manoeuvre"] == manoeuvre) & (table["sliding"] == sliding)]
            (line,) = ax.plot(
                rows["rho_x"], sign * rows[column], "o-", label=f"{sliding} ({VARIANTS[sliding]})"
            )
            if manoeuvre == "ABS, 4° turn":
                locked = table[(table["manoeuvre"] == "locked, 4° turn") & (table["sliding"] == sliding)]
                ax.plot(locked["rho_x"], sign * locked[column], "x--", color=line.get_color())
        ax.set_title(title)
        ax.set_xlabel("ρ = ρx = ρy, adhesive over sliding friction")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].annotate(
        "in a straight line region = deformation\n"
        "and velocity = velocity_component:\neach pair draws one line",
        xy=(0.03, 0.97),
        xycoords="axes fraction",
        va="top",
        fontsize="small",
    )
    figure.legend(
        *axes[0].get_legend_handles_labels(),
        title="sliding (friction)",
        loc="outside right center",
        fontsize=8,
    )
    figure.suptitle("Quarter-car stops from 25 m/s through the native FMU, swept on Dask")
    figure.supxlabel(
        "The quarter car runs straight; its path in the turn is that of a point mass bent by the tire's "
        "force across the travel, Fy cos α − Fx sin α.\nThe table's lateral_offset is in the report's axes "
        "(y to the right), so it is negative for this left turn; plotted here as the distance to the left.",
        fontsize="small",
    )
    return figure


def summary(table):
    lines = []
    for manoeuvre in MANOEUVRES:
        rows = table[table["manoeuvre"] == manoeuvre]
        for sliding in VARIANTS:
            part = rows[rows["sliding"] == sliding]
            lines.append(
                f"{manoeuvre:16s} {sliding:19s} stop {part['stopping_distance'].min():5.2f}-"
                f"{part['stopping_distance'].max():5.2f} m, "
                f"lateral offset {part['lateral_offset'].min():6.2f}-"
                f"{part['lateral_offset'].max():6.2f} m over rho {RHO[0]}-{RHO[-1]}"
            )
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--fmu", type=Path, default=DIST / "CombinedSlipTireNative.fmu")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--workers", type=int, help="worker processes of the embedded LocalCluster")
    where.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--out", type=Path, default=EXAMPLES_DIR / "output" / "sweep_abs_rho")
    parser.add_argument(
        "--format", choices=FORMATS, default="png", help="file format of the figure (default: png)"
    )
    args = parser.parse_args(argv)
    if not args.fmu.is_file():
        parser.error(f"--fmu: {args.fmu}: no such file; build it with `python build_fmu.py --native`")
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers {args.workers} must be at least 1")
    with dask_client(args.scheduler, args.workers, args.serial) as client:
        table = compute_sweep(args.fmu, client)
    print(summary(table))
    args.out.mkdir(parents=True, exist_ok=True)
    table_path = args.out / "cases.parquet"
    table.to_parquet(table_path, index=False)
    print(f"wrote {table_path}")
    return [table_path, save(plot(table), args.out, "sweep_abs_rho", file_format=args.format)]


if __name__ == "__main__":
    main()
