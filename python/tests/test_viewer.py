"""glider-viewer for real under Xvfb: scripted input, screenshots checked by their pixels, and the
layout the viewer reports (--ui-layout / `layout` script events) to find its views and controls."""
import csv
import json
import os
import subprocess

import matplotlib.image as mpimg
import numpy as np
import pytest

import glidersim

# GLIDER_BIN_DIR runs the tests against another build directory's binaries (default build/bin)
BIN_DIR = os.environ.get("GLIDER_BIN_DIR", glidersim.repo_path("build", "bin"))
VIEWER = os.path.join(BIN_DIR, "glider-viewer")
RUNNER = os.path.join(BIN_DIR, "glider-run")
SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
CYCLE = glidersim.repo_path("missions", "paper_cycle.csv")
needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"),
                                   reason="needs an X display (run under xvfb-run)")


def viewer(tmp_path, *args, script=None, model=SLOCUM, name="shot", check=True):
    """runs the viewer; returns (image rows top-down as floats 0..1, final layout, process)"""
    out, layout = tmp_path / f"{name}.png", tmp_path / f"{name}.json"
    cmd = [VIEWER, model, "--screenshot", str(out), *args]
    if script is not None:
        lines = list(script) + [f"{frame_count(args) - 1} layout {layout}"]
        path = tmp_path / f"{name}.script"
        path.write_text("\n".join(lines) + "\n")
        cmd += ["--script", str(path)]
    else:
        cmd += ["--ui-layout", str(layout)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    if r.returncode != 0:
        return None, None, r
    return mpimg.imread(out)[:, :, :3], json.loads(layout.read_text()), r


def frame_count(args):
    return int(args[list(args).index("--frames") + 1])


def crop(img, rect):
    x, y, w, h = rect
    return img[y:y + h, x:x + w]


def centre(rect):
    x, y, w, h = rect
    return x + w // 2, y + h // 2


def read_log(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


@needs_display
def test_four_views_plot_and_state(tmp_path):
    img, lay, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "60", "--steps-per-frame",
                         "400")
    assert img.shape[:2] == (800, 1280)
    assert set(lay["views"]) == {"iso", "top", "xz", "xy"}
    quads = [crop(img, lay["views"][v]) for v in ("iso", "top", "xz", "xy")]
    for q in quads:
        assert (q.max(axis=2) > 0.2).sum() > 200  # something is drawn in every view
    for i in range(4):
        for j in range(i + 1, 4):  # and each view draws something else
            a, b = quads[i], quads[j]
            hh, ww = min(a.shape[0], b.shape[0]), min(a.shape[1], b.shape[1])
            assert (np.abs(a[:hh, :ww] - b[:hh, :ww]).max(axis=2) > 0.2).sum() > 200, (i, j)
    panel = img[:, 1280 - lay["panel_width"]:]
    # the plots (bottom 58 % of the panel): the red depth line spans many rows
    plot = panel[340:]
    red = (plot[:, :, 0] > 0.7) & (plot[:, :, 1] < 0.5) & (plot[:, :, 2] < 0.5)
    assert red.any(axis=1).sum() > 30
    assert (panel[:300].max(axis=2) > 0.6).mean() > 0.005  # the state panel carries text
    # the control panel on the left is drawn too
    assert lay["ui_width"] > 100 and (img[:, :lay["ui_width"]].max(axis=2) > 0.5).mean() > 0.05


@needs_display
def test_state_panel_and_plot_follow_the_flight(tmp_path):
    early, lay, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "20", "--steps-per-frame",
                           "400", name="early")
    late, _, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "60", "--steps-per-frame",
                        "400", name="late")
    p = 1280 - lay["panel_width"]
    assert np.abs(early[:320, p:] - late[:320, p:]).mean() > 0.001  # numbers changed
    assert np.abs(early[340:, p:] - late[340:, p:]).mean() > 0.001  # plot grew


