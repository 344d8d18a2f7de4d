"""The glider in MuJoCo Studio: the web viewer in a real headless Chromium, the desktop viewer
under Xvfb, and bad input. The flight Studio shows is checked against a headless
glidersim.Flight with the same options: the same library, so the same numbers."""
import io
import math
import os
import re
import socket
import subprocess
import sys
import threading
import time

import mujoco
import numpy as np
import pytest
from PIL import Image  # matplotlib's dependency

import glidersim
from glidersim import Flight

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from studio_browser import Chromium, find_chromium  # noqa: E402

SLOCUM = glidersim.data_path("models", "slocum_paper", "slocum_paper.xml")
CYCLE = glidersim.data_path("missions", "paper_cycle.csv")
OPTIONS = dict(schedule=CYCLE, heading=0.0, current_ramp=0.0)
# Xvfb's Mesa offers OpenGL 4.6 only when asked; Studio's Filament wants it
MESA = dict(MESA_GL_VERSION_OVERRIDE="4.6", MESA_GLSL_VERSION_OVERRIDE="460")


def reference_state(t):
    """The headless flight (glider-run's code) at simulated time t, no current change."""
    model = glidersim.load_model(SLOCUM)
    flight = Flight(model, mujoco.MjData(model), **OPTIONS)
    for _ in range(round(t / model.opt.timestep)):
        flight.step()
    state = flight.state()
    flight.close()
    return state


def studio(*args, env=None, timeout=120):
    env = dict(os.environ, PYTHONPATH=glidersim.repo_path("python"), **(env or {}))
    return subprocess.run([sys.executable, "-m", "glidersim.studio", *args], capture_output=True,
                          text=True, env=env, timeout=timeout)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what, condition, timeout=60, poll=None):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = condition()
        if value:
            return value
        if poll:
            poll()
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")


def parse_panel(text):
    """The panel's copied lines -> {label: number} for the state rows."""
    values = {}
    for line in text.splitlines():
        m = re.match(r"^(\w[\w ]*?)\s+(-?\d+\.\d+) (s|m|deg|m/s|kg|cc)$", line)
        if m:
            values[m.group(1)] = float(m.group(2))
    return values


def glider_view(png, panel_window):
    """A page screenshot -> (pixels, in_view, hull): the RGB array, a mask of Studio's 3D view
    (between its Options and Inspector columns, under the menu bar, above the status bar) less
    our panel's window, and the view's pixels of the hull's yellow (rgba 0.95 0.78 0.1)."""
    pixels = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)
    h, w, _ = pixels.shape
    in_view = np.zeros((h, w), bool)
    in_view[int(0.06 * h):int(0.88 * h), int(0.21 * w):int(0.79 * w)] = True
    x0, y0, x1, y1 = (int(round(v)) for v in panel_window)
    in_view[max(y0, 0):y1 + 1, max(x0, 0):x1 + 1] = False
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    hull = in_view & (r > 150) & (g > 100) & (b < 0.6 * g)
    return pixels, in_view, hull


def shows_glider_nose_on(png, panel_window):
    """Whether the 3D view shows the hull as the flight holds it at heading 0: nose north, away
    from Studio's camera (which looks north), so taller than wide on screen. The model's own
    pose (nose east), which the page shows until its first state arrives, is wider than tall."""
    pixels, in_view, hull = glider_view(png, panel_window)
    if hull.sum() < 500 or pixels[in_view].std() < 10:
        return False
    rows, cols = np.nonzero(hull)
    return rows.max() - rows.min() > 1.5 * (cols.max() - cols.min())


def changed_pixels(png, other, panel_window):
    """How many pixels of the 3D view differ clearly (by more than 40 of 255) in two shots."""
    a, in_view, _ = glider_view(png, panel_window)
    b, _, _ = glider_view(other, panel_window)
    return int(((np.abs(a - b).max(axis=2) > 40) & in_view).sum())


