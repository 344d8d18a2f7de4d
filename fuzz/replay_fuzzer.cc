// LoadRunCsv (viewer/replay.h) on an arbitrary file: rows with increasing t, or
// "FILE[:LINE[:COLUMN]]: what"; Interpolate over the rows it gives stays inside their times.
#include <cmath>
#include <string>

#include "fuzz/fuzz_util.h"
#include "viewer/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = glider::fuzz::WriteScratch("run.csv", data, size);
  std::string error;
  const auto rows = glider::viewer::LoadRunCsv(path, &error);
  if (!rows) {
    FUZZ_CHECK(glider::fuzz::StartsWith(error, path + ":"));
    return 0;
  }
  FUZZ_CHECK(!rows->empty());
  for (size_t i = 1; i < rows->size(); ++i) FUZZ_CHECK((*rows)[i].t > (*rows)[i - 1].t);
  const double t0 = rows->front().t, t1 = rows->back().t;
  const double probes[] = {t0 - 1, t0, t0 + (t1 - t0) / 3, t0 / 2 + t1 / 2, t1, t1 + 1};
  for (double t : probes) {
    const auto s = glider::viewer::Interpolate(*rows, t);
    if (std::isfinite(t) && t >= t0 && t <= t1) FUZZ_CHECK(s.t == t);
  }
  return 0;
}
