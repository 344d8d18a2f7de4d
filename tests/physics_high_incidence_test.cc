// The high-incidence law and its blend with the K-form (plugin/physics/cross_flow.*), against
// values worked by hand: the K-form untouched at small incidence, the law's limits, no work done
// by the flow on a hull in any direction, and the damping of a hull turning in still water.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "plugin/physics/cross_flow.h"
#include "plugin/physics/hull_wrench.h"
#include "plugin/physics/seaglider_forces.h"

namespace glider::physics {
namespace {

constexpr double kDeg = M_PI / 180;

// the calibrated Slocum's numbers (models/slocum_calibrated)
HullModel Slocum() {
  HullModel m;
  ZhangCoefficients& k = m.zhang;
  k.K_D0 = 7.7; k.K_D = 538; k.K_beta = -44.2; k.K_L0 = 0; k.K_alpha = 386;
  k.K_MR = -5.2; k.K_p = -34.6; k.K_M0 = 0.28; k.K_M = 0; k.K_q = -60; k.K_MY = 81; k.K_r = -25.2;
  CrossFlowGeometry g;
  g.hull_length = 1.45;
  g.hull_radius = 0.107;
  g.wing_area = 0.1;
  g.wing_span = 0.8367;
  g.wing_position = Vec3(-0.18, 0, 0);
  g.fin_area = 0.015;
  g.fin_position = Vec3(-0.72, 0, -0.13);
  m.cross_flow = MakeCrossFlowBody(g, k, 15 * kDeg, 30 * kDeg);
  return m;
}

HullMotion Flow(double speed, double alpha, double beta, const Vec3& Omega = Vec3::Zero()) {
  HullMotion m;
  m.V = speed * Vec3(std::cos(alpha) * std::cos(beta), std::sin(beta),
                     std::sin(alpha) * std::cos(beta));
  m.Omega = Omega;
  m.density = 1025;
  return m;
}

TEST(HighIncidence, IncidenceAndShare) {
  const CrossFlowBody b = Slocum().cross_flow;
  EXPECT_NEAR(Incidence(Vec3(1, 0, 0)), 0, 1e-15);
  EXPECT_NEAR(Incidence(Vec3(1, 0, 1)), 45 * kDeg, 1e-15);
  EXPECT_NEAR(Incidence(Vec3(0, 1, 0)), 90 * kDeg, 1e-15);
  EXPECT_NEAR(Incidence(Vec3(-1, 0, 0)), 180 * kDeg, 1e-15);
  EXPECT_NEAR(Incidence(Vec3::Zero()), 0, 1e-15);
  EXPECT_EQ(ZhangShare(b, 15 * kDeg), 1);
  EXPECT_NEAR(ZhangShare(b, 22.5 * kDeg), 0.5, 1e-15);  // the cosine blend's middle
  EXPECT_EQ(ZhangShare(b, 30 * kDeg), 0);
  EXPECT_EQ(ZhangShare(CrossFlowBody(), 80 * kDeg), 1);  // no geometry: the K-form alone
}

TEST(HighIncidence, TheKFormIsUntouchedInsideItsRange) {
  const HullModel m = Slocum();
  for (double a : {-12.0, -3.0, 0.0, 2.4, 13.9}) {  // with beta, incidence under 15 deg
    for (double b : {-5.0, 0.0, 4.0}) {
      const HullMotion motion = Flow(0.33, a * kDeg, b * kDeg, Vec3(0.01, -0.02, 0.015));
      const FlowResult f = FlowWrench(m, motion);
      const Wrench k = ZhangBodyFrame(m.zhang, FlowAnglesOf(motion.V), motion.Omega);
      EXPECT_EQ(f.zhang_share, 1);
      EXPECT_LT((f.body.force - k.force).norm(), 1e-12) << a << " " << b;
      EXPECT_LT((f.body.moment - k.moment).norm(), 1e-12) << a << " " << b;
    }
  }
}

TEST(HighIncidence, BroadsideTheLawHasNoLiftAndTheCrossFlowDrag) {
  HullModel m = Slocum();
  m.zhang.K_M0 = 0;  // so the moment is the panels' alone
  m.cross_flow = MakeCrossFlowBody(
      [] { CrossFlowGeometry g; g.hull_length = 1.45; g.hull_radius = 0.107; return g; }(),
      m.zhang, 15 * kDeg, 30 * kDeg);
  // sinking broadside at 0.1 m/s, hull only: 8 strips of C_D 0.78 on 2 R L / 8 each
  const FlowResult f = FlowWrench(m, Flow(0.1, 90 * kDeg, 0));
  const double drag = 0.5 * 1025 * kHullCrossFlowCd * 2 * 0.107 * 1.45 * 0.01;
  EXPECT_EQ(f.zhang_share, 0);
  EXPECT_NEAR(f.body.force.z(), -drag, 1e-12);  // against the motion (FRD z down)
  EXPECT_NEAR(f.body.force.x(), 0, 1e-12);      // no lift at 90 deg
  EXPECT_NEAR(f.body.moment.norm(), 0, 1e-12);  // the strips are centred on the CB
  // at 45 deg the potential lift is the K-form's at sin(a) cos(a) = 1/2 rad
  const HullMotion at45 = Flow(0.2, 45 * kDeg, 0);
  const Wrench law = HighIncidenceWrench(m.cross_flow, at45.V, Vec3::Zero(), 1025, 0);
  const Wrench viscous = ViscousCrossFlowWrench(m.cross_flow, at45.V, Vec3::Zero(), 1025, 0);
  const Vec3 potential = law.force - viscous.force + Vec3(7.7 * 0.04 * 0.5, 0, 0);
  const Vec3 lift_dir = Vec3(1, 0, -1).normalized();  // across the flow, upward (FRD)
  EXPECT_NEAR(potential.dot(lift_dir), 386 * 0.5 * 0.04, 1e-9);
  EXPECT_NEAR(potential.dot(at45.V.normalized()), 0, 1e-12);
}

TEST(HighIncidence, TheFlowNeverPushesAHullAlongItsOwnMotion) {
  // the flow's force on a hull that does not rotate does no positive work, whichever way it
  // moves through the water: drag against the flow, lift and side force across it
  const HullModel m = Slocum();
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = -1;
  for (int i = 0; i < 20000; ++i) {
    HullMotion motion;
    motion.V = Vec3(unit(rng), unit(rng), unit(rng)) * 0.5;
    motion.density = 1025;
    motion.rudder = 0.45 * unit(rng);
    const FlowResult f = FlowWrench(m, motion);
    worst = std::max(worst, f.body.force.dot(motion.V) / (1e-12 + motion.V.squaredNorm()));
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(HighIncidence, WithoutItsStaticMomentsTheFlowOnlyTakesEnergy) {
  // the static moments (per alpha, beta) are springs; everything else the flow does, on a hull
  // moving and turning any way at all, takes energy out: F . V_r + M . Omega <= 0
  HullModel m = Slocum();
  for (HullModel* h : {&m}) {
    h->zhang.K_MR = h->zhang.K_M0 = h->zhang.K_M = h->zhang.K_MY = 0;
    h->cross_flow.potential = h->zhang;
    h->cross_flow.sideslip_drag = true;
  }
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> unit(-1, 1);
  double worst = -1;
  for (int i = 0; i < 20000; ++i) {
    HullMotion motion;
    motion.V = Vec3(unit(rng), unit(rng), unit(rng)) * 0.5;
    motion.Omega = Vec3(unit(rng), unit(rng), unit(rng)) * 0.5;
    motion.density = 1025;
    const Wrench w = FlowWrench(m, motion).body;
    const double power = w.force.dot(motion.V) + w.moment.dot(motion.Omega);
    worst = std::max(worst, power / (1e-12 + motion.V.squaredNorm() + motion.Omega.squaredNorm()));
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(HighIncidence, AHullTurningInStillWaterIsDamped) {
  // pitching at q in still water, hull only: each strip at x_i meets -1/2 rho C d dx |x_i q|
  // (x_i q) across the hull, a moment -1/2 rho C d dx q |q| sum |x_i|^3 about the CB
  HullModel m = Slocum();
  m.cross_flow = MakeCrossFlowBody(
      [] { CrossFlowGeometry g; g.hull_length = 1.45; g.hull_radius = 0.107; return g; }(),
      m.zhang, 15 * kDeg, 30 * kDeg);
  const double q = 0.3, dx = 1.45 / 8;
  double sum = 0;
  for (int i = 0; i < 8; ++i) sum += std::pow(std::fabs(-0.725 + (i + 0.5) * dx), 3);
  const double expect = -0.5 * 1025 * kHullCrossFlowCd * 0.214 * dx * q * q * sum;
  const FlowResult f = FlowWrench(m, Flow(0, 0, 0, Vec3(0, q, 0)));
  EXPECT_NEAR(f.body.moment.y(), expect, 1e-12);
  EXPECT_NEAR(f.body.moment.x(), 0, 1e-15);
  EXPECT_NEAR(f.body.moment.z(), 0, 1e-15);
  // flying, the K-form's own damping -60 q V^2 is far larger at 0.33 m/s and 0.01 rad/s: the
  // floor adds nothing
  const HullMotion cruise = Flow(0.33, 2 * kDeg, 0, Vec3(0, 0.01, 0));
  EXPECT_LT((FlowWrench(m, cruise).body.moment -
             ZhangBodyFrame(m.zhang, FlowAnglesOf(cruise.V), cruise.Omega).moment).norm(), 1e-12);
}

TEST(HighIncidence, SideslipDragOnlyWhereAsked) {
  HullModel m = Slocum();
  const HullMotion slip = Flow(0.33, 2 * kDeg, 8 * kDeg);
  const Vec3 without = FlowWrench(m, slip).body.force;
  m.cross_flow.sideslip_drag = true;
  const Vec3 with = FlowWrench(m, slip).body.force;
  // the hull strips' and the fin's drag on the sideslip velocity alone
  const double v = slip.V.y();
  const double area = kHullCrossFlowCd * 0.214 * 1.45 + kPlateNormalCd * 0.015;
  EXPECT_NEAR((with - without).y(), -0.5 * 1025 * area * v * std::fabs(v), 1e-12);
  EXPECT_NEAR((with - without).x(), 0, 1e-12);
  // nothing at all without a sideslip
  const HullMotion level = Flow(0.33, 2 * kDeg, 0);
  m.cross_flow.sideslip_drag = false;
  const Vec3 a = FlowWrench(m, level).body.force;
  m.cross_flow.sideslip_drag = true;
  EXPECT_LT((FlowWrench(m, level).body.force - a).norm(), 1e-15);
}

}  // namespace
}  // namespace glider::physics

namespace glider::physics {
namespace {

TEST(HighIncidence, TheSeagliderLawInKForm) {
  // hd_a q alpha_deg l^2 = K_alpha alpha V^2 with K_alpha = hd_a rho l^2 / 2 * 180 / pi; the
  // drag at zero incidence hd_b q^(3/4) l^2 divided by V^2 at the matching speed
  const SeagliderCoefficients c{3.836e-3, 1.0078e-2, 9.85e-6, 1.8};
  double K_D0 = 0, K_alpha = 0;
  SeagliderKForm(c, 1027.5, 0.3, &K_D0, &K_alpha);
  EXPECT_NEAR(K_alpha, 3.836e-3 * 513.75 * 3.24 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(K_D0, 1.0078e-2 * std::pow(513.75 * 0.09, 0.75) * 3.24 / 0.09, 1e-9);
}

}  // namespace
}  // namespace glider::physics
