// Building the panel and the rendering for a session, the current panel, and Restart.
#include "viewer/app.h"

#include <array>

namespace glider::viewer {

void CurrentToPanel() {
  const sim::CurrentSetPoint& c = app->session->current_target();
  app->ui.values().current[0] = c.mps;
  app->ui.values().current[1] = c.alpha_deg;
  app->ui.values().current[2] = c.beta_deg;
}

void PanelToCurrent() {
  // a new target, not opt.wind itself: the flight ramps the water to it
  const mjtNum* c = app->ui.values().current;
  std::string error;
  if (!app->session->SetCurrent({c[0], c[1], c[2]}, &error)) app->error_box = error;
}

std::string DeviceStatus() { return app->input ? app->input->Status() : "keyboard"; }

CurrentReadout PanelCurrent() {
  const sim::Flight& f = app->session->flight();
  CurrentReadout r;
  r.target = f.current_target();
  const std::array<double, 3> w = f.WaterVelocity();  // the ramp's present value, a file's
  r.acting = sim::CurrentSetPointOf(physics::Vec3(w[0], w[1], w[2]));
  r.source = f.HasScheduledCurrent() ? CurrentReadout::Source::kSchedule
             : f.has_ocean()         ? CurrentReadout::Source::kOceanFile
                                     : CurrentReadout::Source::kPanel;
  return r;
}

void RefreshPanel() {
  const std::string name = app->input ? app->input->DeviceName() : "keyboard";
  const std::string state = app->input ? app->input->DeviceState() : "";
  app->ui.Refresh(&app->uistate, &app->con, name, state, PanelCurrent());
}

void SetManual(bool manual) {
  Session& s = *app->session;
  if (!s.mission() || s.manual() == manual) return;
  s.SetManual(manual);
  app->ui.values().manual = manual;
  app->ui_stale = true;
}

void BuildUi() {
  Session& s = *app->session;
  app->ui.Build(s.model(), s.data(), s.glider(), app->catalog, s.mission() != nullptr,
                &app->plan.settings(), &app->con);
  // the keys' steps for this glider (the session's data is at its start, forward-computed)
  if (app->input) app->input->keyboard().set_steps(KeyStepsFor(s.model(), s.data(), s.glider()));
  app->ui.values().manual = s.manual();
  app->catalog.Locate(s.model_path(), &app->ui.values().glider, &app->ui.values().scene);
  CurrentToPanel();
  int w, h;
  glfwGetFramebufferSize(app->window, &w, &h);
  app->ui.Layout(&app->uistate, w, h);
  app->ui.Update(&app->uistate, &app->con);
  RefreshPanel();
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
  auto next = Session::Create(path, app->options, app->placement,
                              app->mission ? &*app->mission : nullptr, &error);
  if (!next) {
    app->error_box = "cannot restart:\n" + error;
    return;
  }
  if (app->input && !app->input->CheckModel(next->model(), &error)) {
    app->error_box = path + ": " + error;
    return;
  }
  InstallSession(std::move(next));
}

void InstallSession(std::unique_ptr<Session> next) {
  std::string error;
  if (app->session->logging()) {
    if (!app->session->CloseLog(&error)) app->error_box = error;
  }
  app->session = std::move(next);
  app->mission_was_over = false;
  app->options.log_path.clear();  // the log kept the flight it started with
  mjv_freeScene(&app->scn);
  mjr_freeContext(&app->con);
  MakeRendering();
}


}  // namespace glider::viewer
