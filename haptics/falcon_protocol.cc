#include "haptics/falcon_protocol.h"

#include <algorithm>

namespace haptics::falcon {
namespace {

bool IsNibble(uint8_t byte) { return byte >= kNibbleBase && byte < kNibbleBase + 16; }

// three int16 values as 12 nibble bytes, each LS-nibble first (FALCON.md section 3)
void PutValues(const std::array<int16_t, 3>& values, Frame* frame) {
  for (int k = 0; k < 3; ++k) {
    const uint16_t bits = static_cast<uint16_t>(values[k]);
    for (int i = 0; i < 4; ++i) {
      (*frame)[1 + 4 * k + i] = static_cast<uint8_t>(kNibbleBase + ((bits >> (4 * i)) & 0xF));
    }
  }
}

std::array<int16_t, 3> GetValues(const uint8_t* frame) {
  std::array<int16_t, 3> values{};
  for (int k = 0; k < 3; ++k) {
    uint16_t bits = 0;
    for (int i = 0; i < 4; ++i) {
      bits |= static_cast<uint16_t>((frame[1 + 4 * k + i] - kNibbleBase) & 0xF) << (4 * i);
    }
    values[k] = static_cast<int16_t>(bits);
  }
  return values;
}

bool ValuesWellFormed(const uint8_t* frame) {
  if (frame[0] != kFrameStart || frame[kFrameSize - 1] != kFrameEnd) return false;
  for (size_t i = 1; i <= 12; ++i) {
    if (!IsNibble(frame[i])) return false;
  }
  return true;
}

// the device's byte 13 carries 7 bits: buttons (0-3) and homed flags (4-6)
bool IsStatusByte(uint8_t byte) { return byte >= kNibbleBase && byte <= kNibbleBase + 0x7F; }

bool CommandWellFormed(const uint8_t* frame) {
  return ValuesWellFormed(frame) && IsNibble(frame[13]) && IsNibble(frame[14]);
}

// byte 14 of a reply is unknown (FALCON.md section 3): anything but a frame delimiter
bool ReplyWellFormed(const uint8_t* frame) {
  return ValuesWellFormed(frame) && IsStatusByte(frame[13]) && frame[14] != kFrameStart &&
         frame[14] != kFrameEnd;
}

}  // namespace

Frame EncodeCommand(const CommandFrame& command) {
  Frame frame{};
  frame[0] = kFrameStart;
  PutValues(command.motor, &frame);
  frame[13] = static_cast<uint8_t>(kNibbleBase + (command.flags & 0xF));
  // byte 14 is unknown; send 'A' (FALCON.md section 3)
  frame[14] = kNibbleBase;
  frame[15] = kFrameEnd;
  return frame;
}

Frame EncodeReply(const ReplyFrame& reply) {
  Frame frame{};
  frame[0] = kFrameStart;
  PutValues(reply.encoder, &frame);
  frame[13] = static_cast<uint8_t>(kNibbleBase + ((reply.buttons & 0xF) |
                                                  ((reply.homed & kAllHomed) << 4)));
  frame[14] = kNibbleBase;
  frame[15] = kFrameEnd;
  return frame;
}

bool DecodeCommand(const uint8_t* frame, CommandFrame* command) {
  if (!CommandWellFormed(frame)) return false;
  command->motor = GetValues(frame);
  command->flags = static_cast<uint8_t>(frame[13] - kNibbleBase);
  return true;
}

bool DecodeReply(const uint8_t* frame, ReplyFrame* reply) {
  if (!ReplyWellFormed(frame)) return false;
  reply->encoder = GetValues(frame);
  const uint8_t status = static_cast<uint8_t>(frame[13] - kNibbleBase);
  reply->buttons = status & 0xF;
  reply->homed = (status >> 4) & kAllHomed;
  return true;
}

bool FrameParser::WellFormed(const uint8_t* frame) const {
  return direction_ == Direction::kFromDevice ? ReplyWellFormed(frame) : CommandWellFormed(frame);
}

void FrameParser::Append(const uint8_t* data, size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
}

bool FrameParser::Next(Frame* frame) {
  size_t start = 0;
  bool found = false;
  while (true) {
    auto it = std::find(buffer_.begin() + static_cast<std::ptrdiff_t>(start), buffer_.end(),
                        kFrameStart);
    const size_t at = static_cast<size_t>(it - buffer_.begin());
    skipped_bytes_ += at - start;
    start = at;
    if (buffer_.size() - start < kFrameSize) break;  // partial (or nothing): keep it
    if (WellFormed(buffer_.data() + start)) {
      std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(start), kFrameSize,
                  frame->begin());
      start += kFrameSize;
      ++frames_;
      found = true;
      break;
    }
    // not a frame: resync on the next '<' after this one
    ++malformed_;
    ++start;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
  return found;
}

bool FrameParser::NextReply(ReplyFrame* reply) {
  Frame frame;
  while (Next(&frame)) {
    if (DecodeReply(frame.data(), reply)) return true;
  }
  return false;
}

bool FrameParser::NextCommand(CommandFrame* command) {
  Frame frame;
  while (Next(&frame)) {
    if (DecodeCommand(frame.data(), command)) return true;
  }
  return false;
}

}  // namespace haptics::falcon
