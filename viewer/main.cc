// glider-viewer: the pilot's simulator after López-Segovia et al. 2017, section 4. Four views of
// the glider (the top one over a georeferenced map), live plots, the numeric state, navigation
// marks, a control panel (set points, current, model chooser with Restart) and pilot input from
// the keyboard, the mouse or a device (gamepad, SpaceMouse, Falcon). A scripted mode (frames,
// input script, screenshot) runs it unattended for tests under Xvfb.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "plugin/physics/flow.h"
#include "plugin/physics/frames.h"
#include "viewer/app_devices.h"
#include "viewer/geo_map.h"
#include "viewer/input_script.h"
#include "viewer/map_inset.h"
#include "viewer/model_catalog.h"
#include "viewer/options.h"
#include "viewer/overlays.h"
#include "viewer/pilot_input.h"
#include "viewer/pilot_ui.h"
#include "viewer/png_writer.h"
#include "viewer/session.h"
#include "viewer/views.h"

namespace {

using glider::viewer::View;
namespace gv = glider::viewer;
constexpr int kViews = static_cast<int>(View::kCount);
constexpr int kPanelWidth = 320;  // the state, mark and plot panel on the right
constexpr int kMapGroup = 5;      // geom group of the map: drawn in the top view only
constexpr double kRad = M_PI / 180;

struct App {
  gv::ViewerOptions options;
  std::unique_ptr<gv::Session> session;
  gv::ModelCatalog catalog;
  gv::PilotUi ui;
  std::unique_ptr<gv::PilotInput> input;
  std::optional<gv::MapInfo> map;
  gv::GeoOrigin origin{0, 0};
  bool have_origin = false;
  gv::MapPlacement placement;
  GLFWwindow* window = nullptr;
  mjuiState uistate{};
  mjvScene scn;
  mjvOption vopt;
  mjrContext con;
  double zoom[kViews] = {1, 1, 1, 1};
  mjvGLCamera view_camera[kViews];
  mjrRect view_rect[kViews];
  bool view_drawn[kViews] = {};
  std::unique_ptr<gv::MapInset> inset;  // locator map in the top view
  std::string error_box;          // shown over the views until dismissed
  bool screenshot = false;
  std::string screenshot_path;
  std::string layout_path;         // the layout is written after this frame is drawn
  bool pick = false;              // a click in the views waits for the marks
  double pick_x = 0, pick_y = 0;  // framebuffer pixels, bottom-up
  int steps_requested = 0;        // single steps from the panel or the S key
  bool reset = false, restart = false;
};
App* app = nullptr;

int Fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "glider-viewer: %s\n", message.c_str());
  return code;
}

// -- the current panel <-> opt.wind (ENU), in the paper's (V_c, alpha_c, beta_c)
void CurrentToPanel() {
  const mjtNum* w = app->session->model()->opt.wind;
  const auto p = glider::physics::CurrentParameters(
      glider::physics::EnuToNed(glider::physics::Vec3(w[0], w[1], w[2])));
  app->ui.values().current[0] = p[0];
  app->ui.values().current[1] = p[1] / kRad;
  app->ui.values().current[2] = p[2] / kRad;
}

void PanelToCurrent() {
  const mjtNum* c = app->ui.values().current;
  const auto v = glider::physics::NedToEnu(
      glider::physics::CurrentNed(c[0], c[1] * kRad, c[2] * kRad));
  for (int i = 0; i < 3; ++i) app->session->model()->opt.wind[i] = v[i];
}

std::string DeviceStatus() { return app->input ? app->input->Status() : "keyboard"; }

void BuildUi() {
  gv::Session& s = *app->session;
  app->ui.Build(s.model(), s.data(), s.glider(), app->catalog, DeviceStatus(), &app->con);
  app->catalog.Locate(s.model_path(), &app->ui.values().glider, &app->ui.values().scene);
  CurrentToPanel();
  int w, h;
  glfwGetFramebufferSize(app->window, &w, &h);
  app->ui.Layout(&app->uistate, w, h);
  app->ui.Update(&app->uistate, &app->con);
}

// -- events: GLFW's callbacks and the input script both come through here

