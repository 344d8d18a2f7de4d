// Axis mapping: parser, defaults and arithmetic; see axis_mapping.h and haptics/README.md.
#include "haptics/axis_mapping.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "haptics/falcon_kinematics.h"

namespace haptics {
namespace {

const char* const kDeviceKinds[] = {"falcon", "gamepad", "spacemouse", "keyboard"};

std::string Where(const std::string& source, int line) {
  return source + ":" + std::to_string(line) + ": ";
}

// a finite number filling the whole token
bool ParseNumber(const std::string& token, double* value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// the shortest of 15, 16 or 17 significant digits that reads back as exactly v (FormatMapping's
// text must parse to the same mapping: 0.9999999999999999 at 15 digits is "1", out of range)
std::string Number(double v) {
  std::string text;
  for (int digits = 15; digits <= 17; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    text = s.str();
    if (std::strtod(text.c_str(), nullptr) == v) break;
  }
  return text;
}

// the main text of the defaults: one source of truth, shared with the files in mappings/
const char* DefaultText(const std::string& kind) {
  if (kind == "falcon") {
    // grip positions are held (the grip stays where it is left), so position mode throughout
    return "device falcon\n"
           "axis x mass_roll position invert\n"
           "axis y bladder position\n"
           "axis z mass_x position invert\n"
           "feedback enabled spring=2 damping=0 contact=0.5 max=4\n";
  }
  if (kind == "gamepad") {
    // sticks spring back to the centre: trims that must hold (mass, bladder) integrate
    return "device gamepad\n"
           "axis left_y mass_x rate rate=0.25 dead_zone=0.1 invert\n"
           "axis right_y bladder rate rate=0.25 dead_zone=0.1\n"
           "axis left_x mass_roll position dead_zone=0.1 invert\n"
           "axis right_x rudder position dead_zone=0.1\n";
  }
  if (kind == "spacemouse") {
    // libspnav's frame: x right, y up, z away from the user (see spacemouse.map)
    return "device spacemouse\n"
           "axis z mass_x rate rate=0.25 dead_zone=0.1\n"
           "axis y bladder rate rate=0.25 dead_zone=0.1\n"
           "axis rz mass_roll position dead_zone=0.1 invert\n"
           "axis ry rudder position dead_zone=0.1 invert\n";
  }
  if (kind == "keyboard") {
    // the keyboard's axes already are the commands
    return "device keyboard\n"
           "axis bladder bladder position dead_zone=0\n"
           "axis mass_x mass_x position dead_zone=0\n"
           "axis mass_roll mass_roll position dead_zone=0\n"
           "axis rudder rudder position dead_zone=0\n";
  }
  return "";
}

// parses the options of an `axis` line: the tokens after axis AXIS ACTUATOR MODE
bool ParseAxisOptions(const std::vector<std::string>& tokens, const std::string& where,
                      AxisBinding* b, std::string* error) {
  for (size_t i = 4; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    const size_t eq = t.find('=');
    const std::string key = t.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : t.substr(eq + 1);
    if (t == "invert") {
      b->invert = true;
    } else if (key == "range" && eq != std::string::npos) {
      if (b->mode != AxisMode::kPosition) {
        *error = where + "range= is for position bindings (a rate binding takes rate=)";
        return false;
      }
      const size_t comma = value.find(',');
      double lo = 0, hi = 0;
      if (comma == std::string::npos || !ParseNumber(value.substr(0, comma), &lo) ||
          !ParseNumber(value.substr(comma + 1), &hi)) {
        *error = where + "bad range '" + value + "' (expected range=LO,HI, finite numbers)";
        return false;
      }
      if (lo < -1 || lo > 1 || hi < -1 || hi > 1 || lo == hi) {
        *error = where + "range " + value +
                 " must lie in [-1, 1] with LO != HI (fractions of the actuator's ctrlrange)";
        return false;
      }
      b->lo = lo;
      b->hi = hi;
    } else if (key == "dead_zone" && eq != std::string::npos) {
      double dz = 0;
      if (!ParseNumber(value, &dz)) {
        *error = where + "bad number '" + value + "' for dead_zone";
        return false;
      }
      if (dz < 0 || dz >= 1) {
        *error = where + "dead_zone " + value + " must be in [0, 1)";
        return false;
      }
      b->dead_zone = dz;
    } else if (key == "rate" && eq != std::string::npos) {
      if (b->mode != AxisMode::kRate) {
        *error = where + "rate= is for rate bindings (a position binding takes range=)";
        return false;
      }
      double r = 0;
      if (!ParseNumber(value, &r)) {
        *error = where + "bad number '" + value + "' for rate";
        return false;
      }
      if (r <= 0) {
        *error = where + "rate " + value + " must be > 0 (fraction of the range per second)";
        return false;
      }
      b->rate = r;
    } else {
      *error = where + "unknown axis option '" + t +
               "' (expected range=LO,HI, dead_zone=X, rate=X or invert)";
      return false;
    }
  }
  return true;
}

bool ParseFeedback(const std::vector<std::string>& tokens, const std::string& where,
                   FeedbackConfig* f, std::string* error) {
  for (size_t i = 1; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t == "enabled" || t == "on") {
      f->enabled = true;
      continue;
    }
    if (t == "disabled" || t == "off") {
      f->enabled = false;
      continue;
    }
    const size_t eq = t.find('=');
    const std::string key = t.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : t.substr(eq + 1);
    double* target = nullptr;
    if (eq != std::string::npos) {
      if (key == "spring") target = &f->spring_n;
      if (key == "damping") target = &f->damping;
      if (key == "contact") target = &f->contact_gain;
      if (key == "max") target = &f->max_force_n;
    }
    if (!target) {
      *error = where + "unknown feedback option '" + t +
               "' (expected enabled, disabled, spring=N, damping=X, contact=X or max=N)";
      return false;
    }
    double v = 0;
    if (!ParseNumber(value, &v)) {
      *error = where + "bad number '" + value + "' for " + key;
      return false;
    }
    if (v < 0) {
      *error = where + key + " " + value + " must be >= 0";
      return false;
    }
    if (key == "max" && v > falcon::kMaxForceN) {
      *error = where + "max " + value + " N is above the Falcon's safe " +
               Number(falcon::kMaxForceN) + " N";
      return false;
    }
    *target = v;
  }
  return true;
}

}  // namespace

std::optional<AxisMapping> AxisMapping::Load(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = path + ": cannot open";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path, error);
}

