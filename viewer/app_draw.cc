// Drawing a frame: the views with their tracks, marks, scale bars and inset, the side panel,
// and the layout dump for tests.
#include "viewer/app.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "sim/output_file.h"
#include "viewer/glider_symbol.h"
#include "viewer/overlays.h"
#include "viewer/png_writer.h"
#include "viewer/water_view.h"

namespace glider::viewer {

// the flown track, newest first so that a full scene drops the oldest part; a long one thinned
// evenly to at most 1500 pieces
static void AddTrack(double width, mjvScene* scn) {
  const float rgba[4] = {1.0f, 0.3f, 0.2f, 1};
  const auto& track = app->session->track();
  const size_t stride = std::max<size_t>(1, (track.size() + 1499) / 1500);
  for (size_t i = track.size() - 1; i >= stride && i < track.size() && scn->ngeom < scn->maxgeom;
       i -= stride) {
    const auto& a = track[i - stride];
    const auto& b = track[i];
    const mjtNum from[3] = {a.east, a.north, -a.depth}, to[3] = {b.east, b.north, -b.depth};
    mjvGeom* geom = scn->geoms + scn->ngeom++;
    mjv_initGeom(geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
    mjv_connector(geom, mjGEOM_CAPSULE, width, from, to);
    geom->category = mjCAT_DECOR;
  }
}

// a mission's marks: its waypoints with their capture circles on the surface (yellow) and the
// glider's believed (dead-reckoned) position at its depth (blue), beside the true one
static void AddMissionMarks(double radius, mjvScene* scn) {
  const Session& s = *app->session;
  const sim::mission::MissionFlight* f = s.mission();
  if (!f) return;
  auto add = [&](int type, const mjtNum size[3], const mjtNum pos[3], const float rgba[4]) {
    if (scn->ngeom >= scn->maxgeom) return;
    mjvGeom* g = scn->geoms + scn->ngeom++;
    mjv_initGeom(g, type, size, pos, nullptr, rgba);
    g->category = mjCAT_DECOR;
  };
  // the top view shows nothing above the sea surface (a plane): the marks lie just under it
  const float circle[4] = {1, 0.85f, 0.1f, 0.35f}, pin[4] = {1, 0.85f, 0.1f, 1},
              active[4] = {0.1f, 1, 0.3f, 1}, believed[4] = {0.2f, 0.55f, 1, 1};
  const int goto_active = f->state().waypoint;
  for (const WaypointMark& w : app->waypoints) {
    const double half = 0.02 + 0.1 * radius;
    const mjtNum disc[3] = {w.radius, w.radius, half};
    const mjtNum at[3] = {w.east, w.north, -half - 0.01};
    add(mjGEOM_CYLINDER, disc, at, circle);
    const mjtNum dot[3] = {2 * radius, 2 * radius, 2 * radius};
    const mjtNum under[3] = {w.east, w.north, -2 * radius - 0.01};
    add(mjGEOM_SPHERE, dot, under, w.index == goto_active ? active : pin);
  }
  const sim::mission::MissionState& m = f->state();
  const mjtNum dot[3] = {1.5 * radius, 1.5 * radius, 1.5 * radius};
  const mjtNum at[3] = {m.dr.east, m.dr.north, -std::max(s.state().depth, 1.5 * radius + 0.01)};
  add(mjGEOM_SPHERE, dot, at, believed);
}

// the xz view's rightward compass direction: fixed, or the track's over its last five minutes
// (steady through a yo's heading wobble; the glider's heading until it has moved 5 m)
static double XzRightDeg(XzPlane plane) {
  if (plane == XzPlane::kEast) return 90;
  if (plane == XzPlane::kNorth) return 0;
  const auto& track = app->session->history().samples();
  const sim::GliderState& now = app->session->state();
  if (!track.empty()) {
    const auto& then = track[track.size() > 300 ? track.size() - 300 : 0];
    const double de = now.east - then.east, dn = now.north - then.north;
    if (std::hypot(de, dn) > 5) return std::atan2(de, dn) * 180 / M_PI;
  }
  return now.heading_deg;
}

// made once per model: the seabed's profile and contours, the current's sampler
static void EnsureOceanDecor(const mjModel* m) {
  if (app->ocean_model == m) return;
  app->ocean_model = m;
  double surface_z = 0;
  SurfaceHeight(m, app->session->data(), &surface_z);
  app->seabed = std::make_unique<SeabedView>(m, surface_z);
  app->current = std::make_unique<CurrentField>(m, app->session->glider().instance);
}

// the top view's current arrows: a 5 x 5 lattice a round spacing apart at the glider's depth,
// the strongest as long as 0.8 of the spacing (the text under the view says its speed)
static void AddTopCurrent(const mjvGLCamera& gl, const mjrRect& rect, double mpp, double z,
                          mjvScene* scn, double* max_speed) {
  Session& s = *app->session;
  const double spacing = NiceStepAtLeast(mpp * rect.height / 5);
  const auto arrows = CurrentGrid(app->current.get(), s.model(), s.data(), s.state().east,
                                  s.state().north, s.state().depth, spacing, 5);
  *max_speed = 0;
  for (const CurrentArrow& a : arrows) {
    *max_speed = std::max(*max_speed, std::hypot(a.v_east, a.v_north));
  }
  const double per_mps = 0.8 * spacing / std::max(*max_speed, 1e-3);
  AddCurrentArrows(arrows, z, per_mps, 4 * mpp, scn);
  app->arrow_px.clear();
  for (const CurrentArrow& a : arrows) {
    if (per_mps * std::hypot(a.v_east, a.v_north) < 2 * mpp) continue;
    double from[3], to[3], p0[2], p1[2];
    ArrowEnds(a, z, per_mps, from, to);
    WorldToPixel(gl, rect, from, p0);
    WorldToPixel(gl, rect, to, p1);
    app->arrow_px.push_back({p0[0], p0[1], p1[0], p1[1]});
  }
}

void DrawViews(const mjrRect& area) {
  Session& s = *app->session;
  mjModel* m = s.model();
  mjData* d = s.data();
  EnsureOceanDecor(m);
  const int choice = app->ui.values().view;
  const float zfar0 = m->vis.map.zfar;
  double surface_z = std::nan("");
  SurfaceHeight(m, d, &surface_z);
  const XzPlane plane = static_cast<XzPlane>(app->ui.values().xz_plane);
  app->xz_right_deg = XzRightDeg(plane);
  const int hull = s.glider().hull;
  const double glider[3] = {d->xpos[3 * hull], d->xpos[3 * hull + 1], d->xpos[3 * hull + 2]};
  const double nose[3] = {d->xmat[9 * hull], d->xmat[9 * hull + 3], d->xmat[9 * hull + 6]};
  app->contour_segments = 0;
  for (int v = 0; v < kViews; ++v) {
    const View view = static_cast<View>(v);
    app->view_drawn[v] = choice == 0 || choice == v + 1;
    if (!app->view_drawn[v]) continue;
    const mjrRect rect = ViewRect(view, choice == 0, area);
    const bool iso = view == View::kIsometric, plan = view == View::kTop || view == View::kPlanXY;
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    SetupCamera(view, hull, &cam, app->xz_right_deg);
    cam.distance *= app->zoom[v];
    // far views need the far plane beyond the camera (plan views: to a seabed far under the
    // glider), and the map only belongs under the top one
    const double far_m = iso ? cam.distance + 100 : plan ? 2000 + 2 * cam.distance
                                                         : 4 * cam.distance;
    m->vis.map.zfar = std::max(zfar0, static_cast<float>(far_m / m->stat.extent));
    app->vopt.geomgroup[kMapGroup] = view == View::kTop;
    mjv_updateScene(m, d, &app->vopt, nullptr, &cam, mjCAT_ALL, &app->scn);
    // plan and side views gain nothing from shadows and reflections, which cost the most in
    // software rendering
    app->scn.flags[mjRND_SHADOW] = app->scn.flags[mjRND_REFLECTION] = iso;
    const mjvGLCamera gl = app->scn.camera[0];
    const double mpp = MetresPerPixel(gl, cam.distance, rect.height);
    // how far ahead of the GL camera the glider is (an orthographic camera stands a fixed way
    // from its focus whatever the zoom: MuJoCo scales its frustum instead)
    const double focus = (glider[0] - gl.pos[0]) * gl.forward[0] +
                         (glider[1] - gl.pos[1]) * gl.forward[1] +
                         (glider[2] - gl.pos[2]) * gl.forward[2];
    const double cam_depth = std::isfinite(surface_z) ? surface_z - gl.pos[2] : -gl.pos[2];
    SetWaterFog(WaterAt(cam_depth), iso, &app->scn);
    AddWaterDecor(gl, rect, focus, surface_z, &app->scn);
    LetLightThroughSurface(m, &app->scn);
    if (view == View::kSideXZ) app->seabed->AddProfile(m, d, gl, rect, focus, &app->scn);
    // the plan views' lines lie between the camera and the glider: nothing hides them
    const double over = glider[2] + 0.5 * focus;
    if (plan) app->contour_segments += app->seabed->AddContours(gl, rect, 1.5 * mpp, over, &app->scn);
    double max_speed = 0;
    if (view == View::kTop) AddTopCurrent(gl, rect, mpp, over, &app->scn, &max_speed);
    AddMissionMarks(iso ? 0.15 : 0.012 * cam.distance, &app->scn);
    AddPlanGeoms(view, iso ? 0.03 : mpp, &app->scn);  // sized in pixels in the plan views
    AddTrack(iso ? 0.01 : 0.004 * cam.distance, &app->scn);
    // marks every 25 m of track: at most 4 pixels across in the plan and side views, so that
    // at a map's scale they do not hide the track
    s.marks().Draw(iso ? 0.15 : std::min(0.012 * cam.distance, 4 * mpp), &app->scn);
    if (!iso) AddGliderSymbol(gl, glider, nose, mpp, 0.4 * focus, &app->scn);
    mjr_render(rect, &app->scn, &app->con);
    FillWaterBackground(gl, rect, surface_z, s.state().depth);
    SetWaterFog({}, false, &app->scn);  // the overlays and the next view draw without it
    app->view_camera[v] = app->scn.camera[0];
    app->view_rect[v] = rect;
    DrawPlanLabels(view, rect);
    WorldToPixel(gl, rect, glider, app->glider_px[v]);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect,
                ViewName(view, plane, app->xz_right_deg).c_str(), nullptr, &app->con);
    DrawScaleBar(rect, mpp, &app->con);
    app->ticks[v] = {};
    if (view == View::kSideXZ || view == View::kPlanXY) {
      // the xz view: along its plane and depth down; the xy view: east and north
      const bool side = view == View::kSideXZ;
      const double r = app->xz_right_deg * M_PI / 180;
      const AxisFrame axes = side ? AxisFrame{{std::sin(r), std::cos(r), 0}, {0, 0, 1}, -1}
                                  : AxisFrame{{1, 0, 0}, {0, 1, 0}, 1};
      app->ticks[v] = ComputeTicks(gl, rect, axes);
      DrawTicks(rect, app->ticks[v], &app->con);
    }
    if (view == View::kTop) {
      char legend[96];
      std::snprintf(legend, sizeof(legend), "current at %.0f m: longest arrow %.2f m/s",
                    std::fabs(s.state().depth), max_speed);
      if (app->seabed->contour_step() > 0) {
        std::snprintf(legend + std::strlen(legend), sizeof(legend) - std::strlen(legend),
                      "\ndepth contours every %s", FormatDistance(app->seabed->contour_step()).c_str());
      }
      // over the scale bar (the bottom right is the status line's, the top right the inset's)
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {rect.left, rect.bottom + 30, rect.width, 60},
                  legend, nullptr, &app->con);
    }
    if (view == View::kTop && app->inset && !app->inset->empty() && app->have_origin &&
        rect.width > 2 * app->inset->width()) {
      std::vector<InsetMark> marks;
      if (const sim::mission::MissionFlight* f = s.mission()) {
        for (const WaypointMark& w : app->waypoints) {
          marks.push_back({w.position, {1, 0.85f, 0.1f}, 5});
        }
        marks.push_back({{f->state().dr_lat, f->state().dr_lon}, {0.2f, 0.55f, 1}, 7});
      }
      app->inset->Draw(rect.left + rect.width - app->inset->width() - 8,
                       rect.bottom + rect.height - app->inset->height() - 8,
                       LocalToLatLon(app->origin, s.state().east, s.state().north), &app->con,
                       marks);
    }
  }
  m->vis.map.zfar = zfar0;
}

