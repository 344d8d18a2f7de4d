#include "reference/steady_glide.h"

#include <cmath>
#include <stdexcept>

namespace glider::reference {

namespace {

constexpr double kPi = 3.14159265358979323846;

// residual of the steady-glide condition D cos(xi) + L sin(xi) = 0, divided by V^2
double glide_residual(const Params& p, double theta, double a) {
  return (p.K_D0 + p.K_D * a * a) * std::cos(theta - a) +
         (p.K_L0 + p.K_alpha * a) * std::sin(theta - a);
}

// bisection of the residual on [lo, hi], which must bracket a sign change
double bisect(const Params& p, double theta, double lo, double hi) {
  double f_lo = glide_residual(p, theta, lo);
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double f_mid = glide_residual(p, theta, mid);
    if (f_mid == 0.0) return mid;
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// root of the residual closest to zero: scan outwards from 0 in both directions
double small_root(const Params& p, double theta) {
  if (glide_residual(p, theta, 0.0) == 0.0) return 0.0;
  const double h = 1e-3;
  const int n = static_cast<int>(0.5 * kPi / h);
  for (int k = 0; k < n; ++k) {
    const double a0 = k * h, a1 = (k + 1) * h;
    const double fp0 = glide_residual(p, theta, a0), fp1 = glide_residual(p, theta, a1);
    const double fn0 = glide_residual(p, theta, -a0), fn1 = glide_residual(p, theta, -a1);
    const bool pos = (fp0 < 0.0) != (fp1 < 0.0) || fp1 == 0.0;
    const bool neg = (fn0 < 0.0) != (fn1 < 0.0) || fn1 == 0.0;
    if (pos && neg) {
      // two roots in the same shell: keep the smaller one
      const double rp = bisect(p, theta, a0, a1), rn = bisect(p, theta, -a1, -a0);
      return std::abs(rp) <= std::abs(rn) ? rp : rn;
    }
    if (pos) return bisect(p, theta, a0, a1);
    if (neg) return bisect(p, theta, -a1, -a0);
  }
  throw std::runtime_error("steady_glide: no angle of attack with |alpha| < pi/2");
}

}  // namespace

SteadyGlide steady_glide(const Params& p, double theta, double m_b) {
  if (m_b == 0.0) throw std::invalid_argument("steady_glide: m_b == 0 has no steady glide");
  SteadyGlide s;
  s.alpha = small_root(p, theta);
  s.xi = theta - s.alpha;
  const double c_d = p.K_D0 + p.K_D * s.alpha * s.alpha;
  const double c_l = p.K_L0 + p.K_alpha * s.alpha;
  // drag = -m_b g sin(xi) must be positive
  if (!(-m_b * std::sin(s.xi) > 0.0)) {
    throw std::invalid_argument("steady_glide: sign of m_b inconsistent with the glide path");
  }
  s.V = std::sqrt(std::abs(m_b) * p.g / std::hypot(c_d, c_l));
  return s;
}

double trim_mass_position(const Params& p, double theta, double m_b, bool include_munk) {
  return trim_mass_position(p, theta, steady_glide(p, theta, m_b), include_munk);
}

double trim_mass_position(const Params& p, double theta, const SteadyGlide& s,
                          bool include_munk) {
  const Vec3 V = s.V * Vec3(std::cos(s.alpha), 0.0, std::sin(s.alpha));
  const Vec3 k_body = R_EB(Vec3(0.0, theta, 0.0)).transpose() * Vec3::UnitZ();

  // pitch moment of everything except the r_rx part of the movable mass
  const Vec3 first_moment0 = p.m_s * p.r_s + p.m_r * movable_mass_position(p, 0.0, 0.0);
  double moment = (p.g * first_moment0).cross(k_body).y();
  if (include_munk) {
    Vec6 nu;
    nu << V, Vec3::Zero();
    const Vec3 P_a = (added_mass(p) * nu).head<3>();
    moment += P_a.cross(V).y();
  }
  moment += hydro_force_moment(p, V, Vec3::Zero()).moment.y();

  // the r_rx part: g m_r (r_rx e_x x k_body)_y = -g m_r cos(theta) r_rx
  const double per_metre = -p.g * p.m_r * k_body.z();
  if (per_metre == 0.0) throw std::invalid_argument("trim_mass_position: theta = +-pi/2");
  return -moment / per_metre;
}

SteadyGlide seaglider_steady_glide(double hd_a, double hd_b, double hd_c, double length,
                                   double rho, double g, double theta, double m_b) {
  // solve the dive (heavy, nose down) and mirror it for a climb
  const double w = std::fabs(m_b) * g, pitch = -std::fabs(theta), l2 = length * length;
  // for alpha > 0: the lift balance fixes q, what is left of the drag balance must vanish
  auto q_of = [&](double a) { return w * std::cos(pitch - a) / (hd_a * a * 180 / M_PI * l2); };
  auto residual = [&](double a) {
    const double ad = a * 180 / M_PI, q = q_of(a);
    return (hd_b * std::pow(q, 0.75) + hd_c * ad * ad * q) * l2 + w * std::sin(pitch - a);
  };
  double lo = 1e-9, hi = std::fabs(theta) - 1e-9;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(lo) * residual(mid) <= 0 ? hi : lo) = mid;
  }
  const double a = 0.5 * (lo + hi);
  SteadyGlide out;
  const double sign = m_b > 0 ? 1 : -1;
  out.alpha = sign * a;
  out.V = std::sqrt(2 * q_of(a) / rho);
  out.xi = sign * (pitch - a);
  return out;
}

}  // namespace glider::reference
