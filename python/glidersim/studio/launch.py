"""`python -m glidersim.studio MODEL.xml [...]`: MuJoCo Studio with the glider's plugins, on the
desktop or (--web) as a web page. Every input is checked before a window or server opens."""
import argparse
import math
import os
import sys

import mujoco
from mujoco.studio import app as studio_app
from mujoco.studio import launch_passive, messages, step_control, viewer_handle
from mujoco.studio import viewer_protocol

import glidersim
from glidersim.flight import Flight, FlightError
from glidersim.studio import py311_buffer, web_display
from glidersim.studio.camera import TrackGlider
from glidersim.studio.flight_plugin import GliderFlight, check_speed
from glidersim.studio.panel import GliderPanel

PROG = "glider-studio"


def parse_current(text):
    """'VC,ALPHA_C_DEG,BETA_C_DEG' -> three finite floats (glider-run's --current)."""
    parts = text.split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(
            f"--current wants VC,ALPHA_C_DEG,BETA_C_DEG (three numbers), got {text!r}")
    return values


def _speed(text):
    try:
        return check_speed(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def resolve_model(name):
    """A model file, or a bare glider name from models/ ('slocum_paper')."""
    if os.path.isfile(name) or os.sep in name or name.endswith(".xml"):
        return os.path.abspath(name)
    shipped = glidersim.data_path("models", name, name + ".xml")
    return shipped if os.path.isfile(shipped) else os.path.abspath(name)


def parser():
    p = argparse.ArgumentParser(prog=PROG, description="Fly a glider in MuJoCo Studio (desktop, "
                                "or --web for the browser) through the simulation library.")
    p.add_argument("model", help="MJCF file, or a glider name from models/ (e.g. slocum_paper)")
    p.add_argument("--schedule", help="schedule CSV (missions/README.md), flown as glider-run does")
    p.add_argument("--current", type=parse_current, metavar="VC,ALPHA_C_DEG,BETA_C_DEG",
                   help="starting ocean current (paper's form), as glider-run's --current")
    p.add_argument("--dt", type=float, help="timestep, s (default: the model's)")
    p.add_argument("--depth0", type=float, help="starting depth, m")
    p.add_argument("--heading", type=float, help="starting heading, deg")
    p.add_argument("--start-at-rest", action="store_true",
                   help="start at rest over ground instead of drifting with the current")
    p.add_argument("--current-ramp", type=float, metavar="S",
                   help="seconds a change of the current takes (default 30, 0 at once)")
    p.add_argument("--speed", type=_speed, default=10.0,
                   help="simulated seconds per second (0.1 to 1000, default 10)")
    p.add_argument("--duration", type=float, metavar="S",
                   help="close Studio when the flight reaches S simulated seconds")
    p.add_argument("--web", action="store_true", help="serve Studio's web viewer, no window")
    p.add_argument("--port", type=int, default=0,
                   help="web viewer port (0: the first free from 8080)")
    p.add_argument("--private", action="store_true",
                   help="web viewer: accept connections from this machine only")
    p.add_argument("--gfx", choices=[g for g in viewer_protocol.GFX_MODES if "web" not in g],
                   default="opengl_software",
                   help="desktop graphics mode (default opengl_software: in MuJoCo 4.1.0 Studio's "
                   "Python desktop viewer draws only into pixels it presents itself)")
    return p


def flight_options(args):
    """Flight's keywords from the command line."""
    return dict(schedule=os.path.abspath(args.schedule) if args.schedule else None,
                current=args.current, dt=args.dt, depth0=args.depth0, heading=args.heading,
                start_at_rest=args.start_at_rest, current_ramp=args.current_ramp)


def check(args):
    """Loads the model and makes a Flight once, so bad input fails here, naming the file."""
    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise ValueError(f"--duration must be a positive number of seconds, got {args.duration}")
    if not 0 <= args.port <= 65535:
        raise ValueError(f"--port must be from 0 to 65535, got {args.port}")
    path = resolve_model(args.model)
    if args.schedule and not os.path.isfile(args.schedule):
        raise FileNotFoundError(f"{args.schedule}: cannot open schedule file")
    model = glidersim.load_model(path)
    Flight(model, mujoco.MjData(model), **flight_options(args)).close()
    return path


def make_plugins(args):
    """Studio's own App and stepping, our flight, our panel and the camera that tracks the
    glider (in Studio's plugins=[...])."""
    flier = GliderFlight(speed=args.speed, duration=args.duration, **flight_options(args))
    return [studio_app.App(), step_control.StepControl(), flier, GliderPanel(), TrackGlider()]


def config(args):
    return viewer_protocol.ViewerConfig(title="Glider in MuJoCo Studio",
                                        gfx="web" if args.web else args.gfx,
                                        http_port=args.port, private=args.private)


def launch(args, plugins):
    """Starts the viewer (non-blocking) and asks for the model; returns Studio's ViewerHandle.
    The caller runs viewer_handle.run_sim_loop(handle) on the thread that owns the sim."""
    if args.web:
        handle = web_display.launch(config(args), plugins)
    else:
        py311_buffer.install()
        handle = launch_passive.launch(config(args), plugins=plugins)
    handle.dispatch(messages.LoadModelEvent(path=resolve_model(args.model)))
    return handle


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    try:
        check(args)
    except (OSError, ValueError, FlightError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    plugins = make_plugins(args)
    flier = plugins[2]
    with launch(args, plugins) as handle:
        viewer_handle.run_sim_loop(handle)
    flier.close()
    snap = flier.snapshot
    if snap is not None and snap.state:
        s = snap.state
        print(f"{PROG}: ended at t = {s['t']:.3f} s, depth {s['depth']:.3f} m, "
              f"pitch {s['pitch_deg']:.3f} deg, east {s['east']:.3f} m, north {s['north']:.3f} m")
    if snap is not None and snap.error:
        print(f"{PROG}: {snap.error}", file=sys.stderr)
        return 1 if flier.failed else 0
    return 0
