"""A single lane change with a path-following driver: the vehicle SSP in libcosim or fmpy.

    python examples/vehicle_lane_change.py [--master fmpy] [--tire mf_185_80R14] [--out DIR]

The pure-pursuit driver follows a 3.5 m lane change (a quintic from 0 to
3.5 m, flat at both ends) twice: at 60 km/h over 40 m with a 0.6 s preview, which any variant
completes, and at 100 km/h over 25 m with a 0.3 s preview, beyond the lateral grip
(the path asks for about 25 m/s²), where the variants differ. The script
prints the largest path deviation, lateral acceleration and slip angle per
run and plots the trajectories, the deviation, the yaw rate and, per wheel,
the slip angle and lateral force of the limit run.
"""

import numpy as np
from _common import plt, save
from _vehicle import (
    VARIANT_LABELS,
    VARIANT_STYLES,
    WHEEL_NAMES,
    finish_figure,
    parse_args,
    plot_wheels,
    run,
)

from combined_slip.vehicle.interfaces import DRIVER
from combined_slip.vehicle.planar import WHEELS

RUNS = {"lane_change": "60 km/h, 40 m", "lane_change_limit": "100 km/h, 25 m"}
LENGTHS = {"lane_change": 40.0, "lane_change_limit": 25.0}


def lane_path(x, length):
    """The driver's target path y(x) (VehicleDriver, steer_mode 2)."""
    start = DRIVER.by_name["lane_change_start"].start
    offset = DRIVER.by_name["lane_offset"].start
    u = np.clip((np.asarray(x) - start) / length, 0.0, 1.0)
    return offset * u**3 * (10.0 + u * (-15.0 + 6.0 * u))


def deviation(trajectory, manoeuvre):
    return trajectory["vehicle.y"] - lane_path(trajectory["vehicle.x"], LENGTHS[manoeuvre])


def compute_runs(args):
    return {
        (manoeuvre, variant): run(args, manoeuvre, variant) for manoeuvre in RUNS for variant in args.variants
    }


def summary(runs, args):
    lines = [f"Lane change, {args.master}, tire {args.tire}:"]
    for (manoeuvre, variant), trajectory in runs.items():
        alpha = max(np.max(np.abs(trajectory[f"vehicle.alpha_{w}"])) for w in ("fl", "fr", "rl", "rr"))
        worst = np.max(np.abs(deviation(trajectory, manoeuvre)))
        lateral = np.max(np.abs(trajectory["vehicle.ay"]))
        lines.append(
            f"  {RUNS[manoeuvre]:15s} {variant:17s} max path deviation {worst:5.2f} m, "
            f"max |ay| {lateral:4.1f} m/s², max |α| {np.degrees(alpha):4.1f}°, "
            f"final y {trajectory['vehicle.y'][-1]:5.2f} m"
        )
    return "\n".join(lines)


