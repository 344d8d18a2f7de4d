#include "viewer/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/mission/mission_run.h"
#include "sim/mujoco_guard.h"
#include "viewer/options.h"
#include "viewer/replay.h"

namespace glider::viewer {

namespace {
constexpr double kRad = M_PI / 180;
constexpr double kMissionLogInterval = 1;  // s between a mission's rows, as glider-run's default

// the viewer's column after a mission's: who flew the step that ends at the row
const std::vector<std::string>& MissionLogColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = sim::mission::MissionFlight::Columns();
    c.push_back("control");
    return c;
  }();
  return columns;
}
}  // namespace

std::string EventsBeside(const std::string& log_path) {
  if (log_path.empty() || log_path == "-") return "";
  const std::string stem =
      log_path.size() > 4 && log_path.compare(log_path.size() - 4, 4, ".csv") == 0
          ? log_path.substr(0, log_path.size() - 4)
          : log_path;
  return stem + ".events.csv";
}

std::unique_ptr<Session> Session::Create(const std::string& model_path,
                                         const ViewerOptions& options, const MapPlacement& map,
                                         const sim::mission::Mission* mission,
                                         std::string* error) {
  std::unique_ptr<Session> s(new Session());
  s->path_ = model_path;
  s->marks_ = NavigationMarks(options.mark_spacing);
  // ocean files are placed at the map's origin, from the mission's (or --start's) time
  sim::ModelEdits edits;
  if (!options.ocean.empty()) {
    std::optional<double> start = options.start_time_s;
    if (!start && mission) start = mission->start_time_s;
    char origin[64];
    std::snprintf(origin, sizeof(origin), "%.9f %.9f", map.origin.lat_deg, map.origin.lon_deg);
    if (!sim::AddOceanEdits(options.ocean, origin,
                            start ? sim::mission::FormatUtc(*start) : std::string(), &edits,
                            error)) {
      return nullptr;
    }
  }
  s->m_ = LoadModelWithMap(model_path, map.map, map.origin, map.z_m, map.group, error, edits);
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
  if (mission) {
    // the flight software owns the flight; the session steps and logs it as any other
    s->mission_ = sim::mission::MissionFlight::Create(s->m_.get(), s->d_.get(), *mission,
                                                      options.flight, error);
    if (!s->mission_) {
      if (error->find(':') == std::string::npos) *error = model_path + ": " + *error;
      return nullptr;
    }
    s->flight_ = &s->mission_->flight();
  } else {
    s->own_flight_ =
        sim::Flight::Create(s->m_.get(), s->d_.get(), schedule, options.flight, error);
    if (!s->own_flight_) return nullptr;
    s->flight_ = s->own_flight_.get();
  }
  // the plan and side views look from far away: push the far clipping plane out
  s->m_->vis.map.zfar = std::max(s->m_->vis.map.zfar, static_cast<float>(5000 / s->m_->stat.extent));
  if (!options.log_path.empty()) {
    const std::string events = s->mission_ ? EventsBeside(options.log_path) : "";
    if (!events.empty()) {
      if (!s->events_.Open(events, error)) return nullptr;
      const std::vector<std::string>& cols = sim::mission::EventColumns();
      for (size_t i = 0; i < cols.size(); ++i) {
        std::fprintf(s->events_.get(), "%s%s", i ? "," : "", cols[i].c_str());
      }
      std::fputc('\n', s->events_.get());
    }
    // as glider-run's: the mission's columns, then an ocean file's virtual CTD
    std::vector<std::string> columns =
        s->mission_ ? MissionLogColumns() : std::vector<std::string>{};
    if (s->flight_->has_ocean()) {
      const std::vector<std::string>& ctd = sim::Flight::OceanColumns();
      columns.insert(columns.end(), ctd.begin(), ctd.end());
    }
    if (!s->log_.Open(options.log_path, error, columns)) {
      s->events_.Discard();
      return nullptr;
    }
    s->log_open_ = true;
  }
  s->log_every_ = std::max(1L, std::lround(1 / s->m_->opt.timestep));
  s->next_log_ = s->d_->time + kMissionLogInterval;
  s->Record();
  if (s->log_open_) {
    s->WriteRow();
    s->WriteEvents();
  }
  return s;
}

void Session::WriteRow() {
  // the state first: it brings MuJoCo's positions up to the step, which the CTD reads
  const sim::GliderState state = flight_->State();
  std::vector<std::string> row;
  if (mission_) {
    row = mission_->Row();
    row.push_back(mission_->manual() ? "manual" : "mission");
  }
  if (flight_->has_ocean()) {
    const std::vector<std::string> ctd = flight_->OceanRow();
    row.insert(row.end(), ctd.begin(), ctd.end());
  }
  log_.Write(state, row);
}

