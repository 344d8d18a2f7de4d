// glider-viewer's command line.
#ifndef GLIDER_VIEWER_OPTIONS_H_
#define GLIDER_VIEWER_OPTIONS_H_

#include <optional>
#include <string>
#include <vector>

#include "sim/flight.h"

namespace glider::viewer {

struct ViewerOptions {
  std::string model_path;
  std::string schedule_path, replay_path, log_path;
  std::string mission_path;               // --mission: the flight software flies it
  std::string plan_path = "plan.toml";    // --plan: the automatic mode saves and loads here
  std::optional<double> start_time_s;     // --start (UTC, s since 1970): the mission's start
  std::string ocean;                      // --ocean FILE[,FILE]: fly through ocean files
  std::string view = "all";               // all, iso, top, xz, xy
  std::string xz_plane = "along-track";   // along-track, east, north
  double mark_spacing = 25;               // m of track between navigation marks
  double click_x = -1, click_y = -1;      // scripted click on the last frame (top-left pixels)
  int frames = 0;                         // scripted: frames to render, then exit
  int steps_per_frame = 0;                // 0: real time
  std::string screenshot;                 // PNG for the scripted mode and F12
  std::string script_path;                // timed key, click and screenshot events
  std::string ui_layout_path;             // writes the window's layout (JSON) after frame 1
  int width = 1280, height = 800;
  std::string map_path;                   // georeference sidecar (.map); "none" for no map
  std::optional<double> origin_lat, origin_lon;  // where local (0, 0) lies on Earth
  std::vector<std::string> models_dirs;   // folders the chooser lists beside the shipped one
  sim::FlightOptions flight;              // --dt, --current, --depth0, --heading,
                                          // --start-at-rest, --current-ramp (as glider-run's)
  std::string device = "keyboard";        // keyboard, gamepad, spacemouse, falcon, falcon-emulator
  std::string mapping_path;               // axis mapping file (default: the device's defaults)
  std::string firmware_path;              // Falcon firmware image (the user's own file)
  std::string grip_script;                // falcon-emulator: grip positions over time (CSV)
  int emulator_unplug_ms = -1;            // falcon-emulator: pull its cable after this long
  bool force_feedback = false;
};

// the usage text
const std::string& Usage();

// parses argv; nullopt with a message on a usage error, and `help` set for --help
std::optional<ViewerOptions> ParseOptions(int argc, char** argv, bool* help, std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_OPTIONS_H_
