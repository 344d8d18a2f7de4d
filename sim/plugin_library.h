// Loads the glider.hydro plugin library into MuJoCo exactly once per process.
#ifndef GLIDER_SIM_PLUGIN_LIBRARY_H_
#define GLIDER_SIM_PLUGIN_LIBRARY_H_

#include <string>

namespace glider::sim {

// path of the plugin library: $GLIDER_PLUGIN if set, else the one next to this binary
// (<prefix>/lib, sim/install_layout.h)
std::string PluginLibraryPath();

// loads it once (later calls are no-ops); false with a message when the file is missing
bool LoadGliderPlugin(std::string* error);

}  // namespace glider::sim

#endif  // GLIDER_SIM_PLUGIN_LIBRARY_H_
