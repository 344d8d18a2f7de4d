// The plugin as MuJoCo's `simulate` loads it: the built library copied into a `mujoco_plugin/`
// folder, every library there loaded with mj_loadAllPluginLibraries, then a shipped glider
// compiled from its file and flown. Its own executable (ctest runs each apart): it registers
// glider.hydro from the copy, so nothing else in the process may have loaded the plugin.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> loaded;

void OnLoaded(const char* filename, int first, int count) {
  for (int i = first; i < first + count; ++i) {
    loaded.push_back(std::string(filename) + ": " + mjp_getPluginAtSlot(i)->name);
  }
}

// a fresh mujoco_plugin/ folder holding a copy of the built plugin, as beside simulate
fs::path PluginFolder() {
  const fs::path dir = fs::temp_directory_path() /
                       ("glider_simulate_test_" + std::to_string(::getpid())) / "mujoco_plugin";
  fs::remove_all(dir.parent_path());
  fs::create_directories(dir);
  // the built library, or an installed one (install_test passes $GLIDER_PLUGIN)
  const char* installed = std::getenv("GLIDER_PLUGIN");
  fs::copy_file(installed && *installed ? installed : GLIDER_PLUGIN_FILE,
                dir / "libglider_plugin.so");
  return dir;
}

TEST(SimulatePluginTest, LoadsFromAPluginFolderAndFliesAShippedGlider) {
  ASSERT_EQ(mjp_getPlugin("glider.hydro", nullptr), nullptr) << "registered before the folder";
  const fs::path dir = PluginFolder();
  mj_loadAllPluginLibraries(dir.c_str(), OnLoaded);
  ASSERT_EQ(loaded.size(), 1u);
  EXPECT_EQ(loaded[0], "libglider_plugin.so: glider.hydro");
  ASSERT_NE(mjp_getPlugin("glider.hydro", nullptr), nullptr);

  char error[1024] = "";
  const std::string path = std::string(GLIDER_SOURCE_DIR) + "/models/slocum_paper/slocum_paper.xml";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, 0);
  // heavy: the bladder's full 270 cc in (its actuator's activation is litres, + lighter)
  const int bladder = mj_name2id(m, mjOBJ_ACTUATOR, "bladder");
  ASSERT_GE(bladder, 0);
  d->ctrl[bladder] = -0.27;
  const int hull = mj_name2id(m, mjOBJ_BODY, "hull");
  const double z0 = d->xpos[3 * hull + 2];
  while (d->time < 60) {
    mj_step(m, d);
    for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << "t " << d->time;
  }
  // sinking at centimetres per second, and the flow sensor reads the plugin's values
  const double sunk = z0 - d->xpos[3 * hull + 2];
  EXPECT_GT(sunk, 0.5);
  EXPECT_LT(sunk, 30);
  EXPECT_GT(d->sensordata[3], 0.2);              // net buoyancy m_b, kg: heavy
  EXPECT_NEAR(d->sensordata[4], sunk, 0.05);     // depth of the CB, m
  EXPECT_EQ(d->sensordata[6], 1000);             // the model's water density
  EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);
  mj_deleteData(d);
  mj_deleteModel(m);
  fs::remove_all(dir.parent_path());
}

}  // namespace
