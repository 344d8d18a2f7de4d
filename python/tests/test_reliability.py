"""The Python package never segfaults or kills the interpreter on misuse, never returns NaN
states silently, and MuJoCo's errors come back as exceptions (issue "Reliability")."""
import os
import resource
import subprocess
import sys
import textwrap

import mujoco
import numpy as np
import pytest

import glidersim

SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
SEAWING = glidersim.repo_path("models", "seawing", "seawing.xml")
SEABED = glidersim.repo_path("models", "scenes", "slocum_paper_seafloor_flat.xml")


def run_python(code):
    """Runs code in a fresh interpreter (a segfault must not take pytest with it)."""
    env = dict(os.environ, PYTHONPATH=glidersim.repo_path("python"))
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env,
                          capture_output=True, text=True, timeout=120)


def test_data_of_another_model_is_refused_not_a_segfault():
    r = run_python(f"""
        import mujoco, glidersim
        m = glidersim.load_model({SLOCUM!r})
        other = glidersim.load_model({SEAWING!r})
        try:
            glidersim.Flight(m, mujoco.MjData(other))
        except ValueError as e:
            print("ValueError:", e)
    """)
    assert r.returncode == 0, r.stderr
    assert "ValueError: the MjData was not made for this model" in r.stdout


def test_a_copy_of_the_model_may_share_its_data():
    m = glidersim.load_model(SLOCUM)
    twin = mujoco.MjModel.from_xml_path(SLOCUM)
    f = glidersim.Flight(twin, mujoco.MjData(m))
    f.step()
    assert f.state()["t"] == pytest.approx(twin.opt.timestep)


def test_calls_after_close_raise_not_a_segfault():
    r = run_python(f"""
        import mujoco, glidersim
        m = glidersim.load_model({SLOCUM!r})
        f = glidersim.Flight(m, mujoco.MjData(m))
        f.__del__()
        for call in (f.step, f.state, f.reset, lambda: f.run(1), lambda: f.schedule_end):
            try:
                call()
            except RuntimeError as e:
                print("RuntimeError:", e)
        f.__del__()  # twice is harmless
    """)
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("RuntimeError: this Flight was closed") == 5, r.stdout


@pytest.mark.parametrize("kwargs, message", [
    (dict(current=(float("nan"), 0, 0)), "current intensity must be finite"),
    (dict(current=(1e300, 0, 0)), "current intensity 1e+300 m/s is out of range"),
    (dict(current=(0.1, float("inf"), 0)), "current alpha_c must be finite"),
    (dict(current=(0.1, 0)), "current must be (V_c m/s, alpha_c deg, beta_c deg)"),
    (dict(dt=float("nan")), "dt must be finite"),
    (dict(dt=0.4), "larger than this glider's accuracy limit, 0.25 s"),
    (dict(depth0=float("nan")), "depth0 must be finite"),
    (dict(depth0=500), "initial depth 500 m is out of range"),
    (dict(heading="north"), "heading must be a number"),
    (dict(current_ramp=-1), "current ramp -1 s must be a finite number of seconds >= 0"),
    (dict(current_ramp=float("nan")), "current_ramp must be finite"),
    (dict(current_ramp="slow"), "current_ramp must be a number"),
    (dict(start_at_rest="yes"), "start_at_rest must be True or False"),
])
def test_bad_options_raise_value_error(kwargs, message):
    m = glidersim.load_model(SLOCUM)
    with pytest.raises(ValueError) as e:
        glidersim.Flight(m, mujoco.MjData(m), **kwargs)
    assert message in str(e.value)


@pytest.mark.parametrize("args, message", [
    ((-0.1, 0, 0), "current intensity -0.1 m/s is out of range: ocean currents are 0 to 10"),
    ((11, 0, 0), "current intensity 11 m/s is out of range"),
    ((float("nan"), 0, 0), "current intensity must be finite"),
    ((0.1, float("inf"), 0), "current alpha_c must be finite"),
    ((0.1, 0, "east"), "current beta_c must be a number"),
])
def test_bad_set_current_raises_value_error_and_changes_nothing(args, message):
    m = glidersim.load_model(SLOCUM)
    f = glidersim.Flight(m, mujoco.MjData(m), current=(0.1, 0, 0))
    with pytest.raises(ValueError) as e:
        f.set_current(*args)
    assert message in str(e.value)
    assert f.current_target == (0.1, 0, 0)


