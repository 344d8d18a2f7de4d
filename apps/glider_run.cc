// glider-run: flies a glider model headless through a schedule and writes the run CSV.
// Exit codes: 0 success, 2 usage or input error (no output left behind), 1 runtime failure.
#include <cstdio>
#include <optional>
#include <string>

#include "sim/flight.h"
#include "sim/flight_flags.h"
#include "sim/glider_model.h"
#include "sim/install_layout.h"
#include "sim/mujoco_guard.h"
#include "sim/run.h"
#include "sim/schedule.h"

namespace {

constexpr const char* kUsageHead = R"(usage: glider-run MODEL.xml [options]

Flies a glider model (MJCF with the glider.hydro plugin) headless and writes the run CSV.
MODEL is a file, or the name of a shipped glider or scene (slocum_paper, seaglider,
slocum_paper_seafloor_flat, ...), found in the models/ installed with this program.

options:
  --schedule FILE.csv   set points over time: column t plus any of pitch_deg (closed-loop
                        pitch through the movable mass), rrx_m (open-loop mass position),
                        mb_kg or bladder_cc, gamma_deg, rudder_deg, current_mps,
                        current_alpha_deg, current_beta_deg; interpolated linearly, held
                        after the last row
  --duration S          simulated time in s (default: the schedule's last t, or 600)
)";
// after the flight's own flags (sim/flight_flags.h)
constexpr const char* kUsageTail =
    R"(  --out RUN.csv         output file (default: - for standard output)
  --log-interval S      time between logged rows in s (default 1)
  --quiet               no progress on standard error
  --help                this text

Columns written: t, east, north, depth, roll_deg, pitch_deg, heading_deg, u, v, w, speed,
alpha_deg, beta_deg, v_north, v_east, v_down, mb_kg, bladder_cc, rrx_m, gamma_deg, rudder_deg
(SI units, angles in degrees, u v w relative to the water in body FRD, ground velocity NED).
Exit status: 0 done, 2 usage or input error, 1 the simulation failed (message names the time).
)";

constexpr int kHelpColumn = 24;  // where the descriptions start

int UsageError(const std::string& message) {
  std::fprintf(stderr, "glider-run: %s\n(try glider-run --help)\n", message.c_str());
  return 2;
}

struct Args {
  std::string model;
  std::string schedule;
  std::optional<double> duration;
  std::string out = "-";
  double log_interval = 1;
  bool quiet = false;
  glider::sim::FlightOptions flight;
};

// parses argv; returns an exit code >= 0 to stop with (help or error), -1 to go on
int ParseArgs(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    auto number = [&](double* v, const char* what) -> int {
      std::string text;
      if (!value(&text)) return UsageError(arg + " needs " + what);
      if (!glider::sim::ParseNumber(text, v)) {
        return UsageError(arg + ": '" + text + "' is not a number");
      }
      return -1;
    };
    double x = 0;
    int rc = -1;
    std::string error;
    const glider::sim::FlagParse flight_flag =
        glider::sim::ParseFlightFlag(argc, argv, &i, &a->flight, &error);
    if (flight_flag == glider::sim::FlagParse::kError) return UsageError(error);
    if (flight_flag == glider::sim::FlagParse::kDone) continue;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsageHead, stdout);
      std::fputs(glider::sim::FlightFlagsHelp(kHelpColumn).c_str(), stdout);
      std::fputs(kUsageTail, stdout);
      return 0;
    } else if (arg == "--schedule") {
      if (!value(&a->schedule)) return UsageError("--schedule needs a file");
    } else if (arg == "--out") {
      if (!value(&a->out)) return UsageError("--out needs a file");
    } else if (arg == "--quiet") {
      a->quiet = true;
    } else if (arg == "--duration") {
      if ((rc = number(&x, "seconds")) >= 0) return rc;
      if (!(x > 0)) return UsageError("--duration must be positive");
      a->duration = x;
    } else if (arg == "--log-interval") {
      if ((rc = number(&x, "seconds")) >= 0) return rc;
      if (!(x > 0)) return UsageError("--log-interval must be positive");
      a->log_interval = x;
    } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
      return UsageError("unknown option " + arg);
    } else if (a->model.empty()) {
      a->model = arg;
    } else {
      return UsageError("unexpected argument '" + arg + "' (one model only)");
    }
  }
  if (a->model.empty()) return UsageError("no model given");
  a->model = glider::sim::ResolveModel(a->model);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  glider::sim::InstallMujocoMessages("glider-run");
  Args args;
  if (const int rc = ParseArgs(argc, argv, &args); rc >= 0) return rc;

  std::string error;
  std::optional<glider::sim::Schedule> schedule;
  if (!args.schedule.empty()) {
    schedule = glider::sim::Schedule::Load(args.schedule, &error);
    if (!schedule) return UsageError(error);
  }
  glider::sim::ModelPtr m = glider::sim::LoadModel(args.model, &error);
  if (!m) return UsageError(error);
  glider::sim::DataPtr d(mj_makeData(m.get()));
  std::unique_ptr<glider::sim::Flight> flight =
      glider::sim::Flight::Create(m.get(), d.get(), schedule, args.flight, &error);
  if (!flight) {
    if (glider::sim::IsSimulationFailure(error)) {
      std::fprintf(stderr, "glider-run: %s: %s\n", args.model.c_str(), error.c_str());
      return 1;
    }
    return UsageError((error.find(':') == std::string::npos ? args.model + ": " : "") + error);
  }

  const double duration = args.duration.value_or(schedule ? flight->schedule_end() : 600);
  glider::sim::ProgressFn progress = nullptr;
  if (!args.quiet) {
    progress = [](double t, double total) {
      std::fprintf(stderr, "glider-run: t = %.0f of %.0f s (%.0f %%)\n", t, total, 100 * t / total);
    };
  }
  const glider::sim::RunResult r =
      glider::sim::RunToCsv(*flight, duration, args.log_interval, args.out, progress);
  if (r.status == 3 && !args.duration) {
    return UsageError(r.message + " (the duration is the schedule's last t: give --duration)");
  }
  if (r.status >= 2) return UsageError(r.message);
  if (r.status != 0) std::fprintf(stderr, "glider-run: %s: %s\n", args.model.c_str(), r.message.c_str());
  return r.status;
}
