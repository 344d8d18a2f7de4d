#include "haptics/falcon_device.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "haptics/falcon_emulator.h"
#include "haptics/falcon_firmware.h"
#include "haptics/falcon_protocol.h"
#include "haptics/ftdi.h"
#include "haptics/libusb_transport.h"

namespace haptics::falcon {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kHomingStatus = "homing: pull the grip out and push it in";
// how long one cycle waits for its reply before counting it missed
constexpr int kReplyTimeoutMs = 10;
constexpr int kWriteTimeoutMs = 20;
// the window over which the loop rate is measured
constexpr double kRateWindowS = 0.25;

}  // namespace

std::unique_ptr<FalconDevice> FalconDevice::Open(std::unique_ptr<usb::UsbTransport> transport,
                                                 const FalconOptions& options,
                                                 std::string* error) {
  if (!transport) {
    *error = "Falcon: no USB transport given";
    return nullptr;
  }
  if (!(options.loop_hz > 0 && options.loop_hz <= 10000)) {
    *error = "Falcon: loop_hz must be in (0, 10000], not " + std::to_string(options.loop_hz);
    return nullptr;
  }
  usb::Status status = transport->Open(usb::kFalconVendorId, usb::kFalconProductId);
  if (!status.ok()) {
    *error = "Falcon: " + status.ToString();
    return nullptr;
  }
  FirmwareOptions firmware;
  firmware.max_upload_tries = options.max_upload_tries;
  firmware.detect_cycles = options.detect_cycles;
  firmware.handshake_tries = options.handshake_tries;
  FirmwareResult result =
      EnsureFirmware(transport.get(), options.firmware_path, firmware, options.log);
  if (!result.ok()) {
    transport->Close();
    *error = "Falcon: " + result.ToString();
    return nullptr;
  }
  std::unique_ptr<FalconDevice> device(new FalconDevice(std::move(transport), options));
  device->thread_ = std::thread([raw = device.get()] { raw->Run(); });
  // the first reply (or the loop giving up) before State() means anything
  const auto deadline = Clock::now() + std::chrono::milliseconds(200);
  while (Clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(device->mutex_);
      if (device->stats_.replies > 0 || !device->connected_) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  device->Poll();
  return device;
}

std::unique_ptr<FalconDevice> FalconDevice::OpenUsb(const FalconOptions& options,
                                                    std::string* error) {
  return Open(std::make_unique<usb::LibusbTransport>(), options, error);
}

std::unique_ptr<FalconDevice> FalconDevice::OpenEmulated(const std::string& script_csv,
                                                         const FalconOptions& options,
                                                         std::string* error,
                                                         const EmulatorOptions* emulator_options) {
  EmulatorOptions emulated;
  if (emulator_options != nullptr) {
    emulated = *emulator_options;
  } else {
    emulated.firmware_running = true;
    emulated.start_homed = true;
  }
  std::unique_ptr<FalconEmulator> emulator;
  if (script_csv.empty()) {
    emulator = std::make_unique<FalconEmulator>(emulated);
  } else {
    emulator = FalconEmulator::FromScript(script_csv, error, emulated);
    if (!emulator) return nullptr;
  }
  return Open(std::move(emulator), options, error);
}

FalconDevice::FalconDevice(std::unique_ptr<usb::UsbTransport> transport,
                           const FalconOptions& options)
    : transport_(std::move(transport)), options_(options) {
  homed_ = false;
  status_ = options_.require_homing ? kHomingStatus : "";
}

FalconDevice::~FalconDevice() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (transport_) transport_->Close();
}

void FalconDevice::SetForce(const std::array<double, 3>& force_n) {
  Vec3 force(force_n[0], force_n[1], force_n[2]);
  if (!force.allFinite()) force.setZero();
  const double norm = force.norm();
  if (norm > kMaxForceN) force *= kMaxForceN / norm;
  std::lock_guard<std::mutex> lock(mutex_);
  force_ = force;
}

void FalconDevice::SetLeds(bool red, bool green, bool blue) {
  std::lock_guard<std::mutex> lock(mutex_);
  leds_ = static_cast<uint8_t>((red ? kFlagLedRed : 0) | (green ? kFlagLedGreen : 0) |
                               (blue ? kFlagLedBlue : 0));
}

Vec3 FalconDevice::GripPosition() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return position_;
}

double FalconDevice::MeasuredLoopHz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return loop_hz_;
}

bool FalconDevice::Homed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return homed_;
}

FalconStats FalconDevice::Stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void FalconDevice::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  state_.connected = connected_;
  state_.status = status_;
  state_.axes.assign(3, 0.0);
  state_.buttons.assign(4, false);
  if (!connected_) return;
  const bool usable = homed_ || !options_.require_homing;
  if (usable) {
    const std::array<double, 3> axes = NormalizedAxes(position_);
    for (int i = 0; i < 3; ++i) {
      state_.axes[i] = std::isfinite(axes[i]) ? std::clamp(axes[i], -1.0, 1.0) : 0.0;
    }
  }
  const uint8_t bits[4] = {kButtonPlus, kButtonForward, kButtonCentre, kButtonMinus};
  for (int i = 0; i < 4; ++i) state_.buttons[i] = (buttons_ & bits[i]) != 0;
}

