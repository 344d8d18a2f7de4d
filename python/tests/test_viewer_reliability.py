"""glider-viewer under Xvfb when things go wrong: its output files never replace a device node,
FIFO or symlink and never share a temporary; a MuJoCo error mid-flight is an error box over the
flight as it was, not the end of the viewer; --mapping is checked with the keyboard too; thousands
of key presses in one frame cost little. Run under xvfb-run (scripts/run-tests.sh does)."""
import json
import os
import stat
import subprocess

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# GLIDER_BIN_DIR runs the tests against another build directory's binaries (default build/bin)
BIN_DIR = os.environ.get("GLIDER_BIN_DIR", os.path.join(REPO, "build", "bin"))
VIEWER = os.path.join(BIN_DIR, "glider-viewer")
SLOCUM = os.path.join(REPO, "models", "slocum_paper", "slocum_paper.xml")
DT = 0.01  # the paper Slocum's timestep


def run_viewer(tmp_path, *args, script=(), model=SLOCUM, timeout=300, env=None):
    cmd = [VIEWER, model, *args]
    if script:
        path = tmp_path / "events.script"
        path.write_text("\n".join(script) + "\n")
        cmd += ["--script", str(path)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)


def char_device(path):
    """a private twin of /dev/null (we run as root), never the real one"""
    os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    return path


def is_char_device(path):
    return stat.S_ISCHR(os.lstat(path).st_mode)


# -- output files


def test_log_layout_and_screenshot_into_character_devices_keep_them(tmp_path):
    log, layout, shot = (char_device(tmp_path / n) for n in ("log_null", "layout_null",
                                                              "shot_null"))
    r = run_viewer(tmp_path, "--frames", "3", "--steps-per-frame", "100", "--log", str(log),
                   "--ui-layout", str(layout), "--screenshot", str(shot))
    assert r.returncode == 0, r.stderr
    for p in (log, layout, shot):
        assert is_char_device(p), p
    assert sorted(os.listdir(tmp_path)) == ["layout_null", "log_null", "shot_null"]


def test_symlinks_stay_links_and_their_targets_get_the_files(tmp_path):
    names = {"log": "flight.csv", "layout": "layout.json", "shot": "shot.png"}
    for kind, target in names.items():
        (tmp_path / target).write_text("old")
        os.symlink(target, tmp_path / f"{kind}_link")
    r = run_viewer(tmp_path, "--frames", "3", "--steps-per-frame", "100",
                   "--log", str(tmp_path / "log_link"),
                   "--ui-layout", str(tmp_path / "layout_link"),
                   "--screenshot", str(tmp_path / "shot_link"))
    assert r.returncode == 0, r.stderr
    for kind, target in names.items():
        link = tmp_path / f"{kind}_link"
        assert link.is_symlink() and os.readlink(link) == target
    assert (tmp_path / "flight.csv").read_text().startswith("t,east,north,depth")
    assert json.loads((tmp_path / "layout.json").read_text())["model"] == SLOCUM
    assert (tmp_path / "shot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(os.listdir(tmp_path)) == sorted(list(names.values()) +
                                                  [f"{k}_link" for k in names])


def test_layout_never_writes_through_a_fixed_temporary_name(tmp_path):
    # a second writer of the same path (here: a link someone left at "<path>.partial") must not
    # catch this viewer's rows: each writer has its own temporary
    victim = tmp_path / "victim.txt"
    victim.write_text("not yours")
    os.symlink(victim, tmp_path / "layout.json.partial")
    layout = tmp_path / "layout.json"
    r = run_viewer(tmp_path, "--frames", "2", "--ui-layout", str(layout),
                   script=["1 layout " + str(layout)])
    assert r.returncode == 0, r.stderr
    assert victim.read_text() == "not yours"
    assert not layout.is_symlink()
    assert json.loads(layout.read_text())["window"] == [1280, 800]


