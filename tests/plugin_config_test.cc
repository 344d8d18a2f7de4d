// The glider.hydro plugin: loads, rejects bad configs with a message naming the key, warns
// about MuJoCo's own fluid model, applies exactly the wrench the physics computes, and never
// emits NaN.
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "plugin/mujoco/hydro_plugin.h"
#include "plugin/physics/hull_wrench.h"
#include "plugin/physics/hydrostatics.h"
#include "test_util.h"

namespace glider::testing {
namespace {

using physics::Mat3;
using physics::Vec3;
using RowMat3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

const std::string& SlocumXml() {
  static const std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  return xml;
}

// loads the Slocum with one text substitution and returns the load error ("" if it loaded)
std::string LoadErrorWith(const std::string& from, const std::string& to) {
  std::string error;
  sim::ModelPtr m = LoadXmlString(ReplaceOnce(SlocumXml(), from, to), &error);
  return m ? "" : error;
}

class PluginTest : public MujocoTest {};

TEST_F(PluginTest, SlocumLoadsWithPluginSensorAndState) {
  sim::ModelPtr m = LoadSlocum();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nplugin, 1);
  EXPECT_EQ(m->npluginstate, mujoco::plugin::glider::HydroPlugin::kStateSize);
  // the flow sensor and its eight one-value readouts (plugin/README.md, "Sensors")
  EXPECT_EQ(m->nsensordata, mujoco::plugin::glider::kSensorCount + 8);
  std::string error;
  const auto g = sim::GliderModel::Find(m.get(), &error);
  ASSERT_TRUE(g) << error;
  EXPECT_GE(g->bladder, 0);
  EXPECT_GE(g->mass_x, 0);
  EXPECT_GE(g->mass_roll, 0);
  EXPECT_NEAR(g->rrx_neutral, 0.4016, 1e-12);
}

struct BadConfig {
  const char* from;
  const char* to;
  const char* message;  // the load error must contain this
};

class BadConfigTest : public MujocoTest, public ::testing::WithParamInterface<BadConfig> {};

TEST_P(BadConfigTest, RejectedNamingTheKey) {
  const BadConfig& c = GetParam();
  const std::string error = LoadErrorWith(c.from, c.to);
  EXPECT_NE(error.find(c.message), std::string::npos) << "error was: '" << error << "'";
}

INSTANTIATE_TEST_SUITE_P(
    Plugin, BadConfigTest,
    ::testing::Values(
        BadConfig{"<config key=\"K_D\" value=\"45\"/>", "",
                  "config key 'K_D': missing (required)"},
        BadConfig{"key=\"K_D\" value=\"45\"", "key=\"K_D\" value=\"nan\"",
                  "config key 'K_D': value 'nan' is not a finite number"},
        BadConfig{"key=\"K_alpha\" value=\"135\"", "key=\"K_alpha\" value=\"inf\"",
                  "config key 'K_alpha': value 'inf' is not a finite number"},
        BadConfig{"key=\"K_D\" value=\"45\"", "key=\"K_D\" value=\"45 3\"",
                  "config key 'K_D': expected 1 number(s)"},
        BadConfig{"key=\"K_D0\" value=\"2\"", "key=\"K_D0\" value=\"two\"",
                  "config key 'K_D0': expected 1 number(s)"},
        BadConfig{"key=\"volume\" value=\"0.057\"", "key=\"volume\" value=\"-0.057\"",
                  "config key 'volume': must be in (0, 10] m^3"},
        BadConfig{"key=\"volume\" value=\"0.057\"", "key=\"volume\" value=\"1e308\"",
                  "config key 'volume': value '1e308' is out of range"},
        BadConfig{"key=\"volume\" value=\"0.057\"", "key=\"volume\" value=\"57\"",
                  "config key 'volume': must be in (0, 10] m^3"},
        BadConfig{"key=\"rudder_area\" value=\"0.015\"", "key=\"rudder_area\" value=\"1e308\"",
                  "config key 'rudder_area': value '1e308' is out of range"},
        BadConfig{"key=\"rudder_area\" value=\"0.015\"", "key=\"rudder_area\" value=\"15\"",
                  "config key 'rudder_area': must be in (0, 10] m^2"},
        BadConfig{"key=\"K_D0\" value=\"2\"", "key=\"K_D0\" value=\"1e300\"",
                  "config key 'K_D0': value '1e300' is out of range"},
        BadConfig{"key=\"Z_qdot\" value=\"3.61\"", "key=\"Z_qdot\" value=\"50\"",
                  "config key 'Z_qdot': coupling too large"},
        BadConfig{"key=\"I_A\" value=\"0.4 0.5 0.7\"", "key=\"I_A\" value=\"0.4 50 0.7\"",
                  "config key 'I_A': the pitch added inertia is too large for lagged feedback"},
        BadConfig{"key=\"crush_depth\" value=\"300\"", "key=\"crush_depth\" value=\"-5\"",
                  "config key 'crush_depth': must be in (0, 11000] m"},
        BadConfig{"key=\"crush_depth\" value=\"300\"", "key=\"crush_depth\" value=\"2e4\"",
                  "config key 'crush_depth': must be in (0, 11000] m"},
        BadConfig{"key=\"max_timestep\" value=\"0.25\"", "key=\"max_timestep\" value=\"0\"",
                  "config key 'max_timestep': must be in (0, 1] s"},
        BadConfig{"<worldbody>",
                  "<worldbody><body name=\"second\" pos=\"5 0 0\"><freejoint/>"
                  "<plugin instance=\"slocum_hydro\"/><geom size=\"0.1\" mass=\"1\"/></body>",
                  "one plugin instance is attached to two bodies"},
        BadConfig{"key=\"water_density\" value=\"1000\"", "key=\"water_density\" value=\"0\"",
                  "config key 'water_density': must be a water density"},
        BadConfig{"key=\"M_A\" value=\"5 60 70\"", "key=\"M_A\" value=\"5 60\"",
                  "config key 'M_A': expected 3 number(s)"},
        BadConfig{"key=\"M_A\" value=\"5 60 70\"", "key=\"M_A\" value=\"5 -60 70\"",
                  "config key 'M_A': added masses cannot be negative"},
        BadConfig{"key=\"N_vdot\" value=\"2.57\"", "key=\"N_vdot\" value=\"50\"",
                  "config key 'N_vdot': coupling too large: the added-mass matrix"},
        BadConfig{"key=\"K_q\" value=\"-60\"", "key=\"K_q\" value=\"60\"",
                  "config key 'K_q': must be <= 0"},
        BadConfig{"key=\"K_D\" value=\"45\"", "key=\"K_D\" value=\"-45\"",
                  "config key 'K_D': drag cannot decrease"},
        BadConfig{"key=\"cb_site\" value=\"cb\"", "key=\"cb_site\" value=\"nowhere\"",
                  "config key 'cb_site': no site 'nowhere'"},
        BadConfig{"key=\"bladder_actuator\" value=\"bladder\"",
                  "key=\"bladder_actuator\" value=\"pump\"",
                  "config key 'bladder_actuator': no actuator named 'pump'"},
        BadConfig{"key=\"added_mass_body\" value=\"added_mass\"",
                  "key=\"added_mass_body\" value=\"ghost\"",
                  "config key 'added_mass_body': no body named 'ghost'"},
        BadConfig{"<body name=\"added_mass\" gravcomp=\"1\">", "<body name=\"added_mass\">",
                  "must have gravcomp=\"1\""},
        BadConfig{"<inertial pos=\"0 0 0\" mass=\"37.5\"", "<inertial pos=\"0 0 0\" mass=\"3\"",
                  "config key 'M_A': the heave added mass is too large for lagged feedback"},
        BadConfig{"<inertial pos=\"0 0 0\" mass=\"37.5\"", "<inertial pos=\"0.1 0 0\" mass=\"37.5\"",
                  "must be at the centre of buoyancy"},
        BadConfig{"<config key=\"K_D0\" value=\"2\"/>",
                  "<config key=\"K_D0\" value=\"2\"/><config key=\"force_model\" value=\"foo\"/>",
                  "config key 'force_model': must be 'zhang' or 'seaglider', got 'foo'"},
        BadConfig{"<config key=\"K_D0\" value=\"2\"/>",
                  "<config key=\"K_D0\" value=\"2\"/><config key=\"force_model\" value=\"seaglider\"/>",
                  "config key 'hd_a': missing (required)"},
        BadConfig{"<config key=\"rudder_area\" value=\"0.015\"/>", "",
                  "config key 'rudder_area': missing (required)"},
        BadConfig{"<config key=\"K_r\" value=\"-24.6\"/>",
                  "<config key=\"K_r\" value=\"-24.6\"/><config key=\"K_x\" value=\"1\"/>", "K_x"},
        BadConfig{"key=\"wing_area\" value=\"0.1\"", "key=\"wing_area\" value=\"-0.1\"",
                  "config key 'wing_area': must be in (0, 10] m^2"},
        BadConfig{"<config key=\"wing_span\" value=\"0.8367\"/>", "",
                  "config key 'wing_span': missing (required)"},
        BadConfig{"key=\"wing_position\" value=\"-0.18 0 0\"",
                  "key=\"wing_position\" value=\"-0.18 0\"",
                  "config key 'wing_position': expected 3 number(s)"},
        BadConfig{"key=\"sideslip_drag\" value=\"1\"", "key=\"sideslip_drag\" value=\"yes\"",
                  "config key 'sideslip_drag': must be 0 or 1, got 'yes'"},
        BadConfig{"<config key=\"K_r\" value=\"-24.6\"/>",
                  "<config key=\"K_r\" value=\"-24.6\"/><config key=\"fit_incidence\" "
                  "value=\"95\"/>", "config key 'fit_incidence': must be in (0, 90) deg"},
        BadConfig{"<config key=\"K_r\" value=\"-24.6\"/>",
                  "<config key=\"K_r\" value=\"-24.6\"/><config key=\"full_incidence\" "
                  "value=\"10\"/>", "config key 'full_incidence': must be above fit_incidence"},
        BadConfig{"<config key=\"hull_length\" value=\"1.45\"/>"
                  "\n        <config key=\"hull_radius\" value=\"0.107\"/>", "",
                  "config key 'wing_area': the cross-flow law needs the hull"}));

TEST(PluginDocs, ReadmeDocumentsEveryConfigKey) {
  const std::string readme = ReadFile(SourcePath("plugin/README.md"));
  for (const mujoco::plugin::glider::ConfigKey& k : mujoco::plugin::glider::HydroConfigKeys()) {
    EXPECT_NE(readme.find(std::string("| `") + k.name + "` | " + k.unit + " |"), std::string::npos)
        << k.name;
  }
}

TEST_F(PluginTest, WarnsWhenMujocoFluidModelIsOn) {
  std::string error;
  sim::ModelPtr m = LoadXmlString(
      ReplaceOnce(SlocumXml(), "density=\"0\" viscosity=\"0\"", "density=\"1000\" viscosity=\"0\""),
      &error);
  ASSERT_TRUE(m) << error;
  const std::vector<std::string> warnings = TakeWarnings();
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("counted twice"), std::string::npos) << warnings[0];
}

