// Firmware detection, handshake and upload (FALCON.md sections 1 and 2) against the emulated
// Falcon, including every failure path and the retries. The image is the synthetic test blob.
#include "haptics/falcon_firmware.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "haptics/falcon_emulator.h"

namespace haptics::falcon {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "falcon_fw_" + std::to_string(getpid()) + "_" + name;
}

// fast settings for tests: few handshake tries, short detection
FirmwareOptions Fast() {
  FirmwareOptions options;
  options.handshake_tries = 5;
  options.handshake_timeout_ms = 30;
  options.detect_cycles = 30;
  options.max_upload_tries = 3;
  return options;
}

class FirmwareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TempPath("synthetic.bin");
    std::string error;
    ASSERT_TRUE(FalconEmulator::WriteSyntheticFirmware(path_, 2000, &error)) << error;
  }
  void TearDown() override { std::remove(path_.c_str()); }

  std::unique_ptr<FalconEmulator> OpenEmulator(EmulatorOptions options = {}) {
    auto emulator = std::make_unique<FalconEmulator>(options);
    EXPECT_TRUE(emulator->Open(usb::kFalconVendorId, usb::kFalconProductId).ok());
    return emulator;
  }

  std::string path_;
};

TEST_F(FirmwareTest, SyntheticImageIsClearlyNotNovints) {
  const auto image = FalconEmulator::SyntheticFirmware(2000);
  ASSERT_EQ(image.size(), 2000u);
  EXPECT_EQ(image[0], 0xAA);
  EXPECT_EQ(image[1], 0x08);
  const std::string banner(image.begin() + 2, image.begin() + 80);
  EXPECT_NE(banner.find("NOT NOVINT FIRMWARE"), std::string::npos);
}

TEST_F(FirmwareTest, HandshakeOnlyAt9600AfterTheDtrSequence) {
  auto emulator = OpenEmulator();
  ftdi::Ftdi ftdi(emulator.get());
  FirmwareOptions options = Fast();
  // no DTR reset yet: the DSP does not answer
  ASSERT_TRUE(ftdi.SetBaudDivisor(ftdi::kDivisor9600).ok());
  EXPECT_EQ(Handshake(ftdi, options).error, FirmwareError::kHandshake);
  EXPECT_EQ(emulator->Snapshot().handshakes_answered, 0);
  // the DTR sequence at the wrong rate: still nothing
  ASSERT_TRUE(EnterFirmwareMode(ftdi).ok());
  ASSERT_TRUE(ftdi.SetBaudDivisor(ftdi::kDivisor140k).ok());
  EXPECT_EQ(Handshake(ftdi, options).error, FirmwareError::kHandshake);
  // the full sequence of section 1(a)
  ASSERT_TRUE(EnterFirmwareMode(ftdi).ok());
  const EmulatorSnapshot before = emulator->Snapshot();
  EXPECT_EQ(before.mode, EmulatorMode::kBootRom);
  EXPECT_EQ(before.latency_ms, 16);
  EXPECT_TRUE(before.dtr);
  EXPECT_FALSE(before.rts);
  EXPECT_TRUE(Handshake(ftdi, options).ok());
  EXPECT_EQ(emulator->Snapshot().handshakes_answered, 1);
  EXPECT_EQ(emulator->Snapshot().mode, EmulatorMode::kHandshaken);
}

TEST_F(FirmwareTest, AutobaudEchoOnlyAtTheLoadRate) {
  auto emulator = OpenEmulator();
  ftdi::Ftdi ftdi(emulator.get());
  FirmwareOptions options = Fast();
  options.autobaud_timeout_ms = 40;
  ASSERT_TRUE(EnterFirmwareMode(ftdi).ok());
  ASSERT_TRUE(Handshake(ftdi, options).ok());
  // 'A' at 9600 is not the autobaud
  ASSERT_TRUE(ftdi.Write(&kAutobaudByte, 1, 100).ok());
  EXPECT_EQ(ftdi.ReadAtLeast(1, 40).kind, usb::ErrorKind::kTimeout);
  EXPECT_TRUE(StartBootLoader(ftdi, options).ok());
  EXPECT_EQ(emulator->Snapshot().mode, EmulatorMode::kLoading);
  EXPECT_FALSE(emulator->Snapshot().dtr);
  EXPECT_EQ(emulator->Snapshot().baud_divisor, ftdi::kDivisor140k);
}