def test_two_viewers_writing_one_layout_never_mix(tmp_path):
    # both write the layout every frame, one with all four views, one with one (files of
    # different lengths); every version that appears is one viewer's whole file
    layout = tmp_path / "layout.json"
    script = tmp_path / "every_frame.script"
    script.write_text("".join(f"{k} layout {layout}\n" for k in range(40)))
    procs = [subprocess.Popen([VIEWER, SLOCUM, "--frames", "40", "--view", view, "--script",
                               str(script), "--map", "none"], stderr=subprocess.PIPE, text=True)
             for view in ("all", "iso")]
    seen = set()
    while any(p.poll() is None for p in procs):
        if layout.exists():
            seen.add(len(json.loads(layout.read_text())["views"]))
    for p in procs:
        assert p.wait(timeout=300) == 0, p.stderr.read()
    seen.add(len(json.loads(layout.read_text())["views"]))
    assert seen <= {1, 4} and seen
    assert sorted(os.listdir(tmp_path)) == ["every_frame.script", "layout.json"]


# -- a MuJoCo error in flight


def small_arena_scene(tmp_path):
    """the paper's Slocum over a seabed 3 m down, in an arena too small for its landing.

    The seabed is twelve coincident planes (each touches the hull: a dozen contacts where one
    would be) and the arena 16 kB, too small for the landing's contacts: MuJoCo 4.1 then drops
    contacts (3.x raised "mj_stackAlloc: out of memory"), which the flight takes as its failure
    ("<size memory> is too small"), 20-30 s into the flight and always at the same step (the
    viewer has no --depth0: the seabed comes up to the glider)."""
    planes = "\n".join(
        f'    <geom name="seabed{i}" type="plane" size="200 200 0.1" pos="0 0 -3" '
        'rgba="0.45 0.38 0.26 1" friction="0.8 0.02 0.002" solref="0.05 1" '
        'solimp="0.95 0.99 0.002" condim="3"/>' for i in range(12))
    scene = tmp_path / "slocum_small_arena.xml"
    scene.write_text(f"""<mujoco model="slocum_small_arena">
  <include file="{SLOCUM}"/>
  <worldbody>
{planes}
  </worldbody>
  <size memory="16K"/>
</mujoco>
""")
    dive = tmp_path / "dive.csv"
    dive.write_text("t,pitch_deg,bladder_cc\n0,-35,-270\n600,-35,-270\n")
    return str(scene), str(dive)


def layouts(tmp_path, frames):
    return [f"{k} layout {tmp_path / f'layout{k}.json'}" for k in frames]


def read_layout(tmp_path, k):
    return json.loads((tmp_path / f"layout{k}.json").read_text())


