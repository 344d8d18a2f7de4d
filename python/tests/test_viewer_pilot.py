"""What a pilot stumbled over in glider-viewer, checked on the real viewer under Xvfb: plots
(depth downward, heading continuous, plain tick labels, no strips), the panel at 1280x800
(every section reachable, every name whole), the current panel showing the water that acts,
and the keyboard recipe diving every glider alike."""
import os
import re

import numpy as np
import pytest

import glidersim
from test_viewer import CYCLE, SLOCUM, centre, crop, needs_display, read_log, viewer

CYCLE_CURRENT = glidersim.repo_path("missions", "paper_cycle_current.csv")
# the README's keyboard recipe: a dive, then (at frame 150) a climb
DIVE_KEYS = ["1 key PAGE_DOWN"] * 6 + ["1 key UP"] * 10
CLIMB_KEYS = ["150 key PAGE_UP"] * 12 + ["150 key DOWN"] * 20
# scrolls the control panel to its end (the wheel over it)
SCROLL_DOWN = "1 scroll 100 400 -10"
NUMBER = re.compile(r"^-?\d+(\.\d+)?$")
MIN_FIGURE = 90  # px, viewer/plot_vars.h kMinFigureHeight


def figure(lay, name):
    return next(p for p in lay["plots"] if p["name"] == name)


def curve_rows(img, rect, rgb):
    """per column of the figure, the mean row of the pixels in the line's colour (NaN if none)"""
    fig = crop(img, rect)
    line = (np.abs(fig - np.asarray(rgb)).max(axis=2) < 0.12)
    rows = np.arange(fig.shape[0])[:, None]
    count = line.sum(axis=0)
    with np.errstate(invalid="ignore"):
        return np.where(count > 0, (line * rows).sum(axis=0) / count, np.nan)


def clicks_on(lay, names, frame=2):
    return [f"{frame} click {x} {y}" for x, y in (centre(lay["ui"][f"Plot:{n}"]) for n in names)]


@needs_display
def test_depth_grows_down_the_figure_during_a_dive(tmp_path):
    # the paper cycle's first 240 s: level, then diving to ~59 m
    img, lay, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "60", "--steps-per-frame",
                         "400", script=[])
    depth = figure(lay, "depth")
    assert depth["top"] == "0" and float(depth["bottom"]) >= 50  # the surface on top
    rows = curve_rows(img, depth["rect"], (1.0, 0.25, 0.2))
    drawn = rows[~np.isnan(rows)]
    assert len(drawn) > 100
    # the curve starts at the top (the surface) and ends low in the figure (deep)
    assert drawn[-5:].mean() - drawn[:5].mean() > 0.4 * depth["rect"][3]
    assert np.all(np.diff(drawn) > -2)  # and never climbs on the way


@needs_display
def test_heading_through_north_is_one_continuous_curve(tmp_path):
    # a turn to starboard from 330 deg: the heading passes 360 within a minute and goes on round
    _, lay, _ = viewer(tmp_path, "--frames", "2", "--height", "1000", name="layout")
    keys = DIVE_KEYS + ["1 key PERIOD"] * 20 + clicks_on(lay, ["pitch", "heading"])
    img, turn, _ = viewer(tmp_path, "--heading", "330", "--height", "1000", "--frames", "300",
                          "--steps-per-frame", "100", script=keys, name="turn")
    assert [p["name"] for p in turn["plots"]] == ["depth", "heading"]
    heading = figure(turn, "heading")
    assert all(0 <= float(heading[k]) < 360 for k in ("top", "bottom"))  # compass degrees
    rows = curve_rows(img, heading["rect"], (1.0, 0.25 + 0.06 * 3, 0.2))
    drawn = rows[~np.isnan(rows)]
    assert len(drawn) > 100
    # rising all the way (heading up): no sawtooth back to the bottom at north
    assert np.abs(np.diff(drawn)).max() < 0.15 * heading["rect"][3]
    assert drawn[:5].mean() - drawn[-5:].mean() > 0.5 * heading["rect"][3]


