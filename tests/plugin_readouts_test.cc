// The plugin's one-value readout sensors: chosen by name, equal to the flow sensor and to the
// sim library's state, never clamped by their cutoff in a dive and climb of every shipped glider;
// an unknown name is refused naming it; a model with only the flow sensor flies as before.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "plugin/mujoco/hydro_plugin.h"
#include "sim/flight.h"
#include "sim/schedule.h"
#include "test_util.h"

namespace glider::testing {
namespace {

namespace hydro = mujoco::plugin::glider;
constexpr double kRadPerDeg = M_PI / 180;

const char* const kShippedSensors[] = {"glider_depth", "glider_speed", "glider_mb",
                                       "glider_pitch", "glider_roll", "glider_heading",
                                       "glider_alpha", "glider_beta"};

// the readout sensor of that name's value (it must exist)
double Readout(const mjModel* m, const mjData* d, const char* name) {
  const int s = mj_name2id(m, mjOBJ_SENSOR, name);
  EXPECT_GE(s, 0) << name;
  EXPECT_EQ(m->sensor_dim[s], 1) << name;
  return d->sensordata[m->sensor_adr[s]];
}

// smallest difference between two compass angles, deg
double CompassDifference(double a, double b) {
  const double diff = std::fmod(std::fabs(a - b), 360.0);
  return std::fmin(diff, 360.0 - diff);
}

TEST(ReadoutNames, SuffixChoosesTheReadout) {
  EXPECT_EQ(hydro::ReadoutOfSensorName(nullptr), hydro::kFlowSensor);
  EXPECT_EQ(hydro::ReadoutOfSensorName(""), hydro::kFlowSensor);
  EXPECT_EQ(hydro::ReadoutOfSensorName("flow"), hydro::kFlowSensor);
  EXPECT_EQ(hydro::ReadoutOfSensorName("second_glider_flow"), hydro::kFlowSensor);
  EXPECT_EQ(hydro::ReadoutOfSensorName("glider_depth"), hydro::kSensorDepth);
  EXPECT_EQ(hydro::ReadoutOfSensorName("mb"), hydro::kSensorNetBuoyancy);
  EXPECT_EQ(hydro::ReadoutOfSensorName("a_glider_heading"), hydro::kReadoutHeading);
  EXPECT_EQ(hydro::ReadoutOfSensorName("glider_depths"), hydro::kUnknownSensor);
  EXPECT_EQ(hydro::ReadoutOfSensorName("glider_"), hydro::kUnknownSensor);
  EXPECT_EQ(hydro::ReadoutSize(hydro::kFlowSensor), hydro::kSensorCount);
  EXPECT_EQ(hydro::ReadoutSize(hydro::kReadoutPitch), 1);
}

class ReadoutTest : public MujocoTest {};

TEST_F(ReadoutTest, UnknownSensorNameIsALoadErrorNamingIt) {
  const std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  std::string error;
  sim::ModelPtr m = LoadXmlString(
      ReplaceOnce(xml, "<plugin name=\"glider_pitch\"", "<plugin name=\"glider_pich\""), &error);
  EXPECT_FALSE(m);
  EXPECT_NE(error.find("plugin sensor 'glider_pich' names no readout"), std::string::npos)
      << error;
  EXPECT_NE(error.find("pitch"), std::string::npos) << error;  // and lists the known ones
}

TEST_F(ReadoutTest, FlowFoundByItsSizeWhereverItIs) {
  // the flow sensor after the readouts: the sim library and the plugin still find it
  const std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  const std::string flow = "<plugin name=\"flow\" instance=\"slocum_hydro\" cutoff=\"2000\"/>";
  const std::string moved = ReplaceOnce(ReplaceOnce(xml, flow, ""), "</sensor>", flow + "</sensor>");
  std::string error;
  sim::ModelPtr m = LoadXmlString(moved, &error);
  ASSERT_TRUE(m) << error;
  const auto g = sim::GliderModel::Find(m.get(), &error);
  ASSERT_TRUE(g) << error;
  const int s = mj_name2id(m.get(), mjOBJ_SENSOR, "flow");
  EXPECT_EQ(g->sensor_adr, m->sensor_adr[s]);
  EXPECT_GT(g->sensor_adr, 0);
  sim::DataPtr d(mj_makeData(m.get()));
  d->qpos[2] = -40;
  mj_forward(m.get(), d.get());
  EXPECT_EQ(d->sensordata[g->sensor_adr + hydro::kSensorDepth], 40);
  EXPECT_EQ(d->sensordata[g->sensor_adr + hydro::kSensorDensity], 1000);
  EXPECT_EQ(Readout(m.get(), d.get(), "glider_depth"), 40);
}

TEST_F(ReadoutTest, ModelWithOnlyFlowFliesAsBefore) {
  // the shipped Slocum without its readout sensors: the old model. Both fly the same 200 s
  // bit for bit, and the flow sensor reads the same
  const std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  std::string old_xml = xml;
  for (const char* name : kShippedSensors) {
    const size_t a = old_xml.find(std::string("<plugin name=\"") + name + "\"");
    ASSERT_NE(a, std::string::npos) << name;
    old_xml.erase(a, old_xml.find("/>", a) + 2 - a);
  }
  std::string error;
  sim::ModelPtr m_new = LoadXmlString(xml, &error);
  ASSERT_TRUE(m_new) << error;
  sim::ModelPtr m_old = LoadXmlString(old_xml, &error);
  ASSERT_TRUE(m_old) << error;
  EXPECT_EQ(m_old->nsensor, 1);
  EXPECT_EQ(m_old->nsensordata, hydro::kSensorCount);
  const char* csv = "t,pitch_deg,mb_kg\n0,0,0\n50,-26,0.2\n200,-26,0.2\n";
  std::vector<sim::DataPtr> data;
  std::vector<std::unique_ptr<sim::Flight>> flights;
  for (mjModel* m : {m_new.get(), m_old.get()}) {
    data.emplace_back(mj_makeData(m));
    flights.push_back(sim::Flight::Create(m, data.back().get(),
                                          sim::Schedule::Parse(csv, "schedule", &error),
                                          sim::FlightOptions{}, &error));
    ASSERT_TRUE(flights.back()) << error;
  }
  const int steps = static_cast<int>(std::lround(200 / m_new->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    ASSERT_TRUE(flights[0]->Step(&error)) << error;
    ASSERT_TRUE(flights[1]->Step(&error)) << error;
  }
  for (int i = 0; i < m_new->nq; ++i) EXPECT_EQ(data[0]->qpos[i], data[1]->qpos[i]) << i;
  for (int i = 0; i < m_new->nv; ++i) EXPECT_EQ(data[0]->qvel[i], data[1]->qvel[i]) << i;
  for (int i = 0; i < hydro::kSensorCount; ++i) {
    EXPECT_EQ(data[0]->sensordata[flights[0]->glider().sensor_adr + i],
              data[1]->sensordata[flights[1]->glider().sensor_adr + i]) << i;
  }
  EXPECT_GT(flights[0]->State().depth, 10);  // it dived
}

struct ShippedGlider {
  const char* name;
  const char* path;
  const char* schedule;  // a mission file in the repository, or a CSV
};

void PrintTo(const ShippedGlider& c, std::ostream* os) { *os << c.name; }

class ShippedReadoutTest : public MujocoTest,
                           public ::testing::WithParamInterface<ShippedGlider> {};

TEST_P(ShippedReadoutTest, ReadoutsEqualFlowAndStateAndNeverClamp) {
  const ShippedGlider& c = GetParam();
  std::string error;
  sim::ModelPtr m = sim::LoadModel(SourcePath(c.path), &error);
  ASSERT_TRUE(m) << error;
  sim::DataPtr d(mj_makeData(m.get()));
  const std::string schedule_text = c.schedule[0] == 't' ? std::string(c.schedule)
                                                         : ReadFile(SourcePath(c.schedule));
  auto flight = sim::Flight::Create(m.get(), d.get(),
                                    sim::Schedule::Parse(schedule_text, c.schedule, &error),
                                    sim::FlightOptions{}, &error);
  ASSERT_TRUE(flight) << error;
  const sim::GliderModel& g = flight->glider();
  ASSERT_GE(g.sensor_adr, 0);
  for (const char* name : kShippedSensors) {
    const int s = mj_name2id(m.get(), mjOBJ_SENSOR, name);
    ASSERT_GE(s, 0) << name;
    EXPECT_GT(m->sensor_cutoff[s], 0) << name;
  }
  // the largest share of its cutoff each sensor reached, to show the margin
  std::vector<double> reach(m->nsensor, 0);
  double depth_max = 0, climb_end_depth = 0;
  const int steps = static_cast<int>(std::lround(flight->schedule_end() / m->opt.timestep));
  for (int i = 0; i <= steps; ++i) {
    {  // every step
      sim::UpdateReadouts(m.get(), d.get());
      const sim::GliderState st = sim::ReadState(m.get(), d.get(), g);
      const mjtNum* flow = d->sensordata + g.sensor_adr;
      const mjModel* mm = m.get();
      // from the same computation as the flow sensor: exactly equal
      EXPECT_EQ(Readout(mm, d.get(), "glider_depth"), flow[hydro::kSensorDepth]);
      EXPECT_EQ(Readout(mm, d.get(), "glider_speed"), flow[hydro::kSensorSpeed]);
      EXPECT_EQ(Readout(mm, d.get(), "glider_mb"), flow[hydro::kSensorNetBuoyancy]);
      EXPECT_EQ(Readout(mm, d.get(), "glider_alpha"), flow[hydro::kSensorAlpha]);
      EXPECT_EQ(Readout(mm, d.get(), "glider_beta"), flow[hydro::kSensorBeta]);
      // and the sim library's state (which converts to degrees)
      EXPECT_EQ(flow[hydro::kSensorNetBuoyancy], st.mb_kg);
      EXPECT_NEAR(flow[hydro::kSensorDepth], st.depth, 1e-9);
      EXPECT_NEAR(flow[hydro::kSensorSpeed], st.speed, 1e-12);
      EXPECT_NEAR(Readout(mm, d.get(), "glider_pitch"), st.pitch_deg * kRadPerDeg, 1e-12);
      EXPECT_NEAR(Readout(mm, d.get(), "glider_roll"), st.roll_deg * kRadPerDeg, 1e-12);
      EXPECT_LT(CompassDifference(Readout(mm, d.get(), "glider_heading") / kRadPerDeg,
                                  st.heading_deg), 1e-9);
      // no value reaches its cutoff, so MuJoCo's clamp to +-cutoff never changed one
      for (int s = 0; s < m->nsensor; ++s) {
        if (m->sensor_cutoff[s] <= 0) continue;
        for (int k = 0; k < m->sensor_dim[s]; ++k) {
          const double share = std::fabs(d->sensordata[m->sensor_adr[s] + k]) /
                               m->sensor_cutoff[s];
          EXPECT_LT(share, 1) << mj_id2name(mm, mjOBJ_SENSOR, s) << "[" << k << "] at t "
                              << d->time;
          reach[s] = std::fmax(reach[s], share);
        }
      }
      depth_max = std::fmax(depth_max, st.depth);
      climb_end_depth = st.depth;
    }
    if (i == steps) break;
    ASSERT_TRUE(flight->Step(&error)) << error;
  }
  for (int s = 0; s < m->nsensor; ++s) {
    std::printf("%s: %s reached %.3f of its cutoff %g\n", c.name,
                mj_id2name(m.get(), mjOBJ_SENSOR, s), reach[s], m->sensor_cutoff[s]);
  }
  EXPECT_GT(depth_max, 20);                  // it dived
  EXPECT_LT(climb_end_depth, depth_max - 10);  // and climbed
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, ShippedReadoutTest,
    ::testing::Values(
        ShippedGlider{"slocum_paper", "models/slocum_paper/slocum_paper.xml",
                      "missions/paper_cycle.csv"},
        // the paper's cycle within this Slocum's smaller pump (+-233 cc, 0.2388 kg at 1025)
        ShippedGlider{"slocum_calibrated", "models/slocum_calibrated/slocum_calibrated.xml",
                      "t,pitch_deg,mb_kg\n0,0,0\n50,0,0\n150,-35,0.238\n250,-35,0.238\n"
                      "350,35,-0.238\n450,35,-0.238\n550,0,0\n600,0,0\n"},
        // the pump's full range, both ways: the largest |m_b| a flight can have near the surface
        ShippedGlider{"seaglider", "models/seaglider/seaglider.xml",
                      "t,pitch_deg,mb_kg\n0,0,0\n100,-25,0.43\n700,-25,0.43\n800,25,-0.43\n"
                      "1400,25,-0.43\n"},
        ShippedGlider{"seawing", "models/seawing/seawing.xml",
                      "t,pitch_deg,mb_kg\n0,0,0\n100,-35,0.3\n500,-35,0.3\n600,35,-0.3\n"
                      "1000,35,-0.3\n"},
        ShippedGlider{"template", "models/template/glider_template.xml",
                      "t,pitch_deg,mb_kg\n0,0,0\n100,-35,0.27\n500,-35,0.27\n600,35,-0.27\n"
                      "1000,35,-0.27\n"}),
    [](const ::testing::TestParamInfo<ShippedGlider>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace glider::testing
