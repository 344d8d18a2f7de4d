"""The viewer's camera follows the glider. Studio opens a model with its free camera fixed on
the model's statistic (the glider at its start); a glider glides out of that view in a minute
of its dive, and with no seabed or sky in the model the view is then plain black."""
import mujoco
from mujoco.studio import messages, plugin, ux
from mujoco.studio.app import plugins as app_plugins

from glidersim.hull import hull_body


def glider_body(model):
    """The body our engine plugin acts on (the hull), else the first free-jointed one, else
    None."""
    hull = hull_body(model)
    if hull is not None:
        return hull[0]
    for j in range(model.njnt):
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            return int(model.jnt_bodyid[j])
    return None


class TrackGlider(plugin.ViewerPlugin):
    """On each model, switches Studio's camera to track the glider's body, as Studio does on
    Ctrl + right double-click on a body (Escape or Align leave it, as they leave Studio's). The
    browser gets the camera in Studio's state stream, so the page tracks too."""

    def __init__(self):
        self.app = None
        self.body = None  # the tracked body, once a model has been shown

    @messages.handler
    def _on_init(self, event: app_plugins.InitEvent) -> None:
        self.app = event.app

    # below Priority.INTERNAL (1): after Studio's App, which re-aims the camera on a new model
    @messages.handler(priority=0)
    def _on_post_model(self, event: messages.PostModelEvent) -> None:
        self.body = glider_body(event.model)
        if self.body is None:
            return
        camera = self.viewer.camera
        camera.type = int(mujoco.mjtCamera.mjCAMERA_TRACKING)
        camera.trackbodyid = self.body
        camera.fixedcamid = -1
        if self.app is not None:
            self.app.ux_state.camera_index = ux.TRACKING_CAMERA_IDX
