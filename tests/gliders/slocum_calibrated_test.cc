// The sea-data calibrated Slocum (models/slocum_calibrated): PARAMETERS.md section 4's statement
// "U = 0.38 m/s (0.34 horizontal, 0.18 vertical) at 270 g and 26 deg", its pump, and the recorded
// comet flight (../shared/data/README.md) at the recorded pitch and pumped volume.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "glider_checks.h"
#include "tests/test_util.h"

namespace glider::testing {
namespace {

constexpr char kPath[] = "models/slocum_calibrated/slocum_calibrated.xml";

class CalibratedSlocumTest : public MujocoTest {
 protected:
  void Load(const std::string& from = "", const std::string& to = "") {
    std::string error;
    m_ = from.empty() ? sim::LoadModel(SourcePath(kPath), &error)
                      : LoadXmlString(ReplaceOnce(ReadFile(SourcePath(kPath)), from, to), &error);
    ASSERT_TRUE(m_) << error;
    d_.reset(mj_makeData(m_.get()));
  }

  // ramps from level and neutral to the schedule's last row over 100 s, holds it to 700 s
  sim::GliderState Glide(const char* columns, double pitch_deg, double buoyancy) {
    char csv[200];
    std::snprintf(csv, sizeof(csv), "t,pitch_deg,%s\n0,0,0\n100,%g,%g\n", columns, pitch_deg,
                  buoyancy);
    std::unique_ptr<sim::Flight> f = MakeFlight(m_.get(), d_.get(), csv);
    if (!f) return {};
    FlyTo(f.get(), d_.get(), 700);
    return f->State();
  }

