// The mouse as an input device: a stick under the right button. Held down over the views, the
// pointer's offset from where it was pressed gives two axes (drag_x right, drag_y up, full
// deflection at kFullScalePx); released, both are 0. The viewer maps them in rate mode, so
// holding the drag keeps moving the set points, like the keys but proportional.
#ifndef GLIDER_VIEWER_MOUSE_DEVICE_H_
#define GLIDER_VIEWER_MOUSE_DEVICE_H_

#include <string>

#include "haptics/axis_mapping.h"
#include "haptics/input_device.h"

namespace glider::viewer {

class MouseDevice : public haptics::InputDevice {
 public:
  static constexpr double kFullScalePx = 120;
  MouseDevice();
  std::string Name() const override { return "mouse"; }
  std::vector<std::string> AxisNames() const override { return {"drag_x", "drag_y"}; }
  std::vector<std::string> ButtonNames() const override { return {"right"}; }
  void Poll() override {}
  const haptics::DeviceState& State() const override { return state_; }

  // framebuffer pixels, bottom-up
  void Press(double x, double y);
  void Move(double x, double y);
  void Release();
  bool held() const { return held_; }

  // drag_y -> mass_x (up: forward, nose down), drag_x -> mass_roll, both rate mode
  static haptics::AxisMapping DefaultMapping();

 private:
  haptics::DeviceState state_;
  bool held_ = false;
  double x0_ = 0, y0_ = 0;
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_MOUSE_DEVICE_H_
