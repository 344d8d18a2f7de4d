// glider-viewer: the pilot's simulator after López-Segovia et al. 2017, section 4. Four views of
// the glider (the top one over a georeferenced map), live plots, the numeric state, navigation
// marks, a control panel (set points, current, model chooser with Restart) and pilot input from
// the keyboard, the mouse or a device (gamepad, SpaceMouse, Falcon). A scripted mode (frames,
// input script, screenshot) runs it unattended for tests under Xvfb.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "viewer/app.h"
#include "viewer/app_devices.h"
#include "viewer/overlays.h"
#include "sim/install_layout.h"

namespace glider::viewer {
namespace {

int Fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "glider-viewer: %s\n", message.c_str());
  return code;
}


}  // namespace

int Run(int argc, char** argv) {
  App the_app;
  app = &the_app;
  std::string error;
  bool help = false;
  auto parsed = ParseOptions(argc, argv, &help, &error);
  if (help) {
    std::fputs(Usage().c_str(), stdout);
    return 0;
  }
  if (!parsed) return Fail(error);
  app->options = *parsed;
  ViewerOptions& o = app->options;

  // the map, its origin, and the models the chooser lists
  if (o.map_path.empty()) o.map_path = DefaultMapPath();
  if (o.map_path != "none") {
    app->map = LoadMapInfo(o.map_path, &error);
    if (!app->map) return Fail(error);
    if (app->map->origin) {
      app->origin = *app->map->origin;
      app->have_origin = true;
    }
  }
  if (o.origin_lat) {
    app->origin = {*o.origin_lat, *o.origin_lon};
    app->have_origin = true;
  }
  if (app->map && !app->have_origin) {
    app->origin = {(app->map->lat_south + app->map->lat_north) / 2,
                   (app->map->lon_west + app->map->lon_east) / 2};
    app->have_origin = true;
  }
  // a mission: its file (exit 2 with the loader's file:line: key: message), its glider if no
  // model was given, and one origin for it and the map (--origin, else the mission's, else the
  // map's)
  if (!o.mission_path.empty()) {
    app->mission = LoadViewerMission(o, &error);
    if (!app->mission) return Fail(error);
    if (o.model_path.empty()) {
      if (app->mission->glider.empty()) {
        return Fail("no model given, and the mission names no glider ([mission] glider)");
      }
      o.model_path = sim::ResolveModel(app->mission->glider);
    }
    AgreeOrigins(o.origin_lat.has_value(), &*app->mission, &app->origin, &app->have_origin);
    app->waypoints = MissionWaypoints(*app->mission);
  }
  InitPlan();  // the automatic mode starts from --mission, or from nothing at the origin
  app->placement.map = app->map ? &*app->map : nullptr;
  app->placement.origin = app->origin;
  app->placement.group = kMapGroup;
  std::vector<std::string> roots = {sim::DataPath("models")};
  roots.insert(roots.end(), o.models_dirs.begin(), o.models_dirs.end());
  app->catalog = ListModels(roots);
  app->catalog.AddFile(o.model_path);

  std::vector<ScriptEvent> script;
  if (!o.script_path.empty()) {
    auto events = LoadInputScript(o.script_path, &error);
    if (!events) return Fail(error);
    script = std::move(*events);
  }
  app->session = Session::Create(o.model_path, o, app->placement,
                                 app->mission ? &*app->mission : nullptr, &error);
  if (!app->session) return Fail(error);
  if (o.view != "all") {
    const char* names[] = {"iso", "top", "xz", "xy"};
    for (int v = 0; v < kViews; ++v) {
      if (o.view == names[v]) app->ui.values().view = v + 1;
    }
  }
  app->ui.values().feedback = o.force_feedback;
  app->ui.values().xz_plane = o.xz_plane == "east" ? 1 : o.xz_plane == "north" ? 2 : 0;

  // the mapping (the keyboard's too) before any window, so that a bad file is exit 2 anywhere
  auto mapping = LoadMapping(o, &error);
  if (!mapping) return Fail(error);
  if (o.device == "keyboard") {
    app->input = MakePilotInput(o, std::move(*mapping), &error);
    if (!app->input || !app->input->CheckModel(app->session->model(), &error)) return Fail(error);
  }
  if (!glfwInit()) return Fail("cannot open a window (no display?)", 1);
  // devices after glfwInit: the gamepad reads GLFW's joystick state
  if (!app->input) {
    app->input = MakePilotInput(o, std::move(*mapping), &error);
    if (!app->input || !app->input->CheckModel(app->session->model(), &error)) {
      glfwTerminate();
      return Fail(error);
    }
  }
  app->window = glfwCreateWindow(o.width, o.height, "glider-viewer", nullptr, nullptr);
  if (!app->window) {
    glfwTerminate();
    return Fail("cannot create an OpenGL window", 1);
  }
  glfwMakeContextCurrent(app->window);
  glfwSwapInterval(o.frames > 0 ? 0 : 1);
  InstallCallbacks(app->window);

  mjv_defaultScene(&app->scn);
  mjv_defaultOption(&app->vopt);
  mjr_defaultContext(&app->con);
  MakeRendering();

  size_t next_event = 0;
  double last_time = glfwGetTime();
  double owed_s = 0;  // simulated time the clock owes the flight
  for (int frame = 0; !glfwWindowShouldClose(app->window); ++frame) {
    int w, h;
    glfwGetFramebufferSize(app->window, &w, &h);
    app->ui.Layout(&app->uistate, w, h);
    for (; next_event < script.size() && script[next_event].frame <= frame; ++next_event) {
      RunScriptEvent(script[next_event], h);
    }
    const bool last = o.frames > 0 && frame + 1 >= o.frames;
    if (last && o.click_x >= 0) {
      HandleButton(true, o.click_x, h - o.click_y);
      HandleButton(false, o.click_x, h - o.click_y);
    }
    if (app->restart) {
      app->restart = false;
      Restart();
    }
    Session& s = *app->session;
    if (app->reset) {
      app->reset = false;
      if (!s.Reset(&error)) {
        app->ui.values().run = 0;
        app->error_box = error;
      }
      CurrentToPanel();
      app->ui.values().manual = s.manual();  // a mission flies again from its start
      app->ui_stale = true;
    }

    // pilot input, then the simulation
    const double now = glfwGetTime();
    // a mission's flight software has the actuators until the pilot moves an input
    const bool yield = s.mission() && !s.manual();
    app->input->Update(s.model(), s.data(), o.frames > 0 ? 1.0 / 60 : now - last_time,
                       s.scheduled() || s.replaying(), yield);
    if (yield && app->input->touched()) SetManual(true);
    // grip and pad buttons: the centre (Falcon) or start (gamepad) button pauses, plus and
    // minus change the speed
    for (const std::string& b : app->input->TakeButtonPresses()) {
      if (b == "centre" || b == "start") HandleKey(GLFW_KEY_SPACE);
      if (b == "plus") HandleKey(GLFW_KEY_EQUAL);
      if (b == "minus") HandleKey(GLFW_KEY_MINUS);
    }
    const double wall_dt = now - last_time;
    last_time = now;
    int steps = app->steps_requested;
    app->steps_requested = 0;
    if (app->ui.values().run && o.steps_per_frame > 0) {
      steps += o.steps_per_frame;
    } else if (app->ui.values().run) {
      // real time (times the speed) by the wall clock, whatever the frame rate; after a stall
      // (a dragged window, a slow frame) it catches up at most a quarter of a second
      const double dt = s.model()->opt.timestep;
      owed_s += std::min(wall_dt, 0.25) * (1 << app->ui.values().speed_log2);
      const int n = static_cast<int>(owed_s / dt);
      owed_s -= n * dt;
      steps += n;
    } else {
      owed_s = 0;
    }
    if (steps > 0 && !s.Advance(steps, &error)) {
      app->ui.values().run = 0;  // the flight stays on screen; the box says when it failed
      app->error_box = error;
      std::fprintf(stderr, "glider-viewer: %s\n", error.c_str());
      app->ui_stale = true;
    }
    // the mission ended: paused there (Space flies on only by hand, R flies it again)
    if (s.mission_over() != app->mission_was_over) {
      app->mission_was_over = s.mission_over();
      if (app->mission_was_over && !s.manual()) {
        app->ui.values().run = 0;
        app->ui_stale = true;
      }
    }
    // a failed flight's data may be half-way through its last step: no contact forces from it,
    // and the grip is let go
    app->input->Feedback(s.model(), s.data(), s.glider(),
                         app->ui.values().feedback && s.failure().empty());

    // a click in the views, against the views as they were last drawn
    if (app->pick) {
      app->pick = false;
      for (int v = 0; v < kViews; ++v) {
        const mjrRect& r = app->view_rect[v];
        if (app->view_drawn[v] && app->pick_x >= r.left && app->pick_x < r.left + r.width &&
            app->pick_y >= r.bottom && app->pick_y < r.bottom + r.height) {
          s.marks().Pick(app->view_camera[v], r, app->pick_x, app->pick_y, 12);
        }
      }
    }

    mjr_setBuffer(mjFB_WINDOW, &app->con);
    mjr_rectangle({0, 0, w, h}, 0.1f, 0.1f, 0.15f, 1);
    const int ui_w = app->ui.width();
    const mjrRect views = {ui_w, 0, w - ui_w - kPanelWidth, h};
    DrawViews(views);
    FitPlanIfDue();
    DrawPanel({w - kPanelWidth, 0, kPanelWidth, h}, views);
    char status[240];
    std::snprintf(status, sizeof(status), "%s, %s\n%s",
                  app->ui.values().run ? "running" : "paused",
                  o.steps_per_frame > 0
                      ? (std::to_string(o.steps_per_frame) + " steps a frame").c_str()
                      : (std::to_string(1 << app->ui.values().speed_log2) + "x real time").c_str(),
                  s.scheduled()  ? "schedule drives the actuators"
                  : s.replaying() ? "replay"
                  : s.mission() && !s.manual()
                      ? (s.mission_over() ? "mission over: R flies it again, an input by hand"
                                          : "the mission flies the actuators: an input takes over")
                  : s.mission() ? ("MANUAL: " + DeviceStatus() + " (M: back to the mission)").c_str()
                                : DeviceStatus().c_str());
    // above the scale bars
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, {views.left, 36, views.width, views.height - 36},
                status, nullptr, &app->con);
    if (app->ui_stale) {
      app->ui.Update(&app->uistate, &app->con);
      app->ui_stale = false;
    }
    RefreshPanel();
    app->ui.Render(&app->uistate, &app->con);
    if (!app->error_box.empty()) DrawErrorBox(views, app->error_box, &app->con);

    if (frame == 0 && !o.ui_layout_path.empty()) app->layout_path = o.ui_layout_path;
    if (!app->layout_path.empty()) {
      if (!WriteLayout(app->layout_path, w, h, &error)) return Fail(error, 1);
      app->layout_path.clear();
    }
    if (app->screenshot || last) {
      const std::string path = app->screenshot_path.empty() ? o.screenshot : app->screenshot_path;
      if (!path.empty() && !SaveScreenshot(path, w, h, &error)) {
        std::fprintf(stderr, "glider-viewer: %s\n", error.c_str());
        if (last) return 1;
      }
      app->screenshot = false;
      app->screenshot_path.clear();
    }
    glfwSwapBuffers(app->window);
    glfwPollEvents();
    if (last) break;
  }
  int code = 0;
  if (app->session->logging() && !app->session->CloseLog(&error)) code = Fail(error, 1);
  app->input.reset();
  app->session.reset();
  mjv_freeScene(&app->scn);
  mjr_freeContext(&app->con);
  glfwDestroyWindow(app->window);
  glfwTerminate();
  return code;
}

}  // namespace glider::viewer

int main(int argc, char** argv) { return glider::viewer::Run(argc, argv); }
