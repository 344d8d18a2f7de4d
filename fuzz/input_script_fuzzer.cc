// LoadInputScript (viewer/input_script.h) on an arbitrary file: events sorted by frame with
// finite coordinates and known keys, or "FILE:LINE: what".
#include <cmath>
#include <string>

#include "fuzz/fuzz_util.h"
#include "viewer/input_script.h"

using glider::viewer::ScriptEvent;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = glider::fuzz::WriteScratch("script.txt", data, size);
  std::string error;
  const auto events = glider::viewer::LoadInputScript(path, &error);
  if (!events) {
    FUZZ_CHECK(glider::fuzz::StartsWith(error, path + ":"));
    return 0;
  }
  for (size_t i = 0; i < events->size(); ++i) {
    const ScriptEvent& e = (*events)[i];
    if (i > 0) FUZZ_CHECK((*events)[i - 1].frame <= e.frame);
    FUZZ_CHECK(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.dy) &&
               std::isfinite(e.x2) && std::isfinite(e.y2));
    if (e.type == ScriptEvent::Type::kKey) FUZZ_CHECK(e.key != 0);
    if (e.type == ScriptEvent::Type::kScreenshot || e.type == ScriptEvent::Type::kLayout) {
      FUZZ_CHECK(!e.path.empty());
    }
  }
  return 0;
}
