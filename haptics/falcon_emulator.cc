#include "haptics/falcon_emulator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "haptics/falcon_firmware.h"
#include "haptics/ftdi.h"

namespace haptics::falcon {
namespace {

// the status bytes the emulated bridge puts before each IN packet (modem, line status);
// the driver does not interpret them
constexpr uint8_t kModemStatus = 0x01;
constexpr uint8_t kLineStatus = 0x60;
// the image byte whose echo a bad-echo upload gets wrong
constexpr size_t kBadEchoIndex = 70;
// homing thresholds of the emulator's model (see the header)
constexpr double kPulledOutZ = 0.170;
constexpr double kHomedZ[3] = {0.165, 0.160, 0.155};

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

}  // namespace

// ---- the grip script ----

bool GripScript::Load(const std::string& path, GripScript* script, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the grip script";
    return false;
  }
  GripScript result;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  bool with_buttons = false;
  auto fail = [&](const std::string& what) {
    *error = path + ":" + std::to_string(line_number) + ": " + what;
    return false;
  };
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> fields = SplitCommas(text);
    if (!have_header) {
      const std::vector<std::string> plain = {"t", "x", "y", "z"};
      const std::vector<std::string> buttons = {"t", "x", "y", "z", "buttons"};
      if (fields != plain && fields != buttons) {
        return fail("the header must be t,x,y,z or t,x,y,z,buttons, not '" + text + "'");
      }
      with_buttons = fields.size() == 5;
      have_header = true;
      continue;
    }
    const size_t expected = with_buttons ? 5 : 4;
    if (fields.size() != expected) {
      return fail("expected " + std::to_string(expected) + " values, found " +
                  std::to_string(fields.size()));
    }
    double values[5] = {};
    const char* names[5] = {"t", "x", "y", "z", "buttons"};
    for (size_t i = 0; i < expected; ++i) {
      if (!ParseNumber(fields[i], &values[i])) {
        return fail(std::string("column ") + names[i] + ": '" + fields[i] +
                    "' is not a finite number");
      }
    }
    if (!result.t.empty() && values[0] <= result.t.back()) {
      return fail("t must increase from row to row (" + fields[0] + " after " +
                  std::to_string(result.t.back()) + ")");
    }
    if (values[0] < 0) return fail("t must not be negative");
    result.t.push_back(values[0]);
    result.position.emplace_back(values[1], values[2], values[3]);
    if (with_buttons) {
      if (values[4] != std::floor(values[4]) || values[4] < 0 || values[4] > 15) {
        return fail("column buttons: '" + fields[4] + "' is not a button mask 0..15 "
                    "(1 plus, 2 forward, 4 centre, 8 minus)");
      }
      result.buttons.push_back(static_cast<uint8_t>(values[4]));
    }
  }
  if (!have_header) {
    line_number = std::max(line_number, 1);
    return fail("empty grip script: expected the header t,x,y,z[,buttons]");
  }
  if (result.t.empty()) return fail("the grip script has a header but no rows");
  *script = std::move(result);
  return true;
}

Vec3 GripScript::PositionAt(double seconds) const {
  if (t.empty()) return kWorkspaceCentre;
  if (seconds <= t.front()) return position.front();
  if (seconds >= t.back()) return position.back();
  const size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), seconds) -
                                       t.begin());
  const double w = (seconds - t[i - 1]) / (t[i] - t[i - 1]);
  return (1.0 - w) * position[i - 1] + w * position[i];
}

uint8_t GripScript::ButtonsAt(double seconds) const {
  if (buttons.empty()) return 0;
  const size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), seconds) -
                                       t.begin());
  return buttons[i == 0 ? 0 : i - 1];
}

// ---- the emulator ----

const char* EmulatorModeName(EmulatorMode mode) {
  switch (mode) {
    case EmulatorMode::kPowerOn: return "power-on";
    case EmulatorMode::kBootRom: return "boot ROM";
    case EmulatorMode::kHandshaken: return "handshaken";
    case EmulatorMode::kLoading: return "loading";
    case EmulatorMode::kRunning: return "running";
    case EmulatorMode::kDead: return "dead";
  }
  return "unknown";
}

