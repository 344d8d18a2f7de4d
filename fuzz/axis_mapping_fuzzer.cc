// AxisMapping::Parse (haptics/axis_mapping.h) on arbitrary text: a mapping that parses prints
// back (FormatMapping) to text that parses to the same mapping, and Apply keeps every command
// in [-1, 1]; a failure is "SOURCE:LINE: what".
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "haptics/axis_mapping.h"

using haptics::AxisMapping;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string error;
  const auto m = AxisMapping::Parse(glider::fuzz::AsText(data, size), "f.map", &error);
  if (!m) {
    FUZZ_CHECK(glider::fuzz::StartsWith(error, "f.map:"));
    return 0;
  }
  // round trip through the file format
  const std::string text = haptics::FormatMapping(*m);
  std::string error2;
  const auto again = AxisMapping::Parse(text, "formatted", &error2);
  if (!again) {
    std::fprintf(stderr, "formatted mapping does not parse: %s\n%s", error2.c_str(), text.c_str());
  }
  FUZZ_CHECK(again);
  FUZZ_CHECK(haptics::FormatMapping(*again) == text);
  FUZZ_CHECK(again->bindings().size() == m->bindings().size());

  // every bound axis driven by a few values: commands stay in [-1, 1] (or are absent)
  std::vector<std::string> axes;
  for (const auto& b : m->bindings()) axes.push_back(b.axis);
  haptics::DeviceState state;
  state.axes.assign(axes.size(), 0.0);
  std::map<std::string, double> commands;
  const double values[] = {-2.0, -1.0, -0.5, 0.0, 0.03, 0.5, 1.0, 3.0, NAN};
  for (double v : values) {
    for (double& a : state.axes) a = v;
    m->Apply(axes, state, 0.01, &commands);
    for (const auto& [name, c] : commands) FUZZ_CHECK(c >= -1.0 && c <= 1.0);
    for (const auto& axis : axes) {
      const auto back = m->AxisFor(axis, commands);
      if (back) FUZZ_CHECK(*back >= -1.0 && *back <= 1.0);
    }
  }
  std::string problems;
  m->Check(axes, {"bladder", "mass_x"}, &problems);
  return 0;
}
