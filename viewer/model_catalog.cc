#include "viewer/model_catalog.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace glider::viewer {

namespace fs = std::filesystem;

namespace {

void AddShown(ModelCatalog* c, ModelCatalog::Entry e) {
  std::string shown = e.name;
  if (std::find(c->gliders.begin(), c->gliders.end(), shown) != c->gliders.end()) {
    shown += " (" + (e.root.empty() ? fs::path(e.file).parent_path() : fs::path(e.root)).string() +
             ")";
  }
  c->gliders.push_back(shown);
  c->entries.push_back(std::move(e));
}

}  // namespace

ModelCatalog ListModels(const std::vector<std::string>& models_dirs) {
  ModelCatalog c;
  std::error_code ec;
  for (const std::string& root : models_dirs) {
    std::vector<std::string> names;
    for (const auto& dir : fs::directory_iterator(root, ec)) {
      const std::string name = dir.path().filename().string();
      if (dir.is_directory(ec) && name != "scenes" && name != "template" &&
          fs::exists(dir.path() / (name + ".xml"), ec)) {
        names.push_back(name);
      }
    }
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      AddShown(&c, {(fs::path(root) / name / (name + ".xml")).string(), root, name});
    }
    for (const auto& f : fs::directory_iterator(fs::path(root) / "scenes" / "env", ec)) {
      const std::string env = f.path().stem().string();
      if (f.path().extension() == ".xml" &&
          std::find(c.scenes.begin(), c.scenes.end(), env) == c.scenes.end()) {
        c.scenes.push_back(env);
      }
    }
  }
  std::sort(c.scenes.begin(), c.scenes.end());
  c.scenes.insert(c.scenes.begin(), "open water");
  return c;
}

std::string ModelCatalog::PathFor(int glider, int scene) const {
  if (glider < 0 || glider >= static_cast<int>(entries.size()) || scene < 0 ||
      scene >= static_cast<int>(scenes.size())) {
    return "";
  }
  const Entry& e = entries[glider];
  if (scene != 0 && e.root.empty()) return "";
  const fs::path file = scene == 0 ? fs::path(e.file)
                                   : fs::path(e.root) / "scenes" /
                                         (e.name + "_" + scenes[scene] + ".xml");
  std::error_code ec;
  return fs::exists(file, ec) ? file.string() : "";
}

bool ModelCatalog::Locate(const std::string& path, int* glider, int* scene) const {
  std::error_code ec;
  for (int g = 0; g < static_cast<int>(entries.size()); ++g) {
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

void ModelCatalog::AddFile(const std::string& path) {
  int g, s;
  std::error_code ec;
  if (Locate(path, &g, &s) || !fs::exists(path, ec)) return;
  AddShown(this, {path, "", fs::path(path).stem().string()});
}

}  // namespace glider::viewer