FalconEmulator::FalconEmulator(EmulatorOptions options) : options_(options) {
  // the bridge's power-on defaults: 9600 8N1, 16 ms latency
  state_.baud_divisor = ftdi::kDivisor9600;
  state_.data_format = ftdi::kFormat8N1;
  state_.latency_ms = 16;
  state_.homed = options_.start_homed ? kAllHomed : 0;
  if (options_.firmware_running) state_.mode = EmulatorMode::kRunning;
  std::array<int, 3> counts{};
  Vec3 theta;
  if (InverseKinematics(position_, &theta)) counts = AnglesToEncoder(theta);
  last_counts_ = counts;
}

std::unique_ptr<FalconEmulator> FalconEmulator::FromScript(const std::string& csv_path,
                                                           std::string* error,
                                                           EmulatorOptions options) {
  GripScript script;
  if (!GripScript::Load(csv_path, &script, error)) return nullptr;
  auto emulator = std::make_unique<FalconEmulator>(options);
  emulator->script_ = std::move(script);
  return emulator;
}

FalconEmulator::Clock::duration FalconEmulator::Latency() const {
  return std::chrono::milliseconds(std::max(1, state_.latency_ms));
}

void FalconEmulator::CheckUnplugLocked(Clock::time_point now) {
  if (unplugged_ || options_.unplug_after_ms < 0 || !first_open_) return;
  if (now - *first_open_ >= std::chrono::milliseconds(options_.unplug_after_ms)) {
    unplugged_ = true;
    open_ = false;
  }
}

usb::Status FalconEmulator::Open(uint16_t vendor_id, uint16_t product_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  CheckUnplugLocked(now);
  if (vendor_id != usb::kFalconVendorId || product_id != usb::kFalconProductId ||
      options_.no_device || unplugged_) {
    return usb::Status::Error(usb::ErrorKind::kNoDevice,
                              "no USB device 0403:cb48 found (emulated Falcon not plugged in)");
  }
  if (options_.access_denied) {
    return usb::Status::Error(usb::ErrorKind::kAccessDenied,
                              "open 0403:cb48: LIBUSB_ERROR_ACCESS (emulated); install the udev "
                              "rule haptics/udev/40-glider-falcon.rules");
  }
  open_ = true;
  ++state_.opens;
  if (!first_open_) first_open_ = now;
  last_packet_ = now;
  return usb::Status::Ok();
}

void FalconEmulator::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  open_ = false;
  data_ready_.notify_all();
}

bool FalconEmulator::IsOpen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

void FalconEmulator::Unplug() {
  std::lock_guard<std::mutex> lock(mutex_);
  unplugged_ = true;
  open_ = false;
  data_ready_.notify_all();
}

void FalconEmulator::ResetDspLocked() {
  // model: DTR drives the DSP's reset into its boot ROM (see the header)
  state_.mode = EmulatorMode::kBootRom;
  ++state_.dsp_resets;
  state_.homed = options_.start_homed ? kAllHomed : 0;
  pulled_out_ = false;
  handshake_window_.clear();
  commands_.Reset();
  pending_.clear();
}

