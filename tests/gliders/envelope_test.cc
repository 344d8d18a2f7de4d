// The flight envelope a pilot in training pushes (issue 12): cross currents and a current that
// changes, a glider shoved broadside, a seabed landing and floating at the surface.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "glider_checks.h"
#include "plugin/mujoco/hydro_plugin.h"
#include "tests/test_util.h"

namespace glider::testing {
namespace {

class EnvelopeTest : public MujocoTest {
 protected:
  void Load(const char* path) {
    std::string error;
    m_ = sim::LoadModel(SourcePath(path), &error);
    ASSERT_TRUE(m_) << error;
    d_.reset(mj_makeData(m_.get()));
  }
  // a flight through schedule text, or none; null (and a failure) on error
  std::unique_ptr<sim::Flight> Make(const std::string& csv, const sim::FlightOptions& o) {
    if (!csv.empty()) return MakeFlight(m_.get(), d_.get(), csv, o);
    std::string error;
    std::unique_ptr<sim::Flight> f = sim::Flight::Create(m_.get(), d_.get(), std::nullopt, o,
                                                         &error);
    EXPECT_TRUE(f) << error;
    return f;
  }
  sim::ModelPtr m_;
  sim::DataPtr d_;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// the paper's cycle through the water, sampled every second
struct WaterFlight {
  std::vector<double> depth, pitch, speed;
  double max_roll = 0;
};

TEST_F(EnvelopeTest, CrossCurrentsStartingWithTheWaterLeaveTheFlightThroughTheWaterAsItIs) {
  Load("models/slocum_paper/slocum_paper.xml");
  const std::string cycle = ReadFile(SourcePath("missions/paper_cycle.csv"));
  auto fly = [&](double vc, double beta_c_deg) {
    sim::FlightOptions o;
    o.heading_deg = 0;
    o.current_mps = vc;
    o.current_beta_deg = beta_c_deg;
    std::unique_ptr<sim::Flight> f = Make(cycle, o);
    WaterFlight w;
    if (!f) return w;
    EXPECT_TRUE(FlyTo(f.get(), d_.get(), 600, [&](const sim::GliderState& s) {
      w.depth.push_back(s.depth);
      w.pitch.push_back(s.pitch_deg);
      w.speed.push_back(s.speed);
      w.max_roll = std::max(w.max_roll, std::fabs(s.roll_deg));
    }, 100));
    return w;
  };
  const WaterFlight still = fly(0, 0);
  ASSERT_FALSE(still.depth.empty());
  const double still_max = *std::max_element(still.depth.begin(), still.depth.end());
  for (double vc : {0.05, 0.2, 0.5}) {
    // beta_c 0 flows the way the glider heads (north); 90 across it from port; and so on
    for (double beta_c : {0.0, 90.0, 180.0, 270.0}) {
      const WaterFlight w = fly(vc, beta_c);
      ASSERT_EQ(w.depth.size(), still.depth.size());
      double pitch = 0, speed = 0;
      for (size_t i = 0; i < w.depth.size(); ++i) {
        pitch = std::max(pitch, std::fabs(w.pitch[i] - still.pitch[i]));
        speed = std::max(speed, std::fabs(w.speed[i] - still.speed[i]));
      }
      const double max = *std::max_element(w.depth.begin(), w.depth.end());
      std::printf("current %.2f m/s towards %3.0f deg of the heading: max depth %.4f m (still "
                  "%.4f), worst pitch %.2e deg, speed %.2e m/s, |roll| <= %.2e deg\n", vc, beta_c,
                  max, still_max, pitch, speed, w.max_roll);
      EXPECT_NEAR(max, still_max, 1e-3 * still_max);
      EXPECT_LT(pitch, 1e-3 * 35);  // 0.1 % of the cycle's pitch
      EXPECT_LT(speed, 1e-3 * 0.88);
      EXPECT_LT(w.max_roll, 1);
    }
  }
}

TEST_F(EnvelopeTest, ABeamCurrentFromRestOverGroundNoLongerTumblesTheGlider) {
  // issue 12's command: glider-run --heading 0 --current 0.05,0,90, the old start at rest: the
  // water shoves the glider broadside, at 90 deg of incidence, until it drifts with it
  Load("models/slocum_paper/slocum_paper.xml");
  for (double vc : {0.043, 0.05, 0.2}) {
    sim::FlightOptions o;
    o.heading_deg = 0;
    o.current_mps = vc;
    o.current_beta_deg = 90;
    o.start_at_rest = true;
    std::unique_ptr<sim::Flight> f = Make(ReadFile(SourcePath("missions/paper_cycle.csv")), o);
    ASSERT_TRUE(f);
    double max_depth = 0, max_roll = 0, max_pitch = 0, h_min = 1e9, h_max = -1e9;
    ASSERT_TRUE(FlyTo(f.get(), d_.get(), 600, [&](const sim::GliderState& s) {
      max_depth = std::max(max_depth, s.depth);
      max_roll = std::max(max_roll, std::fabs(s.roll_deg));
      max_pitch = std::max(max_pitch, std::fabs(s.pitch_deg));
      if (s.t > 100) {
        const double h = std::remainder(s.heading_deg, 360.0);
        h_min = std::min(h_min, h);
        h_max = std::max(h_max, h);
      }
    }, 10));
    std::printf("from rest in %.3f m/s beam-on: max depth %.2f m, |roll| <= %.2f deg, |pitch| <= "
                "%.2f deg, heading %.1f..%.1f deg once flying\n", vc, max_depth, max_roll,
                max_pitch, h_min, h_max);
    EXPECT_GT(max_depth, 70);      // the still-water cycle reaches 76.6 m (it was 36 m)
    EXPECT_LT(max_roll, 10);       // it was -110 deg
    EXPECT_LT(max_pitch, 40);      // the cycle holds +-35 deg (it was -76 deg)
    EXPECT_LT(h_max - h_min, 90);  // it no longer spins through every heading
  }
}

TEST_F(EnvelopeTest, ARampedBeamCurrentCarriesTheGliderWithoutATumble) {
  Load("models/slocum_paper/slocum_paper.xml");
  sim::FlightOptions o;
  o.heading_deg = 0;
  std::unique_ptr<sim::Flight> f = Make(ReadFile(SourcePath("missions/paper_cycle.csv")), o);
  ASSERT_TRUE(f);
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 200));  // in the -35 deg dive
  std::string error;
  ASSERT_TRUE(f->SetCurrent(0.3, 0, 90, &error)) << error;  // towards the east, beam-on
  double max_roll = 0;
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 200 + o.current_ramp_s + 60,
                    [&](const sim::GliderState& s) {
                      max_roll = std::max(max_roll, std::fabs(s.roll_deg));
                    }));
  const sim::GliderState s = f->State();
  std::printf("0.3 m/s beam current ramped over %.0f s: |roll| <= %.3f deg; 60 s later ground "
              "velocity east %.4f m/s, speed through water %.4f m/s\n", o.current_ramp_s,
              max_roll, s.v_east, s.speed);
  EXPECT_LT(max_roll, 10);
  EXPECT_NEAR(s.v_east, 0.3, 0.01);  // it moves with the water
}