  sim::ModelPtr m_;
  sim::DataPtr d_;
};

TEST_F(CalibratedSlocumTest, CarriesThePapersMassModelAndTheSeaDataCoefficients) {
  Load();
  std::string error;
  auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  const reference::Params p = ParamsFromModel(m_.get(), *g);
  // the paper's Table 1 (with the project's R_r and I_r0, models/slocum_paper/README.md)
  EXPECT_DOUBLE_EQ(p.m_s, 48);
  EXPECT_EQ(p.r_s, reference::Vec3(-0.0753, 0, 0.0032));
  EXPECT_EQ(p.I_s.diagonal(), reference::Vec3(3.6, 11.5, 10.3));
  EXPECT_DOUBLE_EQ(p.m_r, 9);
  EXPECT_DOUBLE_EQ(p.R_r, 0.014);
  EXPECT_EQ(p.I_r0.diagonal(), reference::Vec3(0.02, 0.17, 0.17));
  EXPECT_EQ(p.M_A, reference::Vec3(5, 60, 70));
  EXPECT_EQ(p.I_A, reference::Vec3(0.4, 0.5, 0.7));
  EXPECT_DOUBLE_EQ(p.N_vdot, 2.57);
  EXPECT_DOUBLE_EQ(p.Z_qdot, 3.61);
  // Merckelbach et al. 2019 in K-form (PARAMETERS.md section 4)
  EXPECT_DOUBLE_EQ(p.K_D0, 7.7);
  EXPECT_DOUBLE_EQ(p.K_D, 538);
  EXPECT_DOUBLE_EQ(p.K_alpha, 386);
  // the paper's Table 2 in the vertical plane
  const double K[] = {p.K_L0, p.K_M0, p.K_M, p.K_q};
  const double T2[] = {0, 0.28, 0, -60};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(K[i], T2[i]) << "coefficient " << i;
  // the lateral build-up of hull, wings and fin, K_MY fitted to the comet's turns (README)
  const double L[] = {p.K_beta, p.K_MR, p.K_p, p.K_MY, p.K_r};
  const double B[] = {-44.2, -5.2, -34.6, 81, -25.2};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(L[i], B[i]) << "lateral coefficient " << i;
}

TEST_F(CalibratedSlocumTest, SideslipDecaysOnlyWithARestoringSideForce) {
  // README "K_beta": a 3 deg sideslip in the 26 deg, 0.2 kg climb dies out with K_beta < 0;
  // with the sign the paper prints it dies out more slowly
  std::string error;
  Load();
  auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  const SlipResponse dive = KickSideslip(m_.get(), d_.get(), *g, -26, 0.2);
  const SlipResponse climb = KickSideslip(m_.get(), d_.get(), *g, 26, -0.2);
  Load("key=\"K_beta\" value=\"-44.2\"", "key=\"K_beta\" value=\"44.2\"");
  g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  const SlipResponse climb_paper = KickSideslip(m_.get(), d_.get(), *g, 26, -0.2);
  std::printf("sideslip 3 deg: dive |beta| %.2e deg after 300 s; climb %.2e deg after 300 s, "
              "decay %.4f/s; climb with K_beta = +44.2: max |beta| after 30 s %.1f deg\n",
              dive.final_beta, climb.final_beta, climb.decay_rate, climb_paper.max_beta_after_30s);
  EXPECT_LT(dive.final_beta, 1e-3);
  EXPECT_LT(climb.final_beta, 0.05);
  EXPECT_GT(climb.decay_rate, 0);
  // the yaw stiffness still turns the nose into the flow, but the side force that pushes the
  // glider along the sideslip slows the recovery
  std::printf("decay with K_beta = +44.2: %.4f/s\n", climb_paper.decay_rate);
  EXPECT_LT(climb_paper.decay_rate, 0.8 * climb.decay_rate);
}

TEST_F(CalibratedSlocumTest, SpeedAt270gAnd26Degrees) {
  // 270 g needs 263 cc at 1025 kg/m^3, beyond the shipped +-233 cc pump: widen it for this check
  Load("ctrlrange=\"-0.233 0.233\"", "ctrlrange=\"-0.3 0.3\"");
  for (double sign : {1.0, -1.0}) {
    const sim::GliderState s = Glide("mb_kg", -26 * sign, 0.27 * sign);
    const double horizontal = std::hypot(s.v_north, s.v_east);
    std::printf("%s at 26 deg, %.3f kg: U %.4f m/s (0.38), horizontal %.4f (0.34), vertical %.4f "
                "(0.18), alpha %.3f deg\n", sign > 0 ? "dive" : "climb", s.mb_kg, s.speed,
                horizontal, s.v_down, s.alpha_deg);
    // we reach U 0.3821, horizontal 0.3362, vertical 0.1816 m/s (alpha 2.37 deg): 26 deg is the
    // pitch (as the glide angle it would give 0.361 m/s, README)
    EXPECT_NEAR(s.pitch_deg, -26 * sign, 0.05);
    EXPECT_NEAR(s.speed, 0.38, 0.1 * 0.38);
    EXPECT_NEAR(horizontal, 0.34, 0.1 * 0.34);
    EXPECT_NEAR(s.v_down * sign, 0.18, 0.1 * 0.18);
    // the printed digits themselves (rounded values of the same model)
    EXPECT_NEAR(s.speed, 0.38, 0.005);
    EXPECT_NEAR(horizontal, 0.34, 0.005);
    EXPECT_NEAR(s.v_down * sign, 0.18, 0.005);
  }
}

TEST_F(CalibratedSlocumTest, PumpIsTheShallowSlocumsAndSeawaterNeutral) {
  Load();
  std::string error;
  auto g = sim::GliderModel::Find(m_.get(), &error);
  ASSERT_TRUE(g) << error;
  // +-233 cc, the range comet commanded (c_ballast_pumped = +-233.0 cc in the recorded data)
  EXPECT_NEAR(m_->actuator_ctrlrange[2 * g->bladder], -0.233, 1e-12);
  EXPECT_NEAR(m_->actuator_ctrlrange[2 * g->bladder + 1], 0.233, 1e-12);
  EXPECT_EQ(g->density, 1025);
  mj_forward(m_.get(), d_.get());
  EXPECT_NEAR(d_->sensordata[g->sensor_adr + 3], 0, 1e-12);  // neutral at zero bladder
  // the recorded -230.5 cc makes m_b = 1.025 kg/L * 0.2305 L
  const sim::GliderState s = Glide("bladder_cc", -25.2, -230.5);
  EXPECT_NEAR(s.mb_kg, 1.025 * 0.2305, 1e-9);
}

TEST_F(CalibratedSlocumTest, RecordedCometGlides) {
  // comet's half-yo medians: dive w 0.130 m/s at pitch -25.2 deg with -230.5 cc, DVL speed
  // 0.306 m/s; climb w -0.141 m/s at +26.2 deg with +229.6 cc. Those pitches are the raw m_pitch;
  // Merckelbach et al. calibrated the coefficients with pitch = 0.86 m_pitch - 0.004 rad
  // (raw/gliderflight_data.npy), i.e. -21.90 and +22.30 deg.
  Load();
  const sim::GliderState raw_dive = Glide("bladder_cc", -25.2, -230.5);
  const sim::GliderState raw_climb = Glide("bladder_cc", 26.2, 229.6);
  const sim::GliderState dive = Glide("bladder_cc", -21.90, -230.5);
  const sim::GliderState climb = Glide("bladder_cc", 22.30, 229.6);
  std::printf("raw pitch: dive U %.4f m/s (DVL 0.306), w %.4f (0.130); climb w %.4f (-0.141)\n"
              "corrected pitch: dive U %.4f m/s (DVL 0.306), w %.4f (0.130); climb w %.4f "
              "(-0.141)\n", raw_dive.speed, raw_dive.v_down, raw_climb.v_down, dive.speed,
              dive.v_down, climb.v_down);
  // at the raw pitch the model is faster than comet: U +15 %, w +26 % (dive) and +21 % (climb)
  EXPECT_GT(raw_dive.speed, 0.306 * 1.10);
  EXPECT_GT(raw_dive.v_down, 0.130 * 1.15);
  EXPECT_LT(raw_climb.v_down, -0.141 * 1.15);
  // at the pitch the coefficients were calibrated with it is within 10 % (we reach U 0.327,
  // w 0.137 and -0.140 m/s: +7 %, +6 %, -1 %)
  EXPECT_NEAR(dive.speed, 0.306, 0.1 * 0.306);
  EXPECT_NEAR(dive.v_down, 0.130, 0.1 * 0.130);
  EXPECT_NEAR(climb.v_down, -0.141, 0.1 * 0.141);
}

}  // namespace
}  // namespace glider::testing