TEST_F(FirmwareTest, UploadsAndSwitchesToNormalMode) {
  auto emulator = OpenEmulator();
  std::vector<std::string> log;
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, Fast(),
                                         [&](const std::string& line) { log.push_back(line); });
  ASSERT_TRUE(result.ok()) << result.ToString();
  EXPECT_TRUE(result.uploaded);
  EXPECT_EQ(result.upload_tries, 1);
  const EmulatorSnapshot snapshot = emulator->Snapshot();
  EXPECT_EQ(snapshot.mode, EmulatorMode::kRunning);
  EXPECT_EQ(snapshot.image, FalconEmulator::SyntheticFirmware(2000));
  EXPECT_EQ(snapshot.uploads_run, 1);
  EXPECT_EQ(snapshot.latency_ms, 1);
  EXPECT_EQ(snapshot.baud_divisor, ftdi::kDivisor1M5);
  EXPECT_GE(snapshot.replies, 1u);  // the frames that proved it runs
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("running"), std::string::npos);
}

TEST_F(FirmwareTest, AlreadyRunningFirmwareSkipsTheUpload) {
  EmulatorOptions options;
  options.firmware_running = true;
  auto emulator = OpenEmulator(options);
  // no file needed when nothing has to be uploaded
  FirmwareResult result = EnsureFirmware(emulator.get(), "", Fast());
  ASSERT_TRUE(result.ok()) << result.ToString();
  EXPECT_FALSE(result.uploaded);
  EXPECT_EQ(result.upload_tries, 0);
  const EmulatorSnapshot snapshot = emulator->Snapshot();
  EXPECT_EQ(snapshot.uploads_started, 0);
  EXPECT_EQ(snapshot.dsp_resets, 0);  // the running firmware was not reset
  EXPECT_EQ(snapshot.mode, EmulatorMode::kRunning);
}

TEST_F(FirmwareTest, MissingFile) {
  auto emulator = OpenEmulator();
  FirmwareResult result = EnsureFirmware(emulator.get(), TempPath("nowhere.bin"), Fast());
  EXPECT_EQ(result.error, FirmwareError::kMissingFile);
  EXPECT_NE(result.detail.find("nowhere.bin"), std::string::npos) << result.detail;
  result = EnsureFirmware(emulator.get(), "", Fast());
  EXPECT_EQ(result.error, FirmwareError::kMissingFile);
  EXPECT_NE(result.detail.find("no firmware file"), std::string::npos) << result.detail;
  EXPECT_EQ(emulator->Snapshot().uploads_started, 0);
}

TEST_F(FirmwareTest, WrongHeaderIsNotAFalconImage) {
  const std::string bad = TempPath("wrong.bin");
  {
    std::ofstream out(bad, std::ios::binary);
    out << "MZ this is not firmware";
  }
  auto emulator = OpenEmulator();
  FirmwareResult result = EnsureFirmware(emulator.get(), bad, Fast());
  EXPECT_EQ(result.error, FirmwareError::kNotFirmware);
  EXPECT_NE(result.ToString().find("not a Falcon firmware image"), std::string::npos);
  EXPECT_NE(result.detail.find("0x4D 0x5A"), std::string::npos) << result.detail;
  EXPECT_EQ(emulator->Snapshot().uploads_started, 0);
  std::remove(bad.c_str());
  // an empty file too
  std::vector<uint8_t> image;
  EXPECT_EQ(CheckFirmwareImage(image, "empty.bin").error, FirmwareError::kNotFirmware);
}

