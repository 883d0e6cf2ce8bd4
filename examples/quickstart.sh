#!/bin/sh
# From a fresh clone: a virtual environment in .venv with everything installed,
# both FMUs built into dist/, and the quarter-car braking demo run through them.
set -eu
cd "$(dirname "$0")/.."
python3 -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -e ".[test]"
.venv/bin/python build_fmu.py
.venv/bin/python examples/quarter_car_braking.py
