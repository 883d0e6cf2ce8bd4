"""Shared command line, model construction and plotting helpers for the figure scripts.

Every script accepts the options of :func:`parse_args`, builds its pure-slip
model with :func:`pure_slip_model` and its combined model with
:func:`combined_model`, and writes PNGs with :func:`save`. Slips are plotted
in the report's units (λ in %, α in deg), forces in N and moments in N·m.
"""

import argparse
import io
import sys
from pathlib import Path
from typing import NamedTuple

from combined_slip.extras import command_line, require

try:
    import matplotlib
except ModuleNotFoundError:
    with command_line(Path(sys.argv[0]).name):  # one line that says what to install, not a traceback
        require("plotting", "matplotlib")
    raise

matplotlib.use("Agg")  # before pyplot: scripts and tests never open a window

import matplotlib.pyplot as plt
import numpy as np
import PIL.Image

import combined_slip
from combined_slip import MagicFormula, MagicFormulaTire, TirTire
from combined_slip.data import tir_files, tir_path
from combined_slip.pure_slip import TirError

EXAMPLES_DIR = Path(__file__).resolve().parent
DEFAULT_LOAD = 4000.0  # N
DPI = 100
FIGURE_SIZE = (10.0, 6.25)  # inches: 1000×625 px at DPI, 800×500 px at dpi 80
FORMATS = ("png", "pdf", "svg")

# Line styles of the report's figures: total force solid, adhesive part
# dotted, sliding part dashed, pure-slip (Magic Formula) reference dash-dotted.
TOTAL = dict(linestyle="-")
ADHESION = dict(linestyle=":")
SLIDING = dict(linestyle="--")
REFERENCE = dict(linestyle="-.", color="0.4")