void Session::WriteEvents() {
  if (!mission_ || !events_.is_open()) return;
  for (; events_written_ < mission_->events().size(); ++events_written_) {
    std::fprintf(events_.get(), "%s\n",
                 sim::mission::EventLine(mission_->events()[events_written_],
                                         mission_->mission()).c_str());
  }
}

bool Session::LogDue() {
  if (!mission_) return ++steps_done_ % log_every_ == 0;
  // as glider-run's mission runs: every interval of simulated time, and when the mission ends
  const double t = d_->time;
  const bool end = mission_->done() && !logged_end_;
  if (!(t >= next_log_ - 1e-9 || end)) return false;
  logged_end_ = logged_end_ || mission_->done();
  while (next_log_ <= t + 1e-9) next_log_ += kMissionLogInterval;
  return true;
}

void Session::SetManual(bool manual) {
  if (mission_) mission_->SetManual(manual);
}

bool Session::PilotSetPoints(std::string* error) {
  // the pilot's commands, within the actuators' ranges, as the flight software's set points are
  // given: the mass open-loop (the pilot moves it, no pitch autopilot), bladder, roll, rudder
  auto ctrl = [&](int id) {
    return std::clamp(d_->ctrl[id], m_->actuator_ctrlrange[2 * id],
                      m_->actuator_ctrlrange[2 * id + 1]);
  };
  sim::SetPoints sp;
  if (g_.mass_x >= 0) sp.rrx_m = ctrl(g_.mass_x) + g_.rrx_neutral;
  if (g_.bladder >= 0) sp.bladder_cc = 1e3 * ctrl(g_.bladder);
  if (g_.mass_roll >= 0) sp.gamma_deg = ctrl(g_.mass_roll) / kRad;
  if (g_.rudder >= 0) sp.rudder_deg = ctrl(g_.rudder) / kRad;
  return flight_->SetSetPoints(sp, error);
}

Session::~Session() {
  std::string ignored;
  CloseLog(&ignored);
}

bool Session::CloseLog(std::string* error) {
  if (!log_open_) return true;
  log_open_ = false;
  if (!log_.Commit(error)) {
    events_.Discard();
    return false;
  }
  return !events_.is_open() || events_.Commit(error);
}

void Session::Record() {
  if (replay_.empty()) {
    state_ = flight_->State();
  } else {
    state_ = Interpolate(replay_, d_->time);
  }
  marks_.Track(state_);
  history_.Add(state_);
  if (!track_.empty() && state_.t - last_track_t_ < kTrackInterval) return;
  last_track_t_ = state_.t;
  // a long flight keeps its whole path, the older half at half the density
  auto add = [](std::vector<TrackPoint>& v, const TrackPoint& p) {
    if (v.size() >= kTrackPoints) {
      size_t kept = 0;
      for (size_t i = 0; i < v.size() / 2; i += 2) v[kept++] = v[i];
      for (size_t i = v.size() / 2; i < v.size(); ++i) v[kept++] = v[i];
      v.resize(kept);
    }
    v.push_back(p);
  };
  add(track_, {state_.east, state_.north, state_.depth});
  if (mission_) {
    const sim::mission::EastNorth& dr = mission_->state().dr;
    add(belief_track_, {dr.east, dr.north, state_.depth});
  }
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
    if (manual() && !PilotSetPoints(error)) return Fail("manual set points: " + *error, error);
    for (int k = 0; k < steps; ++k) {
      if (mission_over() && !manual()) break;  // the mission ended: nothing flies it
      if (!(mission_ ? mission_->Step(error) : flight_->Step(error))) {
        WriteEvents();
        return Fail(*error, error);
      }
      if (log_open_ && LogDue()) WriteRow();
    }
    if (log_open_) WriteEvents();
  }
  Record();
  return true;
}

bool Session::Fail(const std::string& why, std::string* error) {
  // nothing of the failed step is recorded: what is on screen is the flight up to it
  failure_ = why;
  if (log_open_) {
    log_open_ = false;
    failure_ += "\n(the log up to then is in " + log_.KeepPartial();
    if (events_.is_open()) failure_ += ", the events in " + events_.KeepPartial();
    failure_ += ")";
  }
  failure_ += "\nReset (R) or Restart to fly again";
  *error = failure_;
  return false;
}

bool Session::Reset(std::string* error) {
  failure_.clear();
  marks_ = NavigationMarks(marks_.spacing());
  history_.Clear();
  track_.clear();
  belief_track_.clear();
  std::string ignored;
  CloseLog(&ignored);  // the log holds one flight from its start: it ends at a reset
  SetManual(false);  // the mission flies again from its start
  next_log_ = kMissionLogInterval;
  logged_end_ = false;
  events_written_ = 0;
  if (!(mission_ ? mission_->Reset(error) : flight_->Reset(error))) {
    return Fail("the reset failed: " + *error, error);
  }
  if (!replay_.empty()) d_->time = 0;
  Record();
  return true;
}

}  // namespace glider::viewer
