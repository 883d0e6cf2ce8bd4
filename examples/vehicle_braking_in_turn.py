"""Braking in a turn (after ISO 7975): the vehicle SSP in libcosim or fmpy, one run per tire variant.

    python examples/vehicle_braking_in_turn.py [--master fmpy] [--tire mf_185_80R14] [--out DIR]
    python examples/vehicle_braking_in_turn.py --out docs --docs   # the image of docs/vehicle.md

The driver follows a 100 m circle at 80 km/h (lateral acceleration about
4.9 m/s²), then at t0 = 4 s holds the steering wheel and brakes with a
ramped 800/300 N·m per front/rear wheel (about 4.7 m/s²), no ABS. The script prints, per
variant, the yaw rate before braking and one second after, their ratio,
and the path's deviation from the circle at t0 + 1 s (> 0 inside: the car
turns in); it plots the trajectory, the yaw rate, the path deviation, and
per wheel the slip λ, slip angle α, Fx and Fy of the first variant.
"""

import numpy as np
from _common import plt, save
from _vehicle import VARIANT_LABELS, VARIANT_STYLES, finish_figure, parse_args, plot_wheels, run
from make_docs_figures import DOCS_COLORS, DOCS_DPI

RADIUS = 100.0  # m, the driver's circle (driver_turn_braking.ssv)
BRAKE_START = 4.0  # s
AFTER = 1.0  # s, the ISO 7975 reading time after the brake
PATH_FROM = 3.0  # s, the start of the path drawn: a second of steady cornering before the brake


def circle_deviation(trajectory):
    """Distance of the centre of gravity inside the circle (> 0: the car turns in)."""
    return RADIUS - np.hypot(trajectory["vehicle.x"], RADIUS - trajectory["vehicle.y"])


def metrics(trajectory):
    """Yaw rate at t0 and t0 + 1 s, their ratio, and the path deviation at t0 + 1 s."""
    before = np.searchsorted(trajectory.time, BRAKE_START) - 1
    after = np.searchsorted(trajectory.time, BRAKE_START + AFTER) - 1
    yaw_rate = trajectory["vehicle.yaw_rate"]
    return {
        "yaw_rate_t0": float(yaw_rate[before]),
        "yaw_rate_t1": float(yaw_rate[after]),
        "yaw_rate_ratio": float(yaw_rate[after] / yaw_rate[before]),
        "deviation_t1": float(circle_deviation(trajectory)[after] - circle_deviation(trajectory)[before]),
        "speed_t1": float(trajectory["vehicle.vx"][after]),
    }


def compute_runs(args):
    return {variant: run(args, "turn_braking", variant) for variant in args.variants}


def summary(runs, args):
    lines = [f"Braking in a turn on a {RADIUS:g} m circle, {args.master}, tire {args.tire}:"]
    for variant, trajectory in runs.items():
        m = metrics(trajectory)
        before, after = np.degrees(m["yaw_rate_t0"]), np.degrees(m["yaw_rate_t1"])
        lines.append(
            f"  {variant:17s} yaw rate {before:6.2f} -> {after:6.2f} deg/s "
            f"(ratio {m['yaw_rate_ratio']:5.3f}), path {m['deviation_t1']:+6.2f} m inside the circle, "
            f"{3.6 * m['speed_t1']:5.1f} km/h at t0 + {AFTER:g} s"
        )
    lines.append(
        "  wall time per simulated second: "
        + ", ".join(f"{v} {t.wall_time_per_simulated_second:.3f} s" for v, t in runs.items())
    )
    return "\n".join(lines)