TEST_F(FirmwareTest, EchoMismatchIsRetriedThenReported) {
  EmulatorOptions options;
  options.bad_echo_uploads = -1;
  auto emulator = OpenEmulator(options);
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, Fast());
  EXPECT_EQ(result.error, FirmwareError::kEchoMismatch);
  EXPECT_EQ(result.upload_tries, 3);
  EXPECT_NE(result.detail.find("byte 70"), std::string::npos) << result.detail;
  EXPECT_NE(result.detail.find("3 upload tries"), std::string::npos) << result.detail;
  const EmulatorSnapshot snapshot = emulator->Snapshot();
  EXPECT_EQ(snapshot.uploads_started, 3);
  EXPECT_EQ(snapshot.opens, 3);  // the first open and two reopens
}

TEST_F(FirmwareTest, RetriesRecoverFromFlakyLoads) {
  EmulatorOptions options;
  options.bad_echo_uploads = 2;
  auto emulator = OpenEmulator(options);
  FirmwareOptions fast = Fast();
  fast.max_upload_tries = 10;
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, fast);
  ASSERT_TRUE(result.ok()) << result.ToString();
  EXPECT_EQ(result.upload_tries, 3);
  EXPECT_EQ(emulator->Snapshot().uploads_run, 1);
  EXPECT_TRUE(emulator->IsOpen());
}

TEST_F(FirmwareTest, WithoutTheEchoCheckAGarbledLoadShowsAsRejected) {
  // the emulator lets a garbled upload not run; unchecked, that is only seen when no frames come
  EmulatorOptions options;
  options.bad_echo_uploads = 1;
  auto emulator = OpenEmulator(options);
  FirmwareOptions fast = Fast();
  fast.check_echo = false;
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, fast);
  ASSERT_TRUE(result.ok()) << result.ToString();
  EXPECT_EQ(result.upload_tries, 2);
  EXPECT_EQ(emulator->Snapshot().uploads_started, 2);
  EXPECT_EQ(emulator->Snapshot().uploads_run, 1);
}

TEST_F(FirmwareTest, HandshakeNeverAnswered) {
  EmulatorOptions options;
  options.ignore_handshakes = -1;
  auto emulator = OpenEmulator(options);
  FirmwareOptions fast = Fast();
  fast.max_upload_tries = 2;
  const auto start = std::chrono::steady_clock::now();
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, fast);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.error, FirmwareError::kHandshake);
  EXPECT_NE(result.detail.find("5 tries"), std::string::npos) << result.detail;
  EXPECT_EQ(result.upload_tries, 2);
  EXPECT_EQ(emulator->Snapshot().handshakes_seen, 10);
  EXPECT_LT(seconds, 5.0);
}

TEST_F(FirmwareTest, HandshakeAnsweredAfterSomeTriesAndWithALeadingZero) {
  EmulatorOptions options;
  options.ignore_handshakes = 3;
  options.handshake_leading_zero = true;
  auto emulator = OpenEmulator(options);
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, Fast());
  ASSERT_TRUE(result.ok()) << result.ToString();
  EXPECT_EQ(result.upload_tries, 1);
  EXPECT_EQ(emulator->Snapshot().handshakes_seen, 4);
}

TEST_F(FirmwareTest, FirmwareRejected) {
  EmulatorOptions options;
  options.reject_firmware = true;
  auto emulator = OpenEmulator(options);
  FirmwareOptions fast = Fast();
  fast.max_upload_tries = 2;
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, fast);
  EXPECT_EQ(result.error, FirmwareError::kRejected);
  EXPECT_NE(result.detail.find("no valid frame"), std::string::npos) << result.detail;
  EXPECT_EQ(result.upload_tries, 2);
  EXPECT_EQ(emulator->Snapshot().mode, EmulatorMode::kDead);
}

TEST_F(FirmwareTest, UnplugDuringUploadStopsRetrying) {
  EmulatorOptions options;
  options.bad_echo_uploads = -1;
  auto emulator = OpenEmulator(options);
  ftdi::Ftdi ftdi(emulator.get());
  emulator->Unplug();
  FirmwareResult result = EnsureFirmware(emulator.get(), path_, Fast());
  EXPECT_EQ(result.error, FirmwareError::kUsb);
  EXPECT_EQ(result.usb.kind, usb::ErrorKind::kDisconnected);
  EXPECT_EQ(emulator->Snapshot().uploads_started, 0);
}

}  // namespace
}  // namespace haptics::falcon
