#include "sim/mission/mission_file.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "sim/mission/slocum_mission.h"
#include "sim/mission/toml_lite.h"

namespace glider::sim::mission {
namespace {

// reads the keys of one table, each at most once; unknown keys are errors
class Keys {
 public:
  Keys(const TomlTable& t, const std::string& file, std::string* error)
      : t_(t), file_(file), error_(error) {}

  bool ok() const { return ok_; }
  bool Fail(const std::string& key, int line, const std::string& what) {
    if (ok_) *error_ = Where({file_, line, key}) + what;
    ok_ = false;
    return false;
  }
  const TomlValue* Find(const std::string& key) {
    used_.push_back(key);
    for (const auto& e : t_.entries) {
      if (e.first == key) return &e.second;
    }
    return nullptr;
  }
  int LineOf(const std::string& key) const {
    for (const auto& e : t_.entries) {
      if (e.first == key) return e.second.line;
    }
    return t_.line;
  }
  // a number within [lo, hi]
  bool Number(const std::string& key, double* out, double lo, double hi, bool required = false) {
    const TomlValue* v = Find(key);
    if (!v) return required ? Fail(key, t_.line, "missing (required here)") : true;
    if (v->kind != TomlValue::Kind::kNumber) return Fail(key, v->line, "expected a number");
    if (!(v->number >= lo && v->number <= hi)) {
      std::ostringstream what;
      what << v->number << " is out of range (" << lo << " to " << hi << ")";
      return Fail(key, v->line, what.str());
    }
    *out = v->number;
    return true;
  }
  bool Number(const std::string& key, std::optional<double>* out, double lo, double hi) {
    double x;
    if (!Find(key)) return true;
    if (!Number(key, &x, lo, hi)) return false;
    *out = x;
    return true;
  }
  bool Integer(const std::string& key, int* out, double lo, double hi) {
    const TomlValue* v = Find(key);
    if (!v) return true;
    if (v->kind != TomlValue::Kind::kNumber || !v->integer) {
      return Fail(key, v->line, "expected a whole number");
    }
    double x;
    if (!Number(key, &x, lo, hi)) return false;
    *out = static_cast<int>(x);
    return true;
  }
  bool Bool(const std::string& key, bool* out) {
    const TomlValue* v = Find(key);
    if (!v) return true;
    if (v->kind != TomlValue::Kind::kBool) return Fail(key, v->line, "expected true or false");
    *out = v->boolean;
    return true;
  }
  bool String(const std::string& key, std::string* out) {
    const TomlValue* v = Find(key);
    if (!v) return true;
    if (v->kind != TomlValue::Kind::kString) return Fail(key, v->line, "expected a \"string\"");
    *out = v->text;
    return true;
  }
  // [lat, lon] in degrees
  bool Position(const TomlValue& v, const std::string& key, LatLon* out) {
    if (v.kind != TomlValue::Kind::kArray || v.items.size() != 2 ||
        v.items[0].kind != TomlValue::Kind::kNumber ||
        v.items[1].kind != TomlValue::Kind::kNumber) {
      return Fail(key, v.line, "expected [latitude, longitude] in degrees");
    }
    const double lat = v.items[0].number, lon = v.items[1].number;
    std::ostringstream what;
    if (!(lat >= -90 && lat <= 90)) {
      what << "latitude " << lat << " is not a latitude (-90 to 90 degrees)";
      return Fail(key, v.line, what.str());
    }
    if (!(lon >= -180 && lon <= 180)) {
      what << "longitude " << lon << " is not a longitude (-180 to 180 degrees)";
      return Fail(key, v.line, what.str());
    }
    *out = {lat, lon};
    return true;
  }
  bool Position(const std::string& key, std::optional<LatLon>* out) {
    const TomlValue* v = Find(key);
    if (!v) return true;
    LatLon p;
    if (!Position(*v, key, &p)) return false;
    *out = p;
    return true;
  }
  // after reading: a key nobody asked for is a typo or a key of another table
  bool NoOthers(const std::string& where) {
    for (const auto& e : t_.entries) {
      bool known = false;
      for (const std::string& u : used_) known = known || u == e.first;
      if (!known) return Fail(e.first, e.second.line, "unknown key in " + where);
    }
    return ok_;
  }

