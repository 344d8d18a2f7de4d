// The automatic mode: the pilot clicks the start and the waypoints on the top view's map (drag
// to move, Delete to remove, [ and ] to reorder), sets the yo, the surfacings and the current
// correction in the Plan panel, and flies it as a mission; it saves to and loads from the
// project's mission format. Drawn: the route with its capture circles, the believed track, the
// GPS fixes and the depth-averaged current estimated at each (MissionPlan holds the plan).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/install_layout.h"
#include "sim/mission/mission_file.h"
#include "sim/mission/mission_writer.h"
#include "sim/output_file.h"
#include "viewer/app.h"

namespace glider::viewer {

namespace gm = sim::mission;

namespace {

constexpr int kTop = static_cast<int>(View::kTop);
constexpr double kPickPixels = 12;  // a press this close to a waypoint takes it
constexpr double kPlanZ = -0.3;     // the plan lies just under the sea surface, seen from above

bool Editing() { return app->ui.values().plan_click != 0; }

bool InTopView(double x, double y) {
  const mjrRect& r = app->view_rect[kTop];
  return app->view_drawn[kTop] && x >= r.left && x < r.left + r.width && y >= r.bottom &&
         y < r.bottom + r.height;
}

// the waypoint within kPickPixels of (x, y) in the top view, or -1
int PickWaypoint(double x, double y) {
  int best = -1;
  double best_d = kPickPixels;
  const auto& wps = app->plan.waypoints();
  for (size_t i = 0; i < wps.size(); ++i) {
    double e, n, px, py;
    app->plan.Local(wps[i], &e, &n);
    const mjtNum p[3] = {e, n, kPlanZ};
    if (!ProjectToWindow(app->view_camera[kTop], app->view_rect[kTop], p, &px, &py)) continue;
    const double d = std::hypot(px - x, py - y);
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

bool PointerToLatLon(double x, double y, sim::LatLon* out) {
  mjtNum p[3];
  if (!UnprojectOrtho(app->view_camera[kTop], app->view_rect[kTop], x, y, p)) return false;
  *out = app->plan.ToLatLon(p[0], p[1]);
  return true;
}

void Capsule(mjvScene* scn, const mjtNum from[3], const mjtNum to[3], double width,
             const float rgba[4]) {
  if (scn->ngeom >= scn->maxgeom) return;
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
  mjv_connector(g, mjGEOM_CAPSULE, width, from, to);
  g->category = mjCAT_DECOR;
}

void Shape(mjvScene* scn, int type, const mjtNum size[3], const mjtNum pos[3],
           const float rgba[4]) {
  if (scn->ngeom >= scn->maxgeom) return;
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
}

// a circle of radius r about (e, n) just under the surface, as a ring of thin capsules
void Ring(mjvScene* scn, double e, double n, double r, double px, const float rgba[4]) {
  constexpr int kPieces = 36;
  for (int i = 0; i < kPieces; ++i) {
    const double a0 = 2 * M_PI * i / kPieces, a1 = 2 * M_PI * (i + 1) / kPieces;
    const mjtNum from[3] = {e + r * std::cos(a0), n + r * std::sin(a0), kPlanZ};
    const mjtNum to[3] = {e + r * std::cos(a1), n + r * std::sin(a1), kPlanZ};
    Capsule(scn, from, to, 0.8 * px, rgba);
  }
}

// a path of points as capsules, at most `most` of them (a long track thinned evenly)
void Path(mjvScene* scn, const std::vector<Session::TrackPoint>& points, double width,
          const float rgba[4], bool at_depth, size_t most = 1500) {
  if (points.size() < 2) return;
  const size_t stride = std::max<size_t>(1, (points.size() + most - 1) / most);
  for (size_t i = stride; i < points.size() + stride - 1; i += stride) {
    const auto& a = points[i - stride];
    const auto& b = points[std::min(i, points.size() - 1)];
    const mjtNum from[3] = {a.east, a.north, at_depth ? -a.depth : kPlanZ};
    const mjtNum to[3] = {b.east, b.north, at_depth ? -b.depth : kPlanZ};
    Capsule(scn, from, to, width, rgba);
  }
}

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.7g", x);
  return buf;
}

}  // namespace

void InitPlan() {
  app->plan = app->mission ? MissionPlan::FromMission(*app->mission) : MissionPlan(app->origin);
  app->plan_selected = -1;
}

bool PlanPress(double x, double y) {
  if (!Editing() || !InTopView(x, y)) return false;
  const int hit = PickWaypoint(x, y);
  if (hit >= 0) {
    app->plan_selected = hit;
    app->plan_dragging = true;
    return true;
  }
  sim::LatLon p;
  if (!PointerToLatLon(x, y, &p)) return true;
  if (app->ui.values().plan_click == 2) {
    app->plan.SetStart(p);
  } else {
    app->plan_selected = app->plan.Add(p);
    app->plan_dragging = true;  // a new waypoint can be dragged into place at once
  }
  return true;
}

bool PlanMove(double x, double y) {
  if (!app->plan_dragging) return false;
  sim::LatLon p;
  if (PointerToLatLon(x, y, &p)) app->plan.Move(app->plan_selected, p);
  return true;
}

bool PlanRelease() {
  const bool was = app->plan_dragging;
  app->plan_dragging = false;
  return was;
}

bool PlanKey(int key) {
  if (!Editing() || app->plan_selected < 0) return false;
  switch (key) {
    case GLFW_KEY_DELETE: case GLFW_KEY_BACKSPACE:
      app->plan.Remove(app->plan_selected);
      app->plan_selected = -1;
      return true;
    case GLFW_KEY_LEFT_BRACKET:
      app->plan_selected = app->plan.Reorder(app->plan_selected, -1);
      return true;
    case GLFW_KEY_RIGHT_BRACKET:
      app->plan_selected = app->plan.Reorder(app->plan_selected, 1);
      return true;
    default: return false;
  }
}

void PlanModeChanged() {
  if (!Editing()) return;
  app->ui.values().view = kTop + 1;  // the map alone, as large as it goes
  app->plan_fit = true;
  app->ui_stale = true;
}

void FitPlanIfDue() {
  if (!app->plan_fit || !app->view_drawn[kTop]) return;
  app->plan_fit = false;
  const mjvGLCamera& cam = app->view_camera[kTop];
  const double height = cam.frustum_top - cam.frustum_bottom;
  if (!(height > 0)) return;
  // the top view follows the glider: wide enough for the start and every waypoint about it
  const sim::GliderState& s = app->session->state();
  double reach = 1000;
  std::vector<sim::LatLon> points = app->plan.waypoints();
  points.push_back(app->plan.start());
  for (const sim::LatLon& p : points) {
    double e, n;
    app->plan.Local(p, &e, &n);
    reach = std::max(reach, std::hypot(e - s.east, n - s.north));
  }
  app->zoom[kTop] = std::clamp(app->zoom[kTop] * 2.5 * reach / height, 0.05, 2e5);
}

void FlyPlan() {
  Session& s = *app->session;
  std::string error;
  gm::Mission m = app->plan.ToMission();
  if (!gm::CheckMission(m, &error)) {
    app->error_box = "the plan cannot fly:\n" + error;
    return;
  }
  // a mission surfaces for its fixes: the glider's sea-surface scene if this one has none
  std::vector<std::string> paths = {s.model_path()};
  int g = 0, scene = 0;
  if (app->catalog.Locate(s.model_path(), &g, &scene)) {
    for (size_t i = 0; i < app->catalog.scenes.size(); ++i) {
      if (app->catalog.scenes[i] == "surface" || app->catalog.scenes[i] == "shelf") {
        const std::string p = app->catalog.PathFor(g, static_cast<int>(i));
        if (!p.empty()) paths.push_back(p);
      }
    }
  }
  std::unique_ptr<Session> next;
  std::string first_error;
  for (const std::string& path : paths) {
    next = Session::Create(path, app->options, app->placement, &m, &error);
    if (next) break;
    if (first_error.empty()) first_error = error;
  }
  if (!next) {
    app->error_box = "cannot fly the plan:\n" + first_error;
    return;
  }
  if (app->input && !app->input->CheckModel(next->model(), &error)) {
    app->error_box = next->model_path() + ": " + error;
    return;
  }
  app->mission = m;
  app->waypoints = MissionWaypoints(m);
  InstallSession(std::move(next));
  app->plan_fit = true;  // the route in the top view
  app->ui.values().plan_click = 0;
  app->ui.values().run = 1;
}

void SavePlan() {
  const std::string& path = app->options.plan_path;
  const std::string text = gm::FormatMission(
      app->plan.ToMission(), "a mission planned in glider-viewer's automatic mode\n"
                             "fly it: glider-viewer --mission " + path + " (or glider-run)");
  std::string error;
  if (!sim::OutputFile::WriteAll(path, text, &error)) {
    app->error_box = "cannot save the plan:\n" + error;
  }
}

void LoadPlan() {
  std::string error;
  std::optional<gm::Mission> m = gm::LoadMission(app->options.plan_path, &error);
  if (!m) {
    app->error_box = "cannot load the plan:\n" + error;
    return;
  }
  if (!m->origin && !m->start) m->origin = app->origin;  // about the map, as clicked
  app->plan = MissionPlan::FromMission(*m);
  app->plan.Reanchor(app->origin);  // the map's frame is the world's
  app->plan_selected = -1;
  app->plan_fit = true;
  app->ui_stale = true;
}

void AddPlanGeoms(View view, double px, mjvScene* scn) {
  const Session& s = *app->session;
  const gm::MissionFlight* f = s.mission();
  const bool top = view == View::kTop;
  // the route: from the start through the waypoints, while planning or flying a plan
  if (Editing() || f) {
    const float route[4] = {1, 1, 1, 1}, start_rgba[4] = {1, 1, 1, 1},
                circle[4] = {1, 0.85f, 0.1f, 1}, pin[4] = {1, 0.85f, 0.1f, 1},
                chosen[4] = {1, 0.2f, 0.9f, 1};
    std::vector<sim::LatLon> points = {app->plan.start()};
    if (f) {
      points = {f->mission().start.value_or(sim::LatLon{f->mission().origin->lat_deg,
                                                        f->mission().origin->lon_deg})};
      for (const WaypointMark& w : app->waypoints) points.push_back(w.position);
    } else {
      for (const sim::LatLon& p : app->plan.waypoints()) points.push_back(p);
    }
    double pe = 0, pn = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      double e, n;
      app->plan.Local(points[i], &e, &n);
      if (i > 0) {
        const mjtNum a[3] = {pe, pn, kPlanZ}, b[3] = {e, n, kPlanZ};
        Capsule(scn, a, b, 1.2 * px, route);
      }
      pe = e, pn = n;
    }
    double e, n;
    app->plan.Local(points[0], &e, &n);
    const mjtNum start_size[3] = {6 * px, 6 * px, px};
    const mjtNum start_at[3] = {e, n, kPlanZ};
    Shape(scn, mjGEOM_BOX, start_size, start_at, start_rgba);
    if (!f) {  // the plan's waypoints (a flying mission's are AddMissionMarks')
      const double r = app->plan.settings().capture_radius_m;
      for (size_t i = 0; i < app->plan.waypoints().size(); ++i) {
        app->plan.Local(app->plan.waypoints()[i], &e, &n);
        Ring(scn, e, n, r, px, circle);
        const mjtNum dot[3] = {6 * px, 6 * px, px}, dot_at[3] = {e, n, kPlanZ};
        Shape(scn, mjGEOM_CYLINDER, dot, dot_at,
              static_cast<int>(i) == app->plan_selected ? chosen : pin);
      }
    }
  }
  if (!f) return;
  // what the glider believes: its dead-reckoned track, its fixes and the current it estimated
  const float belief[4] = {0.2f, 0.55f, 1, 0.9f}, fix_rgba[4] = {1, 1, 1, 1},
              dac_rgba[4] = {1, 0.55f, 0.1f, 1};  // belief: not the true current's cyan
  Path(scn, s.belief_track(), 1.2 * px, belief, !top);
  for (const gm::MissionEvent& e : f->events()) {
    if (e.event.kind != "gps_fix") continue;
    const mjtNum dot[3] = {5 * px, 5 * px, 5 * px};
    const mjtNum at[3] = {e.dr.east, e.dr.north, kPlanZ};
    Shape(scn, mjGEOM_SPHERE, dot, at, fix_rgba);
    const double speed = std::hypot(e.dac.east, e.dac.north);
    if (!(speed > 1e-4)) continue;
    // 0.1 m/s draws 60 pixels long: the arrow shows the direction and the relative size
    const double length = 600 * px * speed;
    const mjtNum to[3] = {e.dr.east + length * e.dac.east / speed,
                          e.dr.north + length * e.dac.north / speed, kPlanZ};
    if (scn->ngeom >= scn->maxgeom) continue;
    mjvGeom* g = scn->geoms + scn->ngeom++;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, dac_rgba);
    mjv_connector(g, mjGEOM_ARROW, 2.5 * px, at, to);
    g->category = mjCAT_DECOR;
  }
}

