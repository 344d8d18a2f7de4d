#include "viewer/options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/flight_flags.h"
#include "sim/install_layout.h"
#include "sim/mission/mission.h"

namespace glider::viewer {

namespace {

// the parts of the usage text around the flight flags glider-run shares
const char* UsageHead() {
  return R"(usage: glider-viewer MODEL.xml [options]
       glider-viewer [MODEL.xml] --mission FILE [options]

Flies a glider model (MJCF with the glider.hydro plugin) in a window: four views, live plots,
the numeric state, control and current panels, a model chooser with Restart. MODEL is a file,
or the name of a shipped glider or scene (slocum_paper, slocum_paper_surface, ...); with a
mission that names its glider, MODEL may be left out.

flying:
  --schedule FILE.csv       fly a glider-run schedule (pitch autopilot and all)
  --replay RUN.csv          replay a glider-run CSV instead of flying
  --mission FILE            fly a mission (missions/README.md): the project's .toml or a Slocum
                            .mi; the flight software flies it until the pilot moves an input
                            (then MANUAL: the pilot flies), M hands control back; needs a
                            model with the sea surface (slocum_calibrated_surface, ...)
  --plan FILE               where the Plan panel's Save and Load go (default plan.toml): the
                            automatic mode's mission, clicked on the top view's map
  --start UTC               the start, e.g. 2026-03-01T12:00:00Z (default: the mission's);
                            mission events carry UTC times, ocean files are read from then
                            (--start-time: the same)
  --ocean FILE[,FILE]       fly through CF-NetCDF ocean files (currents, temperature and
                            salinity or density; a GEBCO-style bathymetry as the seabed), placed
                            at the map's origin (--origin); as glider-run's --ocean
  --log RUN.csv             log the flight in glider-run's columns, a row per simulated second
                            (a mission adds its columns and `control`, and writes its events
                            to RUN.events.csv)
)";
}

const char* UsageTail() {
  return R"(input devices:
  --device NAME             keyboard (default), gamepad, spacemouse, falcon, falcon-emulator;
                            the keyboard always works and takes over if a device is lost
  --mapping FILE            axis mapping of the device, or of the keyboard without one
                            (haptics/README.md; default: the device's own)
  --firmware FILE           the Falcon's firmware image (yours: it is not shipped)
  --grip-script FILE.csv    falcon-emulator: grip positions over time (t,x,y,z in metres)
  --emulator-unplug-ms MS   falcon-emulator: unplug it MS after opening (the keyboard takes
                            over; for trying the recovery)
  --force-feedback          turn force feedback on (off by default)
views:
  --view all|iso|top|xz|xy  views to show (default all four)
  --xz-plane along-track|east|north
                            the xz view's plane: the track's (default: the glider moves to the
                            right), or east or north to the right (the panel's XZ plane)
  --map FILE.map|none       map under the top view (default maps/gulf_of_mexico.map)
  --origin LAT,LON          latitude and longitude of the local origin (default: a mission's
                            origin, else its start, else the map's); a mission flies about it
  --marks M                 a navigation mark every M metres of track (default 25)
  --models DIR              a models folder the chooser lists too, beside the shipped models/
                            (repeatable; see models/README.md for its layout)
  --width W --height H      window size (default 1280 x 800)
scripted runs (tests, demos):
  --frames N                render N frames, then save --screenshot and exit
  --steps-per-frame K       simulation steps per frame (default: real time at 60 frames/s)
  --screenshot FILE.png     where the scripted mode (or the F12 key) saves the window
  --script FILE             timed key, click, scroll and screenshot events (viewer/input_script.h)
  --click X,Y               click window pixel (X, Y from the top left) on the last frame
  --ui-layout FILE.json     write where every view, panel and control is, after the first frame
  --help                    this text

keys: Up/Down mass forward/aft, PageUp/PageDown bladder lighter/heavier, Left/Right roll the
mass, comma/period rudder (in a mission any of them takes over: MANUAL), M hands control back
to the mission, Space pause, S single step, R reset, +/- twice or half as fast (1 to
1024 times real time), 0 all views, 1-4 one view, Tab hide the control panel, F12 screenshot,
Esc quit. Mouse: the panels' sliders and buttons; a click on a section title folds it; a click on
a navigation mark shows the state recorded there; the wheel zooms the view under the pointer;
the right button held over the views is a stick: drag up/down moves the battery forward/aft,
left/right rolls it, as long as it is held.
The automatic mode: the panel's Plan section, Map click at Route: a click on the top view's map
adds a waypoint, a drag moves one, Delete removes the one clicked, [ and ] reorder it; at Start a
click sets the start; Fly plan, Save plan and Load plan (--plan FILE). F zooms the top view out
to the whole route.
)";
}

bool ParseInt(const std::string& s, int* v) {
  char* end = nullptr;
  const long n = std::strtol(s.c_str(), &end, 10);
  *v = static_cast<int>(n);
  return !s.empty() && *end == '\0';
}

constexpr int kHelpColumn = 28;  // where the descriptions start

}  // namespace

const std::string& Usage() {
  static const std::string text =
      std::string(UsageHead()) + sim::FlightFlagsHelp(kHelpColumn) + UsageTail();
  return text;
}

std::optional<ViewerOptions> ParseOptions(int argc, char** argv, bool* help, std::string* error) {
  ViewerOptions o;
  *help = false;
  std::string missing;  // a flag that asked for a value the command line did not have
  auto fail = [&](const std::string& what) {
    *error = missing.empty() ? what : missing + " needs a value";
    return std::nullopt;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 < argc) return argv[++i];
      missing = a;
      return "";
    };
    if (a == "--help" || a == "-h") {
      *help = true;
      return o;
    }
    // the flight's own flags mean what they mean to glider-run
    const sim::FlagParse flight_flag = sim::ParseFlightFlag(argc, argv, &i, &o.flight, error);
    if (flight_flag == sim::FlagParse::kError) return std::nullopt;
    if (flight_flag == sim::FlagParse::kDone) continue;
    if (a == "--schedule") {
      o.schedule_path = next();
    } else if (a == "--replay") {
      o.replay_path = next();
    } else if (a == "--log") {
      o.log_path = next();
    } else if (a == "--mission") {
      o.mission_path = next();
    } else if (a == "--plan") {
      o.plan_path = next();
    } else if (a == "--ocean") {
      o.ocean = next();
    } else if (a == "--start-time" || a == "--start") {
      const std::string text = next();
      o.start_time_s = sim::mission::ParseUtc(text);
      if (!o.start_time_s && missing.empty()) {
        return fail(a + ": '" + text + "' is not a UTC time such as "
                    "2026-03-01T12:00:00Z");
      }
    } else if (a == "--device") {
      o.device = next();
      if (o.device != "keyboard" && o.device != "gamepad" && o.device != "spacemouse" &&
          o.device != "falcon" && o.device != "falcon-emulator") {
        return fail("--device must be keyboard, gamepad, spacemouse, falcon or falcon-emulator");
      }
    } else if (a == "--mapping") {
      o.mapping_path = next();
    } else if (a == "--firmware") {
      o.firmware_path = next();
    } else if (a == "--grip-script") {
      o.grip_script = next();
    } else if (a == "--emulator-unplug-ms") {
      if (!ParseInt(next(), &o.emulator_unplug_ms) || o.emulator_unplug_ms < 0) {
        return fail("--emulator-unplug-ms must be a whole number of milliseconds >= 0");
      }
    } else if (a == "--force-feedback") {
      o.force_feedback = true;
    } else if (a == "--view") {
      o.view = next();
      if (o.view != "all" && o.view != "iso" && o.view != "top" && o.view != "xz" &&
          o.view != "xy") {
        return fail("--view must be all, iso, top, xz or xy");
      }
    } else if (a == "--xz-plane") {
      o.xz_plane = next();
      if (o.xz_plane != "along-track" && o.xz_plane != "east" && o.xz_plane != "north") {
        return fail("--xz-plane must be along-track, east or north");
      }
    } else if (a == "--map") {
      o.map_path = next();
    } else if (a == "--origin") {
      double lat, lon;
      char tail;
      const std::string s = next();
      if (std::sscanf(s.c_str(), "%lf,%lf%c", &lat, &lon, &tail) != 2 || !(std::fabs(lat) < 90) ||
          !(std::fabs(lon) <= 180)) {
        return fail("--origin needs LAT,LON in degrees (|lat| < 90, |lon| <= 180), not '" + s +
                    "'");
      }
      o.origin_lat = lat;
      o.origin_lon = lon;
    } else if (a == "--marks") {
      if (!sim::ParseNumber(next(), &o.mark_spacing) || !(o.mark_spacing > 0)) {
        return fail("--marks must be a positive distance in metres");
      }
    } else if (a == "--models") {
      o.models_dirs.push_back(next());
    } else if (a == "--click") {
      char tail;
      if (std::sscanf(next().c_str(), "%lf,%lf%c", &o.click_x, &o.click_y, &tail) != 2) {
        return fail("--click needs X,Y");
      }
    } else if (a == "--frames") {
      if (!ParseInt(next(), &o.frames) || o.frames < 1) return fail("--frames must be >= 1");
    } else if (a == "--steps-per-frame") {
      if (!ParseInt(next(), &o.steps_per_frame) || o.steps_per_frame < 1) {
        return fail("--steps-per-frame must be >= 1");
      }
    } else if (a == "--screenshot") {
      o.screenshot = next();
    } else if (a == "--script") {
      o.script_path = next();
    } else if (a == "--ui-layout") {
      o.ui_layout_path = next();
    } else if (a == "--width") {
      if (!ParseInt(next(), &o.width)) return fail("--width must be a whole number");
    } else if (a == "--height") {
      if (!ParseInt(next(), &o.height)) return fail("--height must be a whole number");
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option " + a + " (try --help)");
    } else if (o.model_path.empty()) {
      o.model_path = a;
    } else {
      return fail("one model only, but got " + o.model_path + " and " + a);
    }
    if (!missing.empty()) return fail("");
  }
  // with a mission the model may come from it (main.cc)
  if (o.model_path.empty() && o.mission_path.empty()) return fail("no model given (try --help)");
  if (!o.model_path.empty()) o.model_path = sim::ResolveModel(o.model_path);
  if (o.width < 640 || o.height < 480) return fail("--width and --height must be at least 640 x 480");
  if (!o.replay_path.empty() && !o.schedule_path.empty()) {
    return fail("--replay and --schedule exclude each other");
  }
  if (!o.replay_path.empty() && !o.log_path.empty()) return fail("--log records flights, not replays");
  if (!o.mission_path.empty() && !o.schedule_path.empty()) {
    return fail("--mission and --schedule exclude each other (a mission decides the set points)");
  }
  if (!o.mission_path.empty() && !o.replay_path.empty()) {
    return fail("--mission and --replay exclude each other (a replay flies nothing)");
  }
  if (o.mission_path.empty() && o.ocean.empty() && o.start_time_s) {
    return fail("--start (or --start-time) goes with --mission or --ocean");
  }
  if (o.device != "falcon-emulator" && (!o.grip_script.empty() || o.emulator_unplug_ms >= 0)) {
    return fail("--grip-script and --emulator-unplug-ms need --device falcon-emulator");
  }
  if (o.device == "falcon-emulator" && o.grip_script.empty()) {
    return fail("--device falcon-emulator needs --grip-script FILE.csv");
  }
  return o;
}

}  // namespace glider::viewer
