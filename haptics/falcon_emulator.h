// An emulated Novint Falcon behind the UsbTransport interface: it plays the device's side of
// FALCON.md so the real driver code (FTDI layer, firmware loader, FalconDevice) runs in tests
// and demos without hardware.
//
// What it models, and the assumptions it adds (marked "model:"):
// - the FT232R bridge (section 1): the vendor requests and their state (baud divisor, data
//   format, latency timer, DTR, RTS, flow control), RX purge, 2 status bytes at the start of
//   every 64-byte IN packet, a 2-byte status packet at each latency-timer expiry when idle, and
//   short packets held back until the latency timer runs out (full 62 data bytes go at once).
//   Bytes sent at a baud rate the DSP side is not listening at are lost.
// - model: a rising DTR edge resets the DSP into its boot ROM (the firmware, living in RAM, is
//   gone); the boot ROM answers the handshake 0x0A 0x43 0x0D with 0x0A 0x44 0x2C 0x0D only at
//   9600 8N1 with DTR high and RTS low after that reset (section 1(a));
// - the boot ROM's 'A' autobaud echo at divisor 0x15 and its echo of every image byte
//   (section 2); model: the image ends when the host switches to divisor 0x0002, and runs if it
//   starts 0xAA 0x08 and its echo was not garbled by an injected fault;
// - the running firmware (section 3): one reply frame per command frame, the encoder counts
//   from the simulated grip position through InverseKinematics and AnglesToEncoder, the grip
//   buttons, and the homed flags; model: while the homing bit is set, once the grip has been
//   pulled out beyond z = 0.170 m the flags of axes 1, 2, 3 set as it is pushed back below
//   z = 0.165, 0.160 and 0.155 m; they stay set until the next DSP reset.
// Not modelled: baud-rate timing (bytes move at USB speed), motor dynamics (commands are only
// recorded), encoder offsets before homing.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "haptics/falcon_kinematics.h"
#include "haptics/falcon_protocol.h"
#include "haptics/usb_transport.h"

namespace haptics::falcon {

// a grip trajectory: rows of time (s since the emulator was first opened), position (m, device
// frame) and optionally the button bits; positions interpolate linearly, buttons hold the
// previous row's value, everything holds after the last row
struct GripScript {
  std::vector<double> t;
  std::vector<Vec3> position;
  std::vector<uint8_t> buttons;  // empty when the file has no buttons column

  // reads a CSV with the header `t,x,y,z[,buttons]`; false with "file:line: what" on error
  static bool Load(const std::string& path, GripScript* script, std::string* error);
  Vec3 PositionAt(double seconds) const;
  uint8_t ButtonsAt(double seconds) const;
  double Duration() const { return t.empty() ? 0.0 : t.back(); }
};

struct EmulatorOptions {
  // Open() finds nothing
  bool no_device = false;
  // Open() is refused, as without the udev rule
  bool access_denied = false;
  // firmware already running (an earlier session loaded it and the Falcon stayed powered)
  bool firmware_running = false;
  // the homed flags are set from the start, without the pull-out/push-in
  bool start_homed = false;
  // this many handshakes go unanswered before the boot ROM answers; -1: never answered
  int ignore_handshakes = 0;
  // a 0x00 before the handshake reply, as macOS may add (section 1(a) step 5)
  bool handshake_leading_zero = false;
  // this many uploads get one wrong echo byte (byte 70); -1: every upload
  int bad_echo_uploads = 0;
  // the image loads but nothing runs afterwards: no frames
  bool reject_firmware = false;
  // unplugged this many ms after the first Open(); -1: never
  int unplug_after_ms = -1;
  // unplugged after answering this many command frames; -1: never
  int unplug_after_frames = -1;
  // every transfer fails with an I/O error after this many replies; -1: never
  int io_error_after_frames = -1;
  // every n-th reply carries an invalid nibble (0: never)
  int corrupt_every = 0;
  // every n-th reply is cut after 7 bytes (0: never)
  int partial_every = 0;
  // every n-th reply is preceded by noise bytes, including a stray '<' (0: never)
  int noise_every = 0;
};

// the DSP side's state
enum class EmulatorMode {
  kPowerOn,     // powered, not yet reset into the boot ROM, nothing answers
  kBootRom,     // after a DTR reset: waiting for the handshake
  kHandshaken,  // handshake answered: waiting for the 'A' autobaud
  kLoading,     // echoing image bytes
  kRunning,     // firmware runs: frames answered
  kDead,        // the image did not start: nothing answers until the next reset
};
const char* EmulatorModeName(EmulatorMode mode);

// everything a test may want to check, copied under the emulator's lock
struct EmulatorSnapshot {
  bool open = false;
  bool unplugged = false;
  EmulatorMode mode = EmulatorMode::kPowerOn;
  // FTDI state
  uint16_t baud_divisor = 0;
  uint16_t data_format = 0;
  uint16_t flow_control = 0;
  int latency_ms = 0;
  bool dtr = false;
  bool rts = false;
  int rx_purges = 0;
  int tx_purges = 0;
  int opens = 0;
  // boot ROM
  int dsp_resets = 0;
  int handshakes_seen = 0;
  int handshakes_answered = 0;
  int uploads_started = 0;
  int uploads_run = 0;            // images that started running
  std::vector<uint8_t> image;     // the last image received
  // running firmware
  uint64_t commands = 0;          // well-formed command frames received
  uint64_t replies = 0;           // reply frames sent
  uint64_t malformed_commands = 0;
  std::array<int16_t, 3> motor{}; // the last motor commands
  uint8_t flags = 0;              // the last homing/LED nibble
  uint8_t homed = 0;              // homed flags, bit i = axis i+1
  uint8_t buttons = 0;            // the buttons in the last reply
  std::array<int, 3> encoder{};   // the counts in the last reply
  Vec3 grip = Vec3::Zero();       // the simulated grip position at the last reply (m)
};

class FalconEmulator : public usb::UsbTransport {
 public:
  explicit FalconEmulator(EmulatorOptions options = {});
  ~FalconEmulator() override = default;
  // an emulator whose grip follows a script (see GripScript); null with "file:line: what"
  static std::unique_ptr<FalconEmulator> FromScript(const std::string& csv_path,
                                                    std::string* error,
                                                    EmulatorOptions options = {});

