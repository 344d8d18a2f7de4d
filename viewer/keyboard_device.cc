#include "viewer/keyboard_device.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

namespace glider::viewer {

namespace {
const char* const kAxes[] = {"bladder", "mass_x", "mass_roll", "rudder"};
constexpr int kAxisCount = 4;
// the mass step's bounds (of the -1..1 axis): a press always moves it, and never a tenth of it
constexpr double kMinMassStep = 0.005, kMaxMassStep = 0.2;
}  // namespace

KeySteps KeyStepsFor(const mjModel* m, const mjData* d, const sim::GliderModel& g) {
  KeySteps steps = kDefaultKeySteps;
  if (g.mass_x < 0 || m->actuator_trntype[g.mass_x] != mjTRN_JOINT) return steps;
  const double lo = m->actuator_ctrlrange[2 * g.mass_x];
  const double hi = m->actuator_ctrlrange[2 * g.mass_x + 1];
  const int body = m->jnt_bodyid[m->actuator_trnid[2 * g.mass_x]];
  const int root = m->body_rootid[g.hull];
  const double moving = m->body_subtreemass[body], total = m->body_subtreemass[root];
  // the centre of buoyancy's height over the centre of gravity, along the hull's up axis
  const mjtNum* cb = g.cb_site >= 0 ? d->site_xpos + 3 * g.cb_site : d->xpos + 3 * g.hull;
  const mjtNum* cg = d->subtree_com + 3 * root;
  const mjtNum* rot = d->xmat + 9 * g.hull;  // row-major: column 2 is the hull's z in the world
  double h = 0;
  for (int k = 0; k < 3; ++k) h += (cb[k] - cg[k]) * rot[3 * k + 2];
  if (!(hi > lo) || !(moving > 0) || !(h > 0)) return steps;
  // at rest the moving mass's moment balances the righting one: moving * dx = total * h * tan
  const double dx = total * h * std::tan(kPitchPerPressDeg * M_PI / 180) / moving;
  steps[1] = std::clamp(2 * dx / (hi - lo), kMinMassStep, kMaxMassStep);
  return steps;
}

KeyboardDevice::KeyboardDevice() : pending_(kAxisCount, 0.0) {
  state_.connected = true;
  state_.axes.assign(kAxisCount, 0.0);
}

std::vector<std::string> KeyboardDevice::AxisNames() const {
  return std::vector<std::string>(std::begin(kAxes), std::end(kAxes));
}

bool KeyboardDevice::OnKey(int key) {
  int axis = -1, sign = 1;
  switch (key) {
    case GLFW_KEY_PAGE_UP: axis = 0; break;
    case GLFW_KEY_PAGE_DOWN: axis = 0; sign = -1; break;
    case GLFW_KEY_UP: axis = 1; break;
    case GLFW_KEY_DOWN: axis = 1; sign = -1; break;
    case GLFW_KEY_RIGHT: axis = 2; break;
    case GLFW_KEY_LEFT: axis = 2; sign = -1; break;
    case GLFW_KEY_PERIOD: axis = 3; break;
    case GLFW_KEY_COMMA: axis = 3; sign = -1; break;
    default: return false;
  }
  pending_[axis] += sign * steps_[axis];
  return true;
}

void KeyboardDevice::SyncFrom(const std::map<std::string, double>& commands) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (auto it = commands.find(kAxes[i]); it != commands.end()) state_.axes[i] = it->second;
  }
}

bool KeyboardDevice::pending() const {
  return std::any_of(pending_.begin(), pending_.end(), [](double p) { return p != 0; });
}

void KeyboardDevice::Poll() {
  for (int i = 0; i < kAxisCount; ++i) {
    state_.axes[i] = std::clamp(state_.axes[i] + pending_[i], -1.0, 1.0);
    pending_[i] = 0;
  }
}

}  // namespace glider::viewer
