// The FTDI FT232R control layer the Falcon sits behind (FALCON.md section 1): the vendor
// requests (purge, modem control, flow control, baud divisor, data format, latency timer) and
// the IN side, where every 64-byte packet starts with 2 status bytes that must be stripped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "haptics/usb_transport.h"

namespace haptics::ftdi {

// bRequest values (FALCON.md section 1; bit-bang mode 0x0B is never used)
constexpr uint8_t kRequestReset = 0;
constexpr uint8_t kRequestModemControl = 1;
constexpr uint8_t kRequestFlowControl = 2;
constexpr uint8_t kRequestBaudRate = 3;
constexpr uint8_t kRequestDataFormat = 4;
constexpr uint8_t kRequestLatency = 9;

// wValue of the reset request: purge the RX (device to host) or TX (host to device) buffer
constexpr uint16_t kPurgeRx = 1;
constexpr uint16_t kPurgeTx = 2;
// wValue of the modem-control request
constexpr uint16_t kDtrHigh = 0x0101;
constexpr uint16_t kDtrLow = 0x0100;
constexpr uint16_t kRtsLow = 0x0200;
// wValue of the flow-control request: none
constexpr uint16_t kFlowNone = 0;
// baud divisors on the 3 MHz base (FALCON.md section 1)
constexpr uint16_t kDivisor9600 = 0x4138;
constexpr uint16_t kDivisor140k = 0x0015;   // ~142,857 baud, the firmware-load rate
constexpr uint16_t kDivisor1M5 = 0x0002;    // 1.5 Mbaud, the running-firmware rate
// wValue of the data-format request: 8 data bits, no parity, 1 stop bit
constexpr uint16_t kFormat8N1 = 0x0008;

// USB packet size of the full-speed FT232R, and its status prefix per packet
constexpr size_t kPacketSize = 64;
constexpr size_t kStatusBytes = 2;
// the read size: a small handshake buffer broke firmware loads (FALCON.md section 5)
constexpr size_t kReadSize = 512;

// appends the data bytes of one bulk IN transfer to *out, dropping the 2 status bytes at the
// start of each 64-byte packet; returns the number of data bytes appended. A trailing fragment
// shorter than the status prefix carries no data and is dropped.
size_t StripStatus(const uint8_t* transfer, size_t size, std::vector<uint8_t>* out);

// the FTDI requests and the IN stream of one open transport
class Ftdi {
 public:
  explicit Ftdi(usb::UsbTransport* transport, int control_timeout_ms = 100)
      : transport_(transport), control_timeout_ms_(control_timeout_ms) {}

  usb::Status PurgeRx();
  usb::Status PurgeTx();
  // purges both buffers, RX then TX; also forgets buffered IN data on the host side
  usb::Status Purge();
  usb::Status SetModemControl(uint16_t value);
  usb::Status SetDtr(bool high) { return SetModemControl(high ? kDtrHigh : kDtrLow); }
  usb::Status SetRtsLow() { return SetModemControl(kRtsLow); }
  usb::Status SetBaudDivisor(uint16_t divisor);
  usb::Status SetDataFormat(uint16_t format);
  usb::Status SetLatencyTimer(uint8_t milliseconds);
  usb::Status SetFlowControl(uint16_t value);

  // writes all of data (in as many bulk transfers as it takes)
  usb::Status Write(const uint8_t* data, size_t size, int timeout_ms);
  usb::Status Write(const std::vector<uint8_t>& data, int timeout_ms) {
    return Write(data.data(), data.size(), timeout_ms);
  }
  // one bulk read of up to kReadSize bytes; its data bytes go to the end of Buffered().
  // A timeout with nothing received is returned as kTimeout.
  usb::Status ReadOnce(int timeout_ms);
  // reads until at least `count` data bytes are buffered or timeout_ms passes
  usb::Status ReadAtLeast(size_t count, int timeout_ms);

  // data received and not yet consumed (the unparsed tail stays here between reads)
  const std::vector<uint8_t>& Buffered() const { return buffer_; }
  // removes the first `count` buffered bytes
  void Consume(size_t count);
  // moves all buffered bytes to *out (appending) and empties the buffer
  void TakeAll(std::vector<uint8_t>* out);
  void ClearBuffer() { buffer_.clear(); }

  usb::UsbTransport* transport() const { return transport_; }

 private:
  usb::Status Control(uint8_t request, uint16_t value);

  usb::UsbTransport* transport_;
  int control_timeout_ms_;
  std::vector<uint8_t> buffer_;
};

}  // namespace haptics::ftdi
