// Drawing a frame: the views with their tracks, marks, scale bars and inset, the side panel,
// and the layout dump for tests.
#include "viewer/app.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "sim/output_file.h"
#include "viewer/overlays.h"
#include "viewer/png_writer.h"

namespace glider::viewer {

// the flown track, newest first so that a full scene drops the oldest part
static void AddTrack(double width, mjvScene* scn) {
  const float rgba[4] = {1.0f, 0.3f, 0.2f, 1};
  const auto& track = app->session->history().samples();
  for (size_t i = track.size(); i-- > 1 && scn->ngeom < scn->maxgeom;) {
    const auto& a = track[i - 1];
    const auto& b = track[i];
    const mjtNum from[3] = {a.east, a.north, -a.depth}, to[3] = {b.east, b.north, -b.depth};
    mjvGeom* geom = scn->geoms + scn->ngeom++;
    mjv_initGeom(geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
    mjv_connector(geom, mjGEOM_CAPSULE, width, from, to);
    geom->category = mjCAT_DECOR;
  }
}

void DrawViews(const mjrRect& area) {
  Session& s = *app->session;
  mjModel* m = s.model();
  const int choice = app->ui.values().view;
  const float zfar0 = m->vis.map.zfar;
  for (int v = 0; v < kViews; ++v) {
    const View view = static_cast<View>(v);
    app->view_drawn[v] = choice == 0 || choice == v + 1;
    if (!app->view_drawn[v]) continue;
    const mjrRect rect = ViewRect(view, choice == 0, area);
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    SetupCamera(view, s.glider().hull, &cam);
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
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect, ViewName(view), nullptr, &app->con);
    DrawScaleBar(rect, MetresPerPixel(app->scn.camera[0], cam.distance, rect.height),
                     &app->con);
    if (view == View::kTop && app->inset && !app->inset->empty() && app->have_origin &&
        rect.width > 2 * app->inset->width()) {
      app->inset->Draw(rect.left + rect.width - app->inset->width() - 8,
                       rect.bottom + rect.height - app->inset->height() - 8,
                       LocalToLatLon(app->origin, s.state().east, s.state().north), &app->con);
    }
  }
  m->vis.map.zfar = zfar0;
}

// the right panel: the state (top 42 %), the plots (the rest); the selected mark's state goes
// over the bottom-left corner of the views
void DrawPanel(const mjrRect& panel, const mjrRect& views) {
  Session& s = *app->session;
  const int plot_h = 58 * panel.height / 100;
  mjr_rectangle(panel, 0.05f, 0.05f, 0.08f, 1);
  std::optional<LatLonText> where;
  if (app->have_origin) {
    const LatLon ll = LocalToLatLon(app->origin, s.state().east, s.state().north);
    where = LatLonText{ll.lat_deg, ll.lon_deg};
  }
  std::string titles, values;
  StateText(s.state(), where, &titles, &values);
  const mjrRect state_rect = {panel.left, plot_h, panel.width, panel.height - plot_h};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, state_rect, titles.c_str(), values.c_str(), &app->con);
  if (const glider::sim::GliderState* mark = s.marks().selected()) {
    MarkText(*mark, &titles, &values);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {views.left, 40, views.width, views.height},
                titles.c_str(), values.c_str(), &app->con);
  }
  DrawPlots(s.history(), app->ui.values().plot, {panel.left, 0, panel.width, plot_h},
                &app->con);
}

std::string LayoutJson(int w, int h) {
  std::ostringstream out;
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
  // the chooser's glider and scene, by name ("" if out of range)
  const int g = app->ui.values().glider, sc = app->ui.values().scene;
  const auto name_at = [](const std::vector<std::string>& v, int i) {
    return i >= 0 && i < static_cast<int>(v.size()) ? v[i] : std::string();
  };
  const std::vector<std::string> chosen = {name_at(app->catalog.gliders, g),
                                           name_at(app->catalog.scenes, sc)};
  out << "{\n  \"model\": \"" << app->session->model_path() << "\",\n  \"time\": "
      << app->session->data()->time << ",\n  \"gliders\": "
      << quoted_list(app->catalog.gliders) << ",\n  \"scenes\": "
      << quoted_list(app->catalog.scenes) << ",\n  \"chosen\": " << quoted_list(chosen)
      << ",\n  \"error\": \""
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
  return out.str();
}

// through sim::OutputFile: never half a file, never a device node or symlink replaced
bool WriteLayout(const std::string& path, int w, int h, std::string* error) {
  return sim::OutputFile::WriteAll(path, LayoutJson(w, h), error);
}

bool SaveScreenshot(const std::string& path, int w, int h, std::string* error) {
  std::vector<unsigned char> rgb(static_cast<size_t>(3) * w * h);
  mjr_readPixels(rgb.data(), nullptr, {0, 0, w, h}, &app->con);
  return WritePng(path, rgb.data(), w, h, error);
}

// the scene, the GL context (the model's textures, the map among them), the locator inset and

}  // namespace glider::viewer
