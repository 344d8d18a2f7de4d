#include "reference/zhang_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glider::reference {

Mat3 diag3(double a, double b, double c) { return Vec3(a, b, c).asDiagonal(); }

InputFn constant_inputs(double r_rx, double gamma, double m_b) {
  const Inputs u{r_rx, gamma, m_b};
  return [u](double) { return u; };
}

Vec12 to_vector(const State& x) {
  Vec12 v;
  v << x.b, x.euler, x.V, x.Omega;
  return v;
}

State from_vector(const Vec12& v) {
  State x;
  x.b = v.segment<3>(0);
  x.euler = v.segment<3>(3);
  x.V = v.segment<3>(6);
  x.Omega = v.segment<3>(9);
  return x;
}

Mat3 Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0,
       0, c, -s,
       0, s, c;
  return r;
}

Mat3 Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s,
       0, 1, 0,
       -s, 0, c;
  return r;
}

Mat3 Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0,
       s, c, 0,
       0, 0, 1;
  return r;
}

Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(),
       a.z(), 0, -a.x(),
       -a.y(), a.x(), 0;
  return m;
}

Mat3 R_EB(const Vec3& euler) {
  // written out entry by entry (eq. 2, with + s phi s psi in entry (1,3))
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), st = std::sin(euler.y());
  const double cp = std::cos(euler.z()), sp = std::sin(euler.z());
  Mat3 r;
  r << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
       ct * sp, cf * cp + sf * st * sp, -sf * cp + cf * st * sp,
       -st, sf * ct, cf * ct;
  return r;
}

Vec3 euler_rates(const Vec3& euler, const Vec3& Omega) {
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), tt = std::tan(euler.y());
  const double p = Omega.x(), q = Omega.y(), r = Omega.z();
  return Vec3(p + sf * tt * q + cf * tt * r,
              cf * q - sf * r,
              (sf * q + cf * r) / ct);
}

Mat3 R_BC(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  Mat3 r;
  r << ca * cb, -ca * sb, -sa,
       sb, cb, 0,
       sa * cb, -sa * sb, ca;
  return r;
}

Vec3 current_ned(double Vc, double alpha_c, double beta_c) {
  return Vc * Vec3(std::cos(alpha_c) * std::cos(beta_c), std::sin(beta_c),
                   std::sin(alpha_c) * std::cos(beta_c));
}

Vec3 movable_mass_position(const Params& p, double r_rx, double gamma) {
  return Vec3(r_rx, -p.R_r * std::sin(gamma), p.R_r * std::cos(gamma));
}

Mat3 movable_mass_inertia(const Params& p, double gamma) {
  // the block is turned by the active rotation Rx(gamma), the same rotation that takes
  // [0, 0, R_r] to [0, -R_r sin(gamma), R_r cos(gamma)]
  const Mat3 r = Rx(gamma);
  return r * p.I_r0 * r.transpose();
}

Mat6 rigid_mass(const Params& p, double r_rx, double gamma) {
  const Vec3 r_r = movable_mass_position(p, r_rx, gamma);
  const Mat3 s_s = skew(p.r_s);
  const Mat3 s_r = skew(r_r);
  const Mat3 coupling = -p.m_s * s_s - p.m_r * s_r;
  Mat6 m;
  m.topLeftCorner<3, 3>() = (p.m_s + p.m_r) * Mat3::Identity();
  m.topRightCorner<3, 3>() = coupling;
  m.bottomLeftCorner<3, 3>() = coupling.transpose();
  m.bottomRightCorner<3, 3>() = p.I_s + movable_mass_inertia(p, gamma) - p.m_s * s_s * s_s -
                                p.m_r * s_r * s_r;
  return m;
}

Mat6 added_mass(const Params& p) {
  Mat3 c_a = Mat3::Zero();
  c_a(1, 2) = p.Z_qdot;
  c_a(2, 1) = p.N_vdot;
  Mat6 m;
  m.topLeftCorner<3, 3>() = p.M_A.asDiagonal();
  m.topRightCorner<3, 3>() = c_a;
  m.bottomLeftCorner<3, 3>() = c_a.transpose();
  m.bottomRightCorner<3, 3>() = p.I_A.asDiagonal();
  return m;
}