@needs_display
def test_single_view(tmp_path):
    img, lay, _ = viewer(tmp_path, "--frames", "5", "--view", "iso")
    assert list(lay["views"]) == ["iso"]
    assert lay["views"]["iso"][2] == 1280 - lay["panel_width"] - lay["ui_width"]
    assert crop(img, lay["views"]["iso"]).std() > 0.01


def test_bad_inputs_exit_two(tmp_path):
    def fails(*args):
        r = subprocess.run([VIEWER, *args], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2, r.stderr
        return r.stderr

    assert "/nonexistent/glider.xml: cannot open model file" in fails("/nonexistent/glider.xml")
    bare = tmp_path / "no_plugin.xml"
    bare.write_text("<mujoco><worldbody><body><freejoint/><geom size='.1'/></body></worldbody>"
                    "</mujoco>")
    assert "no glider.hydro plugin" in fails(str(bare))
    assert "--view must be" in fails(SLOCUM, "--view", "sideways")
    assert "/nowhere.map: cannot open" in fails(SLOCUM, "--map", str(tmp_path / "nowhere.map"))
    no_image = tmp_path / "sea.map"
    no_image.write_text("image sea.png\nlon -98 -80\nlat 18 31\n")
    assert "not found" in fails(SLOCUM, "--map", str(no_image))
    script = tmp_path / "bad.script"
    script.write_text("# comment\n3 key UP\n5 press X\n")
    assert "bad.script:3: unknown event 'press'" in fails(SLOCUM, "--script", str(script))
    assert "--origin needs LAT,LON" in fails(SLOCUM, "--origin", "95,25")
    assert "--current: '0.5,nan,0' is not VC,ALPHA_C_DEG,BETA_C_DEG" in fails(
        SLOCUM, "--current", "0.5,nan,0")
    # the flight's flags are glider-run's, refused with its words
    assert "--heading: 'east' is not a number" in fails(SLOCUM, "--heading", "east")
    assert "--depth0 cannot be negative" in fails(SLOCUM, "--depth0", "-2")
    assert "initial depth 1000 m is out of range" in fails(SLOCUM, "--depth0", "1000")
    assert "--dt must be in (0, 1] s" in fails(SLOCUM, "--dt", "2")
    assert "larger than this glider's accuracy limit, 0.25 s" in fails(SLOCUM, "--dt", "0.5")
    assert "--dt needs seconds" in fails(SLOCUM, "--dt")
    assert "--current-ramp cannot be negative" in fails(SLOCUM, "--current-ramp", "-5")
    assert "--current-ramp: 'nan' is not a number" in fails(SLOCUM, "--current-ramp", "nan")
    assert "unknown option --start-at-rest=1" in fails(SLOCUM, "--start-at-rest=1")
    mapping = tmp_path / "bad.map"
    mapping.write_text("axis y bladder position dead_zone=2\n")
    assert "bad.map:1:" in fails(SLOCUM, "--mapping", str(mapping))
    assert "--device must be" in fails(SLOCUM, "--device", "joystick")
    assert "needs --grip-script" in fails(SLOCUM, "--device", "falcon-emulator")


@needs_display
def test_logged_flight_is_glider_runs_csv(tmp_path):
    log = tmp_path / "viewer.csv"
    viewer(tmp_path, "--schedule", CYCLE, "--log", str(log), "--frames", "30",
           "--steps-per-frame", "500")
    run = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", CYCLE, "--duration", "150", "--out", str(run),
                    "--quiet"], check=True)
    assert log.read_text() == run.read_text()


