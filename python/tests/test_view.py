"""The launcher opens our models in MuJoCo's own viewer with the plugin loaded (under Xvfb)."""
import os
import subprocess
import sys

import mujoco
import pytest

import glidersim

PY = sys.executable
SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")


def launcher(*args):
    env = dict(os.environ, PYTHONPATH=glidersim.repo_path("python"))
    return subprocess.run([PY, "-m", "glidersim.view", *args], capture_output=True, text=True,
                          env=env, timeout=120)


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (run under xvfb-run)")
def test_viewer_opens_and_steps_with_plugin():
    r = launcher(SLOCUM, "--steps", "300")
    assert r.returncode == 0, r.stderr
    assert "t = 3.000 s, viewer running: True" in r.stdout
    # the flow sensor exists and reads the plugin's values: fully submerged, density 1000; the
    # model's one-value readouts follow it (depth, speed, m_b first) and repeat its values
    sensors = [float(x) for x in r.stdout.split("sensors:")[1].split()]
    assert len(sensors) == 7 + 8
    assert sensors[5] == 1 and sensors[6] == 1000
    assert sensors[7:10] == [sensors[4], sensors[0], sensors[3]]


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (run under xvfb-run)")
def test_viewer_starts_with_the_water_unless_at_rest(tmp_path):
    model = tmp_path / "slocum_in_current.xml"
    text = open(SLOCUM).read()
    assert text.count('wind="0 0 0"') == 1
    model.write_text(text.replace('wind="0 0 0"', 'wind="0.1 -0.2 0"'))

    def start_velocity(*args):
        r = launcher(str(model), "--steps", "2", *args)
        assert r.returncode == 0, r.stderr
        return [float(x) for x in r.stdout.split("start velocity:")[1].split(",")[0].split()]

    assert start_velocity() == [0.1, -0.2, 0]
    assert start_velocity("--start-at-rest") == [0, 0, 0]


def test_hull_is_found_by_its_plugin_instance():
    import glidersim.view as view
    model = glidersim.load_model(SLOCUM)
    dof = view.hull_velocity_address(model)
    assert dof == model.jnt_dofadr[model.body_jntadr[model.body("hull").id]]
    bare = mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><freejoint/>"
                                          "<geom size='.1'/></body></worldbody></mujoco>")
    assert view.hull_velocity_address(bare) is None
    assert view.initial_data(bare).qvel.tolist() == [0] * 6


def test_bad_model_path_exits_two():
    r = launcher("/nonexistent/glider.xml")
    assert r.returncode == 2
    assert "/nonexistent/glider.xml: cannot open model file" in r.stderr
