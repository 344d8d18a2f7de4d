// FalconDevice, the real driver code, against the emulated Falcon: positions, buttons, homing,
// LEDs, forces, the loop rate, garbage on the line and unplugging.
#include "haptics/falcon_device.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <random>
#include <thread>

#include "haptics/falcon_emulator.h"
#include "haptics/falcon_protocol.h"

namespace haptics::falcon {
namespace {

using Clock = std::chrono::steady_clock;

// one encoder count moves the grip by well under 0.1 mm; FK stops at 1e-10 rad
constexpr double kPositionTolerance = 5e-4;

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "falcon_dev_" + std::to_string(getpid()) + "_" + name;
}

constexpr std::array<int16_t, 3> kRest = {0, 0, 0};

bool Near(const Vec3& a, const Vec3& b) { return (a - b).norm() < kPositionTolerance; }

double ElapsedMs(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// waits (polling) until pred() or timeout; true if pred() held
template <typename Pred>
bool WaitFor(Pred pred, int timeout_ms = 2000) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (Clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

FalconOptions FastOptions() {
  FalconOptions options;
  options.detect_cycles = 30;
  options.handshake_tries = 5;
  options.max_upload_tries = 2;
  return options;
}

// a device on an emulator with firmware running; `emulator` keeps a raw pointer for the test
std::unique_ptr<FalconDevice> OpenRunning(EmulatorOptions emulator_options,
                                          FalconOptions options, FalconEmulator** emulator) {
  emulator_options.firmware_running = true;
  auto owned = std::make_unique<FalconEmulator>(emulator_options);
  *emulator = owned.get();
  std::string error;
  auto device = FalconDevice::Open(std::move(owned), options, &error);
  EXPECT_NE(device, nullptr) << error;
  return device;
}

TEST(FalconDevice, NamesAndInterface) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->Name(), "falcon");
  EXPECT_EQ(device->AxisNames(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(device->ButtonNames(),
            (std::vector<std::string>{"plus", "forward", "centre", "minus"}));
  EXPECT_TRUE(device->HasForceOutput());
  device->Poll();
  EXPECT_TRUE(device->State().connected);
  EXPECT_EQ(device->State().axes.size(), 3u);
  EXPECT_EQ(device->State().buttons.size(), 4u);
}

TEST(FalconDevice, PositionFollowsTheEmulatedGrip) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  const Vec3 targets[] = {Vec3(0, 0, 0.125), Vec3(0.025, 0, 0.110), Vec3(-0.02, 0.015, 0.140),
                          Vec3(0.01, -0.028, 0.100), Vec3(-0.03, -0.03, 0.155)};
  for (const Vec3& target : targets) {
    emulator->SetGripPosition(target);
    EXPECT_TRUE(WaitFor([&] { return Near(device->GripPosition(), target); }))
        << "target " << target.transpose() << " got " << device->GripPosition().transpose();
    device->Poll();
    const DeviceState& state = device->State();
    const std::array<double, 3> expected = NormalizedAxes(target);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(state.axes[i], expected[i], 0.02) << "axis " << i;
      EXPECT_TRUE(std::isfinite(state.axes[i]));
    }
    EXPECT_EQ(state.status, "");
  }
  EXPECT_EQ(device->Stats().fk_failures, 0u);
}

TEST(FalconDevice, Buttons) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  emulator->SetButtons(kButtonPlus | kButtonMinus);
  EXPECT_TRUE(WaitFor([&] {
    device->Poll();
    return device->State().buttons == std::vector<bool>{true, false, false, true};
  }));
  emulator->SetButtons(kButtonForward | kButtonCentre);
  EXPECT_TRUE(WaitFor([&] {
    device->Poll();
    return device->State().buttons == std::vector<bool>{false, true, true, false};
  }));
}