def test_a_nan_current_set_mid_run_is_a_flight_error():
    m = glidersim.load_model(SLOCUM)
    f = glidersim.Flight(m, mujoco.MjData(m))
    f.step()
    m.opt.wind[0] = np.nan
    with pytest.raises(glidersim.FlightError, match="the simulation failed at t = "):
        for _ in range(3):
            f.step()
    # the flight stays failed until reset, and then flies again
    with pytest.raises(glidersim.FlightError, match="reset the flight"):
        f.step()
    m.opt.wind[0] = 0
    f.reset()
    f.step()
    assert all(np.isfinite(v) for v in f.state().values())


def test_run_durations_are_checked():
    m = glidersim.load_model(SLOCUM)
    f = glidersim.Flight(m, mujoco.MjData(m))
    with pytest.raises(ValueError, match="steps: at most 1e\\+10"):
        f.run(duration=1e19)
    with pytest.raises(ValueError, match="duration must be finite"):
        f.run(duration=float("nan"))
    with pytest.raises(ValueError, match="at most 1e\\+10"):
        f.run_csv(os.devnull, duration=1e19)
    rows = f.run(duration=3, log_interval=1e300)
    assert len(rows) == 2 and rows["t"][-1] == pytest.approx(3)


def test_mujoco_error_in_step_is_an_exception(tmp_path):
    # a landing that overflows a tiny arena: MuJoCo's error used to kill the interpreter
    glider = open(SLOCUM).read().replace('memory="256K"', 'memory="4K"')
    (tmp_path / "glider.xml").write_text(glider)
    scene = open(SEABED).read().replace('"../slocum_paper/slocum_paper.xml"', '"glider.xml"')
    scene = scene.replace('file="env/', 'file="' + glidersim.repo_path("models", "scenes", "env") + "/")
    (tmp_path / "scene.xml").write_text(scene)
    r = run_python(f"""
        import mujoco, glidersim
        m = glidersim.load_model({str(tmp_path / "scene.xml")!r})
        d = mujoco.MjData(m)
        f = glidersim.Flight(m, d, depth0=28)
        d.ctrl[m.actuator("bladder").id] = -0.27
        try:
            for _ in range(20000):
                f.step()
        except glidersim.FlightError as e:
            print("FlightError:", e)
        print("alive")
    """)
    assert r.returncode == 0, r.stderr
    assert "FlightError: the simulation failed at t = " in r.stdout, r.stdout + r.stderr
    assert "out of memory" in r.stdout and "alive" in r.stdout


def test_copying_data_does_not_leak():
    # 200,000 copies once added 350 MB; now the destination's plugin instance is reused
    m = glidersim.load_model(SLOCUM)
    src, dst = mujoco.MjData(m), mujoco.MjData(m)
    mujoco.mj_step(m, src)
    for _ in range(2000):  # warm up the allocator
        mujoco.mj_copyData(dst, m, src)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    for _ in range(100000):
        mujoco.mj_copyData(dst, m, src)
    grown_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before
    assert grown_kb < 20000, f"{grown_kb} kB for 100,000 copies"  # was about 175,000 kB
    np.testing.assert_array_equal(dst.qpos, src.qpos)


def test_flight_in_a_mujoco_warning_writes_no_log_file(tmp_path):
    r = subprocess.run([sys.executable, "-c", textwrap.dedent(f"""
        import mujoco, glidersim
        m = glidersim.load_model({SLOCUM!r})
        f = glidersim.Flight(m, mujoco.MjData(m))
        m.opt.wind[0] = float("nan")
        try:
            f.step()
        except glidersim.FlightError:
            pass
    """)], env=dict(os.environ, PYTHONPATH=glidersim.repo_path("python")), cwd=tmp_path,
        capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "non-finite water forces" in r.stderr
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
