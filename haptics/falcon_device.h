// The Novint Falcon as a haptics::InputDevice: it gets firmware running (falcon_firmware.h),
// then an I/O thread near 1 kHz sends one command frame and reads its reply (FALCON.md
// section 3), turns the encoder counts into a grip position (forward kinematics, warm start),
// applies the latest force through ForceToMotorCommands, handles homing, and hands thread-safe
// snapshots to Poll(). Works on any UsbTransport: LibusbTransport for the real device,
// FalconEmulator in tests and demos.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "haptics/falcon_kinematics.h"
#include "haptics/input_device.h"
#include "haptics/usb_transport.h"

namespace haptics::falcon {

struct EmulatorOptions;

struct FalconOptions {
  // the firmware image to upload if none is running (nvent_firmware.bin or test_firmware.bin,
  // supplied by the user; see haptics/FALCON-DRIVER.md)
  std::string firmware_path;
  // hold the axes at centre and the force at zero until all three axes report homed
  bool require_homing = true;
  // target rate of the I/O loop (Hz); the device itself paces it at about 1 kHz
  double loop_hz = 1000;
  // whole firmware upload attempts, with close/reopen between them (FALCON.md section 2)
  int max_upload_tries = 10;
  // command/reply cycles that may pass before a valid frame proves firmware runs (section 2)
  int detect_cycles = 1000;
  // boot handshake attempts per upload try (section 1(a) step 5)
  int handshake_tries = 100;
  // with no reply (or only transfer errors) for this long the Falcon counts as unplugged
  int no_reply_timeout_ms = 150;
  // progress messages from opening and firmware loading (optional)
  std::function<void(const std::string&)> log;
};

// counters of the I/O loop, for diagnostics and tests
struct FalconStats {
  uint64_t cycles = 0;        // commands sent
  uint64_t replies = 0;       // valid reply frames used
  uint64_t missed = 0;        // cycles without a reply in time
  uint64_t malformed = 0;     // malformed frames dropped by the parser
  uint64_t skipped_bytes = 0; // noise bytes between frames
  uint64_t fk_failures = 0;   // replies whose counts gave no position
  uint64_t io_errors = 0;     // transfer errors other than "disconnected"
};

class FalconDevice : public haptics::InputDevice {
 public:
  // opens the transport as 0403:cb48, makes sure firmware runs, starts the I/O thread. Blocks
  // while firmware uploads (seconds). Null with *error naming what failed and what to do.
  static std::unique_ptr<FalconDevice> Open(std::unique_ptr<usb::UsbTransport> transport,
                                            const FalconOptions& options, std::string* error);
  // Open() on a LibusbTransport: the real Falcon
  static std::unique_ptr<FalconDevice> OpenUsb(const FalconOptions& options, std::string* error);
  // Open() on a FalconEmulator whose grip follows a CSV script (t,x,y,z[,buttons], see
  // falcon_emulator.h; empty: a grip resting at the workspace centre). Without
  // emulator_options the emulated Falcon has firmware running and is homed, so it starts at
  // once. Null with *error ("file:line: ...") on a bad script.
  static std::unique_ptr<FalconDevice> OpenEmulated(const std::string& script_csv,
                                                    const FalconOptions& options,
                                                    std::string* error,
                                                    const EmulatorOptions* emulator_options =
                                                        nullptr);
  // stops the thread (promptly, also after an unplug), zeroes the motors, closes the transport
  ~FalconDevice() override;
  FalconDevice(const FalconDevice&) = delete;
  FalconDevice& operator=(const FalconDevice&) = delete;

  std::string Name() const override { return "falcon"; }
  // x, y, z of the device frame, each normalised over the workspace cube (NormalizedAxes)
  std::vector<std::string> AxisNames() const override { return {"x", "y", "z"}; }
  std::vector<std::string> ButtonNames() const override {
    return {"plus", "forward", "centre", "minus"};
  }
  void Poll() override;
  const DeviceState& State() const override { return state_; }
  bool HasForceOutput() const override { return true; }
  // grip force (N, device frame); non-finite values count as zero, the magnitude is clamped to
  // kMaxForceN; held at zero while homing
  void SetForce(const std::array<double, 3>& force_n) override;

  // the grip LEDs (ignored while homing, when the red LED shows that homing is needed)
  void SetLeds(bool red, bool green, bool blue);
  // the latest grip position (m, device frame) from forward kinematics; thread-safe
  Vec3 GripPosition() const;
  // replies per second over the last quarter second; thread-safe
  double MeasuredLoopHz() const;
  // true once all three axes report homed; thread-safe
  bool Homed() const;
  // the I/O loop's counters; thread-safe
  FalconStats Stats() const;

 private:
  FalconDevice(std::unique_ptr<usb::UsbTransport> transport, const FalconOptions& options);
  void Run();
  // ends the loop: connected false, status "unplugged: <why>"
  void MarkUnplugged(const std::string& why);

  std::unique_ptr<usb::UsbTransport> transport_;
  const FalconOptions options_;
  std::thread thread_;
  std::atomic<bool> stop_{false};

  // shared between the I/O thread and the owner, under mutex_
  mutable std::mutex mutex_;
  Vec3 force_ = Vec3::Zero();
  uint8_t leds_ = 0;
  bool connected_ = true;
  bool homed_ = false;
  std::string status_;
  Vec3 position_ = kWorkspaceCentre;
  uint8_t buttons_ = 0;
  double loop_hz_ = 0;
  FalconStats stats_;

  // the owner's view, updated by Poll()
  DeviceState state_;
};

}  // namespace haptics::falcon
