// UsbTransport on libusb-1.0 (1.0.26 or newer): a private libusb context per transport, the
// device found by VID/PID, the kernel driver auto-detached and interface 0 claimed
// (FALCON.md sections 1 and 5).
#pragma once

#include <memory>
#include <string>

#include "haptics/usb_transport.h"

struct libusb_context;
struct libusb_device_handle;

namespace haptics::usb {

struct LibusbOptions {
  // libusb's own log level: 0 none, 1 error, 2 warning, 3 info, 4 debug (set with
  // libusb_set_option, FALCON.md section 5); the environment variable GLIDER_LIBUSB_DEBUG
  // overrides it when set
  int debug_level = 0;
};

class LibusbTransport : public UsbTransport {
 public:
  explicit LibusbTransport(LibusbOptions options = {});
  ~LibusbTransport() override;
  LibusbTransport(const LibusbTransport&) = delete;
  LibusbTransport& operator=(const LibusbTransport&) = delete;

  Status Open(uint16_t vendor_id, uint16_t product_id) override;
  void Close() override;
  bool IsOpen() const override { return handle_ != nullptr; }
  Status ControlOut(uint8_t request, uint16_t value, int timeout_ms) override;
  Status BulkWrite(const uint8_t* data, size_t size, size_t* written, int timeout_ms) override;
  Status BulkRead(uint8_t* data, size_t capacity, size_t* received, int timeout_ms) override;

  // maps a libusb error code to our kinds; `what` names the call ("claim interface 0")
  static Status FromLibusb(int code, const std::string& what);

 private:
  LibusbOptions options_;
  libusb_context* context_ = nullptr;
  libusb_device_handle* handle_ = nullptr;
  bool interface_claimed_ = false;
};

}  // namespace haptics::usb
