// Tests of the Zhang 2013 reference model: hand values for every building block, then
// whole-trajectory properties (rest, steady glide, integrator order, current invariance).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reference/steady_glide.h"
#include "reference/zhang_reference.h"

namespace glider::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// max-abs difference of two matrices
template <typename A, typename B>
double max_diff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------
// parameters

TEST(Params, DefaultsAreThePaperSlocumSet) {
  const Params p;
  EXPECT_EQ(p.m_s, 48.0);
  EXPECT_EQ(p.r_s, Vec3(-0.0753, 0.0, 0.0032));
  EXPECT_EQ(p.I_s, diag3(3.6, 11.5, 10.3));
  EXPECT_EQ(p.m_r, 9.0);
  EXPECT_EQ(p.R_r, 0.014);
  // project replacement for the paper's impossible diag[0.02, 10.16, 0.17]
  EXPECT_EQ(p.I_r0, diag3(0.02, 0.17, 0.17));
  EXPECT_EQ(p.M_A, Vec3(5.0, 60.0, 70.0));
  EXPECT_EQ(p.I_A, Vec3(0.4, 0.5, 0.7));
  EXPECT_EQ(p.N_vdot, 2.57);
  EXPECT_EQ(p.Z_qdot, 3.61);
  const std::vector<double> k = {p.K_D0, p.K_D,  p.K_beta, p.K_L0, p.K_alpha, p.K_MR,
                                 p.K_p,  p.K_M0, p.K_M,    p.K_q,  p.K_MY,    p.K_r};
  // the paper's table, except K_beta: the project flies -20 where the paper prints +20
  const std::vector<double> paper = {2, 45, -20, 0, 135, -60, -20, 0.28, 0, -60, 100, -20};
  EXPECT_EQ(k, paper);
  EXPECT_EQ(p.g, 9.81);
}

// ---------------------------------------------------------------------------------------------
// kinematics