@needs_display
def test_every_plot_has_plain_tick_labels_and_room_to_read(tmp_path):
    # the panel scrolled to its end: every Plot checkbox is on screen to be clicked
    _, lay, _ = viewer(tmp_path, "--frames", "2", "--height", "1000", script=[SCROLL_DOWN],
                       name="layout")
    names = ["roll", "heading", "speed", "alpha", "beta", "m_b", "bladder", "mass position",
             "gamma", "rudder"]
    menu = ["depth", "pitch"] + names
    seen = {}
    # all twelve selected: the figures that fit are shown, the rest named; then the rest alone
    for run, toggled in enumerate([names, names[3:] + ["depth", "pitch"],
                                   names[8:] + ["depth", "pitch"]]):
        selected = [n for n in menu if (n in ("depth", "pitch")) != (n in toggled)]
        _, shown, _ = viewer(tmp_path, "--schedule", CYCLE, "--height", "1000", "--frames", "40",
                             "--steps-per-frame", "400",
                             script=[SCROLL_DOWN] + clicks_on(lay, toggled),
                             name=f"run{run}")
        got = [p["name"] for p in shown["plots"]]
        assert got == selected[:len(got)] and shown["plots_left_out"] == selected[len(got):]
        for p in shown["plots"]:
            assert p["rect"][3] >= MIN_FIGURE, p  # tall enough to read
            for label in (p["top"], p["bottom"]):
                assert NUMBER.match(label), (p["name"], label)  # never "4e+02"
            seen[p["name"]] = p
    assert set(seen) == {"depth", "pitch", *names}
    assert float(seen["bladder"]["bottom"]) < float(seen["bladder"]["top"])
    assert seen["mass position"]["top"].startswith("0.4")  # the Slocum's r_rx, 0.40..0.44 m


@needs_display
def test_six_plots_show_four_figures_and_name_the_other_two(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "3", script=[SCROLL_DOWN], name="scrolled")
    img, six, _ = viewer(tmp_path, "--schedule", CYCLE, "--frames", "40", "--steps-per-frame",
                         "400", script=[SCROLL_DOWN] + clicks_on(
                             lay, ["roll", "heading", "speed", "alpha"]), name="six")
    # a 464 px plot area: four figures of 100 px, not six strips of 77
    assert [p["name"] for p in six["plots"]] == ["depth", "pitch", "roll", "heading"]
    assert all(p["rect"][3] >= 100 for p in six["plots"])
    assert six["plots_left_out"] == ["speed", "alpha"]
    panel = img[:, 1280 - six["panel_width"]:]
    assert (panel[-20:].max(axis=2) > 0.6).sum() > 100  # the line naming them


