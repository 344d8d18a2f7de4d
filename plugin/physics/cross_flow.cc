#include "plugin/physics/cross_flow.h"

#include <cmath>

#include "plugin/physics/flow.h"

namespace glider::physics {

CrossFlowBody MakeCrossFlowBody(const CrossFlowGeometry& g, const ZhangCoefficients& k,
                                double fit_incidence_rad, double full_incidence_rad) {
  CrossFlowBody b;
  b.potential = k;
  const double half_length = 0.5 * g.hull_length;
  b.fit_incidence = fit_incidence_rad;
  b.full_incidence = full_incidence_rad;
  constexpr int kHullStrips = 8, kWingStrips = 4;
  const double dx = g.hull_length / kHullStrips;
  for (int i = 0; i < kHullStrips; ++i) {
    CrossFlowPanel p;
    p.position = Vec3(-half_length + (i + 0.5) * dx, 0, 0);
    p.normal = Vec3::UnitX();
    p.drag_area = kHullCrossFlowCd * 2 * g.hull_radius * dx;
    p.strip = true;
    b.panels.push_back(p);
  }
  if (g.wing_area > 0) {
    // strips across the span, so that rolling meets the damping of the whole span
    const double dy = 0.5 * g.wing_span / kWingStrips;
    for (int side : {-1, 1}) {
      for (int i = 0; i < kWingStrips; ++i) {
        CrossFlowPanel p;
        p.position = g.wing_position + Vec3(0, side * (i + 0.5) * dy, 0);
        p.normal = Vec3::UnitZ();
        p.drag_area = kPlateNormalCd * g.wing_area / (2 * kWingStrips);
        b.panels.push_back(p);
      }
    }
  }
  if (g.fin_area > 0) {
    CrossFlowPanel p;
    p.position = g.fin_position;
    p.normal = Vec3::UnitY();
    p.drag_area = kPlateNormalCd * g.fin_area;
    p.rudder = true;
    b.panels.push_back(p);
  }
  return b;
}

double Incidence(const Vec3& V_r) { return std::atan2(std::hypot(V_r.y(), V_r.z()), V_r.x()); }

double ZhangShare(const CrossFlowBody& b, double incidence) {
  if (b.empty() || incidence <= b.fit_incidence) return 1;
  if (incidence >= b.full_incidence) return 0;
  const double s = (incidence - b.fit_incidence) / (b.full_incidence - b.fit_incidence);
  return 0.5 * (1 + std::cos(M_PI * s));
}

Wrench ViscousCrossFlowWrench(const CrossFlowBody& b, const Vec3& V_r, const Vec3& Omega,
                              double rho, double delta) {
  Wrench w;
  for (const CrossFlowPanel& p : b.panels) {
    // the water's velocity past the panel, and its part across the panel
    const Vec3 v = V_r + Omega.cross(p.position);
    Vec3 across;
    if (p.strip) {
      across = v - v.dot(p.normal) * p.normal;
    } else {
      // a deflected fin's trailing edge goes to port for delta > 0
      const Vec3 n = p.rudder ? Vec3(std::sin(delta), std::cos(delta), 0) : p.normal;
      across = v.dot(n) * n;
    }
    const Vec3 f = -0.5 * rho * p.drag_area * across.norm() * across;
    w.force += f;
    w.moment += p.position.cross(f);
  }
  return w;
}

Wrench HighIncidenceWrench(const CrossFlowBody& b, const Vec3& V_r, const Vec3& Omega,
                           double rho, double delta) {
  const ZhangCoefficients& k = b.potential;
  const FlowAngles f = FlowAnglesOf(V_r);
  const double V2 = f.speed * f.speed;
  // the K-form's angles as sin(a) cos(a) and sin(b) cos(b), its constant terms as cos(a)|cos(a)|
  // (fading broadside, reversed for a flow from astern); side force and lift stay across the
  // flow, so they do no work however the hull moves
  const double a = f.sin_alpha * f.cos_alpha, b_ = f.sin_beta * f.cos_beta;
  const double a0 = f.cos_alpha * std::fabs(f.cos_alpha);
  const Vec3 force_flow(0, k.K_beta * b_ * V2, -(k.K_L0 * a0 + k.K_alpha * a) * V2);
  const Vec3 moment_flow(k.K_MR * b_ * V2, (k.K_M0 * a0 + k.K_M * a) * V2, k.K_MY * b_ * V2);
  const Mat3 R_BC = RotationBC(f);
  Wrench out{R_BC * force_flow, R_BC * moment_flow};
  // the rate damping about the body's own axes: turned with the flow it would feed a roll or
  // yaw in a flow from astern (the flow frame's x axis is then the body's -x)
  out.moment += V2 * Vec3(k.K_p * Omega.x(), k.K_q * Omega.y(), k.K_r * Omega.z());
  // skin friction along the hull: against the axial flow
  out.force.x() -= k.K_D0 * V_r.x() * std::fabs(V_r.x());
  out += ViscousCrossFlowWrench(b, V_r, Omega, rho, delta);
  return out;
}

Vec3 RotationDampingFloor(const CrossFlowBody& b, const Vec3& Omega, double rho,
                          const Vec3& k_damping) {
  if (b.empty()) return Vec3::Zero();
  const Vec3 still = ViscousCrossFlowWrench(b, Vec3::Zero(), Omega, rho, 0).moment;
  Vec3 floor = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    // both oppose the rate: add what the cross-flow has beyond the K-form
    if (still[i] * Omega[i] < 0 && std::fabs(still[i]) > std::fabs(k_damping[i])) {
      floor[i] = still[i] - (k_damping[i] * Omega[i] < 0 ? k_damping[i] : 0.0);
    }
  }
  return floor;
}

}  // namespace glider::physics
