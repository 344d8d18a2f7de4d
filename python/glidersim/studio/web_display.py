"""The web page's copy of the model. Studio's browser client is MuJoCo compiled to WebAssembly:
it cannot load our glider.hydro library, so a model with the plugin fails there ('plugin is not
registered') and the page shows nothing. The page only draws, so it gets the same model without
the plugin, its instance and its sensor, and the state without the plugin's part; the physics
stays in Python, which has the plugin."""
import contextlib

import mujoco
import numpy as np
from mujoco.studio import launch_thread, plugin, viewer_protocol, web_viewer

# what the page is sent of the state: everything Studio sends but the plugin's own state
DISPLAY_STATE = int(mujoco.mjtState.mjSTATE_INTEGRATION) & ~int(mujoco.mjtState.mjSTATE_PLUGIN)


def display_model(model, path):
    """`model` compiled again from `path` without engine plugins, or None when it has none (or
    no file to compile it from, as for a model built in Python: then it is sent as it is)."""
    if model.nplugin == 0 or not path:
        return None
    spec = mujoco.MjSpec.from_file(path)
    for sensor in list(spec.sensors):
        if sensor.type == mujoco.mjtSensor.mjSENS_PLUGIN:
            spec.delete(sensor)
    for instance in list(spec.plugins):
        spec.delete(instance)
    for body in spec.bodies:
        body.plugin.active = 0
    shown = spec.compile()
    if mujoco.mj_stateSize(shown, DISPLAY_STATE) != mujoco.mj_stateSize(model, DISPLAY_STATE):
        return None  # not the same multibody after all: better the error page than a wrong one
    return shown


class GliderWebViewer(web_viewer.WebViewer):
    """Studio's WebViewer, serving the page display_model() and its part of the state. It hooks
    the two methods that read the viewer's model for the page (4.1.0's names)."""

    _display = None  # (model, data) for the page, or None: the page gets the viewer's own

    def _serialize_model(self):
        shown = display_model(self.model, self.model_path)
        self._display = None if shown is None else (shown, mujoco.MjData(shown))
        with self._showing_display():
            return super()._serialize_model()

    def _publish_state(self, **kwargs):
        with self._showing_display():
            super()._publish_state(**kwargs)

    @contextlib.contextmanager
    def _showing_display(self):
        if self._display is None:
            yield
            return
        full = self.model, self.data
        shown, shown_data = self._display
        state = np.empty(mujoco.mj_stateSize(self.model, DISPLAY_STATE))
        mujoco.mj_getState(self.model, self.data, state, DISPLAY_STATE)
        mujoco.mj_setState(shown, shown_data, state, DISPLAY_STATE)
        self.model, self.data = shown, shown_data
        try:
            yield
        finally:
            self.model, self.data = full


def launch(config, plugins):
    """launch_web.launch with GliderWebViewer: the viewer on a daemon thread, a ViewerHandle
    for the caller's sim loop."""
    viewer_plugins, sim_plugins = plugin.split_plugins(plugins)

    def target(endpoint):
        viewer_protocol.run_viewer_loop(GliderWebViewer(config, endpoint, plugins=viewer_plugins))

    return launch_thread.launch_thread(target, sim_plugins=sim_plugins)