def screenshot_of_glider(browser, panel, tmp_path, name, unlike=None, timeout=30):
    """The first screenshot whose 3D view shows the glider nose on and, given `unlike` (an
    earlier one), differs from it in 1000 pixels or more: the page draws the state it last got,
    seconds behind the flight under SwiftShader. Kept in tmp_path."""
    shots = []

    def shot():
        shots.append(browser.screenshot())
        window = panel.rects["window"]
        return shows_glider_nose_on(shots[-1], window) and (
            unlike is None or changed_pixels(shots[-1], unlike, window) >= 1000)
    try:
        wait_for(f"the glider in the 3D view ({name})", shot, timeout=timeout)
    finally:
        if shots:
            (tmp_path / f"{name}.png").write_bytes(shots[-1])
    return shots[-1]


@pytest.fixture
def web_studio(tmp_path, monkeypatch):
    """Studio's web viewer with our plugins, in this process, on a free loopback port."""
    from mujoco.studio import messages, viewer_handle
    from glidersim.studio import launch
    monkeypatch.setenv("HOME", str(tmp_path))  # Studio keeps its window layout in ~/.mujoco.ini
    port = free_port()
    args = launch.parser().parse_args([SLOCUM, "--schedule", CYCLE, "--heading", "0",
                                       "--current-ramp", "0", "--speed", "1", "--web",
                                       "--private", "--port", str(port)])
    plugins = launch.make_plugins(args)
    handle = launch.launch(args, plugins)
    loop = threading.Thread(target=viewer_handle.run_sim_loop, args=(handle,), daemon=True)
    loop.start()
    try:
        yield f"http://127.0.0.1:{port}/", plugins[2], plugins[3]
    finally:
        handle.dispatch(messages.ExitEvent())
        loop.join(20)
        assert not loop.is_alive(), "Studio's sim loop did not end"