usb::Status FalconEmulator::ControlOut(uint8_t request, uint16_t value, int /*timeout_ms*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  CheckUnplugLocked(Clock::now());
  if (unplugged_) return usb::Status::Error(usb::ErrorKind::kDisconnected, "device unplugged");
  if (!open_) return usb::Status::Error(usb::ErrorKind::kIo, "control request on a closed device");
  if (io_failing_) return usb::Status::Error(usb::ErrorKind::kIo, "LIBUSB_ERROR_IO (emulated)");
  switch (request) {
    case ftdi::kRequestReset:
      if (value == ftdi::kPurgeRx) {
        pending_.clear();
        ++state_.rx_purges;
      } else if (value == ftdi::kPurgeTx) {
        ++state_.tx_purges;
      } else if (value == 0) {  // full reset of the bridge
        pending_.clear();
      }
      break;
    case ftdi::kRequestModemControl: {
      // high byte: which lines to change, low byte: their levels
      if (value & 0x0100) {
        const bool high = (value & 0x01) != 0;
        const bool rising = high && !state_.dtr;
        state_.dtr = high;
        if (rising) ResetDspLocked();
      }
      if (value & 0x0200) state_.rts = (value & 0x02) != 0;
      break;
    }
    case ftdi::kRequestFlowControl:
      state_.flow_control = value;
      break;
    case ftdi::kRequestBaudRate: {
      state_.baud_divisor = value;
      // model: switching to the normal-mode rate ends the image (see the header)
      if (state_.mode == EmulatorMode::kLoading && value == ftdi::kDivisor1M5) {
        const auto& image = state_.image;
        const bool key = image.size() >= 2 && image[0] == kImageKey[0] && image[1] == kImageKey[1];
        // an upload whose echo was garbled stands for line noise: its image does not run
        if (key && !options_.reject_firmware && !corrupt_this_upload_) {
          state_.mode = EmulatorMode::kRunning;
          ++state_.uploads_run;
          commands_.Reset();
        } else {
          state_.mode = EmulatorMode::kDead;
        }
      }
      break;
    }
    case ftdi::kRequestDataFormat:
      state_.data_format = value;
      break;
    case ftdi::kRequestLatency:
      state_.latency_ms = value & 0xFF;
      break;
    default:
      break;  // other requests are accepted and ignored, as a bridge would
  }
  return usb::Status::Ok();
}

void FalconEmulator::EmitLocked(const uint8_t* data, size_t size, Clock::time_point now) {
  if (size == 0) return;
  if (pending_.empty()) pending_since_ = now;
  pending_.insert(pending_.end(), data, data + size);
  data_ready_.notify_all();
}

usb::Status FalconEmulator::BulkWrite(const uint8_t* data, size_t size, size_t* written,
                                      int /*timeout_ms*/) {
  *written = 0;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  CheckUnplugLocked(now);
  if (unplugged_) return usb::Status::Error(usb::ErrorKind::kDisconnected, "device unplugged");
  if (!open_) return usb::Status::Error(usb::ErrorKind::kIo, "bulk write on a closed device");
  if (io_failing_) return usb::Status::Error(usb::ErrorKind::kIo, "LIBUSB_ERROR_IO (emulated)");
  for (size_t i = 0; i < size; ++i) DeviceByteLocked(data[i], now);
  *written = size;
  return usb::Status::Ok();
}

void FalconEmulator::DeviceByteLocked(uint8_t byte, Clock::time_point now) {
  const uint16_t divisor = state_.baud_divisor;
  const bool serial_8n1 = state_.data_format == ftdi::kFormat8N1;
  switch (state_.mode) {
    case EmulatorMode::kPowerOn:
    case EmulatorMode::kDead:
      return;
    case EmulatorMode::kBootRom:
    case EmulatorMode::kHandshaken: {
      if (state_.mode == EmulatorMode::kHandshaken && divisor == ftdi::kDivisor140k &&
          serial_8n1) {
        // the autobaud byte locks the boot ROM's rate and is echoed (section 2)
        if (byte == kAutobaudByte) {
          EmitLocked(&byte, 1, now);
          state_.mode = EmulatorMode::kLoading;
          state_.image.clear();
          ++state_.uploads_started;
          corrupt_this_upload_ = options_.bad_echo_uploads < 0 ||
                                 state_.uploads_started <= options_.bad_echo_uploads;
        }
        return;
      }
      // the handshake: only at 9600 8N1, DTR high, RTS low (section 1(a))
      if (divisor != ftdi::kDivisor9600 || !serial_8n1 || !state_.dtr || state_.rts) return;
      handshake_window_.push_back(byte);
      if (handshake_window_.size() > sizeof(kHandshakeRequest)) {
        handshake_window_.erase(handshake_window_.begin());
      }
      if (!std::equal(handshake_window_.begin(), handshake_window_.end(), kHandshakeRequest,
                      kHandshakeRequest + sizeof(kHandshakeRequest)) ||
          handshake_window_.size() != sizeof(kHandshakeRequest)) {
        return;
      }
      handshake_window_.clear();
      ++state_.handshakes_seen;
      if (options_.ignore_handshakes < 0 || state_.handshakes_seen <= options_.ignore_handshakes) {
        return;
      }
      if (options_.handshake_leading_zero) {
        const uint8_t zero = 0x00;
        EmitLocked(&zero, 1, now);
      }
      EmitLocked(kHandshakeReply, sizeof(kHandshakeReply), now);
      ++state_.handshakes_answered;
      state_.mode = EmulatorMode::kHandshaken;
      return;
    }
    case EmulatorMode::kLoading: {
      if (divisor != ftdi::kDivisor140k || !serial_8n1) return;
      state_.image.push_back(byte);
      uint8_t echo = byte;
      if (corrupt_this_upload_ && state_.image.size() == kBadEchoIndex + 1) echo ^= 0x5A;
      EmitLocked(&echo, 1, now);
      return;
    }
    case EmulatorMode::kRunning: {
      if (divisor != ftdi::kDivisor1M5 || !serial_8n1) return;
      commands_.Append(&byte, 1);
      CommandFrame command;
      const size_t malformed_before = commands_.malformed();
      while (commands_.NextCommand(&command)) HandleCommandLocked(command, now);
      state_.malformed_commands += commands_.malformed() - malformed_before;
      return;
    }
  }
}

