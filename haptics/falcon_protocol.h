// The 16-byte frame of the nVent and test firmware (FALCON.md section 3): '<', 14 payload bytes,
// '>'. Each payload byte is a nibble plus 0x41 ('A'..'P'), except the device's status byte 13.
// A pure codec (no I/O) and a stream parser that resyncs on '<'.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace haptics::falcon {

constexpr size_t kFrameSize = 16;
constexpr uint8_t kFrameStart = '<';
constexpr uint8_t kFrameEnd = '>';
constexpr uint8_t kNibbleBase = 0x41;  // 'A'

// host -> device byte 13 (FALCON.md section 3; the doc comment's values are wrong)
constexpr uint8_t kFlagHoming = 0x1;
constexpr uint8_t kFlagLedGreen = 0x2;
constexpr uint8_t kFlagLedBlue = 0x4;
constexpr uint8_t kFlagLedRed = 0x8;
// device -> host byte 13, bits 0-3: grip buttons
constexpr uint8_t kButtonPlus = 0x1;
constexpr uint8_t kButtonForward = 0x2;
constexpr uint8_t kButtonCentre = 0x4;
constexpr uint8_t kButtonMinus = 0x8;
// device -> host byte 13, bits 4-6: homed flags of axes 1-3, here shifted down to bits 0-2
constexpr uint8_t kAllHomed = 0x7;

using Frame = std::array<uint8_t, kFrameSize>;

// what the host sends: three motor commands and the homing/LED nibble
struct CommandFrame {
  std::array<int16_t, 3> motor{};
  uint8_t flags = 0;  // kFlagHoming | kFlagLed*
};

// what the device answers: three encoder counts, the buttons and the homed flags
struct ReplyFrame {
  std::array<int16_t, 3> encoder{};
  uint8_t buttons = 0;  // kButton* bits
  uint8_t homed = 0;    // bit i: axis i+1 homed (top, right, left)
};

// host -> device: bytes 1-12 the motor commands LS-nibble first, 13 the flags, 14 'A'
Frame EncodeCommand(const CommandFrame& command);
// device -> host: bytes 1-12 the encoder counts, 13 buttons | homed << 4 (plus 0x41), 14 'A'
Frame EncodeReply(const ReplyFrame& reply);
// false (and *command untouched) unless the 16 bytes are a well-formed command frame
bool DecodeCommand(const uint8_t* frame, CommandFrame* command);
// false (and *reply untouched) unless the 16 bytes are a well-formed reply frame
bool DecodeReply(const uint8_t* frame, ReplyFrame* reply);

// splits a byte stream into frames: skips bytes before '<', keeps a partial frame for the next
// Append, drops a 16-byte window that is not a well-formed frame (counting it) and resyncs on
// the next '<' inside it
class FrameParser {
 public:
  // which side's frames to accept
  enum class Direction { kFromDevice, kToDevice };
  explicit FrameParser(Direction direction) : direction_(direction) {}

  void Append(const uint8_t* data, size_t size);
  void Append(const std::vector<uint8_t>& data) { Append(data.data(), data.size()); }
  // the next well-formed frame, if one is complete
  bool Next(Frame* frame);
  bool NextReply(ReplyFrame* reply);
  bool NextCommand(CommandFrame* command);
  void Reset() { buffer_.clear(); }

  // bytes waiting for the rest of their frame
  size_t pending() const { return buffer_.size(); }
  // well-formed frames returned so far
  size_t frames() const { return frames_; }
  // 16-byte windows starting with '<' that were not well formed
  size_t malformed() const { return malformed_; }
  // bytes skipped outside any frame (noise before a '<')
  size_t skipped_bytes() const { return skipped_bytes_; }

 private:
  bool WellFormed(const uint8_t* frame) const;

  Direction direction_;
  std::vector<uint8_t> buffer_;
  size_t frames_ = 0;
  size_t malformed_ = 0;
  size_t skipped_bytes_ = 0;
};

}  // namespace haptics::falcon