@needs_display
def test_schedule_flies_the_same_in_both_front_ends(tmp_path):
    # the README's Table 5 mission: the paper's cycle in a 0.12 m/s current, heading north
    mission = glidersim.repo_path("missions", "paper_cycle_current.csv")
    log = tmp_path / "viewer.csv"
    viewer(tmp_path, "--schedule", mission, "--heading", "0", "--log", str(log), "--frames", "60",
           "--steps-per-frame", "1000")  # 600 s at the model's 0.01 s
    run = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", mission, "--heading", "0", "--out", str(run),
                    "--quiet"], check=True)
    ours, theirs = read_log(log), read_log(run)
    assert len(ours) == len(theirs) == 601
    for a, b in zip(ours, theirs):  # they step identically: the same to round-off
        assert a == pytest.approx(b, rel=1e-12, abs=1e-12), a["t"]
    assert max(r["depth"] for r in ours) == pytest.approx(max(r["depth"] for r in theirs),
                                                          abs=1e-9)
    for k in ("north", "east"):
        assert ours[-1][k] == pytest.approx(theirs[-1][k], abs=1e-9)
    # and it is the paper's flight, not a tumble: heading north, deep, wings level
    assert ours[0]["heading_deg"] == pytest.approx(0, abs=1e-9)
    assert max(r["depth"] for r in ours) > 70
    assert max(abs(r["roll_deg"]) for r in ours) < 1


@needs_display
def test_flight_flags_set_the_start(tmp_path):
    def first_rows(*args):
        log = tmp_path / "start.csv"
        viewer(tmp_path, "--log", str(log), "--frames", "2", "--steps-per-frame", "20",
               "--current", "0.1,180,0", *args, name="start")
        return read_log(log)

    rows = first_rows("--heading", "30", "--depth0", "12.5", "--dt", "0.05", "--current-ramp",
                      "5")
    assert rows[0]["heading_deg"] == pytest.approx(30, abs=1e-9)
    assert rows[0]["depth"] == pytest.approx(12.5, abs=1e-9)
    assert rows[0]["v_north"] == pytest.approx(-0.1, abs=1e-9)  # drifting with the water
    assert [r["t"] for r in rows] == [0, 1, 2]  # 40 steps of 0.05 s, a row a second
    rows = first_rows("--start-at-rest")
    assert rows[0]["v_north"] == 0
    assert rows[0]["speed"] == pytest.approx(0.1, abs=1e-9)  # the water flows past


@needs_display
def test_replay_of_a_run_draws_its_track(tmp_path):
    run = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", CYCLE, "--out", str(run), "--quiet"],
                   check=True)
    img, lay, _ = viewer(tmp_path, "--replay", str(run), "--frames", "60", "--steps-per-frame",
                         "500")
    side = crop(img, lay["views"]["xz"])  # east and depth: the red sawtooth
    red = (side[:, :, 0] > 0.6) & (side[:, :, 1] < 0.5)
    assert red.any(axis=0).sum() > 50


