// The emulated Falcon itself: grip scripts (parsing, errors naming file:line, interpolation),
// the FTDI side's packets, presence faults.
#include "haptics/falcon_emulator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

namespace haptics::falcon {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "falcon_emu_" + std::to_string(getpid()) + "_" + name;
  std::ofstream out(path);
  out << text;
  return path;
}

TEST(FalconEmulatorScript, InterpolatesAndHolds) {
  const std::string path = WriteFile("ok.csv",
                                     "# a comment\n"
                                     "t,x,y,z,buttons\n"
                                     "0, 0, 0, 0.120, 0\n"
                                     "1, 0.02, -0.01, 0.130, 4\n"
                                     "\n"
                                     "2, 0.02, -0.01, 0.140, 1\n");
  GripScript script;
  std::string error;
  ASSERT_TRUE(GripScript::Load(path, &script, &error)) << error;
  EXPECT_EQ(script.t.size(), 3u);
  EXPECT_DOUBLE_EQ(script.Duration(), 2.0);
  EXPECT_TRUE(script.PositionAt(-1).isApprox(Vec3(0, 0, 0.120)));
  EXPECT_TRUE(script.PositionAt(0.5).isApprox(Vec3(0.01, -0.005, 0.125)));
  EXPECT_TRUE(script.PositionAt(1.5).isApprox(Vec3(0.02, -0.01, 0.135)));
  EXPECT_TRUE(script.PositionAt(9).isApprox(Vec3(0.02, -0.01, 0.140)));
  EXPECT_EQ(script.ButtonsAt(0.5), 0);
  EXPECT_EQ(script.ButtonsAt(1.0), 4);
  EXPECT_EQ(script.ButtonsAt(1.9), 4);
  EXPECT_EQ(script.ButtonsAt(5), 1);
  std::remove(path.c_str());
}

TEST(FalconEmulatorScript, ErrorsNameFileAndLine) {
  struct Case {
    const char* text;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"time,x,y,z\n0,0,0,0.1\n", ":1:", "header"},
      {"t,x,y,z\n0,0,0,0.1\n0.5,0,zero,0.1\n", ":3:", "column y"},
      {"t,x,y,z\n0,0,0,0.1\n0.5,0,0\n", ":3:", "expected 4 values"},
      {"t,x,y,z\n1,0,0,0.1\n0.5,0,0,0.1\n", ":3:", "t must increase"},
      {"t,x,y,z,buttons\n0,0,0,0.1,16\n", ":2:", "button mask"},
      {"t,x,y,z\n0,0,0,nan\n", ":2:", "finite"},
      {"t,x,y,z\n", ":1:", "no rows"},
      {"", ":1:", "empty"},
  };
  int index = 0;
  for (const Case& c : cases) {
    const std::string path = WriteFile("bad" + std::to_string(index++) + ".csv", c.text);
    std::string error;
    auto emulator = FalconEmulator::FromScript(path, &error);
    EXPECT_EQ(emulator, nullptr) << c.text;
    EXPECT_NE(error.find(path + c.where), std::string::npos) << error;
    EXPECT_NE(error.find(c.what), std::string::npos) << error;
    std::remove(path.c_str());
  }
  std::string error;
  EXPECT_EQ(FalconEmulator::FromScript("/nonexistent/grip.csv", &error), nullptr);
  EXPECT_NE(error.find("/nonexistent/grip.csv"), std::string::npos);
}

TEST(FalconEmulatorPresence, NoDeviceAccessDeniedAndUnplug) {
  EmulatorOptions absent;
  absent.no_device = true;
  FalconEmulator nothing(absent);
  EXPECT_EQ(nothing.Open(usb::kFalconVendorId, usb::kFalconProductId).kind,
            usb::ErrorKind::kNoDevice);

  EmulatorOptions locked;
  locked.access_denied = true;
  FalconEmulator denied(locked);
  const usb::Status status = denied.Open(usb::kFalconVendorId, usb::kFalconProductId);
  EXPECT_EQ(status.kind, usb::ErrorKind::kAccessDenied);
  EXPECT_NE(status.detail.find("udev"), std::string::npos);

  FalconEmulator other;
  EXPECT_EQ(other.Open(0x1234, 0x5678).kind, usb::ErrorKind::kNoDevice);

  EmulatorOptions timed;
  timed.unplug_after_ms = 30;
  FalconEmulator emulator(timed);
  ASSERT_TRUE(emulator.Open(usb::kFalconVendorId, usb::kFalconProductId).ok());
  uint8_t buffer[64];
  size_t received = 0;
  EXPECT_TRUE(emulator.BulkRead(buffer, sizeof(buffer), &received, 100).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_EQ(emulator.BulkRead(buffer, sizeof(buffer), &received, 100).kind,
            usb::ErrorKind::kDisconnected);
  EXPECT_EQ(emulator.ControlOut(9, 1, 100).kind, usb::ErrorKind::kDisconnected);
  EXPECT_EQ(emulator.Open(usb::kFalconVendorId, usb::kFalconProductId).kind,
            usb::ErrorKind::kNoDevice);
}

TEST(FalconEmulatorFtdi, IdlePacketsFollowTheLatencyTimer) {
  FalconEmulator emulator;
  ASSERT_TRUE(emulator.Open(usb::kFalconVendorId, usb::kFalconProductId).ok());
  ASSERT_TRUE(emulator.ControlOut(9, 5, 100).ok());  // latency 5 ms
  uint8_t buffer[512];
  size_t received = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(emulator.BulkRead(buffer, sizeof(buffer), &received, 100).ok());
    EXPECT_EQ(received, 2u);  // status bytes only
  }
  const double ms = std::chrono::duration<double, std::milli>(
      std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(ms, 40.0);  // ten expiries of a 5 ms timer, the first may come at once
  // a read shorter than the timer times out cleanly
  EXPECT_EQ(emulator.BulkRead(buffer, sizeof(buffer), &received, 1).kind,
            usb::ErrorKind::kTimeout);
  EXPECT_EQ(received, 0u);
  EXPECT_EQ(emulator.Snapshot().latency_ms, 5);
}

TEST(FalconEmulatorFtdi, RunningFirmwareAnswersOnlyAtItsRate) {
  EmulatorOptions options;
  options.firmware_running = true;
  FalconEmulator emulator(options);
  ASSERT_TRUE(emulator.Open(usb::kFalconVendorId, usb::kFalconProductId).ok());
  const Frame command = EncodeCommand(CommandFrame{});
  size_t written = 0;
  // still at the power-on 9600: the bytes are garbage to the DSP
  ASSERT_TRUE(emulator.BulkWrite(command.data(), command.size(), &written, 100).ok());
  EXPECT_EQ(emulator.Snapshot().commands, 0u);
  ASSERT_TRUE(emulator.ControlOut(3, 0x0002, 100).ok());
  ASSERT_TRUE(emulator.BulkWrite(command.data(), command.size(), &written, 100).ok());
  EXPECT_EQ(emulator.Snapshot().commands, 1u);
  EXPECT_EQ(emulator.Snapshot().replies, 1u);
}

}  // namespace
}  // namespace haptics::falcon
