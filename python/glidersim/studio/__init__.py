"""The glider in MuJoCo Studio: a sim plugin flying glidersim.Flight and a viewer panel.

Importing glidersim (done here) loads the glider.hydro plugin into mujoco, so Studio compiles
our models. In code: `plugins=[GliderFlight(schedule=...), GliderPanel(), TrackGlider()]` next
to Studio's App and StepControl; from the command line:
`python -m glidersim.studio MODEL.xml [--web]`.
"""
from glidersim.studio.camera import TrackGlider  # noqa: F401
from glidersim.studio.events import FlightSnapshot, SetCurrentEvent, SetSpeedEvent  # noqa: F401
from glidersim.studio.flight_plugin import GliderFlight  # noqa: F401
from glidersim.studio.launch import main  # noqa: F401
from glidersim.studio.panel import GliderPanel  # noqa: F401