TEST(FalconDevice, HomingSequence) {
  FalconEmulator* emulator = nullptr;
  auto device = OpenRunning({}, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  device->SetLeds(false, true, true);
  device->SetForce({0, 0, -4});
  emulator->SetGripPosition(Vec3(0.02, 0.0, 0.125));
  // homing: the homing bit and the red LED, no force, axes held at centre
  ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().commands > 20; }));
  device->Poll();
  EXPECT_TRUE(device->State().connected);
  EXPECT_EQ(device->State().status, "homing: pull the grip out and push it in");
  EXPECT_EQ(device->State().axes, (std::vector<double>{0, 0, 0}));
  EXPECT_FALSE(device->Homed());
  EmulatorSnapshot snapshot = emulator->Snapshot();
  EXPECT_EQ(snapshot.flags, kFlagHoming | kFlagLedRed);
  EXPECT_EQ(snapshot.motor, (std::array<int16_t, 3>{0, 0, 0}));
  // the position is still tracked while homing
  EXPECT_LT((device->GripPosition() - Vec3(0.02, 0.0, 0.125)).norm(), kPositionTolerance);

  // pull out, push half way: two of three axes homed, still homing
  emulator->SetGripPosition(Vec3(0, 0, 0.175));
  ASSERT_TRUE(WaitFor([&] {
    return (device->GripPosition() - Vec3(0, 0, 0.175)).norm() < kPositionTolerance;
  }));
  emulator->SetGripPosition(Vec3(0, 0, 0.158));
  ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().homed == 0x3; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  device->Poll();
  EXPECT_FALSE(device->Homed());
  EXPECT_EQ(device->State().status, "homing: pull the grip out and push it in");

  // all the way in: homed, the pilot's LEDs, forces flow
  emulator->SetGripPosition(Vec3(0, 0, 0.125));
  ASSERT_TRUE(WaitFor([&] { return device->Homed(); }));
  ASSERT_TRUE(
      WaitFor([&] { return emulator->Snapshot().flags == (kFlagLedGreen | kFlagLedBlue); }));
  device->Poll();
  EXPECT_EQ(device->State().status, "");
  EXPECT_TRUE(WaitFor([&] { return emulator->Snapshot().motor != kRest; }));
}

TEST(FalconDevice, NoHomingRequired) {
  FalconEmulator* emulator = nullptr;
  FalconOptions options = FastOptions();
  options.require_homing = false;
  auto device = OpenRunning({}, options, &emulator);
  ASSERT_NE(device, nullptr);
  device->SetLeds(true, false, false);
  emulator->SetGripPosition(Vec3(0.015, 0, 0.125));
  ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().commands > 10; }));
  EXPECT_TRUE(WaitFor([&] { return emulator->Snapshot().flags == kFlagLedRed; }));
  ASSERT_TRUE(WaitFor([&] {
    return (device->GripPosition() - Vec3(0.015, 0, 0.125)).norm() < kPositionTolerance;
  }));
  device->Poll();
  EXPECT_EQ(device->State().status, "");
  EXPECT_NEAR(device->State().axes[0], 0.5, 0.02);
}

TEST(FalconDevice, ForceBecomesClampedMotorCommands) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  const Vec3 grip(0.01, -0.005, 0.12);
  emulator->SetGripPosition(grip);
  ASSERT_TRUE(WaitFor([&] { return (device->GripPosition() - grip).norm() < kPositionTolerance; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // settle the warm start

  auto expect_commands = [&](const Vec3& force_n, const Vec3& applied_n) {
    device->SetForce({force_n.x(), force_n.y(), force_n.z()});
    const std::array<int16_t, 3> expected =
        ForceToMotorCommands(device->GripPosition(), applied_n);
    EXPECT_TRUE(WaitFor([&] { return emulator->Snapshot().motor == expected; }))
        << "force " << force_n.transpose();
    return expected;
  };
  const auto small = expect_commands(Vec3(0, 0, -2), Vec3(0, 0, -2));
  EXPECT_NE(small, (std::array<int16_t, 3>{0, 0, 0}));
  // far beyond what the Falcon may push: clamped to kMaxForceN along the same direction
  const auto big = expect_commands(Vec3(0, 0, -100), Vec3(0, 0, -kMaxForceN));
  for (int i = 0; i < 3; ++i) EXPECT_GE(std::abs(big[i]), std::abs(small[i]));
  // garbage forces: nothing
  const double nan = std::nan("");
  const auto none = expect_commands(Vec3(nan, 1, 1), Vec3::Zero());
  EXPECT_EQ(none, (std::array<int16_t, 3>{0, 0, 0}));
}

TEST(FalconDevice, LoopRateIsMeasured) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const double hz = device->MeasuredLoopHz();
  const FalconStats stats = device->Stats();
  std::printf("measured loop rate with the emulator: %.0f Hz (%llu cycles, %llu replies, "
              "%llu missed)\n", hz, static_cast<unsigned long long>(stats.cycles),
              static_cast<unsigned long long>(stats.replies),
              static_cast<unsigned long long>(stats.missed));
  RecordProperty("loop_hz", static_cast<int>(hz));
  EXPECT_GT(hz, 100.0);
  EXPECT_LE(hz, 1100.0);  // paced at loop_hz = 1000
}

TEST(FalconDevice, SurvivesGarbageOnTheLine) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  emulated.corrupt_every = 3;
  emulated.partial_every = 7;
  emulated.noise_every = 5;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  const Vec3 grip(-0.01, 0.02, 0.13);
  emulator->SetGripPosition(grip);
  ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().replies > 200; }, 3000));
  EXPECT_LT((device->GripPosition() - grip).norm(), kPositionTolerance);
  device->Poll();
  EXPECT_TRUE(device->State().connected);
  for (double axis : device->State().axes) EXPECT_TRUE(std::isfinite(axis));
  const FalconStats stats = device->Stats();
  EXPECT_GT(stats.malformed, 50u);
  EXPECT_GT(stats.replies, 50u);
  EXPECT_EQ(stats.fk_failures, 0u);
}

