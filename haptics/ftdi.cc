#include "haptics/ftdi.h"

#include <algorithm>
#include <chrono>

namespace haptics::ftdi {

size_t StripStatus(const uint8_t* transfer, size_t size, std::vector<uint8_t>* out) {
  size_t appended = 0;
  // each packet of a bulk transfer is 64 bytes except possibly the last (FALCON.md section 1)
  for (size_t start = 0; start < size; start += kPacketSize) {
    const size_t end = std::min(size, start + kPacketSize);
    if (end - start <= kStatusBytes) continue;
    out->insert(out->end(), transfer + start + kStatusBytes, transfer + end);
    appended += end - start - kStatusBytes;
  }
  return appended;
}

usb::Status Ftdi::Control(uint8_t request, uint16_t value) {
  return transport_->ControlOut(request, value, control_timeout_ms_);
}

usb::Status Ftdi::PurgeRx() { return Control(kRequestReset, kPurgeRx); }
usb::Status Ftdi::PurgeTx() { return Control(kRequestReset, kPurgeTx); }

usb::Status Ftdi::Purge() {
  buffer_.clear();
  usb::Status status = PurgeRx();
  if (!status.ok()) return status;
  return PurgeTx();
}

usb::Status Ftdi::SetModemControl(uint16_t value) { return Control(kRequestModemControl, value); }
usb::Status Ftdi::SetBaudDivisor(uint16_t divisor) { return Control(kRequestBaudRate, divisor); }
usb::Status Ftdi::SetDataFormat(uint16_t format) { return Control(kRequestDataFormat, format); }
usb::Status Ftdi::SetLatencyTimer(uint8_t milliseconds) {
  return Control(kRequestLatency, milliseconds);
}
usb::Status Ftdi::SetFlowControl(uint16_t value) { return Control(kRequestFlowControl, value); }

usb::Status Ftdi::Write(const uint8_t* data, size_t size, int timeout_ms) {
  size_t done = 0;
  // a device that keeps accepting nothing is as good as a timeout
  int stalls = 0;
  while (done < size) {
    size_t written = 0;
    usb::Status status = transport_->BulkWrite(data + done, size - done, &written, timeout_ms);
    done += written;
    if (!status.ok()) return status;
    if (written == 0 && ++stalls > 3) {
      return usb::Status::Error(usb::ErrorKind::kTimeout, "bulk write accepted no bytes");
    }
  }
  return usb::Status::Ok();
}

usb::Status Ftdi::ReadOnce(int timeout_ms) {
  uint8_t transfer[kReadSize];
  size_t received = 0;
  usb::Status status = transport_->BulkRead(transfer, sizeof(transfer), &received, timeout_ms);
  // a timed-out transfer may still have moved whole packets
  StripStatus(transfer, received, &buffer_);
  return status;
}

usb::Status Ftdi::ReadAtLeast(size_t count, int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (buffer_.size() < count) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                            Clock::now());
    if (left.count() <= 0) {
      return usb::Status::Error(usb::ErrorKind::kTimeout, "waited " + std::to_string(timeout_ms) +
                                                              " ms for " + std::to_string(count) +
                                                              " bytes, got " +
                                                              std::to_string(buffer_.size()));
    }
    usb::Status status = ReadOnce(static_cast<int>(std::max<long long>(1, left.count())));
    if (!status.ok() && status.kind != usb::ErrorKind::kTimeout) return status;
  }
  return usb::Status::Ok();
}

void Ftdi::Consume(size_t count) {
  count = std::min(count, buffer_.size());
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(count));
}

void Ftdi::TakeAll(std::vector<uint8_t>* out) {
  out->insert(out->end(), buffer_.begin(), buffer_.end());
  buffer_.clear();
}

}  // namespace haptics::ftdi
