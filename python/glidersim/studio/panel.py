"""The viewer side: a Studio ViewerPlugin drawing the pilot's panel (the flight's state, the
ocean current in the paper's form, the time factor) into Studio's ImGui, desktop or web."""
import math

from mujoco.studio import messages, plugin
from mujoco.studio.dear_imgui import dear_imgui as imgui

from glidersim.studio.events import FlightSnapshot, SetCurrentEvent, SetSpeedEvent
from glidersim.studio.flight_plugin import MAX_SPEED, MIN_SPEED

# (label, run CSV column, unit, format): what the pilot reads, as glider-viewer shows it
STATE_ROWS = (
    ("time", "t", "s", "%.2f"),  # to the step (dt 0.01 s): a copied line names its step
    ("depth", "depth", "m", "%.2f"),
    ("pitch", "pitch_deg", "deg", "%.2f"),
    ("roll", "roll_deg", "deg", "%.2f"),
    ("heading", "heading_deg", "deg", "%.1f"),
    ("speed", "speed", "m/s", "%.3f"),
    ("alpha", "alpha_deg", "deg", "%.2f"),
    ("beta", "beta_deg", "deg", "%.2f"),
    ("m_b", "mb_kg", "kg", "%.3f"),
    ("bladder", "bladder_cc", "cc", "%.1f"),
    ("mass x", "rrx_m", "m", "%.4f"),
)
# the panel's current sliders: V_c up to 2 m/s (the README's 10 m/s limit is for tidal races;
# type a larger one with Ctrl+click), the angles over their whole circle
VC_MAX = 2.0
WINDOW = "Glider"


def state_lines(snapshot):
    """The panel's state text, one line per quantity ('depth  12.34 m')."""
    lines = []
    for label, column, unit, fmt in STATE_ROWS:
        value = snapshot.state.get(column) if snapshot is not None else None
        text = "--" if value is None or not math.isfinite(value) else fmt % value
        lines.append(f"{label:<8} {text:>10} {unit}")
    return lines


def current_line(name, values):
    vc, a, b = values
    return f"{name:<8} V_c {vc:.3f} m/s, alpha_c {a:.1f} deg, beta_c {b:.1f} deg"


class GliderPanel(plugin.ViewerPlugin):
    """Draws the 'Glider' window each frame from the newest FlightSnapshot and sends the pilot's
    commands to GliderFlight. `lines` is the text drawn in the last frame and `rects` where each
    control was (page pixels: (x0, y0, x1, y1)), for tools and tests that drive the page."""

    def __init__(self):
        self.snapshot = None
        self.current = None      # the sliders' values, from the flight's target until edited
        self.speed = None
        self.lines = []
        self.rects = {}
        self.frames = 0

    @messages.handler
    def _on_flight(self, snapshot: FlightSnapshot) -> None:
        if self.current is None or any(math.isnan(x) for x in self.current):
            self.current = list(snapshot.target)
        if self.speed is None:
            self.speed = snapshot.speed
        self.snapshot = snapshot

    def _rect(self, name):
        lo, hi = imgui.GetItemRectMin(), imgui.GetItemRectMax()
        self.rects[name] = (lo.x, lo.y, hi.x, hi.y)

    @messages.handler
    def _on_build_gui(self, event: messages.BuildGuiEvent) -> None:
        # at the 3D view's top left (right of Studio's Options column): the tracked glider is
        # in the view's middle
        imgui.SetNextWindowPos(imgui.Vec2(256, 32), int(imgui.Cond.FirstUseEver))
        imgui.SetNextWindowSize(imgui.Vec2(360, 0), int(imgui.Cond.FirstUseEver))
        expanded, _ = imgui.Begin(WINDOW)
        try:
            pos, size = imgui.GetWindowPos(), imgui.GetWindowSize()
            self.rects["window"] = (pos.x, pos.y, pos.x + size.x, pos.y + size.y)
            if expanded:
                self._draw()
        finally:
            imgui.End()
        self.frames += 1

    def _draw(self):
        snap = self.snapshot
        lines = state_lines(snap)
        if snap is not None:
            lines.append(current_line("target", snap.target))
            e, n, u = snap.wind
            lines.append(f"{'water':<8} east {e:.3f}, north {n:.3f}, up {u:.3f} m/s")
            if snap.schedule:
                lines.append(f"schedule {snap.schedule} (to {snap.schedule_end:.0f} s)")
            if snap.paused:
                lines.append("paused")
            if snap.error:
                lines.append(f"error: {snap.error}")
        else:
            lines.append("waiting for the flight")
        for line in lines:
            imgui.TextUnformatted(line)
        self.lines = lines
        if imgui.Button("Copy state"):
            imgui.SetClipboardText("\n".join(lines))
        self._rect("copy")
        if snap is None or self.current is None:
            return

        imgui.Separator()
        imgui.TextUnformatted("Ocean current (paper eq. 11): the target it ramps to")
        for i, (label, lo, hi, fmt) in enumerate((("V_c", 0.0, VC_MAX, "%.3f m/s"),
                                                  ("alpha_c", -180.0, 180.0, "%.1f deg"),
                                                  ("beta_c", -90.0, 90.0, "%.1f deg"))):
            imgui.SetNextItemWidth(220)
            _, self.current[i] = imgui.SliderFloat(f"{label}##current", self.current[i], lo, hi,
                                                   fmt)
            self._rect(label)
        if imgui.Button("Set current"):
            self.viewer.send_to_sim(SetCurrentEvent(*self.current))
        self._rect("set_current")

        imgui.Separator()
        imgui.SetNextItemWidth(220)
        changed, self.speed = imgui.SliderFloat("time x##speed", self.speed, MIN_SPEED,
                                                MAX_SPEED, "%.1f",
                                                int(imgui.SliderFlags.Logarithmic))
        self._rect("speed")
        if changed:
            self.viewer.send_to_sim(SetSpeedEvent(self.speed))