def test_mujoco_error_mid_flight_shows_the_error_box_and_keeps_the_flight(tmp_path):
    import matplotlib.image as mpimg
    import numpy as np

    scene, dive = small_arena_scene(tmp_path)
    log = tmp_path / "flight.csv"
    shot = tmp_path / "failed.png"
    r = run_viewer(tmp_path, "--schedule", dive, "--frames", "30", "--steps-per-frame", "100",
                   "--log", str(log), "--screenshot", str(shot), "--map", "none",
                   script=layouts(tmp_path, (3, 26, 29)), model=scene)
    # the viewer lives on to its last frame
    assert r.returncode == 0, r.stderr
    assert "too small for this flight" in r.stderr and "t = " in r.stderr, r.stderr
    early, failed, last = (read_layout(tmp_path, k) for k in (3, 26, 29))
    assert early["error"] == "" and early["time"] == pytest.approx(400 * DT)  # after frame 3
    assert failed["error"] == "shown"
    # paused where it failed: the time stands still, short of where 27 frames would be
    assert 5 < failed["time"] < 26 and last["time"] == failed["time"]
    # the error names the simulated time of the failure
    t_fail = float(r.stderr.split("t = ")[1].split()[0])
    assert failed["time"] - 1 <= t_fail <= failed["time"] + 1e-9
    # the flight stays on screen: the red box over the views, the track and the state
    img = mpimg.imread(shot)[:, :, :3]
    views_x = failed["ui_width"]
    mid = img[300:500, views_x + 100:1280 - failed["panel_width"] - 100]
    assert ((mid[:, :, 0] > 0.7) & (mid[:, :, 1] < 0.2)).sum() > 200
    x, y, w, h = failed["views"]["xz"]
    side = img[y:y + h, x:x + w]
    assert ((side[:, :, 0] > 0.6) & (side[:, :, 1] < 0.5)).any(axis=0).sum() > 10  # the track
    panel = img[:, 1280 - failed["panel_width"]:]
    assert (panel[:300].max(axis=2) > 0.6).mean() > 0.005  # the state panel carries text
    plot = panel[340:]
    assert ((plot[:, :, 0] > 0.7) & (plot[:, :, 1] < 0.5)).any(axis=1).sum() > 10  # depth line
    # the log up to the failure is kept aside, as glider-run keeps it
    assert not log.exists()
    rows = (tmp_path / "flight.csv.partial").read_text().splitlines()
    assert rows[0].startswith("t,east") and len(rows) > 5


def test_reset_and_restart_fly_again_after_a_mujoco_error(tmp_path):
    scene, _ = small_arena_scene(tmp_path)
    layout_path = tmp_path / "first.json"
    r = run_viewer(tmp_path, "--frames", "2", "--ui-layout", str(layout_path), "--map", "none",
                   model=scene)
    assert r.returncode == 0, r.stderr
    restart = json.loads(layout_path.read_text())["ui"]["Model:Restart"]
    # flown from the keyboard (a dive: heavier, nose down), it lands and fails at about 29 s;
    # R resets it (and closes the box), Space runs it again
    dive_keys = ["1 key PAGE_DOWN"] * 6 + ["1 key UP"] * 10
    r = run_viewer(tmp_path, "--frames", "41", "--steps-per-frame", "100", "--map", "none",
                   script=[*dive_keys, "34 key R", "36 key SPACE",
                           *layouts(tmp_path, (33, 35, 40))], model=scene)
    assert r.returncode == 0, r.stderr
    failed, reset, flying = (read_layout(tmp_path, k) for k in (33, 35, 40))
    assert failed["error"] == "shown" and failed["time"] < 33
    assert reset["error"] == "" and reset["time"] == 0
    assert flying["error"] == "" and flying["time"] == pytest.approx(5 * 100 * DT)
    # a click on Restart closes the box and loads the chooser's model, which flies: the chooser
    # names the model it was opened with (listed under the file's name), so that one, anew
    cx, cy = restart[0] + restart[2] // 2, restart[1] + restart[3] // 2
    r = run_viewer(tmp_path, "--frames", "41", "--steps-per-frame", "100", "--map", "none",
                   script=[*dive_keys, f"34 click {cx} {cy}", "36 key SPACE",
                           *layouts(tmp_path, (33, 35, 40))], model=scene)
    assert r.returncode == 0, r.stderr
    failed, restarted, flying = (read_layout(tmp_path, k) for k in (33, 35, 40))
    assert failed["error"] == "shown" and failed["model"] == scene
    assert restarted["error"] == "" and restarted["model"] == scene
    assert restarted["chosen"] == ["slocum_small_arena", "open water"]
    assert restarted["time"] == 0 and flying["time"] == pytest.approx(5 * 100 * DT)


# -- --mapping with the keyboard


