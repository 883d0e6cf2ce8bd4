"""Shared pieces of the vehicle examples: the command line, the runs and the per-wheel plots."""

import argparse
from pathlib import Path

import numpy as np
from _common import EXAMPLES_DIR, FORMATS

from combined_slip.vehicle import masters, system
from combined_slip.vehicle.planar import WHEELS

SSP = EXAMPLES_DIR.parent / "dist" / f"{system.SYSTEM_NAME}.ssp"
WHEEL_COLOURS = dict(zip(WHEELS, ("tab:blue", "tab:orange", "tab:green", "tab:red"), strict=True))
VARIANT_STYLES = {
    "default": dict(color="black"),
    "region": dict(color="tab:purple", linestyle="--"),
    "friction_ellipse": dict(color="tab:red", linestyle="-."),
}
VARIANT_LABELS = {
    "default": "report model (deformation adhesion, velocity sliding)",
    "region": "report model (region adhesion and sliding)",
    "friction_ellipse": "friction ellipse (14)",
}
SIGNALS = [
    "vehicle.x",
    "vehicle.y",
    "vehicle.yaw",
    "vehicle.vx",
    "vehicle.vy",
    "vehicle.yaw_rate",
    "vehicle.ay",
    "driver.steer",
    *(f"vehicle.{q}_{w}" for q in ("lambda", "alpha", "Fz") for w in WHEELS),
    *(f"tire_{w}.{q}" for q in ("Fx", "Fy") for w in WHEELS),
    *(f"driver.drive_torque_{w}" for w in WHEELS),
]


def parse_args(description, name, argv=None, docs=False):
    parser = argparse.ArgumentParser(
        description=description, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--ssp", type=Path, default=SSP, help=f"the system (default: {SSP.relative_to(EXAMPLES_DIR.parent)})"
    )
    parser.add_argument(
        "--master",
        choices=("libcosim", "fmpy"),
        default="libcosim",
        help="co-simulation master (default: libcosim)",
    )
    parser.add_argument(
        "--tire",
        choices=tuple(system.TIRE_SETUPS),
        default="constant",
        help="tire parameter set (default: constant, the Magic Formula coefficients)",
    )
    parser.add_argument(
        "--variants",
        nargs="+",
        choices=tuple(system.VARIANTS),
        default=list(system.VARIANTS),
        help="tire model variants to compare (default: all)",
    )
    parser.add_argument("--out", type=Path, default=EXAMPLES_DIR / "output" / name)
    parser.add_argument(
        "--format", choices=FORMATS, default="png", help="file format of the figures (default: png)"
    )
    if docs:
        parser.add_argument("--docs", action="store_true", help="write the small PNG of docs/vehicle.md")
    args = parser.parse_args(argv)
    if not args.ssp.is_file():
        parser.error(f"{args.ssp}: no such file; build it with `python build_fmu.py && python build_ssp.py`")
    return args


def run(args, manoeuvre, variant):
    """The manoeuvre's Trajectory on the chosen master, tire setup and variant."""
    sets, stop_time = system.manoeuvre_sets(manoeuvre, args.tire, variant)
    if args.master == "fmpy":
        return masters.run_fmpy(args.ssp, stop_time, parameter_sets=sets)
    return masters.run_libcosim(args.ssp, stop_time, parameter_sets=sets, signals=SIGNALS)


WHEEL_NAMES = {"fl": "front left", "fr": "front right", "rl": "rear left", "rr": "rear right"}
# The frames the vehicle figures are drawn in, said once on each figure.
AXES_NOTE = (
    "Path: ground axes, x along the start heading, y to the left (ISO 8855); "
    "yaw rate and steer > 0 to the left. "
    "Per wheel: the tire's axes of the report (SAE), x forward, y to the right:\n"
    "λ > 0 braking, < 0 driving; α > 0 when the wheel moves to its right (a left turn); "
    "Fx < 0 braking; Fy < 0 pushes the wheel to the left; Fz the load on it."
)


def plot_wheels(axes, trajectory, quantities, title):
    """One panel per (signal prefix, per-wheel quantity, label, scale), a line per wheel.

    The wheels' legend, titled ``title``, sits above the first panel, off the data.
    """
    for ax, (prefix, quantity, label, scale) in zip(axes, quantities, strict=True):
        for wheel in WHEELS:
            name = f"vehicle.{quantity}_{wheel}" if prefix == "vehicle" else f"tire_{wheel}.{quantity}"
            ax.plot(
                trajectory.time,
                scale * np.asarray(trajectory[name]),
                color=WHEEL_COLOURS[wheel],
                linewidth=1.0,
                label=WHEEL_NAMES[wheel],
            )
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend(
        loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, fontsize="small", title=title, frameon=False
    )


def finish_figure(figure, title):
    """The figure's title and, under the axes, the note of the axes the quantities are in."""
    figure.suptitle(title)
    figure.supxlabel(AXES_NOTE, fontsize="small", x=0.01, ha="left")
