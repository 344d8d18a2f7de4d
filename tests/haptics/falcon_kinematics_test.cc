// Falcon kinematics: round trips, the Jacobian against finite differences, virtual work, and the
// force-to-command safety clamps.
#include "haptics/falcon_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace haptics::falcon {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a 7x7x7 grid over the workspace cube
std::vector<Vec3> Grid() {
  std::vector<Vec3> points;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k)
        points.push_back(kWorkspaceCentre + kWorkspaceHalf / 3.0 * Vec3(i, j, k));
  return points;
}

TEST(FalconKinematics, EncoderAnglesRoundTrip) {
  for (int c = -4000; c <= 4000; c += 37) {
    const std::array<int, 3> counts = {c, -c, c / 2};
    EXPECT_EQ(AnglesToEncoder(EncoderToAngles(counts)), counts);
  }
  // the figures of FALCON.md: 0 counts is 35 deg, 0.036435 deg per count
  EXPECT_NEAR(EncoderToAngles({0, 0, 0})[0], 35.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(EncoderToAngles({1000, 0, 0})[0], (35.0 + 36.435) * kPi / 180.0, 1e-12);
  // nearest count
  const Vec3 theta = EncoderToAngles({100, 200, 300}) + Vec3::Constant(0.4 * kRadPerCount);
  EXPECT_EQ(AnglesToEncoder(theta), (std::array<int, 3>{100, 200, 300}));
  EXPECT_EQ(AnglesToEncoder(Vec3(kNaN, 0, 0))[0], 0);
}

TEST(FalconKinematics, CentreIsSymmetric) {
  Vec3 theta;
  ASSERT_TRUE(InverseKinematics(kWorkspaceCentre, &theta));
  // on the grip axis the three legs are alike
  EXPECT_NEAR(theta[0], theta[1], 1e-12);
  EXPECT_NEAR(theta[0], theta[2], 1e-12);
  // and the arms point a little forward of the motor plane, inside the encoder's range
  EXPECT_GT(theta[0], 0.0);
  EXPECT_LT(theta[0], kPi / 2);
}

TEST(FalconKinematics, InverseMatchesTheHalfAngleRecipe) {
  // reference angles worked out separately (a Python script, not this code) with FALCON.md's
  // recipe: theta3 from acos, theta1 = 2 atan(t) with t the "-" root of the half-angle quadratic
  struct Case {
    Vec3 p;
    Vec3 theta_deg;
  };
  const Case cases[] = {
      {{0, 0, 0.125}, {27.709291549585664, 27.709291549585664, 27.709291549585664}},
      {{0.03, 0.03, 0.095}, {-3.140084266934023, -4.8927462970609295, 42.26168366473017}},
      {{-0.03, -0.03, 0.155}, {70.58635415641254, 72.35485422736083, 34.85001465956214}},
      {{0, 0, 0.17}, {66.75614135320359, 66.75614135320359, 66.75614135320359}},
  };
  for (const Case& c : cases) {
    Vec3 theta;
    ASSERT_TRUE(InverseKinematics(c.p, &theta)) << c.p.transpose();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(theta[i] * 180.0 / kPi, c.theta_deg[i], 1e-9);
  }
}

TEST(FalconKinematics, InverseForwardRoundTripOverGrid) {
  int n = 0;
  for (const Vec3& p : Grid()) {
    Vec3 theta, back;
    ASSERT_TRUE(InverseKinematics(p, &theta)) << p.transpose();
    // from the centre, the cold-start guess, and from a nearby warm start
    ASSERT_TRUE(ForwardKinematics(theta, kWorkspaceCentre, &back)) << p.transpose();
    EXPECT_LT((back - p).norm(), 1e-6) << p.transpose();
    ASSERT_TRUE(ForwardKinematics(theta, p + Vec3(0.002, -0.001, 0.001), &back));
    EXPECT_LT((back - p).norm(), 1e-6) << p.transpose();
    ++n;
  }
  EXPECT_EQ(n, 343);
}

TEST(FalconKinematics, ForwardFromEncoderCountsIsInsideTheCube) {
  // counts through IK, rounded, and back: within the quantisation (a count is ~0.6 mrad)
  for (const Vec3& p : Grid()) {
    Vec3 theta, back;
    ASSERT_TRUE(InverseKinematics(p, &theta));
    ASSERT_TRUE(ForwardKinematics(EncoderToAngles(AnglesToEncoder(theta)), p, &back));
    EXPECT_LT((back - p).norm(), 2e-4);
  }
}

TEST(FalconKinematics, OutOfReachAndNaN) {
  Vec3 theta(1, 2, 3);
  EXPECT_FALSE(InverseKinematics(Vec3(0, 0, 0.5), &theta));   // too far out
  EXPECT_FALSE(InverseKinematics(Vec3(0.3, 0, 0.12), &theta));  // far to the side
  EXPECT_FALSE(InverseKinematics(Vec3(0, 0, -0.1), &theta));  // behind the motors
  EXPECT_FALSE(InverseKinematics(Vec3(kNaN, 0, 0.12), &theta));
  EXPECT_EQ(theta, Vec3(1, 2, 3));  // untouched
  Vec3 p;
  EXPECT_FALSE(ForwardKinematics(Vec3(kNaN, 0, 0), kWorkspaceCentre, &p));
  EXPECT_FALSE(ForwardKinematics(Vec3(5.0, 5.0, 5.0), kWorkspaceCentre, &p));  // no pose
  EXPECT_FALSE(Jacobian(Vec3(0, 0, 0.5)).allFinite());
}

TEST(FalconKinematics, JacobianMatchesFiniteDifferencesOfForward) {
  const double h = 1e-6;
  for (const Vec3& p : Grid()) {
    Vec3 theta;
    ASSERT_TRUE(InverseKinematics(p, &theta));
    const Eigen::Matrix3d j = Jacobian(p);
    for (int k = 0; k < 3; ++k) {
      Vec3 plus, minus;
      const Vec3 dt = Vec3::Unit(k) * h;
      ASSERT_TRUE(ForwardKinematics(theta + dt, p, &plus));
      ASSERT_TRUE(ForwardKinematics(theta - dt, p, &minus));
      const Vec3 column = (plus - minus) / (2 * h);
      EXPECT_LT((j.col(k) - column).norm(), 1e-6 * (1 + column.norm())) << p.transpose();
    }
  }
}

TEST(FalconKinematics, InverseJacobianMatchesFiniteDifferencesOfInverse) {
  const double h = 1e-7;
  for (const Vec3& p : Grid()) {
    const Eigen::Matrix3d jinv = InverseJacobian(p);
    for (int k = 0; k < 3; ++k) {
      Vec3 plus, minus;
      ASSERT_TRUE(InverseKinematics(p + Vec3::Unit(k) * h, &plus));
      ASSERT_TRUE(InverseKinematics(p - Vec3::Unit(k) * h, &minus));
      const Vec3 column = (plus - minus) / (2 * h);
      EXPECT_LT((jinv.col(k) - column).norm(), 1e-5 * (1 + column.norm()));
    }
  }
}

TEST(FalconKinematics, TorqueDoesTheSameVirtualWorkAsTheForce) {
  const Vec3 force(1.5, -2.0, 3.0);
  for (const Vec3& p : Grid()) {
    Vec3 theta;
    ASSERT_TRUE(InverseKinematics(p, &theta));
    const Vec3 tau = ForceToTorque(p, force);
    // a small joint motion moves the grip dp; F.dp must equal tau.dtheta
    const Vec3 dtheta(1e-6, -2e-6, 1.5e-6);
    Vec3 moved;
    ASSERT_TRUE(ForwardKinematics(theta + dtheta, p, &moved));
    EXPECT_NEAR(force.dot(moved - p), tau.dot(dtheta), 1e-3 * std::abs(tau.dot(dtheta)) + 1e-12);
  }
}

TEST(FalconKinematics, MotorCommandsFollowTheTorque) {
  const Vec3 p = kWorkspaceCentre + Vec3(0.01, -0.005, 0.0);
  const Vec3 force(0.5, 1.0, -0.7);
  const Vec3 tau = ForceToTorque(p, force);
  const auto cmd = ForceToMotorCommands(p, force);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(cmd[i], std::lround(-kTorqueToCommand * tau[i]));
  EXPECT_EQ(ForceToMotorCommands(p, Vec3::Zero()), (std::array<int16_t, 3>{0, 0, 0}));
}

TEST(FalconKinematics, MotorCommandsAreClampedAndSafe) {
  const Vec3 p = kWorkspaceCentre;
  const std::array<int16_t, 3> zero = {0, 0, 0};
  // a huge force is cut to kMaxForceN along the same direction
  const Vec3 dir = Vec3(0.3, -0.4, 1.0).normalized();
  const auto huge = ForceToMotorCommands(p, 1e9 * dir);
  const auto capped = ForceToMotorCommands(p, kMaxForceN * dir);
  EXPECT_EQ(huge, capped);
  EXPECT_NE(huge, zero);
  const auto inf = ForceToMotorCommands(p, Vec3(std::numeric_limits<double>::infinity(), 0, 0));
  EXPECT_EQ(inf, zero);
  EXPECT_EQ(ForceToMotorCommands(p, Vec3(kNaN, 1, 1)), zero);
  EXPECT_EQ(ForceToMotorCommands(Vec3(kNaN, 0, 0.12), Vec3(1, 1, 1)), zero);
  EXPECT_EQ(ForceToMotorCommands(Vec3(0, 0, 0.5), Vec3(1, 1, 1)), zero);  // out of reach
  // nowhere in the cube does the capped force exceed the int16 range or the torque limit
  for (const Vec3& q : Grid()) {
    for (int k = 0; k < 3; ++k) {
      const auto cmd = ForceToMotorCommands(q, 1e6 * Vec3::Unit(k));
      const Vec3 tau = ForceToTorque(q, kMaxForceN * Vec3::Unit(k));
      for (int i = 0; i < 3; ++i) {
        EXPECT_LE(std::abs(cmd[i]), 32767);
        EXPECT_LE(std::abs(cmd[i]), kMaxTorque * kTorqueToCommand + 0.5);
        EXPECT_NEAR(cmd[i], -kTorqueToCommand * std::clamp(tau[i], -kMaxTorque, kMaxTorque), 1.0);
      }
    }
  }
}

TEST(FalconKinematics, WorkspaceAxes) {
  const auto centre = NormalizedAxes(kWorkspaceCentre);
  for (double a : centre) EXPECT_NEAR(a, 0.0, 1e-12);
  const Vec3 corner =
      kWorkspaceCentre + Vec3(kWorkspaceHalf, -kWorkspaceHalf, 0.5 * kWorkspaceHalf);
  const auto axes = NormalizedAxes(corner);
  EXPECT_NEAR(axes[0], 1.0, 1e-12);
  EXPECT_NEAR(axes[1], -1.0, 1e-12);
  EXPECT_NEAR(axes[2], 0.5, 1e-12);
  EXPECT_LT((PositionFromAxes(axes) - corner).norm(), 1e-12);
  const auto out = NormalizedAxes(Vec3(1, -1, 0.125));
  EXPECT_EQ(out[0], 1.0);
  EXPECT_EQ(out[1], -1.0);
  EXPECT_TRUE(std::isnan(NormalizedAxes(Vec3(kNaN, 0, 0))[0]));
}

}  // namespace
}  // namespace haptics::falcon
