// Steady wings-level glide of the Zhang 2013 model (PARAMETERS.md section 7): an analytic
// oracle for the integrated reference model and for the MuJoCo model.
#ifndef GLIDER_REFERENCE_STEADY_GLIDE_H_
#define GLIDER_REFERENCE_STEADY_GLIDE_H_

#include "reference/zhang_reference.h"

namespace glider::reference {

// steady wings-level glide at a given pitch
struct SteadyGlide {
  double alpha = 0.0;  // angle of attack, rad
  double V = 0.0;  // speed through the water, m/s
  double xi = 0.0;  // glide-path angle theta - alpha, rad (negative when descending)
};

// steady glide at pitch theta with net buoyancy m_b: alpha is the root of smallest magnitude
// of (K_D0 + K_D a^2) cos(theta - a) + (K_L0 + K_alpha a) sin(theta - a) = 0 (to 1e-12 rad),
// V^2 = |m_b| g / sqrt(C_D^2 + C_L^2). Throws std::invalid_argument if m_b == 0 or if the
// root needs negative drag (a heavy glider cannot climb, a light one cannot dive), and
// std::runtime_error if no root exists with |alpha| < pi/2.
SteadyGlide steady_glide(const Params& p, double theta, double m_b);

// movable-mass position r_rx (gamma = 0) that zeroes the pitch moment of the steady glide
// at pitch theta with net buoyancy m_b (Omega = 0, V = V [cos a, 0, sin a], no current):
// gravity moment of m_s r_s + m_r r_r, the Munk moment P_A x V (left out when include_munk is
// false) and the hydrodynamic pitch moment (K_M0 + K_M alpha) V^2.
// the Seaglider basestation law's steady wings-level glide (PARAMETERS.md section 4):
// L = hd_a q alpha_deg l^2, D = (hd_b q^(3/4) + hd_c alpha_deg^2 q) l^2, q = rho V^2 / 2, with
// D = -m_b g sin(xi) and L = m_b g cos(xi); solved for alpha by bisection
SteadyGlide seaglider_steady_glide(double hd_a, double hd_b, double hd_c, double length,
                                   double rho, double g, double theta, double m_b);

double trim_mass_position(const Params& p, double theta, double m_b, bool include_munk = true);
// the same for a steady glide solved by another law (the Seaglider's): only its V and alpha
// enter, the moments are the K-form's
double trim_mass_position(const Params& p, double theta, const SteadyGlide& s,
                          bool include_munk = true);

}  // namespace glider::reference

#endif  // GLIDER_REFERENCE_STEADY_GLIDE_H_