TEST(FalconDevice, UnplugMidRun) {
  FalconEmulator* emulator = nullptr;
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto device = OpenRunning(emulated, FastOptions(), &emulator);
  ASSERT_NE(device, nullptr);
  ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().replies > 50; }));
  emulator->Unplug();
  const auto unplugged = Clock::now();
  ASSERT_TRUE(WaitFor([&] {
    device->Poll();
    return !device->State().connected;
  }, 1000));
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - unplugged).count();
  std::printf("unplug noticed after %.1f ms\n", ms);
  EXPECT_LT(ms, 200.0);
  EXPECT_EQ(device->State().status.rfind("unplugged: ", 0), 0u) << device->State().status;
  EXPECT_EQ(device->State().axes, (std::vector<double>{0, 0, 0}));
  // the owner keeps going: Poll, SetForce, queries all still work
  device->SetForce({1, 2, 3});
  device->Poll();
  EXPECT_FALSE(device->State().connected);
  EXPECT_EQ(device->MeasuredLoopHz(), 0.0);
  const auto start = Clock::now();
  device.reset();
  EXPECT_LT(ElapsedMs(start), 200.0);
}

TEST(FalconDevice, UnplugAfterFramesAndPersistentIoErrors) {
  {
    FalconEmulator* emulator = nullptr;
    EmulatorOptions emulated;
    emulated.start_homed = true;
    emulated.unplug_after_frames = 300;
    auto device = OpenRunning(emulated, FastOptions(), &emulator);
    ASSERT_NE(device, nullptr);
    EXPECT_TRUE(WaitFor([&] {
      device->Poll();
      return !device->State().connected;
    }, 3000));
    EXPECT_NE(device->State().status.find("unplugged"), std::string::npos);
  }
  {
    FalconEmulator* emulator = nullptr;
    EmulatorOptions emulated;
    emulated.start_homed = true;
    emulated.io_error_after_frames = 100;
    auto device = OpenRunning(emulated, FastOptions(), &emulator);
    ASSERT_NE(device, nullptr);
    ASSERT_TRUE(WaitFor([&] { return emulator->Snapshot().replies >= 100; }));
    const auto failing = Clock::now();
    ASSERT_TRUE(WaitFor([&] {
      device->Poll();
      return !device->State().connected;
    }, 2000));
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - failing).count();
    EXPECT_LT(ms, 400.0);
    EXPECT_NE(device->State().status.find("unplugged: no reply"), std::string::npos)
        << device->State().status;
    EXPECT_NE(device->State().status.find("I/O error"), std::string::npos)
        << device->State().status;
    EXPECT_GT(device->Stats().io_errors, 0u);
  }
}