Vec3 FalconEmulator::GripAtLocked(Clock::time_point now) const {
  if (script_ && !position_override_) {
    const double seconds =
        first_open_ ? std::chrono::duration<double>(now - *first_open_).count() : 0.0;
    return script_->PositionAt(seconds);
  }
  return position_;
}

uint8_t FalconEmulator::ButtonsAtLocked(Clock::time_point now) const {
  if (script_ && !buttons_override_ && !script_->buttons.empty()) {
    const double seconds =
        first_open_ ? std::chrono::duration<double>(now - *first_open_).count() : 0.0;
    return script_->ButtonsAt(seconds);
  }
  return buttons_;
}

void FalconEmulator::UpdateHomingLocked(const Vec3& grip) {
  if (state_.homed == kAllHomed || !(state_.flags & kFlagHoming)) return;
  if (grip.z() > kPulledOutZ) pulled_out_ = true;
  if (!pulled_out_) return;
  for (int axis = 0; axis < 3; ++axis) {
    if (grip.z() < kHomedZ[axis]) state_.homed |= static_cast<uint8_t>(1 << axis);
  }
}

void FalconEmulator::HandleCommandLocked(const CommandFrame& command, Clock::time_point now) {
  ++state_.commands;
  state_.motor = command.motor;
  state_.flags = command.flags;
  const Vec3 grip = GripAtLocked(now);
  UpdateHomingLocked(grip);

  Vec3 theta;
  // outside reach the arms stop where they last were
  if (InverseKinematics(grip, &theta)) last_counts_ = AnglesToEncoder(theta);
  ReplyFrame reply;
  for (int i = 0; i < 3; ++i) reply.encoder[i] = static_cast<int16_t>(last_counts_[i]);
  reply.buttons = ButtonsAtLocked(now);
  reply.homed = state_.homed;
  Frame frame = EncodeReply(reply);

  const uint64_t n = state_.replies + 1;
  auto every = [n](int period) { return period > 0 && n % static_cast<uint64_t>(period) == 0; };
  if (every(options_.noise_every)) {
    const uint8_t noise[] = {'>', 'Z', 0x00, '<', 'C', 0xFF};
    EmitLocked(noise, sizeof(noise), now);
  }
  size_t size = frame.size();
  if (every(options_.corrupt_every)) frame[5] = 'Z';
  if (every(options_.partial_every)) size = 7;
  EmitLocked(frame.data(), size, now);

  state_.replies = n;
  state_.buttons = reply.buttons;
  state_.encoder = last_counts_;
  state_.grip = grip;
  if (options_.unplug_after_frames >= 0 &&
      n >= static_cast<uint64_t>(options_.unplug_after_frames)) {
    unplugged_ = true;
    open_ = false;
  }
  if (options_.io_error_after_frames >= 0 &&
      n >= static_cast<uint64_t>(options_.io_error_after_frames)) {
    io_failing_ = true;
  }
}

