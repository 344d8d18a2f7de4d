"""The ocean on screen, in the real viewer under Xvfb: the water's colour by depth, the seabed,
the glider symbol at plan scales, the current arrows, the axes' labels and the xz plane's
orientation, checked by pixels and the layout JSON (glider_px, axes, current_arrows_px)."""
import re

import numpy as np
import pytest

from test_viewer import CYCLE, crop, needs_display, viewer

pytestmark = needs_display


def _at(img, xy, r=0):
    x, y = int(round(xy[0])), int(round(xy[1]))
    return img[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1].reshape(-1, 3)


def test_the_water_darkens_with_depth(tmp_path):
    looks = {}
    for depth in (5, 150):
        img, lay, _ = viewer(tmp_path, "--view", "iso", "--depth0", str(depth), "--frames", "2",
                             "--map", "none", name=f"d{depth}")
        x, y, w, h = lay["views"]["iso"]
        # the background beside the glider: a corner of the view, away from the hull
        looks[depth] = crop(img, [x + 10, y + 40, 60, 60]).reshape(-1, 3).mean(axis=0)
    shallow, deep = looks[5], looks[150]
    assert shallow.sum() > deep.sum() + 0.3, (shallow, deep)
    assert shallow[1] > deep[1] + 0.15  # blue-green near the surface
    assert deep[2] > deep[0]            # dark blue below