TEST(FalconDevice, UploadsFirmwareThenRunsFromAGripScript) {
  const std::string firmware = TempPath("synthetic.bin");
  const std::string script = TempPath("grip.csv");
  std::string error;
  ASSERT_TRUE(FalconEmulator::WriteSyntheticFirmware(firmware, 3000, &error)) << error;
  {
    std::ofstream out(script);
    out << "t,x,y,z,buttons\n0,0,0,0.125,0\n0.2,0,0,0.125,2\n0.6,0.02,0.01,0.115,2\n";
  }
  EmulatorOptions emulated;
  emulated.start_homed = true;
  auto emulator = FalconEmulator::FromScript(script, &error, emulated);
  ASSERT_NE(emulator, nullptr) << error;
  FalconEmulator* raw = emulator.get();
  FalconOptions options = FastOptions();
  options.firmware_path = firmware;
  auto device = FalconDevice::Open(std::move(emulator), options, &error);
  ASSERT_NE(device, nullptr) << error;
  EXPECT_EQ(raw->Snapshot().uploads_run, 1);
  EXPECT_EQ(raw->Snapshot().image, FalconEmulator::SyntheticFirmware(3000));
  // the end of the script is held
  EXPECT_TRUE(WaitFor([&] {
    return (device->GripPosition() - Vec3(0.02, 0.01, 0.115)).norm() < kPositionTolerance;
  }, 3000)) << device->GripPosition().transpose();
  device->Poll();
  EXPECT_EQ(device->State().buttons, (std::vector<bool>{false, true, false, false}));
  device.reset();
  std::remove(firmware.c_str());
  std::remove(script.c_str());
}

TEST(FalconDevice, OpenErrorsAreReported) {
  std::string error;
  EmulatorOptions absent;
  absent.no_device = true;
  EXPECT_EQ(FalconDevice::Open(std::make_unique<FalconEmulator>(absent), FastOptions(), &error),
            nullptr);
  EXPECT_NE(error.find("no device"), std::string::npos) << error;

  EmulatorOptions locked;
  locked.access_denied = true;
  EXPECT_EQ(FalconDevice::Open(std::make_unique<FalconEmulator>(locked), FastOptions(), &error),
            nullptr);
  EXPECT_NE(error.find("access denied"), std::string::npos) << error;
  EXPECT_NE(error.find("udev"), std::string::npos) << error;

  // no firmware running and no file: says what to set
  EXPECT_EQ(FalconDevice::Open(std::make_unique<FalconEmulator>(), FastOptions(), &error),
            nullptr);
  EXPECT_NE(error.find("firmware"), std::string::npos) << error;

  FalconOptions bad_rate = FastOptions();
  bad_rate.loop_hz = 0;
  EXPECT_EQ(FalconDevice::Open(std::make_unique<FalconEmulator>(), bad_rate, &error), nullptr);
  EXPECT_NE(error.find("loop_hz"), std::string::npos);
  EXPECT_EQ(FalconDevice::Open(nullptr, FastOptions(), &error), nullptr);
}

// a transport that forwards to an emulator it does not own, so the test can look at the
// emulator after the device is gone
class Borrowed : public usb::UsbTransport {
 public:
  explicit Borrowed(FalconEmulator* e) : e_(e) {}
  usb::Status Open(uint16_t v, uint16_t p) override { return e_->Open(v, p); }
  void Close() override { e_->Close(); }
  bool IsOpen() const override { return e_->IsOpen(); }
  usb::Status ControlOut(uint8_t r, uint16_t v, int t) override { return e_->ControlOut(r, v, t); }
  usb::Status BulkWrite(const uint8_t* d, size_t s, size_t* w, int t) override {
    return e_->BulkWrite(d, s, w, t);
  }
  usb::Status BulkRead(uint8_t* d, size_t c, size_t* r, int t) override {
    return e_->BulkRead(d, c, r, t);
  }

 private:
  FalconEmulator* e_;
};

TEST(FalconDevice, ClosingLeavesTheMotorsAtRest) {
  EmulatorOptions emulated;
  emulated.start_homed = true;
  emulated.firmware_running = true;
  FalconEmulator emulator(emulated);
  std::string error;
  auto device = FalconDevice::Open(std::make_unique<Borrowed>(&emulator), FastOptions(), &error);
  ASSERT_NE(device, nullptr) << error;
  device->SetForce({0, 0, -3});
  ASSERT_TRUE(WaitFor([&] { return emulator.Snapshot().motor != kRest; }));
  const auto start = Clock::now();
  device.reset();
  EXPECT_LT(ElapsedMs(start), 200.0);
  const EmulatorSnapshot snapshot = emulator.Snapshot();
  EXPECT_EQ(snapshot.motor, (std::array<int16_t, 3>{0, 0, 0}));
  EXPECT_FALSE(snapshot.open);
}

