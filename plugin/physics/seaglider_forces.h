// The Seaglider's lift and drag law (UW APL basestation flight model, PARAMETERS.md section 4):
//   L = hd_a q alpha l^2,  D = (hd_b q^(3/4) + hd_c alpha^2 q) l^2,  q = rho V^2 / 2,
// with alpha in degrees and l the hull length. Side force and moments stay the K-form's.
#ifndef GLIDER_PHYSICS_SEAGLIDER_FORCES_H_
#define GLIDER_PHYSICS_SEAGLIDER_FORCES_H_

#include "plugin/physics/flow.h"

namespace glider::physics {

// the law's coefficients, in its own units
struct SeagliderCoefficients {
  double hd_a = 0;    // lift, 1/deg
  double hd_b = 0;    // drag at zero incidence, Pa^(1/4)
  double hd_c = 0;    // induced drag, 1/deg^2
  double length = 0;  // hull length l, m
};

// lift and drag (N, >= 0 for positive alpha) in water of density rho
void SeagliderLiftDrag(const SeagliderCoefficients& c, double rho, const FlowAngles& flow,
                       double* lift, double* drag);

// the law in K-form, for what takes its slopes (the high-incidence law): K_alpha from hd_a, and
// K_D0 the drag at zero incidence, which is not quadratic in speed, matched at `speed` (m/s)
void SeagliderKForm(const SeagliderCoefficients& c, double rho, double speed, double* K_D0,
                    double* K_alpha);

}  // namespace glider::physics

#endif  // GLIDER_PHYSICS_SEAGLIDER_FORCES_H_
