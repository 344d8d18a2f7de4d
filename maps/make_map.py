#!/usr/bin/env python3
"""Regenerates the default pilot-viewer map, gulf_of_mexico.png, and its sidecar gulf_of_mexico.map.

Data: the GSHHG shorelines that Debian ships for GMT (package gmt-gshhg-low, which holds the crude,
low and intermediate resolutions), read through GMT itself (package gmt):
  * `gmt grdlandmask` decides land or water at every pixel centre, with GMT's own handling of the
    binned polygons and their hierarchy (ocean, land, lake, island in a lake, pond);
  * `gmt coast -M -W` dumps the shorelines as line segments, which are drawn on top.
matplotlib composes the picture (fill, shorelines, a 2-degree graticule with labels) and Pillow
stores it as a palette PNG. The projection is plate carree: pixel columns are equal steps of
longitude and rows equal steps of latitude, the image edges are the extent in the sidecar.

Usage: python3 maps/make_map.py [--resolution i] [--out-dir maps]
Needs: gmt, gmt-gshhg-low (Debian), numpy, matplotlib, Pillow (the project venv has the last three).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402

# the map: west, east, south, north (degrees; west and south negative)
WEST, EAST, SOUTH, NORTH = -98, -80, 18, 31
PIXELS_PER_DEGREE = 120  # 30 arc seconds a pixel: 2160 x 1560 pixels, about 0.8-0.9 km each
GRATICULE_DEG = 2
# the default glider origin written to the sidecar (lat, lon): deep western Gulf, see README.md
ORIGIN = (25.0, -95.0)

SEA = (0x9c, 0xc3, 0xe6)    # water: ocean, lakes and ponds
LAND = (0xe8, 0xdc, 0xb5)   # land, islands in lakes
SHORE = (0x4d, 0x4d, 0x4d)
GRID = (0x6f, 0x87, 0x9c)
LABEL = (0x26, 0x26, 0x26)


# GMT writes a gmt.history file into its working folder: run it in a scratch one
SCRATCH = tempfile.mkdtemp(prefix="make_map_")


def run(cmd):
    try:
        return subprocess.run(cmd, check=True, capture_output=True, text=True,
                              cwd=SCRATCH).stdout
    except FileNotFoundError:
        sys.exit("make_map.py: `gmt` not found; apt-get install gmt gmt-gshhg-low")
    except subprocess.CalledProcessError as e:
        sys.exit("make_map.py: %s failed:\n%s" % (" ".join(cmd), e.stderr))


def gshhg_version(resolution, region):
    """version of the GSHHG files GMT reads, e.g. '2.3.7' (GMT reports it when verbose)"""
    proc = subprocess.run(["gmt", "coast", region, "-D" + resolution, "-M", "-W", "-Vl"],
                          capture_output=True, text=True, cwd=SCRATCH)
    m = re.search(r"GSHHG version (\S+)", proc.stderr)
    if not m:
        sys.exit("make_map.py: GMT did not report the GSHHG version:\n" + proc.stderr)
    return m.group(1)


def land_mask(resolution, region, width, height):
    """bool array [row 0 = north][col 0 = west], True on land, sampled at pixel centres"""
    with tempfile.TemporaryDirectory() as tmp:
        grid = os.path.join(tmp, "mask.nc")
        # -r: pixel registration (nodes at pixel centres); -N ocean/land/lake/island/pond
        run(["gmt", "grdlandmask", region, "-I%ds" % (3600 // PIXELS_PER_DEGREE), "-r",
             "-D" + resolution, "-N0/1/0/1/0", "-G" + grid])
        # rows from the top (north), columns from the left, as one byte each
        raw = os.path.join(tmp, "mask.u8")
        with open(raw, "wb") as f:
            f.write(subprocess.run(["gmt", "grd2xyz", grid, "-ZTLc"], check=True,
                                   capture_output=True, cwd=SCRATCH).stdout)
        mask = np.fromfile(raw, dtype=np.uint8)
    if mask.size != width * height:
        sys.exit("make_map.py: land mask has %d cells, expected %d x %d" % (mask.size, width, height))
    return mask.reshape(height, width) != 0


def shorelines(resolution, region):
    """list of (lon, lat) arrays, one a segment"""
    segments, cur = [], []
    for line in run(["gmt", "coast", region, "-D" + resolution, "-M", "-W"]).splitlines():
        if line.startswith(">"):
            if len(cur) > 1:
                segments.append(np.array(cur))
            cur = []
        elif line.strip():
            lon, lat = map(float, line.split()[:2])
            cur.append((lon, lat))
    if len(cur) > 1:
        segments.append(np.array(cur))
    return segments


def hemi(value, pos, neg):
    return "%d\u00b0%s" % (abs(value), pos if value > 0 else neg if value < 0 else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolution", default="i", choices=["c", "l", "i"],
                    help="GSHHG resolution (gmt-gshhg-low has c, l, i) [i]")
    ap.add_argument("--out-dir", default=os.path.dirname(os.path.abspath(__file__)))
    args = ap.parse_args()
    args.out_dir = os.path.abspath(args.out_dir)

    width = (EAST - WEST) * PIXELS_PER_DEGREE
    height = (NORTH - SOUTH) * PIXELS_PER_DEGREE
    region = "-R%d/%d/%d/%d" % (WEST, EAST, SOUTH, NORTH)
    land = land_mask(args.resolution, region, width, height)
    rgb = np.empty((height, width, 3), dtype=np.uint8)
    rgb[...] = SEA
    rgb[land] = LAND

    dpi = 100
    fig = plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    ax.imshow(rgb, extent=(WEST, EAST, SOUTH, NORTH), origin="upper", interpolation="nearest",
              aspect="auto")
    c = lambda t: tuple(v / 255 for v in t)  # noqa: E731
    for lon in range(WEST + GRATICULE_DEG, EAST, GRATICULE_DEG):
        ax.axvline(lon, color=c(GRID), lw=0.8, dashes=(6, 4))
        ax.text(lon + 0.05, SOUTH + 0.08, hemi(lon, "E", "W"), color=c(LABEL), fontsize=13)
    for lat in range(SOUTH + GRATICULE_DEG, NORTH, GRATICULE_DEG):
        ax.axhline(lat, color=c(GRID), lw=0.8, dashes=(6, 4))
        ax.text(WEST + 0.08, lat + 0.05, hemi(lat, "N", "S"), color=c(LABEL), fontsize=13)
    for seg in shorelines(args.resolution, region):
        ax.plot(seg[:, 0], seg[:, 1], color=c(SHORE), lw=0.9, solid_capstyle="round")
    ax.set_xlim(WEST, EAST)
    ax.set_ylim(SOUTH, NORTH)

    png = os.path.join(args.out_dir, "gulf_of_mexico.png")
    with tempfile.TemporaryDirectory() as tmp:
        full = os.path.join(tmp, "full.png")
        fig.savefig(full, dpi=dpi)
        img = Image.open(full).convert("RGB")
    if img.size != (width, height):
        sys.exit("make_map.py: rendered %s, expected %d x %d" % (img.size, width, height))
    # a palette keeps the file small; no dithering, so the flat land and sea colours stay exact
    img.quantize(colors=32, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        png, optimize=True)

    version = gshhg_version(args.resolution, region)
    res_name = {"c": "crude", "l": "low", "i": "intermediate"}[args.resolution]
    with open(os.path.join(args.out_dir, "gulf_of_mexico.map"), "w") as f:
        f.write("# georeference of gulf_of_mexico.png (format: maps/README.md); "
                "written by maps/make_map.py\n")
        f.write("image gulf_of_mexico.png\n")
        f.write("lon %g %g\n" % (WEST, EAST))
        f.write("lat %g %g\n" % (SOUTH, NORTH))
        f.write("source GSHHG %s %s resolution (LGPL-3.0), Wessel and Smith 1996, via GMT\n"
                % (version, res_name))
        f.write("origin %.4f %.4f\n" % ORIGIN)
    print("wrote %s (%d x %d, %d bytes) and gulf_of_mexico.map, GSHHG %s"
          % (png, width, height, os.path.getsize(png), version))


if __name__ == "__main__":
    try:
        main()
    finally:
        shutil.rmtree(SCRATCH, ignore_errors=True)
