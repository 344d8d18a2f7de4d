// Where a binary finds what ships with it: one rule for the build tree, a `cmake --install`
// prefix and the Python wheel. The directory above the file that holds this code (the
// executable, or libglidersim_c.so) is the prefix; the plugin is in <prefix>/lib and the data
// (models/, maps/, missions/) in <prefix>/share/glidersim. The build tree has the same shape:
// build/bin, build/lib and build/share/glidersim (links to the checkout it was built from).
// No path of the build machine is compiled in, so a moved or second tree finds its own files.
#ifndef GLIDER_SIM_INSTALL_LAYOUT_H_
#define GLIDER_SIM_INSTALL_LAYOUT_H_

#include <string>

namespace glider::sim {

// the prefix described above ("" if the running file cannot be found)
std::string InstallPrefix();

// the shipped data: $GLIDER_DATA_DIR if set, else <prefix>/share/glidersim
std::string DataDir();

// a file of the shipped data, e.g. DataPath("models/slocum_paper/slocum_paper.xml")
std::string DataPath(const std::string& relative);

// a model named on a command line: the file if it exists, else a shipped glider or scene of
// that name (models/<name>/<name>.xml, models/scenes/<name>.xml), else the argument unchanged
// (for the caller's "cannot open" error)
std::string ResolveModel(const std::string& arg);

}  // namespace glider::sim

#endif  // GLIDER_SIM_INSTALL_LAYOUT_H_
