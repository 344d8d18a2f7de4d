#include "viewer/mouse_device.h"

#include <algorithm>
#include <cstdlib>

namespace glider::viewer {

MouseDevice::MouseDevice() {
  state_.connected = true;
  state_.axes.assign(2, 0.0);
  state_.buttons.assign(1, false);
}

void MouseDevice::Press(double x, double y) {
  held_ = true;
  x0_ = x;
  y0_ = y;
  state_.buttons[0] = true;
  state_.axes = {0, 0};
}

void MouseDevice::Move(double x, double y) {
  if (!held_) return;
  state_.axes = {std::clamp((x - x0_) / kFullScalePx, -1.0, 1.0),
                 std::clamp((y - y0_) / kFullScalePx, -1.0, 1.0)};
}

void MouseDevice::Release() {
  held_ = false;
  state_.buttons[0] = false;
  state_.axes = {0, 0};
}

haptics::AxisMapping MouseDevice::DefaultMapping() {
  std::string error;
  // a full drag moves the battery over its whole range in 2 s and rolls it across in 1 s;
  // mass_roll + is to port, so a drag to the right is inverted to roll to starboard
  auto m = haptics::AxisMapping::Parse(
      "axis drag_y mass_x rate rate=0.5 dead_zone=0.05\n"
      "axis drag_x mass_roll rate rate=1 dead_zone=0.05 invert\n",
      "defaults:mouse", &error);
  if (!m) std::abort();  // a typo in the text above; the tests would catch it first
  return *m;
}

}  // namespace glider::viewer
