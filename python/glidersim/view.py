"""Opens a glider model in MuJoCo's own viewer with the glider.hydro plugin loaded.

    python -m glidersim.view models/slocum_paper/slocum_paper.xml

`python -m mujoco.viewer` alone loads no user plugins. In the viewer: the Control panel's
sliders are the actuators (bladder in litres, mass_x in m from neutral, mass_roll in rad);
Physics > wind is the ocean current (world east, north, up, m/s); the flow sensor shows speed,
alpha, beta, net buoyancy and depth. The glider starts drifting with the model's current, as a
real glider at the surface does (--start-at-rest: at rest over ground); MuJoCo's own reset
(Backspace) starts it at rest.
"""
import argparse
import os
import sys
import time

import mujoco
import mujoco.viewer

from glidersim import load_model


def hull_velocity_address(model):
    """qvel address of the linear velocity of the body that carries a plugin instance on a free
    joint (the glider.hydro hull), or None when the model has no such body."""
    for body in range(model.nbody):
        if model.body_plugin[body] < 0 or model.body_jntnum[body] == 0:
            continue
        joint = model.body_jntadr[body]
        if model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_FREE:
            return model.jnt_dofadr[joint]
    return None


def initial_data(model, start_at_rest=False):
    """The data at the start: keyframe 0 if there is one, the hull moving with the current
    (model.opt.wind, world frame) unless start_at_rest."""
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    dof = hull_velocity_address(model)
    if dof is not None and not start_at_rest:
        data.qvel[dof:dof + 3] = model.opt.wind
    mujoco.mj_forward(model, data)
    return data


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", help="MJCF file of a glider or scene")
    parser.add_argument("--start-at-rest", action="store_true",
                        help="start at rest over ground (default: drifting with the current)")
    parser.add_argument("--steps", type=int, default=0,
                        help="headless check: open the viewer, run this many steps, close")
    args = parser.parse_args(argv)
    try:
        model = load_model(args.model)
    except (FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    data = initial_data(model, args.start_at_rest)
    if args.steps <= 0:
        mujoco.viewer.launch(model, data)
        return 0
    dof = hull_velocity_address(model)
    start = data.qvel[dof:dof + 3].copy() if dof is not None else []
    with mujoco.viewer.launch_passive(model, data) as viewer:
        for _ in range(args.steps):
            mujoco.mj_step(model, data)
            viewer.sync()
        running = viewer.is_running()
    print(f"stepped {args.steps} steps to t = {data.time:.3f} s, viewer running: {running}, "
          f"start velocity: {' '.join(f'{x:.6g}' for x in start)}, "
          f"sensors: {' '.join(f'{x:.6g}' for x in data.sensordata)}", flush=True)
    # the passive viewer's GLFW teardown at interpreter exit can crash (MuJoCo issue #790):
    # the viewer is closed and the output flushed, so leave without the teardown
    time.sleep(0.1)
    os._exit(0)


if __name__ == "__main__":
    sys.exit(main())