TEST_F(EnvelopeTest, ANeutralGliderFollowsAcceleratingWaterExactly) {
  // a body as heavy as the water it displaces, in water accelerating at a: the pressure
  // gradient rho V a plus the added mass M_A a accelerate m + M_A at exactly a, on every axis,
  // so it stays at rest in the water (no flow past it at all)
  Load("models/slocum_paper/slocum_paper.xml");
  sim::FlightOptions o;
  o.current_ramp_s = 20;
  std::unique_ptr<sim::Flight> f = Make("", o);
  ASSERT_TRUE(f);
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 10));
  std::string error;
  ASSERT_TRUE(f->SetCurrent(0.3, 30, 60, &error)) << error;  // a slanting gust, up and across
  double worst = 0;
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 60, [&](const sim::GliderState& s) {
    worst = std::max(worst, s.speed);
  }));
  const sim::GliderState s = f->State();
  const double ground = std::sqrt(s.v_north * s.v_north + s.v_east * s.v_east +
                                  s.v_down * s.v_down);
  std::printf("neutral glider in water ramped 0 -> 0.3 m/s in 20 s: worst speed through the "
              "water %.2e m/s, ground speed after %.4f m/s\n", worst, ground);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(ground, 0.3, 1e-3);
}

// the mechanical energy of a glider in still water: the bodies' kinetic energy as MuJoCo sees
// it (with the welded share of the added mass), the residual added mass's, and the potential
// of gravity and buoyancy
double Energy(const mjModel* m, mjData* d, const sim::GliderModel& g) {
  mj_forward(m, d);
  std::vector<mjtNum> Mv(m->nv);
  mj_mulM(m, d, Mv.data(), d->qvel);
  double e = 0;
  for (int i = 0; i < m->nv; ++i) e += 0.5 * d->qvel[i] * Mv[i];
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, g.cb_site, vel, 1);
  Eigen::Matrix<double, 6, 1> nu;  // FRD [V; Omega] at the CB
  nu << vel[3], -vel[4], -vel[5], vel[0], -vel[1], -vel[2];
  const auto* p = reinterpret_cast<const mujoco::plugin::glider::HydroPlugin*>(
      d->plugin_data[g.instance]);
  e += 0.5 * nu.dot(p->residual_added_mass() * nu);
  const double gz = -m->opt.gravity[2];
  double displaced = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const double weight = m->body_mass[b] * (1 - m->body_gravcomp[b]);
    e += weight * gz * d->xipos[3 * b + 2];
    displaced += weight;
  }
  // neutral: the water displaced weighs what the glider does, acting at the CB
  e -= displaced * gz * d->site_xpos[3 * g.cb_site + 2];
  return e;
}

