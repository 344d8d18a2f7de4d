// The water's force beyond the small angles the Zhang K-form was fitted for, in the form of
// Allen & Perkins (1951) and Jorgensen (1977) for bodies at high incidence: a potential part
// that grows as sin(a) cos(a) (the K-form's lift, side force and moments with a written as
// sin(a) cos(a), b as sin(b) cos(b), so it saturates at 45 deg and vanishes broadside), a viscous cross-flow
// part on the hull, wings and fin (drag coefficients from Hoerner 1965) and axial skin
// friction. It is blended with the K-form by the incidence of the flow (models/README.md,
// "High incidence").
#ifndef GLIDER_PHYSICS_CROSS_FLOW_H_
#define GLIDER_PHYSICS_CROSS_FLOW_H_

#include <vector>

#include "plugin/physics/zhang_forces.h"

namespace glider::physics {

// one element that feels the flow across it
struct CrossFlowPanel {
  Vec3 position = Vec3::Zero();  // centre, body frame FRD about the CB, m
  Vec3 normal = Vec3::UnitZ();   // a plate's unit normal; a hull strip's axis (FRD x)
  double drag_area = 0;          // drag coefficient times projected area, m^2
  bool strip = false;            // true: a cylinder strip, drag on all flow across its axis
  bool rudder = false;           // true: the fin, its normal turned by the rudder angle
};

// geometry of a glider for the cross-flow law (all optional but the hull)
struct CrossFlowGeometry {
  double hull_length = 0, hull_radius = 0;  // m; the hull is centred on the CB
  double wing_area = 0, wing_span = 0;      // planform of both wings, m^2; tip to tip, m
  Vec3 wing_position = Vec3::Zero();        // their centre of pressure, FRD, m
  double fin_area = 0;                      // m^2
  Vec3 fin_position = Vec3::Zero();         // FRD, m
};

// the cross-flow body: panels, axial friction and the incidences where the law takes over
struct CrossFlowBody {
  ZhangCoefficients potential;  // the K-form whose slopes the potential part carries
  std::vector<CrossFlowPanel> panels;
  bool sideslip_drag = false;  // the K-form's own sideslip has the cross-flow drag too
  double fit_incidence = 0;    // rad: up to here the K-form alone
  double full_incidence = 0;   // rad: from here the cross-flow law alone
  bool empty() const { return panels.empty(); }
};

// Hoerner (1965): a circular cylinder across the flow, subcritical, C_D 1.2, times Allen &
// Perkins' finite-length factor 0.65 for a hull of length/diameter about 7
constexpr double kHullCrossFlowCd = 0.78;
// Hoerner (1965): a flat plate of aspect ratio 2 to 10 normal to the flow
constexpr double kPlateNormalCd = 1.2;

// panels from the geometry: 8 hull strips, 4 strips per wing, the fin
// (K_D0 of `k` is the axial friction; its K_alpha the lift slope of the potential part)
CrossFlowBody MakeCrossFlowBody(const CrossFlowGeometry& g, const ZhangCoefficients& k,
                                double fit_incidence_rad, double full_incidence_rad);

// the flow's incidence on the body, 0..pi rad: the angle between the hull axis and the
// relative flow (0 at rest)
double Incidence(const Vec3& V_r);

// the K-form's share, 1 up to fit_incidence and 0 from full_incidence, smooth in between
double ZhangShare(const CrossFlowBody& b, double incidence);

// the high-incidence law's wrench (FRD about the CB) for relative velocity V_r and rates Omega in
// water of density rho, with the rudder at delta (rad, > 0 turns to starboard)
Wrench HighIncidenceWrench(const CrossFlowBody& b, const Vec3& V_r, const Vec3& Omega,
                           double rho, double delta);

// its viscous part alone: the panels' drag on the flow across them (always dissipative)
Wrench ViscousCrossFlowWrench(const CrossFlowBody& b, const Vec3& V_r, const Vec3& Omega,
                              double rho, double delta);

// the damping a rotation meets where the K-form's (which fades with the speed squared) is
// weaker than the cross-flow's: per axis, the cross-flow law's moment on the hull turning in
// still water less the K-form's own damping moment k_damping (FRD), never of the other sign
Vec3 RotationDampingFloor(const CrossFlowBody& b, const Vec3& Omega, double rho,
                          const Vec3& k_damping);

}  // namespace glider::physics

#endif  // GLIDER_PHYSICS_CROSS_FLOW_H_
