#include "haptics/libusb_transport.h"

#include <libusb.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace haptics::usb {
namespace {

std::string HexId(uint16_t vendor_id, uint16_t product_id) {
  char text[16];
  std::snprintf(text, sizeof(text), "%04x:%04x", vendor_id, product_id);
  return text;
}

// what a user can do about a permission error (FALCON.md section 5)
constexpr const char* kAccessHint =
    "install the udev rule haptics/udev/40-glider-falcon.rules into /etc/udev/rules.d/, "
    "add yourself to the plugdev group, then re-plug the Falcon (see haptics/FALCON-DRIVER.md)";

}  // namespace

LibusbTransport::LibusbTransport(LibusbOptions options) : options_(options) {}

LibusbTransport::~LibusbTransport() { Close(); }

Status LibusbTransport::FromLibusb(int code, const std::string& what) {
  if (code >= 0) return Status::Ok();
  std::string detail = what + ": " + libusb_error_name(code) + " (" +
                       libusb_strerror(static_cast<libusb_error>(code)) + ")";
  switch (code) {
    case LIBUSB_ERROR_ACCESS:
      return Status::Error(ErrorKind::kAccessDenied, detail + "; " + kAccessHint);
    case LIBUSB_ERROR_NO_DEVICE:
      return Status::Error(ErrorKind::kDisconnected, detail);
    case LIBUSB_ERROR_NOT_FOUND:
      return Status::Error(ErrorKind::kNoDevice, detail);
    case LIBUSB_ERROR_TIMEOUT:
      return Status::Error(ErrorKind::kTimeout, detail);
    case LIBUSB_ERROR_BUSY:
      return Status::Error(ErrorKind::kBusy,
                           detail + "; another program (another simulator instance?) holds it");
    default:
      return Status::Error(ErrorKind::kIo, detail);
  }
}

Status LibusbTransport::Open(uint16_t vendor_id, uint16_t product_id) {
  Close();
  const std::string id = HexId(vendor_id, product_id);
  // a private context, so several transports (and other libusb users) never share state
  int rc = libusb_init(&context_);
  if (rc < 0) {
    context_ = nullptr;
    Status status = FromLibusb(rc, "libusb_init");
    // without a usable USB subsystem there is, as far as we can tell, no device
    return Status::Error(ErrorKind::kNoDevice, "no USB access, so no " + id + " device (" +
                                                   status.detail + ")");
  }
  int level = options_.debug_level;
  if (const char* env = std::getenv("GLIDER_LIBUSB_DEBUG")) level = std::atoi(env);
  if (level < LIBUSB_LOG_LEVEL_NONE) level = LIBUSB_LOG_LEVEL_NONE;
  if (level > LIBUSB_LOG_LEVEL_DEBUG) level = LIBUSB_LOG_LEVEL_DEBUG;
  // libusb_set_debug is deprecated since 1.0.22 (FALCON.md section 5)
  libusb_set_option(context_, LIBUSB_OPTION_LOG_LEVEL, level);

  // walk the list ourselves rather than libusb_open_device_with_vid_pid, which cannot tell
  // "not there" from "not allowed"
  libusb_device** list = nullptr;
  ssize_t count = libusb_get_device_list(context_, &list);
  if (count < 0) {
    Status status = FromLibusb(static_cast<int>(count), "libusb_get_device_list");
    Close();
    return status;
  }
  Status result = Status::Error(ErrorKind::kNoDevice,
                                "no USB device " + id + " found (is the Falcon plugged in and "
                                "powered?)");
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list[i], &descriptor) < 0) continue;
    if (descriptor.idVendor != vendor_id || descriptor.idProduct != product_id) continue;
    rc = libusb_open(list[i], &handle_);
    if (rc < 0) {
      handle_ = nullptr;
      result = FromLibusb(rc, "open " + id);
      if (result.kind == ErrorKind::kDisconnected) {
        result = Status::Error(ErrorKind::kNoDevice, result.detail);
      }
      continue;
    }
    result = Status::Ok();
    break;
  }
  libusb_free_device_list(list, 1);
  if (!result.ok()) {
    Close();
    return result;
  }
  // ftdi_sio does not normally bind 0xCB48, but detaching is harmless (FALCON.md section 5)
  rc = libusb_set_auto_detach_kernel_driver(handle_, 1);
  if (rc < 0 && rc != LIBUSB_ERROR_NOT_SUPPORTED) {
    Status status = FromLibusb(rc, "auto-detach kernel driver on " + id);
    Close();
    return status;
  }
  rc = libusb_claim_interface(handle_, kInterface);
  if (rc < 0) {
    Status status = FromLibusb(rc, "claim interface 0 of " + id);
    Close();
    return status;
  }
  interface_claimed_ = true;
  return Status::Ok();
}

void LibusbTransport::Close() {
  if (handle_ != nullptr) {
    if (interface_claimed_) libusb_release_interface(handle_, kInterface);
    libusb_close(handle_);
  }
  handle_ = nullptr;
  interface_claimed_ = false;
  if (context_ != nullptr) libusb_exit(context_);
  context_ = nullptr;
}

Status LibusbTransport::ControlOut(uint8_t request, uint16_t value, int timeout_ms) {
  if (handle_ == nullptr) {
    return Status::Error(ErrorKind::kIo, "control request on a closed device");
  }
  int rc = libusb_control_transfer(handle_, kVendorOutRequestType, request, value, /*wIndex=*/0,
                                   nullptr, 0, static_cast<unsigned>(timeout_ms));
  char what[48];
  std::snprintf(what, sizeof(what), "control request %u value 0x%04x", request, value);
  return FromLibusb(rc, what);
}

Status LibusbTransport::BulkWrite(const uint8_t* data, size_t size, size_t* written,
                                  int timeout_ms) {
  *written = 0;
  if (handle_ == nullptr) return Status::Error(ErrorKind::kIo, "bulk write on a closed device");
  int transferred = 0;
  int rc = libusb_bulk_transfer(handle_, kBulkOutEndpoint, const_cast<uint8_t*>(data),
                                static_cast<int>(size), &transferred,
                                static_cast<unsigned>(timeout_ms));
  *written = static_cast<size_t>(transferred);
  return FromLibusb(rc, "bulk write to 0x02");
}

Status LibusbTransport::BulkRead(uint8_t* data, size_t capacity, size_t* received,
                                 int timeout_ms) {
  *received = 0;
  if (handle_ == nullptr) return Status::Error(ErrorKind::kIo, "bulk read on a closed device");
  int transferred = 0;
  int rc = libusb_bulk_transfer(handle_, kBulkInEndpoint, data, static_cast<int>(capacity),
                                &transferred, static_cast<unsigned>(timeout_ms));
  *received = static_cast<size_t>(transferred);
  return FromLibusb(rc, "bulk read from 0x81");
}

}  // namespace haptics::usb