def test_bad_replay_names_the_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,east\n0,1\n")
    r = subprocess.run([VIEWER, SLOCUM, "--replay", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2 and "bad.csv:1: not a glider-run CSV" in r.stderr


@needs_display
def test_click_on_a_navigation_mark_selects_it(tmp_path):
    run = tmp_path / "run.csv"
    subprocess.run([RUNNER, SLOCUM, "--schedule", CYCLE, "--out", str(run), "--quiet"],
                   check=True)
    args = ["--replay", str(run), "--frames", "60", "--steps-per-frame", "1000"]
    before, lay, _ = viewer(tmp_path, *args, name="before")
    x0, y0, _, _ = lay["views"]["xy"]
    xy = crop(before, lay["views"]["xy"])
    # red marks in the xy view: pure red pixels; take the right-most blob's centre
    red = (xy[:, :, 0] > 0.7) & (xy[:, :, 1] < 0.25) & (xy[:, :, 2] < 0.25)
    assert red.sum() > 20, "no navigation marks drawn"
    rows, cols = np.nonzero(red)
    col = cols.max() - 3
    near = np.abs(cols - col) < 4
    x, y = x0 + int(np.median(cols[near])), y0 + int(np.median(rows[near]))
    assert ((xy[:, :, 1] > 0.7) & (xy[:, :, 0] < 0.3)).sum() == 0
    # the selected mark's state shows over the views' bottom-left corner: its white text (the
    # xz view's pale sky above the surface is no text)
    corner = (slice(800 - 260, 800 - 40), slice(lay["ui_width"], lay["ui_width"] + 300))
    bright_before = (before[corner].min(axis=2) > 0.9).sum()

    after, _, _ = viewer(tmp_path, *args, "--click", f"{x},{y}", name="after")
    xy = crop(after, lay["views"]["xy"])
    assert ((xy[:, :, 1] > 0.7) & (xy[:, :, 0] < 0.3)).sum() > 10  # the mark turned green
    assert (after[corner].min(axis=2) > 0.9).sum() > bright_before + 300  # its state is shown


def colour_share(img, rgb, tol=0.08):
    return (np.abs(img - np.asarray(rgb)).max(axis=2) < tol).mean()


@needs_display
def test_top_view_lies_over_the_map_and_zooms_out_to_the_gulf(tmp_path):
    near, lay, _ = viewer(tmp_path, "--frames", "3", "--view", "top", name="near")
    top = crop(near, lay["views"]["top"])
    # the close-up is open sea: one colour fills most of the view
    colours, counts = np.unique((top * 255).astype(int).reshape(-1, 3), axis=0,
                                return_counts=True)
    sea = colours[counts.argmax()] / 255
    assert counts.max() / counts.sum() > 0.5
    assert sea[2] > sea[0] + 0.1  # blue
    # the locator map in its corner shows land (not sea, not black) around the glider's dot
    inset = top[8:110, -170:-8]
    land = (np.abs(inset - sea).max(axis=2) > 0.2) & (inset.min(axis=2) > 0.4)
    assert land.mean() > 0.05
    assert ((inset[:, :, 0] > 0.8) & (inset[:, :, 1] < 0.3)).sum() > 10  # the red dot
    # without a map, no sea colour
    bare, lay2, _ = viewer(tmp_path, "--frames", "3", "--view", "top", "--map", "none",
                           name="bare")
    assert colour_share(crop(bare, lay2["views"]["top"]), sea) < 0.05
    # zoomed out 60 wheel notches: coast and land appear in the view itself
    cx, cy = centre(lay["views"]["top"])
    far, _, _ = viewer(tmp_path, "--frames", "3", "--view", "top",
                       script=[f"1 scroll {cx} {cy} -60"], name="far")
    view = crop(far, lay["views"]["top"])[120:]  # below the inset
    land = (np.abs(view - sea).max(axis=2) > 0.2) & (view.min(axis=2) > 0.4)
    assert land.mean() > 0.05
    assert colour_share(view, sea, 0.05) > 0.2


@needs_display
def test_origin_sets_latitude_and_longitude(tmp_path):
    a, lay, _ = viewer(tmp_path, "--frames", "2", name="a")
    b, _, _ = viewer(tmp_path, "--frames", "2", "--origin", "27.5,-90.25", name="b")
    p = 1280 - lay["panel_width"]
    assert np.abs(a[:300, p:] - b[:300, p:]).max() > 0.3  # the lat / lon line differs


@needs_display
def test_sections_fold_with_a_click(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="open")
    ui = lay["ui"]
    assert "Controls:Bladder (L)" in ui and "Current:Speed (m/s)" in ui
    x, y = centre(ui["section:Controls"])
    img, folded, _ = viewer(tmp_path, "--frames", "4", script=[f"1 click {x} {y}"],
                            name="folded")
    assert not [k for k in folded["ui"] if k.startswith("Controls:")]
    assert folded["ui"]["section:Current"][1] < ui["section:Current"][1] - 60  # moved up
    # and a second click opens it again
    _, again, _ = viewer(tmp_path, "--frames", "4",
                         script=[f"1 click {x} {y}", f"2 click {x} {y}"], name="again")
    assert "Controls:Bladder (L)" in again["ui"]


def plot_panes(img, lay):
    """how many figures the plot area shows: runs of rows that are mostly black plot pane"""
    p = 1280 - lay["panel_width"]
    area = img[340:, p:]
    pane = (area.max(axis=2) < 0.02).mean(axis=1) > 0.5
    # a flat data line or a grid line crosses a pane in a row or two: close such gaps
    near = np.convolve(pane, np.ones(5), mode="same") > 0
    pane = np.convolve(near, np.ones(5), mode="same") >= 5
    starts = np.flatnonzero(pane[1:] & ~pane[:-1]) + 1
    if pane[0]:
        starts = np.r_[0, starts]
    ends = np.flatnonzero(pane[:-1] & ~pane[1:]) + 1
    if pane[-1]:
        ends = np.r_[ends, len(pane)]
    return int(sum(e - s >= 8 for s, e in zip(starts, ends)))


@needs_display
def test_plot_variables_are_selectable(tmp_path):
    img, lay, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "20", "--steps-per-frame",
                         "200", name="two")
    assert plot_panes(img, lay) == 2  # depth and pitch
    # the Plot section is the panel's last, partly below an 800 px window: the wheel over the
    # panel brings it up
    scroll = "1 scroll 100 400 -10"
    _, scrolled, _ = viewer(tmp_path, "--frames", "3", script=[scroll], name="scrolled")
    clicks = [scroll] + [f"2 click {x} {y}" for x, y in (centre(scrolled["ui"]["Plot:roll"]),
                                                         centre(scrolled["ui"]["Plot:speed"]))]
    img4, _, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "20", "--steps-per-frame",
                        "200", script=clicks, name="four")
    assert plot_panes(img4, lay) == 4
    off = [scroll] + [f"2 click {x} {y}" for x, y in (centre(scrolled["ui"]["Plot:depth"]),
                                                      centre(scrolled["ui"]["Plot:pitch"]))]
    img0, _, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "20", "--steps-per-frame",
                        "200", script=off, name="none")
    assert plot_panes(img0, lay) == 0


