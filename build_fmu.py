"""Build the combined-slip tire FMUs into dist/: the checkout's front end to combined_slip.build.

    python build_fmu.py            # all three FMUs
    python build_fmu.py --python   # only dist/CombinedSlipTire.fmu (pythonfmu)
    python build_fmu.py --native   # only dist/CombinedSlipTireNative.fmu (C: zig, or gcc without it)
    python build_fmu.py --native3  # only dist/CombinedSlipTireNative3.fmu (C, FMI 3.0)
    python build_fmu.py --platforms all   # the C FMUs for linux64, win64, darwin64 and aarch64-linux
    python build_fmu.py --update-description   # rewrite the checked-in descriptions, docs/interface.md's
                                               # tables and the native variable table
                                               # fmu_src/native/fmi/variables.{h,c}

An installed package builds the same FMUs with ``combined-slip-build-fmu --dist FOLDER``.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT / "fmu_src"))

from combined_slip.build import *  # noqa: E402, F403  (its functions and paths, for scripts and tests)
from combined_slip.build import main  # noqa: E402

DIST = ROOT / "dist"

if __name__ == "__main__":
    sys.exit(main(default_dist=DIST))
