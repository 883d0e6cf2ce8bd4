"""The brush model against the Magic Formula, Figs. 14–16 (Section 2.5).

The brush tire (parabolic pressure, stiff carcass) is matched to the
pure-slip model as in Section 2.5: the same braking and cornering stiffness
(53), the same peak forces (μa = μs = F0*/Fz, so ρ = 1) and the contact
half-length a = 3Cz/Cα of (142), (66).

* Fig. 14: −Fx, −Fy and Mz against λ at α ∈ {0, 5, 10, 20} deg.
* Fig. 15: the same against α at λ ∈ {0, 5, 10, 20} %.
  Adhesive parts dotted, sliding parts dashed, totals solid, and the
  pure-slip reference dash-dotted; for Mz, M″z dotted and M′z dashed.
* Fig. 16: −Fy against −Fx for λ ∈ [0, 100] % at α = 5, 10 and 20 deg.
"""

import _common
import numpy as np

from combined_slip import BrushTire

ALPHAS_DEG = (0.0, 5.0, 10.0, 20.0)
LAMBDAS_PERCENT = (0.0, 5.0, 10.0, 20.0)
ENVELOPE_ALPHAS_DEG = (5.0, 10.0, 20.0)


def matching_brush(pure_slip, Fz):
    """Brush tire with the stiffness (53), (66) and peaks of ``pure_slip`` at load Fz, Section 2.5."""
    c_lambda, c_alpha, c_z = (float(value) for value in pure_slip.stiffness(Fz))
    peak_x, peak_y = (float(value) for value in pure_slip.peaks(Fz))
    return BrushTire(Cx=c_lambda, Cy=c_alpha, a=3.0 * c_z / c_alpha, mu_ax=peak_x / Fz, mu_ay=peak_y / Fz)


def compute_brush_vs_lambda(brush, reference, Fz, alphas_deg=ALPHAS_DEG, points=201):
    """Fig. 14: brush forces and moments over λ ∈ [0, 1] at fixed α; reference F0x(λ)."""
    lam = np.linspace(0.0, 1.0, points)
    return _common.compute_sweep(
        lambda l, a: brush.combined(l, a, Fz),
        "lam",
        lam,
        np.deg2rad(alphas_deg),
        reference=(reference.fx0(lam, Fz), None, None),
    )


def compute_brush_vs_alpha(
    brush, reference, Fz, lambdas_percent=LAMBDAS_PERCENT, points=201, alpha_max_deg=30.0
):
    """Fig. 15: brush forces and moments over α ∈ [0, alpha_max] at fixed λ; reference F0y(α), M0z(α)."""
    alpha = np.deg2rad(np.linspace(0.0, alpha_max_deg, points))
    return _common.compute_sweep(
        lambda l, a: brush.combined(l, a, Fz),
        "alpha",
        alpha,
        np.asarray(lambdas_percent) / 100.0,
        reference=(None, reference.fy0(alpha, Fz), reference.mz0(alpha, Fz)),
    )


def compute_brush_envelope(brush, Fz, alphas_deg=ENVELOPE_ALPHAS_DEG, points=201):
    """Fig. 16: brush (Fx, Fy) for λ ∈ [0, 1] at fixed α, arrays of shape (len(alphas), points)."""
    lam = np.linspace(0.0, 1.0, points)
    forces = brush.combined(lam[None, :], np.deg2rad(alphas_deg)[:, None], Fz)
    return np.asarray(alphas_deg, dtype=float), forces.Fx, forces.Fy


# α = 10° and 20° share the friction ellipse once both slips slide fully: the lower
# angle is drawn wide and pale, the higher one dashed on top, so both stay visible.
ENVELOPE_STYLES = (
    dict(linestyle="-", linewidth=1.6),
    dict(linestyle="-", linewidth=5.0, alpha=0.45),
    dict(linestyle="--", linewidth=1.8),
)


def plot_brush_envelope(alphas_deg, Fx, Fy, Fz):
    """Fig. 16: −Fy against −Fx for λ from 0 (on the −Fy axis) to 100 %."""
    fig, axes = _common.new_figure(1, 1, figsize=(7.2, 6.4))
    ax = axes[0, 0]
    for alpha, fx, fy, style in zip(alphas_deg, Fx, Fy, ENVELOPE_STYLES):
        ax.plot(-fx, -fy, label=f"α = {alpha:g}°", **style)
    ax.set(xlabel="−Fx (N), braking", ylabel="−Fy (N), cornering")
    ax.set_title(
        "where the curves meet the whole contact patch slides:\n"
        "the force lies on the ellipse of the friction coefficients",
        fontsize="small",
    )
    ax.set_aspect("equal")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.grid(True, alpha=0.3)
    ax.legend(title="λ from 0 to 100 %", fontsize="small", title_fontsize="small", loc="lower left")
    fig.suptitle(f"Fig. 16: brush model, −Fy against −Fx\nFz = {Fz:.0f} N")
    return fig


def main(argv=None):
    """Write fig14_brush_vs_lambda.png, fig15_brush_vs_alpha.png and fig16_brush_fy_fx.png."""
    args = _common.parse_args(__file__, __doc__.splitlines()[0], argv)
    pure = _common.pure_slip_model(args)
    brush = matching_brush(pure, args.Fz)
    Fz = args.Fz
    return [
        _common.save_figure(
            _common.plot_sweep(
                compute_brush_vs_lambda(brush, pure, Fz), f"Fig. 14: brush model vs λ, Fz = {Fz:.0f} N"
            ),
            args,
            "fig14_brush_vs_lambda",
        ),
        _common.save_figure(
            _common.plot_sweep(
                compute_brush_vs_alpha(brush, pure, Fz), f"Fig. 15: brush model vs α, Fz = {Fz:.0f} N"
            ),
            args,
            "fig15_brush_vs_alpha",
        ),
        _common.save_figure(
            plot_brush_envelope(*compute_brush_envelope(brush, Fz), Fz), args, "fig16_brush_fy_fx"
        ),
    ]


if __name__ == "__main__":
    main()
