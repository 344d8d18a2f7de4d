// The keyboard as an input device: one axis per actuator (bladder, mass_x, mass_roll, rudder),
// moved in steps by keys. It always works, so it is also the fallback when another device is
// lost: before each use it picks up the commands as they are, so nothing jumps.
#ifndef GLIDER_VIEWER_KEYBOARD_DEVICE_H_
#define GLIDER_VIEWER_KEYBOARD_DEVICE_H_

#include <array>
#include <map>
#include <string>

#include <mujoco/mujoco.h>

#include "haptics/input_device.h"
#include "sim/glider_model.h"

namespace glider::viewer {

// what one key press moves each axis (bladder, mass_x, mass_roll, rudder), in the axis' units:
// -1..1 spans the actuator's ctrlrange
using KeySteps = std::array<double, 4>;

// one press: the bladder 5 % of its range, the roll and rudder 2 %; the mass as far as tilts
// this glider, trimmed at rest, by kPitchPerPressDeg (from its mass, the moving mass and the
// height of its centre of buoyancy over its centre of gravity), so that the README's recipe
// (PageDown six times, Up ten times) dives every glider at a sensible pitch: the Slocum's
// 2 mm a press, the Seaglider's 1 mm (its 2 % would have dived it at -57 deg). A glider whose
// static stability cannot be read (no centre of buoyancy above the centre of gravity) gets 2 %
// of the mass range. d must be forward-computed (positions and centres of mass).
constexpr double kPitchPerPressDeg = 3.7;
KeySteps KeyStepsFor(const mjModel* m, const mjData* d, const sim::GliderModel& g);
constexpr KeySteps kDefaultKeySteps = {0.1, 0.04, 0.04, 0.04};

class KeyboardDevice : public haptics::InputDevice {
 public:
  KeyboardDevice();
  std::string Name() const override { return "keyboard"; }
  std::vector<std::string> AxisNames() const override;
  std::vector<std::string> ButtonNames() const override { return {}; }
  void Poll() override;
  const haptics::DeviceState& State() const override { return state_; }

  // handles a GLFW key press; true if it was one of the actuator keys
  bool OnKey(int key);
  // starts from these normalised commands (per actuator name, in [-1, 1])
  void SyncFrom(const std::map<std::string, double>& commands);
  // an actuator key was pressed since the last Poll
  bool pending() const;
  // the steps of one press from now on (KeyStepsFor a glider)
  void set_steps(const KeySteps& steps) { steps_ = steps; }
  const KeySteps& steps() const { return steps_; }

 private:
  haptics::DeviceState state_;
  std::vector<double> pending_;  // steps pressed since the last Poll, per axis
  KeySteps steps_ = kDefaultKeySteps;
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_KEYBOARD_DEVICE_H_
