// The one interface every pilot input device implements (keyboard, mouse, gamepad, SpaceMouse,
// Falcon): a few axes, a few buttons, a connection state and, for devices that have motors, a
// force output. The viewer polls devices once a frame on its main thread and maps axes to
// actuator commands with haptics::AxisMapping.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace haptics {

struct DeviceState {
  bool connected = false;
  std::vector<double> axes;    // each in [-1, 1]; 0 is the rest (centre) position
  std::vector<bool> buttons;   // true while pressed
  std::string status;          // short human text: "homing", "unplugged: ...", ""
};

class InputDevice {
 public:
  virtual ~InputDevice() = default;
  virtual std::string Name() const = 0;
  // names of the axes, as a mapping file refers to them ("x", "y", "z", "left_x", ...)
  virtual std::vector<std::string> AxisNames() const = 0;
  virtual std::vector<std::string> ButtonNames() const = 0;
  // brings State() up to date; never blocks for long and never throws
  virtual void Poll() = 0;
  virtual const DeviceState& State() const = 0;
  // force output in newtons, in the device's axis frame (same order as the first three axes);
  // devices without motors ignore it. Implementations clamp to what is safe for the device.
  virtual bool HasForceOutput() const { return false; }
  virtual void SetForce(const std::array<double, 3>& /*force_n*/) {}
};

}  // namespace haptics
