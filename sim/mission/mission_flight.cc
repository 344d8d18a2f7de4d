#include "sim/mission/mission_flight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/mission/flight_model.h"

namespace glider::sim::mission {
namespace {

constexpr double kRad = M_PI / 180;
constexpr double kDefaultRate = 0.02;  // L/s or m/s or rad/s when a drive has no slewmax

double Rate(const mjModel* m, int actuator) {
  if (actuator < 0 || m->actuator_dyntype[actuator] != mjDYN_PID) return kDefaultRate;
  const double r = m->actuator_dynprm[actuator * mjNDYN + 1];
  return r > 0 ? r : kDefaultRate;
}

// a <custom> numeric of the model, if present
std::optional<double> Numeric(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0 || m->numeric_size[id] < 1) return std::nullopt;
  return m->numeric_data[m->numeric_adr[id]];
}

std::string Num(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return v > 0 ? "inf" : "nan";
  char buf[32];
  std::snprintf(buf, sizeof(buf), format, v + 0.0);
  return buf;
}

}  // namespace

std::unique_ptr<MissionFlight> MissionFlight::Create(mjModel* m, mjData* d, const Mission& mission,
                                                     const FlightOptions& options,
                                                     std::string* error) {
  std::unique_ptr<MissionFlight> f(new MissionFlight());
  f->mission_ = mission;
  Mission& mi = f->mission_;
  if (!CheckMission(mi, error)) return nullptr;
  if (!(mi.control_cycle_s > 0 && mi.control_cycle_s <= 60)) {
    *error = Where({mi.file, 0, "control_cycle_s"}) + "the control cycle must be in (0, 60] s";
    return nullptr;
  }
  // the local frame: the mission's origin, else its start, else the default
  if (!mi.origin) {
    mi.origin = OriginOf(mi);
  }
  const LatLon start = mi.start.value_or(LatLon{mi.origin->lat_deg, mi.origin->lon_deg});
  LatLonToLocal(*mi.origin, start, &f->start_.east, &f->start_.north);
  f->options_ = options;
  f->options_.east0 = f->start_.east;
  f->options_.north0 = f->start_.north;
  f->options_.surface_limit_near_surface = true;
  f->m_ = m;
  f->d_ = d;
  f->flight_ = Flight::Create(m, d, std::nullopt, f->options_, error);
  if (!f->flight_) return nullptr;
  const GliderModel& g = f->flight_->glider();
  auto missing = [&](const char* what) {
    *error = Where({mi.file, 0, ""}) + "a mission needs the glider's " + what +
             " actuator, which this model has not";
    return nullptr;
  };
  if (!g.has_surface) {
    *error = Where({mi.file, 0, ""}) + "this model has no sea surface (a geom 'sea_surface' in "
             "the world, models/scenes/env/surface.xml): a mission surfaces for its GPS fixes; "
             "fly a surface scene such as slocum_paper_surface (models/scenes)";
    return nullptr;
  }
  if (g.bladder < 0) return missing("bladder");
  if (g.mass_x < 0) return missing("mass_x");
  f->turn_actuator_ = g.rudder >= 0 ? g.rudder : g.mass_roll;
  f->limits_.bladder_min_cc = 1e3 * m->actuator_ctrlrange[2 * g.bladder];
  f->limits_.bladder_max_cc = 1e3 * m->actuator_ctrlrange[2 * g.bladder + 1];
  f->limits_.bladder_rate_ccps = 1e3 * Rate(m, g.bladder);
  f->limits_.mass_kg = m->body_subtreemass[g.hull];
  f->limits_.density = g.density;
  f->mass_rate_ = Rate(m, g.mass_x);
  f->turn_rate_ = Rate(m, f->turn_actuator_);
  if (f->turn_actuator_ >= 0) {
    const double* r = m->actuator_ctrlrange + 2 * f->turn_actuator_;
    f->heading_gains_.limit = std::min(std::abs(r[0]), std::abs(r[1])) / kRad;
  }
  // the mission's set points against what this glider can do
  const double lo = f->limits_.bladder_min_cc, hi = f->limits_.bladder_max_cc;
  for (const Behavior& b : mi.behaviors) {
    const Source& src = BehaviorSource(b);
    auto check = [&](const std::optional<double>& cc, const char* key) {
      if (!cc || (*cc >= lo - 1e-9 && *cc <= hi + 1e-9)) return true;
      char buf[200];
      std::snprintf(buf, sizeof(buf), "%g cc is beyond this glider's pump range, %g to %g cc",
                    *cc, lo, hi);
      *error = Where({src.file, src.line, key}) + buf;
      return false;
    };
    if (const auto* y = std::get_if<YoArgs>(&b)) {
      if (!check(y->dive_bladder_cc, "dive_bladder_cc") ||
          !check(y->climb_bladder_cc, "climb_bladder_cc")) {
        return nullptr;
      }
    } else if (const auto* s = std::get_if<SurfaceArgs>(&b)) {
      if (!check(s->climb_bladder_cc, "climb_bladder_cc")) return nullptr;
    } else if ((std::holds_alternative<GotoArgs>(b) || std::holds_alternative<HeadingArgs>(b)) &&
               f->turn_actuator_ < 0) {
      *error = Where(src) + std::string(BehaviorName(b)) + " needs a rudder or a mass_roll "
               "actuator to turn, which this model has not";
      return nullptr;
    }
  }
  f->flight_model_ = MakeFlightModel(m, g, mi.dr_aoa_deg, &f->flight_model_what_);
  f->altimeter_ = Altimeter(m);
  // the energy figures: the mission's, else the model's, else the defaults
  EnergyModel& e = f->energy_model_;
  const EnergyOverrides& o = mi.energy;
  struct Figure { double* value; const std::optional<double>& mission; const char* numeric; };
  const Figure figures[] = {{&e.battery_j, o.battery_j, "energy_battery_j"},
                            {&e.hotel_w, o.hotel_w, "energy_hotel_w"},
                            {&e.science_w, o.science_w, "energy_science_w"},
                            {&e.pump_efficiency, o.pump_efficiency, "energy_pump_efficiency"},
                            {&e.battery_motor_w, o.battery_motor_w, "energy_battery_motor_w"},
                            {&e.fin_motor_w, o.fin_motor_w, "energy_fin_motor_w"},
                            {&e.gps_w, o.gps_w, "energy_gps_w"},
                            {&e.comm_w, o.comm_w, "energy_comm_w"}};
  for (const Figure& fig : figures) {
    if (fig.mission) {
      *fig.value = *fig.mission;
    } else if (const std::optional<double> v = Numeric(m, fig.numeric)) {
      *fig.value = *v;
    }
  }
  if (!(e.battery_j > 0) || !(e.pump_efficiency > 0 && e.pump_efficiency <= 1)) {
    *error = Where({mi.file, 0, "energy"}) + "the battery capacity must be positive and the pump "
             "efficiency in (0, 1]";
    return nullptr;
  }
  if (!f->Reset(error)) return nullptr;
  return f;
}

