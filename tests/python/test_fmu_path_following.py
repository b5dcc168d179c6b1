"""The path following of examples/fmu_path_following.py through the FMU finds the nonlinear
critical speed v_n of the native analysis (`railhunt critical-speed --case no-aero`) within
1 km/h: the FMU, its states and the criteria written against the FMI interface reproduce the
native method.

Coarse but faithful: the example runs with the native grid (multiples of 10 km/h), step,
criteria and 1 km/h bracket, only over a narrower speed range (180–220 km/h, across the
native v_h) than the native 100–900 km/h.
"""

import csv
import io
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "fmu_path_following.py"


def last_csv_row(text, header):
    """The row after the last line `header` of `text`, as a dict."""
    lines = text.strip().splitlines()
    start = max(i for i, line in enumerate(lines) if line.strip() == header)
    return next(csv.DictReader(io.StringIO("\n".join(lines[start:start + 2]))))


def test_fmu_path_following_finds_the_native_nonlinear_critical_speed(fmu_path, railhunt_bin,
                                                                      tmp_path):
    native = subprocess.run([railhunt_bin, "critical-speed", "--case", "no-aero",
                             "--out", str(tmp_path / "native")],
                            capture_output=True, text=True, timeout=600, check=True)
    native_row = last_csv_row(native.stdout,
                              "case,hopf_kmh,nonlinear_critical_kmh,linear_critical_kmh")
    assert native_row["case"] == "no-aero"
    assert native_row["nonlinear_critical_kmh"], f"native run found no v_n:\n{native.stdout}"
    native_v_n = float(native_row["nonlinear_critical_kmh"])
    # The example's range must bracket the native v_n for the comparison to mean anything.
    assert 180.0 < native_v_n < 220.0, f"native v_n {native_v_n} km/h is outside 180-220 km/h"

    example = subprocess.run([sys.executable, str(EXAMPLE), "--fmu", fmu_path,
                              "--range", "180", "220"],
                             capture_output=True, text=True, timeout=600)
    assert example.returncode == 0, example.stdout + example.stderr
    fmu_row = last_csv_row(example.stdout, "case,nonlinear_critical_kmh,hopf_grid_kmh")
    fmu_v_n = float(fmu_row["nonlinear_critical_kmh"])

    assert abs(fmu_v_n - native_v_n) <= 1.0, (
        f"v_n through the FMU {fmu_v_n} km/h, native {native_v_n} km/h\n{example.stdout}")
    # The hunting motion was followed: the upward branch lost stability in the grid interval
    # above v_n, and the bisection narrowed the bracket to at most 1 km/h.
    assert float(fmu_row["hopf_grid_kmh"]) - 10.0 < fmu_v_n <= float(fmu_row["hopf_grid_kmh"])
    assert "bisection" in example.stdout
