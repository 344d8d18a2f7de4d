// Added mass of the water (Fossen/Kirchhoff form, body frame FRD about the CB):
//   tau_A = -M_A nu_r_dot - [Omega x p; Omega x pi + V_r x p],   [p; pi] = M_A nu_r,
// and the split of M_A into a share MuJoCo carries as rigid inertia plus a residual that the
// plugin feeds back from the previous step's acceleration.
#ifndef GLIDER_PHYSICS_ADDED_MASS_H_
#define GLIDER_PHYSICS_ADDED_MASS_H_

#include <Eigen/Core>

#include "plugin/physics/zhang_forces.h"

namespace glider::physics {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// the paper's added-mass data (Table 2): diagonal M_A, I_A and the C_A couplings
struct AddedMassCoefficients {
  Vec3 M_A = Vec3::Zero();  // kg, surge/sway/heave
  Vec3 I_A = Vec3::Zero();  // kg m^2, roll/pitch/yaw
  double N_vdot = 0;        // kg m, C_A(3,2)
  double Z_qdot = 0;        // kg m, C_A(2,3)
};

// 6x6 [[diag M_A, C_A], [C_A^T, diag I_A]] with C_A = [[0,0,0],[0,0,Z_qdot],[0,N_vdot,0]]
Mat6 AddedMassMatrix(const AddedMassCoefficients& c);

// 6x6 mass matrix about the origin of a rigid body of mass m, centre of mass c, inertia I_c
// about its centre of mass (all in one frame)
Mat6 RigidBodyMassMatrix(double m, const Vec3& c, const Mat3& I_c);

// velocity-dependent added-mass wrench (Coriolis and Munk terms) of matrix M
Wrench AddedMassVelocityWrench(const Mat6& M, const Vec3& V_r, const Vec3& Omega);

// acceleration-dependent added-mass wrench -M [V_r_dot; Omega_dot]
Wrench AddedMassAccelerationWrench(const Mat6& M, const Vec3& V_r_dot, const Vec3& Omega_dot);

// body-frame derivative of V_r in a uniform current, from the hull's inertial acceleration less
// the water's (a_body, expressed in the body frame): V_r_dot = a_body - Omega x V_r
inline Vec3 RelativeAccelerationBody(const Vec3& a_body, const Vec3& Omega, const Vec3& V_r) {
  return a_body - Omega.cross(V_r);
}

// spectral radius of the step-to-step map of a force fed back from the previous acceleration:
// M_seen a_k = f - M_lagged a_{k-1}; stable below 1, the margin is 1 minus it
double LagSpectralRadius(const Mat6& M_seen, const Mat6& M_lagged);

}  // namespace glider::physics

#endif  // GLIDER_PHYSICS_ADDED_MASS_H_
