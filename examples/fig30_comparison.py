"""The proposed models against earlier combined-slip models, Fig. 30 (Section 5.4).

Two proposed models: deformation-invariant adhesion with collinear
velocity-invariant sliding (Properties 5 and 11, top row) and the
region-invariant collinear model (Properties 8 and 9, bottom row), each
against COMBINATOR (21) (dotted) and Bakker, Pacejka and Lidner 1989,
(111)-(113) (dash-dotted), with the friction ellipse (13), the Kamm circle
(15), Nicholas–Comstock (16), Bakker, Nyborg and Pacejka 1987 (17), Dugoff
(1970), TMeasy's combined slip and Pacejka's similarity method as thin
lines. −Fy against −Fx for λ ∈ [0, 100] % (braking to wheel lock) at a
small and a larger slip angle. At the small angle COMBINATOR's lateral
force first grows when braking starts, the proposed models' hardly does.
"""

from typing import NamedTuple

import _common
import matplotlib.pyplot as plt
import numpy as np

from combined_slip import BASELINES

ALPHAS_DEG = (2.0, 5.0)
PROPOSED = {
    "deformation adhesion + collinear velocity sliding": dict(adhesion="deformation", sliding="velocity"),
    "region-invariant collinear": dict(adhesion="region", sliding="region"),
}
MAIN_BASELINES = {"combinator": ("COMBINATOR", ":"), "bakker1989": ("Bakker '89", "-.")}
THIN_BASELINES = {
    "ellipse": "friction ellipse",
    "kamm": "Kamm circle",
    "nicholas_comstock": "Nicholas–Comstock",
    "bakker1987": "Bakker '87",
    "dugoff": "Dugoff",
    "tmeasy": "TMeasy",
    "similarity": "Pacejka similarity",
}
# Pale, distinct colours: the earlier models stay identifiable without hiding the three drawn over them.
THIN_COLORS = ("#9ecae1", "#a1d99b", "#fdae6b", "#bcbddc", "#fa9fb5", "#bdbdbd", "#d9c27a")


class ModelCurves(NamedTuple):
    """(Fx, Fy) in N of one model over λ, shape (len(alphas), len(lam))."""

    name: str
    Fx: np.ndarray
    Fy: np.ndarray


class Comparison(NamedTuple):
    """Fig. 30: the proposed model of one row and the baselines on the same grid."""

    title: str
    lam: np.ndarray
    alphas: np.ndarray
    proposed: ModelCurves
    baselines: dict  # BASELINES key -> ModelCurves


def model_curves(name, model, lam, alphas, v, Fz):
    """(Fx, Fy) of ``model`` over λ (columns) at each α (rows), at speed v.

    Some baselines return Fx of a shape that only depends on λ (the friction
    ellipse's Fx = F0x(λ)); both are broadcast to the full grid.
    """
    forces = model.evaluate(lam[None, :], alphas[:, None], v, Fz)
    Fx, Fy = np.broadcast_arrays(forces.Fx, forces.Fy)
    return ModelCurves(name, Fx, Fy)


def compute_comparison(title, model, Fz, alphas_deg=ALPHAS_DEG, points=201):
    """Fig. 30, one row: ``model`` and every baseline on the pure-slip model of ``model``, at v = v0."""
    lam = np.linspace(0.0, 1.0, points)
    alphas = np.deg2rad(alphas_deg)
    baselines = {
        key: model_curves(
            key,
            BASELINES[key](model.pure_slip, carcass_compensation=model.carcass_compensation),
            lam,
            alphas,
            model.v0,
            Fz,
        )
        for key in (*MAIN_BASELINES, *THIN_BASELINES)
    }
    return Comparison(title, lam, alphas, model_curves(title, model, lam, alphas, model.v0, Fz), baselines)


def lateral_rise(curves):
    """max over λ of |Fy| less |Fy(λ = 0)|, per α: how much braking first adds to the side force."""
    magnitude = np.abs(curves.Fy)
    return magnitude.max(axis=1) - magnitude[:, 0]


def plot_comparison(comparisons, Fz):
    """Fig. 30: rows are the proposed models, columns the slip angles; −Fy against −Fx.

    The proposed model is the thick black line, COMBINATOR and Bakker '89 are
    dotted and dash-dotted over it (the black shows through their gaps where
    they agree), the other baselines thin pale lines behind; the legend sits
    beside the axes, off the data.
    """
    alphas = comparisons[0].alphas
    fig, axes = _common.new_figure(len(comparisons), len(alphas), figsize=(11.0, 6.25))
    for row, comparison in zip(axes, comparisons):
        for i, (ax, alpha) in enumerate(zip(row, alphas)):
            for n, key in enumerate(THIN_BASELINES):
                curves = comparison.baselines[key]
                ax.plot(-curves.Fx[i], -curves.Fy[i], color=THIN_COLORS[n], linewidth=0.9, zorder=1)
            for key, (_, style) in MAIN_BASELINES.items():
                curves = comparison.baselines[key]
                color = "C3" if key == "combinator" else "C0"
                ax.plot(-curves.Fx[i], -curves.Fy[i], style, color=color, linewidth=1.8, zorder=3)
            proposed = comparison.proposed
            ax.plot(-proposed.Fx[i], -proposed.Fy[i], "k-", linewidth=3.0, zorder=2)
            ax.set(xlabel="−Fx (N), braking", ylabel="−Fy (N), cornering")
            ax.set_title(f"{comparison.title}, α = {_common.degrees(alpha):g}°", fontsize="medium")
            ax.set_xlim(left=0.0)
            ax.set_ylim(bottom=0.0)
            ax.grid(True, alpha=0.3)
    handles = [plt.Line2D([], [], color="k", linewidth=3.0, label="proposed (row title)")]
    handles += [
        plt.Line2D(
            [], [], linestyle=style, color="C3" if key == "combinator" else "C0", linewidth=1.8, label=label
        )
        for key, (label, style) in MAIN_BASELINES.items()
    ]
    handles += [
        plt.Line2D([], [], color=THIN_COLORS[n], linewidth=0.9, label=label)
        for n, label in enumerate(THIN_BASELINES.values())
    ]
    fig.legend(handles=handles, loc="outside right center", fontsize="small")
    fig.suptitle(f"Fig. 30: combined models, λ from 0 to 100 % along each curve, Fz = {Fz:.0f} N")
    return fig


def compute_all(args, pure, **grid):
    """Fig. 30 comparisons, one per proposed model of PROPOSED."""
    return [
        compute_comparison(title, _common.combined_model(args, pure, **variant), args.Fz, **grid)
        for title, variant in PROPOSED.items()
    ]


def main(argv=None):
    """Write fig30_comparison.png; returns the paths written."""
    args = _common.parse_args(__file__, __doc__.splitlines()[0], argv)
    comparisons = compute_all(args, _common.pure_slip_model(args))
    return [_common.save_figure(plot_comparison(comparisons, args.Fz), args, "fig30_comparison")]


if __name__ == "__main__":
    main()
