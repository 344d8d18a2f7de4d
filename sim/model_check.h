// The model builder's checks (models/README.md, "How to check it") as one call: a glider model
// loads, is neutral and level at rest, its added-mass feedback has a margin, it glides at the
// analytic balance, a lateral kick dies out and it turns steadily. Each check is a row with the
// measured value, its limit and the verdict; the numbers a builder needs (neutral volume, neutral
// and trim mass positions, the welded added-mass share) come with them.
#ifndef GLIDER_SIM_MODEL_CHECK_H_
#define GLIDER_SIM_MODEL_CHECK_H_

#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace glider::sim {

struct CheckOptions {
  std::optional<double> dt;      // timestep of the flights, s (the model's own by default)
  double pitch_deg = -25;        // the dive's pitch; the climb flies minus it
  std::optional<double> mb_kg;   // the dive's net buoyancy (the climb's minus it), kg; default
                                 // half the bladder's range
};

struct CheckRow {
  int check = 0;          // 1 loads, 2 at rest, 3 added mass, 4 steady glide, 5 lateral, 6 turn
  std::string name;
  std::string measured;   // the value, with what it is compared to
  std::string limit;      // what passes
  bool pass = false;
};

// a number the builder would otherwise work out by hand
struct DerivedNumber {
  std::string name, value;
};

struct CheckReport {
  std::string model;  // what was checked (the path)
  std::vector<CheckRow> rows;
  std::vector<DerivedNumber> derived;
  bool passed() const;
};

// checks a compiled model in place (d is reset and flown). Input errors (no glider.hydro
// instance, options out of range for the model) give nullopt and *error; a model that loads but
// misbehaves gives a report with failed rows.
std::optional<CheckReport> CheckModel(mjModel* m, mjData* d, const std::string& name,
                                      const CheckOptions& options, std::string* error);

// loads the MJCF at path (with the plugin) and checks it; nullopt and a message naming the file
// when it does not load or has no glider
std::optional<CheckReport> CheckModelFile(const std::string& path, const CheckOptions& options,
                                          std::string* error);

}  // namespace glider::sim

#endif  // GLIDER_SIM_MODEL_CHECK_H_
