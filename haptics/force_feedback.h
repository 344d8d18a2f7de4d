// Force feedback for a grip with motors (the Falcon): a spring that pulls each axis toward the
// set-point the simulation holds, and the glider's contact force, felt in the hand. A pure
// function of plain values; the device clamps again to what its motors may do.
#pragma once

#include <array>

namespace haptics {

// `feedback` line of a mapping file (axis_mapping.h); forces in newtons at the grip
struct FeedbackConfig {
  bool enabled = false;       // off: FeedbackForce returns zeros
  double spring_n = 2.0;      // N per unit of axis error (a full half-range error gives spring_n)
  double damping = 0;         // N per (axis unit / s) of axis velocity, against the motion
  double contact_gain = 0.5;  // N at the grip per N of contact force on the glider
  double max_force_n = 4.0;   // cap on the total (never above falcon::kMaxForceN)
};

// the glider's world ENU axes in the device frame (x right, y up, z toward the user), for a
// pilot facing north: east -> right, up -> up, north -> away from the user (-z)
std::array<double, 3> EnuToDevice(const std::array<double, 3>& enu);

// grip force (N, device frame, axes order x, y, z) from the axes now (in [-1, 1]), the axis
// values that reproduce the current commands (NaN = no target on that axis) and the contact
// force on the glider (N, world ENU):
//   F = spring_n (target - axes) + contact_gain EnuToDevice(contact), |F| <= max_force_n
// a NaN in an axis or target drops the spring on that axis; a NaN in the contact force drops
// the contact term; NaN/negative gains drop their term
std::array<double, 3> FeedbackForce(const FeedbackConfig& config,
                                    const std::array<double, 3>& axes,
                                    const std::array<double, 3>& target_axes,
                                    const std::array<double, 3>& contact_force_world_enu_n);
// the same plus damping against the axis velocity (axis units per second; NaN = none)
std::array<double, 3> FeedbackForce(const FeedbackConfig& config,
                                    const std::array<double, 3>& axes,
                                    const std::array<double, 3>& target_axes,
                                    const std::array<double, 3>& contact_force_world_enu_n,
                                    const std::array<double, 3>& axis_velocity);

}  // namespace haptics
