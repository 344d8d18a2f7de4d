// The gliders and scenes a pilot can pick in the viewer's model chooser, found on disk so new
// ones show up by themselves: every models/<name>/<name>.xml is a glider (the template aside),
// every models/scenes/env/<env>.xml an environment, and models/scenes/<glider>_<env>.xml puts
// a glider in one. "open water" is the glider's own file.
#ifndef GLIDER_VIEWER_MODEL_CATALOG_H_
#define GLIDER_VIEWER_MODEL_CATALOG_H_

#include <string>
#include <vector>

namespace glider::viewer {

struct ModelCatalog {
  std::string models_dir;
  std::vector<std::string> gliders;  // sorted
  std::vector<std::string> scenes;   // "open water", then the environments, sorted

  // the MJCF of a glider in a scene; "" when that pairing has no file
  std::string PathFor(int glider, int scene) const;
  // which glider and scene a model file is (same file on disk); false if it is not listed
  bool Locate(const std::string& path, int* glider, int* scene) const;
};

ModelCatalog ListModels(const std::string& models_dir);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_MODEL_CATALOG_H_
