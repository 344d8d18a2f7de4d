// The gliders and scenes a pilot can pick in the viewer's model chooser, found on disk so new
// ones show up by themselves. A models folder holds gliders, models/<name>/<name>.xml (the
// template aside), environments, models/scenes/env/<env>.xml, and scenes that put a glider in
// one, models/scenes/<glider>_<env>.xml. The chooser lists the shipped folder and any the user
// adds; "open water" is the glider's own file. A model opened from elsewhere is listed too, so
// the chooser always names what flies.
#ifndef GLIDER_VIEWER_MODEL_CATALOG_H_
#define GLIDER_VIEWER_MODEL_CATALOG_H_

#include <string>
#include <vector>

namespace glider::viewer {

struct ModelCatalog {
  std::vector<std::string> gliders;  // names shown: each folder's sorted, "name (folder)" on a clash
  std::vector<std::string> scenes;   // "open water", then the environments of all folders, sorted

  // the MJCF of a glider in a scene; "" when that pairing has no file
  std::string PathFor(int glider, int scene) const;
  // which glider and scene a model file is (same file on disk); false if it is not listed
  bool Locate(const std::string& path, int* glider, int* scene) const;
  // lists a model file that is in none of the folders (as "open water" of a glider named after
  // the file), unless it is listed already
  void AddFile(const std::string& path);

  struct Entry {
    std::string file;  // its open-water MJCF
    std::string root;  // the models folder it came from ("" for a file added on its own)
    std::string name;  // its folder name: scene files are <root>/scenes/<name>_<env>.xml
  };
  std::vector<Entry> entries;  // one per name in gliders
};

// every folder in turn (missing ones add nothing)
ModelCatalog ListModels(const std::vector<std::string>& models_dirs);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_MODEL_CATALOG_H_
