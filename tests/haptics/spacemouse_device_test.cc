// SpaceMouse: normalisation, and no spacenavd: not connected, a clear status, no blocking, at
// most one connection attempt a second. SPNAV_SOCKET points libspnav at a socket that does not
// exist, so the test does not depend on whether the machine runs spacenavd.
#include "haptics/spacemouse_device.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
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

}  // namespace
}  // namespace haptics
