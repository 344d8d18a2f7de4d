#include "reference/high_incidence.h"

#include <cmath>
#include <vector>

#include "reference/zhang_reference.h"

namespace glider::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCdHull = 1.2 * 0.65;  // Hoerner's cylinder times Allen & Perkins' eta
constexpr double kCdPlate = 1.2;        // Hoerner's flat plate

struct Element {
  Vec3 at;
  Vec3 n;        // plate normal, or the strip's axis
  double cda;    // C_D times area, m^2
  bool strip;
  bool fin;
};

std::vector<Element> elements(const Shape& s) {
  std::vector<Element> e;
  const double dx = s.hull_length / 8;
  for (int i = 0; i < 8; ++i) {
    e.push_back({Vec3(-s.hull_length / 2 + dx * (i + 0.5), 0, 0), Vec3(1, 0, 0),
                 kCdHull * 2 * s.hull_radius * dx, true, false});
  }
  if (s.wing_area > 0) {
    const double dy = s.wing_span / 8;  // four strips on each half span
    for (int i = 0; i < 4; ++i) {
      for (double side : {1.0, -1.0}) {
        e.push_back({s.wing_position + Vec3(0, side * dy * (i + 0.5), 0), Vec3(0, 0, 1),
                     kCdPlate * s.wing_area / 8, false, false});
      }
    }
  }
  if (s.fin_area > 0) {
    e.push_back({s.fin_position, Vec3(0, 1, 0), kCdPlate * s.fin_area, false, true});
  }
  return e;
}

// viscous cross-flow: each element's quadratic drag on the water crossing it
void viscous(const Params& p, const Vec3& V_r, const Vec3& Omega, double delta, Vec3* f,
             Vec3* m) {
  f->setZero();
  m->setZero();
  for (const Element& e : elements(p.shape)) {
    const Vec3 v = V_r + Omega.cross(e.at);
    Vec3 c;
    if (e.strip) {
      c = v - e.n * e.n.dot(v);
    } else {
      const Vec3 n = e.fin ? Vec3(std::sin(delta), std::cos(delta), 0) : e.n;
      c = n * n.dot(v);
    }
    const Vec3 df = -0.5 * p.rho * e.cda * c.norm() * c;
    *f += df;
    *m += e.at.cross(df);
  }
}

}  // namespace

void flow_wrench(const Params& p, const Vec3& V_r, const Vec3& Omega, double delta, Vec3* force,
                 Vec3* moment) {
  const HydroLoads k = hydro_force_moment(p, V_r, Omega);
  const double V = V_r.norm();
  // the fin's linear lift increment, as in eq. 7's form: -1/2 rho A C_La delta V^2 to port
  const Vec3 fin(0, -0.5 * p.rho * p.rudder_area * p.rudder_lift_slope * delta * V * V, 0);
  Vec3 fz = k.force + fin, mz = k.moment + p.rudder_position.cross(fin);
  if (p.shape.hull_length > 0 && p.shape.sideslip_drag) {
    Vec3 fs, ms;
    viscous(p, Vec3(0, V_r.y(), 0), Vec3::Zero(), 0, &fs, &ms);
    fz += fs;
    mz += ms;
  }
  if (p.shape.hull_length <= 0) {
    *force = fz;
    *moment = mz;
    return;
  }
  const double theta = std::atan2(std::hypot(V_r.y(), V_r.z()), V_r.x()) * 180 / kPi;
  double share = 1;
  if (theta >= p.shape.full_deg) {
    share = 0;
  } else if (theta > p.shape.fit_deg) {
    share = 0.5 + 0.5 * std::cos(kPi * (theta - p.shape.fit_deg) /
                                 (p.shape.full_deg - p.shape.fit_deg));
  }
  // the potential part in the flow frame: the K-form with sin-cos angles (alpha = atan2(w, u),
  // beta = asin(v / V), so cos(beta) >= 0), turned into the body frame like eq. 9
  const FlowAngles fa = flow_angles(V_r);
  const double sa = std::sin(fa.alpha), ca = std::cos(fa.alpha);
  const double sb = std::sin(fa.beta), cb = std::cos(fa.beta);
  const double v2 = V * V;
  const Mat3 r = R_BC(fa.alpha, fa.beta);
  Vec3 fv, mv;
  viscous(p, V_r, Omega, delta, &fv, &mv);
  const Vec3 fh = r * Vec3(0, p.K_beta * sb * cb * v2,
                           -(p.K_L0 * ca * std::fabs(ca) + p.K_alpha * sa * ca) * v2) +
                  Vec3(-p.K_D0 * V_r.x() * std::fabs(V_r.x()), 0, 0) + fv;
  // the rate damping about the body axes, whatever the flow's direction
  const Vec3 mh = r * Vec3(p.K_MR * sb * cb * v2, (p.K_M0 * ca * std::fabs(ca) + p.K_M * sa * ca) * v2,
                           p.K_MY * sb * cb * v2) +
                  v2 * Vec3(p.K_p * Omega.x(), p.K_q * Omega.y(), p.K_r * Omega.z()) + mv;
  *force = share * fz + (1 - share) * fh;
  *moment = share * mz + (1 - share) * mh;

  // the rate damping floor: the still-water cross-flow moment where it beats the K-form's own
  Vec3 f0, m0;
  viscous(p, Vec3::Zero(), Omega, 0, &f0, &m0);
  Params rates_only = p;
  rates_only.K_D0 = rates_only.K_D = rates_only.K_beta = rates_only.K_L0 = 0;
  rates_only.K_alpha = rates_only.K_MR = rates_only.K_M0 = rates_only.K_M = 0;
  rates_only.K_MY = 0;
  const Vec3 mk = share * hydro_force_moment(rates_only, V_r, Omega).moment;
  for (int i = 0; i < 3; ++i) {
    if (m0[i] * Omega[i] < 0 && std::fabs(m0[i]) > std::fabs(mk[i])) {
      (*moment)[i] += m0[i] - (mk[i] * Omega[i] < 0 ? mk[i] : 0.0);
    }
  }
}

}  // namespace glider::reference