usb::Status FalconEmulator::BulkRead(uint8_t* data, size_t capacity, size_t* received,
                                     int timeout_ms) {
  *received = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max(0, timeout_ms));
  while (true) {
    const auto now = Clock::now();
    CheckUnplugLocked(now);
    if (unplugged_) return usb::Status::Error(usb::ErrorKind::kDisconnected, "device unplugged");
    if (!open_) return usb::Status::Error(usb::ErrorKind::kIo, "bulk read on a closed device");
    if (io_failing_) return usb::Status::Error(usb::ErrorKind::kIo, "LIBUSB_ERROR_IO (emulated)");
    if (capacity < ftdi::kStatusBytes) {
      return usb::Status::Error(usb::ErrorKind::kIo, "read buffer smaller than a status prefix");
    }
    Clock::time_point wake;
    const size_t payload = ftdi::kPacketSize - ftdi::kStatusBytes;
    if (!pending_.empty()) {
      // a full packet goes at once, a short one when the latency timer runs out
      if (pending_.size() >= payload || now >= pending_since_ + Latency()) {
        size_t n = 0;
        while (!pending_.empty() && capacity - n > ftdi::kStatusBytes) {
          const size_t chunk = std::min({payload, pending_.size(),
                                         capacity - n - ftdi::kStatusBytes});
          data[n] = kModemStatus;
          data[n + 1] = kLineStatus;
          std::copy_n(pending_.begin(), chunk, data + n + ftdi::kStatusBytes);
          pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(chunk));
          n += chunk + ftdi::kStatusBytes;
          if (chunk < payload) break;  // a short packet ends the transfer
        }
        pending_since_ = now;
        last_packet_ = now;
        *received = n;
        return usb::Status::Ok();
      }
      wake = pending_since_ + Latency();
    } else {
      // idle: a bare status packet at each latency-timer expiry
      if (now >= last_packet_ + Latency()) {
        data[0] = kModemStatus;
        data[1] = kLineStatus;
        last_packet_ = now;
        *received = ftdi::kStatusBytes;
        return usb::Status::Ok();
      }
      wake = last_packet_ + Latency();
    }
    if (now >= deadline) {
      return usb::Status::Error(usb::ErrorKind::kTimeout, "bulk read timed out (emulated)");
    }
    data_ready_.wait_until(lock, std::min(wake, deadline));
  }
}

void FalconEmulator::SetGripPosition(const Vec3& position_m) {
  std::lock_guard<std::mutex> lock(mutex_);
  position_ = position_m;
  position_override_ = true;
  if (position_m.allFinite()) UpdateHomingLocked(position_m);
}

void FalconEmulator::SetButtons(uint8_t buttons) {
  std::lock_guard<std::mutex> lock(mutex_);
  buttons_ = buttons & 0xF;
  buttons_override_ = true;
}

EmulatorSnapshot FalconEmulator::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  EmulatorSnapshot snapshot = state_;
  snapshot.open = open_;
  snapshot.unplugged = unplugged_;
  return snapshot;
}

std::vector<uint8_t> FalconEmulator::SyntheticFirmware(size_t size) {
  std::vector<uint8_t> image = {kImageKey[0], kImageKey[1]};
  const std::string banner =
      "GLIDER-SIM SYNTHETIC FALCON TEST IMAGE - NOT NOVINT FIRMWARE - DOES NOTHING\n";
  image.insert(image.end(), banner.begin(), banner.end());
  uint32_t lcg = 0x1234567u;
  while (image.size() < size) {
    lcg = lcg * 1664525u + 1013904223u;
    image.push_back(static_cast<uint8_t>(lcg >> 24));
  }
  image.resize(std::max<size_t>(size, 2));
  return image;
}

bool FalconEmulator::WriteSyntheticFirmware(const std::string& path, size_t size,
                                            std::string* error) {
  const std::vector<uint8_t> image = SyntheticFirmware(size);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(image.data()),
            static_cast<std::streamsize>(image.size()));
  if (!out) {
    *error = path + ": cannot write the synthetic firmware";
    return false;
  }
  return true;
}

}  // namespace haptics::falcon
