// Gamepad over GLFW; see gamepad_device.h.
#include "haptics/gamepad_device.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

namespace haptics {
namespace gamepad {
namespace {

double Clean(double v, double rest) {
  if (!std::isfinite(v)) return rest;
  return std::clamp(v, -1.0, 1.0);
}

}  // namespace

void FromGamepad(const float axes[kAxisCount], const unsigned char buttons[kButtonCount],
                 DeviceState* state) {
  state->axes.assign(kAxisCount, 0.0);
  for (int i = 0; i < 4; ++i) state->axes[i] = Clean(axes[i], 0.0);
  for (int i = 4; i < 6; ++i) state->axes[i] = (Clean(axes[i], -1.0) + 1.0) / 2.0;
  state->buttons.assign(kButtonCount, false);
  for (int i = 0; i < kButtonCount; ++i) state->buttons[i] = buttons[i] == GLFW_PRESS;
}

void FromRawJoystick(const float* axes, int axis_count, const unsigned char* buttons,
                     int button_count, DeviceState* state) {
  state->axes.assign(kAxisCount, 0.0);
  for (int i = 0; i < 4 && axes && i < axis_count; ++i) state->axes[i] = Clean(axes[i], 0.0);
  state->buttons.assign(kButtonCount, false);
  for (int i = 0; i < kButtonCount && buttons && i < button_count; ++i) {
    state->buttons[i] = buttons[i] == GLFW_PRESS;
  }
}

void Absent(const std::string& status, DeviceState* state) {
  state->connected = false;
  state->axes.assign(kAxisCount, 0.0);
  state->buttons.assign(kButtonCount, false);
  state->status = status;
}

}  // namespace gamepad

namespace {

// true if GLFW refused the last call because glfwInit was not called (clears the error)
bool GlfwNotInitialized() { return glfwGetError(nullptr) == GLFW_NOT_INITIALIZED; }

}  // namespace

GamepadDevice::GamepadDevice(int joystick)
    : requested_(joystick >= GLFW_JOYSTICK_1 && joystick <= GLFW_JOYSTICK_LAST ? joystick : -1) {
  gamepad::Absent("not polled yet", &state_);
}

std::vector<std::string> GamepadDevice::AxisNames() const {
  return {"left_x", "left_y", "right_x", "right_y", "left_trigger", "right_trigger"};
}

std::vector<std::string> GamepadDevice::ButtonNames() const {
  return {"a",          "b",           "x",       "y",          "left_bumper",
          "right_bumper", "back",      "start",   "guide",      "left_thumb",
          "right_thumb", "dpad_up",    "dpad_right", "dpad_down", "dpad_left"};
}

void GamepadDevice::Poll() {
  glfwGetError(nullptr);  // start clean, so the check below sees only this call's error
  // which joystick: the requested one, or the first gamepad, else the first joystick
  int found = -1;
  if (requested_ >= 0) {
    if (glfwJoystickPresent(requested_)) found = requested_;
  } else {
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST && found < 0; ++j) {
      if (glfwJoystickPresent(j) && glfwJoystickIsGamepad(j)) found = j;
    }
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST && found < 0; ++j) {
      if (glfwJoystickPresent(j)) found = j;
    }
  }
  if (GlfwNotInitialized()) {
    active_ = -1;
    joystick_name_.clear();
    gamepad::Absent("GLFW is not initialised (glfwInit must come before the gamepad)", &state_);
    return;
  }
  if (found < 0) {
    active_ = -1;
    joystick_name_.clear();
    gamepad::Absent(requested_ >= 0 ? "no gamepad on joystick " + std::to_string(requested_)
                                    : "no gamepad on any joystick",
                    &state_);
    return;
  }
  active_ = found;
  const char* name = glfwGetJoystickName(found);
  joystick_name_ = name ? name : "";
  GLFWgamepadstate pad;
  if (glfwJoystickIsGamepad(found) && glfwGetGamepadState(found, &pad)) {
    gamepad::FromGamepad(pad.axes, pad.buttons, &state_);
    state_.status = "";
  } else {
    int axis_count = 0, button_count = 0;
    const float* axes = glfwGetJoystickAxes(found, &axis_count);
    const unsigned char* buttons = glfwGetJoystickButtons(found, &button_count);
    if (!axes) {  // unplugged between the calls
      gamepad::Absent("no gamepad on joystick " + std::to_string(found), &state_);
      active_ = -1;
      return;
    }
    gamepad::FromRawJoystick(axes, axis_count, buttons, button_count, &state_);
    state_.status = "no gamepad mapping for '" + joystick_name_ + "': raw axes";
  }
  state_.connected = true;
}

}  // namespace haptics
