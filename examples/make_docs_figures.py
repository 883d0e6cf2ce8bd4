"""Regenerate the small images of the README and docs/library.md from the figure scripts.

Each image is 800×500 px (dpi 80) and drawn by the plotting functions of the
figure scripts with the default pure-slip model, or the one the common
options ask for:

* docs/fig23_pure_slip.png: pure slip, Fig. 23 (fig23_pure_slip.py);
* docs/fig24_combined.png: combined slip against λ, Fig. 24 (fig24_26_combined.py);
* docs/fig27_direction.png: force direction, Fig. 27 (fig27_force_direction.py);
* docs/fig30_comparison.png: comparison with earlier models, Fig. 30 (fig30_comparison.py).
"""

import _common
import fig23_pure_slip
import fig24_26_combined
import fig27_force_direction
import fig30_comparison

DOCS_DIR = _common.EXAMPLES_DIR.parent / "docs"
DOCS_DPI = 80
DOCS_COLORS = 256  # a full palette: the pale baseline colours of Fig. 30 stay apart; each image under 60 KB
COMBINED_ALPHAS_DEG = (2.0, 5.0, 10.0)  # three columns stay legible at 800×500


def docs_figures(args, pure):
    """(name, figure) pairs of the docs images, drawn by the scripts' compute_/plot_ functions."""
    Fz = args.Fz
    proposed = _common.combined_model(args, pure)
    uncorrected = _common.combined_model(args, pure, driving_correction=False)
    yield (
        "fig23_pure_slip",
        fig23_pure_slip.plot_pure_slip(
            fig23_pure_slip.compute_pure_slip(proposed, uncorrected, Fz), proposed, Fz
        ),
    )
    yield (
        "fig24_combined",
        _common.plot_sweep(
            fig24_26_combined.compute_combined_vs_lambda(proposed, Fz, alphas_deg=COMBINED_ALPHAS_DEG),
            f"Fig. 24: proposed model vs λ, Fz = {Fz:.0f} N",
        ),
    )
    directions = [
        fig27_force_direction.compute_direction(_common.combined_model(args, pure, friction=friction), Fz)
        for friction in fig27_force_direction.FRICTION_LAWS
    ]
    yield "fig27_direction", fig27_force_direction.plot_direction(directions, Fz)
    yield "fig30_comparison", fig30_comparison.plot_comparison(fig30_comparison.compute_all(args, pure), Fz)


def main(argv=None):
    """Write the docs images into docs/ (or --out); returns the paths written."""
    parser = _common.build_parser(__file__, __doc__.splitlines()[0])
    parser.set_defaults(out=DOCS_DIR)
    args = _common.validate_args(parser, parser.parse_args(argv))
    pure = _common.pure_slip_model(args)
    return [
        _common.save(fig, args.out, name, dpi=DOCS_DPI, colors=DOCS_COLORS)
        for name, fig in docs_figures(args, pure)
    ]


if __name__ == "__main__":
    for path in main():
        print(f"{path}  {path.stat().st_size / 1024:.0f} KB")
