"""Scripted runs from Python fly exactly like glider-run (the same plugin, the same flight code)."""
import csv
import os
import subprocess

import mujoco
import numpy as np
import pytest

import glidersim

SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
RUNNER = glidersim.repo_path("build", "bin", "glider-run")


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def read_run_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def test_plugin_loads_once_and_model_flies():
    glidersim.load_plugin()
    glidersim.load_plugin()  # a second call is a no-op, not a fatal double registration
    model = glidersim.load_model(SLOCUM)
    data = mujoco.MjData(model)
    data.ctrl[model.actuator("bladder").id] = -0.27
    for _ in range(2000):
        mujoco.mj_step(model, data)
    speed, alpha, beta, mb, depth, immersed, density = data.sensor("flow").data
    assert mb == pytest.approx(0.27, abs=1e-6)
    assert depth > 0.5 and speed > 0.05


def test_python_steps_match_glider_run(tmp_path):
    schedule = write(tmp_path, "short.csv", "t,pitch_deg,mb_kg\n0,0,0\n40,-20,0.2\n80,-20,0.2\n")
    out = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", str(schedule), "--out", str(out), "--dt", "0.02",
                    "--heading", "30", "--depth0", "5", "--current", "0.1,150,10",
                    "--log-interval", "2", "--quiet"], check=True)
    header, cli = read_run_csv(out)

    model = glidersim.load_model(SLOCUM)
    data = mujoco.MjData(model)
    flight = glidersim.Flight(model, data, schedule, dt=0.02, heading=30, depth0=5,
                              current=(0.1, 150, 10))
    assert header == glidersim.run_columns()
    rows = [list(flight.state().values())]
    for i in range(1, 4001):  # 80 s at 0.02 s, a row every 2 s, stepped from Python
        flight.step()
        if i % 100 == 0:
            rows.append(list(flight.state().values()))
    py = np.array(rows)
    assert py.shape == cli.shape == (41, len(header))
    np.testing.assert_allclose(py, cli, rtol=1e-8, atol=1e-9)
    # and the glider did something worth comparing
    assert cli[-1, header.index("depth")] > 10
    assert cli[-1, header.index("speed")] > 0.1


def test_flight_starts_with_the_water_or_at_rest():
    model = glidersim.load_model(SLOCUM)
    hull = model.body("hull").id
    dof = model.jnt_dofadr[model.body_jntadr[hull]]
    data = mujoco.MjData(model)
    glidersim.Flight(model, data, current=(0.2, 0, 90))  # towards the east
    np.testing.assert_allclose(model.opt.wind, [0.2, 0, 0], atol=1e-15)
    np.testing.assert_array_equal(data.qvel[dof:dof + 3], model.opt.wind)
    np.testing.assert_array_equal(data.qvel[dof + 3:dof + 6], 0)
    data = mujoco.MjData(model)
    glidersim.Flight(model, data, current=(0.2, 0, 90), start_at_rest=True)
    np.testing.assert_array_equal(data.qvel[dof:dof + 3], 0)


def test_set_current_ramps_over_current_ramp_seconds():
    model = glidersim.load_model(SLOCUM)
    data = mujoco.MjData(model)
    flight = glidersim.Flight(model, data, current_ramp=10)
    assert flight.current_target == (0, 0, 0)
    flight.set_current(0.3, 0, 90)  # east, from still water
    assert flight.current_target == (0.3, 0, 90)
    np.testing.assert_array_equal(model.opt.wind, 0)  # no jump
    for _ in range(500):
        flight.step()
    assert model.opt.wind[0] == pytest.approx(0.3 * data.time / 10, abs=1e-12)
    assert data.time == pytest.approx(5)
    for _ in range(600):
        flight.step()
    np.testing.assert_allclose(model.opt.wind, [0.3, 0, 0], atol=1e-15)
    # at once with 0; a reset goes back to the initial current (a new model: the current a
    # flight leaves in opt.wind is that model's own current for the next)
    model = glidersim.load_model(SLOCUM)
    instant = glidersim.Flight(model, mujoco.MjData(model), current_ramp=0)
    instant.set_current(0.1, 180, 0)
    np.testing.assert_allclose(model.opt.wind, [0, -0.1, 0], atol=1e-15)
    instant.reset()
    assert instant.current_target == (0, 0, 0)
    np.testing.assert_array_equal(model.opt.wind, 0)