void UpdateMouseRect() {
  mjuiState& st = app->uistate;
  st.mouserect = mjr_findRect(static_cast<int>(std::lround(st.x)), static_cast<int>(std::lround(st.y)),
                              st.nrect - 1, st.rect + 1) + 1;
}

void HandleAction(gv::PanelAction action) {
  switch (action) {
    case gv::PanelAction::kStep: ++app->steps_requested; break;
    case gv::PanelAction::kReset: app->reset = true; break;
    case gv::PanelAction::kRestart: app->restart = true; break;
    case gv::PanelAction::kCurrentChanged: PanelToCurrent(); break;
    default: break;
  }
}

void HandleKey(int key) {
  gv::PanelValues& v = app->ui.values();
  if (!app->error_box.empty()) {
    if (key == GLFW_KEY_ENTER || key == GLFW_KEY_ESCAPE || key == GLFW_KEY_SPACE) {
      app->error_box.clear();
    }
    return;
  }
  if (app->input && app->input->keyboard().OnKey(key)) return;
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(app->window, 1); break;
    case GLFW_KEY_SPACE: v.run = !v.run; break;
    case GLFW_KEY_S: ++app->steps_requested; v.run = 0; break;
    case GLFW_KEY_R: app->reset = true; break;
    case GLFW_KEY_TAB: app->ui.set_hidden(!app->ui.hidden()); break;
    case GLFW_KEY_0: v.view = 0; break;
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4:
      v.view = key - GLFW_KEY_0;
      break;
    case GLFW_KEY_F12: app->screenshot = true; break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: v.speed_log2 = std::min(10, v.speed_log2 + 1); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: v.speed_log2 = std::max(0, v.speed_log2 - 1); break;
    default: return;
  }
  app->ui.Update(&app->uistate, &app->con);  // radio, slider and select follow
}

// (x, y): framebuffer pixels, bottom-up
void HandleButton(bool press, double x, double y) {
  mjuiState& st = app->uistate;
  st.dx = x - st.x;
  st.dy = y - st.y;
  st.x = x;
  st.y = y;
  st.left = press;
  st.button = mjBUTTON_LEFT;
  UpdateMouseRect();
  if (press) {
    st.type = mjEVENT_PRESS;
    st.doubleclick = 0;
    st.buttontime = glfwGetTime();
    st.dragrect = st.mouserect;
    st.dragbutton = mjBUTTON_LEFT;
    if (!app->error_box.empty()) {
      app->error_box.clear();
      st.dragrect = 0;
      return;
    }
  } else {
    st.type = mjEVENT_RELEASE;
  }
  if (app->ui.OwnsMouse(&st)) {
    HandleAction(app->ui.Event(&st, &app->con));
  } else if (press) {
    app->pick = true;
    app->pick_x = x;
    app->pick_y = y;
  }
  if (!press) st.dragrect = st.dragbutton = 0;
}

// the right button: the mouse stick, over the views
void HandleRightButton(bool press, double x, double y) {
  if (!app->input) return;
  if (!press) {
    app->input->mouse().Release();
  } else if (x >= app->ui.width()) {
    app->input->mouse().Press(x, y);
  }
}

void HandleMove(double x, double y) {
  mjuiState& st = app->uistate;
  if (app->input && app->input->mouse().held()) app->input->mouse().Move(x, y);
  if (!st.left) return;
  st.dx = x - st.x;
  st.dy = y - st.y;
  st.x = x;
  st.y = y;
  st.type = mjEVENT_MOVE;
  UpdateMouseRect();
  if (app->ui.OwnsMouse(&st)) HandleAction(app->ui.Event(&st, &app->con));
}

void HandleScroll(double x, double y, double dy) {
  mjuiState& st = app->uistate;
  st.x = x;
  st.y = y;
  st.sx = 0;
  st.sy = dy;
  st.type = mjEVENT_SCROLL;
  UpdateMouseRect();
  if (st.mouserect == 1 && !app->ui.hidden()) {
    app->ui.Event(&st, &app->con);
    return;
  }
  for (int v = 0; v < kViews; ++v) {
    const mjrRect& r = app->view_rect[v];
    if (app->view_drawn[v] && x >= r.left && x < r.left + r.width && y >= r.bottom &&
        y < r.bottom + r.height) {
      // a notch zooms 20 %; the top view goes out far enough to see the whole map
      app->zoom[v] = std::clamp(app->zoom[v] * std::pow(0.8, dy), 0.05, 2e5);
    }
  }
}