TEST(FalconDevice, OpenEmulatedFromAGripScript) {
  const std::string script = TempPath("emulated.csv");
  {
    std::ofstream out(script);
    out << "t,x,y,z\n0,0.01,0.0,0.125\n";
  }
  std::string error;
  auto device = FalconDevice::OpenEmulated(script, FastOptions(), &error);
  ASSERT_NE(device, nullptr) << error;
  EXPECT_TRUE(WaitFor([&] { return Near(device->GripPosition(), Vec3(0.01, 0, 0.125)); }));
  device->Poll();
  EXPECT_TRUE(device->State().connected);
  EXPECT_EQ(device->State().status, "");  // homed from the start
  EXPECT_NEAR(device->State().axes[0], 1.0 / 3.0, 0.02);
  device.reset();
  // a bad script names its file and line
  {
    std::ofstream out(script);
    out << "t,x,y,z\n0,0.01,0.0\n";
  }
  EXPECT_EQ(FalconDevice::OpenEmulated(script, FastOptions(), &error), nullptr);
  EXPECT_NE(error.find(script + ":2:"), std::string::npos) << error;
  std::remove(script.c_str());
  // no script: a grip resting at the centre
  device = FalconDevice::OpenEmulated("", FastOptions(), &error);
  ASSERT_NE(device, nullptr) << error;
  EXPECT_TRUE(Near(device->GripPosition(), kWorkspaceCentre));
}

// answers every write with well-formed frames holding random counts and status bits
class RandomFrames : public usb::UsbTransport {
 public:
  usb::Status Open(uint16_t, uint16_t) override { return usb::Status::Ok(); }
  void Close() override {}
  bool IsOpen() const override { return true; }
  usb::Status ControlOut(uint8_t, uint16_t, int) override { return usb::Status::Ok(); }
  usb::Status BulkWrite(const uint8_t*, size_t size, size_t* written, int) override {
    std::lock_guard<std::mutex> lock(mutex_);
    std::uniform_int_distribution<int> count(-32768, 32767), status(0, 0x7F);
    ReplyFrame reply;
    for (auto& c : reply.encoder) c = static_cast<int16_t>(count(rng_));
    const int bits = status(rng_);
    reply.buttons = bits & 0xF;
    reply.homed = (bits >> 4) | (rng_() % 2 ? kAllHomed : 0);
    const Frame frame = EncodeReply(reply);
    pending_.insert(pending_.end(), frame.begin(), frame.end());
    *written = size;
    return usb::Status::Ok();
  }
  usb::Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int) override {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    std::lock_guard<std::mutex> lock(mutex_);
    data[0] = 0x01;
    data[1] = 0x60;
    size_t n = std::min({pending_.size(), capacity - 2, size_t{62}});
    std::copy_n(pending_.begin(), n, data + 2);
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    *received = n + 2;
    return usb::Status::Ok();
  }

 private:
  std::mutex mutex_;
  std::mt19937 rng_{3};
  std::deque<uint8_t> pending_;
};

TEST(FalconDevice, NoNanFromNonsenseCounts) {
  std::string error;
  auto device = FalconDevice::Open(std::make_unique<RandomFrames>(), FastOptions(), &error);
  ASSERT_NE(device, nullptr) << error;
  device->SetForce({1, -2, 3});
  for (int i = 0; i < 100; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    device->Poll();
    ASSERT_TRUE(device->State().connected);
    for (double axis : device->State().axes) {
      ASSERT_TRUE(std::isfinite(axis));
      ASSERT_LE(std::abs(axis), 1.0);
    }
    ASSERT_TRUE(device->GripPosition().allFinite());
  }
  EXPECT_GT(device->Stats().replies, 50u);
  std::printf("random counts: %llu replies, %llu gave no position\n",
              static_cast<unsigned long long>(device->Stats().replies),
              static_cast<unsigned long long>(device->Stats().fk_failures));
}

}  // namespace
}  // namespace haptics::falcon
