"""Parameter studies on Dask (issue 14)."""
import math
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import odyn

OUTPUTS = {
    "lock_time": odyn.time_to_reach("clutch.mode", 1),
    "speed_at_6s": odyn.value_at("vehicle.speed_kmh", 6.0),
    "peak_engine_rpm": odyn.maximum("engine.speed_rpm"),
}
DESIGN = odyn.grid({"clutch.mu": [0.065, 0.073, 0.081, 0.089], "driver.pedal": [0.4, 0.6, 0.8, 1.0]})


def test_a_4x4_study_on_two_dask_workers_equals_the_sequential_one(models, tmp_path):
    model = models / "cvt_powertrain.yaml"
    assert len(DESIGN) == 16
    parallel = odyn.study(model, DESIGN, OUTPUTS, workers=2, run={"t_end": 6}, parquet=str(tmp_path / "s.parquet"))
    sequential = odyn.study(model, DESIGN, OUTPUTS, workers=0, run={"t_end": 6})
    assert list(parallel["status"]) == ["ok"] * 16
    cols = ["clutch.mu", "driver.pedal", *OUTPUTS]
    pd.testing.assert_frame_equal(parallel[cols], sequential[cols])
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "s.parquet")[cols], parallel[cols])
    # More friction locks the clutch sooner; every run locks within the 6 s.
    at_full = parallel[parallel["driver.pedal"] == 1.0].sort_values("clutch.mu")
    assert at_full["lock_time"].is_monotonic_decreasing
    assert parallel["lock_time"].notna().all()


def test_a_failing_run_is_a_row_and_the_others_stay(models):
    design = [{"clutch.mu": 0.073}, {"clutch.mu": -1.0}, {"clutch.mu": 0.08}, {"clutch.outer_radius": 1e300}]
    table = odyn.study(models / "cvt_powertrain.yaml", design, OUTPUTS, workers=2, run={"t_end": 1})
    # A rejected parameter is an error (the model cannot be built); non-finite clutch torque
    # stops the run: a failed run, its reason kept.
    assert list(table["status"]) == ["ok", "error", "ok", "failed"]
    assert "mu" in table["error"][1] and "non-finite" in table["error"][3]
    assert math.isnan(table["lock_time"][1])
    assert table["speed_at_6s"].isna().all()  # past the runs' end


def test_a_callable_output_and_a_latin_hypercube(models):
    design = odyn.latin_hypercube({"clutch.mu": (0.06, 0.09), "vehicle.mass": (1200, 1600)}, samples=4, seed=7)
    assert design == odyn.latin_hypercube({"clutch.mu": (0.06, 0.09), "vehicle.mass": (1200, 1600)}, samples=4, seed=7)
    strata = sorted(int((p["clutch.mu"] - 0.06) / 0.03 * 4) for p in design)
    assert strata == [0, 1, 2, 3]  # one point in each quarter of the range
    table = odyn.study(models / "cvt_powertrain.yaml", design, {"distance": lambda r: float(np.trapezoid(
        r["vehicle.speed"], r.time))}, workers=0, run={"t_end": 1})
    assert (table["distance"] > 0).all() and list(table["status"]) == ["ok"] * 4


def test_the_study_command_line(models, tmp_path):
    spec = tmp_path / "study.yaml"
    spec.write_text(
        f"model: {models / 'cvt_powertrain.yaml'}\n"
        "run: {t_end: 5}\n"
        "parameters:\n  grid: {clutch.mu: [0.07, 0.08], driver.pedal: [0.8, 1.0]}\n"
        "outputs:\n"
        "  lock_time: {time_to_reach: clutch.mode, value: 1}\n"
        "  top_speed: {maximum: vehicle.speed_kmh}\n")
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "odyn", "study", str(spec), "-o", str(out), "--workers", "0"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(out / "study.csv")
    assert len(table) == 4 and list(table["status"]) == ["ok"] * 4
    bad = tmp_path / "bad.yaml"
    bad.write_text("model: x.yaml\noutputs: {a: {median: x}}\n")
    done = subprocess.run([sys.executable, "-m", "odyn", "study", str(bad), "-o", str(out)], capture_output=True,
                          text=True)
    assert done.returncode == 3 and "median" in done.stderr


def test_odyn_study_hands_over_to_the_package(cli, models, tmp_path):
    import os

    spec = tmp_path / "study.yaml"
    spec.write_text(f"model: {models / 'cvt_powertrain.yaml'}\nrun: {{t_end: 1}}\n"
                    "parameters:\n  list: [{clutch.mu: 0.07}, {clutch.mu: 0.08}]\n"
                    "outputs:\n  v1: {final: vehicle.speed_kmh}\n")
    done = subprocess.run([cli, "study", str(spec), "-o", str(tmp_path / "o"), "--workers", "0"], capture_output=True,
                          text=True, env={**os.environ, "ODYN_PYTHON": sys.executable})
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(tmp_path / "o" / "study.csv")
    assert list(table["clutch.mu"]) == [0.07, 0.08] and (table["v1"] > 0).all()
