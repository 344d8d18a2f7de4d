// The Falcon's IN path on arbitrary bytes: bulk transfers through the FTDI status stripping
// (haptics/ftdi.h: StripStatus and Ftdi::ReadOnce on a fake transport) into the frame parser
// (haptics/falcon_protocol.h), in fuzzed chunk sizes, either direction. Properties: every byte
// appended is accounted for (frames, skipped, malformed, pending), every frame returned is well
// formed and re-encodes to itself, and ReadOnce buffers exactly what StripStatus gives.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <deque>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "haptics/falcon_protocol.h"
#include "haptics/ftdi.h"

namespace falcon = haptics::falcon;
namespace ftdi = haptics::ftdi;
namespace usb = haptics::usb;

namespace {

// plays back the fuzzed transfers as bulk IN reads
class FakeTransport : public usb::UsbTransport {
 public:
  std::deque<std::vector<uint8_t>> transfers;
  usb::Status Open(uint16_t, uint16_t) override { return usb::Status::Ok(); }
  void Close() override {}
  bool IsOpen() const override { return true; }
  usb::Status ControlOut(uint8_t, uint16_t, int) override { return usb::Status::Ok(); }
  usb::Status BulkWrite(const uint8_t*, size_t size, size_t* written, int) override {
    *written = size;
    return usb::Status::Ok();
  }
  usb::Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int) override {
    *received = 0;
    if (transfers.empty()) return usb::Status::Error(usb::ErrorKind::kTimeout, "none");
    const std::vector<uint8_t> next = std::move(transfers.front());
    transfers.pop_front();
    FUZZ_CHECK(next.size() <= capacity);
    std::copy(next.begin(), next.end(), data);
    *received = next.size();
    return usb::Status::Ok();
  }
};

// data bytes StripStatus should keep from one transfer
size_t ExpectedData(size_t size) {
  size_t n = 0;
  for (size_t start = 0; start < size; start += ftdi::kPacketSize) {
    const size_t len = std::min(ftdi::kPacketSize, size - start);
    if (len > ftdi::kStatusBytes) n += len - ftdi::kStatusBytes;
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const bool from_device = in.ConsumeBool();
  const bool strip = in.ConsumeBool();  // raw FTDI transfers, or the frame stream itself
  falcon::FrameParser parser(from_device ? falcon::FrameParser::Direction::kFromDevice
                                         : falcon::FrameParser::Direction::kToDevice);
  FakeTransport transport;
  ftdi::Ftdi device(&transport);
  std::vector<uint8_t> stripped;
  size_t appended = 0, returned = 0;
  while (in.remaining_bytes() > 0) {
    const size_t len = in.ConsumeIntegralInRange<size_t>(0, ftdi::kReadSize);
    std::vector<uint8_t> chunk = in.ConsumeBytes<uint8_t>(len);
    std::vector<uint8_t> stream;
    if (strip) {
      const size_t n = ftdi::StripStatus(chunk.data(), chunk.size(), &stream);
      FUZZ_CHECK(n == stream.size() && n == ExpectedData(chunk.size()));
      stripped.insert(stripped.end(), stream.begin(), stream.end());
      transport.transfers.push_back(chunk);
      device.ReadOnce(1);
    } else {
      stream = std::move(chunk);
    }
    parser.Append(stream);
    appended += stream.size();
    // drain, decoding as the driver does
    while (true) {
      falcon::Frame frame;
      if (!parser.Next(&frame)) break;
      ++returned;
      if (from_device) {
        falcon::ReplyFrame reply;
        FUZZ_CHECK(falcon::DecodeReply(frame.data(), &reply));
        falcon::Frame again = falcon::EncodeReply(reply);
        again[14] = frame[14];  // byte 14 of a reply is not decoded
        FUZZ_CHECK(again == frame);
      } else {
        falcon::CommandFrame command;
        FUZZ_CHECK(falcon::DecodeCommand(frame.data(), &command));
        falcon::Frame again = falcon::EncodeCommand(command);
        again[14] = frame[14];  // nor is byte 14 of a command
        FUZZ_CHECK(again == frame);
      }
    }
    FUZZ_CHECK(parser.pending() < falcon::kFrameSize);
    FUZZ_CHECK(parser.frames() == returned);
    FUZZ_CHECK(appended == falcon::kFrameSize * parser.frames() + parser.skipped_bytes() +
                               parser.malformed() + parser.pending());
  }
  if (strip) FUZZ_CHECK(device.Buffered() == stripped);
  // the typed helpers on what is left
  falcon::ReplyFrame reply;
  falcon::CommandFrame command;
  while (parser.NextReply(&reply) || parser.NextCommand(&command)) {
  }
  device.Consume(device.Buffered().size() / 2);
  std::vector<uint8_t> rest;
  device.TakeAll(&rest);
  FUZZ_CHECK(device.Buffered().empty());
  return 0;
}