// GLFW gives screen coordinates, top-down; the framebuffer may be denser
void CursorToFramebuffer(double* x, double* y) {
  int fw, fh, ww, wh;
  glfwGetFramebufferSize(app->window, &fw, &fh);
  glfwGetWindowSize(app->window, &ww, &wh);
  *x *= static_cast<double>(fw) / std::max(1, ww);
  *y = fh - *y * static_cast<double>(fh) / std::max(1, wh);
}

void OnKey(GLFWwindow*, int key, int, int action, int) {
  if (action != GLFW_RELEASE) HandleKey(key);
}
void OnButton(GLFWwindow* w, int button, int action, int) {
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  CursorToFramebuffer(&x, &y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) HandleButton(action == GLFW_PRESS, x, y);
  if (button == GLFW_MOUSE_BUTTON_RIGHT) HandleRightButton(action == GLFW_PRESS, x, y);
}
void OnMove(GLFWwindow*, double x, double y) {
  CursorToFramebuffer(&x, &y);
  HandleMove(x, y);
}
void OnScroll(GLFWwindow* w, double, double dy) {
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  CursorToFramebuffer(&x, &y);
  HandleScroll(x, y, dy);
}

// script events use top-left window pixels (as screenshots show them)
void RunScriptEvent(const gv::ScriptEvent& e, int height) {
  const double y = height - e.y;
  switch (e.type) {
    case gv::ScriptEvent::Type::kKey: HandleKey(e.key); break;
    case gv::ScriptEvent::Type::kClick:
      HandleButton(true, e.x, y);
      HandleButton(false, e.x, y);
      break;
    case gv::ScriptEvent::Type::kDrag:
      HandleButton(true, e.x, y);
      HandleMove(e.x2, height - e.y2);
      HandleButton(false, e.x2, height - e.y2);
      break;
    case gv::ScriptEvent::Type::kRightPress: HandleRightButton(true, e.x, y); break;
    case gv::ScriptEvent::Type::kMove: HandleMove(e.x, y); break;
    case gv::ScriptEvent::Type::kRightRelease: HandleRightButton(false, 0, 0); break;
    case gv::ScriptEvent::Type::kScroll: HandleScroll(e.x, y, e.dy); break;
    case gv::ScriptEvent::Type::kLayout: app->layout_path = e.path; break;
    case gv::ScriptEvent::Type::kScreenshot:
      app->screenshot = true;
      app->screenshot_path = e.path;
      break;
  }
}

// -- drawing

void AddTrack(double width, mjvScene* scn) {
  const float rgba[4] = {1.0f, 0.3f, 0.2f, 1};
  const auto& track = app->session->track();
  for (size_t i = 1; i < track.size() && scn->ngeom < scn->maxgeom; ++i) {
    const auto& a = track[i - 1].second;
    const auto& b = track[i].second;
    const mjtNum from[3] = {a.east, a.north, -a.depth}, to[3] = {b.east, b.north, -b.depth};
    mjvGeom* geom = scn->geoms + scn->ngeom++;
    mjv_initGeom(geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
    mjv_connector(geom, mjGEOM_CAPSULE, width, from, to);
    geom->category = mjCAT_DECOR;
  }
}

void DrawViews(const mjrRect& area) {
  gv::Session& s = *app->session;
  mjModel* m = s.model();
  const int choice = app->ui.values().view;
  const float zfar0 = m->vis.map.zfar;
  for (int v = 0; v < kViews; ++v) {
    const View view = static_cast<View>(v);
    app->view_drawn[v] = choice == 0 || choice == v + 1;
    if (!app->view_drawn[v]) continue;
    const mjrRect rect = gv::ViewRect(view, choice == 0, area);
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    gv::SetupCamera(view, s.glider().hull, &cam);
    cam.distance *= app->zoom[v];
    // far views need the far plane beyond the camera, and the map only belongs under the top one
    m->vis.map.zfar = std::max(zfar0, static_cast<float>(4 * cam.distance / m->stat.extent));
    app->vopt.geomgroup[kMapGroup] = view == View::kTop;
    mjv_updateScene(m, s.data(), &app->vopt, nullptr, &cam, mjCAT_ALL, &app->scn);
    // plan and side views gain nothing from shadows and reflections, which cost the most in
    // software rendering
    app->scn.flags[mjRND_SHADOW] = app->scn.flags[mjRND_REFLECTION] = view == View::kIsometric;
    AddTrack(view == View::kIsometric ? 0.01 : 0.004 * cam.distance, &app->scn);
    s.marks().Draw(view == View::kIsometric ? 0.15 : 0.012 * cam.distance, &app->scn);
    mjr_render(rect, &app->scn, &app->con);
    app->view_camera[v] = app->scn.camera[0];
    app->view_rect[v] = rect;
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect, gv::ViewName(view), nullptr, &app->con);
    gv::DrawScaleBar(rect, gv::MetresPerPixel(app->scn.camera[0], cam.distance, rect.height),
                     &app->con);
    if (view == View::kTop && app->inset && !app->inset->empty() && app->have_origin &&
        rect.width > 2 * app->inset->width()) {
      app->inset->Draw(rect.left + rect.width - app->inset->width() - 8,
                       rect.bottom + rect.height - app->inset->height() - 8,
                       gv::LocalToLatLon(app->origin, s.state().east, s.state().north), &app->con);
    }
  }
  m->vis.map.zfar = zfar0;
}