Mat6 generalized_mass(const Params& p, double r_rx, double gamma) {
  return rigid_mass(p, r_rx, gamma) + added_mass(p);
}

FlowAngles flow_angles(const Vec3& V_r) {
  FlowAngles f;
  f.speed = V_r.norm();
  if (f.speed == 0.0) return f;
  f.alpha = std::atan2(V_r.z(), V_r.x());
  // clamp guards against |V_r2| / |V_r| exceeding 1 by round-off
  f.beta = std::asin(std::clamp(V_r.y() / f.speed, -1.0, 1.0));
  return f;
}

HydroLoads hydro_force_moment(const Params& p, const Vec3& V_r, const Vec3& Omega) {
  HydroLoads h;
  const FlowAngles f = flow_angles(V_r);
  if (f.speed == 0.0) return h;
  const double a = f.alpha, b = f.beta, v2 = f.speed * f.speed;

  // flow-frame force [-D, SF, -L] and moment [T1, T2, T3] (eq. 7, K_M0 as a constant term)
  const double drag = (p.K_D0 + p.K_D * a * a) * v2;
  const double side = p.K_beta * b * v2;
  const double lift = (p.K_L0 + p.K_alpha * a) * v2;
  const double t1 = (p.K_MR * b + p.K_p * Omega.x()) * v2;
  const double t2 = (p.K_M0 + p.K_M * a + p.K_q * Omega.y()) * v2;
  const double t3 = (p.K_MY * b + p.K_r * Omega.z()) * v2;

  // flow frame to body frame (eq. 9)
  const Mat3 r = R_BC(a, b);
  h.force = r * Vec3(-drag, side, -lift);
  h.moment = r * Vec3(t1, t2, t3);
  return h;
}

Vec3 relative_velocity(const State& x, const Vec3& v_c_ned) {
  return x.V - R_EB(x.euler).transpose() * v_c_ned;
}

State derivative(const Params& p, const State& x, const Inputs& u, const Vec3& v_c_ned) {
  const Mat3 r_eb = R_EB(x.euler);
  const Vec3 v_c = r_eb.transpose() * v_c_ned;
  const Vec3 V_r = x.V - v_c;
  const Vec3 k_body = r_eb.transpose() * Vec3::UnitZ();

  // rigid momenta use the ground velocity, added-mass momenta the water-relative one
  const Mat6 m_rb = rigid_mass(p, u.r_rx, u.gamma);
  const Mat6 m_add = added_mass(p);
  Vec6 nu, nu_r;
  nu << x.V, x.Omega;
  nu_r << V_r, x.Omega;
  const Vec6 h_rb = m_rb * nu;
  const Vec6 h_a = m_add * nu_r;
  const Vec3 P_rb = h_rb.head<3>(), Pi_rb = h_rb.tail<3>();
  const Vec3 P_a = h_a.head<3>(), Pi_a = h_a.tail<3>();
  const Vec3 P = P_rb + P_a, Pi = Pi_rb + Pi_a;

  // gravity minus buoyancy: net weight at the CB, moment of the offset masses about the CB
  const Vec3 r_r = movable_mass_position(p, u.r_rx, u.gamma);
  const Vec3 first_moment = p.m_s * p.r_s + p.m_r * r_r;
  HydroLoads hydro;
  flow_wrench(p, V_r, x.Omega, u.rudder, &hydro.force, &hydro.moment);

  Vec6 rhs;
  rhs.head<3>() = P.cross(x.Omega) + u.m_b * p.g * k_body + hydro.force;
  rhs.tail<3>() = Pi.cross(x.Omega) + P_rb.cross(x.V) + P_a.cross(V_r) +
                  (p.g * first_moment).cross(k_body) + hydro.moment;

  // the current is constant in NED, so in the body frame d(v_c)/dt = -Omega x v_c and
  // d(nu_r)/dt = d(nu)/dt + [Omega x v_c; 0]; move that known part of the added-mass
  // momentum rate to the right-hand side. Mdot (moving r_rx, gamma) is dropped, as public
  // implementations do: the inputs are treated as slowly varying.
  Vec6 transport;
  transport << x.Omega.cross(v_c), Vec3::Zero();
  rhs -= m_add * transport;

  const Mat6 m = m_rb + m_add;
  const Vec6 acc = m.ldlt().solve(rhs);

  State d;
  d.b = r_eb * x.V;
  d.euler = euler_rates(x.euler, x.Omega);
  d.V = acc.head<3>();
  d.Omega = acc.tail<3>();
  return d;
}

