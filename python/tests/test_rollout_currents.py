"""Random currents through mujoco.rollout (issue 12): 100 open-loop paper cycles, each in its own
uniform current. Started with the water's velocity (as the README tells rollout users to), each
flies the still-water cycle exactly. Started at rest over ground they once split into two groups,
one tumbling and ending 40 m above the surface; now none tumbles and all fly the cycle within a
few metres. They still differ a little, and should: the water takes a while to pick up a glider
it flows past end-on (only skin friction pulls it along), and a current from astern has it
flying tail first until it weathervanes round."""
import mujoco
import numpy as np
from mujoco import rollout

import glidersim

DT = 0.1


def cycle_controls(model):
    # the benchmark's open-loop cycle: mass to the trims of the -35/+35 deg holds, bladder +-0.27
    t = np.arange(int(round(600 / DT))) * DT
    knots = [0, 50, 150, 250, 350, 450, 550, 600]
    u = np.zeros((len(t), model.nu))
    u[:, model.actuator("mass_x").id] = np.interp(
        t, knots, [0, 0, 0.0390, 0.0390, -0.0330, -0.0330, 0, 0])
    u[:, model.actuator("bladder").id] = np.interp(
        t, knots, [0, 0, -0.27, -0.27, 0.27, 0.27, 0, 0])
    return u


def test_random_currents_from_rest_and_with_the_water():
    path = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
    model = glidersim.load_model(path)
    model.opt.timestep = DT
    runs = 100
    rng = np.random.default_rng(12)
    speed, heading = rng.uniform(0, 0.3, runs), rng.uniform(0, 2 * np.pi, runs)
    models = []
    for i in range(runs):
        m = mujoco.MjModel.from_xml_path(path)
        m.opt.timestep = DT
        m.opt.wind[:] = [speed[i] * np.cos(heading[i]), speed[i] * np.sin(heading[i]), 0]
        models.append(m)
    control = np.repeat(cycle_controls(model)[None], runs, axis=0)
    data = mujoco.MjData(model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    size = mujoco.mj_stateSize(model, spec)
    rest = np.zeros(size)
    mujoco.mj_getState(model, data, rest, spec)
    # the still-water cycle, and the same state with each run's water velocity on the hull
    still, _ = rollout.rollout(model, data, rest, control[:1])
    qvel = 1 + model.nq  # state = [time, qpos, qvel, ...]
    drifting = np.repeat(rest[None], runs, axis=0)
    for i, m in enumerate(models):
        drifting[i, qvel:qvel + 3] = m.opt.wind
    from_rest, _ = rollout.rollout(models, [data], rest, control)
    with_water, _ = rollout.rollout(models, [data], drifting, control)

    def depth(state):
        return -state[..., 1 + 2]  # the hull's qpos z

    still_depth = depth(still[0])
    # with the water: the flight through the water is the still-water one, run by run
    worst = np.abs(depth(with_water) - still_depth[None]).max()
    assert worst < 1e-6, worst
    # from rest: no run tumbles (the hull's y axis stays within 10 deg of level), every one dives
    # and comes back up
    assert np.isfinite(from_rest).all()
    w, x, y, z = (from_rest[..., 4 + i] for i in range(4))  # the hull's quaternion
    tilt = np.degrees(np.arcsin(np.clip(np.abs(2 * (y * z + w * x)), 0, 1)))
    assert tilt.max() < 10, tilt.max()
    deepest, end = depth(from_rest).max(axis=1), depth(from_rest)[:, -1]
    assert np.abs(deepest - still_depth.max()).max() < 0.1 * still_depth.max(), (deepest.min(),
                                                                                  deepest.max())
    assert np.abs(end - still_depth[-1]).max() < 10, (end.min(), end.max())