def test_python_options_match_glider_runs_flags(tmp_path):
    # a current turned on mid-run, from rest over ground, with a 15 s ramp: both front ends agree
    schedule = write(tmp_path, "gust.csv", "t,current_mps,current_beta_deg,pitch_deg,mb_kg\n"
                     "0,0,90,0,0\n10,0,90,0,0\n10.01,0.2,90,-10,0.1\n60,0.2,90,-20,0.2\n")
    out = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", str(schedule), "--out", str(out),
                    "--current", "0.05,180,0", "--start-at-rest", "--current-ramp", "15",
                    "--quiet"], check=True)
    _, cli = read_run_csv(out)
    model = glidersim.load_model(SLOCUM)
    flight = glidersim.Flight(model, mujoco.MjData(model), schedule, current=(0.05, 180, 0),
                              start_at_rest=True, current_ramp=15)
    np.testing.assert_allclose(np.array(flight.run().tolist()), cli, rtol=1e-8, atol=1e-9)
    assert cli[0, 13] == 0  # v_north: at rest over ground in the 0.05 m/s current


def test_run_and_run_csv_agree(tmp_path):
    model = glidersim.load_model(SLOCUM)
    schedule = glidersim.repo_path("missions", "paper_cycle.csv")
    rows = glidersim.Flight(model, mujoco.MjData(model), schedule).run(duration=120)
    out = tmp_path / "run.csv"
    glidersim.Flight(model, mujoco.MjData(model), schedule).run_csv(out, duration=120)
    header, written = read_run_csv(out)
    assert len(rows) == 121
    np.testing.assert_allclose(np.array(rows.tolist()), written, rtol=1e-8, atol=1e-9)


def test_bad_schedule_names_file_line_and_column(tmp_path):
    model = glidersim.load_model(SLOCUM)
    bad = write(tmp_path, "bad.csv", "t,pitch_deg\n0,0\n10,nan\n")
    with pytest.raises(ValueError, match=r"bad\.csv:3:2: 'nan' is not a finite number"):
        glidersim.Flight(model, mujoco.MjData(model), bad)
    far = write(tmp_path, "far.csv", "t,rrx_m\n0,0.6\n")
    with pytest.raises(ValueError, match=r"far\.csv:2:2: rrx_m 0.6 is out of range"):
        glidersim.Flight(model, mujoco.MjData(model), far)


def test_missing_model_and_bad_config_are_clear(tmp_path):
    with pytest.raises(FileNotFoundError, match="nowhere.xml: cannot open model file"):
        glidersim.load_model(str(tmp_path / "nowhere.xml"))
    text = open(SLOCUM).read().replace('key="K_D" value="45"', 'key="K_D" value="-45"')
    bad = write(tmp_path, "bad_model.xml", text)
    with pytest.raises(ValueError, match="config key 'K_D': drag cannot decrease"):
        glidersim.load_model(str(bad))


def test_example_script_runs():
    script = glidersim.repo_path("python", "examples", "fly_dive.py")
    out = subprocess.run([os.sys.executable, script], check=True, capture_output=True, text=True)
    assert "max depth" in out.stdout


@pytest.mark.parametrize("ramp", [0, None])
def test_a_beam_gust_mid_dive_carries_the_glider_without_a_tumble(ramp):
    # issue 12: a 0.3 m/s beam gust mid-run once rolled the glider -65 deg and swung it from
    # north to 101 deg. At once (ramp 0: the water's acceleration is an impulse that carries the
    # hull along) or over the default ramp, it now drifts off with the water, upright
    schedule = os.path.join(glidersim.repo_path("missions"), "paper_cycle.csv")
    model = glidersim.load_model(SLOCUM)
    data = mujoco.MjData(model)
    flight = glidersim.Flight(model, data, schedule=schedule, heading=0, current_ramp=ramp)
    while data.time < 200:
        flight.step()
    flight.set_current(0.3, 0, 90)
    worst_roll, worst_turn = 0, 0
    while data.time < 320:
        flight.step()
        s = flight.state()
        worst_roll = max(worst_roll, abs(s["roll_deg"]))
        worst_turn = max(worst_turn, abs((s["heading_deg"] + 180) % 360 - 180))
    assert worst_roll < 10
    assert worst_turn < 10
    assert flight.state()["v_east"] == pytest.approx(0.3, abs=0.01)