// the right panel: the state (top 42 %), the plots (the rest); the selected mark's state goes
// over the bottom-left corner of the views
void DrawPanel(const mjrRect& panel, const mjrRect& views) {
  gv::Session& s = *app->session;
  const int plot_h = 58 * panel.height / 100;
  mjr_rectangle(panel, 0.05f, 0.05f, 0.08f, 1);
  std::optional<gv::LatLonText> where;
  if (app->have_origin) {
    const gv::LatLon ll = gv::LocalToLatLon(app->origin, s.state().east, s.state().north);
    where = gv::LatLonText{ll.lat_deg, ll.lon_deg};
  }
  std::string titles, values;
  gv::StateText(s.state(), where, &titles, &values);
  const mjrRect state_rect = {panel.left, plot_h, panel.width, panel.height - plot_h};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, state_rect, titles.c_str(), values.c_str(), &app->con);
  if (const glider::sim::GliderState* mark = s.marks().selected()) {
    gv::MarkText(*mark, &titles, &values);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {views.left, 40, views.width, views.height},
                titles.c_str(), values.c_str(), &app->con);
  }
  gv::DrawPlots(s.history(), app->ui.values().plot, {panel.left, 0, panel.width, plot_h},
                &app->con);
}

bool WriteLayout(const std::string& path, int w, int h) {
  const std::string tmp = path + ".partial";
  std::ofstream out(tmp);
  auto rect = [&](const mjrRect& r, bool top_left) {  // -> [x, y from the top, width, height]
    const int top = top_left ? r.bottom : h - r.bottom - r.height;
    return "[" + std::to_string(r.left) + ", " + std::to_string(top) + ", " +
           std::to_string(r.width) + ", " + std::to_string(r.height) + "]";
  };
  auto quoted_list = [](const std::vector<std::string>& items) {
    std::string s = "[";
    for (size_t i = 0; i < items.size(); ++i) s += (i ? ", \"" : "\"") + items[i] + "\"";
    return s + "]";
  };
  out << "{\n  \"model\": \"" << app->session->model_path() << "\",\n  \"time\": "
      << app->session->data()->time << ",\n  \"gliders\": "
      << quoted_list(app->catalog.gliders) << ",\n  \"scenes\": "
      << quoted_list(app->catalog.scenes) << ",\n  \"error\": \""
      << (app->error_box.empty() ? "" : "shown") << "\",\n  \"device\": \"" << DeviceStatus()
      << "\",\n  \"force_n\": [" << app->input->last_force()[0] << ", "
      << app->input->last_force()[1] << ", " << app->input->last_force()[2]
      << "],\n  \"window\": [" << w << ", " << h
      << "],\n  \"panel_width\": " << kPanelWidth
      << ",\n  \"ui_width\": " << app->ui.width() << ",\n  \"views\": {";
  const char* names[] = {"iso", "top", "xz", "xy"};
  bool first = true;
  for (int v = 0; v < kViews; ++v) {
    if (!app->view_drawn[v]) continue;
    out << (first ? "" : ",") << "\n    \"" << names[v] << "\": " << rect(app->view_rect[v], false);
    first = false;
  }
  out << "\n  },\n  \"ui\": {";
  first = true;
  for (const auto& [name, r] : app->ui.ItemRects(h)) {
    out << (first ? "" : ",") << "\n    \"" << name << "\": " << rect(r, true);
    first = false;
  }
  out << "\n  }\n}\n";
  out.close();
  if (!out) return false;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

bool SaveScreenshot(const std::string& path, int w, int h) {
  std::vector<unsigned char> rgb(static_cast<size_t>(3) * w * h);
  mjr_readPixels(rgb.data(), nullptr, {0, 0, w, h}, &app->con);
  return gv::WritePng(path, rgb.data(), w, h);
}

// a new session from the model chooser; the old one stays if the new model fails
void Restart() {
  const gv::PanelValues& v = app->ui.values();
  const std::string path = app->catalog.PathFor(v.glider, v.scene);
  if (path.empty()) {
    app->error_box = "there is no " + app->catalog.scenes[v.scene] + " scene for " +
                     app->catalog.gliders[v.glider] + "\n(models/scenes/README.md adds one)";
    return;
  }
  std::string error;
  auto next = gv::Session::Create(path, app->options, app->placement, &error);
  if (!next) {
    app->error_box = "cannot restart:\n" + error;
    return;
  }
  if (app->input && !app->input->CheckModel(next->model(), &error)) {
    app->error_box = path + ": " + error;
    return;
  }
  if (app->session->logging()) {
    if (!app->session->CloseLog(&error)) app->error_box = error;
  }
  app->session = std::move(next);
  app->options.log_path.clear();  // the log kept the flight it started with
  mjv_freeScene(&app->scn);
  mjr_freeContext(&app->con);
  mjv_makeScene(app->session->model(), &app->scn, 4000);
  mjr_makeContext(app->session->model(), &app->con, mjFONTSCALE_100);
  app->inset = std::make_unique<gv::MapInset>(app->session->model(), app->placement.map, 160);
  BuildUi();
}

}  // namespace

