// The real libusb transport, run for real: with no Falcon plugged in, "no device", cleanly.
#include "haptics/libusb_transport.h"

#include <gtest/gtest.h>
#include <libusb.h>

#include "haptics/falcon_device.h"

namespace haptics::usb {
namespace {

TEST(LibusbTransport, NoFalconMeansNoDevice) {
  LibusbTransport transport;
  const Status status = transport.Open(kFalconVendorId, kFalconProductId);
  if (status.ok()) GTEST_SKIP() << "a real Falcon is plugged in";
  EXPECT_EQ(status.kind, ErrorKind::kNoDevice) << status.ToString();
  EXPECT_NE(status.detail.find("0403:cb48"), std::string::npos) << status.detail;
  EXPECT_FALSE(transport.IsOpen());
  // calls on a transport that is not open fail cleanly
  uint8_t buffer[64];
  size_t count = 0;
  EXPECT_EQ(transport.BulkRead(buffer, sizeof(buffer), &count, 10).kind, ErrorKind::kIo);
  EXPECT_EQ(transport.BulkWrite(buffer, 1, &count, 10).kind, ErrorKind::kIo);
  EXPECT_EQ(transport.ControlOut(0, 1, 10).kind, ErrorKind::kIo);
  transport.Close();
  transport.Close();
  // and it can be tried again
  EXPECT_FALSE(transport.Open(kFalconVendorId, kFalconProductId).ok());
}

TEST(LibusbTransport, DebugLevelFromOptions) {
  LibusbOptions options;
  options.debug_level = 1;
  LibusbTransport transport(options);
  const Status status = transport.Open(kFalconVendorId, kFalconProductId);
  if (status.ok()) GTEST_SKIP() << "a real Falcon is plugged in";
  EXPECT_EQ(status.kind, ErrorKind::kNoDevice);
}

TEST(LibusbTransport, ErrorMapping) {
  Status access = LibusbTransport::FromLibusb(LIBUSB_ERROR_ACCESS, "open 0403:cb48");
  EXPECT_EQ(access.kind, ErrorKind::kAccessDenied);
  EXPECT_NE(access.detail.find("40-glider-falcon.rules"), std::string::npos) << access.detail;
  EXPECT_NE(access.detail.find("plugdev"), std::string::npos);
  EXPECT_EQ(LibusbTransport::FromLibusb(LIBUSB_ERROR_NO_DEVICE, "x").kind,
            ErrorKind::kDisconnected);
  EXPECT_EQ(LibusbTransport::FromLibusb(LIBUSB_ERROR_TIMEOUT, "x").kind, ErrorKind::kTimeout);
  EXPECT_EQ(LibusbTransport::FromLibusb(LIBUSB_ERROR_BUSY, "x").kind, ErrorKind::kBusy);
  EXPECT_EQ(LibusbTransport::FromLibusb(LIBUSB_ERROR_IO, "x").kind, ErrorKind::kIo);
  EXPECT_EQ(LibusbTransport::FromLibusb(LIBUSB_ERROR_PIPE, "x").kind, ErrorKind::kIo);
  EXPECT_TRUE(LibusbTransport::FromLibusb(0, "x").ok());
  EXPECT_NE(LibusbTransport::FromLibusb(LIBUSB_ERROR_IO, "bulk read").detail.find("bulk read"),
            std::string::npos);
}

TEST(LibusbTransport, FalconDeviceWithoutHardware) {
  std::string error;
  auto device = falcon::FalconDevice::OpenUsb(falcon::FalconOptions{}, &error);
  if (device) GTEST_SKIP() << "a real Falcon is plugged in";
  EXPECT_NE(error.find("no device"), std::string::npos) << error;
}

}  // namespace
}  // namespace haptics::usb