// the right panel: the state (top 42 %), the plots (the rest); the selected mark's state goes
// over the bottom-left corner of the views
// who flies a mission, at the top of the side panel: green the flight software, orange the
// pilot, grey a mission over
mjrRect BannerRect(const mjrRect& panel) {
  return {panel.left + 4, panel.bottom + panel.height - kBannerHeight - 4, panel.width - 8,
          kBannerHeight};
}

static void DrawBanner(const mjrRect& panel) {
  const sim::mission::MissionFlight* f = app->session->mission();
  if (!f) return;
  float rgb[3] = {0.1f, 0.45f, 0.15f};
  if (f->manual()) {
    rgb[0] = 0.85f, rgb[1] = 0.42f, rgb[2] = 0.02f;
  } else if (f->aborted()) {
    rgb[0] = 0.6f, rgb[1] = 0.08f, rgb[2] = 0.08f;
  } else if (f->done()) {
    rgb[0] = rgb[1] = rgb[2] = 0.35f;
  }
  std::string text = WhoFlies(*f);
  constexpr size_t kMax = 34;  // what fits the panel's width
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  mjr_label(BannerRect(panel), mjFONT_NORMAL, text.c_str(), rgb[0], rgb[1], rgb[2], 1, 1, 1, 1,
            &app->con);
}

