// The reference's own statement of the high-incidence extension (models/README.md, "High
// incidence"): the K-form up to fit_deg of incidence, the sin-cos potential law with viscous
// cross-flow on hull strips, wing strips and the fin beyond full_deg, a cosine blend between,
// and a floor under the rate damping where the K-form's fades at low speed. Written apart from
// the plugin's code so that the MuJoCo model is checked against a second statement of it.
#ifndef GLIDER_REFERENCE_HIGH_INCIDENCE_H_
#define GLIDER_REFERENCE_HIGH_INCIDENCE_H_

#include <Eigen/Dense>

namespace glider::reference {

struct Params;

// the glider's shape for the cross-flow law; hull_length 0 turns the extension off
struct Shape {
  double hull_length = 0, hull_radius = 0;  // m, centred on the CB
  double wing_area = 0, wing_span = 0;      // both wings, m^2; tip to tip, m
  Eigen::Vector3d wing_position = Eigen::Vector3d::Zero();  // FRD, m
  double fin_area = 0;                      // the rudder fin, m^2
  Eigen::Vector3d fin_position = Eigen::Vector3d::Zero();   // FRD, m
  double fit_deg = 15, full_deg = 30;       // blend limits, deg
  bool sideslip_drag = false;               // cross-flow drag of the sideslip at all angles
};

// total flow wrench (hydrodynamic force and moment, FRD about the CB, with the rudder) for
// relative velocity V_r, rates Omega and rudder angle delta
void flow_wrench(const Params& p, const Eigen::Vector3d& V_r, const Eigen::Vector3d& Omega,
                 double delta, Eigen::Vector3d* force, Eigen::Vector3d* moment);

}  // namespace glider::reference

#endif  // GLIDER_REFERENCE_HIGH_INCIDENCE_H_
