// The automatic mode's plan: where the glider starts and the waypoints the pilot clicked on the
// map, with the yo, surfacing and current-correction settings of the Plan panel, turned into a
// mission for the flight software (sim/mission/) and back. No window and no MuJoCo here.
//
// A plan made from a mission (a file loaded, or --mission) keeps every behaviour the panel does
// not set (aborts, dive_to, heading, ...): the plan owns only the first goto (its waypoints and
// capture radius), the first yo (its depths and altitude) and the periodic and at-waypoint
// surfacings.
#ifndef GLIDER_VIEWER_MISSION_PLAN_H_
#define GLIDER_VIEWER_MISSION_PLAN_H_

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/geo.h"
#include "sim/mission/mission.h"

namespace glider::viewer {

// what the Plan panel edits (mjui's sliders and checkboxes write these types)
struct PlanSettings {
  mjtNum dive_depth_m = 100;
  mjtNum climb_depth_m = 5;
  mjtNum dive_altitude_m = 0;   // a dive also ends this far above the seabed; 0: off
  mjtNum surface_every_h = 2;   // surface this often; 0: only at waypoints and the end
  int surface_at_waypoints = 1;
  int current_correction = 1;
  mjtNum capture_radius_m = 100;
};

class MissionPlan {
 public:
  // an empty plan about `origin`: the glider starts there
  explicit MissionPlan(sim::GeoOrigin origin = sim::mission::kDefaultOrigin);
  // the plan of a mission: its origin and start, its first goto's waypoints, its first yo's
  // depths, its surfacings, its current correction; the rest of the mission kept for ToMission
  static MissionPlan FromMission(const sim::mission::Mission& m);

  // the mission to fly: the one it was made from with the plan's parts put in, or, for a new
  // plan, the standard one (abort below the dive depth or when stalled, surface at the end,
  // at each waypoint and every surface_every_h, goto, yo); `glider` goes in [mission] glider
  sim::mission::Mission ToMission(const std::string& glider = "") const;

  PlanSettings& settings() { return settings_; }
  const PlanSettings& settings() const { return settings_; }
  const sim::GeoOrigin& origin() const { return origin_; }
  // the same plan in the frame of another origin (the map's): an unset start becomes explicit
  void Reanchor(sim::GeoOrigin origin);
  sim::LatLon start() const { return start_.value_or(sim::LatLon{origin_.lat_deg, origin_.lon_deg}); }
  void SetStart(sim::LatLon p) { start_ = p; }
  const std::vector<sim::LatLon>& waypoints() const { return waypoints_; }

  // a waypoint at p, at position `at` in the order (-1: last); returns its index
  int Add(sim::LatLon p, int at = -1);
  void Move(int i, sim::LatLon p);
  void Remove(int i);
  // moves waypoint i `delta` places in the order (clamped); returns where it is now
  int Reorder(int i, int delta);
  void Clear();  // no waypoints (the start and the settings stay)

  // in the local frame (x east, y north, metres about the origin)
  void Local(sim::LatLon p, double* east, double* north) const;
  sim::LatLon ToLatLon(double east, double north) const;

 private:
  sim::GeoOrigin origin_;
  std::optional<sim::LatLon> start_;  // none: the origin (and none in the mission)
  std::vector<sim::LatLon> waypoints_;
  PlanSettings settings_;
  std::optional<sim::mission::Mission> base_;  // the mission it was made from
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_MISSION_PLAN_H_