def test_the_seabed_is_drawn(tmp_path):
    img, lay, _ = viewer(tmp_path, "--depth0", "25", "--frames", "2", "--map", "none",
                         model="slocum_paper_seafloor_flat")
    # the xz view: sand below the seabed (30 m), water above it
    gx, gy = lay["glider_px"]["xz"]
    x, y, w, h = lay["views"]["xz"]
    metres_per_px = 120.0 / h
    sand = _at(img, (gx + 60, gy + 20 / metres_per_px), 3).mean(axis=0)
    water = _at(img, (gx + 60, gy - 10 / metres_per_px), 3).mean(axis=0)
    assert sand[0] > sand[2] + 0.1, sand
    assert water[2] > water[0], water
    # the isometric view looks down at it: browner than open water at the same depth
    iso = crop(img, lay["views"]["iso"])
    open_img, open_lay, _ = viewer(tmp_path, "--depth0", "25", "--frames", "2", "--map", "none",
                                   name="open")
    open_iso = crop(open_img, open_lay["views"]["iso"])
    lower = slice(iso.shape[0] * 3 // 4, iso.shape[0] - 40)
    assert (iso[lower, :, 0] - iso[lower, :, 2]).mean() > \
        (open_iso[lower, :, 0] - open_iso[lower, :, 2]).mean() + 0.1


def _magenta(px):
    return (px[:, 0] > 0.7) & (px[:, 1] < 0.45) & (px[:, 2] > 0.55)


def test_the_glider_symbol_shows_at_plan_scales(tmp_path):
    # the xz view spans 120 m, the xy view 400 m: the hull is a few pixels there
    img, lay, _ = viewer(tmp_path, "--frames", "2", "--map", "none")
    for view in ("xz", "xy", "top"):
        near = _at(img, lay["glider_px"][view], 25)
        assert _magenta(near).sum() > 20, view
        x, y, w, h = lay["views"][view]
        far = crop(img, [x, y, w // 4, h // 4]).reshape(-1, 3)
        assert _magenta(far).sum() == 0, view


def test_current_arrows_follow_the_current(tmp_path):
    found = {}
    for name, current in (("north", "0.3,0,0"), ("east", "0.3,0,90")):
        img, lay, _ = viewer(tmp_path, "--current", current, "--frames", "2", "--map", "none",
                             name=name)
        arrows = np.array(lay["current_arrows_px"])
        assert len(arrows) == 25, name
        d = (arrows[:, 2:] - arrows[:, :2]).mean(axis=0)  # window pixels, y down
        found[name] = d
        # and in pixels: cyan along the arrows' middle thirds
        cyan = 0
        for x0, y0, x1, y1 in arrows[:8]:
            px = _at(img, ((2 * x0 + x1) / 3, (2 * y0 + y1) / 3), 1)
            cyan += ((px[:, 0] < 0.75) & (px[:, 1] > 0.8) & (px[:, 2] > 0.8)).sum()
        assert cyan > 8, name
    assert found["north"][1] < -10 and abs(found["north"][0]) < 2, found
    assert found["east"][0] > 10 and abs(found["east"][1]) < 2, found


def test_axes_are_labelled_in_round_distances_and_follow_the_zoom(tmp_path):
    label = re.compile(r"^-?\d+(\.\d+)? (m|km)$")
    img, lay, _ = viewer(tmp_path, "--frames", "2", "--map", "none")
    x, y, w, h = lay["views"]["xz"]
    ticks = lay["axes"]["xz"]
    assert len(ticks["vertical"]) >= 3
    for text, _ in ticks["horizontal"] + ticks["vertical"]:
        assert label.match(text), text
    # white text beside a label along the left edge
    text, ty = ticks["vertical"][len(ticks["vertical"]) // 2]
    strip = crop(img, [x + 8, ty - 8, 50, 16]).reshape(-1, 3)
    assert (strip.min(axis=1) > 0.8).sum() > 10, text
    assert set(lay["axes"]) == {"xz", "xy"}
    # zoomed out (the wheel over the xz view), the steps grow
    cx, cy = x + w // 2, y + h // 2
    _, zoomed, _ = viewer(tmp_path, "--frames", "4", "--map", "none", name="zoom",
                          script=[f"1 scroll {cx} {cy} -10"])
    def step(t):
        vals = [float(s.split()[0]) * (1000 if s.endswith("km") else 1) for s, _ in t]
        return vals[1] - vals[0]
    assert step(zoomed["axes"]["xz"]["vertical"]) > step(ticks["vertical"])


@pytest.mark.parametrize("plane,horizontal", [("along-track", True), ("north", True),
                                              ("east", False)])
def test_a_northbound_run_in_the_xz_plane(tmp_path, plane, horizontal):
    # 15 minutes of the paper's cycle heading north (the layout at the last frame)
    img, lay, _ = viewer(tmp_path, "--heading", "0", "--schedule", CYCLE, "--frames", "150",
                         "--steps-per-frame", "600", "--xz-plane", plane, "--map", "none",
                         name=plane, script=[])
    assert lay["xz_plane"] == plane
    if plane == "along-track":
        assert abs(lay["xz_right_deg"]) < 10  # the track's direction: north
    xz = crop(img, lay["views"]["xz"])
    track = np.argwhere((xz[:, :, 0] > 0.6) & (xz[:, :, 1] < 0.4) & (xz[:, :, 2] < 0.4))
    assert len(track) > 20
    spread_x, spread_y = np.ptp(track[:, 1]), np.ptp(track[:, 0])
    if horizontal:
        assert spread_x > 2 * spread_y, (spread_x, spread_y)
    else:
        assert spread_x < 0.5 * spread_y, (spread_x, spread_y)


def test_an_ocean_file_gives_the_arrows_and_a_bathymetry_the_contours(tmp_path):
    pytest.importorskip("netCDF4")
    from test_ocean import T0, write_bathymetry, write_current
    current, bathy = tmp_path / "cmems.nc", tmp_path / "gebco.nc"
    write_current(current, u=0.25, v=-0.1)
    write_bathymetry(bathy, depth_at_origin=60)
    img, lay, _ = viewer(tmp_path, "--ocean", f"{current},{bathy}", "--origin", "27,-90",
                         "--start", T0, "--frames", "2", "--map", "none")
    # the file's current, sampled at the arrows: east and a little south (window y is down)
    arrows = np.array(lay["current_arrows_px"])
    assert len(arrows) == 25
    d = (arrows[:, 2:] - arrows[:, :2]).mean(axis=0)
    assert d[1] / d[0] == pytest.approx(0.1 / 0.25, rel=0.05), d
    # the seabed slopes 1 m per 100 m to the north: contours every round interval, drawn
    assert lay["contour_step_m"] in (0.5, 1, 2, 5)
    assert lay["contour_segments"] > 0
    xy = crop(img, lay["views"]["xy"])
    # contours run east-west: whole rows of the line's colour, yellow to magenta (red high,
    # blue between the sand's and the symbol's)
    line = (xy[:, :, 0] > 0.9) & (xy[:, :, 2] > 0.3) & (np.abs(xy[:, :, 1] - xy[:, :, 2]) > 0.05)
    assert (line.mean(axis=1) > 0.5).sum() >= 1


def test_the_panel_chooses_the_xz_plane(tmp_path):
    from test_viewer import select_option
    _, lay, _ = viewer(tmp_path, "--frames", "2", "--map", "none", name="panel")
    assert lay["xz_plane"] == "along-track"  # the default
    drag = "1 drag {} {} {} {}".format(*select_option(lay["ui"]["Simulation:XZ plane"], 2))
    _, chosen, _ = viewer(tmp_path, "--frames", "4", "--map", "none", script=[drag],
                          name="chosen")
    assert chosen["xz_plane"] == "north"
    assert chosen["xz_right_deg"] == 0
