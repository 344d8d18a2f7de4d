// Every glider model in models/ that this folder covers: it loads with the plugin and the
// conventions every tool relies on, its added-mass feedback has a margin, a neutral glider at rest
// stays at rest, and a sawtooth flown with the pitch autopilot glides at the analytic balance of
// PARAMETERS.md section 7 with the mass at the pitch-moment trim, and a sideslip dies out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "glider_checks.h"
#include "plugin/mujoco/hydro_plugin.h"
#include "reference/steady_glide.h"
#include "tests/test_util.h"

namespace glider::testing {
namespace {

struct ModelCase {
  const char* name;
  const char* path;      // in the repository
  double dive_pitch_deg;  // the sawtooth: dive at this pitch, climb at minus it
  double mb_kg;           // net buoyancy of the dive (minus it in the climb)
};

void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

class GliderModelTest : public MujocoTest, public ::testing::WithParamInterface<ModelCase> {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    std::string error;
    m_ = sim::LoadModel(SourcePath(GetParam().path), &error);
    ASSERT_TRUE(m_) << error;
    d_.reset(mj_makeData(m_.get()));
    auto g = sim::GliderModel::Find(m_.get(), &error);
    ASSERT_TRUE(g) << error;
    g_ = *g;
  }

  sim::ModelPtr m_;
  sim::DataPtr d_;
  sim::GliderModel g_;
};

TEST_P(GliderModelTest, LoadsWithThePluginAndTheConventions) {
  EXPECT_EQ(m_->nplugin, 1);
  EXPECT_GE(g_.sensor_adr, 0);
  EXPECT_GE(g_.cb_site, 0);
  ASSERT_GE(g_.bladder, 0);
  ASSERT_GE(g_.mass_x, 0);
  ASSERT_GE(g_.mass_roll, 0);
  EXPECT_GE(g_.mass_slide_qpos, 0);
  EXPECT_GE(g_.mass_hinge_qpos, 0);
  EXPECT_EQ(m_->opt.density, 0);
  EXPECT_EQ(m_->opt.viscosity, 0);
  // the hull's frame is the CB's: the cb site sits at the hull origin with the hull's axes
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m_->site_pos[3 * g_.cb_site + i], 0);
  EXPECT_EQ(m_->site_quat[4 * g_.cb_site], 1);
  // the inertias are diagonal in the body axes (ParamsFromModel relies on it)
  const int mover = MovableMassBody(m_.get(), g_);
  for (int b : {g_.hull, mover}) EXPECT_EQ(m_->body_iquat[4 * b], 1) << "body " << b;

  // neutral displaced mass: weight-bearing mass = rho V at zero bladder
  const reference::Params p = ParamsFromModel(m_.get(), g_);
  const double rho = ConfigNumber(m_.get(), g_.instance, "water_density");
  const double volume = ConfigNumber(m_.get(), g_.instance, "volume");
  EXPECT_NEAR(p.m_s + p.m_r, rho * volume, 1e-9);
  // the movable mass sits at the neutral r_rx = m_s |r_sx| / m_r at slide position 0
  EXPECT_NEAR(g_.rrx_neutral, p.m_s * std::fabs(p.r_s.x()) / p.m_r, 1e-8);
  // the slide range and the mass_x control range are the same travel
  const int slide = m_->actuator_trnid[2 * g_.mass_x];
  EXPECT_EQ(m_->jnt_range[2 * slide], m_->actuator_ctrlrange[2 * g_.mass_x]);
  EXPECT_EQ(m_->jnt_range[2 * slide + 1], m_->actuator_ctrlrange[2 * g_.mass_x + 1]);
  // the welded share of M_A: m_iso = (min + max of diag M_A) / 2
  const char* welded_name = mj_getPluginConfig(m_.get(), g_.instance, "added_mass_body");
  ASSERT_TRUE(welded_name);
  const int welded = mj_name2id(m_.get(), mjOBJ_BODY, welded_name);
  ASSERT_GE(welded, 0);
  EXPECT_NEAR(m_->body_mass[welded], 0.5 * (p.M_A.minCoeff() + p.M_A.maxCoeff()), 1e-9);
  EXPECT_EQ(m_->body_gravcomp[welded], 1);
}

TEST_P(GliderModelTest, AddedMassFeedbackHasAMargin) {
  const auto* plugin = reinterpret_cast<const mujoco::plugin::glider::HydroPlugin*>(
      d_->plugin_data[g_.instance]);
  ASSERT_TRUE(plugin);
  const double locked = plugin->lag_spectral_radius();
  // internal joints free, over the whole mass travel and roll range
  const double worst = sim::WorstLagRadius(m_.get(), d_.get(), g_, ModelResidual(m_.get(), g_));
  std::printf("%s: lag spectral radius %.4f (internal joints locked), %.4f (worst, joints free)\n",
              GetParam().name, locked, worst);
  EXPECT_LT(locked, 0.5);
  EXPECT_GT(locked, 0.1);
  EXPECT_LT(worst, 0.5);  // the plugin refuses 0.85; keep a margin of at least 0.5
  EXPECT_GT(worst, 0.1);  // a real residual is fed back
}