def test_keyboard_mapping_is_checked_without_a_device_and_without_a_window(tmp_path):
    no_display = {k: v for k, v in os.environ.items() if k != "DISPLAY"}

    def fails(text, name="keys.map", env=no_display):
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        r = run_viewer(tmp_path, "--mapping", str(path), "--frames", "2", env=env, timeout=60)
        assert r.returncode == 2, r.stderr
        return r.stderr

    # read before any window: exit 2 naming the file and line, display or not
    assert "keys.map:2: " in fails("# keyboard\naxis mass_x mass_x position dead_zone=2\n")
    assert "missing.map: cannot open" in fails(None, "missing.map")
    # checked against the keyboard's axes and the model's actuators
    err = fails("axis y bladder position\naxis mass_x ballast position\n", "wrong.map",
                env=None)
    assert "wrong.map:1: axis 'y' is not on this device" in err
    assert "wrong.map:2: actuator 'ballast' is not in the model" in err
    assert "a mapping for the falcon" in fails("device falcon\naxis y bladder position\n",
                                               "falcon.map", env=None)


def test_keyboard_mapping_is_flown(tmp_path):
    # the mass alone: PageDown (the bladder) does nothing, Up (the mass) still works
    mapping = tmp_path / "mass_only.map"
    mapping.write_text("device keyboard\naxis mass_x mass_x position dead_zone=0\n")
    log = tmp_path / "flight.csv"
    r = run_viewer(tmp_path, "--mapping", str(mapping), "--frames", "20", "--steps-per-frame",
                   "100", "--log", str(log), script=["1 key PAGE_DOWN"] * 6 + ["1 key UP"] * 10)
    assert r.returncode == 0, r.stderr
    rows = [line.split(",") for line in log.read_text().splitlines()]
    col = {name: i for i, name in enumerate(rows[0])}
    last = rows[-1]
    assert float(last[col["bladder_cc"]]) == 0
    assert float(last[col["rrx_m"]]) > 0.41  # 0.4016 m neutral, moving forward


# -- many events in one frame


def peak_rss_kb(tmp_path, script_lines, *args):
    """runs the viewer on a script; its exit code and peak resident memory (kB)"""
    script = tmp_path / "events.script"
    script.write_text("".join(line + "\n" for line in script_lines))
    with open(tmp_path / "stderr.txt", "w") as err:
        p = subprocess.Popen([VIEWER, SLOCUM, "--frames", "4", "--steps-per-frame", "10",
                              "--script", str(script), "--map", "none",
                              "--screenshot", str(tmp_path / "shot.png"), *args], stderr=err)
        _, status, usage = os.wait4(p.pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0, (tmp_path / "stderr.txt").read_text()
    return usage.ru_maxrss


def test_ten_thousand_key_presses_in_one_frame(tmp_path):
    # 10,000 presses in frame 1: 4,000 single steps (S), 3,000 PageDown, and 3,000 view keys.
    # S and the view keys used to redraw the whole panel each (in Mesa's software renderer,
    # 10-15 ms and 60-170 kB of memory a key): 10,000 took 100-170 s and up to 1.7 GB
    keys = ["S"] * 4000 + ["PAGE_DOWN"] * 3000 + ["1", "2", "3", "4", "0"] * 600
    keys[-1] = "3"  # ends on the xz view alone
    layout = tmp_path / "after.json"
    log = tmp_path / "flight.csv"
    baseline = peak_rss_kb(tmp_path, [f"3 layout {layout}"])
    peak = peak_rss_kb(tmp_path, [f"1 key {k}" for k in keys] + [f"3 layout {layout}"],
                       "--log", str(log))
    after = json.loads(layout.read_text())
    # frame 0 ran 10 steps; S pauses and steps: 4,000 more
    assert after["time"] == pytest.approx(4010 * DT)
    assert list(after["views"]) == ["xz"]
    rows = [line.split(",") for line in log.read_text().splitlines()]
    bladder = rows[0].index("bladder_cc")
    assert float(rows[-1][bladder]) == pytest.approx(-270, abs=1)  # full heavy
    # the presses cost next to no memory over the same run without them (they cost 450 MB)
    assert peak < baseline + 100 * 1024, (baseline, peak)
