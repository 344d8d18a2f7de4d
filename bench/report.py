"""Writes docs/benchmarks.md from the three benchmark outputs (JSON) and this machine's facts.

    python bench/report.py STEP.json MISSION.json ROLLOUT.json OUT.md
"""
import json
import os
import platform
import subprocess
import sys
from datetime import date

import mujoco


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    cxx = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.split("\n")[0]
    return (f"{cpu}, {os.cpu_count()} cores, {mem:.0f} GiB; {platform.system()} "
            f"{platform.release()}; {cxx}; MuJoCo {mujoco.__version__}; run on {date.today()}")


def step_medians(path):
    data = json.load(open(path))
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"].replace("BM_", "")] = b["real_time"]  # ns
    return out


def pilot_sections(io_json, viewer_json):
    """the Falcon loop and the viewer's frame rate, when their JSON files are given"""
    lines = []
    if io_json:
        io = json.load(open(io_json))
        lines += ["## Pilot input: the Falcon driver's I/O loop", "",
                  f"Our driver against the emulated Falcon (which answers each command after its "
                  f"1 ms FTDI latency timer, like the device), with a force sent every frame: "
                  f"**{io['loop_hz']:.0f} Hz** over {io['seconds']:.1f} s "
                  f"(quarter-second windows between {io['loop_hz_min']:.0f} and "
                  f"{io['loop_hz_max']:.0f} Hz), {io['missed']} cycles without a reply. "
                  "Target: about 1 kHz. A real Falcon's rate is not measured here (no hardware).",
                  ""]
    if viewer_json:
        v = json.load(open(viewer_json))
        lines += ["## The pilot viewer's frame rate", "",
                  f"glider-viewer flying the paper's cycle, {v['frames']} frames, Mesa software "
                  "rendering under Xvfb (no GPU). The flight keeps real time (times the chosen speed) "
                  "by the wall clock at any frame rate; a GPU gives the 60 frames/s of a smooth "
                  "picture.", "",
                  "| views | frames/s | start-up |", "|---|---:|---:|"]
        for row in v["views"]:
            lines.append(f"| {row['view']} | {row['fps']:.1f} | {row['startup_s']:.2f} s |")
        lines.append("")
    return lines


