// The automatic mode's plan: waypoints added, moved, removed and reordered; the mission it makes
// (the standard stack for a new plan, a loaded mission's other behaviours kept); and a shipped
// mission through the plan and back unchanged.
#include "viewer/mission_plan.h"

#include <gtest/gtest.h>

#include "sim/mission/mission_file.h"
#include "sim/mission/mission_writer.h"
#include "test_util.h"

namespace glider::viewer {
namespace {

namespace gm = sim::mission;
using testing::SourcePath;

template <typename T>
int Count(const gm::Mission& m) {
  int n = 0;
  for (const auto& b : m.behaviors) n += std::holds_alternative<T>(b);
  return n;
}

TEST(MissionPlan, EditsTheWaypointsInOrder) {
  MissionPlan p({25, -95});
  EXPECT_EQ(p.Add({25.0, -94.98}), 0);
  EXPECT_EQ(p.Add({25.0, -94.96}), 1);
  EXPECT_EQ(p.Add({25.01, -94.97}, 1), 1);  // between the two
  ASSERT_EQ(p.waypoints().size(), 3u);
  EXPECT_EQ(p.waypoints()[1].lat_deg, 25.01);
  p.Move(1, {25.02, -94.97});
  EXPECT_EQ(p.waypoints()[1].lat_deg, 25.02);
  EXPECT_EQ(p.Reorder(1, 5), 2);  // clamped to the end
  EXPECT_EQ(p.waypoints()[2].lat_deg, 25.02);
  EXPECT_EQ(p.waypoints()[1].lon_deg, -94.96);
  EXPECT_EQ(p.Reorder(2, -2), 0);
  EXPECT_EQ(p.waypoints()[0].lat_deg, 25.02);
  p.Remove(0);
  ASSERT_EQ(p.waypoints().size(), 2u);
  EXPECT_EQ(p.waypoints()[0].lon_deg, -94.98);
  p.Remove(7);  // nothing there
  EXPECT_EQ(p.waypoints().size(), 2u);
  double e, n;
  p.Local(p.waypoints()[0], &e, &n);
  EXPECT_NEAR(e, 2018, 5);  // 0.02 deg of longitude at 25 N
  EXPECT_NEAR(n, 0, 1e-6);
  const sim::LatLon back = p.ToLatLon(e, n);
  EXPECT_NEAR(back.lon_deg, -94.98, 1e-9);
}

TEST(MissionPlan, ANewPlanFliesTheStandardStack) {
  MissionPlan p({25, -95});
  p.SetStart({25.001, -95.001});
  p.Add({25.0, -94.98});
  p.Add({25.0, -94.96});
  PlanSettings& s = p.settings();
  s.dive_depth_m = 80, s.climb_depth_m = 8, s.dive_altitude_m = 10, s.surface_every_h = 1.5;
  s.capture_radius_m = 150;
  const gm::Mission m = p.ToMission("slocum_calibrated_surface");
  std::string error;
  ASSERT_TRUE(gm::CheckMission(m, &error)) << error;
  EXPECT_EQ(m.glider, "slocum_calibrated_surface");
  ASSERT_TRUE(m.start && m.origin);
  EXPECT_EQ(m.start->lat_deg, 25.001);
  EXPECT_TRUE(m.current_correction);
  // abort, surface at the end, at waypoints, every 1.5 h, goto, yo: highest priority first
  ASSERT_EQ(m.behaviors.size(), 6u);
  const auto& abort = std::get<gm::AbortArgs>(m.behaviors[0]);
  EXPECT_EQ(abort.max_depth_m, 100);
  EXPECT_FALSE(std::get<gm::SurfaceArgs>(m.behaviors[1]).resume);
  int at_wp = 0, every = 0;
  for (int i : {2, 3}) {
    const auto& su = std::get<gm::SurfaceArgs>(m.behaviors[i]);
    at_wp += su.at_waypoint;
    every += su.every_s == 5400;
  }
  EXPECT_EQ(at_wp, 1);
  EXPECT_EQ(every, 1);
  const auto& go = std::get<gm::GotoArgs>(m.behaviors[4]);
  ASSERT_EQ(go.waypoints.size(), 2u);
  EXPECT_EQ(go.waypoints[1].position.lon_deg, -94.96);
  EXPECT_EQ(go.capture_radius_m, 150);
  const auto& yo = std::get<gm::YoArgs>(m.behaviors[5]);
  EXPECT_EQ(yo.dive_depth_m, 80);
  EXPECT_EQ(yo.climb_depth_m, 8);
  EXPECT_EQ(yo.dive_altitude_m, 10);
}

TEST(MissionPlan, SettingsOffTakeTheirBehavioursOut) {
  MissionPlan p({25, -95});
  p.settings().surface_every_h = 0;
  p.settings().surface_at_waypoints = 0;
  p.settings().dive_altitude_m = 0;
  const gm::Mission m = p.ToMission();
  EXPECT_EQ(Count<gm::SurfaceArgs>(m), 1);  // the end's
  EXPECT_EQ(Count<gm::GotoArgs>(m), 0);     // no waypoints
  EXPECT_EQ(std::get<gm::YoArgs>(m.behaviors.back()).dive_altitude_m, -1);
  EXPECT_FALSE(m.start);  // never set: the mission starts at its origin
}

TEST(MissionPlan, AShippedMissionComesBackUnchanged) {
  for (const char* file : {"missions/gulf_transect.toml", "missions/cross_current_legs.toml",
                           "missions/virtual_mooring.toml", "missions/yo_altitude.toml",
                           "missions/slocum/gulf_transect.mi"}) {
    SCOPED_TRACE(file);
    std::string error;
    std::optional<gm::Mission> m = gm::LoadMission(SourcePath(file), &error);
    ASSERT_TRUE(m) << error;
    m->origin = gm::OriginOf(*m);
    m->file.clear();
    const MissionPlan p = MissionPlan::FromMission(*m);
    EXPECT_EQ(gm::FormatMission(p.ToMission()), gm::FormatMission(*m));
  }
}

TEST(MissionPlan, ALoadedMissionKeepsWhatThePlanDoesNotSet) {
  std::string error;
  std::optional<gm::Mission> m =
      gm::LoadMission(SourcePath("missions/gulf_transect.toml"), &error);
  ASSERT_TRUE(m) << error;
  MissionPlan p = MissionPlan::FromMission(*m);
  EXPECT_EQ(p.waypoints().size(), 4u);
  EXPECT_EQ(p.settings().dive_depth_m, 100);
  EXPECT_EQ(p.settings().dive_altitude_m, 10);
  EXPECT_EQ(p.settings().surface_every_h, 2);
  p.Remove(3);
  p.settings().surface_every_h = 0;
  p.settings().dive_depth_m = 60;
  const gm::Mission out = p.ToMission();
  ASSERT_TRUE(gm::CheckMission(out, &error)) << error;
  // its abort (150 m) and its end surfacing stay, the periodic surfacing goes
  EXPECT_EQ(std::get<gm::AbortArgs>(out.behaviors[0]).max_depth_m, 150);
  EXPECT_EQ(Count<gm::SurfaceArgs>(out), 2);
  for (const auto& b : out.behaviors) {
    if (const auto* g = std::get_if<gm::GotoArgs>(&b)) EXPECT_EQ(g->waypoints.size(), 3u);
    if (const auto* y = std::get_if<gm::YoArgs>(&b)) EXPECT_EQ(y->dive_depth_m, 60);
  }
}

}  // namespace
}  // namespace glider::viewer
