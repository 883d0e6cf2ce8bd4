"""The quarter-car braking example, run through the built FMUs."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "examples"))

import quarter_car_braking  # noqa: E402


def test_example_drives_each_fmu_and_writes_a_plot(fmu_path, tmp_path, capsys):
    written = quarter_car_braking.main(["--fmu", str(fmu_path), "--out", str(tmp_path)])
    assert [path.name for path in written] == [f"quarter_car_{fmu_path.stem}.png"]
    assert written[0].stat().st_size > 10_000
    printed = capsys.readouterr().out
    assert printed.count("stop ") == 3 and "nan" not in printed
