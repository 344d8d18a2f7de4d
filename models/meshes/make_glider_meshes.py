#!/usr/bin/env python3
"""Builds the gliders' visual meshes and writes them inline into their MJCF files.

Each shape is made from a handful of named dimensions (the tables below; their sources are in
each model's README, "Shape"): a hull of revolution from a radius profile, swept wings with a
symmetric section, fins, and antenna masts. Every part is a closed triangle mesh whose faces
wind counter-clockwise seen from outside, in the frame of the body that carries it (the hull's
FLU frame about the centre of buoyancy, or the rudder's hinge frame).

The meshes are written between two marker comments inside each model's <asset>, with vertices
rounded to 0.1 mm, so a model is one self-contained file: it loads from any scene that includes
it, from a string, and from the installed package. The output depends only on the tables here,
so running this again gives the same bytes; `--check` exits 1 if a model's meshes differ from
what this script makes (python/tests/test_glider_meshes.py runs it).

    python models/meshes/make_glider_meshes.py          # rewrite the models' mesh blocks
    python models/meshes/make_glider_meshes.py --check  # 0 if every block is up to date
"""
import argparse
import math
import os
import sys

import numpy as np

MODELS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = "<!-- BEGIN meshes made by models/meshes/make_glider_meshes.py ({shape}); do not edit -->"
END = "<!-- END meshes -->"
DECIMALS = 4  # 0.1 mm

# ---------------------------------------------------------------------------------------------
# the shapes: every length in metres, every angle in degrees; x forward, y left, z up
# ---------------------------------------------------------------------------------------------

SLOCUM = {
    # hull: 1.5 m long, 0.213 m across, centred on the CB like the plugin's hull cylinder
    "hull_length": 1.5,
    "hull_diameter": 0.213,
    "hull_nose_x": 0.75,
    "nose_length": 0.17,            # elliptical nose cap
    "tail_cone_length": 0.36,       # aft cone, tapering to the aft end
    "tail_end_diameter": 0.10,
    # wings: the two exposed panels span sqrt(7 S) = 0.837 m (S = 0.1 m^2, aspect ratio 7),
    # so tip to tip is that plus the hull's width; leading edge swept 43 deg
    "wing_area": 0.1,
    "wing_panels_span": 0.8367,
    "wing_taper": 0.7,              # tip chord / root chord
    "wing_sweep": 43.0,
    "wing_thickness": 0.06,         # of the chord
    "wing_centroid_x": -0.18,       # the plugin's wing_position
    # rudder fin (in the rudder body, whose origin is the hinge at [-0.72, 0, 0.13]):
    # 0.015 m^2 at aspect ratio 1.5, so 0.15 m tall with a 0.1 m mean chord
    "fin_area": 0.015,
    "fin_aspect": 1.5,
    "fin_taper": 0.6,
    "fin_sweep": 35.0,
    "fin_thickness": 0.10,
    "fin_hinge_chord": 0.3,         # the hinge line at 30 % of the mean chord
    "fin_root_z": -0.075,           # the hull surface under the hinge, in the rudder frame
    # the antenna mast rising aft from the fin's tip to 0.42 m above the hull axis
    "mast_top": (-0.23, 0.0, 0.29),
    "mast_diameter": 0.024,
}

SEAGLIDER = {
    # fibreglass fairing: 1.8 m long, 0.3 m at its widest, 60 % of the way aft
    "hull_length": 1.8,
    "hull_diameter": 0.30,
    "hull_nose_x": 0.9,
    "max_diameter_at": 0.6,
    "nose_exponent": 2.4,           # of the superellipse from the nose to the widest station
    # wings: 1.0 m tip to tip, 0.1 m^2 (the plugin's wing_span and wing_area), swept 28.6 deg
    # (the contact wings' 0.5 rad), their area centred on the plugin's wing_position
    "wing_area": 0.1,
    "wing_tip_to_tip": 1.0,
    "wing_taper": 0.5,
    "wing_sweep": 28.6,
    "wing_thickness": 0.06,
    "wing_centroid_x": -0.10,
    # fixed vertical stabilizer above and below the tail
    "fin_height": 0.09,
    "fin_root_chord": 0.16,
    "fin_taper": 0.5,
    "fin_sweep": 40.0,
    "fin_thickness": 0.08,
    "fin_root_le_x": -0.62,
    # the antenna mast trailing from the tail: 1.0 m long, rising 10 deg
    "mast_length": 1.0,
    "mast_rise": 10.0,
    "mast_diameter": 0.024,
}