void DrawPanel(const mjrRect& panel, const mjrRect& views) {
  Session& s = *app->session;
  // a mission's lines take room from the plots
  const int plot_h = (s.mission() ? 28 : 58) * panel.height / 100;
  mjr_rectangle(panel, 0.05f, 0.05f, 0.08f, 1);
  std::optional<LatLonText> where;
  if (app->have_origin) {
    const LatLon ll = LocalToLatLon(app->origin, s.state().east, s.state().north);
    where = LatLonText{ll.lat_deg, ll.lon_deg};
  }
  std::string titles, values;
  StateText(s.state(), where, &titles, &values);
  const int banner = s.mission() ? kBannerHeight + 6 : 0;
  const mjrRect state_rect = {panel.left, plot_h, panel.width, panel.height - plot_h - banner};
  if (const sim::mission::MissionFlight* f = s.mission()) {
    std::string mission_titles, mission_values, detail;
    MissionText(*f, &mission_titles, &mission_values);
    // the last line of the titles is the last event's detail: under both columns, by itself
    const size_t cut = mission_titles.rfind('\n');
    detail = mission_titles.substr(cut + 1);
    mission_titles.erase(cut);
    mission_values.erase(mission_values.rfind('\n'));
    titles += "\n\n" + mission_titles;
    values += "\n\n" + mission_values;
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {panel.left, plot_h, panel.width, 40},
                detail.c_str(), nullptr, &app->con);
    DrawBanner(panel);
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, state_rect, titles.c_str(), values.c_str(), &app->con);
  if (const glider::sim::GliderState* mark = s.marks().selected()) {
    MarkText(*mark, &titles, &values);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {views.left, 40, views.width, views.height},
                titles.c_str(), values.c_str(), &app->con);
  }
  app->plots = DrawPlots(s.history(), app->ui.values().plot, {panel.left, 0, panel.width, plot_h},
                         &app->con, &app->plots_left_out);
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
      << ",\n  \"ui_width\": " << app->ui.width();
  // a mission: who flies, what the banner says and where it is
  if (const sim::mission::MissionFlight* f = app->session->mission()) {
    out << ",\n  \"control\": \"" << (f->manual() ? "manual" : "mission")
        << "\",\n  \"who_flies\": \"" << WhoFlies(*f) << "\",\n  \"behavior\": \""
        << f->state().behavior << "\",\n  \"waypoints\": " << app->waypoints.size()
        << ",\n  \"banner\": " << rect(BannerRect({w - kPanelWidth, 0, kPanelWidth, h}), false);
  }
  out << ",\n  \"plan\": " << PlanJson(h);
  // the ocean on screen: the xz plane, the glider's pixel, the axes' labels, the current arrows
  const char* plane_names[] = {"along-track", "east", "north"};
  out << ",\n  \"xz_plane\": \"" << plane_names[std::clamp(app->ui.values().xz_plane, 0, 2)]
      << "\",\n  \"xz_right_deg\": " << app->xz_right_deg
      << ",\n  \"contour_segments\": " << app->contour_segments
      << ",\n  \"contour_step_m\": " << (app->seabed ? app->seabed->contour_step() : 0);
  const char* short_names[] = {"iso", "top", "xz", "xy"};
  auto px = [&](double x, double y) {  // bottom-up pixel -> [x, y from the top]
    std::ostringstream p;
    p << "[" << x << ", " << h - y << "]";
    return p.str();
  };
  out << ",\n  \"glider_px\": {";
  for (int v = 0, n = 0; v < kViews; ++v) {
    if (!app->view_drawn[v] || v == static_cast<int>(View::kIsometric)) continue;
    out << (n++ ? ", " : "") << "\"" << short_names[v] << "\": "
        << px(app->glider_px[v][0], app->glider_px[v][1]);
  }
  out << "},\n  \"axes\": {";
  for (int v = 0, n = 0; v < kViews; ++v) {
    if (!app->view_drawn[v] || app->ticks[v].horizontal.empty()) continue;
    out << (n++ ? "," : "") << "\n    \"" << short_names[v] << "\": {\"horizontal\": [";
    for (size_t i = 0; i < app->ticks[v].horizontal.size(); ++i) {
      const Tick& t = app->ticks[v].horizontal[i];
      out << (i ? ", " : "") << "[\"" << t.label << "\", " << t.pixel << "]";
    }
    out << "], \"vertical\": [";
    for (size_t i = 0; i < app->ticks[v].vertical.size(); ++i) {
      const Tick& t = app->ticks[v].vertical[i];
      out << (i ? ", " : "") << "[\"" << t.label << "\", " << h - t.pixel << "]";
    }
    out << "]}";
  }
  out << "\n  },\n  \"current_arrows_px\": [";
  for (size_t i = 0; i < app->arrow_px.size(); ++i) {
    const auto& a = app->arrow_px[i];
    out << (i ? ", " : "") << "[" << a[0] << ", " << h - a[1] << ", " << a[2] << ", " << h - a[3]
        << "]";
  }
  out << "]";
  out << ",\n  \"views\": {";
  const char* names[] = {"iso", "top", "xz", "xy"};
  bool first = true;
  for (int v = 0; v < kViews; ++v) {
    if (!app->view_drawn[v]) continue;
    out << (first ? "" : ",") << "\n    \"" << names[v] << "\": " << rect(app->view_rect[v], false);
    first = false;
  }
  // the plots: each figure's variable, rectangle and its top and bottom tick labels
  out << "\n  },\n  \"plots\": [";
  for (size_t i = 0; i < app->plots.size(); ++i) {
    const PlotFigure& p = app->plots[i];
    out << (i ? "," : "") << "\n    {\"name\": \"" << PlotVariableAt(p.variable).name
        << "\", \"rect\": " << rect(p.rect, false) << ", \"top\": \"" << p.top_label
        << "\", \"bottom\": \"" << p.bottom_label << "\"}";
  }
  std::vector<std::string> left_out, cut;
  for (int i : app->plots_left_out) left_out.push_back(PlotVariableAt(i).name);
  out << "\n  ],\n  \"plots_left_out\": " << quoted_list(left_out)
      << ",\n  \"ui_cut\": " << quoted_list(app->ui.cut()) << ",\n  \"ui_height\": "
      << app->ui.height();
  // the current panel: its target, the water acting at the glider, who sets the target
  const CurrentReadout c = PanelCurrent();
  auto paper = [](const sim::CurrentSetPoint& p) {
    std::ostringstream s;
    s << "[" << p.mps << ", " << p.alpha_deg << ", " << p.beta_deg << "]";
    return s.str();
  };
  const char* source = c.source == CurrentReadout::Source::kSchedule    ? "schedule"
                       : c.source == CurrentReadout::Source::kOceanFile ? "ocean file"
                                                                         : "panel";
  out << ",\n  \"current\": {\"target\": " << paper(c.target) << ", \"acting\": "
      << paper(c.acting) << ", \"source\": \"" << source << "\"}";
  out << ",\n  \"ui\": {";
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
