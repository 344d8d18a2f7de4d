// Pilot input for the viewer: the keyboard and the mouse plus at most one other device
// (gamepad, SpaceMouse, Falcon), its axis mapping onto the glider's actuators, and the force fed
// back to the grip. The other device drives while it is connected; when it is not (absent,
// unplugged) the keyboard and the mouse do, starting from the commands as they are.
#ifndef GLIDER_VIEWER_PILOT_INPUT_H_
#define GLIDER_VIEWER_PILOT_INPUT_H_

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "haptics/axis_mapping.h"
#include "haptics/input_device.h"
#include "sim/glider_model.h"
#include "viewer/keyboard_device.h"
#include "viewer/mouse_device.h"

namespace glider::viewer {

class PilotInput {
 public:
  // device may be null (keyboard only: then the mapping is the keyboard's); CheckModel checks
  // the mapping against the device's (or the keyboard's) axes. `name` is what the pilot chose
  // (--device: "falcon-emulator" for the emulated Falcon, whose driver calls itself "falcon");
  // empty, the device's own name
  PilotInput(std::unique_ptr<haptics::InputDevice> device, haptics::AxisMapping mapping,
             std::string name = "");

  KeyboardDevice& keyboard() { return keyboard_; }
  MouseDevice& mouse() { return mouse_; }
  haptics::InputDevice* device() { return device_.get(); }
  // checks the mapping's axes and actuators against the device and a model; false with a
  // message naming the file and line
  bool CheckModel(const mjModel* m, std::string* error) const;

  // reads the devices and writes d->ctrl of the mapped actuators (unless `hold`: a schedule or
  // replay drives them, the devices are only read); dt is the real time since the last call.
  // `yield`: the flight software drives them (a mission) until the pilot moves an input; then
  // this call writes the pilot's commands as without it, and touched() says so.
  void Update(const mjModel* m, mjData* d, double dt, bool hold, bool yield = false);
  // the pilot moved an input in the last Update: an actuator key, the mouse stick deflected, or
  // the connected device's axes more than kTouchAxis from where they were when the yielding
  // began (a grip resting where it was left does not take over)
  bool touched() const { return touched_; }
  static constexpr double kTouchAxis = 0.05;
  // force feedback from the commands and the glider's contact force, sent to the device (zero
  // when not enabled: then d's contacts are not read)
  void Feedback(const mjModel* m, const mjData* d, const sim::GliderModel& g, bool enabled);
  // buttons of the connected device pressed since the last call (by name, rising edges)
  std::vector<std::string> TakeButtonPresses();
  // called each frame with whether the device drives and whether feedback is on (the Falcon
  // shows them on its LEDs)
  void set_indicator(std::function<void(bool driving, bool feedback)> f) {
    indicator_ = std::move(f);
  }
  // the force last sent to the device (N, device frame; zeros without one)
  const std::array<double, 3>& last_force() const { return last_force_; }
  // "keyboard", "falcon-emulator", "falcon not connected (unplugged: ...): keyboard" ...
  std::string Status() const;
  // the same in two parts for the panel: the device's name, and its state ("connected",
  // "homing: ...", "not connected (...): keyboard")
  const std::string& DeviceName() const { return name_; }
  std::string DeviceState() const;
  // the feedback settings (the mapping's, with enabled from the command line or the panel)
  haptics::FeedbackConfig& feedback() { return mapping_.feedback; }

 private:
  std::map<std::string, double> Commands(const mjModel* m, const mjData* d) const;
  KeyboardDevice keyboard_;
  haptics::AxisMapping keyboard_mapping_;
  MouseDevice mouse_;
  haptics::AxisMapping mouse_mapping_;
  std::unique_ptr<haptics::InputDevice> device_;
  haptics::AxisMapping mapping_;
  std::string name_;
  bool device_active_ = false;
  bool touched_ = false;
  std::vector<double> touch_reference_;  // the device's axes when yielding began (empty: not)
  std::array<double, 3> last_force_{0, 0, 0};
  std::vector<bool> buttons_before_;
  std::vector<std::string> pressed_;
  std::function<void(bool, bool)> indicator_;
};

// the glider's total contact force (world frame, N): what the seafloor or surface pushes with
void GliderContactForce(const mjModel* m, const mjData* d, const sim::GliderModel& g,
                        double force[3]);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PILOT_INPUT_H_
