// A glider model's own numbers in the reference model's form (paper frames: FRD about the CB):
// masses and inertias from the hull and movable-mass bodies, everything else from the plugin
// config. One reading of the model serves the model checks, the tests and the analytic oracles.
#ifndef GLIDER_SIM_MODEL_PARAMS_H_
#define GLIDER_SIM_MODEL_PARAMS_H_

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "reference/zhang_reference.h"
#include "sim/glider_model.h"

namespace glider::sim {

// the numbers of a plugin config key (empty if the key is absent)
std::vector<double> ConfigNumbers(const mjModel* m, int instance, const char* key);

// the body moved by the mass_x actuator's joint (-1 without one)
int MovableMassBody(const mjModel* m, const GliderModel& g);

// the lift/drag law of the config key force_model
enum class ForceLaw { kZhang, kSeaglider };
ForceLaw ForceLawOf(const mjModel* m, const GliderModel& g);

// the model's parameters; nullopt and a message naming what is missing (no mass_x actuator on a
// slide joint, a config key without exactly one number). The K-form's lift and drag keys stay 0
// for a glider on the Seaglider law, which has none.
std::optional<reference::Params> ParamsFromModel(const mjModel* m, const GliderModel& g,
                                                 std::string* error);

}  // namespace glider::sim

#endif  // GLIDER_SIM_MODEL_PARAMS_H_