  // usb::UsbTransport, the device's side
  usb::Status Open(uint16_t vendor_id, uint16_t product_id) override;
  void Close() override;
  bool IsOpen() const override;
  usb::Status ControlOut(uint8_t request, uint16_t value, int timeout_ms) override;
  usb::Status BulkWrite(const uint8_t* data, size_t size, size_t* written, int timeout_ms) override;
  usb::Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int timeout_ms) override;

  // moves the simulated grip (m, device frame); from then on the script, if any, is ignored
  void SetGripPosition(const Vec3& position_m);
  // sets the grip buttons (kButton* bits); from then on the script's buttons are ignored
  void SetButtons(uint8_t buttons);
  // pulls the plug now
  void Unplug();
  EmulatorSnapshot Snapshot() const;

  // a made-up image for tests, clearly not Novint's: 0xAA 0x08, an ASCII banner saying so,
  // then a pseudo-random pattern up to `size` bytes
  static std::vector<uint8_t> SyntheticFirmware(size_t size = 4096);
  // writes SyntheticFirmware(size) to a file; false with a message on failure
  static bool WriteSyntheticFirmware(const std::string& path, size_t size, std::string* error);

 private:
  using Clock = std::chrono::steady_clock;

  void CheckUnplugLocked(Clock::time_point now);
  void ResetDspLocked();
  void DeviceByteLocked(uint8_t byte, Clock::time_point now);
  void HandleCommandLocked(const CommandFrame& command, Clock::time_point now);
  void UpdateHomingLocked(const Vec3& grip);
  void EmitLocked(const uint8_t* data, size_t size, Clock::time_point now);
  Vec3 GripAtLocked(Clock::time_point now) const;
  uint8_t ButtonsAtLocked(Clock::time_point now) const;
  Clock::duration Latency() const;

  const EmulatorOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable data_ready_;

  // USB and FTDI side
  bool open_ = false;
  bool unplugged_ = false;
  bool io_failing_ = false;
  std::optional<Clock::time_point> first_open_;
  std::deque<uint8_t> pending_;           // device -> host bytes not yet read
  Clock::time_point pending_since_{};     // when pending_ last became non-empty
  Clock::time_point last_packet_{};       // when the last IN packet went out
  EmulatorSnapshot state_;                // the recorded state (Snapshot() copies it)

  // DSP side
  std::vector<uint8_t> handshake_window_;
  bool corrupt_this_upload_ = false;
  FrameParser commands_{FrameParser::Direction::kToDevice};
  bool pulled_out_ = false;
  std::array<int, 3> last_counts_{};

  // the grip
  std::optional<GripScript> script_;
  bool position_override_ = false;
  bool buttons_override_ = false;
  Vec3 position_ = kWorkspaceCentre;
  uint8_t buttons_ = 0;
};

}  // namespace haptics::falcon