bool MissionFlight::Reset(std::string* error) {
  if (!flight_->Reset(error)) return false;
  stack_ = std::make_unique<BehaviorStack>(mission_, limits_);
  nav_ = std::make_unique<Navigator>(flight_model_, mission_.current_correction);
  manual_ = false;
  t0_ = d_->time;
  nav_->Start(start_, 0);
  battery_ = Battery(energy_model_);
  rng_.seed(mission_.noise.seed);
  history_.clear();
  has_last_ = false;
  nominal_speed_ = 0;
  events_.clear();
  state_ = MissionState{};
  command_ = Command{};
  const GliderState s = flight_->State();
  last_bladder_l_ = 1e-3 * s.bladder_cc;
  last_rrx_ = s.rrx_m;
  last_turn_ = flight_->glider().rudder >= 0 ? s.rudder_deg * kRad : s.gamma_deg * kRad;
  // the first control cycle at the start, so the state and the first row carry its decisions
  Cycle();
  next_cycle_ = t0_ + mission_.control_cycle_s;
  return true;
}

void MissionFlight::SetManual(bool manual) {
  if (manual == manual_) return;
  manual_ = manual;
  const GliderState truth = flight_->State();
  const LatLon here = LocalToLatLon(*mission_.origin, truth.east, truth.north);
  events_.push_back({{truth.t - t0_, manual ? "manual" : "mission",
                      manual ? "the pilot takes over: the behaviours rest"
                             : "the flight software takes back the actuators"},
                     truth.east, truth.north, truth.depth, here.lat_deg, here.lon_deg,
                     nav_->position(), state_.behavior, state_.waypoint, nav_->current()});
}

bool MissionFlight::Step(std::string* error) {
  // a failed flight stays as it failed: no more cycles, no more events
  if (!flight_->failure().empty()) return flight_->Step(error);
  if (d_->time + 1e-9 >= next_cycle_) {
    Cycle();
    // the cycle's clock counts in whole cycles from the start, so it does not drift
    const double n = std::floor((d_->time - t0_) / mission_.control_cycle_s + 1e-9) + 1;
    next_cycle_ = t0_ + n * mission_.control_cycle_s;
  }
  return flight_->Step(error);
}

