"""MuJoCo's own viewers frame the glider and show the pilot's readouts each on its own scale."""
import glob
import os
import subprocess
import sys

import mujoco
import numpy as np
import pytest

import glidersim
from glidersim.pilot_readouts import PilotReadouts

PY = sys.executable
SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
GLIDERS = sorted(glob.glob(glidersim.repo_path("models", "*", "*.xml")))
SCENES = sorted(glob.glob(glidersim.repo_path("models", "scenes", "*.xml")))
needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"),
                                   reason="needs an X display (run under xvfb-run)")


def launcher(*args):
    env = dict(os.environ, PYTHONPATH=glidersim.repo_path("python"))
    return subprocess.run([PY, "-m", "glidersim.view", *args], capture_output=True, text=True,
                          env=env, timeout=120)


@needs_display
def test_launcher_opens_with_a_tracking_camera_on_the_hull():
    scene = glidersim.repo_path("models", "scenes", "slocum_paper_seafloor_flat.xml")
    r = launcher(scene, "--steps", "50")
    assert r.returncode == 0, r.stderr
    model = glidersim.load_model(scene)
    hull = model.body("hull").id
    assert hull > 0
    camera = r.stdout.split("camera: ")[1].split(",")[0].split()
    assert camera[:4] == ["type", str(int(mujoco.mjtCamera.mjCAMERA_TRACKING)), "track",
                          str(hull)]
    # the whole glider in view, not the seabed's 1 km
    assert 2 <= float(camera[5]) <= 5
    # the readouts came from the flown data
    assert "readouts: depth " in r.stdout and "heading 90 deg" in r.stdout


@pytest.mark.parametrize("path", GLIDERS + SCENES, ids=os.path.basename)
def test_statistic_frames_the_glider(path):
    model = glidersim.load_model(path)
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    hull = data.xpos[model.body("hull").id]
    # MuJoCo's free camera looks at stat.center from 1.5 stat.extent away (mjv_defaultFreeCamera)
    assert np.linalg.norm(model.stat.center - hull) < 1.0
    assert 1.5 <= model.stat.extent <= 3.0
    # every geom of the glider within the framed sphere
    for g in range(model.ngeom):
        if model.geom_bodyid[g] != 0:
            assert np.linalg.norm(data.geom_xpos[g] - model.stat.center) < model.stat.extent


def _dive(seconds):
    """The paper's Slocum on its validation cycle for `seconds`: the flight and its readouts."""
    model = glidersim.load_model(SLOCUM)
    data = mujoco.MjData(model)
    flight = glidersim.Flight(model, data, schedule=glidersim.repo_path(
        "missions", "paper_cycle.csv"), heading=30)
    while data.time < seconds:
        flight.step()
    return model, data, flight


def test_readouts_are_the_sim_librarys_state_during_a_dive():
    model, data, flight = _dive(200)
    state = flight.state()
    rows = {label: value for label, value, _ in PilotReadouts(model).read(data)}
    assert state["depth"] > 20 and state["pitch_deg"] < -25  # diving
    for label, column, tol in [("depth", "depth", 1e-9), ("pitch", "pitch_deg", 1e-6),
                               ("roll", "roll_deg", 1e-6), ("heading", "heading_deg", 1e-6),
                               ("speed", "speed", 1e-9), ("alpha", "alpha_deg", 1e-6),
                               ("beta", "beta_deg", 1e-6), ("m_b", "mb_kg", 1e-9),
                               ("bladder", "bladder_cc", 1e-6)]:
        assert rows[label] == pytest.approx(state[column], abs=tol), label
    # the battery from its neutral place (the run CSV gives its place from the CB)
    neutral = model.body("movable_mass").pos[0]
    assert rows["mass x"] / 1000 + neutral == pytest.approx(state["rrx_m"], abs=1e-9)


def test_each_readout_reads_on_its_own_scale_during_a_dive():
    """The overlay prints each readout in its own unit (the bar plot shows the one-value
    sensors on their gauges, but alpha ~0.02 rad of a pi gauge stays a sliver there), and every
    one of them shows digits that move in a dive."""
    model, data, _ = _dive(200)
    readouts = PilotReadouts(model)
    labels, values = readouts.text(data)
    rows = readouts.read(data)
    assert labels.split("\n") == [label for label, _, _ in rows]
    for (label, value, unit), shown in zip(rows, values.split("\n")):
        number, shown_unit = shown.split(" ", 1)
        assert shown_unit == unit
        # what is printed is the value to its last printed digit
        digits = len(number.split(".")[1])
        assert float(number) == pytest.approx(value, abs=0.51 * 10 ** -digits), label
        if label not in ("roll", "beta", "mass roll"):  # a straight dive: these stay ~0
            assert abs(float(number)) > 0, label


def _bars(model, data):
    """{sensor name: its values as MuJoCo's sensor figure draws them}: divided by the sensor's
    cutoff (1 when it has none), as simulate's UpdateSensor and the Python viewer do."""
    bars = {}
    for s in range(model.nsensor):
        cutoff = model.sensor_cutoff[s] if model.sensor_cutoff[s] > 0 else 1.0
        adr, dim = model.sensor_adr[s], model.sensor_dim[s]
        bars[model.sensor(s).name] = data.sensordata[adr:adr + dim] / cutoff
    return bars


def test_sensor_bar_plot_shows_each_readout_during_a_dive():
    """Each readout has its own one-value sensor whose cutoff is its gauge, and the flow sensor's
    cutoff is above its density: no bar passes the axis, and depth, speed, pitch and m_b are
    each visible beside the largest bar."""
    model, data, flight = _dive(200)
    for until in (200, 225, 250):  # the dive's hold at -35 deg
        while data.time < until:
            flight.step()
        bars = _bars(model, data)
        largest = max(np.max(np.abs(b)) for b in bars.values())
        assert largest <= 1
        for name in ("glider_depth", "glider_speed", "glider_pitch", "glider_mb"):
            assert bars[name].shape == (1,)
            assert abs(bars[name][0]) > 0.05 * largest, (name, data.time, bars)
        # without the readouts and the cutoff, density (~1000) would flatten the flow's speed
        flow = data.sensordata[model.sensor("flow").adr[0]:][:7]
        assert abs(flow[0]) < 0.05 * np.max(np.abs(flow))


def test_readouts_refuse_a_model_without_a_glider():
    bare = mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><freejoint/>"
                                          "<geom size='.1'/></body></worldbody></mujoco>")
    with pytest.raises(ValueError, match="no glider"):
        PilotReadouts(bare)
