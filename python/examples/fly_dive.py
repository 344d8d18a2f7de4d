"""Example: fly the paper's Slocum through one dive and climb from a script, then print a summary.

    python python/examples/fly_dive.py            # glidersim pip-installed
    .venv/bin/python python/examples/fly_dive.py  # in a checkout, after scripts/setup.sh
"""
import os
import sys

import mujoco

try:
    import glidersim
except ImportError:  # not installed: the package of the checkout this example is in
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import glidersim

model = glidersim.load_model("slocum_paper")  # a shipped glider, by name
data = mujoco.MjData(model)
flight = glidersim.Flight(model, data, glidersim.data_path("missions", "paper_cycle.csv"),
                          heading=0)
rows = flight.run(log_interval=5)
hold = rows[(rows["t"] >= 200) & (rows["t"] <= 250)]
print(f"max depth {rows['depth'].max():.1f} m, dive hold: pitch {hold['pitch_deg'].mean():.2f} "
      f"deg, speed {hold['speed'].mean():.3f} m/s, alpha {hold['alpha_deg'].mean():.2f} deg, "
      f"north at the end {rows['north'][-1]:.1f} m")