def magic_formula_channel(text):
    """A :class:`MagicFormula` from the text ``"B,C,D,E"`` of an ``--mf-*`` option."""
    try:
        values = [float(part) for part in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected four numbers B,C,D,E, got {text!r}") from None
    if len(values) != 4:
        raise argparse.ArgumentTypeError(f"expected four numbers B,C,D,E, got {text!r}")
    try:
        return MagicFormula(*values)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def positive_float(text):
    """A float > 0, for options such as --rho-x."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not value > 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def tir_source(text):
    """The path of a ``--tir`` value: an existing file, or a shipped one by name (as the FMU's tir_file)."""
    path = Path(text)
    if path.is_file() or path.name != text or text not in tir_files():
        return path
    return tir_path(text)


def build_parser(script, description):
    """Argument parser with the options every figure script shares.

    ``script`` is the script's ``__file__``; its stem names the default
    output folder examples/output/<stem>.
    """
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument(
        "--out",
        type=Path,
        default=EXAMPLES_DIR / "output" / Path(script).stem,
        help="folder for the figures (default: examples/output/<script name>)",
    )
    parser.add_argument(
        "--format", choices=FORMATS, default="png", help="file format of the figures (default: png)"
    )
    source = parser.add_argument_group("pure-slip curves (default: the library's MagicFormulaTire)")
    source.add_argument(
        "--tir",
        type=tir_source,
        metavar="FILE",
        help="read the pure-slip curves from a .tir property file, or a shipped one by name "
        f"({', '.join(tir_files())})",
    )
    for channel, what in (("x", "F0x(λ)"), ("y", "F0y(α)"), ("z", "M0z(α)")):
        source.add_argument(
            f"--mf-{channel}",
            type=magic_formula_channel,
            metavar="B,C,D,E",
            help=f"Magic Formula coefficients of {what}, D per unit load",
        )
    parser.add_argument(
        "--Fz",
        type=float,
        help=f"normal load in N (default: the --tir file's FNOMIN, else {DEFAULT_LOAD:g})",
    )
    parser.add_argument(
        "--v0", type=positive_float, help="speed of the pure-slip curves in m/s (default: the model's)"
    )
    parser.add_argument("--rho-x", type=positive_float, default=1.0, help="μax/μsx, > 0 (default: 1)")
    parser.add_argument("--rho-y", type=positive_float, default=1.0, help="μay/μsy, > 0 (default: 1)")
    return parser


def parse_args(script, description, argv=None):
    """Parsed and checked common options of :func:`build_parser`."""
    parser = build_parser(script, description)
    return validate_args(parser, parser.parse_args(argv))


def validate_args(parser, args):
    """``args`` with its pure-slip model read (``args.pure_slip``), or a clean parser error.

    Checks that the .tir and Magic Formula options are exclusive, that Fz > 0
    and that the .tir file loads, so that no bad option ends in a traceback.
    Without --Fz the load is the .tir file's rated load FNOMIN, else DEFAULT_LOAD.
    """
    if args.tir is not None and any(getattr(args, f"mf_{c}") is not None for c in "xyz"):
        parser.error("--tir and --mf-x/--mf-y/--mf-z are exclusive")
    if args.Fz is not None and not args.Fz > 0.0:
        parser.error(f"--Fz must be > 0, got {args.Fz}")
    if args.tir is not None:
        try:
            args.pure_slip = TirTire(args.tir)
        except TirError as error:
            parser.error(f"--tir: {error}")
        args.tire_name = args.tir.name
        if args.Fz is None:
            args.Fz = args.pure_slip.tir.coefficient("FNOMIN")
    else:
        channels = {c: getattr(args, f"mf_{c}") for c in "xyz" if getattr(args, f"mf_{c}") is not None}
        args.pure_slip = MagicFormulaTire(**channels)
        args.tire_name = "Magic Formula (--mf-*)" if channels else "default Magic Formula"
    if args.Fz is None:
        args.Fz = DEFAULT_LOAD
    return args


def pure_slip_model(args):
    """The pure-slip model the options ask for: a .tir file or a MagicFormulaTire (read by validate_args)."""
    return args.pure_slip


def combined_model(args, pure_slip, **variant):
    """:class:`combined_slip.CombinedSlip` on ``pure_slip`` with the options' v0 and ρ.

    ``variant`` takes the remaining keyword arguments (adhesion, sliding,
    friction, driving_correction, ...); the default is the report's proposed
    model, deformation-invariant adhesion with collinear velocity-invariant
    sliding (Section 5.3), with the report's limit slips (94a) and (105).
    """
    variant = {"carcass_compensation": True, **variant}
    return combined_slip.CombinedSlip(pure_slip, v0=args.v0, rho_x=args.rho_x, rho_y=args.rho_y, **variant)


def percent(lam):
    """λ in %, the report's axis unit."""
    return 100.0 * np.asarray(lam)


def degrees(alpha):
    """α in deg, the report's axis unit."""
    return np.rad2deg(alpha)


class Sweep(NamedTuple):
    """Forces and moments over one slip at a few fixed values of the other (Figs. 14, 15, 24, 25).

    ``swept`` is "lam" (x is λ, ``fixed`` are slip angles α in rad) or
    "alpha" (x is α in rad, ``fixed`` are λ). ``result`` holds arrays of
    shape (len(fixed), len(x)); ``reference`` is None or the pure-slip curves
    (Fx, Fy, Mz) over x, each an array or None, drawn where the fixed slip is 0.
    """

    swept: str
    x: np.ndarray
    fixed: np.ndarray
    result: tuple
    reference: tuple | None


def compute_sweep(evaluate, swept, x, fixed, reference=None):
    """A :class:`Sweep` from ``evaluate(lam, alpha)`` on the grid of x and the fixed slips."""
    x, fixed = np.asarray(x, dtype=float), np.asarray(fixed, dtype=float)
    lam, alpha = (x[None, :], fixed[:, None]) if swept == "lam" else (fixed[:, None], x[None, :])
    return Sweep(swept, x, fixed, evaluate(lam, alpha), reference)


def result_row(result, i):
    """Row i of every field of a result NamedTuple of 2-D arrays."""
    return type(result)(*(field[i] for field in result))


def plot_sweep(sweep, title):
    """Grid of Fx, Fy, Mz (rows) with their parts, one column per fixed slip (Figs. 14, 15, 24, 25)."""
    fig, axes = new_figure(3, len(sweep.fixed), sharex=True, sharey="row")
    by_lambda = sweep.swept == "lam"
    x = percent(sweep.x) if by_lambda else degrees(sweep.x)
    for j, value in enumerate(sweep.fixed):
        column = axes[:, j]
        pure_slip_cut = value == 0.0  # the only column the pure-slip reference describes
        plot_parts(
            column, x, result_row(sweep.result, j), reference=sweep.reference if pure_slip_cut else None
        )
        column[0].set_title(f"α = {degrees(value):g}°" if by_lambda else f"λ = {percent(value):g} %")
        column[-1].set_xlabel("λ (%)" if by_lambda else "α (deg)")
        for ax in column:
            ax.grid(True, alpha=0.3)
    label_parts_rows(axes[:, 0])
    parts_legend(fig, "outside right upper", reference=sweep.reference is not None)
    parts_legend(fig, "outside right lower", reference=False, moment=True)
    fig.suptitle(title)
    return fig


def plot_parts(axes, x, result, reference=None):
    """Fx, Fy and Mz with their parts on a column of three axes (Figs. 14, 15, 24, 25).

    Forces are drawn as −Fx and −Fy (positive for braking and α > 0); parts
    follow the report: total solid, adhesive dotted, sliding dashed, and for
    the moment M′z dashed and M″z dotted. ``reference`` is an optional
    sequence of three curves (or None) drawn dash-dotted.
    """
    ax_x, ax_y, ax_z = axes
    color = ax_x.plot(x, -result.Fx, **TOTAL)[0].get_color()
    ax_x.plot(x, -result.Fx_adhesion, color=color, **ADHESION)
    ax_x.plot(x, -result.Fx_sliding, color=color, **SLIDING)
    ax_y.plot(x, -result.Fy, color=color, **TOTAL)
    ax_y.plot(x, -result.Fy_adhesion, color=color, **ADHESION)
    ax_y.plot(x, -result.Fy_sliding, color=color, **SLIDING)
    ax_z.plot(x, result.Mz, color=color, **TOTAL)
    ax_z.plot(x, result.Mz_lateral, color=color, **SLIDING)
    ax_z.plot(x, result.Mz_deformation, color=color, **ADHESION)
    for ax, curve, sign in zip(axes, reference or (None, None, None), (-1.0, -1.0, 1.0)):
        if curve is not None:
            ax.plot(x, sign * curve, **REFERENCE)


def label_parts_rows(axes):
    """y labels of a Fx/Fy/Mz column drawn by :func:`plot_parts`."""
    for ax, text in zip(axes, ("−Fx (N)", "−Fy (N)", "Mz (N·m)")):
        ax.set_ylabel(text)


def parts_legend(fig, loc, reference=True, moment=False):
    """Legend of the line styles of :func:`plot_parts` (forces, or the moment), beside the axes at ``loc``.

    Outside the axes, so that it covers no curve; the primes of M′z and M″z
    are set in mathtext, where they are legible at legend size.
    """
    if moment:
        styles = [("$M_z$", TOTAL), ("$M'_z$, lateral force", SLIDING), ("$M''_z$, deformation", ADHESION)]
        title = "moment"
    else:
        styles = [("total", TOTAL), ("adhesion", ADHESION), ("sliding", SLIDING)]
        title = "forces"
    handles = [plt.Line2D([], [], color="k", label=text, **style) for text, style in styles]
    if reference:
        handles.append(plt.Line2D([], [], label="pure-slip model", **REFERENCE))
    fig.legend(handles=handles, loc=loc, title=title)


def new_figure(rows, columns, figsize=FIGURE_SIZE, **kwargs):
    """A constrained-layout figure and its 2-D axes array."""
    return plt.subplots(rows, columns, figsize=figsize, layout="constrained", squeeze=False, **kwargs)


def new_mosaic(mosaic):
    """A constrained-layout figure of FIGURE_SIZE and its axes dict, from a subplot mosaic."""
    return plt.subplot_mosaic(mosaic, figsize=FIGURE_SIZE, layout="constrained")


def save_figure(fig, args, name):
    """Write a script's figure as the common options ask: named after the tire, in --out, as --format."""
    title = fig._suptitle if fig._suptitle is not None else fig.axes[0].title
    title.set_text(f"{title.get_text()} — {args.tire_name}")
    return save(fig, args.out, name, file_format=args.format)


def save(fig, out_dir, name, dpi=DPI, colors=None, file_format="png"):
    """Write ``fig`` as out_dir/name.<file_format>, close it, print and return the path.

    ``colors`` reduces a PNG to a palette of that many colours, which makes
    line plots several times smaller (for the committed docs images).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{name}.{file_format}"
    if file_format != "png":
        fig.savefig(path)
    elif colors is None:
        fig.savefig(path, dpi=dpi, pil_kwargs={"optimize": True})
    else:
        buffer = io.BytesIO()
        fig.savefig(buffer, dpi=dpi, format="png")
        image = PIL.Image.open(buffer).convert("RGB")
        image.quantize(colors=colors, method=PIL.Image.Quantize.MEDIANCUT).save(path, optimize=True)
    plt.close(fig)
    print(f"wrote {path}")
    return path