@pytest.mark.skipif(not find_chromium(), reason="needs Debian's chromium (scripts/setup.sh)")
def test_web_studio_flies_the_glider_in_a_real_browser(web_studio, tmp_path):
    url, flier, panel = web_studio
    browser = Chromium()
    try:
        browser.open(url)
        # the page loads, and its WebAssembly MuJoCo takes our model (without the plugin)
        wait_for("the page to load the model",
                 lambda: any("Model loaded and scene initialized" in c for c in browser.console),
                 poll=lambda: browser.evaluate("1"))
        assert browser.evaluate("document.title") == "MuJoCo Web Viewer"
        assert not any("plugin is not registered" in c for c in browser.console)
        wait_for("the panel's controls", lambda: "set_current" in panel.rects)
        # the 3D view draws the glider as flown (its state reaches the page), at the surface
        level = screenshot_of_glider(browser, panel, tmp_path, "level")

        # a control in the page sets the pace: 55 % along the log slider is about 40 x, not
        # more: the dive (150-600 s) is to last longer than the page lags behind the flight
        assert flier.speed == 1
        t_slow = flier.snapshot.state["t"]
        assert t_slow < 60  # still level: the dive starts at 50 s and takes 100 s to set up
        x0, y0, x1, y1 = panel.rects["speed"]
        browser.click(x0 + 0.55 * (x1 - x0), (y0 + y1) / 2)
        wait_for("the new time factor", lambda: 20 < flier.speed < 100, timeout=20)

        # the glider flies: time goes on and it dives
        wait_for("the dive", lambda: flier.snapshot.state["depth"] > 20, timeout=60)
        assert flier.snapshot.state["t"] > t_slow + 100
        # the 3D view shows the glider too, changed (pitched down), metres deep and tens of
        # metres on: the camera tracks the hull (Studio's fixed camera shows black water by now)
        screenshot_of_glider(browser, panel, tmp_path, "deep", unlike=level, timeout=20)
        assert flier.snapshot.state["depth"] > 20  # still in the dive: the shot is of it

        # the panel shows the flight's state: Copy puts its lines on the page's clipboard
        x0, y0, x1, y1 = panel.rects["copy"]
        browser.click((x0 + x1) / 2, (y0 + y1) / 2)
        copied = wait_for("the copied panel", lambda: browser.evaluate("window.__copies"),
                          timeout=20)[0]
        shown = parse_panel(copied)
        assert set(shown) >= {"time", "depth", "pitch", "roll", "heading", "speed", "alpha",
                              "beta", "m_b", "bladder", "mass x"}, copied
        ref = reference_state(shown["time"])
        for label, column, digits in (("depth", "depth", 2), ("pitch", "pitch_deg", 2),
                                      ("speed", "speed", 3), ("alpha", "alpha_deg", 2),
                                      ("m_b", "mb_kg", 3), ("bladder", "bladder_cc", 1),
                                      ("mass x", "rrx_m", 4)):
            assert abs(shown[label] - ref[column]) <= 0.5 * 10 ** -digits + 1e-9, (label, copied)
        assert shown["time"] > t_slow

        # a control in the page changes the flight: drag nothing, click the V_c slider at its
        # middle (about 1 m/s), then Set current
        x0, y0, x1, y1 = panel.rects["V_c"]
        browser.click(x0 + 0.5 * (x1 - x0), (y0 + y1) / 2)
        wait_for("the slider to move", lambda: panel.current[0] > 0.5, timeout=20)
        vc = panel.current[0]
        x0, y0, x1, y1 = panel.rects["set_current"]
        browser.click((x0 + x1) / 2, (y0 + y1) / 2)
        wait_for("the new current", lambda: abs(flier.snapshot.target[0] - vc) < 1e-6,
                 timeout=20)
        assert math.isclose(math.hypot(*flier.snapshot.wind), vc, rel_tol=1e-6)  # no ramp
        t_set = flier.snapshot.state["t"]
        wait_for("the water to carry the glider",
                 lambda: flier.snapshot.state["t"] > t_set + 30, timeout=30)
        now = flier.snapshot.state
        ref = reference_state(now["t"])
        drift = math.hypot(now["v_east"] - ref["v_east"], now["v_north"] - ref["v_north"])
        assert 0.5 * vc < drift < 1.5 * vc, (drift, vc)
        # and the page's panel says so
        browser.evaluate("window.__copies.length = 0")
        x0, y0, x1, y1 = panel.rects["copy"]
        browser.click((x0 + x1) / 2, (y0 + y1) / 2)
        copied = wait_for("the copied panel", lambda: browser.evaluate("window.__copies"),
                          timeout=20)[0]
        assert f"target   V_c {vc:.3f} m/s" in copied
    finally:
        browser.close()


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (run under xvfb-run)")
def test_desktop_studio_flies_and_exits(tmp_path):
    r = studio(SLOCUM, "--schedule", CYCLE, "--heading", "0", "--current-ramp", "0",
               "--speed", "200", "--duration", "150", env=dict(MESA, HOME=str(tmp_path)))
    assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r"ended at t = ([\d.]+) s, depth (-?[\d.]+) m, pitch (-?[\d.]+) deg", r.stdout)
    assert m, r.stdout
    ref = reference_state(150.0)
    assert float(m.group(1)) == 150.0
    assert abs(float(m.group(2)) - ref["depth"]) <= 0.0005 and ref["depth"] > 10
    assert abs(float(m.group(3)) - ref["pitch_deg"]) <= 0.0005


def test_missing_model_exits_two():
    r = studio("/nonexistent/glider.xml", "--web")
    assert r.returncode == 2
    assert "/nonexistent/glider.xml: cannot open model file" in r.stderr


def test_bad_schedule_exits_two_naming_the_cell(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,pitch_deg\n0,0\n10,abc\n")
    r = studio(SLOCUM, "--schedule", str(bad), "--web")
    assert r.returncode == 2
    assert "bad.csv" in r.stderr and "3" in r.stderr, r.stderr
    r = studio(SLOCUM, "--schedule", str(tmp_path / "none.csv"), "--web")
    assert r.returncode == 2 and "none.csv: cannot open schedule file" in r.stderr


@pytest.mark.parametrize("current, words", [("1,2", "three numbers"), ("0.1,x,0", "three numbers"),
                                            ("nan,0,0", "three numbers"), ("20,0,0", "current")])
def test_bad_current_exits_two(current, words):
    r = studio(SLOCUM, f"--current={current}", "--web")
    assert r.returncode == 2
    assert words in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_bare_glider_name_is_found_in_models():
    from glidersim.studio.launch import resolve_model
    assert resolve_model("slocum_paper") == SLOCUM
    assert resolve_model("no_such_glider") == os.path.abspath("no_such_glider")
