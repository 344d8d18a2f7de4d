// The uniform ocean current as it changes in flight: each new target starts a linear ramp of the
// world current vector from its present value, so the water accelerates gently, as a real current
// does, and the plugin sees that acceleration in the change of opt.wind from step to step.
#ifndef GLIDER_SIM_CURRENT_RAMP_H_
#define GLIDER_SIM_CURRENT_RAMP_H_

#include "plugin/physics/frames.h"

namespace glider::sim {

// a uniform current in the paper's form (eq. 11)
struct CurrentSetPoint {
  double mps = 0;        // intensity V_c, m/s
  double alpha_deg = 0;  // alpha_c, deg
  double beta_deg = 0;   // beta_c, deg
  bool operator==(const CurrentSetPoint& o) const {
    return mps == o.mps && alpha_deg == o.alpha_deg && beta_deg == o.beta_deg;
  }
  bool operator!=(const CurrentSetPoint& o) const { return !(*this == o); }
};

// the set point as a world ENU vector (MuJoCo's opt.wind), m/s, and back
physics::Vec3 CurrentEnu(const CurrentSetPoint& c);
CurrentSetPoint CurrentSetPointOf(const physics::Vec3& v_enu);

class CurrentRamp {
 public:
  // ramps of ramp_s seconds (0: every change at once)
  explicit CurrentRamp(double ramp_s = 0) : ramp_s_(ramp_s) {}
  // the current is v_enu from time t on, with no ramp
  void Jump(const physics::Vec3& v_enu, double t);
  // a new target at time t: the ramp starts from the value at t
  void Retarget(const physics::Vec3& target_enu, double t);
  // the current at time t, m/s ENU (the target itself once the ramp is over)
  physics::Vec3 At(double t) const;
  const physics::Vec3& target() const { return to_; }

 private:
  double ramp_s_;
  physics::Vec3 from_ = physics::Vec3::Zero(), to_ = physics::Vec3::Zero();
  double t0_ = 0;  // when the ramp started, s
};

}  // namespace glider::sim

#endif  // GLIDER_SIM_CURRENT_RAMP_H_
