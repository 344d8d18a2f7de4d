#include "sim/mission/mission_writer.h"

#include <charconv>
#include <sstream>
#include <variant>

namespace glider::sim::mission {
namespace {

// the shortest text that reads back as the same double
std::string Num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Position(double lat, double lon) { return "[" + Num(lat) + ", " + Num(lon) + "]"; }

class Table {
 public:
  explicit Table(std::ostringstream& out) : out_(out) {}
  void Key(const char* k, const std::string& v) { out_ << k << " = " << v << "\n"; }
  void Key(const char* k, double v) { Key(k, Num(v)); }
  void Key(const char* k, bool v) { Key(k, std::string(v ? "true" : "false")); }
  void Key(const char* k, int v) { Key(k, std::to_string(v)); }
  void Key(const char* k, const std::optional<double>& v) {
    if (v) Key(k, *v);
  }

 private:
  std::ostringstream& out_;
};

void WriteBehavior(const Behavior& b, std::ostringstream& out) {
  Table t(out);
  out << "\n[[behavior]]\n";
  if (const auto* a = std::get_if<AbortArgs>(&b)) {
    t.Key("type", Quoted("abort"));
    t.Key("max_depth_m", a->max_depth_m);
    t.Key("max_mission_s", a->max_mission_s);
    t.Key("no_progress_s", a->no_progress_s);
    t.Key("stuck_s", a->stuck_s);
    t.Key("no_depth_change_s", a->no_depth_change_s);
    t.Key("min_battery_pct", a->min_battery_pct);
  } else if (const auto* s = std::get_if<SurfaceArgs>(&b)) {
    t.Key("type", Quoted("surface"));
    t.Key("every_s", s->every_s);
    t.Key("at_waypoint", s->at_waypoint);
    t.Key("when_done", s->when_done);
    t.Key("gps_fix_s", s->gps_fix_s);
    t.Key("comm_s", s->comm_s);
    t.Key("climb_pitch_deg", s->climb_pitch_deg);
    t.Key("climb_bladder_cc", s->climb_bladder_cc);
    t.Key("after", Quoted(s->resume ? "resume" : "quit"));
  } else if (const auto* g = std::get_if<GotoArgs>(&b)) {
    t.Key("type", Quoted("goto"));
    std::string list = "[";
    for (size_t i = 0; i < g->waypoints.size(); ++i) {
      const LatLon& p = g->waypoints[i].position;
      list += (i ? ", " : "") + Position(p.lat_deg, p.lon_deg);
    }
    t.Key("waypoints", list + "]");
    t.Key("capture_radius_m", g->capture_radius_m);
    t.Key("loop", g->loop);
    t.Key("first", g->first);
  } else if (const auto* y = std::get_if<YoArgs>(&b)) {
    if (!y->one_leg) {
      t.Key("type", Quoted("yo"));
      t.Key("dive_depth_m", y->dive_depth_m);
      t.Key("climb_depth_m", y->climb_depth_m);
      t.Key("dive_altitude_m", y->dive_altitude_m);
      t.Key("dive_pitch_deg", y->dive_pitch_deg);
      t.Key("climb_pitch_deg", y->climb_pitch_deg);
      t.Key("dive_bladder_cc", y->dive_bladder_cc);
      t.Key("climb_bladder_cc", y->climb_bladder_cc);
      t.Key("dive_timeout_s", y->dive_timeout_s);
      t.Key("climb_timeout_s", y->climb_timeout_s);
      t.Key("half_cycles", y->half_cycles);
      t.Key("first_leg", Quoted(y->first == Leg::kDive ? "dive" : "climb"));
    } else if (y->first == Leg::kDive) {
      t.Key("type", Quoted("dive_to"));
      t.Key("depth_m", y->dive_depth_m);
      t.Key("altitude_m", y->dive_altitude_m);
      t.Key("pitch_deg", y->dive_pitch_deg);
      t.Key("bladder_cc", y->dive_bladder_cc);
      t.Key("timeout_s", y->dive_timeout_s);
    } else {
      t.Key("type", Quoted("climb_to"));
      t.Key("depth_m", y->climb_depth_m);
      t.Key("pitch_deg", y->climb_pitch_deg);
      t.Key("bladder_cc", y->climb_bladder_cc);
      t.Key("timeout_s", y->climb_timeout_s);
    }
  } else if (const auto* h = std::get_if<HeadingArgs>(&b)) {
    t.Key("type", Quoted("heading"));
    t.Key("heading_deg", h->heading_deg);
    t.Key("duration_s", h->duration_s);
  }
}

}  // namespace

std::string FormatMission(const Mission& m, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  Table t(out);
  out << "[mission]\n";
  if (!m.glider.empty()) t.Key("glider", Quoted(m.glider));
  if (m.origin) t.Key("origin", Position(m.origin->lat_deg, m.origin->lon_deg));
  if (m.start) t.Key("start", Position(m.start->lat_deg, m.start->lon_deg));
  if (m.start_time_s) t.Key("start_time", Quoted(FormatUtc(*m.start_time_s)));
  t.Key("control_cycle_s", m.control_cycle_s);
  t.Key("current_correction", m.current_correction);
  t.Key("surface_depth_m", m.surface_depth_m);
  t.Key("altimeter_range_m", m.altimeter_range_m);
  t.Key("dr_aoa_deg", m.dr_aoa_deg);

  const SensorNoise& n = m.noise;
  out << "\n[noise]\n";
  t.Key("gps_m", n.gps_m);
  t.Key("depth_m", n.depth_m);
  t.Key("heading_deg", n.heading_deg);
  t.Key("pitch_deg", n.pitch_deg);
  t.Key("altimeter_m", n.altimeter_m);
  t.Key("lag_s", n.lag_s);
  t.Key("seed", static_cast<int>(n.seed));

  const EnergyOverrides& e = m.energy;
  if (e.battery_j || e.hotel_w || e.science_w || e.pump_efficiency || e.gps_w || e.comm_w ||
      e.battery_motor_w || e.fin_motor_w) {
    out << "\n[energy]\n";
    t.Key("battery_j", e.battery_j);
    t.Key("hotel_w", e.hotel_w);
    t.Key("science_w", e.science_w);
    t.Key("pump_efficiency", e.pump_efficiency);
    t.Key("gps_w", e.gps_w);
    t.Key("comm_w", e.comm_w);
    t.Key("battery_motor_w", e.battery_motor_w);
    t.Key("fin_motor_w", e.fin_motor_w);
  }
  for (const Behavior& b : m.behaviors) WriteBehavior(b, out);
  return out.str();
}

}  // namespace glider::sim::mission