MissionFlight::Sample MissionFlight::Sense(const GliderState& truth) {
  const GliderModel& g = flight_->glider();
  const mjtNum* cb = g.cb_site >= 0 ? d_->site_xpos + 3 * g.cb_site : d_->xpos + 3 * g.hull;
  const double range = altimeter_.has_seabed()
                           ? altimeter_.Range(m_, d_, cb, mission_.altimeter_range_m)
                           : -1;
  history_.push_back({truth.t - t0_, truth.depth, truth.pitch_deg * kRad,
                      truth.heading_deg * kRad, range});
  // the newest reading at least lag_s old
  const double want = truth.t - t0_ - mission_.noise.lag_s;
  while (history_.size() > 1 && history_[1].t <= want + 1e-9) history_.pop_front();
  Sample s = history_.front();
  s.t = truth.t - t0_;
  const SensorNoise& n = mission_.noise;
  auto noisy = [&](double sigma) {
    return sigma > 0 ? std::normal_distribution<double>(0, sigma)(rng_) : 0.0;
  };
  s.depth += noisy(n.depth_m);
  s.pitch += noisy(n.pitch_deg) * kRad;
  s.heading = std::fmod(s.heading + noisy(n.heading_deg) * kRad + 4 * M_PI, 2 * M_PI);
  if (s.altitude >= 0) s.altitude = std::max(0.0, s.altitude + noisy(n.altimeter_m));
  return s;
}