TEST_P(GliderModelTest, NeutralGliderAtRestStaysAtRest) {
  for (int i = 0; i < 60000; ++i) mj_step(m_.get(), d_.get());  // 600 s
  for (int i = 0; i < m_->nv; ++i) EXPECT_LT(std::fabs(d_->qvel[i]), 1e-9) << "dof " << i;
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::fabs(d_->qpos[i]), 1e-6) << "position " << i;
  EXPECT_NEAR(d_->sensordata[g_.sensor_adr + mujoco::plugin::glider::kSensorNetBuoyancy], 0, 1e-12);
}

TEST_P(GliderModelTest, SawtoothGlidesAtTheAnalyticBalance) {
  const ModelCase& c = GetParam();
  // level and neutral, to the dive over 100 s, hold; to the climb over 100 s, hold
  char csv[400];
  std::snprintf(csv, sizeof(csv),
                "t,pitch_deg,mb_kg\n0,0,0\n100,%g,%g\n600,%g,%g\n700,%g,%g\n1200,%g,%g\n",
                c.dive_pitch_deg, c.mb_kg, c.dive_pitch_deg, c.mb_kg, -c.dive_pitch_deg, -c.mb_kg,
                -c.dive_pitch_deg, -c.mb_kg);
  std::unique_ptr<sim::Flight> f = MakeFlight(m_.get(), d_.get(), csv);
  ASSERT_TRUE(f);
  const reference::Params p = ParamsFromModel(m_.get(), g_);
  double depth_max = 0;
  for (double t_end : {600.0, 1200.0}) {
    ASSERT_TRUE(FlyTo(f.get(), d_.get(), t_end, [&](const sim::GliderState& s) {
      depth_max = std::max(depth_max, s.depth);
    }, 100));
    const sim::GliderState s = f->State();
    const bool dive = t_end < 1000;
    const double pitch_ref = dive ? c.dive_pitch_deg : -c.dive_pitch_deg;
    const reference::SteadyGlide expect = reference::steady_glide(p, s.pitch_deg * kDegree, s.mb_kg);
    const double xi_deg = s.pitch_deg - s.alpha_deg;
    const double trim = reference::trim_mass_position(p, s.pitch_deg * kDegree, s.mb_kg);
    std::printf("%s %s: pitch %.4f deg, m_b %.4f kg: V %.5f m/s (analytic %.5f), alpha %.5f deg "
                "(%.5f), glide %.4f deg (%.4f), r_rx %.5f m (trim %.5f)\n",
                c.name, dive ? "dive" : "climb", s.pitch_deg, s.mb_kg, s.speed, expect.V,
                s.alpha_deg, expect.alpha / kDegree, xi_deg, expect.xi / kDegree, s.rrx_m, trim);
    EXPECT_NEAR(s.pitch_deg, pitch_ref, 0.05);
    EXPECT_NEAR(s.mb_kg, dive ? c.mb_kg : -c.mb_kg, 1e-9);
    EXPECT_NEAR(s.speed, expect.V, 0.005 * expect.V);
    EXPECT_NEAR(s.alpha_deg, expect.alpha / kDegree, 0.005 * std::fabs(expect.alpha / kDegree));
    EXPECT_NEAR(xi_deg, expect.xi / kDegree, 0.005 * std::fabs(expect.xi / kDegree));
    EXPECT_LT(dive ? xi_deg : -xi_deg, 0);  // descending in the dive, ascending in the climb
    EXPECT_NEAR(s.beta_deg, 0, 1e-3);       // wings level
    EXPECT_NEAR(s.roll_deg, 0, 1e-3);
    // the autopilot holds the mass at the pitch-moment balance (within the drives' sag, < 0.2 mm)
    EXPECT_NEAR(s.rrx_m, trim, 3e-4);
  }
  EXPECT_GT(depth_max, 50);  // it really dived
}

TEST_P(GliderModelTest, SideslipDiesOut) {
  // a 3 deg sideslip kicked into the steady dive and climb of the sawtooth is gone 300 s later
  const ModelCase& c = GetParam();
  for (double sign : {1.0, -1.0}) {
    const SlipResponse r = KickSideslip(m_.get(), d_.get(), g_, c.dive_pitch_deg * sign,
                                        c.mb_kg * sign);
    std::printf("%s %s: 3 deg sideslip -> %.2e deg after 300 s (heading %+.2f deg)\n", c.name,
                sign > 0 ? "dive" : "climb", r.final_beta, r.heading_change);
    EXPECT_LT(r.final_beta, 0.05) << (sign > 0 ? "dive" : "climb");
    // and never grows past the kick (the calibrated Slocum's climb decays slowest: 1.4 deg at 30 s)
    EXPECT_LT(r.max_beta_after_30s, 3.0) << (sign > 0 ? "dive" : "climb");
    mj_resetData(m_.get(), d_.get());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, GliderModelTest,
    ::testing::Values(
        // Zhang's operating point (m_b = 0.3 kg, the pump's limit) at a Slocum-like 35 deg
        ModelCase{"seawing", "models/seawing/seawing.xml", -35, 0.3},
        // the sea-data operating point: 26 deg, and 0.2 kg inside the +-233 cc pump at 1025
        ModelCase{"slocum_calibrated", "models/slocum_calibrated/slocum_calibrated.xml", -26, 0.2},
        // the paper's Slocum numbers: its validation glide
        ModelCase{"template", "models/template/glider_template.xml", -35, 0.27}),
    [](const ::testing::TestParamInfo<ModelCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace glider::testing
