// A whole headless run: steps a Flight for a duration and logs the state at a fixed interval to
// a run CSV. glider-run and the Python package both run through this.
#ifndef GLIDER_SIM_RUN_H_
#define GLIDER_SIM_RUN_H_

#include <functional>
#include <string>

#include "sim/flight.h"

namespace glider::sim {

// how a run ended
struct RunResult {
  int status = 0;       // 0 done, 1 the simulation failed, 2 the output could not be written,
                        // 3 the duration or log interval makes no sense (nothing was written)
  std::string message;  // what went wrong, naming the simulated time or the file
};

// the steps of a run: how many, and every how many a row is logged
struct RunPlan {
  long steps = 0;
  long log_every = 1;
};
// the most steps one run may take: about 14 hours of computing at 5 us a step
constexpr double kMaxRunSteps = 1e10;
// plans `duration` s at timestep dt with a row every log_interval s; false with a message when
// a number is not finite or positive, or the run would take more than kMaxRunSteps
bool PlanRun(double duration, double dt, double log_interval, RunPlan* plan, std::string* error);

// called now and then with (simulated time, duration)
using ProgressFn = std::function<void(double t, double duration)>;

// flies `duration` seconds from the current state, writing a row at t0, every log_interval and
// at the end to `out` ("-": standard output); the file appears only when the run completes
RunResult RunToCsv(Flight& flight, double duration, double log_interval, const std::string& out,
                   const ProgressFn& progress = nullptr);

}  // namespace glider::sim

#endif  // GLIDER_SIM_RUN_H_
