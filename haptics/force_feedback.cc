// Force feedback law; see force_feedback.h and haptics/README.md.
#include "haptics/force_feedback.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "haptics/falcon_kinematics.h"

namespace haptics {
namespace {

bool Usable(double gain) { return std::isfinite(gain) && gain > 0; }

}  // namespace

std::array<double, 3> EnuToDevice(const std::array<double, 3>& enu) {
  return {enu[0], enu[2], -enu[1]};
}

std::array<double, 3> FeedbackForce(const FeedbackConfig& config,
                                    const std::array<double, 3>& axes,
                                    const std::array<double, 3>& target_axes,
                                    const std::array<double, 3>& contact_force_world_enu_n) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return FeedbackForce(config, axes, target_axes, contact_force_world_enu_n, {nan, nan, nan});
}

std::array<double, 3> FeedbackForce(const FeedbackConfig& config,
                                    const std::array<double, 3>& axes,
                                    const std::array<double, 3>& target_axes,
                                    const std::array<double, 3>& contact_force_world_enu_n,
                                    const std::array<double, 3>& axis_velocity) {
  std::array<double, 3> force = {0, 0, 0};
  if (!config.enabled) return force;
  // spring toward the set-point, and damping against the motion, per axis
  for (int i = 0; i < 3; ++i) {
    const double error = target_axes[i] - axes[i];
    if (Usable(config.spring_n) && std::isfinite(error)) force[i] += config.spring_n * error;
    if (Usable(config.damping) && std::isfinite(axis_velocity[i])) {
      force[i] -= config.damping * axis_velocity[i];
    }
  }
  // the contact: the grip is pushed the way the seafloor or the surface pushes the glider
  const bool contact_ok = std::isfinite(contact_force_world_enu_n[0]) &&
                          std::isfinite(contact_force_world_enu_n[1]) &&
                          std::isfinite(contact_force_world_enu_n[2]);
  if (Usable(config.contact_gain) && contact_ok) {
    const auto felt = EnuToDevice(contact_force_world_enu_n);
    for (int i = 0; i < 3; ++i) force[i] += config.contact_gain * felt[i];
  }
  // the cap: the configured maximum, never above what the Falcon may be asked for
  double cap = falcon::kMaxForceN;
  if (std::isfinite(config.max_force_n)) cap = std::clamp(config.max_force_n, 0.0, cap);
  const double magnitude = std::sqrt(force[0] * force[0] + force[1] * force[1] +
                                     force[2] * force[2]);
  if (!std::isfinite(magnitude)) return {0, 0, 0};
  if (magnitude > cap) {
    for (double& f : force) f *= cap / magnitude;
  }
  return force;
}

}  // namespace haptics