@needs_display
def test_pause_step_and_reset(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    ui = lay["ui"]
    px, py = centre(ui["Simulation:radio:0"])
    pause = f"1 click {px - ui['Simulation:radio:0'][2] // 4} {py}"  # the left half: Pause
    step = "3 click {} {}".format(*centre(ui["Simulation:Step"]))
    _, paused, _ = viewer(tmp_path, "--frames", "6", "--steps-per-frame", "10",
                          script=[pause], name="paused")
    _, stepped, _ = viewer(tmp_path, "--frames", "6", "--steps-per-frame", "10",
                           script=[pause, step], name="stepped")
    dt = 0.01  # the paper Slocum's timestep
    assert paused["time"] == pytest.approx(10 * dt)  # frame 0 ran, frame 1 paused it
    assert stepped["time"] == pytest.approx(11 * dt)  # one step more
    _, reset, _ = viewer(tmp_path, "--frames", "6", "--steps-per-frame", "10",
                         script=["4 key R"], name="reset")
    assert reset["time"] == pytest.approx(2 * 10 * dt)  # reset after 4 frames, then 2 more


@needs_display
def test_keyboard_flies_a_dive_and_a_climb(tmp_path):
    # heavier and nose down, then lighter and nose up, with the keys a pilot uses
    script = (["1 key PAGE_DOWN"] * 6 + ["1 key UP"] * 10 + ["150 key PAGE_UP"] * 12 +
              ["150 key DOWN"] * 20)
    log = tmp_path / "flight.csv"
    viewer(tmp_path, "--frames", "300", "--steps-per-frame", "100", "--log", str(log),
           script=script)
    rows = read_log(log)
    dive = [r for r in rows if 30 <= r["t"] <= 140]
    climb = [r for r in rows if 180 <= r["t"]]
    assert all(r["bladder_cc"] < -100 and r["pitch_deg"] < -10 for r in dive)
    assert all(r["bladder_cc"] > 100 and r["pitch_deg"] > 5 for r in climb)
    deepest = max(r["depth"] for r in rows)
    assert deepest > 20
    assert rows[-1]["depth"] < deepest - 15  # and climbed back
    assert dive[-1]["depth"] > dive[0]["depth"] + 15


@needs_display
def test_right_drag_is_a_stick_for_the_battery(tmp_path):
    log = tmp_path / "stick.csv"
    # held 100 px above where it was pressed, over the views, for 60 frames
    viewer(tmp_path, "--frames", "120", "--steps-per-frame", "100", "--log", str(log),
           script=["1 rpress 600 600", "1 move 600 500", "60 rrelease"], name="stick")
    rrx = [r["rrx_m"] for r in read_log(log)]
    assert rrx[0] == pytest.approx(0.4016, abs=1e-4)
    # about a second held at 5/6 deflection: half the range (0.1 m) a second at full, ~0.041 m
    assert 0.035 < rrx[-1] - rrx[0] < 0.047
    assert rrx[-1] == pytest.approx(rrx[-20], abs=2e-4)  # and it stays put once released


def water_ned(row):
    """the water's velocity (north, east, down) in a run-CSV row: the ground velocity less the
    flow through the water (u, v, w, body FRD) turned into NED by the attitude"""
    phi, th, psi = (np.radians(row[k]) for k in ("roll_deg", "pitch_deg", "heading_deg"))
    cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th)
    cp, sp = np.cos(psi), np.sin(psi)
    r_nb = np.array([[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
                     [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
                     [-st, ct * sf, ct * cf]])
    ground = np.array([row["v_north"], row["v_east"], row["v_down"]])
    return ground - r_nb @ np.array([row["u"], row["v"], row["w"]])


@needs_display
def test_current_panel_ramps_the_current_while_running(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    x, y, w, h = lay["ui"]["Current:Speed (m/s)"]
    log = tmp_path / "drift.csv"
    # a click at the slider's middle at t = 10 s asks for about 0.5 m/s; alpha_c = beta_c = 0:
    # due north; the water ramps there over the default 30 s
    viewer(tmp_path, "--frames", "60", "--steps-per-frame", "100", "--log", str(log),
           script=[f"10 click {x + w // 2} {y + h // 2}"], name="drift")
    rows = {round(r["t"]): r for r in read_log(log)}
    water = {t: water_ned(r) for t, r in rows.items()}
    target = water[59][0]
    assert 0.4 < target < 0.6
    assert all(np.allclose(water[t], 0, atol=1e-9) for t in range(10))
    for t in (11, 17, 25, 32, 39):  # linear from t = 10 s, no jump
        assert water[t][0] == pytest.approx(target * (t - 10) / 30, abs=1e-6), t
    assert all(water[t][0] == pytest.approx(target, abs=1e-9) for t in range(41, 60))
    assert all(abs(water[t][1]) < 1e-9 and abs(water[t][2]) < 1e-9 for t in water)
    # and the water carries the glider north (how closely it follows is the plugin's physics)
    assert rows[59]["v_north"] > 0.05


@needs_display
def test_current_panel_change_is_at_once_with_ramp_zero(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    x, y, w, h = lay["ui"]["Current:Speed (m/s)"]
    log = tmp_path / "gust.csv"
    viewer(tmp_path, "--frames", "14", "--steps-per-frame", "100", "--log", str(log),
           "--current-ramp", "0", script=[f"10 click {x + w // 2} {y + h // 2}"], name="gust")
    rows = {round(r["t"]): r for r in read_log(log)}
    assert np.allclose(water_ned(rows[10]), 0, atol=1e-9)
    assert 0.4 < water_ned(rows[11])[0] == pytest.approx(water_ned(rows[13])[0], abs=1e-6)


def select_option(rect, index):
    """drag from a select box to option `index` of the list it opens below itself"""
    x, y, w, h = rect
    return x + w // 2, y + h // 2, x + w // 2, y + h + index * h + h // 2


@needs_display
def test_model_chooser_lists_every_glider_and_restart_switches(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    on_disk = sorted(d for d in os.listdir(glidersim.repo_path("models"))
                     if os.path.isfile(glidersim.repo_path("models", d, d + ".xml"))
                     and d != "template")
    assert lay["gliders"] == on_disk and "seawing" in on_disk
    assert lay["chosen"] == ["slocum_paper", "open water"]
    assert lay["scenes"][0] == "open water" and "seafloor_flat" in lay["scenes"]
    k = lay["gliders"].index("seawing")
    drag = "1 drag {} {} {} {}".format(*select_option(lay["ui"]["Model:Glider"], k))
    restart = "3 click {} {}".format(*centre(lay["ui"]["Model:Restart"]))
    # choosing alone changes nothing; Restart does
    _, chosen, _ = viewer(tmp_path, "--frames", "3", script=[drag], name="chosen")
    assert chosen["model"].endswith("slocum_paper.xml")
    img, switched, _ = viewer(tmp_path, "--frames", "6", script=[drag, restart],
                              name="switched")
    assert switched["model"].endswith(os.path.join("seawing", "seawing.xml"))
    assert "Controls:Rudder (rad)" in lay["ui"] and "Controls:Rudder (rad)" not in switched["ui"]
    assert switched["error"] == "" and switched["time"] < 1
    assert crop(img, switched["views"]["iso"]).std() > 0.01


@needs_display
def test_restart_without_such_a_scene_shows_an_error_and_keeps_flying(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    k = lay["gliders"].index("seawing")  # Seawing has only a surface scene (no seabed ones)
    s = lay["scenes"].index("seafloor_flat")
    script = ["1 drag {} {} {} {}".format(*select_option(lay["ui"]["Model:Glider"], k)),
              "2 drag {} {} {} {}".format(*select_option(lay["ui"]["Model:Scene"], s)),
              "3 click {} {}".format(*centre(lay["ui"]["Model:Restart"]))]
    img, after, _ = viewer(tmp_path, "--frames", "8", "--steps-per-frame", "10", script=script,
                           name="error")
    assert after["error"] == "shown" and after["model"].endswith("slocum_paper.xml")
    assert after["time"] == pytest.approx(0.8)  # still running the old model
    views_x = lay["ui_width"]
    mid = img[300:500, views_x + 100:1280 - lay["panel_width"] - 100]
    assert ((mid[:, :, 0] > 0.7) & (mid[:, :, 1] < 0.2)).sum() > 200  # the red box
    # Enter closes the box
    _, closed, _ = viewer(tmp_path, "--frames", "8", script=script + ["5 key ENTER"],
                          name="closed")
    assert closed["error"] == ""


@needs_display
def test_restart_with_a_broken_model_names_its_error(tmp_path):
    models = tmp_path / "models"
    for name in ("good", "broken"):
        (models / name).mkdir(parents=True)
    (models / "good" / "good.xml").write_text(open(SLOCUM).read().replace(
        'file="', 'file="' + os.path.dirname(SLOCUM) + "/") if 'file="' in open(SLOCUM).read()
        else open(SLOCUM).read())
    (models / "broken" / "broken.xml").write_text("<mujoco><worldbody><body>")
    _, lay, _ = viewer(tmp_path, "--frames", "2", "--models", str(models), name="layout",
                       model=str(models / "good" / "good.xml"))
    # the added folder's gliders come after the shipped ones; the one flying is chosen
    assert lay["gliders"][-2:] == ["broken", "good"] and "slocum_paper" in lay["gliders"]
    assert lay["chosen"] == ["good", "open water"]
    broken = lay["gliders"].index("broken")
    script = ["1 drag {} {} {} {}".format(*select_option(lay["ui"]["Model:Glider"], broken)),
              "2 click {} {}".format(*centre(lay["ui"]["Model:Restart"]))]
    _, after, r = viewer(tmp_path, "--frames", "5", "--models", str(models), script=script,
                         name="broken", model=str(models / "good" / "good.xml"))
    assert after["error"] == "shown" and after["model"].endswith("good.xml")
