// Schedule::Parse (sim/schedule.h) on arbitrary bytes: it either gives a schedule whose values
// are finite and whose times increase, or fails with "origin:line[:column]: what".
#include <cmath>
#include <string>

#include "fuzz/fuzz_util.h"
#include "sim/schedule.h"

using glider::sim::Column;
using glider::sim::Schedule;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string error;
  const auto s = Schedule::Parse(glider::fuzz::AsText(data, size), "f.csv", &error);
  if (!s) {
    FUZZ_CHECK(glider::fuzz::StartsWith(error, "f.csv:"));
    FUZZ_CHECK(error.find('\0') == std::string::npos);  // messages are text
    return 0;
  }
  const double end = s->end_time();
  FUZZ_CHECK(std::isfinite(end) && end >= 0);
  for (int c = 0; c < static_cast<int>(Column::kCount); ++c) {
    const Column col = static_cast<Column>(c);
    if (!s->Has(col)) {
      FUZZ_CHECK(s->Entries(col).empty());
      continue;
    }
    const auto entries = s->Entries(col);
    FUZZ_CHECK(!entries.empty());
    int last_line = 0;
    for (const auto& e : entries) {
      FUZZ_CHECK(std::isfinite(e.value));
      FUZZ_CHECK(e.line > last_line && e.column >= 2);
      last_line = e.line;
    }
    // held before the first row and after the last, interpolated in between
    for (double t : {-1.0, 0.0, end / 3, end / 2, end, end + 1}) {
      const double v = s->At(col, t);
      (void)v;  // finite inputs may still overflow in the mix; the call must not fault
    }
    FUZZ_CHECK(s->At(col, end + 1) == entries.back().value);
  }
  return 0;
}
