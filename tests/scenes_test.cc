// Gliders where they meet the world: landing on a flat and a sloped seabed and lifting off
// again, and floating at the sea surface and diving from there (models/scenes/).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "plugin/physics/hull_immersion.h"
#include "sim/flight.h"
#include "sim/mujoco_guard.h"
#include "test_util.h"

namespace glider::testing {
namespace {

constexpr double kHullRadius = 0.107;  // the Slocum's capsule

// the arena (and stack) every mjData of the model gets, bytes
size_t d_narena(const mjModel* m) { return static_cast<size_t>(m->narena); }

struct Scene {
  sim::ModelPtr m;
  sim::DataPtr d;
  std::unique_ptr<sim::Flight> flight;
};

Scene Open(const std::string& scene, const std::string& schedule, double depth0,
           double heading = 90) {
  Scene s;
  std::string error;
  s.m = sim::LoadModel(SourcePath("models/scenes/" + scene), &error);
  EXPECT_TRUE(s.m) << error;
  s.m->opt.enableflags |= mjENBL_ENERGY;
  s.d.reset(mj_makeData(s.m.get()));
  auto sched = sim::Schedule::Parse(schedule, scene, &error);
  EXPECT_TRUE(sched) << error;
  sim::FlightOptions options;
  options.depth0 = depth0;
  options.heading_deg = heading;
  s.flight = sim::Flight::Create(s.m.get(), s.d.get(), sched, options, &error);
  EXPECT_TRUE(s.flight) << error;
  return s;
}

// flies until time t; returns the largest kinetic energy seen (J)
double FlyTo(Scene& s, double t) {
  double peak = 0;
  std::string error;
  while (s.d->time < t - 1e-9) {
    EXPECT_TRUE(s.flight->Step(&error)) << error;
    peak = std::max(peak, s.d->energy[1]);
  }
  return peak;
}

double MaxSpeed(const Scene& s) {
  double v = 0;
  for (int i = 0; i < s.m->nv; ++i) v = std::max(v, std::fabs(s.d->qvel[i]));
  return v;
}

// descend heavy with the mass forward, stop the mass at neutral, rest, then turn light
const char* kLanding =
    "t,rrx_m,mb_kg\n0,0.4016,0\n20,0.4216,0.27\n150,0.4216,0.27\n170,0.4016,0.27\n"
    "400,0.4016,0.27\n401,0.4016,-0.27\n600,0.4016,-0.27\n";

TEST(Seafloor, FlatLandingRestsAndLiftsOff) {
  Scene s = Open("slocum_paper_seafloor_flat.xml", kLanding, 20);
  const double peak = FlyTo(s, 350);
  // at rest on the belly: the capsule's radius above the seabed at z = -30
  const sim::GliderState rest = s.flight->State();
  const double height = 30 - rest.depth;
  std::printf("flat seabed: CB %.5f m above the bed (hull radius %.3f), pitch %.3f deg, roll "
              "%.3f deg, peak kinetic energy %.3f J\n", height, kHullRadius, rest.pitch_deg,
              rest.roll_deg, peak);
  EXPECT_NEAR(height, kHullRadius, 1e-3);  // no more than 1 mm into the sediment
  EXPECT_NEAR(rest.pitch_deg, 0, 0.5);
  EXPECT_NEAR(rest.roll_deg, 0, 0.5);
  EXPECT_LT(peak, 20);
  // no jitter: still for the last 50 s of the rest
  double jitter = 0;
  while (s.d->time < 400 - 1e-9) {
    FlyTo(s, s.d->time + 1);
    jitter = std::max(jitter, MaxSpeed(s));
  }
  EXPECT_LT(jitter, 1e-4);
  // light again: it lifts off
  double liftoff = -1;
  while (s.d->time < 600 - 1e-9 && liftoff < 0) {
    FlyTo(s, s.d->time + 0.5);
    if (30 - s.flight->State().depth > kHullRadius + 0.01) liftoff = s.d->time - 401;
  }
  std::printf("lift-off 1 cm above the rest %.1f s after turning light\n", liftoff);
  EXPECT_GT(liftoff, 0);
  EXPECT_LT(liftoff, 60);
  FlyTo(s, 600);
  EXPECT_LT(s.flight->State().depth, 25);  // on its way up
}

TEST(Seafloor, SlopedLandingRestsAlongTheSlope) {
  // heading south, where the 10 deg slope rises to meet it
  Scene s = Open("slocum_paper_seafloor_slope.xml", kLanding, 20, 180);
  FlyTo(s, 350);
  const sim::GliderState a = s.flight->State();
  FlyTo(s, 400);
  const sim::GliderState rest = s.flight->State();
  // distance of the CB from the plane along its normal (0, sin 10, cos 10) through (0, 0, -30)
  const double slope = 10 * M_PI / 180;
  const double height = rest.north * std::sin(slope) + (30 - rest.depth) * std::cos(slope);
  std::printf("sloped seabed: CB %.5f m from the bed, pitch %.3f deg, slid %.2e m in 50 s\n",
              height, rest.pitch_deg, std::hypot(rest.north - a.north, rest.east - a.east));
  EXPECT_NEAR(height, kHullRadius, 1e-3);
  EXPECT_NEAR(rest.pitch_deg, 10, 0.5);  // nose up the slope
  EXPECT_LT(std::hypot(rest.north - a.north, rest.east - a.east), 1e-3);  // sediment holds it
  EXPECT_LT(MaxSpeed(s), 1e-4);
}

// the draft of a level hull whose submerged share is `share`: the CB depth below the surface
double LevelDraft(double share) {
  double lo = -kHullRadius, hi = kHullRadius;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    double s, h;
    physics::CircleSegmentBelow(mid, kHullRadius, &s, &h);
    (s < share ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);  // water line above the axis = depth of the axis
}

TEST(Surface, FloatsTailUpAndDivesAgain) {
  const char* schedule =
      "t,rrx_m,bladder_cc\n0,0.4016,270\n300,0.4016,270\n310,0.4516,270\n600,0.4516,270\n"
      "601,0.4516,-270\n800,0.4516,-270\n";
  Scene s = Open("slocum_paper_surface.xml", schedule, 5);
  const double peak = FlyTo(s, 300);
  const sim::GliderState level = s.flight->State();
  // level float: the submerged share carries the weight, 57 kg of 1000 kg/m^3 (0.057 + 0.00027)
  const double share = 57.0 / (1000 * (0.057 + 0.00027));
  const double draft = LevelDraft(share);
  const double immersed = s.d->sensordata[s.flight->glider().sensor_adr + 5];
  std::printf("floating level: CB %.5f m deep (static balance %.5f), submerged %.5f (%.5f), "
              "pitch %.3f deg\n", level.depth, draft, immersed, share, level.pitch_deg);
  EXPECT_NEAR(level.depth, draft, 1e-3);
  EXPECT_NEAR(immersed, share, 1e-3);
  EXPECT_NEAR(level.pitch_deg, 0, 0.5);
  EXPECT_LT(peak, 20);
  // battery forward: the nose goes down and the tail comes out of the water
  FlyTo(s, 600);
  const sim::GliderState tail_up = s.flight->State();
  // the top edge of the hull cylinder's aft end (0.725 m behind the CB)
  const double p = tail_up.pitch_deg * M_PI / 180;
  const double tail_z = -tail_up.depth - 0.725 * std::sin(p) + kHullRadius * std::cos(p);
  std::printf("battery forward: pitch %.2f deg, CB %.3f m deep, top of the tail end %.3f m "
              "above water\n", tail_up.pitch_deg, tail_up.depth, tail_z);
  EXPECT_LT(tail_up.pitch_deg, -20);
  EXPECT_GT(tail_z, 0.02);
  EXPECT_LT(MaxSpeed(s), 0.05);
  // heavy: it dives again from the surface
  FlyTo(s, 800);
  EXPECT_GT(s.flight->State().depth, 20);
  EXPECT_EQ(s.d->sensordata[s.flight->glider().sensor_adr + 5], 1);
}

TEST(Surface, FlowForcesFadeWithTheSubmergedShare) {
  std::string error;
  sim::ModelPtr m = sim::LoadModel(SourcePath("models/scenes/slocum_paper_surface.xml"), &error);
  ASSERT_TRUE(m) << error;
  sim::DataPtr d(mj_makeData(m.get()));
  auto water_force = [&](double z) {
    mj_resetData(m.get(), d.get());
    d->qpos[2] = z;
    d->qvel[0] = 0.5;  // forward (east) through still water, level
    d->qvel[2] = 0.05;
    mj_forward(m.get(), d.get());
    // the free joint's passive force less gravity compensation and buoyancy
    const double f = d->sensordata[5];
    const double buoyancy = 1000 * 9.81 * 0.057 * f;
    return std::array<double, 2>{d->qfrc_passive[0] - d->qfrc_gravcomp[0],
                                 d->qfrc_passive[2] - d->qfrc_gravcomp[2] - buoyancy};
  };
  const auto deep = water_force(-5);
  const auto half = water_force(0);  // the level hull cut through its axis: half under
  EXPECT_NEAR(d->sensordata[5], 0.5, 1e-12);
  EXPECT_NEAR(half[0], 0.5 * deep[0], 1e-9);
  EXPECT_NEAR(half[1], 0.5 * deep[1], 1e-9);
  EXPECT_GT(std::fabs(deep[1]), 0.01);
}

TEST_F(MujocoTest, TheArenaHoldsEveryContactOfAHullRammedIntoTheSeabed) {
  // the worst contact case: the hull pushed into the seabed at attitudes that put every contact
  // geom (capsule, wings, fin) through it at once; 32 KB ran out at 14 contacts
  for (const std::string scene : {"slocum_paper_seafloor_flat.xml",
                                  "slocum_calibrated_seafloor_flat.xml",
                                  "seaglider_seafloor_flat.xml", "slocum_paper_seafloor_slope.xml",
                                  "seaglider_seafloor_slope.xml"}) {
    std::string error;
    sim::ModelPtr m = sim::LoadModel(SourcePath("models/scenes/" + scene), &error);
    ASSERT_TRUE(m) << error;
    int most = 0;
    size_t peak = 0;
    for (double roll : {0.0, 90.0, 180.0}) {
      for (double depth : {30.3, 31.0}) {
        sim::DataPtr d(mj_makeData(m.get()));
        d->qpos[2] = -depth;  // the slope is 30 m down at the origin too
        const double r = roll * M_PI / 360;
        d->qpos[3] = std::cos(r);
        d->qpos[4] = std::sin(r);
        for (int i = 0; i < 20; ++i) {
          ASSERT_TRUE(sim::GuardedStep(m.get(), d.get(), &error)) << scene << ": " << error;
          most = std::max(most, d->ncon);
        }
        peak = std::max(peak, static_cast<size_t>(d->maxuse_arena + d->maxuse_stack));
      }
    }
    TakeWarnings();  // thrown out of the seabed, it may well diverge: not the point here
    EXPECT_GE(most, 10) << scene;  // every contact geom through the seabed
    EXPECT_LT(peak, d_narena(m.get()) / 2) << scene << ": " << most << " contacts";
    std::printf("%s: %d contacts, %zu of %zu arena bytes\n", scene.c_str(), most, peak,
                d_narena(m.get()));
  }
}

}  // namespace
}  // namespace glider::testing
