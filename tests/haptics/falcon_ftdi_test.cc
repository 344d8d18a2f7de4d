// The FTDI layer (FALCON.md section 1): request values and order, status stripping per 64-byte
// packet, the buffered reader keeping unconsumed tails.
#include "haptics/ftdi.h"

#include <gtest/gtest.h>

#include <deque>
#include <utility>

#include "haptics/falcon_emulator.h"
#include "haptics/falcon_firmware.h"

namespace haptics::ftdi {
namespace {

// records control requests and writes; plays back canned IN transfers
class RecordingTransport : public usb::UsbTransport {
 public:
  usb::Status Open(uint16_t, uint16_t) override { open = true; return usb::Status::Ok(); }
  void Close() override { open = false; }
  bool IsOpen() const override { return open; }
  usb::Status ControlOut(uint8_t request, uint16_t value, int) override {
    requests.emplace_back(request, value);
    return usb::Status::Ok();
  }
  usb::Status BulkWrite(const uint8_t* data, size_t size, size_t* written, int) override {
    writes.insert(writes.end(), data, data + size);
    *written = size;
    return usb::Status::Ok();
  }
  usb::Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int) override {
    *received = 0;
    if (transfers.empty()) return usb::Status::Error(usb::ErrorKind::kTimeout, "none left");
    std::vector<uint8_t> next = std::move(transfers.front());
    transfers.pop_front();
    EXPECT_LE(next.size(), capacity);
    std::copy(next.begin(), next.end(), data);
    *received = next.size();
    return usb::Status::Ok();
  }