 private:
  const TomlTable& t_;
  const std::string& file_;
  std::string* error_;
  std::vector<std::string> used_;
  bool ok_ = true;
};

constexpr double kBig = 1e9;       // s or m: "no limit" for ranges
constexpr double kDeep = 11000;    // m: the deepest ocean

bool ReadMissionTable(Keys& k, Mission* m) {
  std::string start_time;
  k.String("glider", &m->glider);
  std::optional<LatLon> origin;
  k.Position("origin", &origin);
  if (origin) m->origin = GeoOrigin{origin->lat_deg, origin->lon_deg};
  k.Position("start", &m->start);
  if (k.Find("start_time") && k.String("start_time", &start_time)) {
    m->start_time_s = ParseUtc(start_time);
    if (!m->start_time_s) {
      return k.Fail("start_time", k.LineOf("start_time"),
                    "'" + start_time + "' is not a UTC time such as \"2026-03-01T12:00:00Z\"");
    }
  }
  k.Number("control_cycle_s", &m->control_cycle_s, 0.01, 60);
  k.Bool("current_correction", &m->current_correction);
  k.Number("surface_depth_m", &m->surface_depth_m, 0, 10);
  k.Number("altimeter_range_m", &m->altimeter_range_m, 0, 1000);
  k.Number("dr_aoa_deg", &m->dr_aoa_deg, -20, 20);
  return k.NoOthers("[mission]");
}

bool ReadNoise(Keys& k, SensorNoise* n) {
  k.Number("gps_m", &n->gps_m, 0, 1000);
  k.Number("depth_m", &n->depth_m, 0, 100);
  k.Number("heading_deg", &n->heading_deg, 0, 90);
  k.Number("pitch_deg", &n->pitch_deg, 0, 90);
  k.Number("altimeter_m", &n->altimeter_m, 0, 100);
  k.Number("lag_s", &n->lag_s, 0, 600);
  int seed = static_cast<int>(n->seed);
  k.Integer("seed", &seed, 0, 2147483647);
  n->seed = static_cast<unsigned>(seed);
  return k.NoOthers("[noise]");
}

bool ReadEnergy(Keys& k, EnergyOverrides* e) {
  k.Number("battery_j", &e->battery_j, 1, 1e12);
  k.Number("hotel_w", &e->hotel_w, 0, 1e4);
  k.Number("science_w", &e->science_w, 0, 1e4);
  k.Number("pump_efficiency", &e->pump_efficiency, 0.01, 1);
  k.Number("gps_w", &e->gps_w, 0, 1e4);
  k.Number("comm_w", &e->comm_w, 0, 1e4);
  k.Number("battery_motor_w", &e->battery_motor_w, 0, 1e4);
  k.Number("fin_motor_w", &e->fin_motor_w, 0, 1e4);
  return k.NoOthers("[energy]");
}

bool ReadYo(Keys& k, const std::string& type, YoArgs* y) {
  if (type == "yo") {
    k.Number("dive_depth_m", &y->dive_depth_m, 0, kDeep, true);
    k.Number("climb_depth_m", &y->climb_depth_m, 0, kDeep, true);
    k.Number("dive_altitude_m", &y->dive_altitude_m, -1, 1000);
    k.Number("dive_pitch_deg", &y->dive_pitch_deg, -89, -1);
    k.Number("climb_pitch_deg", &y->climb_pitch_deg, 1, 89);
    k.Number("dive_bladder_cc", &y->dive_bladder_cc, -1e5, 1e5);
    k.Number("climb_bladder_cc", &y->climb_bladder_cc, -1e5, 1e5);
    k.Number("dive_timeout_s", &y->dive_timeout_s, -1, kBig);
    k.Number("climb_timeout_s", &y->climb_timeout_s, -1, kBig);
    k.Integer("half_cycles", &y->half_cycles, -1, 1e8);
    std::string first = "dive";
    k.String("first_leg", &first);
    if (k.ok() && first != "dive" && first != "climb") {
      return k.Fail("first_leg", k.LineOf("first_leg"),
                    "'" + first + "': expected \"dive\" or \"climb\"");
    }
    y->first = first == "dive" ? Leg::kDive : Leg::kClimb;
    if (k.ok() && y->half_cycles == 0) {
      return k.Fail("half_cycles", k.LineOf("half_cycles"), "0 legs: give -1 (for ever) or more");
    }
    if (k.ok() && y->climb_depth_m >= y->dive_depth_m) {
      return k.Fail("climb_depth_m", k.LineOf("climb_depth_m"),
                    "the climb target must be shallower than the dive target");
    }
  } else {
    const bool dive = type == "dive_to";
    y->half_cycles = 1;
    y->one_leg = true;
    y->first = dive ? Leg::kDive : Leg::kClimb;
    double depth = 0;
    k.Number("depth_m", &depth, 0, kDeep, true);
    if (dive) {
      y->dive_depth_m = depth;
      k.Number("altitude_m", &y->dive_altitude_m, -1, 1000);
      k.Number("pitch_deg", &y->dive_pitch_deg, -89, -1);
      k.Number("bladder_cc", &y->dive_bladder_cc, -1e5, 1e5);
      k.Number("timeout_s", &y->dive_timeout_s, -1, kBig);
    } else {
      y->climb_depth_m = depth;
      k.Number("pitch_deg", &y->climb_pitch_deg, 1, 89);
      k.Number("bladder_cc", &y->climb_bladder_cc, -1e5, 1e5);
      k.Number("timeout_s", &y->climb_timeout_s, -1, kBig);
    }
  }
  return k.ok();
}

bool ReadBehavior(Keys& k, const TomlTable& t, const std::string& file, Behavior* out) {
  std::string type;
  if (!k.Find("type")) return k.Fail("type", t.line, "missing: every [[behavior]] has a type");
  k.String("type", &type);
  if (!k.ok()) return false;
  const Source where{file, t.line, type};
  if (type == "abort") {
    AbortArgs a;
    a.where = where;
    k.Number("max_depth_m", &a.max_depth_m, -1, kDeep);
    k.Number("max_mission_s", &a.max_mission_s, -1, kBig);
    k.Number("no_progress_s", &a.no_progress_s, -1, kBig);
    k.Number("stuck_s", &a.stuck_s, -1, kBig);
    k.Number("no_depth_change_s", &a.no_depth_change_s, -1, kBig);
    k.Number("min_battery_pct", &a.min_battery_pct, -1, 100);
    *out = a;
  } else if (type == "surface") {
    SurfaceArgs s;
    s.where = where;
    std::string after = "resume";
    k.Number("every_s", &s.every_s, -1, kBig);
    k.Bool("at_waypoint", &s.at_waypoint);
    k.Bool("when_done", &s.when_done);
    k.Number("gps_fix_s", &s.gps_fix_s, 0, 86400);
    k.Number("comm_s", &s.comm_s, 0, 86400);
    k.Number("climb_pitch_deg", &s.climb_pitch_deg, 1, 89);
    k.Number("climb_bladder_cc", &s.climb_bladder_cc, -1e5, 1e5);
    k.String("after", &after);
    if (k.ok() && after != "resume" && after != "quit") {
      return k.Fail("after", k.LineOf("after"), "'" + after + "': expected \"resume\" or \"quit\"");
    }
    s.resume = after == "resume";
    *out = s;
  } else if (type == "goto") {
    GotoArgs g;
    g.where = where;
    const TomlValue* list = k.Find("waypoints");
    if (!list) return k.Fail("waypoints", t.line, "missing (required here)");
    if (list->kind != TomlValue::Kind::kArray) {
      return k.Fail("waypoints", list->line, "expected [[lat, lon], ...]");
    }
    if (list->items.empty()) {
      return k.Fail("waypoints", list->line, "the waypoint list has no waypoints");
    }
    for (const TomlValue& p : list->items) {
      GotoArgs::Waypoint w;
      w.where = {file, p.line, "waypoints"};
      if (!k.Position(p, "waypoints", &w.position)) return false;
      g.waypoints.push_back(w);
    }
    k.Number("capture_radius_m", &g.capture_radius_m, 0.1, 1e6);
    k.Bool("loop", &g.loop);
    k.Integer("first", &g.first, 0, static_cast<double>(g.waypoints.size()) - 1);
    *out = g;
  } else if (type == "yo" || type == "dive_to" || type == "climb_to") {
    YoArgs y;
    y.where = where;
    if (!ReadYo(k, type, &y)) return false;
    *out = y;
  } else if (type == "heading") {
    HeadingArgs h;
    h.where = where;
    k.Number("heading_deg", &h.heading_deg, -360, 360, true);
    k.Number("duration_s", &h.duration_s, -1, kBig);
    *out = h;
  } else {
    return k.Fail("type", k.LineOf("type"), "unknown behaviour '" + type + "' (known: abort, "
                  "surface, goto, yo, dive_to, climb_to, heading)");
  }
  return k.NoOthers("a " + type + " [[behavior]]");
}

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot + 1);
}

}  // namespace

