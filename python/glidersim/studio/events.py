"""The messages our two Studio plugins exchange: the flight's state goes to the viewer, the
panel's commands go to the simulation. Studio carries any Event or Snapshot subclass between
its two endpoints, so these are plain frozen dataclasses."""
import dataclasses

from mujoco.studio import messages


@dataclasses.dataclass(frozen=True)
class FlightSnapshot(messages.Snapshot):
    """The flight as the sim last saw it (latest wins: the panel only needs the newest).

    state: the run CSV's columns (Flight.state()); target: the current's target (V_c m/s,
    alpha_c deg, beta_c deg); speed: simulated seconds per wall-clock second; wind: the current
    now (model.opt.wind, world east, north, up, m/s); error: why the flight stopped (a failed flight, a refused command, a model without the glider), or ''.
    """
    state: dict
    target: tuple
    speed: float
    schedule: str = ""
    schedule_end: float = 0.0
    wind: tuple = (0.0, 0.0, 0.0)
    paused: bool = False
    error: str = ""


@dataclasses.dataclass(frozen=True)
class SetCurrentEvent(messages.Event):
    """A new target for the ocean current in the paper's form (ramps over --current-ramp)."""
    vc: float
    alpha_c_deg: float
    beta_c_deg: float


@dataclasses.dataclass(frozen=True)
class SetSpeedEvent(messages.Event):
    """A new time factor: simulated seconds per wall-clock second."""
    speed: float
