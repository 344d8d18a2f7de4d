// Novint Falcon kinematics; see falcon_kinematics.h (first cut: encoder and workspace helpers)
#include "haptics/falcon_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptics::falcon {

Vec3 EncoderToAngles(const std::array<int, 3>& counts) {
  Vec3 theta;
  for (int i = 0; i < 3; ++i) theta[i] = kRadPerCount * counts[i] + kTheta1Offset;
  return theta;
}

std::array<int, 3> AnglesToEncoder(const Vec3& theta) {
  std::array<int, 3> counts{};
  for (int i = 0; i < 3; ++i) {
    counts[i] = static_cast<int>(std::lround((theta[i] - kTheta1Offset) / kRadPerCount));
  }
  return counts;
}

bool InverseKinematics(const Vec3&, Vec3*) { return false; }
bool ForwardKinematics(const Vec3&, const Vec3&, Vec3*) { return false; }
Eigen::Matrix3d InverseJacobian(const Vec3&) {
  return Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
}
Eigen::Matrix3d Jacobian(const Vec3& p) { return InverseJacobian(p); }
Vec3 ForceToTorque(const Vec3& p, const Vec3& f) { return Jacobian(p).transpose() * f; }
std::array<int16_t, 3> ForceToMotorCommands(const Vec3&, const Vec3&) { return {0, 0, 0}; }

std::array<double, 3> NormalizedAxes(const Vec3& p) {
  std::array<double, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    double a = (p[i] - kWorkspaceCentre[i]) / kWorkspaceHalf;
    axes[i] = std::isnan(a) ? a : std::clamp(a, -1.0, 1.0);
  }
  return axes;
}

Vec3 PositionFromAxes(const std::array<double, 3>& axes) {
  Vec3 p;
  for (int i = 0; i < 3; ++i) p[i] = kWorkspaceCentre[i] + kWorkspaceHalf * axes[i];
  return p;
}

}  // namespace haptics::falcon
