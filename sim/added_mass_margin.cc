#include "sim/added_mass_margin.h"

#include <algorithm>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace glider::sim {

double FullLagRadius(const mjModel* m, mjData* d, const GliderModel& g,
                     const Eigen::Matrix<double, 6, 6>& M_res) {
  mj_forward(m, d);
  Eigen::MatrixXd M(m->nv, m->nv);
  mj_fullM(m, d, M.data());  // symmetric, so row/column order does not matter
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * g.hull);
  const Eigen::Matrix3d T = Eigen::Vector3d(1, -1, -1).asDiagonal();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, m->nv);
  S.block<3, 3>(0, g.hull_dof) = T * R_WB.transpose();  // world linear velocity -> body FRD
  S.block<3, 3>(3, g.hull_dof + 3) = T;                  // body FLU angular velocity -> FRD
  const Eigen::MatrixXd G = M.ldlt().solve(S.transpose() * M_res * S);
  return G.eigenvalues().cwiseAbs().maxCoeff();
}

double WorstLagRadius(const mjModel* m, mjData* d, const GliderModel& g,
                      const Eigen::Matrix<double, 6, 6>& M_res) {
  // a joint's range, or just its present position when the model has no such joint
  auto poses = [&](int actuator, int qpos, int n) {
    std::vector<double> out;
    if (actuator < 0 || qpos < 0 || m->actuator_trntype[actuator] != mjTRN_JOINT) {
      out.push_back(qpos >= 0 ? d->qpos[qpos] : 0);
      return out;
    }
    const int joint = m->actuator_trnid[2 * actuator];
    const double lo = m->jnt_range[2 * joint], hi = m->jnt_range[2 * joint + 1];
    for (int i = 0; i < n; ++i) out.push_back(lo + (hi - lo) * i / (n - 1));
    return out;
  };
  double worst = 0;
  for (double x : poses(g.mass_x, g.mass_slide_qpos, 3)) {
    for (double gamma : poses(g.mass_roll, g.mass_hinge_qpos, 5)) {
      if (g.mass_slide_qpos >= 0) d->qpos[g.mass_slide_qpos] = x;
      if (g.mass_hinge_qpos >= 0) d->qpos[g.mass_hinge_qpos] = gamma;
      worst = std::max(worst, FullLagRadius(m, d, g, M_res));
    }
  }
  return worst;
}

}  // namespace glider::sim
