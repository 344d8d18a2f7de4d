// Novint Falcon kinematics; see falcon_kinematics.h and haptics/README.md.
//
// Geometry of one leg (Stamper's delta, 1997, with the Falcon's constants of FALCON.md section 4;
// derived here, not taken from any implementation). Leg i is turned by phi_i about the grip axis
// z. In its frame
//   u =  cos(phi) x + sin(phi) y      (radial, in the arm's plane of swing)
//   v = -sin(phi) x + cos(phi) y      (along the motor axis)
//   w =  z                            (along the grip axis, toward the user)
// the motor axis passes through (u, v) = (r, s). The upper arm (length a) swings in the u-w plane
// at theta1 from the +u axis, so the knee sits at (a cos theta1, a sin theta1) from the motor
// axis. The parallelogram (links of length b) leaves the arm's plane at theta3, so along v it
// spans b cos theta3 and in the plane b sin theta3; the end bars add d (knee side) and e
// (platform side) in the plane, the link ends sit c radially outward of the grip axis and f
// along v. With
//   U = u - r + c,   q = v - s + f,   W = w,   L = b sin(theta3) + d + e
// the leg closes when
//   q = b cos(theta3)                                                  (1)
//   (U - a cos theta1)^2 + (W - a sin theta1)^2 = L^2                  (2)
// (1) gives theta3 (so L = sqrt(b^2 - q^2) + d + e); (2) is U cos theta1 + W sin theta1 = M with
// M = (U^2 + W^2 + a^2 - L^2) / (2a), so with rho = |(U, W)| and alpha = atan2(W, U)
//   theta1 = alpha - acos(M / rho)
// the "-" root (the knee outward), the branch FALCON.md names for the Falcon.
//
// Jacobian: from (2) as g(theta1, p) = 0, d theta1 / dp = -(dg/dp) / (dg/d theta1) with
//   dg/d theta1 = 2a (U sin theta1 - W cos theta1)
//   dg/dU = 2 (U - a cos theta1),  dg/dW = 2 (W - a sin theta1),
//   dg/dv = -2 L dL/dv = 2 L q / sqrt(b^2 - q^2)
// and dU/dp = (cos phi, sin phi, 0), dv/dp = (-sin phi, cos phi, 0), dW/dp = (0, 0, 1). The
// three rows make d theta / dp; its inverse is J = dp / d theta.
#include "haptics/falcon_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptics::falcon {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// one leg's closure terms at a grip position; ok = false when the leg cannot reach it
struct Leg {
  bool ok = false;
  double theta1 = kNaN;
  Eigen::RowVector3d dtheta1_dp = Eigen::RowVector3d::Constant(kNaN);
};

Leg SolveLeg(int i, const Vec3& p) {
  Leg leg;
  const double cp = std::cos(kPhi[i]), sp = std::sin(kPhi[i]);
  const double big_u = cp * p.x() + sp * p.y() - kR + kC;
  const double q = -sp * p.x() + cp * p.y() - kS + kF;
  const double big_w = p.z();
  if (!(std::abs(q) < kB)) return leg;  // theta3 undefined (also catches NaN)
  const double b_sin3 = std::sqrt(kB * kB - q * q);
  const double big_l = b_sin3 + kD + kE;
  const double rho = std::hypot(big_u, big_w);
  if (!(rho > 1e-9)) return leg;
  const double m = (big_u * big_u + big_w * big_w + kA * kA - big_l * big_l) / (2.0 * kA);
  if (!(std::abs(m) <= rho)) return leg;  // the arm and the link cannot meet
  const double theta1 = std::atan2(big_w, big_u) - std::acos(m / rho);
  const double c1 = std::cos(theta1), s1 = std::sin(theta1);
  const double dg_dtheta = 2.0 * kA * (big_u * s1 - big_w * c1);
  if (!(std::abs(dg_dtheta) > 1e-12)) return leg;  // singular: arm and link aligned
  const double dg_du = 2.0 * (big_u - kA * c1);
  const double dg_dw = 2.0 * (big_w - kA * s1);
  const double dg_dv = 2.0 * big_l * q / b_sin3;
  const Eigen::RowVector3d dg_dp(dg_du * cp - dg_dv * sp, dg_du * sp + dg_dv * cp, dg_dw);
  leg.ok = true;
  leg.theta1 = theta1;
  leg.dtheta1_dp = -dg_dp / dg_dtheta;
  return leg;
}

bool AllFinite(const Vec3& v) { return v.allFinite(); }

}  // namespace

Vec3 EncoderToAngles(const std::array<int, 3>& counts) {
  Vec3 theta;
  for (int i = 0; i < 3; ++i) theta[i] = kRadPerCount * counts[i] + kTheta1Offset;
  return theta;
}