TEST(Kinematics, REbIsProperRotationAndMatchesZyxProduct) {
  const std::vector<Vec3> angles = {
      {0.0, 0.0, 0.0}, {0.3, -0.4, 1.1}, {-1.2, 0.9, -2.5}, {2.0, -1.3, 0.7}, {0.1, 0.2, 3.0}};
  for (const Vec3& e : angles) {
    const Mat3 r = R_EB(e);
    EXPECT_LT(max_diff(r.transpose() * r, Mat3::Identity()), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    EXPECT_LT(max_diff(r, Rz(e.z()) * Ry(e.y()) * Rx(e.x())), 1e-14);
    // entry (1,3) is c phi s theta c psi + s phi s psi (the paper prints a minus)
    const double expected13 = std::cos(e.x()) * std::sin(e.y()) * std::cos(e.z()) +
                              std::sin(e.x()) * std::sin(e.z());
    EXPECT_NEAR(r(0, 2), expected13, 1e-15);
  }
}

TEST(Kinematics, REbHandValues) {
  // heading east: body x points east, body y points south
  const Mat3 east = R_EB(Vec3(0.0, 0.0, kPi / 2));
  EXPECT_LT(max_diff(east * Vec3::UnitX(), Vec3(0, 1, 0)), 1e-15);
  EXPECT_LT(max_diff(east * Vec3::UnitY(), Vec3(-1, 0, 0)), 1e-15);
  // nose up 30 deg: the nose points up (negative NED z)
  const Mat3 up = R_EB(Vec3(0.0, 30 * kDeg, 0.0));
  EXPECT_LT(max_diff(up * Vec3::UnitX(), Vec3(std::sqrt(3.0) / 2, 0, -0.5)), 1e-15);
  EXPECT_LT(max_diff(up * Vec3::UnitZ(), Vec3(0.5, 0, std::sqrt(3.0) / 2)), 1e-15);
  // roll 90 deg to starboard: the starboard wing points down
  const Mat3 roll = R_EB(Vec3(kPi / 2, 0.0, 0.0));
  EXPECT_LT(max_diff(roll * Vec3::UnitY(), Vec3(0, 0, 1)), 1e-15);
  EXPECT_LT(max_diff(roll * Vec3::UnitZ(), Vec3(0, -1, 0)), 1e-15);
  // general angles, numbers from an independent evaluation of eq. 2 (corrected)
  Mat3 expected;
  expected << 0.4177896944760956, -0.9036032007027454, 0.0946204357912436,
              0.8208563369208728, 0.33077590172663385, -0.4655987295663283,
              0.3894183423086505, 0.2721921352954314, 0.879923176281257;
  EXPECT_LT(max_diff(R_EB(Vec3(0.3, -0.4, 1.1)), expected), 1e-14);
}

TEST(Kinematics, EulerRatesHandValues) {
  const Vec3 rates = euler_rates(Vec3(0.3, 0.4, 1.0), Vec3(0.1, -0.2, 0.3));
  EXPECT_NEAR(rates.x(), 0.19618414888932606, 1e-15);
  EXPECT_NEAR(rates.y(), -0.2797233598235231, 1e-15);
  EXPECT_NEAR(rates.z(), 0.2469943976421406, 1e-15);
  // level attitude: rates equal the body rates
  EXPECT_LT(max_diff(euler_rates(Vec3::Zero(), Vec3(0.1, 0.2, 0.3)), Vec3(0.1, 0.2, 0.3)), 1e-16);
}

TEST(Kinematics, EulerRatesMatchFiniteDifferenceOfREb) {
  // d/dt R_EB = R_EB [Omega]x: check with a central difference along the Euler rates
  const Vec3 e(0.4, -0.7, 2.1), w(0.03, -0.05, 0.08);
  const Vec3 rates = euler_rates(e, w);
  const double h = 1e-6;
  const Mat3 dr = (R_EB(e + h * rates) - R_EB(e - h * rates)) / (2 * h);
  EXPECT_LT(max_diff(dr, R_EB(e) * skew(w)), 1e-9);
}

TEST(Kinematics, CurrentNed) {
  const Vec3 c = current_ned(0.12, kPi, 0.0);
  EXPECT_LT(max_diff(c, Vec3(-0.12, 0, 0)), 1e-16);
  const Vec3 d = current_ned(0.5, 0.2, 0.3);
  EXPECT_NEAR(d.norm(), 0.5, 1e-15);
  EXPECT_NEAR(d.x(), 0.5 * std::cos(0.2) * std::cos(0.3), 1e-16);
  EXPECT_NEAR(d.y(), 0.5 * std::sin(0.3), 1e-16);
  EXPECT_NEAR(d.z(), 0.5 * std::sin(0.2) * std::cos(0.3), 1e-16);
}

// ---------------------------------------------------------------------------------------------
// hydrodynamics

TEST(Hydro, FlowAnglesHandValues) {
  const FlowAngles f = flow_angles(Vec3(0.8, 0.1, 0.05));
  EXPECT_NEAR(f.alpha, 0.06241880999595735, 1e-15);
  EXPECT_NEAR(f.beta, 0.12411530472190509, 1e-15);
  EXPECT_NEAR(f.speed, 0.8077747210701757, 1e-15);
  // positive w (flow from below) is a positive angle of attack, also when flying backwards
  EXPECT_NEAR(flow_angles(Vec3(-1.0, 0.0, 1.0)).alpha, 0.75 * kPi, 1e-15);
  const FlowAngles zero = flow_angles(Vec3::Zero());
  EXPECT_EQ(zero.alpha, 0.0);
  EXPECT_EQ(zero.beta, 0.0);
  EXPECT_EQ(zero.speed, 0.0);
}

TEST(Hydro, RBcMapsFlowAxisToVelocityDirection) {
  const Vec3 v(0.8, -0.1, 0.05);
  const FlowAngles f = flow_angles(v);
  const Mat3 r = R_BC(f.alpha, f.beta);
  EXPECT_LT(max_diff(r * Vec3::UnitX(), v.normalized()), 1e-15);
  EXPECT_LT(max_diff(r.transpose() * r, Mat3::Identity()), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
}

TEST(Hydro, FullLoadsHandValues) {
  Params p;
  p.K_beta = 20;  // the hand values below were worked with the paper's printed K_beta
  const HydroLoads h = hydro_force_moment(p, Vec3(0.8, 0.1, 0.05), Vec3(0.01, -0.02, 0.03));
  // numbers from an independent evaluation of eqs. 7-9 with the default coefficients
  EXPECT_LT(max_diff(h.force, Vec3(-1.2628862796777671, 1.4315280318416799, -5.587975751469593)),
            1e-13);
  EXPECT_LT(max_diff(h.moment, Vec3(-5.541658595464244, 0.3405726998104277, 7.375708080081206)),
            1e-13);
}

// parameters with every hydrodynamic coefficient zero
Params no_hydro() {
  Params p;
  p.K_D0 = p.K_D = p.K_beta = p.K_L0 = p.K_alpha = 0.0;
  p.K_MR = p.K_p = p.K_M0 = p.K_M = p.K_q = p.K_MY = p.K_r = 0.0;
  return p;
}

TEST(Hydro, EachTermSeparately) {
  const Vec3 v(0.8, 0.1, 0.05), w(0.01, -0.02, 0.03);
  const double a = 0.06241880999595735, b = 0.12411530472190509;
  const double v2 = v.squaredNorm();
  const Vec3 dir = v.normalized();
  // body-frame images of the flow axes
  const Vec3 pi1(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  const Vec3 pi2(-std::cos(a) * std::sin(b), std::cos(b), -std::sin(a) * std::sin(b));
  const Vec3 pi3(-std::sin(a), 0.0, std::cos(a));
  struct Case {
    double Params::*coef;
    double value;
    Vec3 force;
    Vec3 moment;
  };
  const std::vector<Case> cases = {
      // drag opposes the relative velocity
      {&Params::K_D0, 2.0, -2.0 * v2 * dir, Vec3::Zero()},
      {&Params::K_D, 45.0, -45.0 * a * a * v2 * dir, Vec3::Zero()},
      {&Params::K_beta, 20.0, 20.0 * b * v2 * pi2, Vec3::Zero()},
      // lift acts along -pi3, perpendicular to the flow
      {&Params::K_L0, 0.5, -0.5 * v2 * pi3, Vec3::Zero()},
      {&Params::K_alpha, 135.0, -135.0 * a * v2 * pi3, Vec3::Zero()},
      {&Params::K_MR, -60.0, Vec3::Zero(), -60.0 * b * v2 * pi1},
      {&Params::K_p, -20.0, Vec3::Zero(), -20.0 * w.x() * v2 * pi1},
      {&Params::K_M0, 0.28, Vec3::Zero(), 0.28 * v2 * pi2},
      {&Params::K_M, -50.0, Vec3::Zero(), -50.0 * a * v2 * pi2},
      {&Params::K_q, -60.0, Vec3::Zero(), -60.0 * w.y() * v2 * pi2},
      {&Params::K_MY, 100.0, Vec3::Zero(), 100.0 * b * v2 * pi3},
      {&Params::K_r, -20.0, Vec3::Zero(), -20.0 * w.z() * v2 * pi3},
  };
  for (const Case& c : cases) {
    Params p = no_hydro();
    p.*(c.coef) = c.value;
    const HydroLoads h = hydro_force_moment(p, v, w);
    EXPECT_LT(max_diff(h.force, c.force), 1e-14) << "coefficient value " << c.value;
    EXPECT_LT(max_diff(h.moment, c.moment), 1e-14) << "coefficient value " << c.value;
  }
  // a lift-only force is perpendicular to the flow
  Params lift_only = no_hydro();
  lift_only.K_alpha = 135.0;
  EXPECT_NEAR(hydro_force_moment(lift_only, v, w).force.dot(v), 0.0, 1e-14);
}

TEST(Hydro, ZeroRelativeSpeedGivesNoLoads) {
  const HydroLoads h = hydro_force_moment(Params(), Vec3::Zero(), Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(h.force, Vec3::Zero());
  EXPECT_EQ(h.moment, Vec3::Zero());
}

// ---------------------------------------------------------------------------------------------
// mass properties

TEST(Mass, MovableMassPosition) {
  const Params p;
  const Vec3 r = movable_mass_position(p, 0.42, 0.3);
  EXPECT_LT(max_diff(r, Vec3(0.42, -0.014 * std::sin(0.3), 0.014 * std::cos(0.3))), 1e-17);
  // positive gamma swings the mass to port (-y), rolling the glider to port
  EXPECT_LT(movable_mass_position(p, 0.4, 0.5).y(), 0.0);
}

// six point masses (m/6 at +-d_i e_i) whose inertia about their centroid is diag(inertia)
std::vector<Vec3> point_cloud(double m, const Vec3& inertia) {
  const double s = 0.5 * inertia.sum();
  const Vec3 d2 = (3.0 / m) * (Vec3(s, s, s) - inertia);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(d2(i), 0.0) << "inertia violates the triangle inequality";
    const Vec3 d = std::sqrt(d2(i)) * Vec3::Unit(i);
    pts.push_back(d);
    pts.push_back(-d);
  }
  return pts;
}

// inertia about the origin of point masses m_each at pts
Mat3 point_inertia(double m_each, const std::vector<Vec3>& pts) {
  Mat3 inertia = Mat3::Zero();
  for (const Vec3& x : pts) {
    inertia += m_each * (x.squaredNorm() * Mat3::Identity() - x * x.transpose());
  }
  return inertia;
}

TEST(Mass, PointCloudHelperReproducesDiagonalInertia) {
  const Vec3 inertia(3.6, 11.5, 10.3);
  EXPECT_LT(max_diff(point_inertia(8.0, point_cloud(48.0, inertia)),
                     Mat3(inertia.asDiagonal())), 1e-13);
}

TEST(Mass, MovableInertiaIsTheBlockRotatedByPlusGamma) {
  // distinct I_yy and I_zz so that the direction of the rotation matters
  Params p;
  p.I_r0 = diag3(0.02, 0.17, 0.16);
  const double gamma = 0.6;
  // the rotation that moves the block's CG from [0, 0, R_r] to r_r(gamma)
  const Mat3 rot = Rx(gamma);
  EXPECT_LT(max_diff(rot * Vec3(0, 0, p.R_r), movable_mass_position(p, 0.0, gamma)), 1e-17);
  std::vector<Vec3> pts = point_cloud(p.m_r, p.I_r0.diagonal());
  for (Vec3& x : pts) x = rot * x;
  EXPECT_LT(max_diff(movable_mass_inertia(p, gamma), point_inertia(p.m_r / 6, pts)), 1e-15);
  // and it is not the opposite rotation (the check can fail)
  EXPECT_GT(max_diff(movable_mass_inertia(p, -gamma), point_inertia(p.m_r / 6, pts)), 1e-3);
  // the default I_r0 has I_yy == I_zz, so gamma does not change it
  const Params d;
  EXPECT_LT(max_diff(movable_mass_inertia(d, 1.0), d.I_r0), 1e-16);
}

TEST(Mass, RigidMassMatchesPointMassKineticEnergy) {
  // hull and movable block as clouds of point masses; 2 T = sum m |V + Omega x x|^2
  Params p;
  p.I_r0 = diag3(0.02, 0.17, 0.16);
  const double r_rx = 0.43, gamma = -0.7;
  std::vector<Vec3> hull = point_cloud(p.m_s, p.I_s.diagonal());
  for (Vec3& x : hull) x += p.r_s;
  std::vector<Vec3> block = point_cloud(p.m_r, p.I_r0.diagonal());
  for (Vec3& x : block) x = movable_mass_position(p, r_rx, gamma) + Rx(gamma) * x;
  const Mat6 m = rigid_mass(p, r_rx, gamma);
  EXPECT_LT(max_diff(m, m.transpose()), 1e-15);
  std::srand(7);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec6 nu = Vec6::Random();
    const Vec3 v = nu.head<3>(), w = nu.tail<3>();
    double two_t = 0.0;
    for (const Vec3& x : hull) two_t += p.m_s / 6 * (v + w.cross(x)).squaredNorm();
    for (const Vec3& x : block) two_t += p.m_r / 6 * (v + w.cross(x)).squaredNorm();
    EXPECT_NEAR(nu.dot(m * nu), two_t, 1e-12);
  }
}

TEST(Mass, GeneralizedMassHandAssembled) {
  const Params p;
  const double r_rx = 0.42, gamma = 0.3;
  const Vec3 rr(r_rx, -0.014 * std::sin(gamma), 0.014 * std::cos(gamma));
  const Vec3 rs = p.r_s;
  const Mat6 m = generalized_mass(p, r_rx, gamma);
  // translational block: (m_s + m_r) + M_A on the diagonal
  EXPECT_NEAR(m(0, 0), 62.0, 1e-13);
  EXPECT_NEAR(m(1, 1), 117.0, 1e-13);
  EXPECT_NEAR(m(2, 2), 127.0, 1e-13);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-15);
  // coupling block -m_s [r_s]x - m_r [r_r]x + C_A
  const double s1 = 48 * rs.x() + 9 * rr.x(), s2 = 48 * rs.y() + 9 * rr.y();
  const double s3 = 48 * rs.z() + 9 * rr.z();
  EXPECT_NEAR(m(0, 3), 0.0, 1e-15);
  EXPECT_NEAR(m(0, 4), s3, 1e-14);
  EXPECT_NEAR(m(0, 5), -s2, 1e-14);
  EXPECT_NEAR(m(1, 3), -s3, 1e-14);
  EXPECT_NEAR(m(1, 5), s1 + 3.61, 1e-14);
  EXPECT_NEAR(m(2, 3), s2, 1e-14);
  EXPECT_NEAR(m(2, 4), -s1 + 2.57, 1e-14);
  EXPECT_NEAR(m(1, 4), 0.0, 1e-15);
  EXPECT_NEAR(m(2, 5), 0.0, 1e-15);
  // angular block: parallel-axis sum plus I_A (I_r0 is invariant under the roll rotation)
  const Mat3 ang = p.I_s + p.I_r0 +
                   48 * (rs.squaredNorm() * Mat3::Identity() - rs * rs.transpose()) +
                   9 * (rr.squaredNorm() * Mat3::Identity() - rr * rr.transpose()) +
                   Mat3(p.I_A.asDiagonal());
  EXPECT_LT(max_diff(m.bottomRightCorner<3, 3>(), ang), 1e-13);
  EXPECT_NEAR(m(4, 4), 11.5 + 0.17 + 48 * (rs.x() * rs.x() + rs.z() * rs.z()) +
                           9 * (r_rx * r_rx + rr.z() * rr.z()) + 0.5, 1e-13);
  EXPECT_LT(max_diff(m.bottomLeftCorner<3, 3>(), m.topRightCorner<3, 3>().transpose()), 1e-16);
  EXPECT_LT(max_diff(m, m.transpose()), 1e-16);
}

TEST(Mass, GeneralizedMassPositiveDefinite) {
  const Params p;
  for (double r_rx : {0.3516, 0.4016, 0.4516}) {
    for (double gamma : {-kPi / 2, -0.5, 0.0, 0.5, kPi / 2}) {
      for (const Mat6& m : {generalized_mass(p, r_rx, gamma), rigid_mass(p, r_rx, gamma)}) {
        Eigen::SelfAdjointEigenSolver<Mat6> eig(m);
        EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
      }
    }
  }
  Eigen::SelfAdjointEigenSolver<Mat6> eig(added_mass(p));
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// dynamics

// glider at rest in a level attitude
State rest(double theta = 0.0) {
  State x;
  x.euler = Vec3(0.0, theta, 0.0);
  return x;
}

TEST(Dynamics, NeutralGliderStaysStill) {
  const Params p;
  const double r_rx = p.m_s * std::abs(p.r_s.x()) / p.m_r;
  EXPECT_NEAR(r_rx, 0.4016, 1e-12);
  const Inputs u{r_rx, 0.0, 0.0};
  double worst = 0.0;
  const State end = integrate(
      p, rest(), constant_inputs(r_rx, 0.0, 0.0), Vec3::Zero(), 0.0, 600.0, 0.05, Method::kRk4,
      [&](double, const State& x) {
        worst = std::max(worst, to_vector(derivative(p, x, u, Vec3::Zero())).cwiseAbs().maxCoeff());
      });
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(to_vector(end).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Dynamics, HeavyGliderAtRestStartsToSink) {
  // at rest the only unbalanced load is the net weight: M [V_dot; Omega_dot] = [m_b g k; 0]
  const Params p;
  const double r_rx = p.m_s * std::abs(p.r_s.x()) / p.m_r;
  const State d = derivative(p, rest(), Inputs{r_rx, 0.0, 0.27}, Vec3::Zero());
  Vec6 rhs;
  rhs << 0, 0, 0.27 * 9.81, 0, 0, 0;
  const Vec6 expected = generalized_mass(p, r_rx, 0.0).inverse() * rhs;
  EXPECT_LT(max_diff(d.V, expected.head<3>()), 1e-15);
  EXPECT_LT(max_diff(d.Omega, expected.tail<3>()), 1e-15);
  EXPECT_GT(d.V.z(), 0.0);
}

TEST(Dynamics, DerivativeSatisfiesMomentumBalance) {
  // independent restatement: M nu_dot + M_A [Omega x v_c; 0] == Kirchhoff right-hand side
  const Params p;
  State x;
  x.euler = Vec3(0.1, -0.5, 0.7);
  x.V = Vec3(0.6, 0.05, 0.1);
  x.Omega = Vec3(0.02, -0.03, 0.01);
  const Inputs u{0.43, 0.4, 0.2};
  const Vec3 vc_ned = current_ned(0.3, 0.4, 1.0);
  const State d = derivative(p, x, u, vc_ned);
  const Mat3 r = R_EB(x.euler);
  const Vec3 vc = r.transpose() * vc_ned, vr = x.V - vc, k = r.transpose() * Vec3::UnitZ();
  const Vec3 rr = movable_mass_position(p, u.r_rx, u.gamma);
  const double mv = p.m_s + p.m_r;
  const Vec3 first = p.m_s * p.r_s + p.m_r * rr;
  // rigid momenta written from their definitions, not from the mass matrix
  const Vec3 P_rb = mv * x.V + x.Omega.cross(first);
  const Mat3 i_o = p.I_s + movable_mass_inertia(p, u.gamma) +
                   p.m_s * (p.r_s.squaredNorm() * Mat3::Identity() - p.r_s * p.r_s.transpose()) +
                   p.m_r * (rr.squaredNorm() * Mat3::Identity() - rr * rr.transpose());
  const Vec3 Pi_rb = first.cross(x.V) + i_o * x.Omega;
  Mat3 c_a = Mat3::Zero();
  c_a(1, 2) = p.Z_qdot;
  c_a(2, 1) = p.N_vdot;
  const Vec3 P_a = p.M_A.cwiseProduct(vr) + c_a * x.Omega;
  const Vec3 Pi_a = c_a.transpose() * vr + p.I_A.cwiseProduct(x.Omega);
  HydroLoads h;
  flow_wrench(p, vr, x.Omega, u.rudder, &h.force, &h.moment);
  // momentum rates implied by the derivative
  const Vec3 vr_dot = d.V + x.Omega.cross(vc);
  const Vec3 P_dot = mv * d.V + d.Omega.cross(first) + p.M_A.cwiseProduct(vr_dot) +
                     c_a * d.Omega;
  const Vec3 Pi_dot = first.cross(d.V) + i_o * d.Omega + c_a.transpose() * vr_dot +
                      p.I_A.cwiseProduct(d.Omega);
  const Vec3 force = (P_rb + P_a).cross(x.Omega) + u.m_b * p.g * k + h.force;
  const Vec3 moment = (Pi_rb + Pi_a).cross(x.Omega) + P_rb.cross(x.V) + P_a.cross(vr) +
                      p.g * first.cross(k) + h.moment;
  EXPECT_LT(max_diff(P_dot, force), 1e-12);
  EXPECT_LT(max_diff(Pi_dot, moment), 1e-12);
  EXPECT_LT(max_diff(d.b, r * x.V), 1e-15);
  EXPECT_LT(max_diff(d.euler, euler_rates(x.euler, x.Omega)), 1e-15);
}

TEST(Dynamics, IntegrateLandsOnEndTimeAndCallsBack) {
  const Params p;
  std::vector<double> times;
  integrate(p, rest(), constant_inputs(0.42, 0.0, 0.1), Vec3::Zero(), 1.0, 1.25, 0.1,
            Method::kHeun, [&](double t, const State&) { times.push_back(t); });
  ASSERT_EQ(times.size(), 4u);
  EXPECT_DOUBLE_EQ(times[0], 1.0);
  EXPECT_DOUBLE_EQ(times[1], 1.1);
  EXPECT_DOUBLE_EQ(times[2], 1.2);
  EXPECT_EQ(times[3], 1.25);
}

// ---------------------------------------------------------------------------------------------
// steady glide

TEST(SteadyGlide, OracleSatisfiesForceBalance) {
  const Params p;
  const SteadyGlide s = steady_glide(p, -35 * kDeg, 0.27);
  EXPECT_GT(s.alpha, 0.0);
  EXPECT_LT(s.alpha, 5 * kDeg);
  EXPECT_NEAR(s.xi, -35 * kDeg - s.alpha, 1e-15);
  // the body-frame hydrodynamic force cancels the net weight exactly
  const Vec3 v = s.V * Vec3(std::cos(s.alpha), 0.0, std::sin(s.alpha));
  const Vec3 k = R_EB(Vec3(0, -35 * kDeg, 0)).transpose() * Vec3::UnitZ();
  const Vec3 net = hydro_force_moment(p, v, Vec3::Zero()).force + 0.27 * p.g * k;
  EXPECT_LT(net.cwiseAbs().maxCoeff(), 1e-11);
  // symmetric climb
  const SteadyGlide c = steady_glide(p, 35 * kDeg, -0.27);
  EXPECT_NEAR(c.alpha, -s.alpha, 1e-12);
  EXPECT_NEAR(c.V, s.V, 1e-12);
  // a heavy glider cannot climb at positive pitch
  EXPECT_THROW(steady_glide(p, 35 * kDeg, 0.27), std::invalid_argument);
  EXPECT_THROW(steady_glide(p, -35 * kDeg, 0.0), std::invalid_argument);
}

TEST(SteadyGlide, TrimMatchesParametersDocument) {
  // PARAMETERS.md section 2: 0.4406 m with the Munk moment, 0.4264 m without
  const Params p;
  const double with_munk = trim_mass_position(p, -35 * kDeg, 0.27, true);
  const double without = trim_mass_position(p, -35 * kDeg, 0.27, false);
  EXPECT_NEAR(with_munk, 0.4406, 1e-3);
  EXPECT_NEAR(without, 0.4264, 1e-3);
  // the Munk moment (M_A3 - M_A1) v1 v3 is about 1.03 N m here
  const SteadyGlide s = steady_glide(p, -35 * kDeg, 0.27);
  const double munk = 65.0 * s.V * s.V * std::cos(s.alpha) * std::sin(s.alpha);
  EXPECT_NEAR(munk, 1.03, 0.01);
  EXPECT_NEAR((with_munk - without) * p.m_r * p.g * std::cos(35 * kDeg), munk, 1e-12);
}

// integrate from rest at the target pitch with the trim mass position held, return the end
State settle(const Params& p, double theta, double m_b, const Vec3& vc_ned, double t_end,
             const State* start = nullptr) {
  const double r_rx = trim_mass_position(p, theta, m_b);
  const State x0 = start ? *start : rest(theta);
  return integrate(p, x0, constant_inputs(r_rx, 0.0, m_b), vc_ned, 0.0, t_end, 0.05,
                   Method::kRk4);
}

void expect_steady_glide(double theta, double m_b) {
  const Params p;
  const SteadyGlide s = steady_glide(p, theta, m_b);
  const State x = settle(p, theta, m_b, Vec3::Zero(), 2000.0);
  const FlowAngles f = flow_angles(x.V);
  EXPECT_NEAR(f.speed, s.V, 1e-3 * s.V);
  EXPECT_NEAR(f.alpha, s.alpha, 1e-3 * std::abs(s.alpha));
  EXPECT_NEAR(x.euler.y() - f.alpha, s.xi, 1e-3 * std::abs(s.xi));
  EXPECT_NEAR(x.euler.y(), theta, 0.05 * kDeg);
  // wings level, straight, no rotation
  EXPECT_NEAR(x.euler.x(), 0.0, 1e-12);
  EXPECT_NEAR(x.euler.z(), 0.0, 1e-12);
  EXPECT_LT(x.Omega.norm(), 1e-9);
  // the NED path angle is xi
  const Vec3 ground = R_EB(x.euler) * x.V;
  EXPECT_NEAR(std::atan2(-ground.z(), ground.x()), s.xi, 1e-3 * std::abs(s.xi));
}

TEST(SteadyGlide, DiveSettlesOnOracle) { expect_steady_glide(-35 * kDeg, 0.27); }

TEST(SteadyGlide, ClimbSettlesOnOracle) { expect_steady_glide(35 * kDeg, -0.27); }

// ---------------------------------------------------------------------------------------------
// integrators

// a banked, turning transient with time-varying inputs and a current
struct Transient {
  Params p;
  State x0;
  InputFn inputs;
  Vec3 vc = current_ned(0.12, 0.3, 0.8);
  double t_end = 20.0;

  Transient() {
    // the orders need smooth equations: the high-incidence blend is only C1 (its floor on the
    // rate damping and u |u| have kinks), so the K-form alone
    p.shape.hull_length = 0;
    x0.euler = Vec3(0.05, -0.3, 0.2);
    x0.V = Vec3(0.5, 0.02, 0.05);
    x0.Omega = Vec3(0.01, 0.02, -0.01);
    inputs = [](double t) {
      return Inputs{0.43 + 0.01 * std::sin(0.3 * t), 0.2 * std::sin(0.2 * t),
                    0.27 * std::cos(0.1 * t)};
    };
  }

  Vec12 run(Method method, double dt) const {
    return to_vector(integrate(p, x0, inputs, vc, 0.0, t_end, dt, method));
  }
};

TEST(Integrators, HeunAndRk4AgreeAtTenMilliseconds) {
  const Transient tr;
  const Vec12 heun = tr.run(Method::kHeun, 0.01), rk4 = tr.run(Method::kRk4, 0.01);
  // the transient really moves
  EXPECT_GT((rk4 - to_vector(tr.x0)).norm(), 1.0);
  EXPECT_LT((heun - rk4).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Integrators, ConvergenceOrders) {
  const Transient tr;
  const Vec12 exact = tr.run(Method::kRk4, 0.0025);
  const double h1 = (tr.run(Method::kHeun, 0.04) - exact).norm();
  const double h2 = (tr.run(Method::kHeun, 0.02) - exact).norm();
  const double r1 = (tr.run(Method::kRk4, 0.2) - exact).norm();
  const double r2 = (tr.run(Method::kRk4, 0.1) - exact).norm();
  const double heun_ratio = h1 / h2, rk4_ratio = r1 / r2;
  RecordProperty("heun_ratio", std::to_string(heun_ratio));
  RecordProperty("rk4_ratio", std::to_string(rk4_ratio));
  std::printf("Heun error %.3e -> %.3e, ratio %.3f; RK4 error %.3e -> %.3e, ratio %.3f\n", h1, h2,
              heun_ratio, r1, r2, rk4_ratio);
  EXPECT_NEAR(heun_ratio, 4.0, 0.4);
  EXPECT_NEAR(rk4_ratio, 16.0, 2.0);
}

// ---------------------------------------------------------------------------------------------
// ocean current

TEST(Current, HeadCurrentSteadyStateIsStillWaterPlusDrift) {
  const Params p;
  const double theta = -35 * kDeg, m_b = 0.27;
  // the paper's current (Table 5): 0.12 m/s from the north
  const Vec3 vc = current_ned(0.12, kPi, 0.0);
  const State still = settle(p, theta, m_b, Vec3::Zero(), 2000.0);
  const State drift = settle(p, theta, m_b, vc, 2000.0);
  const Vec3 vr = relative_velocity(drift, vc);
  EXPECT_LT(max_diff(vr, still.V), 1e-6);
  EXPECT_NEAR(flow_angles(vr).alpha, flow_angles(still.V).alpha, 1e-6);
  EXPECT_LT(max_diff(drift.Omega, still.Omega), 1e-6);
  EXPECT_LT(max_diff(drift.euler, still.euler), 1e-6);
  const Vec3 ground_still = R_EB(still.euler) * still.V;
  const Vec3 ground_drift = R_EB(drift.euler) * drift.V;
  EXPECT_LT(max_diff(ground_drift - ground_still, vc), 1e-6);
}

TEST(Current, ObliqueCurrentIsAGalileanShift) {
  // starting at rest relative to the water, the whole water-relative trajectory is unchanged
  const Params p;
  const double theta = -35 * kDeg, m_b = 0.27;
  const Vec3 vc = current_ned(0.2, 0.3, 1.1);
  State start = rest(theta);
  start.V = R_EB(start.euler).transpose() * vc;
  const State still = settle(p, theta, m_b, Vec3::Zero(), 300.0);
  const State drift = settle(p, theta, m_b, vc, 300.0, &start);
  EXPECT_LT(max_diff(relative_velocity(drift, vc), still.V), 1e-6);
  EXPECT_LT(max_diff(drift.Omega, still.Omega), 1e-6);
  EXPECT_LT(max_diff(drift.euler, still.euler), 1e-6);
  EXPECT_LT(max_diff(drift.b - still.b, 300.0 * vc), 1e-5);
  EXPECT_LT(max_diff(R_EB(drift.euler) * drift.V - R_EB(still.euler) * still.V, vc), 1e-6);
  // and at steady state it is the still-water glide shifted by the current
  const State still_end = settle(p, theta, m_b, Vec3::Zero(), 2000.0);
  const State drift_end = settle(p, theta, m_b, vc, 2000.0, &start);
  EXPECT_LT(max_diff(relative_velocity(drift_end, vc), still_end.V), 1e-6);
  EXPECT_LT(max_diff(drift_end.euler, still_end.euler), 1e-6);
  EXPECT_LT(max_diff(R_EB(drift_end.euler) * drift_end.V - R_EB(still_end.euler) * still_end.V,
                     vc), 1e-6);
}

TEST(Current, StartingAtGroundRestInACrossCurrentDiffers) {
  // the same current felt as a sudden sideslip does change the motion (the test above can fail)
  const Params p;
  const Vec3 vc = current_ned(0.2, 0.0, kPi / 2);
  const State still = settle(p, -35 * kDeg, 0.27, Vec3::Zero(), 100.0);
  const State drift = settle(p, -35 * kDeg, 0.27, vc, 100.0);
  EXPECT_GT(max_diff(drift.euler, still.euler), 1e-3);
}

}  // namespace
}  // namespace glider::reference
