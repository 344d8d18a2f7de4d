// Everything the water does to a submerged hull apart from buoyancy, in the body frame FRD
// about the CB: the flow's force (the Zhang K-form at small incidence, blended into the
// cross-flow law beyond it, plus the rudder) and the residual added-mass terms.
#ifndef GLIDER_PHYSICS_HULL_WRENCH_H_
#define GLIDER_PHYSICS_HULL_WRENCH_H_

#include "plugin/physics/added_mass.h"
#include "plugin/physics/cross_flow.h"
#include "plugin/physics/rudder.h"
#include "plugin/physics/seaglider_forces.h"
#include "plugin/physics/zhang_forces.h"

namespace glider::physics {

// the hull's motion, all in body axes FRD at the CB
struct HullMotion {
  Vec3 V = Vec3::Zero();          // velocity over ground, m/s
  Vec3 Omega = Vec3::Zero();      // angular velocity, rad/s
  Vec3 v_c = Vec3::Zero();        // water (current) velocity, m/s
  Vec3 a_c = Vec3::Zero();        // the water's acceleration (a changing current), m/s^2
  Vec3 a = Vec3::Zero();          // inertial acceleration of the CB (previous step), m/s^2
  Vec3 Omega_dot = Vec3::Zero();  // angular acceleration (previous step), rad/s^2
  double density = 1025;          // of the water around the hull, kg/m^3
  double rudder = 0;              // rudder deflection, rad (> 0 turns to starboard)
};

// which law gives lift and drag
enum class LiftDragLaw {
  kZhang,     // (K_D0 + K_D a^2) V^2 and (K_L0 + K_alpha a) V^2, paper eq. 7
  kSeaglider  // the Seaglider's hd_a, hd_b, hd_c law
};

// a hull's hydrodynamic model
struct HullModel {
  ZhangCoefficients zhang;           // eq. 7 coefficients (side force and moments always)
  LiftDragLaw lift_drag = LiftDragLaw::kZhang;
  SeagliderCoefficients seaglider;   // with LiftDragLaw::kSeaglider
  CrossFlowBody cross_flow;          // beyond the K-form's incidences (empty: K-form only)
  bool has_rudder = false;
  Rudder rudder;                     // the fin's lift increment when deflected
  Mat6 M_residual = Mat6::Zero();    // share of M_A that MuJoCo does not carry as inertia
};

// the flow's force and moment alone (no added mass)
struct FlowResult {
  Wrench body;             // FRD, about the CB
  FlowAngles flow;         // speed through water, alpha, beta
  double zhang_share = 1;  // the K-form's share of it (1 inside the fitted incidences)
};
FlowResult FlowWrench(const HullModel& model, const HullMotion& motion);

// the residual added mass's wrench: -M_res nu_r_dot and its velocity terms
Wrench ResidualAddedMassWrench(const Mat6& M_residual, const HullMotion& motion);

// the result of one evaluation
struct HullWrench {
  Wrench body;       // total force and moment (FRD, about the CB)
  FlowAngles flow;   // speed through water, alpha, beta
};

// hydrodynamic and residual added-mass wrench for the given motion
HullWrench ComputeHullWrench(const HullModel& model, const HullMotion& motion);

}  // namespace glider::physics

#endif  // GLIDER_PHYSICS_HULL_WRENCH_H_
