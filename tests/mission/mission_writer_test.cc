// Writing missions: every shipped mission (the project's .toml and Slocum's .mi) and one with
// every field set read back from FormatMission's text as the same mission, field by field.
#include "sim/mission/mission_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "sim/mission/mission_file.h"
#include "test_util.h"

namespace glider::sim::mission {
namespace {

using testing::SourcePath;

void ExpectSameYo(const YoArgs& a, const YoArgs& b) {
  EXPECT_EQ(a.dive_depth_m, b.dive_depth_m);
  EXPECT_EQ(a.dive_altitude_m, b.dive_altitude_m);
  EXPECT_EQ(a.climb_depth_m, b.climb_depth_m);
  EXPECT_EQ(a.dive_pitch_deg, b.dive_pitch_deg);
  EXPECT_EQ(a.climb_pitch_deg, b.climb_pitch_deg);
  EXPECT_EQ(a.dive_bladder_cc, b.dive_bladder_cc);
  EXPECT_EQ(a.climb_bladder_cc, b.climb_bladder_cc);
  EXPECT_EQ(a.dive_timeout_s, b.dive_timeout_s);
  EXPECT_EQ(a.climb_timeout_s, b.climb_timeout_s);
  EXPECT_EQ(a.half_cycles, b.half_cycles);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.one_leg, b.one_leg);
}

void ExpectSameBehavior(const Behavior& x, const Behavior& y) {
  ASSERT_EQ(x.index(), y.index());
  if (const auto* a = std::get_if<AbortArgs>(&x)) {
    const auto& b = std::get<AbortArgs>(y);
    EXPECT_EQ(a->max_depth_m, b.max_depth_m);
    EXPECT_EQ(a->max_mission_s, b.max_mission_s);
    EXPECT_EQ(a->no_progress_s, b.no_progress_s);
    EXPECT_EQ(a->stuck_s, b.stuck_s);
    EXPECT_EQ(a->no_depth_change_s, b.no_depth_change_s);
    EXPECT_EQ(a->min_battery_pct, b.min_battery_pct);
  } else if (const auto* s = std::get_if<SurfaceArgs>(&x)) {
    const auto& b = std::get<SurfaceArgs>(y);
    EXPECT_EQ(s->every_s, b.every_s);
    EXPECT_EQ(s->at_waypoint, b.at_waypoint);
    EXPECT_EQ(s->when_done, b.when_done);
    EXPECT_EQ(s->gps_fix_s, b.gps_fix_s);
    EXPECT_EQ(s->comm_s, b.comm_s);
    EXPECT_EQ(s->climb_pitch_deg, b.climb_pitch_deg);
    EXPECT_EQ(s->climb_bladder_cc, b.climb_bladder_cc);
    EXPECT_EQ(s->resume, b.resume);
  } else if (const auto* g = std::get_if<GotoArgs>(&x)) {
    const auto& b = std::get<GotoArgs>(y);
    ASSERT_EQ(g->waypoints.size(), b.waypoints.size());
    for (size_t i = 0; i < b.waypoints.size(); ++i) {
      EXPECT_EQ(g->waypoints[i].position.lat_deg, b.waypoints[i].position.lat_deg);
      EXPECT_EQ(g->waypoints[i].position.lon_deg, b.waypoints[i].position.lon_deg);
    }
    EXPECT_EQ(g->capture_radius_m, b.capture_radius_m);
    EXPECT_EQ(g->loop, b.loop);
    EXPECT_EQ(g->first, b.first);
  } else if (const auto* yo = std::get_if<YoArgs>(&x)) {
    ExpectSameYo(*yo, std::get<YoArgs>(y));
  } else if (const auto* h = std::get_if<HeadingArgs>(&x)) {
    const auto& b = std::get<HeadingArgs>(y);
    EXPECT_EQ(h->heading_deg, b.heading_deg);
    EXPECT_EQ(h->duration_s, b.duration_s);
  }
}

void ExpectSameMission(const Mission& a, const Mission& b) {
  EXPECT_EQ(a.glider, b.glider);
  ASSERT_EQ(a.origin.has_value(), b.origin.has_value());
  if (a.origin) {
    EXPECT_EQ(a.origin->lat_deg, b.origin->lat_deg);
    EXPECT_EQ(a.origin->lon_deg, b.origin->lon_deg);
  }
  ASSERT_EQ(a.start.has_value(), b.start.has_value());
  if (a.start) {
    EXPECT_EQ(a.start->lat_deg, b.start->lat_deg);
    EXPECT_EQ(a.start->lon_deg, b.start->lon_deg);
  }
  EXPECT_EQ(a.start_time_s, b.start_time_s);
  EXPECT_EQ(a.control_cycle_s, b.control_cycle_s);
  EXPECT_EQ(a.current_correction, b.current_correction);
  EXPECT_EQ(a.surface_depth_m, b.surface_depth_m);
  EXPECT_EQ(a.altimeter_range_m, b.altimeter_range_m);
  EXPECT_EQ(a.dr_aoa_deg, b.dr_aoa_deg);
  EXPECT_EQ(a.noise.gps_m, b.noise.gps_m);
  EXPECT_EQ(a.noise.depth_m, b.noise.depth_m);
  EXPECT_EQ(a.noise.heading_deg, b.noise.heading_deg);
  EXPECT_EQ(a.noise.pitch_deg, b.noise.pitch_deg);
  EXPECT_EQ(a.noise.altimeter_m, b.noise.altimeter_m);
  EXPECT_EQ(a.noise.lag_s, b.noise.lag_s);
  EXPECT_EQ(a.noise.seed, b.noise.seed);
  const EnergyOverrides &e = a.energy, &f = b.energy;
  EXPECT_EQ(e.battery_j, f.battery_j);
  EXPECT_EQ(e.hotel_w, f.hotel_w);
  EXPECT_EQ(e.science_w, f.science_w);
  EXPECT_EQ(e.pump_efficiency, f.pump_efficiency);
  EXPECT_EQ(e.gps_w, f.gps_w);
  EXPECT_EQ(e.comm_w, f.comm_w);
  EXPECT_EQ(e.battery_motor_w, f.battery_motor_w);
  EXPECT_EQ(e.fin_motor_w, f.fin_motor_w);
  ASSERT_EQ(a.behaviors.size(), b.behaviors.size());
  for (size_t i = 0; i < a.behaviors.size(); ++i) ExpectSameBehavior(a.behaviors[i], b.behaviors[i]);
}

Mission ReadBack(const Mission& m) {
  std::string error;
  const std::string text = FormatMission(m, "a test\nof two lines");
  std::optional<Mission> back = ParseMission(text, "written.toml", &error);
  EXPECT_TRUE(back) << error << "\n" << text;
  return back.value_or(Mission{});
}

TEST(MissionWriter, EveryShippedMissionReadsBackTheSame) {
  int n = 0;
  for (const auto& dir : {"missions", "missions/slocum"}) {
    for (const auto& entry : std::filesystem::directory_iterator(SourcePath(dir))) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".toml" && ext != ".mi") continue;
      std::string error;
      const std::optional<Mission> m = LoadMission(entry.path().string(), &error);
      ASSERT_TRUE(m) << error;
      SCOPED_TRACE(entry.path().string());
      ExpectSameMission(*m, ReadBack(*m));
      ++n;
    }
  }
  EXPECT_GE(n, 5);  // four .toml and a .mi at least
}