void FalconDevice::MarkUnplugged(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  connected_ = false;
  status_ = "unplugged: " + why;
  loop_hz_ = 0;
  force_.setZero();
}

void FalconDevice::Run() {
  ftdi::Ftdi ftdi(transport_.get());
  FrameParser parser(FrameParser::Direction::kFromDevice);
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.loop_hz));
  const auto no_reply_limit = std::chrono::milliseconds(std::max(1, options_.no_reply_timeout_ms));

  // the first FK guess: the workspace centre (FALCON.md section 4 names (0, 0, 0.08))
  Vec3 position = kWorkspaceCentre;
  bool homed = false;
  auto next_tick = Clock::now();
  auto last_reply = Clock::now();
  auto window_start = Clock::now();
  uint64_t window_replies = 0;
  std::string last_error = "no reply";
  bool disconnected = false;
  std::vector<uint8_t> data;

  while (!stop_) {
    // the command for this cycle, from the latest force and LEDs
    CommandFrame command;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const bool usable = homed || !options_.require_homing;
      if (usable) {
        command.motor = ForceToMotorCommands(position, force_);
        command.flags = leds_;
      } else {
        // homing: the homing bit, the red LED as the pilot's cue, no force (section 3)
        command.flags = kFlagHoming | kFlagLedRed;
      }
      ++stats_.cycles;
    }
    const Frame frame = EncodeCommand(command);
    usb::Status status = ftdi.Write(frame.data(), frame.size(), kWriteTimeoutMs);

    // its reply: read until a whole frame is in or the cycle's time is up
    bool got_reply = false;
    ReplyFrame reply;
    if (status.ok()) {
      const auto reply_deadline = Clock::now() + std::chrono::milliseconds(kReplyTimeoutMs);
      while (!got_reply && !stop_) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            reply_deadline - Clock::now()).count();
        if (left <= 0) break;
        status = ftdi.ReadOnce(static_cast<int>(left));
        data.clear();
        ftdi.TakeAll(&data);
        parser.Append(data);
        // several replies (a late one and this one): the newest wins
        ReplyFrame newest;
        while (parser.NextReply(&newest)) {
          reply = newest;
          got_reply = true;
        }
        if (!status.ok() && status.kind != usb::ErrorKind::kTimeout) break;
      }
    }
    if (status.kind == usb::ErrorKind::kDisconnected) {
      last_error = status.detail.empty() ? "device disconnected" : status.detail;
      disconnected = true;
      MarkUnplugged(last_error);
      break;
    }
    const bool io_error = !status.ok() && status.kind != usb::ErrorKind::kTimeout;
    if (!status.ok()) last_error = status.ToString();

    const auto now = Clock::now();
    if (got_reply) {
      last_reply = now;
      std::array<int, 3> counts = {reply.encoder[0], reply.encoder[1], reply.encoder[2]};
      const Vec3 theta = EncoderToAngles(counts);
      Vec3 solved;
      bool fk_ok = theta.allFinite() && ForwardKinematics(theta, position, &solved) &&
                   solved.allFinite();
      if (!fk_ok) {
        // a bad warm start (after garbage): once more from the workspace centre
        fk_ok = theta.allFinite() && ForwardKinematics(theta, kWorkspaceCentre, &solved) &&
                solved.allFinite();
      }
      if (fk_ok) position = solved;
      homed = reply.homed == kAllHomed;
      ++window_replies;
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.replies;
      if (!fk_ok) ++stats_.fk_failures;
      position_ = position;
      buttons_ = reply.buttons;
      homed_ = homed;
      status_ = (homed || !options_.require_homing) ? "" : kHomingStatus;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!got_reply) ++stats_.missed;
      if (io_error) ++stats_.io_errors;
      stats_.malformed = parser.malformed();
      stats_.skipped_bytes = parser.skipped_bytes();
      const double elapsed = std::chrono::duration<double>(now - window_start).count();
      if (elapsed >= kRateWindowS) {
        loop_hz_ = static_cast<double>(window_replies) / elapsed;
        window_start = now;
        window_replies = 0;
      }
    }
    // persistent silence or transfer errors: as good as unplugged
    if (now - last_reply > no_reply_limit) {
      MarkUnplugged("no reply from the Falcon for " +
                    std::to_string(options_.no_reply_timeout_ms) + " ms (" + last_error + ")");
      break;
    }
    // pace the loop; after a stall, do not try to catch up
    next_tick += period;
    if (next_tick < now - period) next_tick = now;
    while (!stop_ && Clock::now() < next_tick) {
      // in short naps, so that stopping never waits for a long period
      std::this_thread::sleep_until(
          std::min(next_tick, Clock::now() + std::chrono::milliseconds(20)));
    }
  }
  // leave the motors at rest when we still can
  if (!disconnected) {
    const Frame rest = EncodeCommand(CommandFrame{});
    ftdi.Write(rest.data(), rest.size(), kWriteTimeoutMs);
  }
}

}  // namespace haptics::falcon