// the wrench the plugin should add, computed here from the physics library and mj_applyFT
Eigen::VectorXd ExpectedPassive(const mjModel* m, mjData* d, const sim::GliderModel& g) {
  const int site = g.cb_site;
  const Mat3 R_WS = Eigen::Map<const RowMat3>(d->site_xmat + 9 * site);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, vel, 1);  // local: site axes
  const Vec3 wind(m->opt.wind[0], m->opt.wind[1], m->opt.wind[2]);
  physics::HullMotion motion;
  motion.V = physics::FluToFrd(Vec3(vel[3], vel[4], vel[5]));
  motion.Omega = physics::FluToFrd(Vec3(vel[0], vel[1], vel[2]));
  motion.v_c = physics::FluToFrd(R_WS.transpose() * wind);
  const auto* p = reinterpret_cast<const mujoco::plugin::glider::HydroPlugin*>(
      d->plugin_data[g.instance]);
  physics::HullModel model;
  model.zhang.K_D0 = 2; model.zhang.K_D = 45; model.zhang.K_beta = -43.2; model.zhang.K_L0 = 0;
  model.zhang.K_alpha = 135; model.zhang.K_MR = -5.07; model.zhang.K_p = -33.8;
  model.zhang.K_M0 = 0.28; model.zhang.K_M = 0; model.zhang.K_q = -60; model.zhang.K_MY = 79;
  model.zhang.K_r = -24.6;
  model.M_residual = p->residual_added_mass();
  // the model's shape for the high-incidence law, and its rudder (at zero here)
  physics::CrossFlowGeometry shape;
  shape.hull_length = 1.45;
  shape.hull_radius = 0.107;
  shape.wing_area = 0.1;
  shape.wing_span = 0.8367;
  shape.wing_position = Vec3(-0.18, 0, 0);
  shape.fin_area = 0.015;
  shape.fin_position = Vec3(-0.72, 0, -0.13);
  model.cross_flow = physics::MakeCrossFlowBody(shape, model.zhang, 15 * M_PI / 180,
                                                30 * M_PI / 180);
  model.cross_flow.sideslip_drag = true;
  model.has_rudder = true;
  model.rudder.area = 0.015;
  model.rudder.lift_slope = 2.09;
  model.rudder.position = Vec3(-0.72, 0, -0.13);
  motion.density = 1000;
  const physics::HullWrench w = physics::ComputeHullWrench(model, motion);
  const double volume = 0.057 + 1e-3 * d->act[m->actuator_actadr[g.bladder]];
  Vec3 f = R_WS * physics::FrdToFlu(w.body.force) +
           physics::BuoyancyForce(1000, volume, Vec3(0, 0, -9.81));
  Vec3 t = R_WS * physics::FrdToFlu(w.body.moment);
  Eigen::VectorXd qfrc = Eigen::VectorXd::Zero(m->nv);
  mj_applyFT(m, d, f.data(), t.data(), d->site_xpos + 3 * site, g.hull, qfrc.data());
  return qfrc;
}

