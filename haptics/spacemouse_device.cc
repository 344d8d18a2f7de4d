// SpaceMouse over libspnav; see spacemouse_device.h.
#include "haptics/spacemouse_device.h"

#include <poll.h>
#include <signal.h>
#include <spnav.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace haptics {
namespace spacemouse {

std::vector<double> NormalizeAxes(const std::array<int, 6>& raw, double full_scale) {
  std::vector<double> axes(6, 0.0);
  if (!(full_scale > 0) || !std::isfinite(full_scale)) return axes;
  for (int i = 0; i < 6; ++i) axes[i] = std::clamp(raw[i] / full_scale, -1.0, 1.0);
  return axes;
}

std::string SocketPath() {
  const char* env = std::getenv("SPNAV_SOCKET");
  return env && *env ? env : "/var/run/spnav.sock";
}

}  // namespace spacemouse

namespace {

constexpr int kDefaultButtons = 2;
// libspnav's connection is process-wide: one owner at a time
bool g_connection_taken = false;

// libspnav writes to the daemon's socket while it opens; if the daemon has just gone, that
// write would raise SIGPIPE and end the viewer. Block SIGPIPE on this thread for the call and
// swallow one raised meanwhile, leaving the process's signal handling as it was.
class ScopedNoSigpipe {
 public:
  ScopedNoSigpipe() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    blocked_ = pthread_sigmask(SIG_BLOCK, &pipe_, &old_) == 0;
  }
  ~ScopedNoSigpipe() {
    if (!blocked_) return;
    if (!was_pending_) {
      const timespec zero = {0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) > 0) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t pipe_, old_;
  bool was_pending_ = false;
  bool blocked_ = false;
};

}  // namespace

SpaceMouseDevice::SpaceMouseDevice(double full_scale)
    : full_scale_(full_scale > 0 && std::isfinite(full_scale) ? full_scale
                                                               : kSpaceMouseFullScale) {
  state_.axes.assign(6, 0.0);
  state_.buttons.assign(kDefaultButtons, false);
  state_.status = "not polled yet";
}

SpaceMouseDevice::~SpaceMouseDevice() {
  if (open_) Close("");
}

std::vector<std::string> SpaceMouseDevice::AxisNames() const {
  return {"x", "y", "z", "rx", "ry", "rz"};
}

std::vector<std::string> SpaceMouseDevice::ButtonNames() const {
  std::vector<std::string> names;
  for (size_t i = 0; i < state_.buttons.size(); ++i) names.push_back("button_" + std::to_string(i));
  return names;
}

void SpaceMouseDevice::Close(const std::string& status) {
  if (open_) {
    spnav_close();
    g_connection_taken = false;
  }
  open_ = false;
  raw_ = {};
  state_.connected = false;
  state_.axes.assign(6, 0.0);
  std::fill(state_.buttons.begin(), state_.buttons.end(), false);
  state_.status = status;
}

void SpaceMouseDevice::TryOpen() {
  const auto now = std::chrono::steady_clock::now();
  if (tried_ && now - last_try_ < std::chrono::seconds(1)) return;
  tried_ = true;
  last_try_ = now;
  ++open_attempts_;
  if (g_connection_taken) {
    state_.status = "another SpaceMouseDevice holds libspnav's connection";
    return;
  }
  // no socket, no daemon: say so without asking libspnav, whose failed opens leak 48 bytes
  // each (libspnav 1.0), once a second for as long as the viewer waits
  const std::string path = spacemouse::SocketPath();
  struct stat st;
  const bool found = stat(path.c_str(), &st) == 0;
  if (!found || !S_ISSOCK(st.st_mode)) {
    state_.connected = false;
    state_.status = "spacenavd not running (cannot connect to " + path + ": " +
                    (found ? std::string("not a socket") : std::string(std::strerror(errno))) +
                    ")";
    return;
  }
  ScopedNoSigpipe no_sigpipe;
  errno = 0;
  if (spnav_open() == -1) {
    const int err = errno;
    state_.connected = false;
    state_.status = "spacenavd not running (cannot connect to " + spacemouse::SocketPath() +
                    (err ? std::string(": ") + std::strerror(err) : std::string()) + ")";
    return;
  }
  open_ = true;
  g_connection_taken = true;
  const int buttons = spnav_dev_buttons();
  state_.buttons.assign(buttons > 0 && buttons <= 64 ? buttons : kDefaultButtons, false);
  state_.connected = true;
  state_.status = "";
}

void SpaceMouseDevice::Poll() {
  if (!open_) {
    TryOpen();
    if (!open_) return;
  }
  spnav_event event;
  int type;
  while ((type = spnav_poll_event(&event)) != 0) {
    if (type == SPNAV_EVENT_MOTION) {
      raw_ = {event.motion.x,  event.motion.y,  event.motion.z,
              event.motion.rx, event.motion.ry, event.motion.rz};
    } else if (type == SPNAV_EVENT_BUTTON) {
      const int b = event.button.bnum;
      if (b >= 0 && b < 64) {
        if (b >= static_cast<int>(state_.buttons.size())) state_.buttons.resize(b + 1, false);
        state_.buttons[b] = event.button.press != 0;
      }
    }
  }
  // the daemon gone: the socket reads as closed (hang-up, or readable with nothing to read)
  const int fd = spnav_fd();
  bool lost = fd < 0;
  if (!lost) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0) {
      if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) lost = true;
      char byte;
      if (!lost && (p.revents & POLLIN) && ::recv(fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT) == 0) {
        lost = true;
      }
    }
  }
  if (lost) {
    Close("spacenavd not running (the connection closed)");
    return;
  }
  state_.axes = spacemouse::NormalizeAxes(raw_, full_scale_);
}

}  // namespace haptics
