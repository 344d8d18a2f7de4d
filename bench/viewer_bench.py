"""Frames per second of glider-viewer (software rendering under Xvfb on this machine), for all
four views and for each alone, printed as JSON. Needs a display: run-benchmarks.sh uses xvfb-run.
Usage: python bench/viewer_bench.py [FRAMES]   (default 120)"""
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VIEWER = os.path.join(ROOT, "build", "bin", "glider-viewer")
MODEL = os.path.join(ROOT, "models", "slocum_paper", "slocum_paper.xml")
CYCLE = os.path.join(ROOT, "missions", "paper_cycle.csv")


def wall(frames, view, shot):
    start = time.perf_counter()
    subprocess.run([VIEWER, MODEL, "--schedule", CYCLE, "--frames", str(frames),
                    "--steps-per-frame", "17", "--view", view, "--screenshot", shot],
                   check=True, capture_output=True)
    return time.perf_counter() - start


def main(frames):
    out = {"frames": frames, "views": []}
    with tempfile.TemporaryDirectory() as tmp:
        shot = os.path.join(tmp, "shot.png")
        for view in ("all", "iso", "top", "xz", "xy"):
            startup = wall(1, view, shot)  # loading, the map texture, the window
            total = wall(frames, view, shot)
            out["views"].append({"view": view, "startup_s": round(startup, 3),
                                 "fps": round((frames - 1) / max(total - startup, 1e-6), 1)})
    print(json.dumps(out))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 120)