TEST_F(EnvelopeTest, ATumblingGliderRecoversAndNeverGainsEnergy) {
  // the neutral Slocum thrown into a tumble and a broadside slide in still water, actuators held
  Load("models/slocum_paper/slocum_paper.xml");
  std::string error;
  const auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  mj_resetDataKeyframe(m_.get(), d_.get(), 0);
  const double v0[6] = {0.1, 0.3, -0.2, 0.5, -0.8, 0.6};  // m/s world, rad/s hull axes
  for (int i = 0; i < 6; ++i) d_->qvel[g->hull_dof + i] = v0[i];
  const double e0 = Energy(m_.get(), d_.get(), *g);
  double last = e0, worst_rise = 0;
  for (int s = 1; s <= 300; ++s) {
    for (int i = 0; i < 100; ++i) mj_step(m_.get(), d_.get());
    const double e = Energy(m_.get(), d_.get(), *g);
    worst_rise = std::max(worst_rise, e - last);
    last = std::min(last, e);
  }
  const mjtNum* v = d_->qvel + g->hull_dof;
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double rate = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
  mj_forward(m_.get(), d_.get());
  const sim::GliderState st = sim::ReadState(m_.get(), d_.get(), *g);
  std::printf("end attitude: roll %.3f pitch %.3f, rrx %.4f, gamma %.3f, depth %.3f, mb %.5f\n",
              st.roll_deg, st.pitch_deg, st.rrx_m, st.gamma_deg, st.depth, st.mb_kg);
  // the energy of the final pose at rest: what is left above it is kinetic
  std::vector<mjtNum> qvel(d_->qvel, d_->qvel + m_->nv);
  mju_zero(d_->qvel, m_->nv);
  const double rest = Energy(m_.get(), d_.get(), *g);
  mju_copy(d_->qvel, qvel.data(), m_->nv);
  std::printf("tumble: energy %.4f J -> %.6f J in 300 s (%.6f J of it kinetic), worst rise over a "
              "second %.2e J; speed %.2e m/s, rate %.2e rad/s\n", e0, last, last - rest,
              worst_rise, speed, rate);
  EXPECT_LT(worst_rise, 1e-6 * std::fabs(e0));  // dissipated, never made
  EXPECT_LT(last - rest, 0.02 * (e0 - rest));
  EXPECT_LT(rate, 0.01);                        // the tumble has stopped
  EXPECT_LT(std::fabs(st.roll_deg), 2);         // upright again
  EXPECT_LT(std::fabs(st.pitch_deg), 5);
  EXPECT_LT(speed, 0.2 * std::sqrt(0.1 * 0.1 + 0.3 * 0.3 + 0.2 * 0.2));  // coasting to rest
}

