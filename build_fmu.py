"""Build the combined-slip tire FMUs into dist/ from one interface declaration.

    python build_fmu.py            # both FMUs
    python build_fmu.py --python   # only dist/CombinedSlipTire.fmu (pythonfmu)
    python build_fmu.py --native   # only dist/CombinedSlipTireNative.fmu (C, gcc)
    python build_fmu.py --update-description   # rewrite modelDescription/modelDescription.xml

Every build checks that the modelDescription it writes matches the checked-in
modelDescription/modelDescription.xml (for the native FMU, after the fields
that name the binary), and fails if it does not.
"""

import argparse
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent
SOURCE = ROOT / "fmu_src"
sys.path.insert(0, str(SOURCE))

from combined_slip import interface  # noqa: E402

PACKAGE = SOURCE / "combined_slip"
SLAVE = SOURCE / "fmu" / f"{interface.MODEL_NAME}.py"
TIR_DATA = PACKAGE / "data" / "tir"
CHECKED_IN = ROOT / "modelDescription" / "modelDescription.xml"
DIST = ROOT / "dist"
PYTHON_IDENTIFIER = interface.MODEL_NAME
NATIVE_IDENTIFIER = f"{interface.MODEL_NAME}Native"


def python_description():
    """modelDescription.xml of the pythonfmu FMU: the checked-in reference."""
    import pythonfmu

    return interface.model_description(
        PYTHON_IDENTIFIER,
        f"combined-slip {interface.VERSION} build_fmu.py with pythonfmu {pythonfmu.__version__}",
        needs_execution_tool=True,
    )


def tir_resources():
    """(path, name in resources/) of the shipped .tir files and their licences."""
    if not TIR_DATA.is_dir():
        return []
    return [(path, path.name) for path in sorted(TIR_DATA.iterdir()) if path.is_file()]


def rewrite_zip(fmu, description, extra_files):
    """Replace modelDescription.xml in ``fmu`` and add ``extra_files`` [(path, arcname)]."""
    with tempfile.TemporaryDirectory() as scratch:
        rebuilt = Path(scratch) / fmu.name
        with zipfile.ZipFile(fmu) as original, zipfile.ZipFile(rebuilt, "w", zipfile.ZIP_DEFLATED) as target:
            for item in original.infolist():
                if item.filename != "modelDescription.xml" and "__pycache__" not in item.filename:
                    target.writestr(item, original.read(item.filename))
            target.writestr("modelDescription.xml", description)
            for path, arcname in extra_files:
                target.write(path, arcname)
        shutil.move(rebuilt, fmu)


def check_description(description, reference=None):
    """Fail if ``description`` differs from the checked-in modelDescription.xml."""
    reference = CHECKED_IN.read_text(encoding="utf-8") if reference is None else reference
    if description != reference:
        raise SystemExit(
            f"the generated modelDescription differs from {CHECKED_IN.relative_to(ROOT)}; "
            "run `python build_fmu.py --update-description` after an intended interface change"
        )


def build_python(dist=DIST):
    """dist/CombinedSlipTire.fmu: the pythonfmu slave with combined_slip in its resources."""
    from pythonfmu import FmuBuilder

    description = python_description()
    check_description(description)
    dist.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as scratch:
        package = Path(scratch) / "combined_slip"
        shutil.copytree(PACKAGE, package, ignore=shutil.ignore_patterns("__pycache__", "data"))
        fmu = Path(FmuBuilder.build_FMU(SLAVE, dest=dist, project_files=[package]))
    resources = [(path, f"resources/{name}") for path, name in tir_resources()]
    rewrite_zip(fmu, description, resources)
    return fmu


def build_native(dist=DIST):
    """dist/CombinedSlipTireNative.fmu: the C model, compiled with gcc."""
    sys.path.insert(0, str(SOURCE / "native"))
    from build_native import build  # noqa: E402

    return build(dist, NATIVE_IDENTIFIER, python_description(), tir_resources())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--python", action="store_true", help="build only the pythonfmu FMU")
    parser.add_argument("--native", action="store_true", help="build only the native FMU")
    parser.add_argument("--update-description", action="store_true", help="rewrite the checked-in modelDescription.xml")
    parser.add_argument("--dist", type=Path, default=DIST, help="output folder (default: dist/)")
    args = parser.parse_args(argv)
    if args.update_description:
        CHECKED_IN.parent.mkdir(exist_ok=True)
        CHECKED_IN.write_text(python_description(), encoding="utf-8")
        print(f"wrote {CHECKED_IN.relative_to(ROOT)}")
        return []
    both = not (args.python or args.native)
    built = []
    if args.python or both:
        built.append(build_python(args.dist))
    if args.native or both:
        built.append(build_native(args.dist))
    for fmu in built:
        print(f"built {fmu}")
    return built


if __name__ == "__main__":
    main()
