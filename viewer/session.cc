#include "viewer/session.h"

#include <algorithm>
#include <cmath>

#include "sim/mujoco_guard.h"
#include "viewer/options.h"
#include "viewer/replay.h"

namespace glider::viewer {

std::unique_ptr<Session> Session::Create(const std::string& model_path,
                                         const ViewerOptions& options, const MapPlacement& map,
                                         std::string* error) {
  std::unique_ptr<Session> s(new Session());
  s->path_ = model_path;
  s->marks_ = NavigationMarks(options.mark_spacing);
  s->m_ = LoadModelWithMap(model_path, map.map, map.origin, map.z_m, map.group, error);
  if (!s->m_) return nullptr;
  auto g = sim::GliderModel::Find(s->m_.get(), error);
  if (!g) {
    *error = model_path + ": " + *error;
    return nullptr;
  }
  s->g_ = *g;
  s->d_.reset(sim::GuardedMakeData(s->m_.get(), error));
  if (!s->d_) {
    *error = model_path + ": cannot allocate mjData: " + *error;
    return nullptr;
  }
  if (!options.replay_path.empty()) {
    auto rows = LoadRunCsv(options.replay_path, error);
    if (!rows) return nullptr;
    if (rows->empty()) {
      *error = options.replay_path + ": no rows to replay";
      return nullptr;
    }
    s->replay_ = std::move(*rows);
  }
  std::optional<sim::Schedule> schedule;
  if (!options.schedule_path.empty()) {
    schedule = sim::Schedule::Load(options.schedule_path, error);
    if (!schedule) return nullptr;
  }
  // without a schedule the Flight still sets the initial conditions and the current, and
  // checks every step for divergence
  s->scheduled_ = schedule.has_value();
  s->flight_ = sim::Flight::Create(s->m_.get(), s->d_.get(), schedule, options.flight, error);
  if (!s->flight_) return nullptr;
  // the plan and side views look from far away: push the far clipping plane out
  s->m_->vis.map.zfar = std::max(s->m_->vis.map.zfar, static_cast<float>(5000 / s->m_->stat.extent));
  if (!options.log_path.empty()) {
    if (!s->log_.Open(options.log_path, error)) return nullptr;
    s->log_open_ = true;
  }
  s->log_every_ = std::max(1L, std::lround(1 / s->m_->opt.timestep));
  s->Record();
  if (s->log_open_) s->log_.Write(s->state_);
  return s;
}

Session::~Session() {
  std::string ignored;
  CloseLog(&ignored);
}

bool Session::CloseLog(std::string* error) {
  if (!log_open_) return true;
  log_open_ = false;
  return log_.Commit(error);
}

void Session::Record() {
  if (replay_.empty()) {
    state_ = flight_->State();
  } else {
    state_ = Interpolate(replay_, d_->time);
  }
  marks_.Track(state_);
  history_.Add(state_);
}

bool Session::Advance(int steps, std::string* error) {
  if (!failure_.empty()) {
    *error = failure_;
    return false;
  }
  if (!replay_.empty()) {
    d_->time += steps * m_->opt.timestep;
    if (!PoseFromState(m_.get(), d_.get(), g_, Interpolate(replay_, d_->time), error)) {
      return Fail("the replay failed at t = " + std::to_string(d_->time) + " s: " + *error,
                  error);
    }
  } else {
    for (int k = 0; k < steps; ++k) {
      if (!flight_->Step(error)) return Fail(*error, error);
      if (log_open_ && ++steps_done_ % log_every_ == 0) log_.Write(flight_->State());
    }
  }
  Record();
  return true;
}

bool Session::Fail(const std::string& why, std::string* error) {
  // nothing of the failed step is recorded: what is on screen is the flight up to it
  failure_ = why;
  if (log_open_) {
    log_open_ = false;
    failure_ += "\n(the log up to then is in " + log_.KeepPartial() + ")";
  }
  failure_ += "\nReset (R) or Restart to fly again";
  *error = failure_;
  return false;
}

bool Session::Reset(std::string* error) {
  failure_.clear();
  marks_ = NavigationMarks(marks_.spacing());
  history_.Clear();
  std::string ignored;
  CloseLog(&ignored);  // the log holds one flight from its start: it ends at a reset
  if (!flight_->Reset(error)) return Fail("the reset failed: " + *error, error);
  if (!replay_.empty()) d_->time = 0;
  Record();
  return true;
}

}  // namespace glider::viewer
