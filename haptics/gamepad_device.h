// A gamepad through GLFW's joystick API (GLFW 3.3): six axes and GLFW's fifteen gamepad buttons,
// with SDL_GameControllerDB's mappings that GLFW carries, or raw joystick axes when the pad has
// no mapping. GLFW's joystick functions need glfwInit and the main thread: the viewer calls
// glfwInit before it makes a GamepadDevice and polls it from its main loop. Without glfwInit the
// device reports itself not connected with a status saying so; it never crashes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "haptics/input_device.h"

namespace haptics {

class GamepadDevice : public InputDevice {
 public:
  // joystick: GLFW's joystick index 0-15, or -1 for the first present (gamepads before raw
  // joysticks)
  explicit GamepadDevice(int joystick = -1);

  std::string Name() const override { return "gamepad"; }
  // left_x, left_y, right_x, right_y, left_trigger, right_trigger
  std::vector<std::string> AxisNames() const override;
  // GLFW's gamepad buttons: a, b, x, y, left_bumper, right_bumper, back, start, guide,
  // left_thumb, right_thumb, dpad_up, dpad_right, dpad_down, dpad_left
  std::vector<std::string> ButtonNames() const override;
  // reads the pad; finds it again after it was unplugged and plugged back
  void Poll() override;
  const DeviceState& State() const override { return state_; }

  // the joystick index in use (the one found, for -1), or -1 when none
  int Joystick() const { return active_; }
  // the pad's name as GLFW reports it ("" when none)
  const std::string& JoystickName() const { return joystick_name_; }

 private:
  int requested_;
  int active_ = -1;
  std::string joystick_name_;
  DeviceState state_;
};

namespace gamepad {

constexpr int kAxisCount = 6;
constexpr int kButtonCount = 15;

// a GLFW gamepad state (axes -1..1 with triggers resting at -1; buttons GLFW_PRESS/RELEASE)
// -> our axes and buttons: sticks as they are (y is +1 pulled back, toward the pilot), triggers
// as 0 (released) to 1 (fully pressed), everything clamped, NaN read as the rest value
void FromGamepad(const float axes[kAxisCount], const unsigned char buttons[kButtonCount],
                 DeviceState* state);
// raw joystick axes and buttons of a pad GLFW has no mapping for: the first four axes as the
// two sticks (the common layout), triggers at rest, the first fifteen buttons in order
void FromRawJoystick(const float* axes, int axis_count, const unsigned char* buttons,
                     int button_count, DeviceState* state);
// the state of an absent pad: all axes at rest, no button pressed, connected false, `status`
void Absent(const std::string& status, DeviceState* state);

}  // namespace gamepad
}  // namespace haptics
