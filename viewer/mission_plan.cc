#include "viewer/mission_plan.h"

#include <algorithm>
#include <variant>

namespace glider::viewer {

namespace gm = sim::mission;

namespace {

gm::SurfaceArgs* Surface(gm::Behavior& b) { return std::get_if<gm::SurfaceArgs>(&b); }
bool Periodic(gm::Behavior& b) { return Surface(b) && Surface(b)->every_s > 0; }
bool AtWaypoint(gm::Behavior& b) { return Surface(b) && Surface(b)->at_waypoint; }
gm::YoArgs* Yo(gm::Behavior& b) {
  gm::YoArgs* y = std::get_if<gm::YoArgs>(&b);
  return y && !y->one_leg ? y : nullptr;
}

// the index of the first behaviour that passes, or -1
template <typename F>
int Find(std::vector<gm::Behavior>& list, F pass) {
  for (size_t i = 0; i < list.size(); ++i) {
    if (pass(list[i])) return static_cast<int>(i);
  }
  return -1;
}

// a surfacing for the plan: a GPS fix and a short communication window, then on
gm::SurfaceArgs PlanSurfacing() {
  gm::SurfaceArgs s;
  s.when_done = false;
  s.gps_fix_s = 120;
  s.comm_s = 300;
  return s;
}

// where a new surfacing goes: after the aborts and surfacings at the top of the stack
int AfterTop(std::vector<gm::Behavior>& list) {
  int i = 0;
  while (i < static_cast<int>(list.size()) &&
         (std::holds_alternative<gm::AbortArgs>(list[i]) || Surface(list[i]))) {
    ++i;
  }
  return i;
}

}  // namespace

MissionPlan::MissionPlan(sim::GeoOrigin origin)
    : origin_(origin) {}

MissionPlan MissionPlan::FromMission(const gm::Mission& m) {
  MissionPlan p(gm::OriginOf(m));
  p.start_ = m.start;
  p.base_ = m;
  std::vector<gm::Behavior> list = m.behaviors;
  PlanSettings& s = p.settings_;
  s.current_correction = m.current_correction;
  const int periodic = Find(list, Periodic);
  s.surface_every_h = periodic >= 0 ? Surface(list[periodic])->every_s / 3600 : 0;
  s.surface_at_waypoints = Find(list, AtWaypoint) >= 0;
  if (const int g = Find(list, [](gm::Behavior& b) {
        return std::holds_alternative<gm::GotoArgs>(b); });
      g >= 0) {
    const auto& go = std::get<gm::GotoArgs>(list[g]);
    for (const auto& w : go.waypoints) p.waypoints_.push_back(w.position);
    s.capture_radius_m = go.capture_radius_m;
  }
  if (const int y = Find(list, [](gm::Behavior& b) { return Yo(b) != nullptr; }); y >= 0) {
    const gm::YoArgs& yo = *Yo(list[y]);
    s.dive_depth_m = yo.dive_depth_m;
    s.climb_depth_m = yo.climb_depth_m;
    s.dive_altitude_m = std::max(0.0, yo.dive_altitude_m);
  }
  return p;
}

gm::Mission MissionPlan::ToMission(const std::string& glider) const {
  const PlanSettings& s = settings_;
  gm::Mission m;
  if (base_) {
    m = *base_;
  } else {
    // a new plan's safety net: deeper than the dives by a fifth (20 m at least), or stalled
    gm::AbortArgs abort;
    abort.max_depth_m = s.dive_depth_m + std::max(20.0, 0.2 * s.dive_depth_m);
    abort.no_depth_change_s = 600;
    abort.stuck_s = 600;
    gm::SurfaceArgs end;  // up at the end, a fix, and the mission is over
    end.gps_fix_s = 120;
    end.comm_s = 0;
    end.resume = false;
    m.behaviors = {abort, end};
  }
  if (!glider.empty()) m.glider = glider;
  m.file.clear();
  m.origin = origin_;
  m.start = start_;  // none: the mission starts at its origin
  m.current_correction = s.current_correction != 0;
  std::vector<gm::Behavior>& list = m.behaviors;

  // surfacing every so often
  const int periodic = Find(list, Periodic);
  if (periodic >= 0) {
    gm::SurfaceArgs& p = *Surface(list[periodic]);
    p.every_s = s.surface_every_h > 0 ? 3600 * s.surface_every_h : -1;
    if (p.every_s < 0 && !p.at_waypoint && !p.when_done) list.erase(list.begin() + periodic);
  } else if (s.surface_every_h > 0) {
    gm::SurfaceArgs p = PlanSurfacing();
    p.every_s = 3600 * s.surface_every_h;
    list.insert(list.begin() + AfterTop(list), p);
  }
  // ... and at each waypoint
  bool at_waypoint = false;
  for (size_t i = list.size(); i-- > 0;) {
    if (!AtWaypoint(list[i])) continue;
    at_waypoint = true;
    gm::SurfaceArgs& w = *Surface(list[i]);
    w.at_waypoint = s.surface_at_waypoints != 0;
    if (!w.at_waypoint && w.every_s <= 0 && !w.when_done) list.erase(list.begin() + i);
  }
  if (!at_waypoint && s.surface_at_waypoints) {
    gm::SurfaceArgs w = PlanSurfacing();
    w.at_waypoint = true;
    list.insert(list.begin() + AfterTop(list), w);
  }

  // the waypoints: the first goto's (a new one before the yo; none, none)
  const auto is_goto = [](gm::Behavior& b) { return std::holds_alternative<gm::GotoArgs>(b); };
  int g = Find(list, is_goto);
  if (waypoints_.empty()) {
    if (g >= 0) list.erase(list.begin() + g);
  } else {
    if (g < 0) {
      const int yo = Find(list, [](gm::Behavior& b) { return Yo(b) != nullptr; });
      g = yo >= 0 ? yo : static_cast<int>(list.size());
      list.insert(list.begin() + g, gm::GotoArgs{});
    }
    gm::GotoArgs& go = std::get<gm::GotoArgs>(list[g]);
    go.waypoints.clear();
    for (const sim::LatLon& p : waypoints_) go.waypoints.push_back({p, {}});
    go.capture_radius_m = s.capture_radius_m;
    go.first = std::min<int>(go.first, static_cast<int>(waypoints_.size()) - 1);
  }

  // the yo
  int y = Find(list, [](gm::Behavior& b) { return Yo(b) != nullptr; });
  if (y < 0) {
    list.push_back(gm::YoArgs{});
    y = static_cast<int>(list.size()) - 1;
  }
  gm::YoArgs& yo = *Yo(list[y]);
  yo.dive_depth_m = s.dive_depth_m;
  yo.climb_depth_m = s.climb_depth_m;
  yo.dive_altitude_m = s.dive_altitude_m > 0 ? s.dive_altitude_m : -1;
  return m;
}

void MissionPlan::Reanchor(sim::GeoOrigin origin) {
  if (origin.lat_deg == origin_.lat_deg && origin.lon_deg == origin_.lon_deg) return;
  if (!start_) start_ = sim::LatLon{origin_.lat_deg, origin_.lon_deg};
  origin_ = origin;
}

int MissionPlan::Add(sim::LatLon p, int at) {
  const int n = static_cast<int>(waypoints_.size());
  if (at < 0 || at > n) at = n;
  waypoints_.insert(waypoints_.begin() + at, p);
  return at;
}

void MissionPlan::Move(int i, sim::LatLon p) {
  if (i >= 0 && i < static_cast<int>(waypoints_.size())) waypoints_[i] = p;
}

void MissionPlan::Remove(int i) {
  if (i >= 0 && i < static_cast<int>(waypoints_.size())) waypoints_.erase(waypoints_.begin() + i);
}

int MissionPlan::Reorder(int i, int delta) {
  const int n = static_cast<int>(waypoints_.size());
  if (i < 0 || i >= n) return i;
  const int to = std::clamp(i + delta, 0, n - 1);
  const sim::LatLon p = waypoints_[i];
  waypoints_.erase(waypoints_.begin() + i);
  waypoints_.insert(waypoints_.begin() + to, p);
  return to;
}

void MissionPlan::Clear() { waypoints_.clear(); }

void MissionPlan::Local(sim::LatLon p, double* east, double* north) const {
  sim::LatLonToLocal(origin_, p, east, north);
}

sim::LatLon MissionPlan::ToLatLon(double east, double north) const {
  return sim::LocalToLatLon(origin_, east, north);
}

}  // namespace glider::viewer
