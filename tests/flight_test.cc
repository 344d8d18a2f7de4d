// Flights through the paper's cycle (missions/): the pitch autopilot, the steady glides of the
// holds, and the current's effect on the ground track.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "reference/steady_glide.h"
#include "sim/flight.h"
#include "test_util.h"

namespace glider::testing {
namespace {

constexpr double kDeg = M_PI / 180;

struct CycleLog {
  std::vector<sim::GliderState> states;  // one per second
  double ctrl_min = 1, ctrl_max = -1;    // mass_x set points commanded
};

CycleLog FlyCycle(const std::string& mission, bool start_at_rest = false) {
  CycleLog log;
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  std::string error;
  auto schedule = sim::Schedule::Load(SourcePath(mission), &error);
  EXPECT_TRUE(schedule) << error;
  sim::FlightOptions options;
  options.heading_deg = 0;  // north, as in the paper
  options.start_at_rest = start_at_rest;
  auto flight = sim::Flight::Create(m.get(), d.get(), schedule, options, &error);
  EXPECT_TRUE(flight) << error;
  if (!flight) return log;
  const int per_second = static_cast<int>(std::lround(1 / m->opt.timestep));
  log.states.push_back(flight->State());
  for (int i = 1; i <= 600 * per_second; ++i) {
    EXPECT_TRUE(flight->Step(&error)) << error;
    const sim::GliderModel& g = flight->glider();
    log.ctrl_min = std::min(log.ctrl_min, d->ctrl[g.mass_x]);
    log.ctrl_max = std::max(log.ctrl_max, d->ctrl[g.mass_x]);
    if (i % per_second == 0) log.states.push_back(flight->State());
  }
  return log;
}

TEST(PaperCycleFlight, PitchAutopilotSettlesWithoutHittingTheMassLimits) {
  const CycleLog log = FlyCycle("missions/paper_cycle.csv");
  ASSERT_EQ(log.states.size(), 601u);
  // the holds: settle within 0.5 deg after the ramps, and stay there
  double worst = 0;
  for (int t = 175; t <= 250; ++t) worst = std::max(worst, std::fabs(log.states[t].pitch_deg + 35));
  for (int t = 375; t <= 450; ++t) worst = std::max(worst, std::fabs(log.states[t].pitch_deg - 35));
  for (int t = 575; t <= 600; ++t) worst = std::max(worst, std::fabs(log.states[t].pitch_deg));
  std::printf("worst pitch error in the holds: %.3f deg; mass set points %.4f .. %.4f m\n", worst,
              log.ctrl_min, log.ctrl_max);
  EXPECT_LT(worst, 0.5);
  EXPECT_GT(log.ctrl_min, -0.05 + 1e-3);
  EXPECT_LT(log.ctrl_max, 0.05 - 1e-3);
  for (const sim::GliderState& s : log.states) {
    ASSERT_TRUE(std::isfinite(s.depth) && std::isfinite(s.speed) && std::isfinite(s.pitch_deg));
  }
}

TEST(PaperCycleFlight, HoldsReachTheAnalyticSteadyGlide) {
  const CycleLog log = FlyCycle("missions/paper_cycle.csv");
  const reference::Params p;
  for (int t : {250, 450}) {
    const sim::GliderState& s = log.states[t];
    const reference::SteadyGlide e = reference::steady_glide(p, s.pitch_deg * kDeg, s.mb_kg);
    std::printf("t = %d s: pitch %.3f deg, V %.4f (analytic %.4f) m/s, alpha %.4f (%.4f) deg, "
                "glide %.3f (%.3f) deg\n", t, s.pitch_deg, s.speed, e.V, s.alpha_deg,
                e.alpha / kDeg, s.pitch_deg - s.alpha_deg, e.xi / kDeg);
    EXPECT_NEAR(s.speed, e.V, 0.005 * e.V) << t;
    EXPECT_NEAR(s.alpha_deg, e.alpha / kDeg, 0.005 * std::fabs(e.alpha / kDeg)) << t;
    EXPECT_NEAR(s.pitch_deg - s.alpha_deg, e.xi / kDeg, 0.005 * std::fabs(e.xi / kDeg)) << t;
  }
}

TEST(PaperCycleFlight, CurrentShiftsTheGroundTrackByCurrentTimesTime) {
  const CycleLog still = FlyCycle("missions/paper_cycle.csv");
  // moving with the water from the start (the default): the water-relative flight is the same,
  // exactly
  const CycleLog with = FlyCycle("missions/paper_cycle_current.csv");
  const double v_c_north = -0.12;  // Table 5: 0.12 m/s towards the south
  double worst_exact = 0;
  for (int t = 0; t <= 600; t += 10) {
    worst_exact = std::max(worst_exact, std::fabs(with.states[t].north - still.states[t].north -
                                                  v_c_north * t));
    EXPECT_NEAR(with.states[t].depth, still.states[t].depth, 1e-6);
    EXPECT_NEAR(with.states[t].east, still.states[t].east, 1e-6);
  }
  EXPECT_LT(worst_exact, 1e-6);
  // from rest over ground, as the paper's run starts, the water first has to carry the glider
  // along (a 0.12 m/s flow pushes it with a few hundredths of a newton): the shift lags v_c t
  // by that pick-up, then grows at v_c once the glider drifts with the water
  const CycleLog from_rest = FlyCycle("missions/paper_cycle_current.csv", true);
  auto shift = [&](int t) { return from_rest.states[t].north - still.states[t].north; };
  std::printf("ground-track shift from rest: %.3f m after 300 s, %.3f m after 600 s (v_c t = "
              "%.1f m); moving with the water from the start: worst deviation %.2e m\n",
              shift(300), shift(600), v_c_north * 600, worst_exact);
  EXPECT_NEAR(shift(600) - shift(300), v_c_north * 300, 0.02 * std::fabs(v_c_north * 300));
  // the pick-up is slow: end-on, only skin friction (K_D0) drags the hull along
  EXPECT_NEAR(shift(600), v_c_north * 600, 0.25 * std::fabs(v_c_north * 600));
  EXPECT_GT(shift(600), v_c_north * 600);  // it lags, never leads
}

}  // namespace
}  // namespace glider::testing
