"""The pilot's readouts of a glider in a MuJoCo model, in the units the pilot reads them.

Depth, speed, alpha, beta and net buoyancy come from the glider.hydro plugin's `flow` sensor
(relative to the water); attitude from the hull's orientation, with the sim library's
conventions (pitch: elevation of the nose, + up; roll: + starboard down; heading: compass, from
north clockwise); bladder and battery from their actuator and joints. One value per line, each
in its own unit and exact (MuJoCo's sensor bar plot shows the one-value readout sensors of the
shipped models on their gauges, where small angles stay slivers). Models without those readout
sensors read the same: everything here comes from the flow sensor and the state.
"""
import math

import mujoco

from glidersim.hull import hull_body

# flow sensor layout (plugin/README.md, "Sensor")
_SPEED, _ALPHA, _BETA, _NET_BUOYANCY, _DEPTH, _IMMERSION, _DENSITY = range(7)


def _actuated_joint_qpos(model, actuator):
    if actuator < 0 or model.actuator_trntype[actuator] != mujoco.mjtTrn.mjTRN_JOINT:
        return None
    return model.jnt_qposadr[model.actuator_trnid[actuator, 0]]


class PilotReadouts:
    """Finds the glider's parts in a model once; read(data) gives the readouts then."""

    def __init__(self, model):
        self.model = model
        hull = hull_body(model)
        if hull is None:
            raise ValueError("no glider: no free body carries a plugin instance")
        self.hull, instance = hull
        self.flow = None
        # the flow sensor by its size, as the sim library finds it (one-value readouts beside it)
        for s in range(model.nsensor):
            if (model.sensor_type[s] == mujoco.mjtSensor.mjSENS_PLUGIN
                    and model.sensor_plugin[s] == instance and model.sensor_dim[s] == 7):
                self.flow = model.sensor_adr[s]
                break
        def actuator(name):
            return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        self.bladder = actuator("bladder")
        self.mass_x = _actuated_joint_qpos(model, actuator("mass_x"))
        self.mass_roll = _actuated_joint_qpos(model, actuator("mass_roll"))

    def read(self, data):
        """[(label, value, unit)] in display units (deg, m, m/s, kg, cc)."""
        m, out = self.model, []
        R = data.xmat[self.hull].reshape(3, 3)  # columns: body x (fwd), y (left), z (up) in ENU
        nose, left, up = R[:, 0], R[:, 1], R[:, 2]
        f = data.sensordata[self.flow:self.flow + 7] if self.flow is not None else None
        if f is not None:
            out.append(("depth", f[_DEPTH], "m"))
        out.append(("pitch", math.degrees(math.asin(max(-1.0, min(1.0, nose[2])))), "deg"))
        out.append(("roll", math.degrees(math.atan2(left[2], up[2])), "deg"))
        out.append(("heading", math.degrees(math.atan2(nose[0], nose[1])) % 360.0, "deg"))
        if f is not None:
            out += [("speed", f[_SPEED], "m/s"), ("alpha", math.degrees(f[_ALPHA]), "deg"),
                    ("beta", math.degrees(f[_BETA]), "deg"), ("m_b", f[_NET_BUOYANCY], "kg")]
        if self.bladder >= 0 and m.actuator_actadr[self.bladder] >= 0:
            out.append(("bladder", 1000.0 * data.act[m.actuator_actadr[self.bladder]], "cc"))
        if self.mass_x is not None:
            out.append(("mass x", 1000.0 * data.qpos[self.mass_x], "mm"))
        if self.mass_roll is not None:
            out.append(("mass roll", math.degrees(data.qpos[self.mass_roll]), "deg"))
        if f is not None:
            out += [("submerged", 100.0 * f[_IMMERSION], "%"), ("density", f[_DENSITY], "kg/m^3")]
        return out

    def text(self, data):
        """(labels, values) for a two-column overlay."""
        rows = self.read(data)
        return ("\n".join(label for label, _, _ in rows),
                "\n".join(f"{value:.3f} {unit}" if abs(value) < 10 else f"{value:.1f} {unit}"
                          for _, value, unit in rows))