std::optional<AxisMapping> AxisMapping::Parse(const std::string& text, const std::string& source,
                                              std::string* error) {
  std::string scratch;
  if (!error) error = &scratch;
  AxisMapping m;
  m.source_ = source;
  int device_line = 0;
  std::map<std::string, int> actuator_line;
  std::istringstream lines(text);
  std::string raw;
  int line = 0;
  while (std::getline(lines, raw)) {
    ++line;
    const size_t hash = raw.find('#');
    if (hash != std::string::npos) raw.resize(hash);
    std::istringstream words(raw);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    const std::string where = Where(source, line);
    const std::string& keyword = tokens[0];
    if (keyword == "device") {
      if (tokens.size() != 2) {
        *error = where + "device needs one name (falcon, gamepad, spacemouse or keyboard)";
        return std::nullopt;
      }
      if (device_line) {
        *error = where + "second device line (the first is line " + std::to_string(device_line) +
                 ")";
        return std::nullopt;
      }
      const bool known = std::find(std::begin(kDeviceKinds), std::end(kDeviceKinds), tokens[1]) !=
                         std::end(kDeviceKinds);
      if (!known) {
        *error = where + "unknown device '" + tokens[1] +
                 "' (expected falcon, gamepad, spacemouse or keyboard)";
        return std::nullopt;
      }
      m.device_ = tokens[1];
      device_line = line;
    } else if (keyword == "axis") {
      if (tokens.size() < 4) {
        *error = where + "axis needs AXIS ACTUATOR MODE [options] (MODE: position or rate)";
        return std::nullopt;
      }
      AxisBinding b;
      b.axis = tokens[1];
      b.actuator = tokens[2];
      b.line = line;
      if (tokens[3] == "position") {
        b.mode = AxisMode::kPosition;
      } else if (tokens[3] == "rate") {
        b.mode = AxisMode::kRate;
      } else {
        *error = where + "unknown mode '" + tokens[3] + "' (expected position or rate)";
        return std::nullopt;
      }
      if (!ParseAxisOptions(tokens, where, &b, error)) return std::nullopt;
      auto [it, fresh] = actuator_line.emplace(b.actuator, line);
      if (!fresh) {
        *error = where + "actuator '" + b.actuator + "' is already bound on line " +
                 std::to_string(it->second);
        return std::nullopt;
      }
      m.bindings_.push_back(b);
    } else if (keyword == "feedback") {
      if (!ParseFeedback(tokens, where, &m.feedback, error)) return std::nullopt;
    } else {
      *error = where + "unknown keyword '" + keyword + "' (expected device, axis or feedback)";
      return std::nullopt;
    }
  }
  return m;
}

