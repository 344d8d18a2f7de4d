// Test helpers: a fixture that turns MuJoCo warnings into failures, and model loading from the
// repository or from MJCF text.
#ifndef GLIDER_TESTS_TEST_UTIL_H_
#define GLIDER_TESTS_TEST_UTIL_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/added_mass_margin.h"
#include "sim/glider_model.h"

namespace glider::testing {

// absolute path of a file in the repository
std::string SourcePath(const std::string& relative);

// whole text of a file
std::string ReadFile(const std::string& path);

// replaces the one occurrence of `from` in `text` (fails the test if it is not found once)
std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to);

// compiles MJCF text (relative includes resolve against dir); null and *error on failure
sim::ModelPtr LoadXmlString(const std::string& xml, std::string* error);

// records MuJoCo warnings; any left unexpected at the end of a test is a failure
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // removes and returns the warnings seen so far
  std::vector<std::string> TakeWarnings();
};

// the lag spectral radius with MuJoCo's full mass matrix (sim/added_mass_margin.h)
using sim::FullLagRadius;

// the paper's Slocum, loaded (fails the test if it does not load)
sim::ModelPtr LoadSlocum();
// the same without its crush depth, for long steady glides that pass 300 m
sim::ModelPtr LoadSlocumWithoutCrushDepth();

}  // namespace glider::testing

#endif  // GLIDER_TESTS_TEST_UTIL_H_
