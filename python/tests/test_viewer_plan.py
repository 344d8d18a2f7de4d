"""glider-viewer's automatic mode under Xvfb: waypoints clicked on the top view's map become a
mission that flies to them, dragged, deleted and reordered; a plan saved in the mission format
reloads identically (in the viewer, and as --mission); the route, the believed track and the
fixes are drawn. Run under xvfb-run (scripts/run-tests.sh does)."""
import json
import os
import subprocess

import matplotlib.image as mpimg
import numpy as np
import pytest

import glidersim

BIN_DIR = os.environ.get("GLIDER_BIN_DIR", glidersim.repo_path("build", "bin"))
VIEWER = os.path.join(BIN_DIR, "glider-viewer")
needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"),
                                   reason="needs an X display (run under xvfb-run)")
pytestmark = needs_display


def run(tmp_path, name, script, *args, model="slocum_calibrated", frames=20):
    lines = list(script) + [f"{frames - 1} layout {tmp_path / (name + '.json')}"]
    (tmp_path / f"{name}.script").write_text("\n".join(lines) + "\n")
    cmd = [VIEWER, model, "--frames", str(frames), "--script", str(tmp_path / f"{name}.script"),
           "--screenshot", str(tmp_path / f"{name}.png"), *args]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    return json.loads((tmp_path / f"{name}.json").read_text())


def centre(rect):
    x, y, w, h = rect
    return x + w // 2, y + h // 2


@pytest.fixture(scope="module")
def panel(tmp_path_factory):
    """where the Plan section's items are once its title is clicked open"""
    tmp = tmp_path_factory.mktemp("panel")
    first = run(tmp, "closed", [], frames=2)
    title = centre(first["ui"]["section:Plan"])
    opened = run(tmp, "open", [f"1 click {title[0]} {title[1]}"], frames=4)
    ui = opened["ui"]
    radio = ui["Plan:radio:1"]  # Off | Waypoint on its first row, Start under them
    return {"title": title, "waypoint": (radio[0] + 3 * radio[2] // 4, radio[1] + radio[3] // 4),
            "start": (radio[0] + radio[2] // 4, radio[1] + 3 * radio[3] // 4),
            **{k.split(":", 1)[1]: centre(v) for k, v in ui.items() if k.startswith("Plan:")}}


def planning(panel, clicks):
    """the script: open the Plan section, clicks put waypoints, frames apart"""
    s = [f"1 click {panel['title'][0]} {panel['title'][1]}",
         f"3 click {panel['waypoint'][0]} {panel['waypoint'][1]}"]
    for i, (x, y) in enumerate(clicks):
        s.append(f"{6 + i} click {x} {y}")
    return s


def test_clicked_waypoints_become_a_mission_that_flies_to_them(tmp_path, panel):
    clicks = [(690, 330), (800, 300), (760, 450)]
    script = planning(panel, clicks) + [f"12 layout {tmp_path / 'planned.json'}",
                                        f"13 screenshot {tmp_path / 'planned.png'}",
                                        f"14 click {panel['Fly plan'][0]} {panel['Fly plan'][1]}"]
    lay = run(tmp_path, "flown", script, "--steps-per-frame", "200", "--dt", "0.25", frames=520)
    planned = json.loads((tmp_path / "planned.json").read_text())
    # the plan holds the clicks where they were clicked, in order
    assert planned["plan"]["click"] == "waypoint"
    assert planned["views"].keys() == {"top"}  # planning shows the map alone
    np.testing.assert_allclose(planned["plan"]["waypoint_pixels"], clicks, atol=1)
    # the route is drawn white between the clicks
    img = mpimg.imread(tmp_path / "planned.png")[:, :, :3]
    (x0, y0), (x1, y1) = clicks[0], clicks[1]
    mid = img[(y0 + y1) // 2 - 3:(y0 + y1) // 2 + 4, (x0 + x1) // 2 - 3:(x0 + x1) // 2 + 4]
    assert (mid.min(axis=2) > 0.9).any(), "no white route between waypoints 0 and 1"
    # flown: in the glider's sea-surface scene, by the flight software, to every waypoint
    assert lay["model"].endswith("slocum_calibrated_surface.xml")
    assert lay["waypoints"] == 3
    assert lay["plan"]["waypoints"] == planned["plan"]["waypoints"]
    assert lay["plan"]["waypoints_reached"] == 3, lay["who_flies"]
    assert lay["who_flies"] == "MISSION complete"
    assert lay["plan"]["fixes"] >= 1 and lay["plan"]["belief_points"] > 100


def test_waypoints_drag_delete_and_reorder(tmp_path, panel):
    script = planning(panel, [(690, 330), (800, 300), (760, 450)]) + [
        "10 drag 800 300 850 250",   # waypoint 1 moves
        "11 click 690 330",          # waypoint 0 chosen ...
        "12 key DELETE",             # ... and gone
        "13 click 700 600",          # a new last one ...
        "14 key LEFT_BRACKET",       # ... one place earlier
    ]
    lay = run(tmp_path, "edit", script, frames=18)
    np.testing.assert_allclose(lay["plan"]["waypoint_pixels"], [(850, 250), (700, 600), (760, 450)],
                               atol=1)
    assert lay["plan"]["selected"] == 1


def test_a_saved_plan_reloads_identically(tmp_path, panel):
    plan = tmp_path / "my plan.toml"
    script = planning(panel, [(690, 330), (800, 300)]) + [
        f"9 click {panel['start'][0]} {panel['start'][1]}",
        "10 click 640 420",  # the start
        f"11 click {panel['Save plan'][0]} {panel['Save plan'][1]}",
        f"12 layout {tmp_path / 'saved.json'}",
        f"13 click {panel['Clear waypoints'][0]} {panel['Clear waypoints'][1]}",
        f"14 layout {tmp_path / 'cleared.json'}",
        f"15 click {panel['Load plan'][0]} {panel['Load plan'][1]}",
    ]
    lay = run(tmp_path, "reload", script, "--plan", str(plan), frames=20)
    saved = json.loads((tmp_path / "saved.json").read_text())["plan"]
    assert json.loads((tmp_path / "cleared.json").read_text())["plan"]["waypoints"] == []
    for key in ("start", "waypoints", "dive_depth_m", "climb_depth_m", "surface_every_h",
                "current_correction", "capture_radius_m"):
        assert lay["plan"][key] == saved[key], key
    assert saved["start"] != [25, -95]
    text = plan.read_text()
    assert text.startswith("# a mission planned in glider-viewer")
    # the file is a mission: the viewer flies it as --mission, with the same plan
    again = run(tmp_path, "again", [], "--mission", str(plan), model="slocum_calibrated_surface",
                frames=3)
    assert again["waypoints"] == 2
    assert again["plan"]["waypoints"] == saved["waypoints"]
    assert again["plan"]["start"] == saved["start"]


def test_a_bad_plan_file_is_named_in_the_error_box(tmp_path, panel):
    bad = tmp_path / "bad.toml"
    bad.write_text("[mission]\nnonsense = 1\n")
    script = [f"1 click {panel['title'][0]} {panel['title'][1]}",
              f"3 click {panel['Load plan'][0]} {panel['Load plan'][1]}"]
    lay = run(tmp_path, "bad", script, "--plan", str(bad), frames=6)
    assert lay["error"] == "shown"
    assert lay["plan"]["waypoints"] == []