  bool open = true;
  std::vector<std::pair<uint8_t, uint16_t>> requests;
  std::vector<uint8_t> writes;
  std::deque<std::vector<uint8_t>> transfers;
};

// one IN packet: the 2 status bytes, then the data
std::vector<uint8_t> Packet(const std::vector<uint8_t>& data) {
  std::vector<uint8_t> packet(data.size() + 2);
  packet[0] = 0x31;
  packet[1] = 0x60;
  std::copy(data.begin(), data.end(), packet.begin() + 2);
  return packet;
}

std::vector<uint8_t> Counting(uint8_t first, size_t count) {
  std::vector<uint8_t> bytes(count);
  for (size_t i = 0; i < count; ++i) bytes[i] = static_cast<uint8_t>(first + i);
  return bytes;
}

TEST(FalconFtdi, StripsTwoStatusBytesPerPacket) {
  // 64 + 64 + 10 bytes: 62 + 62 + 8 data bytes
  std::vector<uint8_t> transfer = Packet(Counting(0, 62));
  const auto second = Packet(Counting(62, 62));
  const auto third = Packet(Counting(124, 8));
  transfer.insert(transfer.end(), second.begin(), second.end());
  transfer.insert(transfer.end(), third.begin(), third.end());
  ASSERT_EQ(transfer.size(), 138u);
  std::vector<uint8_t> out;
  EXPECT_EQ(StripStatus(transfer.data(), transfer.size(), &out), 132u);
  EXPECT_EQ(out, Counting(0, 132));
}

TEST(FalconFtdi, StatusOnlyPacketsCarryNoData) {
  std::vector<uint8_t> out;
  const std::vector<uint8_t> idle = {0x31, 0x60};
  EXPECT_EQ(StripStatus(idle.data(), idle.size(), &out), 0u);
  EXPECT_EQ(StripStatus(idle.data(), 1, &out), 0u);  // a fragment is dropped, not misread
  EXPECT_EQ(StripStatus(idle.data(), 0, &out), 0u);
  // a full packet followed by a bare status packet
  std::vector<uint8_t> transfer = Packet(Counting(1, 62));
  transfer.insert(transfer.end(), idle.begin(), idle.end());
  EXPECT_EQ(StripStatus(transfer.data(), transfer.size(), &out), 62u);
  EXPECT_EQ(out, Counting(1, 62));
}

TEST(FalconFtdi, BufferedReaderKeepsTheTailAcrossTransfers) {
  RecordingTransport transport;
  transport.transfers.push_back(Packet({}));  // idle
  transport.transfers.push_back(Packet({0x0A, 0x44}));
  transport.transfers.push_back(Packet({0x2C, 0x0D, 'x', 'y'}));
  Ftdi ftdi(&transport);
  ASSERT_TRUE(ftdi.ReadAtLeast(4, 1000).ok());
  EXPECT_EQ(ftdi.Buffered(), (std::vector<uint8_t>{0x0A, 0x44, 0x2C, 0x0D, 'x', 'y'}));
  ftdi.Consume(4);
  EXPECT_EQ(ftdi.Buffered(), (std::vector<uint8_t>{'x', 'y'}));
  transport.transfers.push_back(Packet({'z'}));
  ASSERT_TRUE(ftdi.ReadOnce(10).ok());
  EXPECT_EQ(ftdi.Buffered(), (std::vector<uint8_t>{'x', 'y', 'z'}));
  std::vector<uint8_t> all;
  ftdi.TakeAll(&all);
  EXPECT_EQ(all.size(), 3u);
  EXPECT_TRUE(ftdi.Buffered().empty());
  // nothing more to read: a timeout, not a hang
  EXPECT_EQ(ftdi.ReadAtLeast(1, 5).kind, usb::ErrorKind::kTimeout);
}

TEST(FalconFtdi, FirmwareModeRequestsInFalconMdOrder) {
  RecordingTransport transport;
  Ftdi ftdi(&transport);
  ASSERT_TRUE(falcon::EnterFirmwareMode(ftdi).ok());
  const std::vector<std::pair<uint8_t, uint16_t>> expected = {
      {0, 1}, {0, 2},          // purge RX, TX
      {9, 16},                 // latency 16 ms
      {3, 0x4138}, {4, 0x0008}, {2, 0},  // 9600 8N1, no flow control
      {1, 0x0200}, {1, 0x0100}, {1, 0x0101},  // RTS low, DTR low, DTR high
  };
  EXPECT_EQ(transport.requests, expected);
}

TEST(FalconFtdi, NormalModeRequests) {
  RecordingTransport transport;
  Ftdi ftdi(&transport);
  ASSERT_TRUE(falcon::EnterNormalMode(ftdi).ok());
  const std::vector<std::pair<uint8_t, uint16_t>> expected = {
      {9, 1}, {3, 0x0002}, {4, 0x0008}, {2, 0}, {0, 1}, {0, 2}};
  EXPECT_EQ(transport.requests, expected);
}

TEST(FalconFtdi, EchoAcrossPacketsFromTheEmulator) {
  // 100 image bytes in the boot ROM's echo arrive as a 64-byte and a 40-byte packet
  falcon::FalconEmulator emulator;
  ASSERT_TRUE(emulator.Open(usb::kFalconVendorId, usb::kFalconProductId).ok());
  Ftdi ftdi(&emulator);
  falcon::FirmwareOptions options;
  ASSERT_TRUE(falcon::EnterFirmwareMode(ftdi).ok());
  ASSERT_TRUE(falcon::Handshake(ftdi, options).ok());
  ASSERT_TRUE(falcon::StartBootLoader(ftdi, options).ok());
  const std::vector<uint8_t> image = falcon::FalconEmulator::SyntheticFirmware(100);
  ASSERT_TRUE(ftdi.Write(image, 100).ok());
  uint8_t raw[512];
  size_t received = 0;
  ASSERT_TRUE(emulator.BulkRead(raw, sizeof(raw), &received, 200).ok());
  EXPECT_EQ(received, 64u + 40u);
  std::vector<uint8_t> data;
  StripStatus(raw, received, &data);
  EXPECT_EQ(data, image);
  // idle now: the next read is a bare status packet after the 16 ms latency timer
  ASSERT_TRUE(emulator.BulkRead(raw, sizeof(raw), &received, 200).ok());
  EXPECT_EQ(received, 2u);
}

}  // namespace
}  // namespace haptics::ftdi
