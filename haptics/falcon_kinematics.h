// Novint Falcon kinematics: encoder counts <-> arm angles <-> grip position, the Jacobian, and
// grip force -> motor commands. Pure functions on plain values, no device I/O, so the driver,
// its emulator and the tests share one model.
//
// The model is R. E. Stamper's delta (PhD thesis, University of Maryland, 1997) with the
// Falcon's constants as collected in /work/shared/reference/FALCON.md section 4 (figures from
// libnifalcon's FalconGeometry.h; no code taken from it). The geometry is derived and written
// out in falcon_kinematics.cc and haptics/README.md.
//
// Device frame (FALCON.md): origin on the axis of symmetry at the motor plane, x to the user's
// right, y up, z along the axis of symmetry growing toward the user; metres, radians. Legs 0, 1,
// 2 are the top, right and left arms (the firmware's axes 1-3), at phi = 105, -15, -135 deg.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstdint>

namespace haptics::falcon {

using Vec3 = Eigen::Vector3d;

// geometry (m), FALCON.md section 4
constexpr double kA = 0.060;     // upper arm (motor to knee)
constexpr double kB = 0.1025;    // parallelogram link
constexpr double kC = 0.01443;   // radial offset of the link's platform end from the grip axis
constexpr double kD = 0.01125;   // knee offset along the arm
constexpr double kE = 0.01125;   // link end offset on the platform (with kC, see .cc)
constexpr double kF = -0.025;    // offset along the motor axis between link ends
constexpr double kR = 0.040;     // motor axis distance from the grip axis
constexpr double kS = -0.02309;  // motor axis offset along the motor axis direction
// leg angles about z, rad: 90/-30/-150 deg plus a 15 deg tilt
constexpr double kPi = 3.14159265358979323846;
constexpr std::array<double, 3> kPhi = {105.0 * kPi / 180.0, -15.0 * kPi / 180.0,
                                        -135.0 * kPi / 180.0};

// encoders: theta1 = kRadPerCount * count + kTheta1Offset (0.036435 deg/count, 35 deg "approx")
constexpr double kRadPerCount = 0.036435 * kPi / 180.0;
constexpr double kTheta1Offset = 35.0 * kPi / 180.0;

// forces and torques
constexpr double kMaxForceN = 8.0;      // grip force cap (CHAI3D's Falcon maximum)
constexpr double kMaxTorque = 30.0;     // largest J^T F before all three are scaled down (LNF)
constexpr double kTorqueToCommand = 10000.0;  // command = -kTorqueToCommand * torque

// the examples' workspace: a cube of half side 0.03 m around (0, 0, 0.125)
constexpr double kWorkspaceHalf = 0.03;
inline const Vec3 kWorkspaceCentre(0.0, 0.0, 0.125);
// newton iteration for ForwardKinematics
constexpr int kFkMaxIterations = 50;
constexpr double kFkTolerance = 1e-10;  // rad, largest angle residual

// theta1 of each leg (rad) from the three encoder counts
Vec3 EncoderToAngles(const std::array<int, 3>& counts);
// nearest encoder counts for three theta1 (rad); inverse of EncoderToAngles
std::array<int, 3> AnglesToEncoder(const Vec3& theta);

// theta1 of each leg for a grip position (m); false (theta untouched) outside reach or for NaN
bool InverseKinematics(const Vec3& position_m, Vec3* theta);
// grip position (m) for three theta1 (rad) by Newton-Raphson on InverseKinematics, starting
// from guess_m (use the previous position, or kWorkspaceCentre); false if it does not converge
bool ForwardKinematics(const Vec3& theta, const Vec3& guess_m, Vec3* position_m);

// J = d(position)/d(theta1) at a grip position (column i: how the grip moves per radian of
// leg i), so joint torques are tau = J^T F for a grip force F (virtual work: F.dp = tau.dtheta).
// Computed as the inverse of the analytic d(theta1)/d(position); NaN-filled outside reach.
Eigen::Matrix3d Jacobian(const Vec3& position_m);
// d(theta1)/d(position), analytic, rows per leg; NaN-filled outside reach
Eigen::Matrix3d InverseJacobian(const Vec3& position_m);

// joint torques (the LNF "torque" units that kMaxTorque and kTorqueToCommand refer to) for a
// grip force (N) at a position: tau = J^T F
Vec3 ForceToTorque(const Vec3& position_m, const Vec3& force_n);
// the three int16 motor commands for a grip force (N) at a position: |F| clamped to
// kMaxForceN, tau = J^T F, all scaled down if the largest |tau| exceeds kMaxTorque, times
// -kTorqueToCommand, clamped to int16; any NaN/inf (input or outside reach) gives zeros
std::array<int16_t, 3> ForceToMotorCommands(const Vec3& position_m, const Vec3& force_n);

// grip position -> three axes in [-1, 1] over the workspace cube (clamped; NaN stays NaN)
std::array<double, 3> NormalizedAxes(const Vec3& position_m);
// three axes in [-1, 1] -> grip position (m); inverse of NormalizedAxes inside the cube
Vec3 PositionFromAxes(const std::array<double, 3>& axes);

}  // namespace haptics::falcon
