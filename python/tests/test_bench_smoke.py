"""The benchmark tools run and report consistent results (no timing is asserted here)."""
import json
import os
import subprocess
import sys

import pytest

import glidersim

BIN = glidersim.repo_path("build", "bin")


def test_benchmarks_produce_a_report(tmp_path):
    step = subprocess.run([f"{BIN}/glider-step-bench", "--benchmark_min_time=0.01",
                           "--benchmark_repetitions=2", "--benchmark_report_aggregates_only=true",
                           "--benchmark_format=json"], capture_output=True, text=True, check=True)
    (tmp_path / "step.json").write_text(step.stdout)
    mission = subprocess.run([f"{BIN}/glider-mission-bench", "4", "0.02"], capture_output=True,
                             text=True, check=True)
    m = json.loads(mission.stdout)
    (tmp_path / "mission.json").write_text(mission.stdout)
    roll = subprocess.run([sys.executable, glidersim.repo_path("bench", "rollout_bench.py"), "4"],
                          capture_output=True, text=True, check=True)
    r = json.loads(roll.stdout)
    (tmp_path / "rollout.json").write_text(roll.stdout)

    # accuracy: fine steps are stable and accurate, and some coarse step is not
    assert m["accuracy"][0]["stable"] and m["accuracy"][0]["steady_glide_rel_error"] < 1e-6
    assert 0.05 <= m["best_dt"] < 0.5
    assert any(a["steady_glide_rel_error"] > 0.005 for a in m["accuracy"])
    # parallel runs reproduce the serial ones exactly, in C++ and through mujoco.rollout
    assert all(s["same_results"] for s in m["monte_carlo"]["scaling"])
    assert all(s["same_results"] and s["all_finite"] for s in r["scaling"])
    assert m["memory"]["arena_bytes"] == 256 * 1024

    io = subprocess.run([f"{BIN}/glider-io-bench", "0.5"], capture_output=True, text=True,
                        check=True)
    i = json.loads(io.stdout)
    (tmp_path / "io.json").write_text(io.stdout)
    assert i["connected"] and i["replies"] > 0 and i["loop_hz"] > 0

    out = tmp_path / "benchmarks.md"
    subprocess.run([sys.executable, glidersim.repo_path("bench", "report.py"),
                    str(tmp_path / "step.json"), str(tmp_path / "mission.json"),
                    str(tmp_path / "rollout.json"), str(out), str(tmp_path / "io.json")],
                   check=True, capture_output=True)
    text = out.read_text()
    for heading in ("## Cost of one step", "## Accuracy against timestep", "## Real-time factor",
                    "## Many runs in parallel", "## Memory per simulated glider", "Plugin overhead",
                    "## Pilot input: the Falcon driver's I/O loop"):
        assert heading in text


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs an X display (xvfb-run)")
def test_viewer_frame_rate_benchmark_runs(tmp_path):
    r = subprocess.run([sys.executable, glidersim.repo_path("bench", "viewer_bench.py"), "3"],
                       capture_output=True, text=True, check=True, timeout=300)
    v = json.loads(r.stdout)
    assert [row["view"] for row in v["views"]] == ["all", "iso", "top", "xz", "xy"]
    assert all(row["fps"] > 0 and row["startup_s"] > 0 for row in v["views"])
    (tmp_path / "viewer.json").write_text(r.stdout)
    out = tmp_path / "pilot.md"
    subprocess.run([sys.executable, "-c",
                    "import sys, json; sys.path.insert(0, sys.argv[1]); import report; "
                    "print('\\n'.join(report.pilot_sections(None, sys.argv[2])))",
                    glidersim.repo_path("bench"), str(tmp_path / "viewer.json")],
                   check=True, stdout=open(out, "w"))
    assert "## The pilot viewer's frame rate" in out.read_text()