TEST_F(PluginTest, AddsExactlyThePhysicsWrench) {
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  std::string error;
  const auto g = sim::GliderModel::Find(m.get(), &error);
  ASSERT_TRUE(g);
  // an arbitrary attitude, motion, bladder state and current
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, axis));
  d->qpos[3] = q.w(); d->qpos[4] = q.x(); d->qpos[5] = q.y(); d->qpos[6] = q.z();
  const double qvel[6] = {0.3, -0.2, -0.1, 0.02, -0.03, 0.04};
  for (int i = 0; i < 6; ++i) d->qvel[i] = qvel[i];
  d->act[m->actuator_actadr[g->bladder]] = -0.1;
  m->opt.wind[0] = 0.05;
  m->opt.wind[1] = -0.08;
  mj_forward(m.get(), d.get());
  const Eigen::VectorXd expected = ExpectedPassive(m.get(), d.get(), *g);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(d->qfrc_passive[i] - d->qfrc_gravcomp[i], expected[i], 1e-9) << "dof " << i;
  }
  // the sensor reports the flow the physics saw
  const Mat3 R_WS = Eigen::Map<const RowMat3>(d->site_xmat + 9 * g->cb_site);
  mjtNum vel[6];
  mj_objectVelocity(m.get(), d.get(), mjOBJ_SITE, g->cb_site, vel, 0);
  const Vec3 V_r = physics::FluToFrd(R_WS.transpose() * (Vec3(vel[3], vel[4], vel[5]) -
                                                         Vec3(0.05, -0.08, 0)));
  const physics::FlowAngles flow = physics::FlowAnglesOf(V_r);
  EXPECT_NEAR(d->sensordata[g->sensor_adr + 0], flow.speed, 1e-12);
  EXPECT_NEAR(d->sensordata[g->sensor_adr + 1], flow.alpha, 1e-12);
  EXPECT_NEAR(d->sensordata[g->sensor_adr + 2], flow.beta, 1e-12);
  EXPECT_NEAR(d->sensordata[g->sensor_adr + 3], 57 - 1000 * (0.057 - 1e-4), 1e-9);
  EXPECT_NEAR(d->sensordata[g->sensor_adr + 4], -d->site_xpos[3 * g->cb_site + 2], 1e-12);
}

