"""The odyn package against the command line and closed forms (issue 14)."""
import csv
import math
import subprocess

import numpy as np
import pytest

import odyn


def cli_run(cli, model, out, *args):
    subprocess.run([cli, "run", str(model), "-o", str(out), "--quiet", *args], check=True, capture_output=True)
    path = next(p for p in out.iterdir() if p.suffix == ".csv")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.rsplit(" [", 1)[0] for h in rows[0]]
    return names, np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.mark.parametrize("model,args,kw", [
    ("cvt_powertrain.yaml", ["--t-end", "3"], {"t_end": 3}),
    ("vehicle14_cvt.yaml", ["--t-end", "0.5", "--dt", "0.05"], {"t_end": 0.5, "output_interval": 0.05}),
    ("andrews.yaml", ["--t-end", "0.01", "--integrator", "ida"], {"t_end": 0.01, "integrator": "ida"}),
])
def test_a_run_equals_the_command_lines_csv_to_the_last_digit(cli, models, tmp_path, model, args, kw):
    names, csv_values = cli_run(cli, models / model, tmp_path, *args)
    result = odyn.load(models / model).run(**kw)
    assert result.completed, result.summary["message"]
    assert result.channels == names
    assert result.values.shape == csv_values.shape
    assert np.array_equal(result.values, csv_values)  # %.17g round-trips every double


def test_overrides_change_the_model_as_the_command_lines_set(cli, models, tmp_path):
    names, csv_values = cli_run(cli, models / "cvt_powertrain.yaml", tmp_path, "--t-end", "2", "--set",
                                "vehicle.mass=2000", "--set", "clutch.mu=0.09")
    heavy = odyn.load(models / "cvt_powertrain.yaml", overrides={"vehicle.mass": 2000, "clutch.mu": 0.09}).run(t_end=2)
    plain = odyn.load(models / "cvt_powertrain.yaml").run(t_end=2)
    assert np.array_equal(heavy.values, csv_values)
    assert heavy["vehicle.speed_kmh"][-1] < plain["vehicle.speed_kmh"][-1]


def test_channel_selection_keeps_time_first_and_the_values_of_a_full_run(models):
    model = odyn.load(models / "cvt_powertrain.yaml")
    full = model.run(t_end=1)
    some = model.run(t_end=1, channels=["engine.speed_rpm", "vehicle.speed_kmh"])
    assert some.channels == ["time", "engine.speed_rpm", "vehicle.speed_kmh"]
    assert some.units["engine.speed_rpm"] == "rpm"
    for c in some.channels:
        assert np.array_equal(some[c], full[c])
    assert np.shares_memory(some["engine.speed_rpm"], some.values)  # a view, not a copy
    frame = some.to_pandas()
    assert list(frame.columns) == ["engine.speed_rpm", "vehicle.speed_kmh"]
    assert frame.index[-1] == pytest.approx(1.0)


def test_errors_are_exceptions_with_odyns_messages(models, tmp_path):
    with pytest.raises(odyn.InputError, match="does not exist"):
        odyn.load(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("odyn: 1\nname: bad\nbodies:\n  - {name: b, mass: -1.0}\n")
    with pytest.raises(odyn.InputError, match=r"bad\.yaml:4:\d+"):
        odyn.load(bad)
    with pytest.raises(odyn.Error, match="nothing"):
        odyn.load(models / "cvt_powertrain.yaml", overrides={"clutch.nothing": 1.0})
    model = odyn.load(models / "cvt_powertrain.yaml")
    with pytest.raises(odyn.ModelError, match="'engine.nope'"):
        model.run(t_end=0.1, channels=["engine.nope"])
    with pytest.raises(odyn.Error):
        model.run(t_end=0.1, integrator="euler")
    assert issubclass(odyn.InputError, odyn.Error) and issubclass(odyn.AnalysisError, odyn.Error)


def test_a_failed_run_keeps_its_rows_and_says_why(models):
    result = odyn.load(models / "cvt_powertrain.yaml").run(t_end=2, max_step=1e-4, max_wall_time=0.05)
    assert not result.completed
    assert "wall" in result.summary["message"]
    assert len(result.time) >= 1 and result.time[-1] < 2


def test_the_simulator_restores_a_state_bitwise(models):
    pedal = {"driver.pedal": "{input: {name: pedal, initial: 1}}"}  # the pedal an input, as --set does
    sim = odyn.load(models / "vehicle14_cvt.yaml", overrides=pedal).simulator(settle=True)
    assert "pedal" in sim.input_names
    for _ in range(20):
        sim.step(0.01)
    snap = sim.save()
    sim.set_input("pedal", 0.5)
    first = []
    for _ in range(10):
        sim.step(0.01)
        first.append(sim.output("vehicle.speed"))
    sim.restore(snap)
    sim.set_input("pedal", 0.5)
    again = []
    for _ in range(10):
        sim.step(0.01)
        again.append(sim.output("vehicle.speed"))
    assert first == again
    assert sim.time == pytest.approx(0.3)


def test_check_and_info_are_data(models):
    four_bar = odyn.load(models / "four_bar.yaml")
    dof = four_bar.check()
    assert dof["dof"] == 1 and dof["redundant"] == 3
    info = odyn.load(models / "cvt_powertrain.yaml").info()
    assert "clutch" in info["powertrain"] and info["simulation"]["integrator"]
    assert ("clutch", "mu", "0.073") in odyn.load(models / "cvt_powertrain.yaml").parameters()


def test_linearize_gives_the_quarter_cars_modes(models):
    ms, mu, ks, cs, kt = 300.0, 40.0, 2.0e4, 1500.0, 2.0e5
    M = np.diag([mu, ms])
    C = np.array([[cs, -cs], [-cs, cs]])
    K = np.array([[ks + kt, -ks], [-ks, ks]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    expected = sorted(abs(v) / (2 * math.pi) for v in np.linalg.eigvals(A) if v.imag > 0)
    lin = odyn.load(models / "quarter_car_linear.yaml").linearize(outputs=["body.z"])
    assert lin["A"].shape == (4, 4) and lin["B"].shape == (4, 1) and lin["inputs"] == ["road"]
    got = [m["natural_frequency_hz"] for m in lin["modes"]]
    assert got == pytest.approx(expected, rel=1e-6)
