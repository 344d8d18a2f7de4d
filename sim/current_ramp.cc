#include "sim/current_ramp.h"

#include <cmath>

#include "plugin/physics/flow.h"

namespace glider::sim {
namespace {
constexpr double kRad = M_PI / 180;
}  // namespace

physics::Vec3 CurrentEnu(const CurrentSetPoint& c) {
  return physics::NedToEnu(physics::CurrentNed(c.mps, c.alpha_deg * kRad, c.beta_deg * kRad));
}

CurrentSetPoint CurrentSetPointOf(const physics::Vec3& v_enu) {
  const physics::Vec3 p = physics::CurrentParameters(physics::EnuToNed(v_enu));
  return {p[0], p[1] / kRad, p[2] / kRad};
}

void CurrentRamp::Jump(const physics::Vec3& v_enu, double t) {
  from_ = to_ = v_enu;
  t0_ = t;
}

void CurrentRamp::Retarget(const physics::Vec3& target_enu, double t) {
  from_ = At(t);
  to_ = target_enu;
  t0_ = t;
}

physics::Vec3 CurrentRamp::At(double t) const {
  // the target exactly once the ramp is over (no round-off left in the current)
  if (!(ramp_s_ > 0) || t >= t0_ + ramp_s_) return to_;
  if (t <= t0_) return from_;
  return from_ + (to_ - from_) * ((t - t0_) / ramp_s_);
}

}  // namespace glider::sim