TEST_F(PluginTest, AdvanceStoresTheRealizedAccelerationForEveryIntegrator) {
  using mujoco::plugin::glider::HydroPlugin;
  for (int integrator : {mjINT_EULER, mjINT_IMPLICITFAST, mjINT_RK4, mjINT_IMPLICIT}) {
    sim::ModelPtr m = LoadSlocum();
    m->opt.integrator = integrator;
    // RK4 integrates the stiff drives explicitly: the shipped models need a 0.1 ms step with it
    if (integrator == mjINT_RK4) m->opt.timestep = 1e-4;
    sim::DataPtr d(mj_makeData(m.get()));
    d->ctrl[2] = -0.27;  // heavy: it accelerates downwards
    mj_step(m.get(), d.get());
    EXPECT_EQ(d->plugin_state[HydroPlugin::kAccel + 2], 0);  // no previous velocity yet
    double before[6];
    for (int step = 0; step < 3; ++step) {
      for (int i = 0; i < 6; ++i) before[i] = d->qvel[i];
      mj_step(m.get(), d.get());
    }
    for (int i = 0; i < 6; ++i) {
      const double realized = (d->qvel[i] - before[i]) / m->opt.timestep;
      EXPECT_NEAR(d->plugin_state[HydroPlugin::kAccel + i], realized, 1e-12)
          << "integrator " << integrator << " dof " << i;
      EXPECT_EQ(d->plugin_state[HydroPlugin::kVel + i], d->qvel[i]);
    }
    EXPECT_LT(d->plugin_state[HydroPlugin::kAccel + 2], 0) << "integrator " << integrator;
  }
}