AxisMapping AxisMapping::Defaults(const std::string& device_kind) {
  std::string error;
  auto m = Parse(DefaultText(device_kind), "defaults:" + device_kind, &error);
  return m ? *m : AxisMapping();  // the built-in texts parse (tested)
}

double AxisMapping::Shape(const AxisBinding& b, double raw) {
  if (std::isnan(raw)) return raw;
  double v = std::clamp(raw, -1.0, 1.0);
  if (b.invert) v = -v;
  const double mag = std::abs(v);
  if (mag < b.dead_zone) return 0.0;
  return std::copysign((mag - b.dead_zone) / (1.0 - b.dead_zone), v);
}

void AxisMapping::Apply(const std::vector<std::string>& axis_names, const DeviceState& state,
                        double dt, std::map<std::string, double>* commands) const {
  if (!commands) return;
  const double step_dt = std::isfinite(dt) && dt > 0 ? dt : 0.0;
  for (const AxisBinding& b : bindings_) {
    const auto it = std::find(axis_names.begin(), axis_names.end(), b.axis);
    if (it == axis_names.end()) continue;
    const size_t index = static_cast<size_t>(it - axis_names.begin());
    if (index >= state.axes.size()) continue;
    const double v = Shape(b, state.axes[index]);
    if (std::isnan(v)) continue;
    double command;
    if (b.mode == AxisMode::kPosition) {
      command = b.lo + (v + 1.0) / 2.0 * (b.hi - b.lo);
    } else {
      auto found = commands->find(b.actuator);
      double now = found == commands->end() ? 0.0 : found->second;
      if (!std::isfinite(now)) now = 0.0;
      // the full range is 2 wide: rate is the share of it per second at full deflection
      command = now + 2.0 * b.rate * v * step_dt;
    }
    (*commands)[b.actuator] = std::clamp(command, -1.0, 1.0);
  }
}

std::optional<double> AxisMapping::AxisFor(const std::string& axis,
                                           const std::map<std::string, double>& commands) const {
  for (const AxisBinding& b : bindings_) {
    if (b.axis != axis || b.mode != AxisMode::kPosition) continue;
    const auto found = commands.find(b.actuator);
    if (found == commands.end() || !std::isfinite(found->second)) return std::nullopt;
    // undo the position map, then the dead zone, then the inversion
    double v = 2.0 * (found->second - b.lo) / (b.hi - b.lo) - 1.0;
    v = std::clamp(v, -1.0, 1.0);
    if (v != 0.0) v = std::copysign(b.dead_zone + std::abs(v) * (1.0 - b.dead_zone), v);
    if (b.invert) v = -v;
    return v;
  }
  return std::nullopt;
}

bool AxisMapping::Check(const std::vector<std::string>& axis_names,
                        const std::vector<std::string>& actuators, std::string* error) const {
  std::string problems;
  for (const AxisBinding& b : bindings_) {
    const std::string where = Where(source_, b.line);
    if (std::find(axis_names.begin(), axis_names.end(), b.axis) == axis_names.end()) {
      problems += (problems.empty() ? "" : "\n") + where + "axis '" + b.axis +
                  "' is not on this device (its axes: " + Join(axis_names) + ")";
    }
    if (std::find(actuators.begin(), actuators.end(), b.actuator) == actuators.end()) {
      problems += (problems.empty() ? "" : "\n") + where + "actuator '" + b.actuator +
                  "' is not in the model (its actuators: " + Join(actuators) + ")";
    }
  }
  if (error) *error = problems;
  return problems.empty();
}

std::string FormatMapping(const AxisMapping& m) {
  std::ostringstream out;
  if (!m.device().empty()) out << "device " << m.device() << "\n";
  for (const AxisBinding& b : m.bindings()) {
    out << "axis " << b.axis << " " << b.actuator << " "
        << (b.mode == AxisMode::kPosition ? "position" : "rate");
    if (b.mode == AxisMode::kPosition) out << " range=" << Number(b.lo) << "," << Number(b.hi);
    if (b.mode == AxisMode::kRate) out << " rate=" << Number(b.rate);
    out << " dead_zone=" << Number(b.dead_zone) << (b.invert ? " invert" : "") << "\n";
  }
  const FeedbackConfig& f = m.feedback;
  out << "feedback " << (f.enabled ? "enabled" : "disabled") << " spring=" << Number(f.spring_n)
      << " damping=" << Number(f.damping) << " contact=" << Number(f.contact_gain)
      << " max=" << Number(f.max_force_n) << "\n";
  return out.str();
}

}  // namespace haptics