def main(step_json, mission_json, rollout_json, out_md, io_json=None, viewer_json=None):
    step = step_medians(step_json)
    mission = json.load(open(mission_json))
    roll = json.load(open(rollout_json))
    bare, plugin = step["MjStep/bare"], step["MjStep/plugin"]
    overhead = plugin / bare - 1
    lines = [
        "# Benchmarks", "",
        f"Machine: {machine()}.", "",
        "Reproduce with `bash scripts/run-benchmarks.sh` (about five minutes). Timings are medians",
        "of five repetitions; the machine is a shared 2-core VM, so expect a few percent of noise.", "",
        "## Cost of one step (the paper's Slocum, gliding)", "",
        "| what | time per step | relative to the bare model |", "|---|---:|---:|",
    ]
    names = [("MjStep/bare", "`mj_step`, bare multibody (no water)"),
             ("MjStep/plugin", "`mj_step` with `glider.hydro` (forces and sensor)"),
             ("MjStep/plugin_without_sensor", "`mj_step` with `glider.hydro`, no sensor"),
             ("MjStep/ellipsoid_fluid", "`mj_step` with MuJoCo's ellipsoid fluid model instead"),
             ("PluginCallbacks", "the plugin's own callbacks alone (passive + sensor + advance)"),
             ("ReferenceHeun", "reference integration of the equations, one Heun step")]
    for key, label in names:
        if key in step:
            lines.append(f"| {label} | {step[key] / 1000:.2f} us | {step[key] / bare:.2f} |")
    lines += ["", f"Plugin overhead: **{100 * overhead:.0f} %** of a bare step (target: at most 15 %). "
              f"The plugin's own callbacks take {100 * step['PluginCallbacks'] / bare:.0f} % of a bare "
              "step; the rest is MuJoCo's plugin machinery (dispatch, plugin sensors) and the cache "
              "effects of running it.", "",
              "## Accuracy against timestep (pitch autopilot, `implicitfast`)", "",
              "Steady glide: 400 s at -35 deg against the analytic balance (worst relative error of V, "
              "alpha, glide angle). Cycle: the paper's cycle against a 1 ms run (worst position error, "
              "and relative to the 330 m flown; worst speed error relative to 0.88 m/s).", "",
              "| dt (s) | stable | steady-glide error | cycle position error | relative | cycle speed error |",
              "|---:|:---:|---:|---:|---:|---:|"]
    for a in mission["accuracy"]:
        pos = f"{a['cycle_position_error_m']:.3f} m" if a["stable"] else "-"
        lines.append(f"| {a['dt']:g} | {'yes' if a['stable'] else 'no'} | "
                     f"{a['steady_glide_rel_error']:.1e} | {pos} | "
                     f"{a['cycle_position_rel_error']:.1e} | {a['cycle_speed_rel_error']:.1e} |")
    pc, mi = mission["paper_cycle"], mission["mission"]
    lines += ["", f"Largest timestep with the steady glide and the cycle's track within 0.5 %: "
              f"**dt = {mission['best_dt']:g} s**.", "",
              "## Real-time factor on one core (at that timestep, pitch autopilot, logging each minute)", "",
              "| run | simulated | wall time | real-time factor |", "|---|---:|---:|---:|",
              f"| the paper's cycle | 600 s | {pc['wall_s'] * 1000:.1f} ms | {pc['real_time_factor']:,.0f} |",
              f"| {mi['days']:g}-day mission, yos to about 200 m | {mi['days']:g} days | "
              f"{mi['wall_s']:.1f} s | {mi['real_time_factor']:,.0f} |", "",
              f"Target: a 30-day mission in under 60 s on one core.", "",
              "## Many runs in parallel (Monte Carlo)", "",
              f"{mission['monte_carlo']['runs']} runs of the paper's cycle (600 s, open-loop mass and "
              f"bladder, dt = {mission['monte_carlo']['dt']} s), each with a random current "
              "(0 to 0.3 m/s, any heading) and buoyancy (80 to 120 %). Every thread count gives the "
              "same final states.", "",
              "| engine | threads | wall time | runs per second | parallel efficiency |",
              "|---|---:|---:|---:|---:|"]
    for engine, res in (("C++ (`std::thread`, one mjData per thread)", mission["monte_carlo"]),
                        ("Python `mujoco.rollout`", roll)):
        for s in res["scaling"]:
            lines.append(f"| {engine} | {s['threads']} | {s['wall_s']:.2f} s | {s['runs_per_s']:.1f} | "
                         f"{100 * s['efficiency']:.0f} %{'' if s['same_results'] else ' (results differ!)'} |")
    mem = mission["memory"]
    lines += ["", "Target: parallel efficiency at least 80 % on the available cores.", "",
              "## Memory per simulated glider", "",
              f"One `mjData`: {mem['mjdata_bytes'] / 1024:.1f} KiB of buffers plus a "
              f"{mem['arena_bytes'] / 1024:.0f} KiB arena (`<size memory>` in the model); "
              f"resident memory grows by {mem['rss_per_glider_kb']:.0f} KB per glider when 1000 are "
              f"made, most of it MuJoCo's own per-`mjData` allocation (the bare model measures the "
              f"same). The plugin keeps 13 numbers of state per glider in `plugin_state` and an "
              f"instance object of about 1 KB. The model ({mem['model_bytes'] / 1024:.0f} KiB) is "
              "shared.", ""]
    lines += pilot_sections(io_json, viewer_json)
    with open(out_md, "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main(*sys.argv[1:7])