namespace {

// derivative as a packed vector, with the inputs sampled at time t
Vec12 packed_derivative(const Params& p, const Vec12& x, double t, const InputFn& inputs,
                        const Vec3& v_c_ned) {
  return to_vector(derivative(p, from_vector(x), inputs(t), v_c_ned));
}

}  // namespace

State step_heun(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
                const Vec3& v_c_ned) {
  // predictor (Euler) then trapezoidal corrector
  const Vec12 x0 = to_vector(x);
  const Vec12 k1 = packed_derivative(p, x0, t, inputs, v_c_ned);
  const Vec12 k2 = packed_derivative(p, x0 + dt * k1, t + dt, inputs, v_c_ned);
  return from_vector(x0 + 0.5 * dt * (k1 + k2));
}

State step_rk4(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
               const Vec3& v_c_ned) {
  const Vec12 x0 = to_vector(x);
  const Vec12 k1 = packed_derivative(p, x0, t, inputs, v_c_ned);
  const Vec12 k2 = packed_derivative(p, x0 + 0.5 * dt * k1, t + 0.5 * dt, inputs, v_c_ned);
  const Vec12 k3 = packed_derivative(p, x0 + 0.5 * dt * k2, t + 0.5 * dt, inputs, v_c_ned);
  const Vec12 k4 = packed_derivative(p, x0 + dt * k3, t + dt, inputs, v_c_ned);
  return from_vector(x0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

State step(const Params& p, const State& x, double t, double dt, const InputFn& inputs,
           const Vec3& v_c_ned, Method method) {
  switch (method) {
    case Method::kHeun:
      return step_heun(p, x, t, dt, inputs, v_c_ned);
    case Method::kRk4:
      return step_rk4(p, x, t, dt, inputs, v_c_ned);
  }
  throw std::invalid_argument("unknown integration method");
}

State integrate(const Params& p, const State& x0, const InputFn& inputs, const Vec3& v_c_ned,
                double t0, double t1, double dt, Method method, const StepCallback& callback) {
  if (!(dt > 0.0)) throw std::invalid_argument("integrate: dt must be positive");
  if (t1 < t0) throw std::invalid_argument("integrate: t1 must not precede t0");

  // whole steps of dt; a remainder shorter than 1e-9 dt is absorbed into the last step
  const double span = t1 - t0;
  const double whole = std::floor(span / dt + 1e-9);
  const long n_full = static_cast<long>(whole);
  const bool partial = span - whole * dt > 1e-9 * dt;

  State x = x0;
  if (callback) callback(t0, x);
  for (long i = 0; i < n_full; ++i) {
    const double t = t0 + static_cast<double>(i) * dt;
    const bool last = !partial && i + 1 == n_full;
    const double h = last ? t1 - t : dt;
    x = step(p, x, t, h, inputs, v_c_ned, method);
    if (callback) callback(last ? t1 : t + h, x);
  }
  if (partial) {
    const double t = t0 + whole * dt;
    x = step(p, x, t, t1 - t, inputs, v_c_ned, method);
    if (callback) callback(t1, x);
  }
  return x;
}

}  // namespace glider::reference
