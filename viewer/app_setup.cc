// Building the panel and the rendering for a session, the current panel, and Restart.
#include "viewer/app.h"

#include <cmath>

#include "plugin/physics/flow.h"
#include "plugin/physics/frames.h"

namespace glider::viewer {

namespace {
constexpr double kRad = M_PI / 180;
}  // namespace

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
  Session& s = *app->session;
  app->ui.Build(s.model(), s.data(), s.glider(), app->catalog, DeviceStatus(), &app->con);
  app->catalog.Locate(s.model_path(), &app->ui.values().glider, &app->ui.values().scene);
  CurrentToPanel();
  int w, h;
  glfwGetFramebufferSize(app->window, &w, &h);
  app->ui.Layout(&app->uistate, w, h);
  app->ui.Update(&app->uistate, &app->con);
}

// -- events: GLFW's callbacks and the input script both come through here

void MakeRendering() {
  mjv_makeScene(app->session->model(), &app->scn, 4000);
  mjr_makeContext(app->session->model(), &app->con, mjFONTSCALE_100);
  app->inset = std::make_unique<MapInset>(app->session->model(), app->placement.map, 160);
  BuildUi();
}

// a new session from the model chooser; the old one stays if the new model fails
void Restart() {
  const PanelValues& v = app->ui.values();
  const std::string path = app->catalog.PathFor(v.glider, v.scene);
  if (path.empty()) {
    app->error_box = "there is no " + app->catalog.scenes[v.scene] + " scene for " +
                     app->catalog.gliders[v.glider] + "\n(models/scenes/README.md adds one)";
    return;
  }
  std::string error;
  auto next = Session::Create(path, app->options, app->placement, &error);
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
  MakeRendering();
}


}  // namespace glider::viewer
