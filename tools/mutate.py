"""Mutation testing: does the suite catch deliberate bugs in the model, the baselines, the .tir curves and C?

    python tools/mutate.py              # apply every mutant in turn, print killed/survived
    python tools/mutate.py --list       # the mutants, numbered, with the tests that must kill them
    python tools/mutate.py 3 7          # only mutants 3 and 7

Each mutant replaces one exact piece of text in one file. The script copies
the tree (the files git knows, as they are in the working tree) into a
temporary folder once, checks that each selection of tests passes there
unmutated, then for each mutant writes the mutated file into the copy, runs
the mutant's tests with pytest and puts the file back. A mutant is killed
when its tests fail. The working tree is never written to.

The exit status is 0 only when every selected mutant was killed; a mutant
whose text is no longer in its file, or whose tests do not run cleanly
unmutated, is an error. File paths live in FILES alone, so a file that moves
is a one-line change here.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT = 900  # s for one pytest run

FILES = {
    "combined": "fmu_src/combined_slip/model/combined.py",
    "partition": "fmu_src/combined_slip/model/partition.py",
    "slips": "fmu_src/combined_slip/model/slips.py",
    "relaxation": "fmu_src/combined_slip/model/relaxation.py",
    "baselines": "fmu_src/combined_slip/comparison/baselines.py",
    "tir_tire": "fmu_src/combined_slip/pure_slip/tir_tire.py",
    "table": "fmu_src/combined_slip/pure_slip/table.py",
    "c_combined": "fmu_src/native/model/combined.c",
    "c_partition": "fmu_src/native/model/partition.c",
    "c_relaxation": "fmu_src/native/model/relaxation.c",
    "c_tir_tire": "fmu_src/native/pure_slip/tir_tire.c",
}

# Test selections, as pytest arguments: each stops at its first failure.
OFFSETS = ("tests/test_combined.py", "-k", "offsets")
DRIVING = ("tests/test_combined.py", "-k", "driving_correction")
DERIVED_LIMITS = (
    "tests/test_combined.py",
    "-k",
    "derived_limit_slips or carcass_compensation or limit_slips_from",
)
BRUSH = ("tests/test_combined.py", "-k", "brush_identity")
VELOCITY = ("tests/test_combined.py", "-k", "velocity_dependence or brush_identity")
SLIPS = ("tests/test_slips.py",)
TABLE = ("tests/test_pure_slip.py", "-k", "table")
BASELINES = ("tests/test_baselines.py",)
TIR_CURVES = ("tests/test_tir.py", "-k", "hand_written")
PYTHON_RELAXATION = ("tests/test_fmu.py", "-k", "relaxation and python")
NATIVE_RELAXATION = ("tests/test_fmu.py", "-k", "relaxation and native")
NATIVE_VECTORS = ("tests/test_native.py", "-k", "matches_the_vectors")
NATIVE_TIR = ("tests/test_tir_native.py", "-k", "c_matches_python")


class Mutant(NamedTuple):
    """One deliberate bug: ``original`` (once in FILES[file]) becomes ``replacement``."""

    description: str
    file: str
    original: str
    replacement: str
    tests: tuple

    @property
    def path(self):
        return FILES[self.file]


MUTANTS = [
    Mutant(
        "Fy and Mz offsets weighted with rho_y instead of rho_x",
        "combined",
        "lateral_weight = adhesion_fraction(pure_normalised_slip_x(lam, limit_x), rho_x)",
        "lateral_weight = adhesion_fraction(pure_normalised_slip_x(lam, limit_x), rho_y)",
        OFFSETS,
    ),
    Mutant(
        "driving-side adhesion slip (107) as -lambda/(1 - lambda)",
        "combined",
        "braking_slip = np.abs(lam0) / (1.0 - 2.0 * np.minimum(lam0, 0.0))",
        "braking_slip = np.abs(lam0) / (1.0 - np.minimum(lam0, 0.0))",
        DRIVING,
    ),
    Mutant(
        "driving-side sliding (109) reads the adhesion slip (107)",
        "combined",
        "return np.sign(lam0) * centred(np.abs(lam0))",
        "return np.sign(lam0) * centred(np.abs(lam0) / (1.0 - 2.0 * np.minimum(lam0, 0.0)))",
        DRIVING,
    ),
    Mutant(
        "carcass-compensated limit slip (105) with C_lambda and C_alpha swapped",
        "combined",
        "limit_y = peak_y * (2.0 / c_lambda + 1.0 / c_alpha)",
        "limit_y = peak_y * (2.0 / c_alpha + 1.0 / c_lambda)",
        DERIVED_LIMITS,
    ),
    Mutant(
        "longitudinal limit slip (94a) from C_alpha",
        "combined",
        "limit_x = 3.0 * peak_x / c_lambda",
        "limit_x = 3.0 * peak_x / c_alpha",
        DERIVED_LIMITS,
    ),
    Mutant(
        "Fx offset weighted with rho_x instead of rho_y",
        "combined",
        "pure_normalised_slip_y(kin.sin_alpha, kin.cos_alpha, limit_y), rho_y",
        "pure_normalised_slip_y(kin.sin_alpha, kin.cos_alpha, limit_y), rho_x",
        OFFSETS,
    ),
    Mutant(
        "stiff-carcass limit slip (94b) from C_lambda",
        "combined",
        "limit_y = 3.0 * peak_y / c_alpha",
        "limit_y = 3.0 * peak_y / c_lambda",
        DERIVED_LIMITS,
    ),
    Mutant(
        "M'z with |sin beta| for |sin beta_f| (errata 3 undone)",
        "combined",
        "abs_sin_f = np.abs(sin_f)",
        "abs_sin_f = np.abs(kin.sin_beta)",
        BRUSH,
    ),
    Mutant(
        "adhesive deformation torque (61) with 1 for 4/3",
        "combined",
        "(4.0 / 3.0) * scale_x * scale_y",
        "1.0 * scale_x * scale_y",
        BRUSH,
    ),
    Mutant(
        "adhesion scale without rho",
        "combined",
        "(3.0 * rho)\n        * sigma",
        "3.0\n        * sigma",
        BRUSH,
    ),
    Mutant(
        "sliding load fraction psi^2 (3 - psi)",
        "partition",
        "return psi * psi * (3.0 - 2.0 * psi)",
        "return psi * psi * (3.0 - psi)",
        BRUSH,
    ),
    Mutant(
        "adhesive trail (a/3)(4 psi + 1)",
        "partition",
        "return half_length * (4.0 * psi - 1.0) / 3.0",
        "return half_length * (4.0 * psi + 1.0) / 3.0",
        BRUSH,
    ),
    Mutant(
        "collinear friction direction with the MDR weights",
        "partition",
        "wx, wy = mu_y * cos_beta, mu_x * sin_beta",
        "wx, wy = mu_x * cos_beta, mu_y * sin_beta",
        BRUSH,
    ),
    Mutant(
        "velocity-invariant slip (155) without v/v0",
        "slips",
        "return np.minimum(speed_ratio * kin.slip_speed, 1.0)",
        "return np.minimum(kin.slip_speed, 1.0)",
        VELOCITY,
    ),
    Mutant(
        "deformation-invariant slip angle (150b) without 1 - lambda",
        "slips",
        "return _lateral_pure_slip(kin.sin_alpha, kin.denominator)",
        "return _lateral_pure_slip(kin.sin_alpha, kin.cos_alpha)",
        SLIPS,
    ),
    Mutant(
        "slip lag (11) decays with exp(-h/sigma)",
        "relaxation",
        "decay = math.exp(-speed * step / relaxation_length)",
        "decay = math.exp(-step / relaxation_length)",
        PYTHON_RELAXATION,
    ),
    Mutant(
        "Bakker 1987 (18) with cos^2 of beta*",
        "baselines",
        "self.pure_slip.fx0(region_invariant_slip_x(kin, limit_x), Fz) * cos_n,",
        "self.pure_slip.fx0(region_invariant_slip_x(kin, limit_x), Fz) * cos_n**2,",
        BASELINES,
    ),
    Mutant(
        "Bakker 1989 (20a) with cos^2 for sin^2",
        "baselines",
        "Fx_mag = force_x - shift * sin_n**2",
        "Fx_mag = force_x - shift * cos_n**2",
        BASELINES,
    ),
    Mutant(
        "COMBINATOR (21a) with cos beta for cos^2 beta",
        "baselines",
        "np.abs(self.pure_slip.fx0(s, Fz)) * kin.cos_beta**2",
        "np.abs(self.pure_slip.fx0(s, Fz)) * kin.cos_beta",
        BASELINES,
    ),
    Mutant(
        "Kamm circle (15) without k_s",
        "baselines",
        "self.k_s * magnitude * kin.sin_beta",
        "magnitude * kin.sin_beta",
        BASELINES,
    ),
    Mutant(
        "Nicholas-Comstock (16a) weighted by the longitudinal secant",
        "baselines",
        "Fx0 * np.abs(ky) / norm",
        "Fx0 * np.abs(kx) / norm",
        BASELINES,
    ),
    Mutant(
        ".tir Kx without exp(PKX3 dfz)",
        "tir_tire",
        'K = Fz * (c["PKX1"] + c["PKX2"] * dfz) * np.exp(c["PKX3"] * dfz) * c["LKX"]',
        'K = Fz * (c["PKX1"] + c["PKX2"] * dfz) * c["LKX"]',
        TIR_CURVES,
    ),
    Mutant(
        ".tir longitudinal shift SHx subtracted",
        "tir_tire",
        "kx = kappa + x.SH",
        "kx = kappa - x.SH",
        TIR_CURVES,
    ),
    Mutant(
        ".tir residual-torque shift SHf without SVy/Ky",
        "tir_tire",
        "SHf = lateral.SH + lateral.SV / _guarded(lateral.K)",
        "SHf = lateral.SH",
        TIR_CURVES,
    ),
    Mutant(
        "table stiffness from the driving side alone at a node at zero slip",
        "table",
        "slope = 0.5 * (segment[:, i - 1] + segment[:, i]) if grid[i] == 0.0 else segment[:, i - 1]",
        "slope = segment[:, i - 1]",
        TABLE,
    ),
    Mutant(
        "C: Fy and Mz offsets weighted with rho_y",
        "c_combined",
        "pure_normalised_slip_x(lam, curves.limit_x), model->rho_x)",
        "pure_normalised_slip_x(lam, curves.limit_x), model->rho_y)",
        NATIVE_VECTORS,
    ),
    Mutant(
        "C: driving-side adhesion slip (107) as -lambda/(1 - lambda)",
        "c_combined",
        "fabs(lam0) / (1.0 - 2.0 * smaller(lam0, 0.0))",
        "fabs(lam0) / (1.0 - smaller(lam0, 0.0))",
        NATIVE_VECTORS,
    ),
    Mutant(
        "C: limit slip (105) with C_lambda and C_alpha swapped",
        "c_combined",
        "peak_y * (2.0 / curves->c_lambda + 1.0 / curves->c_alpha)",
        "peak_y * (2.0 / curves->c_alpha + 1.0 / curves->c_lambda)",
        NATIVE_VECTORS,
    ),
    Mutant(
        "C: collinear friction direction with the MDR weights",
        "c_partition",
        "unit_vector(mu_y * cos_beta, mu_x * sin_beta, cos_f, sin_f);",
        "unit_vector(mu_x * cos_beta, mu_y * sin_beta, cos_f, sin_f);",
        NATIVE_VECTORS,
    ),
    Mutant(
        "C: M'z with |sin beta| for |sin beta_f| (errata 3 undone)",
        "c_combined",
        "abs_sin_f = fabs(sin_f);",
        "abs_sin_f = fabs(kin.sin_beta);",
        NATIVE_VECTORS,
    ),
    Mutant(
        "C: slip lag (11) decays with exp(-h/sigma)",
        "c_relaxation",
        "decay = exp(-speed * step / relaxation_length);",
        "decay = exp(-step / relaxation_length);",
        NATIVE_RELAXATION,
    ),
    Mutant(
        "C: .tir Kx without exp(PKX3 dfz)",
        "c_tir_tire",
        "* exp(c[TIR_PKX3] * l.dfz) * c[TIR_LKX];",
        "* c[TIR_LKX];",
        NATIVE_TIR,
    ),
    Mutant(
        "C: .tir residual-torque shift SHf without SVy/Ky",
        "c_tir_tire",
        "z.SHf = y->SH + y->SV / guarded(y->K);",
        "z.SHf = y->SH;",
        NATIVE_TIR,
    ),
]


def stale(mutant, root=ROOT):
    """Why ``mutant`` cannot be applied to the tree at ``root``, or None."""
    path = Path(root) / mutant.path
    if not path.is_file():
        return f"{mutant.path} does not exist"
    count = path.read_text(encoding="utf-8").count(mutant.original)
    if count != 1:
        return f"its original text occurs {count} times in {mutant.path}, not once"
    if mutant.original == mutant.replacement:
        return "its replacement is its original"
    return None


def copy_tree(destination):
    """Copy the files git knows (tracked, or untracked and not ignored) into ``destination``."""
    listing = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        check=True,
    )
    for name in listing.stdout.decode().split("\0"):
        source = ROOT / name
        if name and source.is_file():
            target = destination / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target)


def run_tests(tree, selection):
    """(pytest exit status, its output's last lines) for one selection, run on ``tree``'s sources."""
    environment = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    # The copy's package shadows any installed one, an editable install of the working tree included.
    environment["PYTHONPATH"] = os.pathsep.join(
        filter(None, [str(tree / "fmu_src"), os.environ.get("PYTHONPATH")])
    )
    command = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *selection]
    try:
        run = subprocess.run(
            command, cwd=tree, env=environment, capture_output=True, text=True, timeout=TIMEOUT
        )
    except subprocess.TimeoutExpired:
        return None, f"timed out after {TIMEOUT} s"
    return run.returncode, "\n".join((run.stdout + run.stderr).strip().splitlines()[-5:])


def describe(index, mutant):
    return f"{index:2d}  {mutant.path}: {mutant.description}  [pytest {' '.join(mutant.tests)}]"


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    parser.add_argument("numbers", nargs="*", type=int, help="run only these mutants (as numbered by --list)")
    args = parser.parse_args(argv)
    if args.list:
        for index, mutant in enumerate(MUTANTS, 1):
            print(describe(index, mutant))
        return 0
    unknown = [n for n in args.numbers if not 1 <= n <= len(MUTANTS)]
    if unknown:
        parser.error(f"no mutant numbered {unknown[0]}; there are {len(MUTANTS)} (see --list)")
    chosen = [(n, MUTANTS[n - 1]) for n in (args.numbers or range(1, len(MUTANTS) + 1))]

    errors = {n: reason for n, mutant in chosen if (reason := stale(mutant))}
    killed, survived = [], []
    with tempfile.TemporaryDirectory(prefix="mutate-") as folder:
        tree = Path(folder)
        copy_tree(tree)
        for selection in dict.fromkeys(m.tests for n, m in chosen if n not in errors):
            status, tail = run_tests(tree, selection)
            if status != 0:
                for n, mutant in chosen:
                    if mutant.tests == selection:
                        errors.setdefault(
                            n, f"its tests do not pass unmutated (pytest status {status}):\n{tail}"
                        )
        for n, mutant in chosen:
            if n in errors:
                print(f"error     {describe(n, mutant)}\n          {errors[n]}", flush=True)
                continue
            path = tree / mutant.path
            pristine = path.read_text(encoding="utf-8")
            path.write_text(pristine.replace(mutant.original, mutant.replacement), encoding="utf-8")
            start = time.perf_counter()
            try:
                status, tail = run_tests(tree, mutant.tests)
            finally:
                path.write_text(pristine, encoding="utf-8")
            seconds = time.perf_counter() - start
            if status == 1:
                killed.append(n)
                print(f"killed    {describe(n, mutant)}  ({seconds:.0f} s)", flush=True)
            elif status == 0:
                survived.append(n)
                print(f"SURVIVED  {describe(n, mutant)}  ({seconds:.0f} s)", flush=True)
            else:
                errors[n] = f"pytest status {status} (not a test failure):\n{tail}"
                print(f"error     {describe(n, mutant)}\n          {errors[n]}", flush=True)
    print(f"{len(killed)} killed, {len(survived)} survived, {len(errors)} errors of {len(chosen)} mutants")
    return 0 if not survived and not errors else 1


if __name__ == "__main__":
    sys.exit(main())