def plot(runs, args):
    figure = plt.figure(figsize=(13.0, 9.5), layout="constrained")
    grid = figure.add_gridspec(4, 2)
    path_axes = [figure.add_subplot(grid[i, 0]) for i in (0, 1)]
    deviation_ax = figure.add_subplot(grid[2, 0])
    yaw_ax = figure.add_subplot(grid[3, 0], sharex=deviation_ax)
    wheel_axes = [figure.add_subplot(grid[i, 1], sharex=deviation_ax) for i in range(4)]
    for ax, manoeuvre in zip(path_axes, RUNS, strict=True):
        x = np.linspace(0.0, max(runs[manoeuvre, v]["vehicle.x"][-1] for v in args.variants), 400)
        ax.plot(x, lane_path(x, LENGTHS[manoeuvre]), color="0.7", linewidth=3.0, label="target path")
        ax.set_title(f"path, {RUNS[manoeuvre]}")
        ax.set_ylabel("y (m)")
        ax.grid(True, alpha=0.3)
    path_axes[1].set_xlabel("x (m)")
    for (manoeuvre, variant), trajectory in runs.items():
        style = VARIANT_STYLES[variant]
        path_axes[list(RUNS).index(manoeuvre)].plot(
            trajectory["vehicle.x"], trajectory["vehicle.y"], label=VARIANT_LABELS[variant], **style
        )
        if manoeuvre == "lane_change_limit":
            deviation_ax.plot(trajectory.time, deviation(trajectory, manoeuvre), **style)
            yaw_ax.plot(trajectory.time, np.degrees(trajectory["vehicle.yaw_rate"]), **style)
    # Headroom above the moderate run's path, which never leaves [0, 3.7] m, holds the legend off it.
    path_axes[0].set_ylim(-0.5, 2.5 * DRIVER.by_name["lane_offset"].start)
    path_axes[0].legend(loc="upper left", fontsize="small")
    deviation_ax.set_ylabel("y − target path (m)")
    deviation_ax.set_title(f"{RUNS['lane_change_limit']}")
    yaw_ax.set_ylabel("yaw rate (deg/s)")
    yaw_ax.set_xlabel("t (s)")
    for ax in (deviation_ax, yaw_ax):
        ax.grid(True, alpha=0.3)
    first = args.variants[0]
    limit_run = runs["lane_change_limit", first]
    plot_wheels(
        wheel_axes,
        limit_run,
        [
            ("vehicle", "alpha", "α (deg)", np.degrees(1.0)),
            ("tire", "Fy", "Fy (N)", 1.0),
            ("vehicle", "Fz", "Fz (N)", 1.0),
            ("vehicle", "lambda", "λ (%)", 100.0),
        ],
        title=f"per wheel, {RUNS['lane_change_limit']}, {first}",
    )
    note_spinning_wheels(wheel_axes[-1], limit_run)
    wheel_axes[-1].set_xlabel("t (s)")
    finish_figure(figure, f"Single lane change with a path-following driver, {args.master}, tire {args.tire}")
    return figure


def spinning_wheels(trajectory, limit=-0.99):
    """(wheel, first time, its load then, the largest drive torque) of each wheel whose λ reaches ``limit``.

    The driver's speed holder gives both front wheels the same torque; a front
    wheel the load transfer has all but lifted cannot pass it to the road and
    spins up until its slip reaches the vehicle's output limit λ = −1 (the
    tread at twice the road speed or more).
    """
    found = []
    for wheel in WHEELS:
        spinning = np.flatnonzero(trajectory[f"vehicle.lambda_{wheel}"] <= limit)
        if spinning.size:
            i = spinning[0]
            torque = float(np.max(trajectory[f"driver.drive_torque_{wheel}"]))
            found.append(
                (wheel, float(trajectory.time[i]), float(trajectory[f"vehicle.Fz_{wheel}"][i]), torque)
            )
    return found


def note_spinning_wheels(ax, trajectory):
    """Say on the λ panel why a wheel shows λ = −100 %: a wheel spinning, not a tire failure."""
    for wheel, time, load, torque in spinning_wheels(trajectory):
        ax.annotate(
            f"{WHEEL_NAMES[wheel]}: {load:.0f} N of load, up to {torque:.0f} N·m of drive\n"
            "from the speed holder as the car slides and slows: the wheel spins up;\n"
            "−100 % is the slip output's limit (tread at twice the road speed)",
            xy=(time, -100.0),
            xytext=(0.02, 0.12),
            textcoords="axes fraction",
            fontsize="small",
            arrowprops=dict(arrowstyle="->", color="0.3"),
        )


def main(argv=None):
    args = parse_args(__doc__, "vehicle_lane_change", argv)
    runs = compute_runs(args)
    print(summary(runs, args))
    return [save(plot(runs, args), args.out, "vehicle_lane_change", file_format=args.format)]


if __name__ == "__main__":
    main()
