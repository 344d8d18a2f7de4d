#include "sim/lateral_kick.h"

#include <cmath>

#include <Eigen/Dense>

#include "plugin/mujoco/hydro_plugin.h"

namespace glider::sim {

void KickLateral(const mjModel* m, mjData* d, const GliderModel& g, double beta, double roll) {
  using RowMat3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;
  const Eigen::Vector3d wind(m->opt.wind[0], m->opt.wind[1], m->opt.wind[2]);
  const Eigen::Matrix3d R = Eigen::Map<const RowMat3>(d->xmat + 9 * g.hull);
  const Eigen::Vector3d hull_v(d->qvel[g.hull_dof], d->qvel[g.hull_dof + 1],
                               d->qvel[g.hull_dof + 2]);
  const Eigen::Vector3d v = R.transpose() * (hull_v - wind);  // through the water, FLU
  const double V = v.norm(), a = std::atan2(-v.z(), v.x());
  // FRD [V ca cb, V sb, V sa cb] in FLU
  const Eigen::Vector3d flu(V * std::cos(a) * std::cos(beta), -V * std::sin(beta),
                            -V * std::sin(a) * std::cos(beta));
  // roll about the body's own x axis (FRD roll > 0 is starboard down: FLU x the same axis)
  mjtNum* quat = d->qpos + m->jnt_qposadr[m->body_jntadr[g.hull]] + 3;
  const mjtNum turn[4] = {std::cos(roll / 2), std::sin(roll / 2), 0, 0};
  mjtNum rolled[4];
  mju_mulQuat(rolled, quat, turn);
  mju_normalize4(rolled);
  mju_copy4(quat, rolled);
  mjtNum R_new[9];
  mju_quat2Mat(R_new, rolled);
  const Eigen::Vector3d world = Eigen::Map<const RowMat3>(R_new) * flu + wind;
  using mujoco::plugin::glider::HydroPlugin;
  for (int i = 0; i < 3; ++i) {
    d->qvel[g.hull_dof + i] = world[i];
    d->plugin_state[m->plugin_stateadr[g.instance] + HydroPlugin::kVel + i] = world[i];
  }
  mj_forward(m, d);
}

}  // namespace glider::sim
