// Depth effects and the surface: the water column, hull compressibility and immersion, against
// hand-worked values, and in the plugin (PARAMETERS.md section 6).
#include <cmath>

#include <gtest/gtest.h>

#include "plugin/physics/hull_immersion.h"
#include "plugin/physics/water_column.h"
#include "test_util.h"

namespace glider::testing {
namespace {

using physics::Vec3;

TEST(WaterColumn, ConstantLinearAndTable) {
  const auto c = physics::WaterColumn::Constant(1025);
  EXPECT_EQ(c.Density(500), 1025);
  EXPECT_NEAR(c.Pressure(100, 9.81), 1025 * 9.81 * 100, 1e-6);
  EXPECT_EQ(c.Pressure(-3, 9.81), 0);
  const auto l = physics::WaterColumn::Linear(1025, 4.5e-3);
  EXPECT_NEAR(l.Density(1000), 1029.5, 1e-9);
  // integral of (1025 + 0.0045 z) from 0 to 1000, times g
  EXPECT_NEAR(l.Pressure(1000, 9.81), 9.81 * (1025 * 1000 + 0.5 * 4.5e-3 * 1e6), 1e-3);
  const auto t = physics::WaterColumn::Table({10, 110, 210}, {1020, 1026, 1027});
  EXPECT_EQ(t.Density(0), 1020);       // held above the first depth
  EXPECT_NEAR(t.Density(60), 1023, 1e-12);
  EXPECT_EQ(t.Density(900), 1027);     // held below the last
  // 10 m at 1020, then trapezoids: 100 * 1023, 100 * 1026.5, then 40 m at 1027
  EXPECT_NEAR(t.Pressure(250, 1), 10 * 1020 + 100 * 1023 + 100 * 1026.5 + 40 * 1027, 1e-6);
  EXPECT_NEAR(t.Pressure(60, 1), 10 * 1020 + 50 * 0.5 * (1020 + 1023), 1e-6);
}

TEST(WaterColumn, CompressibleHull) {
  // 5e-10 1/Pa at 1e7 Pa (about 1000 m): 0.5 % of the volume
  EXPECT_NEAR(physics::CompressedVolume(0.057, 5e-10, 1e7), 0.057 * (1 - 5e-3), 1e-15);
}

TEST(Immersion, CircleSegmentsByHand) {
  double share, h;
  physics::CircleSegmentBelow(0, 1, &share, &h);  // half a circle, centroid 4 r / (3 pi) down
  EXPECT_NEAR(share, 0.5, 1e-15);
  EXPECT_NEAR(h, -4 / (3 * M_PI), 1e-15);
  physics::CircleSegmentBelow(2, 1, &share, &h);
  EXPECT_EQ(share, 1);
  physics::CircleSegmentBelow(-2, 1, &share, &h);
  EXPECT_EQ(share, 0);
  // chord at u = 0.5 r: area r^2 (acos(-0.5) + 0.5 sqrt(0.75))
  physics::CircleSegmentBelow(0.5, 1, &share, &h);
  EXPECT_NEAR(share, (2 * M_PI / 3 + 0.5 * std::sqrt(0.75)) / M_PI, 1e-14);
}

TEST(Immersion, LevelHullHalfOut) {
  const physics::HullShape hull{1.2, 0.1, 32};
  // fully under: exactly 1 and the CB
  auto deep = physics::ImmerseHull(hull, Vec3(0, 0, -5), Vec3(1, 0, 0), 0);
  EXPECT_EQ(deep.fraction, 1);
  EXPECT_TRUE(deep.centroid_W.isApprox(Vec3(0, 0, -5)));
  // level at the surface: half under, centroid 4 r / (3 pi) below the axis
  auto half = physics::ImmerseHull(hull, Vec3(2, 3, 0), Vec3(1, 0, 0), 0);
  EXPECT_NEAR(half.fraction, 0.5, 1e-12);
  EXPECT_TRUE(half.centroid_W.isApprox(Vec3(2, 3, -0.4 / (3 * M_PI)), 1e-12));
  // tail up by 30 deg with the CB at the surface: the nose half is under, centroid forward
  const Vec3 nose_down(std::cos(M_PI / 6), 0, -std::sin(M_PI / 6));
  auto tilted = physics::ImmerseHull(hull, Vec3::Zero(), nose_down, 0);
  EXPECT_NEAR(tilted.fraction, 0.5, 0.01);
  EXPECT_GT(tilted.centroid_W.x(), 0.2);
  // all out
  auto out = physics::ImmerseHull(hull, Vec3(0, 0, 1), Vec3(1, 0, 0), 0);
  EXPECT_EQ(out.fraction, 0);
}

class DepthTest : public MujocoTest {
 protected:
  // m_b and density sensed with the CB at `depth`, for the Slocum with extra plugin config
  std::pair<double, double> SenseAt(const std::string& extra, double depth) {
    std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
    xml = ReplaceOnce(xml, "<config key=\"water_density\" value=\"1000\"/>",
                      "<config key=\"water_density\" value=\"1025\"/>" + extra);
    xml = ReplaceOnce(xml, "<config key=\"volume\" value=\"0.057\"/>",
                      "<config key=\"volume\" value=\"0.0556097561\"/>");  // neutral at 1025
    // the physics at 1000 m, below the shallow Slocum's crush depth
    xml = ReplaceOnce(xml, "<config key=\"crush_depth\" value=\"300\"/>", "");
    std::string error;
    sim::ModelPtr m = LoadXmlString(xml, &error);
    EXPECT_TRUE(m) << error;
    if (!m) return {0, 0};
    sim::DataPtr d(mj_makeData(m.get()));
    d->qpos[2] = -depth;
    mj_forward(m.get(), d.get());
    return {d->sensordata[3], d->sensordata[6]};
  }
};

TEST_F(DepthTest, NeutralTrimShiftsWithDepthAsSection6Says) {
  const std::string denser = "<config key=\"density_gradient\" value=\"0.0045\"/>";
  const auto surface = SenseAt(denser, 0);
  EXPECT_NEAR(surface.first, 0, 1e-6);
  // a rigid 57 kg hull 1000 m down in water 4.5 kg/m^3 denser: 0.0556 m^3 * 4.5 = 0.25 kg lighter
  const auto rigid = SenseAt(denser, 1000);
  EXPECT_NEAR(rigid.second, 1029.5, 1e-9);
  EXPECT_NEAR(rigid.first, -0.0556097561 * 4.5, 1e-6);
  // with 5e-10 1/Pa the hull shrinks by 0.5 % at about 1e7 Pa: net about 0.035 kg heavier
  const auto soft = SenseAt(denser + "<config key=\"hull_compressibility\" value=\"5e-10\"/>",
                            1000);
  const double p = 9.81 * (1025 * 1000 + 0.5 * 4.5e-3 * 1e6);
  EXPECT_NEAR(soft.first, 57 - 1029.5 * 0.0556097561 * (1 - 5e-10 * p), 1e-6);
  EXPECT_NEAR(soft.first, 0.035, 0.01);
  // a table profile gives the same as the equivalent linear one at its knots
  const auto table = SenseAt("<config key=\"density_table\" value=\"0 1025 1000 1029.5\"/>", 1000);
  EXPECT_NEAR(table.first, rigid.first, 1e-9);
}

TEST_F(DepthTest, BadProfilesAreRejected) {
  std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  auto error_with = [&](const std::string& extra) {
    std::string error;
    sim::ModelPtr m = LoadXmlString(
        ReplaceOnce(xml, "<config key=\"volume\" value=\"0.057\"/>",
                    "<config key=\"volume\" value=\"0.057\"/>" + extra), &error);
    return m ? std::string() : error;
  };
  EXPECT_NE(error_with("<config key=\"density_table\" value=\"0 1025 10\"/>")
                .find("config key 'density_table': expected pairs"), std::string::npos);
  EXPECT_NE(error_with("<config key=\"density_table\" value=\"10 1025 5 1026\"/>")
                .find("config key 'density_table': depths must increase"), std::string::npos);
  EXPECT_NE(error_with("<config key=\"density_table\" value=\"0 1025\"/>"
                       "<config key=\"density_gradient\" value=\"0.001\"/>")
                .find("not both"), std::string::npos);
  EXPECT_NE(error_with("<config key=\"hull_compressibility\" value=\"-1e-10\"/>")
                .find("config key 'hull_compressibility'"), std::string::npos);
  std::string error;
  sim::ModelPtr m = LoadXmlString(
      ReplaceOnce(xml, "<config key=\"hull_radius\" value=\"0.107\"/>", ""), &error);
  EXPECT_FALSE(m);
  EXPECT_NE(error.find("config key 'hull_radius': hull_length and hull_radius go together"),
            std::string::npos) << error;
}

}  // namespace
}  // namespace glider::testing
