// SpaceMouse: normalisation; no spacenavd: not connected, a clear status, no blocking, at most
// one connection attempt a second; and a stand-in daemon: motion, buttons, the daemon going.
// SPNAV_SOCKET points libspnav at our own socket path, so the tests do not depend on whether
// the machine runs spacenavd.
#include "haptics/spacemouse_device.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace haptics {
namespace {

constexpr const char* kNoSocket = "/nonexistent-glider-test/spnav.sock";

TEST(SpaceMouse, NormalizeAxes) {
  const auto axes = spacemouse::NormalizeAxes({350, -175, 0, 700, -700, 35}, 350.0);
  ASSERT_EQ(axes.size(), 6u);
  EXPECT_DOUBLE_EQ(axes[0], 1.0);
  EXPECT_DOUBLE_EQ(axes[1], -0.5);
  EXPECT_DOUBLE_EQ(axes[2], 0.0);
  EXPECT_DOUBLE_EQ(axes[3], 1.0);   // clamped
  EXPECT_DOUBLE_EQ(axes[4], -1.0);  // clamped
  EXPECT_DOUBLE_EQ(axes[5], 0.1);
  EXPECT_EQ(spacemouse::NormalizeAxes({1, 2, 3, 4, 5, 6}, 0.0), std::vector<double>(6, 0.0));
  EXPECT_DOUBLE_EQ(spacemouse::NormalizeAxes({100, 0, 0, 0, 0, 0}, 200.0)[0], 0.5);
}

TEST(SpaceMouse, FullScaleIsConfigurable) {
  EXPECT_EQ(SpaceMouseDevice(500.0).FullScale(), 500.0);
  EXPECT_EQ(SpaceMouseDevice(-1.0).FullScale(), kSpaceMouseFullScale);
  EXPECT_EQ(SpaceMouseDevice().AxisNames(),
            (std::vector<std::string>{"x", "y", "z", "rx", "ry", "rz"}));
}

TEST(SpaceMouse, WithoutSpacenavdItSaysSoAndRetriesOnceASecond) {
  ASSERT_EQ(setenv("SPNAV_SOCKET", kNoSocket, 1), 0);
  EXPECT_EQ(spacemouse::SocketPath(), kNoSocket);
  SpaceMouseDevice mouse;
  EXPECT_FALSE(mouse.State().connected);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) mouse.Poll();
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(took, 0.5);  // never blocks (a generous bound for a loaded machine)
  EXPECT_FALSE(mouse.State().connected);
  EXPECT_EQ(mouse.State().status.rfind("spacenavd not running (cannot connect to " +
                                           std::string(kNoSocket),
                                       0),
            0u)
      << mouse.State().status;
  EXPECT_EQ(mouse.OpenAttempts(), 1);
  EXPECT_EQ(mouse.State().axes, std::vector<double>(6, 0.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  mouse.Poll();
  mouse.Poll();
  EXPECT_EQ(mouse.OpenAttempts(), 2);
  EXPECT_FALSE(mouse.State().connected);
}

// a stand-in for spacenavd on a temporary socket, speaking the little of its AF_UNIX protocol
// that libspnav 1.0 uses (facts from libspnav's proto.h): 32-bit words, events of eight
// (type: 0 motion, 1 press, 2 release; motion: x y z rx ry rz period; button: number), the
// protocol request answered with version 1, requests as eight words answered in kind
class FakeDaemon {
 public:
  FakeDaemon() {
    path_ = "/tmp/glider-spnav-test-" + std::to_string(getpid()) + ".sock";
    unlink(path_.c_str());
    listen_fd_ = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    ok_ = listen_fd_ >= 0 &&
          bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
          listen(listen_fd_, 1) == 0;
  }
  ~FakeDaemon() {
    if (thread_.joinable()) thread_.join();
    if (client_fd_ >= 0) close(client_fd_);
    if (listen_fd_ >= 0) close(listen_fd_);
    unlink(path_.c_str());
  }
  bool ok() const { return ok_; }
  const std::string& path() const { return path_; }

  // in the background: accept one client and answer its protocol and button-count requests
  void Serve(int buttons) {
    thread_ = std::thread([this, buttons] {
      pollfd p{listen_fd_, POLLIN, 0};
      if (poll(&p, 1, 3000) != 1) return;
      const int fd = accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) return;
      int32_t word = 0;
      if (!ReadFull(fd, &word, sizeof word)) return close(fd), void();
      const int32_t proto = (word & ~0xff) | 1;  // "version 1"
      if (write(fd, &proto, sizeof proto) != sizeof proto) return close(fd), void();
      int32_t request[8];
      if (ReadFull(fd, request, sizeof request)) {  // the button count
        int32_t reply[8] = {request[0], buttons, 0, 0, 0, 0, 0, 0};
        if (write(fd, reply, sizeof reply) != sizeof reply) return close(fd), void();
      }
      client_fd_ = fd;
    });
  }
  void Join() {
    if (thread_.joinable()) thread_.join();
  }
  bool Send(std::array<int32_t, 8> words) {
    return client_fd_ >= 0 && write(client_fd_, words.data(), 32) == 32;
  }
  void Hangup() {
    if (client_fd_ >= 0) close(client_fd_);
    client_fd_ = -1;
  }

 private:
  static bool ReadFull(int fd, void* buf, size_t n) {
    char* p = static_cast<char*>(buf);
    while (n > 0) {
      pollfd pf{fd, POLLIN, 0};
      if (poll(&pf, 1, 3000) != 1) return false;
      const ssize_t r = read(fd, p, n);
      if (r <= 0) return false;
      p += r;
      n -= static_cast<size_t>(r);
    }
    return true;
  }

  std::string path_;
  int listen_fd_ = -1;
  int client_fd_ = -1;
  bool ok_ = false;
  std::thread thread_;
};

TEST(SpaceMouse, ReadsMotionAndButtonsAndNoticesTheDaemonGoing) {
  FakeDaemon daemon;
  ASSERT_TRUE(daemon.ok());
  ASSERT_EQ(setenv("SPNAV_SOCKET", daemon.path().c_str(), 1), 0);
  daemon.Serve(3);
  SpaceMouseDevice mouse(350.0);
  mouse.Poll();
  daemon.Join();
  ASSERT_TRUE(mouse.State().connected) << mouse.State().status;
  EXPECT_EQ(mouse.State().status, "");
  EXPECT_EQ(mouse.ButtonNames(), (std::vector<std::string>{"button_0", "button_1", "button_2"}));
  EXPECT_EQ(mouse.State().axes, std::vector<double>(6, 0.0));

  ASSERT_TRUE(daemon.Send({0, 175, -350, 700, 0, 35, -35, 16}));
  ASSERT_TRUE(daemon.Send({1, 1, 0, 0, 0, 0, 0, 0}));  // button 1 pressed
  mouse.Poll();
  ASSERT_TRUE(mouse.State().connected);
  const std::vector<double> expected = {0.5, -1.0, 1.0, 0.0, 0.1, -0.1};
  ASSERT_EQ(mouse.State().axes.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(mouse.State().axes[i], expected[i], 1e-12) << i;
  EXPECT_TRUE(mouse.State().buttons.at(1));
  EXPECT_FALSE(mouse.State().buttons.at(0));

  // no new event: the axes keep their last value
  mouse.Poll();
  EXPECT_NEAR(mouse.State().axes[0], 0.5, 1e-12);
  ASSERT_TRUE(daemon.Send({2, 1, 0, 0, 0, 0, 0, 0}));  // released
  ASSERT_TRUE(daemon.Send({0, 0, 0, 0, 0, 0, 0, 16}));  // back at rest
  mouse.Poll();
  EXPECT_FALSE(mouse.State().buttons.at(1));
  EXPECT_EQ(mouse.State().axes, std::vector<double>(6, 0.0));

  daemon.Hangup();
  mouse.Poll();
  EXPECT_FALSE(mouse.State().connected);
  EXPECT_EQ(mouse.State().status, "spacenavd not running (the connection closed)");
  EXPECT_EQ(mouse.State().axes, std::vector<double>(6, 0.0));
}

}  // namespace
}  // namespace haptics