std::optional<Mission> ParseMission(const std::string& text, const std::string& origin,
                                    std::string* error) {
  if (!CheckText(text, origin, error)) return std::nullopt;
  const std::optional<std::vector<TomlTable>> tables = ParseToml(text, origin, error);
  if (!tables) return std::nullopt;
  Mission m;
  m.file = origin;
  for (const TomlTable& t : *tables) {
    Keys k(t, origin, error);
    if (t.name.empty()) {
      if (!t.entries.empty()) {
        k.Fail(t.entries[0].first, t.entries[0].second.line,
               "keys before the first table: put them under [mission]");
        return std::nullopt;
      }
      continue;
    }
    const bool array_expected = t.name == "behavior";
    if (array_expected != t.array_item) {
      k.Fail("", t.line, array_expected ? "behaviours are [[behavior]] (an array of tables)"
                                        : "[[" + t.name + "]]: write [" + t.name + "]");
      return std::nullopt;
    }
    bool ok = false;
    if (t.name == "mission") {
      ok = ReadMissionTable(k, &m);
    } else if (t.name == "noise") {
      ok = ReadNoise(k, &m.noise);
    } else if (t.name == "energy") {
      ok = ReadEnergy(k, &m.energy);
    } else if (t.name == "behavior") {
      Behavior b;
      ok = ReadBehavior(k, t, origin, &b);
      if (ok) m.behaviors.push_back(b);
    } else {
      k.Fail("", t.line, "unknown table [" + t.name + "] (known: [mission], [noise], [energy], "
             "[[behavior]])");
    }
    if (!ok) return std::nullopt;
  }
  if (!CheckMission(m, error)) return std::nullopt;
  return m;
}

std::optional<Mission> LoadMission(const std::string& path, std::string* error) {
  const std::string ext = Extension(path);
  if (ext == "mi") return LoadSlocumMission(path, error, {});
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open the mission file";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  if (ext != "toml") {
    *error = path + ": a mission file is .toml (the project's format) or .mi (Slocum's)";
    return std::nullopt;
  }
  return ParseMission(text.str(), path, error);
}

}  // namespace glider::sim::mission
