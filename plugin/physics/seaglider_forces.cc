#include "plugin/physics/seaglider_forces.h"

#include <cmath>

namespace glider::physics {

void SeagliderLiftDrag(const SeagliderCoefficients& c, double rho, const FlowAngles& flow,
                       double* lift, double* drag) {
  const double q = 0.5 * rho * flow.speed * flow.speed;
  const double alpha_deg = flow.alpha * 180.0 / M_PI;
  const double l2 = c.length * c.length;
  *lift = c.hd_a * q * alpha_deg * l2;
  *drag = (c.hd_b * std::pow(q, 0.75) + c.hd_c * alpha_deg * alpha_deg * q) * l2;
}

void SeagliderKForm(const SeagliderCoefficients& c, double rho, double speed, double* K_D0,
                    double* K_alpha) {
  double lift, drag;
  SeagliderLiftDrag(c, rho, MakeFlowAngles(speed, 0, 0), &lift, &drag);
  *K_D0 = drag / (speed * speed);
  // L = hd_a q alpha_deg l^2 = (hd_a rho l^2 / 2) (180 / pi) alpha V^2
  *K_alpha = c.hd_a * 0.5 * rho * c.length * c.length * 180 / M_PI;
}

}  // namespace glider::physics
