"""The simulation side: a Studio SimPlugin that flies the shown model with glidersim.Flight (the
C++ simulation library behind glider-run), at a chosen number of simulated seconds per second."""
import math
import time

import mujoco
from mujoco.studio import messages, plugin, sim

from glidersim.flight import Flight, FlightError
from glidersim.studio.events import FlightSnapshot, SetCurrentEvent, SetSpeedEvent

# gliders fly slowly: Studio's own stepping stops at real time, a pilot wants hours in minutes
MIN_SPEED, MAX_SPEED = 0.1, 1000.0
# wall-clock time one StepEvent may spend stepping before it lets the viewer have a frame
_STEP_BUDGET_S = 1 / 60
# how often the panel hears from the flight (latest wins, so more would only cost time)
_PUBLISH_PERIOD_S = 1 / 30


def check_speed(speed):
    try:
        x = float(speed)
    except (TypeError, ValueError):
        raise ValueError(f"speed must be a number, got {speed!r}") from None
    if not (MIN_SPEED <= x <= MAX_SPEED):
        raise ValueError(f"speed must be from {MIN_SPEED} to {MAX_SPEED} simulated seconds per "
                         f"second, got {speed!r}")
    return x


class GliderFlight(plugin.SimPlugin):
    """Steps each model Studio shows through a Flight with `flight_options` (Flight's keywords:
    schedule, dt, current, depth0, heading, start_at_rest, current_ramp).

    It consumes StepEvent, so Studio's StepControl never mj_steps a glider a second time; a
    model the Flight refuses (no glider in it) is left to StepControl, with the reason shown.
    duration: end the session once the flight reaches this simulated time (s), or None.
    """

    def __init__(self, speed=10.0, duration=None, **flight_options):
        self.options = flight_options
        self.speed = check_speed(speed)
        self.duration = duration
        self.flight = None
        self.error = ""
        self.failed = False
        self.paused = False
        self._single_step = False
        self._clock = None          # (wall time, simulated time) the pacing counts from
        self._published = 0.0
        self.snapshot = None        # the last FlightSnapshot sent (for tests and the exit line)

    # --- the model and its flight -----------------------------------------------------------
    @messages.handler(priority=messages.Priority.LIBRARY)
    def _on_post_model(self, event: messages.PostModelEvent) -> None:
        self.close()
        self.failed, self.error = False, ""
        try:
            self.flight = Flight(event.model, event.data, **self.options)
        except (ValueError, FlightError) as e:
            self.error = f"not flown as a glider: {e}"
        self._clock = None
        self._publish(force=True)

    @messages.handler
    def _on_reset(self, event: messages.ResetEvent) -> None:
        # Studio has already reset the data; the flight puts its own start back on top
        if self.flight is not None:
            try:
                self.flight.reset()
                self.failed, self.error = False, ""
            except FlightError as e:
                self.failed, self.error = True, str(e)
        self._clock = None
        self._publish(force=True)

    @messages.handler
    def _on_exit(self, event: messages.ExitEvent) -> None:
        self._publish(force=True)

    def close(self):
        if self.flight is not None:
            self.flight.close()
        self.flight = None

    # --- commands from Studio's own controls and from our panel -----------------------------
    # not consumed: StepControl keeps its own copy for models we do not fly
    @messages.handler(priority=messages.Priority.LIBRARY)
    def _on_step_control(self, event: messages.StepControlSnapshot) -> None:
        self._set_paused(event.pause_state != sim.PauseState.UNPAUSED)

    @messages.handler(priority=messages.Priority.LIBRARY)
    def _on_pause(self, event: messages.RequestPauseEvent) -> None:
        self._set_paused(event.pause_state != sim.PauseState.UNPAUSED)

    @messages.handler(priority=messages.Priority.LIBRARY)
    def _on_single_step(self, event: messages.SingleStepEvent) -> None:
        self._single_step = True

    def _set_paused(self, paused):
        self.paused = paused
        self._clock = None

    @messages.handler
    def _on_set_current(self, event: SetCurrentEvent) -> bool:
        if self.flight is None:
            return True
        try:
            self.flight.set_current(event.vc, event.alpha_c_deg, event.beta_c_deg)
            if not self.failed:
                self.error = ""
        except ValueError as e:
            self.error = f"current refused: {e}"
        self._publish(force=True)
        return True

    @messages.handler
    def _on_set_speed(self, event: SetSpeedEvent) -> bool:
        try:
            self.speed = check_speed(event.speed)
        except ValueError as e:
            self.error = str(e)
        self._clock = None
        self._publish(force=True)
        return True

    # --- stepping ---------------------------------------------------------------------------
    @messages.handler(priority=messages.Priority.LIBRARY)
    def _on_step(self, event: messages.StepEvent) -> bool:
        if self.flight is None:
            return False
        if not self.failed:
            self._advance(event.data)
        if self.duration is not None and event.data.time >= self.duration - 1e-9:
            self.handle.dispatch(messages.ExitEvent())
        # as StepControl does: without a pause the sim loop spins and starves the viewer
        time.sleep(0.001)
        return True

    def _advance(self, data):
        now = time.monotonic()
        if self.paused:
            if self._single_step:
                self._single_step = False
                self._step()
            return
        if self._clock is None:
            self._clock = (now, data.time)
        wall0, sim0 = self._clock
        target = sim0 + self.speed * (now - wall0)
        if self.duration is not None:
            target = min(target, self.duration)
        half_dt = 0.5 * self.flight.model.opt.timestep
        while data.time + half_dt < target and not self.failed:
            self._step()
            if time.monotonic() - now > _STEP_BUDGET_S:
                self._clock = None  # behind the wanted speed: go on from here, do not catch up
                break

    def _step(self):
        try:
            self.flight.step()
        except FlightError as e:
            self.failed, self.error = True, str(e)
            self._publish(force=True)

    @messages.handler
    def _on_post_step(self, event: messages.PostStepEvent) -> None:
        self._publish()

    def _publish(self, force=False):
        now = time.monotonic()
        if not force and now - self._published < _PUBLISH_PERIOD_S:
            return
        self._published = now
        if self.flight is not None:
            state, target = self.flight.state(), self.flight.current_target
            schedule = self.options.get("schedule") or ""
            end = self.flight.schedule_end
            wind = tuple(float(x) for x in self.flight.model.opt.wind)
        else:
            state, target, schedule, end, wind = {}, (math.nan,) * 3, "", 0.0, (math.nan,) * 3
        self.snapshot = FlightSnapshot(state=state, target=target, speed=self.speed,
                                       schedule=str(schedule), schedule_end=end, wind=wind,
                                       paused=self.paused, error=self.error)
        if self._handle is not None:
            try:
                self.handle.send_to_viewer(self.snapshot)
            except RuntimeError:
                pass  # the viewer has gone (its endpoint is closed)
