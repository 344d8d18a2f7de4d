#include "plugin/physics/hull_wrench.h"

namespace glider::physics {
namespace {

// the K-form (or the Seaglider law) with the rudder's linear lift
Wrench FittedWrench(const HullModel& model, const FlowAngles& flow, const HullMotion& m) {
  Wrench w = ZhangFlowFrame(model.zhang, flow, m.Omega);
  if (model.lift_drag == LiftDragLaw::kSeaglider) {
    double lift, drag;
    SeagliderLiftDrag(model.seaglider, m.density, flow, &lift, &drag);
    w.force.x() = -drag;
    w.force.z() = -lift;
  }
  const Mat3 R_BC = RotationBC(flow);
  Wrench body{R_BC * w.force, R_BC * w.moment};
  if (model.has_rudder) body += RudderWrench(model.rudder, m.rudder, m.density, flow.speed);
  return body;
}

}  // namespace

FlowResult FlowWrench(const HullModel& model, const HullMotion& m) {
  FlowResult out;
  const Vec3 V_r = m.V - m.v_c;
  out.flow = FlowAnglesOf(V_r);
  out.zhang_share = ZhangShare(model.cross_flow, Incidence(V_r));
  if (out.zhang_share > 0) {
    out.body = FittedWrench(model, out.flow, m);
    // a K-form without drag in sideslip (a linear lateral build-up): a sideslip's own
    // cross-flow drag, second order in beta, so nothing changes at beta = 0
    if (model.cross_flow.sideslip_drag && V_r.y() != 0) {
      out.body += ViscousCrossFlowWrench(model.cross_flow, Vec3(0, V_r.y(), 0), Vec3::Zero(),
                                         m.density, 0);
    }
    out.body.force *= out.zhang_share;
    out.body.moment *= out.zhang_share;
  }
  if (out.zhang_share < 1) {
    const Wrench c = HighIncidenceWrench(model.cross_flow, V_r, m.Omega, m.density, m.rudder);
    out.body.force += (1 - out.zhang_share) * c.force;
    out.body.moment += (1 - out.zhang_share) * c.moment;
  }
  if (model.cross_flow.empty() || m.Omega.isZero(0)) return out;  // nothing turns: no floor
  // the K-form's rate damping in body axes, as blended (its sideslip and alpha terms are not
  // damping, so they are left out)
  ZhangCoefficients rates;
  rates.K_p = model.zhang.K_p;
  rates.K_q = model.zhang.K_q;
  rates.K_r = model.zhang.K_r;
  const Vec3 k_damping = out.zhang_share * (RotationBC(out.flow) *
                                            ZhangFlowFrame(rates, out.flow, m.Omega).moment);
  out.body.moment += RotationDampingFloor(model.cross_flow, m.Omega, m.density, k_damping);
  return out;
}

Wrench ResidualAddedMassWrench(const Mat6& M_residual, const HullMotion& m) {
  const Vec3 V_r = m.V - m.v_c;
  Wrench w = AddedMassVelocityWrench(M_residual, V_r, m.Omega);
  // the body-frame rate of V_r: the hull's acceleration less the water's
  const Vec3 V_r_dot = RelativeAccelerationBody(m.a - m.a_c, m.Omega, V_r);
  w += AddedMassAccelerationWrench(M_residual, V_r_dot, m.Omega_dot);
  return w;
}

HullWrench ComputeHullWrench(const HullModel& model, const HullMotion& m) {
  const FlowResult f = FlowWrench(model, m);
  HullWrench out;
  out.flow = f.flow;
  out.body = f.body;
  out.body += ResidualAddedMassWrench(model.M_residual, m);
  return out;
}

}  // namespace glider::physics
