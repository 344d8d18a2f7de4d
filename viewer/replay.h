// Replaying a glider-run CSV in the viewer: read the rows, interpolate them in time, and pose
// the model as they say.
#ifndef GLIDER_VIEWER_REPLAY_H_
#define GLIDER_VIEWER_REPLAY_H_

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::viewer {

// the rows of a run CSV; nullopt and "file:line: what" if it is not one
std::optional<std::vector<sim::GliderState>> LoadRunCsv(const std::string& path,
                                                        std::string* error);

// the state at time t, linearly interpolated (angles along the shorter way), held at the ends
sim::GliderState Interpolate(const std::vector<sim::GliderState>& rows, double t);

// sets the hull pose, mass position, roll and rudder of glider g in d from a state, and runs the
// position stage (velocities stay zero: the state itself is what the viewer shows); false with
// MuJoCo's message if the position stage failed (a scene's arena too small for its contacts)
bool PoseFromState(const mjModel* m, mjData* d, const sim::GliderModel& g,
                   const sim::GliderState& s, std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_REPLAY_H_
