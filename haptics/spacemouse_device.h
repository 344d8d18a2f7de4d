// A 3Dconnexion SpaceMouse through spacenavd and libspnav 1.0 (AF_UNIX protocol): six axes
// x, y, z, rx, ry, rz as libspnav reports them (x right, y up, z away from the user, each
// rotation by the right-hand rule about its axis, unless spacenavd is configured otherwise)
// normalised by a full-scale count, and the buttons. Poll never blocks: it drains pending
// events without waiting. Without spacenavd the device is not connected, says so in its status,
// and tries again at most once a second (a successful connect waits for spacenavd's reply to
// libspnav's protocol request, up to 0.3 s). libspnav keeps one connection per process, so make
// one SpaceMouseDevice at a time.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "haptics/input_device.h"

namespace haptics {

// the raw count that reads as full deflection (a SpaceNavigator reports about +-350)
constexpr double kSpaceMouseFullScale = 350.0;

class SpaceMouseDevice : public InputDevice {
 public:
  // full_scale: raw count that maps to +-1 (values beyond clamp); non-positive or NaN gives
  // kSpaceMouseFullScale
  explicit SpaceMouseDevice(double full_scale = kSpaceMouseFullScale);
  ~SpaceMouseDevice() override;
  SpaceMouseDevice(const SpaceMouseDevice&) = delete;
  SpaceMouseDevice& operator=(const SpaceMouseDevice&) = delete;

  std::string Name() const override { return "spacemouse"; }
  // x, y, z, rx, ry, rz
  std::vector<std::string> AxisNames() const override;
  // button_0 ... button_N-1 (N from spacenavd once connected; 2 before)
  std::vector<std::string> ButtonNames() const override;
  // connects (at most one try a second), then drains the pending events without blocking
  void Poll() override;
  const DeviceState& State() const override { return state_; }

  // how often Poll has tried to connect (for tests of the retry limit)
  int OpenAttempts() const { return open_attempts_; }
  double FullScale() const { return full_scale_; }

 private:
  void TryOpen();
  void Close(const std::string& status);

  double full_scale_;
  bool open_ = false;
  bool tried_ = false;
  std::chrono::steady_clock::time_point last_try_;
  int open_attempts_ = 0;
  std::array<int, 6> raw_{};
  DeviceState state_;
};

namespace spacemouse {

// six raw counts -> axes in [-1, 1]: count / full_scale, clamped
std::vector<double> NormalizeAxes(const std::array<int, 6>& raw, double full_scale);
// the socket libspnav connects to ($SPNAV_SOCKET, else /var/run/spnav.sock)
std::string SocketPath();

}  // namespace spacemouse
}  // namespace haptics
