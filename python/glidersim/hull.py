"""Finding the glider in a MuJoCo model: the hull is the free-jointed body that carries a
glider.hydro plugin instance (the launcher, its readouts and the Studio camera all look for it)."""
import mujoco


def hull_body(model):
    """(body id, plugin instance) of the hull, or None when the model has no such body."""
    for body in range(model.nbody):
        if model.body_plugin[body] < 0 or model.body_jntnum[body] == 0:
            continue
        if model.jnt_type[model.body_jntadr[body]] == mujoco.mjtJoint.mjJNT_FREE:
            return body, int(model.body_plugin[body])
    return None


def hull_velocity_address(model):
    """qvel address of the hull's linear velocity (its free joint's first dof), or None."""
    hull = hull_body(model)
    return None if hull is None else int(model.jnt_dofadr[model.body_jntadr[hull[0]]])
