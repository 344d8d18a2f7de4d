// glider-check: the model builder's checks of a glider model (sim/model_check.h) as a table.
// Exit codes: 0 every check passed, 1 a check failed, 2 usage or input error (no output file).
#include <cstdio>
#include <string>

#include "sim/check_table.h"
#include "sim/flight_flags.h"
#include "sim/install_layout.h"
#include "sim/model_check.h"
#include "sim/mujoco_guard.h"
#include "sim/output_file.h"

namespace {

constexpr const char* kUsage = R"(usage: glider-check MODEL.xml [options]

Checks a glider model (MJCF with the glider.hydro plugin) as models/README.md asks, by flying it:
  1 it loads: the plugin, a free hull, the sensor, the bladder and mass_x actuators
  2 at rest, bladder at zero: neutral (|m_b| <= 1 g) and level (pitch, roll within 1 deg)
  3 added mass: the lag spectral radius of the fed-back residual below 0.5 (joints locked, and
    the worst over the mass travel and roll range)
  4 steady climb and dive with the pitch autopilot against the analytic balance of the model's
    own law: pitch held, speed, glide angle and alpha within 0.5 %, mass at the pitch trim
  5 a 3 deg sideslip and 3 deg roll kicked into each glide dies out in 300 s
  6 half rudder (or half the mass roll without a rudder) in the climb: a steady turn at
    0.02-5 deg/s without stall or tumble
and prints the numbers the model should hold: neutral volume, neutral and trim mass positions,
the welded added-mass share. The glides start where the model starts and climb first, so the
model must be in open water (no sea_surface: a scene with a surface is not a glider model).

options:
  --pitch DEG     the dive's pitch, in (-90, 0) (default -25; the climb flies minus it)
  --mb KG         the dive's net buoyancy, > 0 (default half the bladder's range)
  --dt S          timestep of the flights (default the model's own)
  --json FILE     also write the report as JSON
  --help          this text

Exit status: 0 all checks passed, 1 a check failed, 2 usage or input error.
)";

int UsageError(const std::string& message) {
  std::fprintf(stderr, "glider-check: %s\n(try glider-check --help)\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  glider::sim::InstallMujocoMessages("glider-check");
  std::string model, json;
  glider::sim::CheckOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto number = [&](double* v) {
      if (i + 1 >= argc) return false;
      return glider::sim::ParseNumber(argv[++i], v);
    };
    double x = 0;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--pitch") {
      if (!number(&options.pitch_deg)) return UsageError("--pitch needs a number of degrees");
    } else if (arg == "--mb") {
      if (!number(&x)) return UsageError("--mb needs a number of kg");
      options.mb_kg = x;
    } else if (arg == "--dt") {
      if (!number(&x)) return UsageError("--dt needs a number of seconds");
      options.dt = x;
    } else if (arg == "--json") {
      if (i + 1 >= argc) return UsageError("--json needs a file");
      json = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      return UsageError("unknown option " + arg);
    } else if (model.empty()) {
      model = arg;
    } else {
      return UsageError("unexpected argument '" + arg + "' (one model only)");
    }
  }
  if (model.empty()) return UsageError("no model given");
  model = glider::sim::ResolveModel(model);  // a file, or a shipped glider's name

  std::string error;
  const std::optional<glider::sim::CheckReport> report =
      glider::sim::CheckModelFile(model, options, &error);
  if (!report) return UsageError(error);
  std::fputs(glider::sim::CheckTable(*report).c_str(), stdout);
  if (!json.empty() &&
      !glider::sim::OutputFile::WriteAll(json, glider::sim::CheckJson(*report), &error)) {
    return UsageError(error);
  }
  return report->passed() ? 0 : 1;
}