SEAWING = {
    # hull: the plugin's hull cylinder (1.82 m with its caps, 0.11 m radius), centred on the CB
    "hull_length": 1.82,
    "hull_diameter": 0.22,
    "hull_nose_x": 0.91,
    "nose_length": 0.22,
    "tail_cone_length": 0.40,
    "tail_end_diameter": 0.08,
    # wings: 1.2 m tip to tip and 0.1 m^2 (the plugin's wing_span and wing_area), swept
    # 17 deg (the former visual wings' 0.3 rad), centred on the plugin's wing_position
    "wing_area": 0.1,
    "wing_tip_to_tip": 1.2,
    "wing_taper": 0.6,
    "wing_sweep": 17.2,
    "wing_thickness": 0.06,
    "wing_centroid_x": -0.05,
    # fixed tail fin on top of the tail cone
    "fin_height": 0.14,
    "fin_root_chord": 0.20,
    "fin_taper": 0.5,
    "fin_sweep": 40.0,
    "fin_thickness": 0.08,
    "fin_root_le_x": -0.64,
    # the antenna rod straight aft from the tail, 0.5 m
    "mast_length": 0.5,
    "mast_rise": 0.0,
    "mast_diameter": 0.024,
}

AROUND = 32  # vertices per hull ring (a multiple of 4, so the rings reach the full width)

# ---------------------------------------------------------------------------------------------
# meshes: (vertices n x 3, faces m x 3), faces counter-clockwise seen from outside
# ---------------------------------------------------------------------------------------------


def merge(*parts):
    """One mesh of several closed parts."""
    verts, faces, offset = [], [], 0
    for v, f in parts:
        verts.append(v)
        faces.append(f + offset)
        offset += len(v)
    return np.vstack(verts), np.vstack(faces)


def revolve(xs, rs, around=AROUND):
    """A body of revolution about the x axis through the stations xs (nose first, decreasing)
    with radii rs. An end of radius 0 is a pole; an end with a radius gets a flat cap."""
    verts, rings = [], []
    ends = []
    for x, r in zip(xs, rs):
        if r == 0.0:
            rings.append([len(verts)])
            verts.append((x, 0.0, 0.0))
            continue
        ring = []
        for j in range(around):
            phi = 2.0 * math.pi * j / around
            ring.append(len(verts))
            verts.append((x, r * math.cos(phi), r * math.sin(phi)))
        rings.append(ring)
    # flat caps: a centre vertex at each end that has a radius
    for k in (0, len(rings) - 1):
        if len(rings[k]) > 1:
            ends.append((k, len(verts)))
            verts.append((xs[k], 0.0, 0.0))
    faces = []
    for a, b in zip(rings[:-1], rings[1:]):  # a is forward of b
        if len(a) == 1:
            for j in range(around):
                faces.append((a[0], b[j], b[(j + 1) % around]))
        elif len(b) == 1:
            for j in range(around):
                faces.append((a[(j + 1) % around], a[j], b[0]))
        else:
            for j in range(around):
                k = (j + 1) % around
                faces.append((a[j], b[j], b[k]))
                faces.append((a[j], b[k], a[k]))
    for k, c in ends:
        ring = rings[k]
        for j in range(around):
            n = (j + 1) % around
            faces.append((c, ring[j], ring[n]) if k == 0 else (c, ring[n], ring[j]))
    return outward(np.array(verts, float), np.array(faces, int))


def section(chord, thickness):
    """A symmetric section (NACA 4-digit thickness, closed trailing edge) as a convex loop in
    (chordwise s from the leading edge, normal t): leading edge, upper side, trailing edge,
    lower side."""
    stations = [0.04, 0.12, 0.25, 0.4, 0.55, 0.7, 0.85]
    half = []
    for s in stations:
        h = 5.0 * thickness * (0.2969 * math.sqrt(s) - 0.126 * s - 0.3516 * s ** 2
                               + 0.2843 * s ** 3 - 0.1036 * s ** 4)
        half.append((s * chord, h * chord))
    loop = [(0.0, 0.0)] + half + [(chord, 0.0)] + [(s, -h) for s, h in reversed(half)]
    return loop


