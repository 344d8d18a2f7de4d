// Independent reference integration of the Zhang, Yu & Zhang (2013) underwater-glider model,
// as restated by Lopez-Segovia et al. (ICINCO 2017, eqs. 1-14). It is the oracle that the
// MuJoCo model is tested against, so it depends on nothing but Eigen.
//
// Conventions (the paper's): inertial frame NED (z down, depth = z); body frame FRD with its
// origin at the centre of buoyancy; Euler angles (phi roll, theta pitch nose-up positive,
// psi heading), R_EB = Rz(psi) Ry(theta) Rx(phi). SI units, angles in radians.
#ifndef GLIDER_REFERENCE_ZHANG_REFERENCE_H_
#define GLIDER_REFERENCE_ZHANG_REFERENCE_H_

#include <functional>

#include <Eigen/Dense>

#include "reference/high_incidence.h"

namespace glider::reference {

// fixed-size Eigen shorthands used throughout the reference model
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

// diagonal 3x3 matrix from its three entries
Mat3 diag3(double a, double b, double c);

// the Slocum's shape as its models give it
inline Shape SlocumShape() {
  Shape s;
  s.hull_length = 1.45;
  s.hull_radius = 0.107;
  s.wing_area = 0.1;
  s.wing_span = 0.8367;
  s.wing_position = Eigen::Vector3d(-0.18, 0, 0);
  s.fin_area = 0.015;
  s.fin_position = Eigen::Vector3d(-0.72, 0, -0.13);
  s.sideslip_drag = true;
  return s;
}

// glider parameters; defaults are the paper's "Slocum" set (PARAMETERS.md section 1) with the
// two project decisions noted on R_r and I_r0
struct Params {
  double m_s = 48.0;  // static (hull) mass, kg
  Vec3 r_s{-0.0753, 0.0, 0.0032};  // static-mass centre of gravity in body frame, m
  Mat3 I_s = diag3(3.6, 11.5, 10.3);  // static-mass inertia about its own CG, kg m^2
  double m_r = 9.0;  // movable (eccentric) mass, kg
  double R_r = 0.014;  // eccentric offset of the movable mass from the x axis, m (Seawing value)
  // movable-mass inertia about its own CG at gamma = 0, kg m^2. The paper prints
  // diag[0.02, 10.16, 0.17], which violates the triangle inequality I_yy <= I_xx + I_zz; this
  // project uses the physically valid diag[0.02, 0.17, 0.17] (a slender block) instead.
  Mat3 I_r0 = diag3(0.02, 0.17, 0.17);
  Vec3 M_A{5.0, 60.0, 70.0};  // added mass diagonal (surge, sway, heave), kg
  Vec3 I_A{0.4, 0.5, 0.7};  // added inertia diagonal (roll, pitch, yaw), kg m^2
  double N_vdot = 2.57;  // added-mass coupling, entry (3,2) of C_A, kg m
  double Z_qdot = 3.61;  // added-mass coupling, entry (2,3) of C_A, kg m
  double K_D0 = 2.0;  // zero-lift drag coefficient, kg/m
  double K_D = 45.0;  // induced drag coefficient, kg/m/rad^2
  // side-force coefficient, kg/m/rad; the paper prints +20, a side force that pushes the glider
  // further into its sideslip (models/slocum_paper/README.md): the model flies -20
  double K_beta = -20.0;
  double K_L0 = 0.0;  // zero-angle lift coefficient, kg/m
  double K_alpha = 135.0;  // lift slope, kg/m/rad
  double K_MR = -60.0;  // roll moment per sideslip, kg/rad
  double K_p = -20.0;  // roll damping, kg s/rad
  double K_M0 = 0.28;  // constant pitch moment coefficient, kg
  double K_M = 0.0;  // pitch moment per angle of attack, kg/rad
  double K_q = -60.0;  // pitch damping, kg s/rad^2
  double K_MY = 100.0;  // yaw moment per sideslip, kg/rad
  double K_r = -20.0;  // yaw damping, kg s/rad^2
  double g = 9.81;
  // rudder fin: side force -1/2 rho A C_La delta |V_r|^2 (to port for delta > 0) at its centre
  // of pressure; zero area means no rudder
  double rudder_area = 0.0;         // m^2
  double rudder_lift_slope = 0.0;   // 1/rad
  Vec3 rudder_position{0, 0, 0};    // FRD, m
  double rho = 1000.0;              // water density for the rudder, kg/m^3
  // the shape for the high-incidence extension: the paper Slocum's (its model's hull
  // cylinder, fin and Merckelbach's wing planform); a zero hull_length turns it off
  Shape shape = SlocumShape();  // gravitational acceleration, m/s^2
};

// prescribed control inputs at one instant
struct Inputs {
  double r_rx = 0.0;  // movable-mass x position in body frame, m
  double gamma = 0.0;  // movable-mass rotation about the body x axis, rad
  double m_b = 0.0;  // net buoyancy (weight minus buoyancy), kg; > 0 means heavy
  double rudder = 0.0;  // rudder deflection, rad; > 0 turns to starboard
};

// control inputs as a function of time t (s)
using InputFn = std::function<Inputs(double t)>;

// inputs that do not change with time
InputFn constant_inputs(double r_rx, double gamma, double m_b);

// full glider state; also used for its time derivative
struct State {
  Vec3 b = Vec3::Zero();  // CB position in NED, m (derivative: NED velocity)
  Vec3 euler = Vec3::Zero();  // (phi, theta, psi), rad (derivative: Euler-angle rates)
  Vec3 V = Vec3::Zero();  // body-frame velocity of the CB relative to the ground, m/s
  Vec3 Omega = Vec3::Zero();  // body-frame angular velocity (p, q, r), rad/s
};

// state packed as [b; euler; V; Omega]
Vec12 to_vector(const State& x);

// state unpacked from [b; euler; V; Omega]
State from_vector(const Vec12& v);

// elementary rotation about x by angle a (active, right-handed)
Mat3 Rx(double a);

// elementary rotation about y by angle a (active, right-handed)
Mat3 Ry(double a);

// elementary rotation about z by angle a (active, right-handed)
Mat3 Rz(double a);

// cross-product matrix: skew(a) * v == a.cross(v)
Mat3 skew(const Vec3& a);

// body-to-NED rotation Rz(psi) Ry(theta) Rx(phi) (eq. 2 with its (1,3) sign typo corrected)
Mat3 R_EB(const Vec3& euler);

// Euler-angle rates from body angular velocity (eq. 3); singular at theta = +-pi/2
Vec3 euler_rates(const Vec3& euler, const Vec3& Omega);

// flow-to-body rotation R_BC (eq. 8)
Mat3 R_BC(double alpha, double beta);

// NED current vector Vc [cos a_c cos b_c, sin b_c, sin a_c cos b_c] (eq. 11)
Vec3 current_ned(double Vc, double alpha_c, double beta_c);

// movable-mass CG in body frame: [r_rx, -R_r sin(gamma), R_r cos(gamma)]
Vec3 movable_mass_position(const Params& p, double r_rx, double gamma);

// movable-mass inertia about its CG in body frame: Rx(gamma) I_r0 Rx(gamma)^T
Mat3 movable_mass_inertia(const Params& p, double gamma);

// rigid-body generalized mass about the CB (6x6, body frame, order [V; Omega])
Mat6 rigid_mass(const Params& p, double r_rx, double gamma);

// added-mass matrix [[diag(M_A), C_A], [C_A^T, diag(I_A)]]
Mat6 added_mass(const Params& p);

// total generalized mass rigid_mass + added_mass (PARAMETERS.md section 2's M)
Mat6 generalized_mass(const Params& p, double r_rx, double gamma);

// flow angles and speed of a water-relative body velocity
struct FlowAngles {
  double alpha = 0.0;  // angle of attack atan2(V_r3, V_r1), rad
  double beta = 0.0;  // sideslip asin(V_r2 / |V_r|), rad
  double speed = 0.0;  // |V_r|, m/s
};

// flow angles of V_r (eqs. 4-5); all zero when |V_r| == 0
FlowAngles flow_angles(const Vec3& V_r);

// hydrodynamic force and moment in the body frame
struct HydroLoads {
  Vec3 force = Vec3::Zero();  // F = R_BC [-D, SF, -L], N
  Vec3 moment = Vec3::Zero();  // T = R_BC [T1, T2, T3], N m (about the CB)
};

// hydrodynamic loads (eqs. 7-9) for water-relative velocity V_r and angular velocity Omega
HydroLoads hydro_force_moment(const Params& p, const Vec3& V_r, const Vec3& Omega);

// body-frame water-relative velocity V - R_EB^T v_c^E (eqs. 10-12)
Vec3 relative_velocity(const State& x, const Vec3& v_c_ned);

// time derivative of the state for given inputs and constant NED current v_c_ned
State derivative(const Params& p, const State& x, const Inputs& u, const Vec3& v_c_ned);

// integration scheme
enum class Method {
  kHeun,  // explicit trapezoid (Heun), second order, as the paper used
  kRk4,  // classical fourth-order Runge-Kutta
};

// one Heun step of size dt from time t
State step_heun(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
                const Vec3& v_c_ned);

// one classical RK4 step of size dt from time t
State step_rk4(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
               const Vec3& v_c_ned);

// one step with the chosen method
State step(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
           const Vec3& v_c_ned, Method method);

// called with (t, state) at t0 and after every step
using StepCallback = std::function<void(double t, const State& x)>;

// integrate from t0 to t1 with fixed step dt (the last step is shortened to land on t1);
// returns the state at t1
State integrate(const Params& p, const State& x0, const InputFn& inputs, const Vec3& v_c_ned,
                double t0, double t1, double dt, Method method,
                const StepCallback& callback = nullptr);

}  // namespace glider::reference

#endif  // GLIDER_REFERENCE_ZHANG_REFERENCE_H_
