#include "sim/c_api.h"

#include <cstring>
#include <memory>
#include <string>

#include "sim/flight.h"
#include "sim/run.h"
#include "sim/run_log.h"

struct glider_flight {
  std::unique_ptr<glider::sim::Flight> flight;
};

namespace {

void CopyError(const std::string& message, char* error, int size) {
  if (!error || size <= 0) return;
  std::strncpy(error, message.c_str(), size - 1);
  error[size - 1] = '\0';
}

}  // namespace

extern "C" {

glider_flight* glider_flight_create(mjModel* m, mjData* d, const char* schedule_path,
                                    const glider_flight_options* o, char* error,
                                    int error_size) {
  std::string message;
  if (!m || !d) {
    CopyError("no model or no data", error, error_size);
    return nullptr;
  }
  std::optional<glider::sim::Schedule> schedule;
  if (schedule_path && *schedule_path) {
    schedule = glider::sim::Schedule::Load(schedule_path, &message);
    if (!schedule) {
      CopyError(message, error, error_size);
      return nullptr;
    }
  }
  glider::sim::FlightOptions options;
  if (o) {
    if (o->has_dt) options.dt = o->dt;
    if (o->has_current) {
      options.current_mps = o->current_mps;
      options.current_alpha_deg = o->current_alpha_deg;
      options.current_beta_deg = o->current_beta_deg;
    }
    if (o->has_depth0) options.depth0 = o->depth0;
    if (o->has_heading) options.heading_deg = o->heading_deg;
    if (o->has_current_ramp) options.current_ramp_s = o->current_ramp_s;
    options.start_at_rest = o->start_at_rest != 0;
  }
  auto flight = glider::sim::Flight::Create(m, d, schedule, options, &message);
  if (!flight) {
    CopyError(message, error, error_size);
    return nullptr;
  }
  return new glider_flight{std::move(flight)};
}

void glider_flight_free(glider_flight* f) { delete f; }

int glider_flight_reset(glider_flight* f, char* error, int error_size) {
  if (!f) return 0;
  std::string message;
  if (f->flight->Reset(&message)) return 1;
  CopyError(message, error, error_size);
  return 0;
}

int glider_flight_step(glider_flight* f, char* error, int error_size) {
  if (!f) return 0;
  std::string message;
  if (f->flight->Step(&message)) return 1;
  CopyError(message, error, error_size);
  return 0;
}

int glider_flight_set_current(glider_flight* f, double vc, double alpha_deg, double beta_deg,
                              char* error, int error_size) {
  if (!f) return 0;
  std::string message;
  if (f->flight->SetCurrent(vc, alpha_deg, beta_deg, &message)) return 1;
  CopyError(message, error, error_size);
  return 0;
}

int glider_flight_current_target(const glider_flight* f, double* vc, double* alpha_deg,
                                 double* beta_deg) {
  if (!f) return 0;
  const glider::sim::CurrentSetPoint& c = f->flight->current_target();
  if (vc) *vc = c.mps;
  if (alpha_deg) *alpha_deg = c.alpha_deg;
  if (beta_deg) *beta_deg = c.beta_deg;
  return 1;
}

int glider_flight_state(const glider_flight* f, double* out, int n) {
  if (!f || !out) return 0;
  const std::vector<double> row = glider::sim::RunRow(f->flight->State());
  const int count = static_cast<int>(row.size());
  for (int i = 0; i < count && i < n; ++i) out[i] = row[i];
  return count;
}

double glider_flight_schedule_end(const glider_flight* f) {
  return f ? f->flight->schedule_end() : 0;
}

int glider_flight_run_csv(glider_flight* f, double duration, double log_interval,
                          const char* out_path, char* error, int error_size) {
  if (!f) return 3;
  const glider::sim::RunResult r =
      glider::sim::RunToCsv(*f->flight, duration, log_interval, out_path ? out_path : "-");
  if (r.status) CopyError(r.message, error, error_size);
  return r.status;
}

int glider_plan_run(double duration, double dt, double log_interval, long* steps,
                    long* log_every, char* error, int error_size) {
  glider::sim::RunPlan plan;
  std::string message;
  if (!glider::sim::PlanRun(duration, dt, log_interval, &plan, &message)) {
    CopyError(message, error, error_size);
    return 0;
  }
  if (steps) *steps = plan.steps;
  if (log_every) *log_every = plan.log_every;
  return 1;
}

int glider_run_ncolumns(void) { return static_cast<int>(glider::sim::RunColumns().size()); }

const char* glider_run_column(int i) {
  const auto& cols = glider::sim::RunColumns();
  return i >= 0 && i < static_cast<int>(cols.size()) ? cols[i].c_str() : nullptr;
}

}  // extern "C"