def loft(sections):
    """A closed solid through the same-size loops `sections` (each a list of 3-D points, the
    end loops convex), capped at both ends and wound outward."""
    n = len(sections[0])
    verts = [p for sec in sections for p in sec]
    faces = []
    for i in range(len(sections) - 1):
        a, b = i * n, (i + 1) * n
        for j in range(n):
            k = (j + 1) % n
            faces.append((a + j, a + k, b + k))
            faces.append((a + j, b + k, b + j))
    last = (len(sections) - 1) * n
    for j in range(1, n - 1):  # fans over the convex end loops
        faces.append((0, j + 1, j))
        faces.append((last, last + j, last + j + 1))
    return outward(np.array(verts, float), np.array(faces, int))


def signed_volume(verts, faces):
    """Volume enclosed by a closed mesh: positive when its faces wind outward."""
    a, b, c = verts[faces[:, 0]], verts[faces[:, 1]], verts[faces[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6.0)


def outward(verts, faces):
    """The same mesh wound outward (consistently wound meshes only)."""
    return (verts, faces) if signed_volume(verts, faces) > 0 else (verts, faces[:, ::-1].copy())


def surface(span_axis, sections_at):
    """A lifting surface through (station along span_axis, leading-edge x, chord, thickness,
    normal offset) tuples: span_axis 'y' for a wing (thickness along z), 'z' for a fin
    (thickness along y)."""
    loops = []
    for station, le_x, chord, thick, offset in sections_at:
        loop = []
        for s, t in section(chord, thick):
            if span_axis == "y":
                loop.append((le_x - s, station, offset + t))
            else:
                loop.append((le_x - s, offset + t, station))
        loops.append(loop)
    return loft(loops)


def trapezoid_centroid_x(le_root, c_root, c_tip, span, sweep_deg):
    """Chordwise centroid of a trapezoid panel's area (leading edge at le_root, swept aft)."""
    tip_le = le_root - span * math.tan(math.radians(sweep_deg))
    poly = [(le_root, 0.0), (tip_le, span), (tip_le - c_tip, span), (le_root - c_root, 0.0)]
    area = cx = 0.0
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        cross = x0 * y1 - x1 * y0
        area += cross
        cx += (x0 + x1) * cross
    return cx / (3.0 * area)


def wings(root_y, panel_span, area, taper, sweep_deg, thickness, centroid_x):
    """Both wings: the root at the hull surface (y = root_y), a stub continuing inside the hull
    to 0.6 root_y, the two exposed panels of `area` together, their area centred at
    centroid_x."""
    c_root = area / panel_span * 2.0 / (1.0 + taper)
    c_tip = taper * c_root
    offset = trapezoid_centroid_x(0.0, c_root, c_tip, panel_span, sweep_deg)
    le_root = centroid_x - offset
    le_tip = le_root - panel_span * math.tan(math.radians(sweep_deg))
    parts = []
    for side in (1.0, -1.0):
        parts.append(surface("y", [
            (side * 0.6 * root_y, le_root, c_root, thickness, 0.0),
            (side * root_y, le_root, c_root, thickness, 0.0),
            (side * (root_y + panel_span), le_tip, c_tip, thickness, 0.0),
        ]))
    return merge(*parts)


def fin(root_z, height, le_root, c_root, taper, sweep_deg, thickness, buried=0.02):
    """A vertical fin from root_z up (height > 0) or down (height < 0), its root continuing
    `buried` into the hull."""
    up = 1.0 if height > 0 else -1.0
    c_tip = taper * c_root
    le_tip = le_root - abs(height) * math.tan(math.radians(sweep_deg))
    return surface("z", [
        (root_z - up * buried, le_root, c_root, thickness, 0.0),
        (root_z, le_root, c_root, thickness, 0.0),
        (root_z + height, le_tip, c_tip, thickness, 0.0),
    ])


def rod(p0, p1, diameter, around=8):
    """A straight rod (a prism of `around` sides) from p0 to p1, capped flat."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = (p1 - p0) / np.linalg.norm(p1 - p0)
    helper = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    r = diameter / 2.0
    loops = []
    for p in (p0, p1):
        loops.append([tuple(p + r * (math.cos(2 * math.pi * j / around) * u
                                     + math.sin(2 * math.pi * j / around) * w))
                      for j in range(around)])
    return loft(loops)


# ---------------------------------------------------------------------------------------------
# the three shapes
# ---------------------------------------------------------------------------------------------


def cylinder_hull(d):
    """Elliptical nose, cylinder, and a tail cone (a half-cosine taper) ending in a flat aft
    face: the Slocum's and the Seawing's hull."""
    R = d["hull_diameter"] / 2.0
    nose, tail = d["hull_nose_x"], d["hull_nose_x"] - d["hull_length"]
    a, cone, r_end = d["nose_length"], d["tail_cone_length"], d["tail_end_diameter"] / 2.0
    xs, rs = [nose], [0.0]
    for k in range(1, 9):  # the nose ellipse, denser towards the tip
        theta = math.pi / 2 * k / 8
        xs.append(nose - a * (1.0 - math.cos(theta)))
        rs.append(R * math.sin(theta))
    start = tail + cone
    for k in range(0, 9):  # the tail cone
        t = k / 8
        xs.append(start - cone * t)
        rs.append(r_end + (R - r_end) * 0.5 * (1.0 + math.cos(math.pi * t)))
    return revolve(xs, rs)


def teardrop_hull(d):
    """The Seaglider's fairing: superelliptical growth from the nose to the widest station, then a
    smooth taper to a pointed tail."""
    R = d["hull_diameter"] / 2.0
    L, nose = d["hull_length"], d["hull_nose_x"]
    m = d["max_diameter_at"]
    xs, rs = [nose], [0.0]
    n = d["nose_exponent"]
    for k in range(1, 13):  # forward: a long superellipse, denser at the nose
        theta = math.pi / 2 * k / 12
        s = m * (1.0 - math.cos(theta) ** (2.0 / n))
        xs.append(nose - s * L)
        rs.append(R * math.sin(theta) ** (2.0 / n))
    for k in range(1, 12):  # aft: r = R (1 - t^2)^1.3, leaving the tail at a point
        t = k / 12
        xs.append(nose - (m + (1.0 - m) * t) * L)
        rs.append(R * (1.0 - t * t) ** 1.3)
    xs.append(nose - L)
    rs.append(0.0)
    return revolve(xs, rs)


def hull_radius_at(verts, x):
    """The hull's radius at station x (its rings, interpolated)."""
    xs = np.unique(verts[:, 0])
    r = np.array([np.max(np.hypot(verts[verts[:, 0] == v, 1], verts[verts[:, 0] == v, 2]))
                  for v in xs])
    return float(np.interp(x, xs, r))


def slocum():
    d = SLOCUM
    hull = cylinder_hull(d)
    R = d["hull_diameter"] / 2.0
    wing = wings(R, d["wing_panels_span"] / 2.0, d["wing_area"] / 2.0, d["wing_taper"],
                 d["wing_sweep"], d["wing_thickness"], d["wing_centroid_x"])
    height = math.sqrt(d["fin_aspect"] * d["fin_area"])
    c_mean = d["fin_area"] / height
    c_root = 2.0 * c_mean / (1.0 + d["fin_taper"])
    le_root = d["fin_hinge_chord"] * c_mean + 0.5 * height * math.tan(math.radians(d["fin_sweep"]))
    rudder_fin = fin(d["fin_root_z"], height, le_root, c_root, d["fin_taper"], d["fin_sweep"],
                     d["fin_thickness"])
    tip_le = le_root - height * math.tan(math.radians(d["fin_sweep"]))
    tip_c = d["fin_taper"] * c_root
    mast_foot = (tip_le - 0.5 * tip_c, 0.0, d["fin_root_z"] + height - 0.01)
    mast = rod(mast_foot, d["mast_top"], d["mast_diameter"])
    return {"hull": hull, "wings": wing, "rudder": merge(rudder_fin, mast)}


def winged_tail(d, hull, fins):
    """Wings, tail fins and the aft antenna of the Seaglider and the Seawing."""
    # the wing root meets the hull at the wing's mid-root chord station
    root_y = hull_radius_at(hull[0], d["wing_centroid_x"])
    panel = d["wing_tip_to_tip"] / 2.0 - root_y
    wing = wings(root_y, panel, d["wing_area"] / 2.0, d["wing_taper"], d["wing_sweep"],
                 d["wing_thickness"], d["wing_centroid_x"])
    parts = []
    for height in fins:
        x_mid = d["fin_root_le_x"] - 0.5 * d["fin_root_chord"]
        root = hull_radius_at(hull[0], x_mid) - 0.01
        parts.append(fin(math.copysign(root, height), height, d["fin_root_le_x"],
                         d["fin_root_chord"], d["fin_taper"], d["fin_sweep"], d["fin_thickness"]))
    tail_x = d["hull_nose_x"] - d["hull_length"]
    rise = math.radians(d["mast_rise"])
    foot = (tail_x + 0.08, 0.0, 0.0)
    top = (foot[0] - d["mast_length"] * math.cos(rise), 0.0, d["mast_length"] * math.sin(rise))
    parts.append(rod(foot, top, d["mast_diameter"]))
    return {"hull": hull, "wings": wing, "tail": merge(*parts)}


def seaglider():
    hull = teardrop_hull(SEAGLIDER)
    return winged_tail(SEAGLIDER, hull, (SEAGLIDER["fin_height"], -SEAGLIDER["fin_height"]))


def seawing():
    hull = cylinder_hull(SEAWING)
    return winged_tail(SEAWING, hull, (SEAWING["fin_height"],))


SHAPES = {"slocum": slocum, "seaglider": seaglider, "seawing": seawing}
# which models carry which shape
FILES = {
    "slocum_paper/slocum_paper.xml": "slocum",
    "slocum_calibrated/slocum_calibrated.xml": "slocum",
    "template/glider_template.xml": "slocum",
    "seaglider/seaglider.xml": "seaglider",
    "seawing/seawing.xml": "seawing",
}

# ---------------------------------------------------------------------------------------------
# MJCF text
# ---------------------------------------------------------------------------------------------


def rounded(shape):
    """The shape's meshes as written: vertices rounded to 0.1 mm."""
    return {name: (np.round(v, DECIMALS) + 0.0, f) for name, (v, f) in SHAPES[shape]().items()}


def number(x):
    text = f"{x:.{DECIMALS}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def wrap(items, per_line, indent):
    lines = [" ".join(items[i:i + per_line]) for i in range(0, len(items), per_line)]
    return ("\n" + indent).join(lines)


def mesh_block(shape, indent="    "):
    """The <mesh> elements of a shape, between the markers."""
    out = [indent + BEGIN.format(shape=shape)]
    inner = indent + "      "
    for name, (v, f) in rounded(shape).items():
        vert = [" ".join(number(c) for c in p) for p in v]
        face = [" ".join(str(int(i)) for i in t) for t in f]
        out.append(f'{indent}<mesh name="{shape}_{name}"\n'
                   f'{inner}vertex="{wrap(vert, 6, inner + "        ")}"\n'
                   f'{inner}face="{wrap(face, 12, inner + "      ")}"/>')
    out.append(indent + END)
    return "\n".join(out)


def splice(text, shape):
    """`text` with its mesh block replaced by the generated one; None if it has no block."""
    head = BEGIN.format(shape=shape)
    a = text.find(head)
    if a < 0:
        return None
    line_start = text.rfind("\n", 0, a) + 1
    indent = text[line_start:a]
    b = text.find(END, a)
    if b < 0:
        return None
    return text[:line_start] + mesh_block(shape, indent) + text[b + len(END):]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="change nothing; exit 1 if a model's meshes are not what this makes")
    args = parser.parse_args(argv)
    stale = 0
    for rel, shape in FILES.items():
        path = os.path.join(MODELS, rel)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        new = splice(text, shape)
        if new is None:
            print(f"{rel}: no mesh block (the marker '{BEGIN.format(shape=shape)}' and "
                  f"'{END}' inside <asset>)", file=sys.stderr)
            stale += 1
            continue
        if new != text:
            if args.check:
                print(f"{rel}: its meshes differ from what {os.path.basename(__file__)} makes; "
                      "run it to rewrite them", file=sys.stderr)
                stale += 1
            else:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(new)
                print(f"{rel}: meshes written")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