int main(int argc, char** argv) {
  App the_app;
  app = &the_app;
  std::string error;
  bool help = false;
  auto parsed = gv::ParseOptions(argc, argv, &help, &error);
  if (help) {
    std::fputs(gv::Usage(), stdout);
    return 0;
  }
  if (!parsed) return Fail(error);
  app->options = *parsed;
  gv::ViewerOptions& o = app->options;

  // the map, its origin, and the models the chooser lists
  const std::string source_dir = GLIDER_SOURCE_DIR;
  if (o.map_path.empty()) o.map_path = gv::DefaultMapPath();
  if (o.map_path != "none") {
    app->map = gv::LoadMapInfo(o.map_path, &error);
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
  app->placement.map = app->map ? &*app->map : nullptr;
  app->placement.origin = app->origin;
  app->placement.group = kMapGroup;
  app->catalog = gv::ListModels(o.models_dir.empty() ? source_dir + "/models" : o.models_dir);

  std::vector<gv::ScriptEvent> script;
  if (!o.script_path.empty()) {
    auto events = gv::LoadInputScript(o.script_path, &error);
    if (!events) return Fail(error);
    script = std::move(*events);
  }
  app->session = gv::Session::Create(o.model_path, o, app->placement, &error);
  if (!app->session) return Fail(error);
  if (o.view != "all") {
    const char* names[] = {"iso", "top", "xz", "xy"};
    for (int v = 0; v < kViews; ++v) {
      if (o.view == names[v]) app->ui.values().view = v + 1;
    }
  }
  app->ui.values().feedback = o.force_feedback;

  if (!glfwInit()) return Fail("cannot open a window (no display?)", 1);
  // devices after glfwInit: the gamepad reads GLFW's joystick state
  app->input = gv::MakePilotInput(o, &error);
  if (!app->input || !app->input->CheckModel(app->session->model(), &error)) {
    glfwTerminate();
    return Fail(error);
  }
  app->window = glfwCreateWindow(o.width, o.height, "glider-viewer", nullptr, nullptr);
  if (!app->window) {
    glfwTerminate();
    return Fail("cannot create an OpenGL window", 1);
  }
  glfwMakeContextCurrent(app->window);
  glfwSwapInterval(o.frames > 0 ? 0 : 1);
  glfwSetKeyCallback(app->window, OnKey);
  glfwSetMouseButtonCallback(app->window, OnButton);
  glfwSetCursorPosCallback(app->window, OnMove);
  glfwSetScrollCallback(app->window, OnScroll);

  mjv_defaultScene(&app->scn);
  mjv_defaultOption(&app->vopt);
  mjr_defaultContext(&app->con);
  mjv_makeScene(app->session->model(), &app->scn, 4000);
  mjr_makeContext(app->session->model(), &app->con, mjFONTSCALE_100);
  app->inset = std::make_unique<gv::MapInset>(app->session->model(), app->placement.map, 160);
  BuildUi();

  size_t next_event = 0;
  double last_time = glfwGetTime();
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
    gv::Session& s = *app->session;
    if (app->reset) {
      app->reset = false;
      s.Reset();
      CurrentToPanel();
      app->ui.Update(&app->uistate, &app->con);
    }

    // pilot input, then the simulation
    const double now = glfwGetTime();
    app->input->Update(s.model(), s.data(), o.frames > 0 ? 1.0 / 60 : now - last_time,
                       s.scheduled() || s.replaying());
    // grip and pad buttons: the centre (Falcon) or start (gamepad) button pauses, plus and
    // minus change the speed
    for (const std::string& b : app->input->TakeButtonPresses()) {
      if (b == "centre" || b == "start") HandleKey(GLFW_KEY_SPACE);
      if (b == "plus") HandleKey(GLFW_KEY_EQUAL);
      if (b == "minus") HandleKey(GLFW_KEY_MINUS);
    }
    last_time = now;
    const int real_time =
        std::max(1, static_cast<int>(std::lround(1 / (60 * s.model()->opt.timestep))));
    int steps = app->steps_requested;
    app->steps_requested = 0;
    if (app->ui.values().run) {
      steps += o.steps_per_frame > 0 ? o.steps_per_frame : real_time << app->ui.values().speed_log2;
    }
    if (steps > 0 && !s.Advance(steps, &error)) {
      app->ui.values().run = 0;  // the flight stays on screen; the box says when it failed
      app->error_box = error;
      std::fprintf(stderr, "glider-viewer: %s\n", error.c_str());
      app->ui.Update(&app->uistate, &app->con);
    }
    app->input->Feedback(s.model(), s.data(), s.glider(), app->ui.values().feedback);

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
    DrawPanel({w - kPanelWidth, 0, kPanelWidth, h}, views);
    char status[160];
    std::snprintf(status, sizeof(status), "%s, %s\n%s",
                  app->ui.values().run ? "running" : "paused",
                  o.steps_per_frame > 0
                      ? (std::to_string(o.steps_per_frame) + " steps a frame").c_str()
                      : (std::to_string(1 << app->ui.values().speed_log2) + "x real time").c_str(),
                  s.scheduled() ? "schedule drives the actuators"
                                : s.replaying() ? "replay" : DeviceStatus().c_str());
    // above the scale bars
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, {views.left, 36, views.width, views.height - 36},
                status, nullptr, &app->con);
    app->ui.Refresh(&app->uistate, &app->con, DeviceStatus());
    app->ui.Render(&app->uistate, &app->con);
    if (!app->error_box.empty()) gv::DrawErrorBox(views, app->error_box, &app->con);

    if (frame == 0 && !o.ui_layout_path.empty()) app->layout_path = o.ui_layout_path;
    if (!app->layout_path.empty()) {
      if (!WriteLayout(app->layout_path, w, h)) return Fail("cannot write " + app->layout_path, 1);
      app->layout_path.clear();
    }
    if (app->screenshot || last) {
      const std::string path = app->screenshot_path.empty() ? o.screenshot : app->screenshot_path;
      if (!path.empty() && !SaveScreenshot(path, w, h)) {
        std::fprintf(stderr, "glider-viewer: cannot write %s\n", path.c_str());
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