@needs_display
def test_every_section_of_the_panel_is_on_the_default_window(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    assert lay["window"] == [1280, 800]
    sections = [k for k in lay["ui"] if k.startswith("section:")]
    assert sections == ["section:" + s for s in ("Simulation", "Plan", "Model", "Controls",
                                                 "Current", "Input", "Plot")]
    for k in sections:
        x, y, w, h = lay["ui"][k]
        assert 0 <= y and y + h <= 800, k
    for k in (k for k in lay["ui"] if k.startswith("Input:")):
        assert lay["ui"][k][1] + lay["ui"][k][3] <= 800, k  # the device and force feedback
    # the panel is taller than the window: the wheel over it brings the last plot on screen
    assert lay["ui_height"] > 800 and lay["ui"]["Plot:rudder"][1] + 26 > 800
    _, scrolled, _ = viewer(tmp_path, "--frames", "3", script=[SCROLL_DOWN], name="scrolled")
    x, y, w, h = scrolled["ui"]["Plot:rudder"]
    assert 0 <= y and y + h <= 800
    # a mission's section pushes the Plot section below the window: the wheel reaches it too
    mission = glidersim.repo_path("missions", "yo_altitude.toml")
    _, flying, _ = viewer(tmp_path, "--mission", mission, "--frames", "3", script=[SCROLL_DOWN],
                          model="slocum_calibrated_surface", name="mission")
    assert "section:Mission" in flying["ui"]
    for k in ("section:Plot", "Plot:rudder", "Input:Force feedback"):
        x, y, w, h = flying["ui"][k]
        assert 0 <= y and y + h <= 800, k


def fake_models(tmp_path, names):
    """a models folder listing these gliders (the chooser reads names; nothing is loaded)"""
    root = tmp_path / "models"
    for name in names:
        (root / name).mkdir(parents=True)
        (root / name / f"{name}.xml").write_text("<mujoco/>")
    return str(root)


@needs_display
def test_every_name_in_the_panel_shows_whole(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="shipped")
    assert "slocum_calibrated" in lay["gliders"] and "seafloor_slope" in lay["scenes"]
    assert lay["ui_cut"] == []  # every glider, scene, label and check box, measured in the font
    # a longer name widens the panel to fit it
    long_name = "slocum_calibrated_shelf_v2"
    _, wider, _ = viewer(tmp_path, "--frames", "2", "--models",
                         fake_models(tmp_path / "a", [long_name]), name="wider")
    assert long_name in wider["gliders"] and wider["ui_cut"] == []
    assert wider["ui_width"] > lay["ui_width"]
    # past the widest panel the name is reported cut (the check can fail)
    too_long = "W" * 36
    _, cut, _ = viewer(tmp_path, "--frames", "2", "--models",
                       fake_models(tmp_path / "b", [too_long]), name="cut")
    assert cut["ui_cut"] == ["Model:" + too_long]


@needs_display
def test_current_panel_shows_the_schedules_current_and_is_locked(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    x, y, w, h = lay["ui"]["Current:Speed (m/s)"]
    # the Table 5 current (0.12 m/s, alpha_c 180 deg) from the schedule; a click on the slider
    # at 10 frames is refused
    _, flown, _ = viewer(tmp_path, "--schedule", CYCLE_CURRENT, "--heading", "0", "--frames",
                         "30", "--steps-per-frame", "400",
                         script=[f"10 click {x + w - 2} {y + h // 2}"], name="flown")
    c = flown["current"]
    assert c["source"] == "schedule"
    assert c["target"] == pytest.approx([0.12, 180, 0])
    assert c["acting"] == pytest.approx([0.12, 180, 0], abs=1e-6)  # the ramp is over by 120 s


@needs_display
def test_current_panel_shows_an_ocean_files_current_at_the_glider(tmp_path):
    pytest.importorskip("netCDF4")
    from test_ocean import T0, write_current
    path = tmp_path / "cmems.nc"
    write_current(path, u=0.25, v=-0.1)
    _, lay, _ = viewer(tmp_path, "--ocean", str(path), "--origin", "27,-90", "--start", T0,
                       "--frames", "5", "--steps-per-frame", "100", script=[],
                       model="slocum_calibrated")
    c = lay["current"]
    assert c["source"] == "ocean file" and c["target"] == [0, 0, 0]
    # eastward 0.25, northward -0.1: 0.269 m/s (paper form: alpha_c from north, beta_c east)
    assert c["acting"][0] == pytest.approx(np.hypot(0.25, 0.1), abs=1e-3)
    assert c["acting"][2] == pytest.approx(np.degrees(np.arcsin(0.25 / np.hypot(0.25, 0.1))),
                                           abs=0.1)


@needs_display
def test_alpha_c_spans_the_paper_s_half_circle_and_beyond(tmp_path):
    _, lay, _ = viewer(tmp_path, "--frames", "2", name="layout")
    x, y, w, h = lay["ui"]["Current:alpha_c (deg)"]
    # dragged past either end of the slider: the whole circle
    _, right, _ = viewer(tmp_path, "--current", "0.2,0,0", "--frames", "4",
                         script=[f"1 drag {x + w // 2} {y + h // 2} {x + w + 30} {y + h // 2}"],
                         name="right")
    assert right["current"]["target"] == pytest.approx([0.2, 180, 0])
    assert right["current"]["source"] == "panel"
    _, left, _ = viewer(tmp_path, "--current", "0.2,0,0", "--frames", "4",
                        script=[f"1 drag {x + w // 2} {y + h // 2} {x - 30} {y + h // 2}"],
                        name="left")
    assert left["current"]["target"] == pytest.approx([0.2, -180, 0])


@needs_display
@pytest.mark.parametrize("glider", ["slocum_paper", "seaglider"])
def test_the_readme_keyboard_recipe_dives_every_glider_alike(tmp_path, glider):
    log = tmp_path / "flight.csv"
    viewer(tmp_path, "--frames", "300", "--steps-per-frame", "100", "--log", str(log),
           script=DIVE_KEYS + CLIMB_KEYS, model=glider)
    rows = read_log(log)
    dive = [r for r in rows if 60 <= r["t"] <= 140]
    # a glide between 15 and 40 deg nose down (the Seaglider dived at -57 deg with the
    # Slocum's 2 % of the mass range a press)
    assert all(-40 < r["pitch_deg"] < -15 for r in dive), [r["pitch_deg"] for r in dive[::20]]
    assert dive[-1]["depth"] > dive[0]["depth"] + 5
    climb = [r for r in rows if 230 <= r["t"]]
    assert all(15 < r["pitch_deg"] < 40 for r in climb)