TEST_F(PluginTest, NonFiniteWaterForcesMarkTheStepAsDiverged) {
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  m->opt.wind[0] = NAN;  // as <option wind="nan 0 0"> would
  mj_forward(m.get(), d.get());
  // no flying on without the water: the force is NaN, so MuJoCo's own check catches the step
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isnan(d->qfrc_passive[i])) << i;
  std::vector<std::string> w = TakeWarnings();
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w[0].find("non-finite"), std::string::npos) << w[0];
  mj_step(m.get(), d.get());
  EXPECT_GT(d->warning[mjWARN_BADQACC].number, 0);  // what every front end reports
  TakeWarnings();
}

TEST_F(PluginTest, CopyDataReusesTheDestinationsInstance) {
  // mj_copyData into a made mjData must not leak the instance that mj_makeData gave it
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr src(mj_makeData(m.get()));
  sim::DataPtr dst(mj_makeData(m.get()));
  for (int i = 0; i < 5; ++i) mj_step(m.get(), src.get());
  const uintptr_t instance = dst->plugin_data[0];
  ASSERT_NE(instance, 0u);
  mj_copyData(dst.get(), m.get(), src.get());
  EXPECT_EQ(dst->plugin_data[0], instance);      // the same object, updated in place
  EXPECT_NE(dst->plugin_data[0], src->plugin_data[0]);
  // and the copy flies on exactly as the original
  mj_step(m.get(), src.get());
  mj_step(m.get(), dst.get());
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(dst->qpos[i], src->qpos[i]) << i;
  // a copy into a fresh mjData gets its own instance
  mjData* fresh = mj_copyData(nullptr, m.get(), src.get());
  EXPECT_NE(fresh->plugin_data[0], 0u);
  EXPECT_NE(fresh->plugin_data[0], src->plugin_data[0]);
  mj_deleteData(fresh);
}

TEST_F(PluginTest, ResetClearsTheLaggedAcceleration) {
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  d->ctrl[2] = -0.27;
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  EXPECT_NE(d->plugin_state[mujoco::plugin::glider::HydroPlugin::kAccel + 2], 0);
  mj_resetData(m.get(), d.get());
  for (int i = 0; i < m->npluginstate; ++i) EXPECT_EQ(d->plugin_state[i], 0);
}

TEST_F(PluginTest, AddedMassFeedbackMargin) {
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  std::string error;
  const auto g = sim::GliderModel::Find(m.get(), &error);
  const auto* p = reinterpret_cast<const mujoco::plugin::glider::HydroPlugin*>(
      d->plugin_data[g->instance]);
  const double locked = p->lag_spectral_radius();
  double worst = 0;
  for (double x : {-0.05, 0.0, 0.05}) {
    for (double gamma : {-1.5, 0.0, 0.8}) {
      d->qpos[g->mass_slide_qpos] = x;
      d->qpos[g->mass_hinge_qpos] = gamma;
      worst = std::max(worst, FullLagRadius(m.get(), d.get(), *g, p->residual_added_mass()));
    }
  }
  std::printf("lag spectral radius: %.4f (internal joints locked, at qpos0), %.4f (worst, "
              "internal joints free, over the mass travel and roll range)\n", locked, worst);
  EXPECT_LT(locked, 0.5);
  EXPECT_LT(worst, 0.6);
  EXPECT_GT(worst, 0.1);  // the residual is real, not zero
}

}  // namespace
}  // namespace glider::testing
