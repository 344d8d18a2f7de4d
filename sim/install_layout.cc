#include "sim/install_layout.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace glider::sim {

namespace fs = std::filesystem;

namespace {

// the file this function was linked into: a shared library, or else the executable (dladdr
// names the main program as it was started, which may be relative or a bare name)
fs::path ThisFile() {
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ThisFile), &info) && info.dli_fname) {
    const fs::path p(info.dli_fname);
    const std::string name = p.filename().string();
    if (name.find(".so") != std::string::npos) {
      fs::path real = fs::canonical(p, ec);
      if (!ec) return real;
    }
  }
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

}  // namespace

std::string InstallPrefix() {
  static const std::string prefix = [] {
    const fs::path file = ThisFile();
    return file.empty() ? std::string() : file.parent_path().parent_path().string();
  }();
  return prefix;
}

std::string DataDir() {
  if (const char* env = std::getenv("GLIDER_DATA_DIR"); env && *env) return env;
  return (fs::path(InstallPrefix()) / "share" / "glidersim").string();
}

std::string DataPath(const std::string& relative) {
  return (fs::path(DataDir()) / relative).string();
}

std::string ResolveModel(const std::string& arg) {
  std::error_code ec;
  if (arg.empty() || fs::exists(arg, ec) || arg.find('/') != std::string::npos) return arg;
  for (const std::string& p : {DataPath("models/" + arg + "/" + arg + ".xml"),
                               DataPath("models/scenes/" + arg + ".xml")}) {
    if (fs::is_regular_file(p, ec)) return p;
  }
  return arg;
}

}  // namespace glider::sim