std::array<int, 3> AnglesToEncoder(const Vec3& theta) {
  std::array<int, 3> counts{};
  for (int i = 0; i < 3; ++i) {
    const double c = (theta[i] - kTheta1Offset) / kRadPerCount;
    // NaN or beyond int reads as 0 (no count); the real range is a few thousand
    counts[i] = std::isfinite(c) && std::abs(c) < 1e9 ? static_cast<int>(std::lround(c)) : 0;
  }
  return counts;
}

bool InverseKinematics(const Vec3& position_m, Vec3* theta) {
  // the grip is always in front of the motor plane
  if (!AllFinite(position_m) || !(position_m.z() > 0.0)) return false;
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const Leg leg = SolveLeg(i, position_m);
    if (!leg.ok) return false;
    out[i] = leg.theta1;
  }
  if (theta) *theta = out;
  return true;
}

Eigen::Matrix3d InverseJacobian(const Vec3& position_m) {
  Eigen::Matrix3d jinv = Eigen::Matrix3d::Constant(kNaN);
  if (!AllFinite(position_m) || !(position_m.z() > 0.0)) return jinv;
  for (int i = 0; i < 3; ++i) {
    const Leg leg = SolveLeg(i, position_m);
    if (!leg.ok) return Eigen::Matrix3d::Constant(kNaN);
    jinv.row(i) = leg.dtheta1_dp;
  }
  return jinv;
}

Eigen::Matrix3d Jacobian(const Vec3& position_m) {
  const Eigen::Matrix3d jinv = InverseJacobian(position_m);
  if (!jinv.allFinite()) return Eigen::Matrix3d::Constant(kNaN);
  Eigen::FullPivLU<Eigen::Matrix3d> lu(jinv);
  if (!lu.isInvertible()) return Eigen::Matrix3d::Constant(kNaN);
  return lu.inverse();
}

bool ForwardKinematics(const Vec3& theta, const Vec3& guess_m, Vec3* position_m) {
  if (!AllFinite(theta)) return false;
  Vec3 p = guess_m;
  Vec3 t;
  if (!InverseKinematics(p, &t)) {
    p = kWorkspaceCentre;  // a guess out of reach: start from the middle instead
    if (!InverseKinematics(p, &t)) return false;
  }
  Vec3 residual = t - theta;
  for (int it = 0; it < kFkMaxIterations; ++it) {
    if (residual.cwiseAbs().maxCoeff() < kFkTolerance) {
      if (position_m) *position_m = p;
      return true;
    }
    const Eigen::Matrix3d j = Jacobian(p);
    if (!j.allFinite()) return false;
    const Vec3 step = -j * residual;
    // newton step, halved while it leaves the reach or does not reduce the residual
    double scale = 1.0;
    bool moved = false;
    for (int h = 0; h < 20; ++h, scale *= 0.5) {
      const Vec3 trial = p + scale * step;
      Vec3 t_trial;
      if (!InverseKinematics(trial, &t_trial)) continue;
      const Vec3 r_trial = t_trial - theta;
      if (r_trial.norm() < residual.norm()) {
        p = trial;
        residual = r_trial;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  if (residual.cwiseAbs().maxCoeff() < kFkTolerance) {
    if (position_m) *position_m = p;
    return true;
  }
  return false;
}

Vec3 ForceToTorque(const Vec3& position_m, const Vec3& force_n) {
  return Jacobian(position_m).transpose() * force_n;
}

std::array<int16_t, 3> ForceToMotorCommands(const Vec3& position_m, const Vec3& force_n) {
  const std::array<int16_t, 3> zero = {0, 0, 0};
  if (!AllFinite(force_n) || !AllFinite(position_m)) return zero;
  Vec3 force = force_n;
  const double magnitude = force.norm();
  if (magnitude > kMaxForceN) force *= kMaxForceN / magnitude;
  Vec3 tau = ForceToTorque(position_m, force);
  if (!AllFinite(tau)) return zero;  // out of reach or singular
  const double largest = tau.cwiseAbs().maxCoeff();
  if (largest > kMaxTorque) tau *= kMaxTorque / largest;
  std::array<int16_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double command = std::clamp(-kTorqueToCommand * tau[i], -32767.0, 32767.0);
    out[i] = static_cast<int16_t>(std::lround(command));
  }
  return out;
}

std::array<double, 3> NormalizedAxes(const Vec3& position_m) {
  std::array<double, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    const double a = (position_m[i] - kWorkspaceCentre[i]) / kWorkspaceHalf;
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
