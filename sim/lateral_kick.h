// A lateral disturbance for stability checks: a steady glide kicked into sideslip and roll.
#ifndef GLIDER_SIM_LATERAL_KICK_H_
#define GLIDER_SIM_LATERAL_KICK_H_

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::sim {

// turns the hull's velocity through the water to `beta` rad of sideslip (same speed and alpha)
// and rolls the hull by `roll` rad about its own x axis, its body-frame velocity kept. The
// plugin's lagged acceleration is told the new velocity, so it sees no spurious step. Needs the
// kinematics current (after mj_forward or a flight's step); runs mj_forward.
void KickLateral(const mjModel* m, mjData* d, const GliderModel& g, double beta, double roll);

}  // namespace glider::sim

#endif  // GLIDER_SIM_LATERAL_KICK_H_