void MissionFlight::Cycle() {
  const GliderState truth = flight_->State();
  const Sample s = Sense(truth);
  const double dt = has_last_ ? s.t - last_.t : 0;
  const double depth_rate = has_last_ && dt > 0 ? (s.depth - last_.depth) / dt : 0;
  const double altitude_rate = has_last_ && dt > 0 && s.altitude >= 0 && last_.altitude >= 0
                                   ? (s.altitude - last_.altitude) / dt
                                   : 0;
  const double turn_rate = has_last_ && dt > 0 ? AngleDiff(s.heading, last_.heading) / dt : 0;
  const bool surfaced = s.depth <= mission_.surface_depth_m;
  const bool floating = command_.mode == Mode::kAtSurface || command_.mode == Mode::kDone;
  if (dt > 0) nav_->Update(dt, s.pitch, s.heading, depth_rate, surfaced && floating);

  Belief b;
  b.t = s.t;
  b.depth = s.depth;
  b.depth_rate = depth_rate;
  b.pitch_rad = s.pitch;
  b.heading_rad = s.heading;
  b.altitude = s.altitude;
  b.altitude_rate = altitude_rate;
  b.bladder_cc = truth.bladder_cc;
  b.surfaced = surfaced;
  b.position = nav_->position();
  b.current = nav_->current();
  if (nav_->speed() > 0) {
    nominal_speed_ = nominal_speed_ > 0 ? 0.9 * nominal_speed_ + 0.1 * nav_->speed()
                                        : nav_->speed();
  }
  b.speed = nominal_speed_;
  b.horizontal_speed = nav_->speed();
  b.battery_left_pct = 100 * battery_.remaining_j() / energy_model_.battery_j;
  std::vector<Event> events;
  // while the pilot flies, the behaviours rest (their legs and triggers would read the pilot's
  // flying as their own); navigation and the battery go on
  if (!manual_) command_ = stack_->Cycle(b, &events);
  command_.take_fix = command_.take_fix && !manual_;
  command_.left_surface = command_.left_surface && !manual_;
  if (command_.take_fix) {
    const SensorNoise& n = mission_.noise;
    auto noisy = [&](double sigma) {
      return sigma > 0 ? std::normal_distribution<double>(0, sigma)(rng_) : 0.0;
    };
    const EastNorth fix{truth.east + noisy(n.gps_m), truth.north + noisy(n.gps_m)};
    const EastNorth miss = nav_->Fix(fix, s.t);
    const LatLon p = LocalToLatLon(*mission_.origin, fix.east, fix.north);
    char buf[300];
    std::snprintf(buf, sizeof(buf), "fix %.6f, %.6f; dead reckoning was %.1f m off; current "
                  "estimate %.4f m/s east, %.4f m/s north", p.lat_deg, p.lon_deg,
                  std::hypot(miss.east, miss.north), nav_->current().east,
                  nav_->current().north);
    events.push_back({s.t, "gps_fix", buf});
    b.position = nav_->position();
    b.current = nav_->current();
    stack_->Fixed(b, &events);
  }
  if (command_.left_surface) nav_->Dived();

  const GliderModel& g = flight_->glider();
  if (!manual_) {
    SetPoints sp;
    sp.pitch_deg = std::clamp(command_.pitch_deg, -89.0, 89.0);
    sp.bladder_cc =
        std::clamp(command_.bladder_cc, limits_.bladder_min_cc, limits_.bladder_max_cc);
    double turn = 0;
    if (command_.heading_rad && dt > 0) {
      turn = HeadingCommand(heading_gains_, AngleDiff(*command_.heading_rad, s.heading),
                            turn_rate);
    }
    if (g.rudder >= 0) {
      sp.rudder_deg = turn;
    } else if (g.mass_roll >= 0) {
      sp.gamma_deg = turn;
    }
    std::string ignored;  // every value was clamped into its range above
    flight_->SetSetPoints(sp, &ignored);
  }

  // the energy of what the actuators did since the last cycle
  const double bladder_l = 1e-3 * truth.bladder_cc;
  const double turn_now = g.rudder >= 0 ? truth.rudder_deg * kRad : truth.gamma_deg * kRad;
  EnergyActivity a;
  a.dt = dt;
  a.depth_m = std::max(0.0, truth.depth);
  a.pumped_out_l = std::max(0.0, bladder_l - last_bladder_l_);
  a.battery_moving_s = std::abs(truth.rrx_m - last_rrx_) / mass_rate_;
  a.fin_moving_s = turn_actuator_ >= 0 ? std::abs(turn_now - last_turn_) / turn_rate_ : 0;
  a.science = !surfaced;
  a.gps = command_.gps_on;
  a.comm = command_.comm_on;
  battery_.Add(a);
  last_bladder_l_ = bladder_l;
  last_rrx_ = truth.rrx_m;
  last_turn_ = turn_now;
  last_ = s;
  has_last_ = true;

  MissionState& st = state_;
  st.behavior = stack_->NameOf(command_.behavior);
  st.mode = command_.mode;
  st.waypoint = command_.waypoint;
  const LatLon here = LocalToLatLon(*mission_.origin, truth.east, truth.north);
  st.lat = here.lat_deg;
  st.lon = here.lon_deg;
  st.dr = nav_->position();
  const LatLon dr = LocalToLatLon(*mission_.origin, st.dr.east, st.dr.north);
  st.dr_lat = dr.lat_deg;
  st.dr_lon = dr.lon_deg;
  st.dac = nav_->current();
  const std::array<double, 3> water = flight_->WaterVelocity();
  st.water_truth = {water[0], water[1]};
  st.altitude = s.altitude;
  st.energy_j = battery_.used().total();
  st.battery_left = battery_.remaining_j() / energy_model_.battery_j;
  st.endurance_s = battery_.EnduranceLeft(s.t);
  for (const Event& e : events) {
    events_.push_back({e, truth.east, truth.north, truth.depth, here.lat_deg, here.lon_deg,
                       st.dr, st.behavior, st.waypoint, st.dac});
  }
}

const std::vector<std::string>& MissionFlight::Columns() {
  static const std::vector<std::string> columns = {
      "behavior", "mode", "waypoint", "lat", "lon", "dr_east", "dr_north", "dr_lat", "dr_lon",
      "dac_east", "dac_north", "current_east", "current_north", "altitude", "energy_j",
      "battery_left_pct", "endurance_days"};
  return columns;
}

std::vector<std::string> MissionFlight::Row() const {
  const MissionState& s = state_;
  return {s.behavior, ModeName(s.mode), std::to_string(s.waypoint), Num(s.lat, "%.7f"),
          Num(s.lon, "%.7f"), Num(s.dr.east, "%.3f"), Num(s.dr.north, "%.3f"),
          Num(s.dr_lat, "%.7f"), Num(s.dr_lon, "%.7f"), Num(s.dac.east, "%.5f"),
          Num(s.dac.north, "%.5f"), Num(s.water_truth.east, "%.5f"),
          Num(s.water_truth.north, "%.5f"), Num(s.altitude, "%.2f"), Num(s.energy_j, "%.1f"),
          Num(100 * s.battery_left, "%.4f"), Num(s.endurance_s / 86400, "%.3f")};
}

}  // namespace glider::sim::mission
