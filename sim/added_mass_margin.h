// How far the plugin's lagged added-mass feedback is from instability, with MuJoCo's own mass
// matrix (internal joints free), so that a model's welded share can be judged before it flies.
#ifndef GLIDER_SIM_ADDED_MASS_MARGIN_H_
#define GLIDER_SIM_ADDED_MASS_MARGIN_H_

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::sim {

// spectral radius of the lagged added-mass feedback M^-1 S^T M_res S with MuJoCo's full mass
// matrix at d's qpos (internal joints free); S maps qvel to the hull's FRD twist at its origin.
// Runs mj_forward on d.
double FullLagRadius(const mjModel* m, mjData* d, const GliderModel& g,
                     const Eigen::Matrix<double, 6, 6>& M_res);

// the largest FullLagRadius over the mass travel (ends and middle) and the roll range (five
// angles): the battery's place changes the inertia MuJoCo carries, so the margin does too.
// d's qpos is left at the last pose tried.
double WorstLagRadius(const mjModel* m, mjData* d, const GliderModel& g,
                      const Eigen::Matrix<double, 6, 6>& M_res);

}  // namespace glider::sim

#endif  // GLIDER_SIM_ADDED_MASS_MARGIN_H_
