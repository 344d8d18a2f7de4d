// A thin USB transport at the level of single transfers, just wide enough for the Falcon's FTDI
// bridge (FALCON.md section 1): open one device by VID/PID, vendor control OUT requests
// (bmRequestType 0x40, wIndex 0, no data stage), bulk writes to endpoint 0x02 and bulk reads from
// endpoint 0x81. LibusbTransport implements it on libusb-1.0; FalconEmulator plays the device's
// side of it so the driver runs in tests without hardware.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace haptics::usb {

// the Falcon's USB identity and endpoints (FALCON.md section 1)
constexpr uint16_t kFalconVendorId = 0x0403;
constexpr uint16_t kFalconProductId = 0xCB48;
constexpr uint8_t kBulkOutEndpoint = 0x02;
constexpr uint8_t kBulkInEndpoint = 0x81;
constexpr uint8_t kVendorOutRequestType = 0x40;
constexpr int kInterface = 0;

// what went wrong, in the few kinds a caller reacts to differently
enum class ErrorKind {
  kNone,           // success
  kNoDevice,       // nothing with that VID/PID is plugged in (or visible)
  kAccessDenied,   // found, but this user may not open it (udev rule missing)
  kDisconnected,   // was open, is gone now (unplugged)
  kTimeout,        // the transfer did not complete in time
  kIo,             // any other transfer or protocol failure
  kBusy,           // another program or driver holds the interface
};

// short lowercase name of an error kind ("no device", "access denied", ...)
inline const char* ErrorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kNone: return "ok";
    case ErrorKind::kNoDevice: return "no device";
    case ErrorKind::kAccessDenied: return "access denied";
    case ErrorKind::kDisconnected: return "disconnected";
    case ErrorKind::kTimeout: return "timeout";
    case ErrorKind::kIo: return "I/O error";
    case ErrorKind::kBusy: return "busy";
  }
  return "unknown";
}

// result of a transport call: a kind plus human detail text
struct Status {
  ErrorKind kind = ErrorKind::kNone;
  std::string detail;

  bool ok() const { return kind == ErrorKind::kNone; }
  static Status Ok() { return Status{}; }
  static Status Error(ErrorKind kind, std::string detail) {
    return Status{kind, std::move(detail)};
  }
  // "access denied: ..." (or "ok")
  std::string ToString() const {
    if (detail.empty()) return ErrorKindName(kind);
    return std::string(ErrorKindName(kind)) + ": " + detail;
  }
};

class UsbTransport {
 public:
  virtual ~UsbTransport() = default;
  // opens the first device with this VID/PID and claims interface 0
  virtual Status Open(uint16_t vendor_id, uint16_t product_id) = 0;
  // releases the interface and closes the device; safe to call when not open
  virtual void Close() = 0;
  virtual bool IsOpen() const = 0;
  // vendor control OUT request: bmRequestType 0x40, wIndex 0, no data stage
  virtual Status ControlOut(uint8_t request, uint16_t value, int timeout_ms) = 0;
  // bulk transfer to endpoint 0x02; *written gets the bytes the device accepted
  virtual Status BulkWrite(const uint8_t* data, size_t size, size_t* written, int timeout_ms) = 0;
  // one bulk transfer from endpoint 0x81 into data[0, capacity); *received gets the byte count,
  // also on a timeout (which may still have moved some packets)
  virtual Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int timeout_ms) = 0;
};

}  // namespace haptics::usb