void DrawPlanLabels(View view, const mjrRect& rect) {
  if (view != View::kTop || !(Editing() || app->session->mission())) return;
  const mjvGLCamera& cam = app->view_camera[kTop];
  auto label = [&](sim::LatLon p, const std::string& text) {
    double e, n, x, y;
    app->plan.Local(p, &e, &n);
    const mjtNum at[3] = {e, n, kPlanZ};
    if (!ProjectToWindow(cam, rect, at, &x, &y)) return;
    if (x < rect.left || x > rect.left + rect.width - 30 || y < rect.bottom ||
        y > rect.bottom + rect.height - 20) {
      return;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT,
                {static_cast<int>(x) + 6, static_cast<int>(y) + 4, 60, 20}, text.c_str(),
                nullptr, &app->con);
  };
  const gm::MissionFlight* f = app->session->mission();
  if (f) {
    for (const WaypointMark& w : app->waypoints) label(w.position, std::to_string(w.index));
  } else {
    for (size_t i = 0; i < app->plan.waypoints().size(); ++i) {
      label(app->plan.waypoints()[i], std::to_string(i));
    }
    label(app->plan.start(), "start");
  }
}

std::string PlanJson(int h) {
  std::ostringstream out;
  const MissionPlan& p = app->plan;
  auto point = [](sim::LatLon q) { return "[" + Num(q.lat_deg) + ", " + Num(q.lon_deg) + "]"; };
  const char* modes[] = {"off", "waypoint", "start"};
  out << "{\"click\": \"" << modes[std::clamp(app->ui.values().plan_click, 0, 2)]
      << "\", \"file\": \"" << app->options.plan_path << "\", \"start\": " << point(p.start())
      << ", \"selected\": " << app->plan_selected << ", \"waypoints\": [";
  for (size_t i = 0; i < p.waypoints().size(); ++i) {
    out << (i ? ", " : "") << point(p.waypoints()[i]);
  }
  // where each waypoint is on screen (top-left pixels), for scripted clicks and drags
  out << "], \"waypoint_pixels\": [";
  for (size_t i = 0; i < p.waypoints().size(); ++i) {
    double e, n, x = -1, y = -1;
    p.Local(p.waypoints()[i], &e, &n);
    const mjtNum at[3] = {e, n, kPlanZ};
    if (app->view_drawn[kTop]) {
      ProjectToWindow(app->view_camera[kTop], app->view_rect[kTop], at, &x, &y);
    }
    out << (i ? ", " : "") << "[" << Num(x) << ", " << Num(h - y) << "]";
  }
  const PlanSettings& s = p.settings();
  out << "], \"dive_depth_m\": " << Num(s.dive_depth_m) << ", \"climb_depth_m\": "
      << Num(s.climb_depth_m) << ", \"dive_altitude_m\": " << Num(s.dive_altitude_m)
      << ", \"surface_every_h\": " << Num(s.surface_every_h) << ", \"surface_at_waypoints\": "
      << s.surface_at_waypoints << ", \"current_correction\": " << s.current_correction
      << ", \"capture_radius_m\": " << Num(s.capture_radius_m);
  if (const gm::MissionFlight* f = app->session->mission()) {
    int fixes = 0, reached = 0;
    for (const gm::MissionEvent& e : f->events()) {
      fixes += e.event.kind == "gps_fix";
      reached += e.event.kind == "waypoint";
    }
    out << ", \"fixes\": " << fixes << ", \"waypoints_reached\": " << reached
        << ", \"belief_points\": " << app->session->belief_track().size();
  }
  out << "}";
  return out.str();
}

}  // namespace glider::viewer