TEST(MissionWriter, EveryFieldReadsBackTheSame) {
  Mission m;
  m.glider = "seaglider_surface";
  m.origin = GeoOrigin{27.123456789012345, -91.1};
  m.start = LatLon{27.2, -91.05};
  m.start_time_s = *ParseUtc("2026-03-01T12:34:56Z");
  m.control_cycle_s = 2.5;
  m.current_correction = true;
  m.surface_depth_m = 0.75;
  m.altimeter_range_m = 40;
  m.dr_aoa_deg = 3.1;
  m.noise = {2.5, 0.1, 1, 0.5, 0.2, 1.5, 42};
  m.energy.battery_j = 1e7;
  m.energy.pump_efficiency = 0.4;
  AbortArgs a;
  a.max_depth_m = 900, a.max_mission_s = 86400, a.no_progress_s = 3600, a.stuck_s = 300;
  a.no_depth_change_s = 600, a.min_battery_pct = 10;
  SurfaceArgs s;
  s.every_s = 7200, s.at_waypoint = true, s.when_done = false, s.gps_fix_s = 90, s.comm_s = 30;
  s.climb_pitch_deg = 20, s.climb_bladder_cc = 300, s.resume = false;
  GotoArgs g;
  g.waypoints = {{{27.21, -91.0}, {}}, {{27.3, -90.95}, {}}};
  g.capture_radius_m = 150, g.loop = true, g.first = 1;
  YoArgs yo;
  yo.dive_depth_m = 500, yo.dive_altitude_m = 15, yo.climb_depth_m = 10;
  yo.dive_pitch_deg = -20, yo.climb_pitch_deg = 22, yo.dive_bladder_cc = -200;
  yo.climb_bladder_cc = 250, yo.dive_timeout_s = 4000, yo.climb_timeout_s = 5000;
  yo.half_cycles = 7, yo.first = Leg::kClimb;
  YoArgs dive;
  dive.one_leg = true, dive.half_cycles = 1, dive.dive_depth_m = 30, dive.dive_altitude_m = 5;
  dive.dive_pitch_deg = -15, dive.dive_timeout_s = 900;
  YoArgs climb;
  climb.one_leg = true, climb.half_cycles = 1, climb.first = Leg::kClimb;
  climb.climb_depth_m = 2, climb.climb_pitch_deg = 30, climb.climb_bladder_cc = 100;
  HeadingArgs h;
  h.heading_deg = -45.5, h.duration_s = 600;
  m.behaviors = {a, s, g, yo, dive, climb, h};
  ExpectSameMission(m, ReadBack(m));
}

TEST(MissionWriter, NumbersAreShortAndTheCommentIsTomlComments) {
  Mission m;
  m.origin = GeoOrigin{25, -95};
  const std::string text = FormatMission(m, "planned in glider-viewer\n");
  EXPECT_EQ(text.rfind("# planned in glider-viewer\n[mission]\norigin = [25, -95]\n", 0), 0u)
      << text;
  EXPECT_NE(text.find("control_cycle_s = 4\n"), std::string::npos) << text;
}

TEST(MissionWriter, AYoStartingWithAClimbIsFirstLegClimb) {
  std::string error;
  const auto m = ParseMission(
      "[[behavior]]\ntype = \"yo\"\ndive_depth_m = 50\nclimb_depth_m = 5\nfirst_leg = \"climb\"\n",
      "m.toml", &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(std::get<YoArgs>(m->behaviors[0]).first, Leg::kClimb);
  EXPECT_FALSE(ParseMission(
      "[[behavior]]\ntype = \"yo\"\ndive_depth_m = 50\nclimb_depth_m = 5\nfirst_leg = \"up\"\n",
      "m.toml", &error));
  EXPECT_EQ(error, "m.toml:5: first_leg: 'up': expected \"dive\" or \"climb\"");
}

}  // namespace
}  // namespace glider::sim::mission