struct SceneCase {
  const char* name;
  const char* path;
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

class SettleTest : public EnvelopeTest, public ::testing::WithParamInterface<SceneCase> {
 protected:
  // the pitch's swing (max - min) in [t0, t0 + 30 s], after flying to t0
  double Swing(sim::Flight* f, double t0) {
    EXPECT_TRUE(FlyTo(f, d_.get(), t0));
    double lo = 1e9, hi = -1e9;
    EXPECT_TRUE(FlyTo(f, d_.get(), t0 + 30, [&](const sim::GliderState& s) {
      lo = std::min(lo, s.pitch_deg);
      hi = std::max(hi, s.pitch_deg);
    }, 5));
    return hi - lo;
  }
  // the mass_x set point range, as a schedule's rrx_m
  double MassForward() {
    std::string error;
    const auto g = sim::GliderModel::Find(m_.get(), &error);
    EXPECT_TRUE(g) << error;
    return g->rrx_neutral + m_->actuator_ctrlrange[2 * g->mass_x + 1];
  }
};

TEST_P(SettleTest, NoseDownOnTheSeabedComesToRest) {
  Load((std::string("models/scenes/") + GetParam().name + "_seafloor_flat.xml").c_str());
  std::string error;
  const auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  // battery forward, pump heavy
  char csv[100];
  std::snprintf(csv, sizeof(csv), "t,rrx_m,bladder_cc\n0,%.9g,%.9g\n", MassForward(),
                1e3 * m_->actuator_ctrlrange[2 * g->bladder]);
  sim::FlightOptions o;
  std::unique_ptr<sim::Flight> f = Make(csv, o);
  ASSERT_TRUE(f);
  // to the first touch of the bed
  double landed = -1;
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 1500, [&](const sim::GliderState& s) {
    if (landed < 0 && d_->ncon > 0) landed = s.t;
  }, 10));
  ASSERT_GT(landed, 0) << "never reached the seabed";
  sim::FlightOptions again;
  f = Make(csv, again);
  ASSERT_TRUE(f);
  const double swing = Swing(f.get(), landed + 60);
  std::printf("%s: landed at %.0f s; pitch swing 60-90 s later %.3f deg, pitch %.1f deg\n",
              GetParam().name, landed, swing, f->State().pitch_deg);
  EXPECT_LT(swing, 2);  // an oscillation below 1 deg either way
  EXPECT_LT(f->State().pitch_deg, -5);  // and it rests nose down
}

TEST_P(SettleTest, FloatingAtTheSurfaceComesToRest) {
  Load((std::string("models/scenes/") + GetParam().name + "_surface.xml").c_str());
  std::string error;
  const auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  // the pump light from the start: it rises to the surface and floats there
  char csv[100];
  std::snprintf(csv, sizeof(csv), "t,bladder_cc\n0,%.9g\n",
                1e3 * m_->actuator_ctrlrange[2 * g->bladder + 1]);
  sim::FlightOptions o;
  o.depth0 = 3;
  std::unique_ptr<sim::Flight> f = Make(csv, o);
  ASSERT_TRUE(f);
  double surfaced = -1;
  ASSERT_TRUE(FlyTo(f.get(), d_.get(), 600, [&](const sim::GliderState& s) {
    if (surfaced < 0 && s.depth < 0.5) surfaced = s.t;
  }, 10));
  ASSERT_GT(surfaced, 0) << "never surfaced";
  f = Make(csv, o);
  ASSERT_TRUE(f);
  const double swing = Swing(f.get(), surfaced + 60);
  std::printf("%s: surfaced at %.0f s; pitch swing 60-90 s later %.3f deg, depth %.3f m\n",
              GetParam().name, surfaced, swing, f->State().depth);
  EXPECT_LT(swing, 2);
  EXPECT_LT(f->State().depth, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SettleTest,
                         ::testing::Values(SceneCase{"slocum_paper", nullptr},
                                           SceneCase{"slocum_calibrated", nullptr},
                                           SceneCase{"seaglider", nullptr}),
                         [](const ::testing::TestParamInfo<SceneCase>& i) {
                           return std::string(i.param.name);
                         });

}  // namespace
}  // namespace glider::testing
