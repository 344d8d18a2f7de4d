// Gamepad: the conversion of GLFW's state, and an absent pad without a display (ctest runs with
// no DISPLAY, where glfwInit fails: the device must say so, not crash).
#include "haptics/gamepad_device.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace haptics {
namespace {

TEST(Gamepad, FromGamepadState) {
  const float axes[6] = {0.5f, -1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), -1.0f, 1.0f};
  unsigned char buttons[15] = {};
  buttons[0] = GLFW_PRESS;   // a
  buttons[14] = GLFW_PRESS;  // dpad_left
  DeviceState s;
  gamepad::FromGamepad(axes, buttons, &s);
  ASSERT_EQ(s.axes.size(), 6u);
  EXPECT_FLOAT_EQ(s.axes[0], 0.5);
  EXPECT_FLOAT_EQ(s.axes[1], -1.0);
  EXPECT_EQ(s.axes[2], 1.0);  // clamped
  EXPECT_EQ(s.axes[3], 0.0);  // NaN reads as the rest
  EXPECT_EQ(s.axes[4], 0.0);  // trigger released
  EXPECT_EQ(s.axes[5], 1.0);  // trigger pressed
  ASSERT_EQ(s.buttons.size(), 15u);
  EXPECT_TRUE(s.buttons[0]);
  EXPECT_FALSE(s.buttons[1]);
  EXPECT_TRUE(s.buttons[14]);
}

TEST(Gamepad, FromRawJoystick) {
  const float axes[3] = {0.25f, -0.5f, 0.75f};  // only three axes
  const unsigned char buttons[2] = {GLFW_RELEASE, GLFW_PRESS};
  DeviceState s;
  gamepad::FromRawJoystick(axes, 3, buttons, 2, &s);
  ASSERT_EQ(s.axes.size(), 6u);
  EXPECT_FLOAT_EQ(s.axes[0], 0.25);
  EXPECT_FLOAT_EQ(s.axes[1], -0.5);
  EXPECT_FLOAT_EQ(s.axes[2], 0.75);
  EXPECT_EQ(s.axes[3], 0.0);
  EXPECT_EQ(s.axes[4], 0.0);
  ASSERT_EQ(s.buttons.size(), 15u);
  EXPECT_TRUE(s.buttons[1]);
  EXPECT_FALSE(s.buttons[2]);
  gamepad::FromRawJoystick(nullptr, 0, nullptr, 0, &s);
  EXPECT_EQ(s.axes, std::vector<double>(6, 0.0));
}

TEST(Gamepad, NamesMatchTheState) {
  GamepadDevice pad;
  EXPECT_EQ(pad.AxisNames().size(), 6u);
  EXPECT_EQ(pad.AxisNames()[1], "left_y");
  EXPECT_EQ(pad.ButtonNames().size(), 15u);
  EXPECT_EQ(pad.ButtonNames()[11], "dpad_up");
  EXPECT_EQ(pad.State().axes.size(), 6u);
  EXPECT_FALSE(pad.State().connected);
}

TEST(Gamepad, WithoutGlfwInitItSaysSo) {
  // glfwInit has not been called in this process yet
  GamepadDevice pad(3);
  pad.Poll();
  EXPECT_FALSE(pad.State().connected);
  EXPECT_EQ(pad.State().status, "GLFW is not initialised (glfwInit must come before the gamepad)");
  EXPECT_EQ(pad.State().axes, std::vector<double>(6, 0.0));
  EXPECT_EQ(pad.Joystick(), -1);
}

TEST(Gamepad, AbsentPadAfterGlfwInit) {
  // with a display (a desktop, Xvfb) glfwInit works and joystick 15 is, in practice, empty;
  // without one glfwInit fails and the device keeps saying GLFW is not initialised
  glfwSetErrorCallback(nullptr);
  const bool initialised = glfwInit() == GLFW_TRUE;
  GamepadDevice pad(GLFW_JOYSTICK_LAST);
  for (int i = 0; i < 3; ++i) pad.Poll();
  EXPECT_FALSE(pad.State().connected);
  EXPECT_EQ(pad.State().status,
            initialised ? "no gamepad on joystick 15"
                        : "GLFW is not initialised (glfwInit must come before the gamepad)");
  if (initialised) glfwTerminate();
}

}  // namespace
}  // namespace haptics
