// Which device axis drives which actuator, and how: a small line-based text format (described
// in haptics/README.md), the built-in defaults per device kind, and the arithmetic that turns
// axes into the normalised actuator commands the viewer writes to d->ctrl.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "haptics/force_feedback.h"
#include "haptics/input_device.h"

namespace haptics {

// position: the axis sets the command; rate: the axis moves the command at a speed
enum class AxisMode { kPosition, kRate };

// one `axis` line
struct AxisBinding {
  std::string axis;       // device axis name
  std::string actuator;   // MuJoCo actuator name: bladder, mass_x, mass_roll, rudder, ...
  AxisMode mode = AxisMode::kPosition;
  double lo = -1, hi = 1; // position mode: command (fraction of the actuator's ctrlrange, -1 =
                          // low end, +1 = high end) at axis -1 and +1
  double dead_zone = 0.05;// |axis| below this reads as 0; the rest rescaled so full deflection
                          // still reaches +-1
  bool invert = false;    // flip the axis before anything else
  double rate = 0.25;     // rate mode: fraction of the full range per second at full deflection
  int line = 0;           // source line, for messages
};

class AxisMapping {
 public:
  // reads a mapping file; nullopt with "FILE:LINE: what is wrong" (or "FILE: cannot open")
  static std::optional<AxisMapping> Load(const std::string& path, std::string* error);
  // parses mapping text; `source` names it in messages
  static std::optional<AxisMapping> Parse(const std::string& text, const std::string& source,
                                          std::string* error);
  // the built-in mapping of a device kind: "falcon", "gamepad", "spacemouse", "keyboard";
  // an unknown kind gives an empty mapping
  static AxisMapping Defaults(const std::string& device_kind);

  // the `axis` lines, in file order
  const std::vector<AxisBinding>& bindings() const { return bindings_; }
  // the `device` line, if any ("" otherwise)
  const std::string& device() const { return device_; }
  // where the mapping came from (file name, or "defaults:KIND")
  const std::string& source() const { return source_; }

  // commands: per actuator name, the normalised command in [-1,1]; position bindings
  // overwrite, rate bindings integrate over dt (a missing command starts at 0); result clamped
  // to [-1,1]; a NaN axis, or an axis the state lacks, leaves the command as it was. The
  // caller decides whether a disconnected device is applied at all.
  void Apply(const std::vector<std::string>& axis_names, const DeviceState& state, double dt,
             std::map<std::string, double>* commands) const;
  // the axis value (in [-1,1]) at which a position binding on `axis` reproduces the current
  // command; nullopt for rate/unbound axes or a missing command (used to pull the grip toward
  // the set-point). Inside the dead zone it gives 0.
  std::optional<double> AxisFor(const std::string& axis,
                                const std::map<std::string, double>& commands) const;
  // false with "SOURCE:LINE: ..." (one line per problem) naming an axis the device lacks or an
  // actuator the model lacks
  bool Check(const std::vector<std::string>& axis_names, const std::vector<std::string>& actuators,
             std::string* error) const;

  FeedbackConfig feedback;  // from `feedback` lines

  // the dead zone and inversion of one binding: raw axis -> effective axis in [-1, 1]
  static double Shape(const AxisBinding& binding, double raw);

 private:
  std::vector<AxisBinding> bindings_;
  std::string device_;
  std::string source_;
};

// the text of a mapping file equivalent to `mapping` (Parse of it gives the same mapping)
std::string FormatMapping(const AxisMapping& mapping);

}  // namespace haptics