def plot(runs, args):
    figure = plt.figure(figsize=(13.0, 9.0), layout="constrained")
    grid = figure.add_gridspec(4, 3, width_ratios=(1.5, 1.0, 1.0))
    path_ax = figure.add_subplot(grid[:, 0])
    yaw_ax = figure.add_subplot(grid[0, 1])
    deviation_ax, speed_ax, steer_ax = (figure.add_subplot(grid[i, 1], sharex=yaw_ax) for i in (1, 2, 3))
    wheel_axes = [figure.add_subplot(grid[i, 2], sharex=yaw_ax) for i in range(4)]
    travelled = max(float(np.max(np.arctan2(t["vehicle.x"], RADIUS - t["vehicle.y"]))) for t in runs.values())
    angle = np.linspace(0.0, min(travelled + 0.2, 2.0 * np.pi), 400)
    path_ax.plot(
        RADIUS * np.sin(angle),
        RADIUS * (1.0 - np.cos(angle)),
        color="0.7",
        linewidth=3.0,
        label=f"{RADIUS:g} m circle",
    )
    for variant, trajectory in runs.items():
        style = VARIANT_STYLES[variant]
        label = VARIANT_LABELS[variant]
        path_ax.plot(trajectory["vehicle.x"], trajectory["vehicle.y"], label=label, **style)
        braking = np.searchsorted(trajectory.time, BRAKE_START)
        path_ax.plot(
            trajectory["vehicle.x"][braking], trajectory["vehicle.y"][braking], "o", color=style["color"]
        )
        yaw_ax.plot(trajectory.time, np.degrees(trajectory["vehicle.yaw_rate"]), **style)
        deviation_ax.plot(trajectory.time, circle_deviation(trajectory), **style)
        speed_ax.plot(trajectory.time, 3.6 * trajectory["vehicle.vx"], **style)
        steer_ax.plot(trajectory.time, np.degrees(trajectory["driver.steer"]), **style)
    zoom_on_braking(path_ax, runs.values())
    path_ax.set_xlabel("x (m)")
    path_ax.set_ylabel("y (m)")
    path_ax.set_aspect("equal")
    path_ax.set_title(f"path from {PATH_FROM:g} s (dots: brake applied at {BRAKE_START:g} s)")
    path_ax.grid(True, alpha=0.3)
    for ax, label in (
        (yaw_ax, "yaw rate (deg/s)"),
        (deviation_ax, "inside the circle (m)"),
        (speed_ax, "speed (km/h)"),
        (steer_ax, "steer angle (deg)"),
    ):
        ax.set_ylabel(label)
        ax.axvline(BRAKE_START, color="0.5", linewidth=0.8, linestyle=":")
        ax.grid(True, alpha=0.3)
    steer_ax.set_xlabel("t (s)")
    first = next(iter(runs))
    plot_wheels(
        wheel_axes,
        runs[first],
        [
            ("vehicle", "lambda", "λ (%)", 100.0),
            ("vehicle", "alpha", "α (deg)", np.degrees(1.0)),
            ("tire", "Fx", "Fx (N)", 1.0),
            ("tire", "Fy", "Fy (N)", 1.0),
        ],
        title=f"per wheel, {first}",
    )
    wheel_axes[-1].set_xlabel("t (s)")
    path_ax.legend(loc="lower right", fontsize="small")  # the path runs from lower left to upper right
    finish_figure(figure, f"Braking in a turn (ISO 7975 style), {args.master}, tire {args.tire}")
    return figure


def zoom_on_braking(ax, trajectories, margin=4.0):
    """Limit ``ax`` to the path from PATH_FROM on, where the variants part, with ``margin`` m around it."""
    x, y = (
        np.concatenate([t[f"vehicle.{q}"][t.time >= PATH_FROM] for t in trajectories]) for q in ("x", "y")
    )
    ax.set_xlim(x.min() - margin, x.max() + margin)
    ax.set_ylim(y.min() - margin, y.max() + margin)


def main(argv=None):
    args = parse_args(__doc__, "vehicle_braking_in_turn", argv, docs=True)
    runs = compute_runs(args)
    print(summary(runs, args))
    # The docs copy is a small palette PNG, like the other docs/ images.
    size = {"dpi": DOCS_DPI, "colors": DOCS_COLORS} if args.docs else {"file_format": args.format}
    return [save(plot(runs, args), args.out, "vehicle_braking_in_turn", **size)]


if __name__ == "__main__":
    main()
