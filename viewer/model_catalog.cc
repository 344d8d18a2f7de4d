#include "viewer/model_catalog.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace glider::viewer {

namespace fs = std::filesystem;

ModelCatalog ListModels(const std::string& models_dir) {
  ModelCatalog c;
  c.models_dir = models_dir;
  std::error_code ec;
  for (const auto& dir : fs::directory_iterator(models_dir, ec)) {
    const std::string name = dir.path().filename().string();
    if (dir.is_directory() && name != "scenes" && name != "template" &&
        fs::exists(dir.path() / (name + ".xml"), ec)) {
      c.gliders.push_back(name);
    }
  }
  for (const auto& f : fs::directory_iterator(fs::path(models_dir) / "scenes" / "env", ec)) {
    if (f.path().extension() == ".xml") c.scenes.push_back(f.path().stem().string());
  }
  std::sort(c.gliders.begin(), c.gliders.end());
  std::sort(c.scenes.begin(), c.scenes.end());
  c.scenes.insert(c.scenes.begin(), "open water");
  return c;
}

std::string ModelCatalog::PathFor(int glider, int scene) const {
  if (glider < 0 || glider >= static_cast<int>(gliders.size()) || scene < 0 ||
      scene >= static_cast<int>(scenes.size())) {
    return "";
  }
  const fs::path root(models_dir);
  const fs::path file = scene == 0
                            ? root / gliders[glider] / (gliders[glider] + ".xml")
                            : root / "scenes" / (gliders[glider] + "_" + scenes[scene] + ".xml");
  std::error_code ec;
  return fs::exists(file, ec) ? file.string() : "";
}

bool ModelCatalog::Locate(const std::string& path, int* glider, int* scene) const {
  std::error_code ec;
  for (int g = 0; g < static_cast<int>(gliders.size()); ++g) {
    for (int s = 0; s < static_cast<int>(scenes.size()); ++s) {
      const std::string p = PathFor(g, s);
      if (!p.empty() && fs::equivalent(p, path, ec)) {
        *glider = g;
        *scene = s;
        return true;
      }
    }
  }
  return false;
}

}  // namespace glider::viewer
