#include "viewer/pilot_input.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "haptics/force_feedback.h"
#include "viewer/round_off.h"

namespace glider::viewer {

PilotInput::PilotInput(std::unique_ptr<haptics::InputDevice> device, haptics::AxisMapping mapping,
                       std::string name)
    : keyboard_mapping_(haptics::AxisMapping::Defaults("keyboard")),
      mouse_mapping_(MouseDevice::DefaultMapping()),
      device_(std::move(device)),
      mapping_(std::move(mapping)),
      name_(!name.empty() ? std::move(name) : device_ ? device_->Name() : "keyboard") {
  // without a device the mapping is the keyboard's
  if (!device_) keyboard_mapping_ = mapping_;
}

bool PilotInput::CheckModel(const mjModel* m, std::string* error) const {
  std::vector<std::string> actuators;
  for (int i = 0; i < m->nu; ++i) actuators.push_back(mj_id2name(m, mjOBJ_ACTUATOR, i));
  // the keyboard's own defaults cover every glider actuator there is, whether a model has it
  if (!device_ && mapping_.source().rfind("defaults:", 0) == 0) return true;
  return mapping_.Check(device_ ? device_->AxisNames() : keyboard_.AxisNames(), actuators, error);
}

// normalised commands of the named actuators: -1 at the low end of ctrlrange, +1 at the high end
std::map<std::string, double> PilotInput::Commands(const mjModel* m, const mjData* d) const {
  std::map<std::string, double> c;
  for (int i = 0; i < m->nu; ++i) {
    const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
    if (hi > lo) c[mj_id2name(m, mjOBJ_ACTUATOR, i)] = 2 * (d->ctrl[i] - lo) / (hi - lo) - 1;
  }
  return c;
}

void PilotInput::Update(const mjModel* m, mjData* d, double dt, bool hold, bool yield) {
  if (device_) device_->Poll();
  std::map<std::string, double> commands = Commands(m, d);
  const std::map<std::string, double> before = commands;
  device_active_ = device_ && device_->State().connected;
  if (device_active_) {
    const auto& now = device_->State().buttons;
    const auto names = device_->ButtonNames();
    for (size_t i = 0; i < now.size() && i < names.size(); ++i) {
      if (now[i] && !(i < buttons_before_.size() && buttons_before_[i])) pressed_.push_back(names[i]);
    }
    buttons_before_ = now;
  }
  keyboard_.SyncFrom(commands);
  touched_ = false;
  if (!yield) touch_reference_.clear();
  if (device_active_) {
    // the device drives: a grip or stick the pilot moved away from where it rested, and (for
    // a position binding) away from where the commands put it; force feedback pulling the grip
    // along with the flight software's set points is not the pilot
    const std::vector<double>& axes = device_->State().axes;
    const std::vector<std::string> names = device_->AxisNames();
    if (yield && touch_reference_.size() != axes.size()) touch_reference_ = axes;
    for (size_t i = 0; yield && i < axes.size(); ++i) {
      if (!std::isfinite(axes[i])) continue;
      const std::optional<double> target =
          i < names.size() ? mapping_.AxisFor(names[i], commands) : std::nullopt;
      const bool away = !target || std::abs(axes[i] - *target) > kTouchAxis;
      if (!away || !std::isfinite(touch_reference_[i])) {
        touch_reference_[i] = axes[i];  // following the set points, or first read
      } else if (std::abs(axes[i] - touch_reference_[i]) > kTouchAxis) {
        touched_ = true;
      }
    }
  } else {
    touched_ = keyboard_.pending();
  }
  keyboard_.Poll();
  if (device_active_) {
    mapping_.Apply(device_->AxisNames(), device_->State(), dt, &commands);
  } else {
    keyboard_mapping_.Apply(keyboard_.AxisNames(), keyboard_.State(), dt, &commands);
    if (mouse_.held()) {
      const std::map<std::string, double> unmoused = commands;
      mouse_mapping_.Apply(mouse_.AxisNames(), mouse_.State(), dt, &commands);
      touched_ |= commands != unmoused;  // deflected past the dead zone
    }
  }
  if (hold || (yield && !touched_)) return;
  for (int i = 0; i < m->nu; ++i) {
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, i);
    auto it = commands.find(name);
    if (it == commands.end() || !std::isfinite(it->second) || it->second == before.at(name)) {
      continue;  // untouched: the panel's sliders may have set it
    }
    const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
    d->ctrl[i] = SnapZero(lo + (std::clamp(it->second, -1.0, 1.0) + 1) / 2 * (hi - lo), hi - lo);
  }
}

void GliderContactForce(const mjModel* m, const mjData* d, const sim::GliderModel& g,
                        double force[3]) {
  force[0] = force[1] = force[2] = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->body_rootid[m->geom_bodyid[c.geom[0]]];
    const int b2 = m->body_rootid[m->geom_bodyid[c.geom[1]]];
    const int root = m->body_rootid[g.hull];
    if (b1 != root && b2 != root) continue;
    mjtNum local[6], world[3];
    mj_contactForce(m, d, i, local);
    // the contact frame's rows are its axes in world coordinates; the force acts on geom[1]'s
    // body along +normal, so flip it when the glider owns geom[0]
    mju_mulMatTVec(world, c.frame, local, 3, 3);
    const double sign = b2 == root ? 1 : -1;
    for (int k = 0; k < 3; ++k) force[k] += sign * world[k];
  }
}

void PilotInput::Feedback(const mjModel* m, const mjData* d, const sim::GliderModel& g,
                          bool enabled) {
  if (!device_ || !device_->HasForceOutput()) return;
  mapping_.feedback.enabled = enabled;
  const auto names = device_->AxisNames();
  const auto& axes_now = device_->State().axes;
  std::array<double, 3> axes{0, 0, 0}, target{NAN, NAN, NAN}, contact{0, 0, 0};
  const auto commands = Commands(m, d);
  for (int k = 0; k < 3 && k < static_cast<int>(names.size()); ++k) {
    if (k < static_cast<int>(axes_now.size())) axes[k] = axes_now[k];
    if (auto a = mapping_.AxisFor(names[k], commands)) target[k] = *a;
  }
  if (enabled) GliderContactForce(m, d, g, contact.data());
  if (indicator_) indicator_(device_active_, enabled);
  last_force_ = device_active_ ? haptics::FeedbackForce(mapping_.feedback, axes, target, contact)
                               : std::array<double, 3>{0, 0, 0};
  device_->SetForce(last_force_);
}

std::vector<std::string> PilotInput::TakeButtonPresses() {
  std::vector<std::string> out;
  out.swap(pressed_);
  return out;
}

std::string PilotInput::Status() const {
  if (!device_) return name_;
  const auto& s = device_->State();
  if (s.connected) return name_ + (s.status.empty() ? "" : " (" + s.status + ")");
  return name_ + " " + DeviceState();
}

std::string PilotInput::DeviceState() const {
  if (!device_) return "keys and mouse";
  const auto& s = device_->State();
  if (s.connected) return s.status.empty() ? "connected" : s.status;
  return "not connected" + (s.status.empty() ? "" : " (" + s.status + ")") + ": keyboard";
}

}  // namespace glider::viewer
