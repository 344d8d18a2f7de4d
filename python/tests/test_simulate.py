"""MuJoCo's C++ viewer, simulate (scripts/build-simulate.sh), flies a glider with our plugin in
its mujoco_plugin/ folder (under Xvfb)."""
import os
import shutil
import subprocess
import time

import pytest

import glidersim

SIMULATE = glidersim.repo_path("build-simulate", "simulate")
PLUGIN = glidersim.plugin_path()
SCENE = glidersim.repo_path("models", "scenes", "slocum_paper_seafloor_flat.xml")

pytestmark = [
    pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (xvfb-run)"),
    pytest.mark.skipif(not os.path.exists(SIMULATE),
                       reason="simulate not built (bash scripts/build-simulate.sh)"),
]


def run_simulate(folder, model, seconds=5.0):
    """simulate copied into `folder` (it looks for mujoco_plugin/ beside its own executable),
    run on `model` for `seconds`: (still running then, its output)."""
    exe = os.path.join(folder, "simulate")
    shutil.copy(SIMULATE, exe)
    # unbuffered, so what it printed survives its being stopped
    p = subprocess.Popen(["stdbuf", "-o0", "-e0", exe, model], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, cwd=folder)
    time.sleep(seconds)
    alive = p.poll() is None
    p.terminate()
    try:
        out, _ = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    return alive, out


def test_simulate_flies_a_glider_with_the_plugin_folder(tmp_path):
    os.mkdir(tmp_path / "mujoco_plugin")
    shutil.copy(PLUGIN, tmp_path / "mujoco_plugin" / "libglider_plugin.so")
    alive, out = run_simulate(str(tmp_path), SCENE)
    assert alive, out
    assert "Plugins registered by library 'libglider_plugin.so':\n    glider.hydro" in out
    # no load error, no simulation warning (the plugin's NaN guard, MuJoCo's divergence)
    for bad in ("Error", "error", "WARNING", "warning"):
        assert bad not in out, out
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_simulate_without_the_plugin_folder_reports_it(tmp_path):
    # the check above could fail: without the folder the model does not load
    alive, out = run_simulate(str(tmp_path), SCENE, seconds=3.0)
    assert "plugin glider.hydro not found" in out
