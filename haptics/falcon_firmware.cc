#include "haptics/falcon_firmware.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "haptics/falcon_protocol.h"

namespace haptics::falcon {
namespace {

FirmwareResult Fail(FirmwareError error, std::string detail) {
  FirmwareResult result;
  result.error = error;
  result.detail = std::move(detail);
  return result;
}

FirmwareResult FailUsb(const usb::Status& status, const std::string& during) {
  FirmwareResult result = Fail(FirmwareError::kUsb, during + ": " + status.ToString());
  result.usb = status;
  return result;
}

std::string Hex(uint8_t byte) {
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02X", byte);
  return text;
}

// index of `pattern` in `data`, or npos
size_t Find(const std::vector<uint8_t>& data, const uint8_t* pattern, size_t size) {
  auto it = std::search(data.begin(), data.end(), pattern, pattern + size);
  return it == data.end() ? std::string::npos : static_cast<size_t>(it - data.begin());
}

// a transport error that ends every attempt: the device is not there any more
bool Fatal(const usb::Status& status) {
  return status.kind == usb::ErrorKind::kDisconnected ||
         status.kind == usb::ErrorKind::kNoDevice ||
         status.kind == usb::ErrorKind::kAccessDenied;
}

}  // namespace

const char* FirmwareErrorName(FirmwareError error) {
  switch (error) {
    case FirmwareError::kNone: return "ok";
    case FirmwareError::kMissingFile: return "missing firmware file";
    case FirmwareError::kNotFirmware: return "not a Falcon firmware image";
    case FirmwareError::kUsb: return "USB error";
    case FirmwareError::kHandshake: return "handshake failed";
    case FirmwareError::kAutobaud: return "boot loader did not answer";
    case FirmwareError::kEchoMismatch: return "echo mismatch";
    case FirmwareError::kRejected: return "firmware rejected";
  }
  return "unknown";
}

std::string FirmwareResult::ToString() const {
  if (ok()) return "ok";
  return std::string(FirmwareErrorName(error)) + ": " + detail;
}

FirmwareResult CheckFirmwareImage(const std::vector<uint8_t>& image, const std::string& name) {
  // every .bin starts with the boot key 0x08AA (FALCON.md section 2)
  if (image.size() < 2 || image[0] != kImageKey[0] || image[1] != kImageKey[1]) {
    std::string first = image.empty() ? "nothing" : Hex(image[0]);
    if (image.size() > 1) first += " " + Hex(image[1]);
    return Fail(FirmwareError::kNotFirmware,
                name + " starts with " + first + ", a Falcon firmware image starts 0xAA 0x08 "
                "(e.g. nvent_firmware.bin or test_firmware.bin; see haptics/FALCON-DRIVER.md)");
  }
  return FirmwareResult{};
}

FirmwareResult LoadFirmwareFile(const std::string& path, std::vector<uint8_t>* image) {
  if (path.empty()) {
    return Fail(FirmwareError::kMissingFile,
                "the Falcon has no firmware running and no firmware file was given; set the "
                "path to nvent_firmware.bin or test_firmware.bin (the Novint file is not "
                "shipped, see haptics/FALCON-DRIVER.md)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Fail(FirmwareError::kMissingFile, path + ": cannot open the firmware file");
  image->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) return Fail(FirmwareError::kMissingFile, path + ": read error");
  return CheckFirmwareImage(*image, path);
}

usb::Status EnterFirmwareMode(ftdi::Ftdi& ftdi) {
  // FALCON.md section 1(a), steps 1-4, in order
  usb::Status s = ftdi.Purge();
  if (s.ok()) s = ftdi.SetLatencyTimer(16);
  if (s.ok()) s = ftdi.SetBaudDivisor(ftdi::kDivisor9600);
  if (s.ok()) s = ftdi.SetDataFormat(ftdi::kFormat8N1);
  if (s.ok()) s = ftdi.SetFlowControl(ftdi::kFlowNone);
  if (s.ok()) s = ftdi.SetRtsLow();
  if (s.ok()) s = ftdi.SetDtr(false);
  if (s.ok()) s = ftdi.SetDtr(true);
  return s;
}

FirmwareResult Handshake(ftdi::Ftdi& ftdi, const FirmwareOptions& options) {
  ftdi.ClearBuffer();
  for (int attempt = 0; attempt < options.handshake_tries; ++attempt) {
    usb::Status s = ftdi.Write(kHandshakeRequest, sizeof(kHandshakeRequest), 100);
    if (!s.ok()) return FailUsb(s, "handshake write");
    s = ftdi.ReadAtLeast(sizeof(kHandshakeReply), options.handshake_timeout_ms);
    if (!s.ok() && s.kind != usb::ErrorKind::kTimeout) return FailUsb(s, "handshake read");
    // leading 0x00s (macOS) or other bytes before the reply are tolerated
    const size_t at = Find(ftdi.Buffered(), kHandshakeReply, sizeof(kHandshakeReply));
    if (at != std::string::npos) {
      ftdi.Consume(at + sizeof(kHandshakeReply));
      return FirmwareResult{};
    }
    ftdi.ClearBuffer();
  }
  return Fail(FirmwareError::kHandshake,
              "no answer to the boot handshake after " + std::to_string(options.handshake_tries) +
                  " tries (is the Falcon on wall power? try re-plugging it)");
}

FirmwareResult StartBootLoader(ftdi::Ftdi& ftdi, const FirmwareOptions& options) {
  // FALCON.md section 1(a), steps 6-7
  usb::Status s = ftdi.SetDtr(false);
  if (s.ok()) s = ftdi.SetBaudDivisor(ftdi::kDivisor140k);
  if (!s.ok()) return FailUsb(s, "boot loader set-up");
  ftdi.ClearBuffer();
  s = ftdi.Write(&kAutobaudByte, 1, 100);
  if (!s.ok()) return FailUsb(s, "autobaud write");
  s = ftdi.ReadAtLeast(1, options.autobaud_timeout_ms);
  if (!s.ok() && s.kind != usb::ErrorKind::kTimeout) return FailUsb(s, "autobaud read");
  if (ftdi.Buffered().empty() || ftdi.Buffered()[0] != kAutobaudByte) {
    std::string got = ftdi.Buffered().empty() ? "nothing" : Hex(ftdi.Buffered()[0]);
    return Fail(FirmwareError::kAutobaud, "sent 'A' to the boot loader, got " + got + " back");
  }
  ftdi.Consume(1);
  return FirmwareResult{};
}

FirmwareResult SendImage(ftdi::Ftdi& ftdi, const std::vector<uint8_t>& image,
                         const FirmwareOptions& options) {
  ftdi.ClearBuffer();
  for (size_t offset = 0; offset < image.size(); offset += kUploadBlockSize) {
    const size_t size = std::min(kUploadBlockSize, image.size() - offset);
    usb::Status s = ftdi.Write(image.data() + offset, size, options.block_timeout_ms);
    if (!s.ok()) return FailUsb(s, "firmware write at byte " + std::to_string(offset));
    // the boot ROM echoes every byte (section 2)
    s = ftdi.ReadAtLeast(size, options.block_timeout_ms);
    if (!s.ok()) {
      if (s.kind == usb::ErrorKind::kTimeout) {
        return Fail(FirmwareError::kEchoMismatch,
                    "the echo of bytes " + std::to_string(offset) + ".." +
                        std::to_string(offset + size - 1) + " did not come back (" + s.detail +
                        ")");
      }
      return FailUsb(s, "firmware echo read at byte " + std::to_string(offset));
    }
    if (options.check_echo) {
      for (size_t i = 0; i < size; ++i) {
        const uint8_t got = ftdi.Buffered()[i];
        if (got != image[offset + i]) {
          return Fail(FirmwareError::kEchoMismatch,
                      "byte " + std::to_string(offset + i) + " of the image was sent as " +
                          Hex(image[offset + i]) + " and echoed as " + Hex(got));
        }
      }
    }
    ftdi.Consume(size);
  }
  return FirmwareResult{};
}

usb::Status EnterNormalMode(ftdi::Ftdi& ftdi) {
  // FALCON.md section 1(b): latency 1 ms ("VERY IMPORTANT"), divisor 0x0002, purge RX and TX.
  // Data format and flow control are set again too, so normal mode never depends on what an
  // earlier session left in the bridge.
  usb::Status s = ftdi.SetLatencyTimer(1);
  if (s.ok()) s = ftdi.SetBaudDivisor(ftdi::kDivisor1M5);
  if (s.ok()) s = ftdi.SetDataFormat(ftdi::kFormat8N1);
  if (s.ok()) s = ftdi.SetFlowControl(ftdi::kFlowNone);
  if (s.ok()) s = ftdi.Purge();
  return s;
}

bool FirmwareRunning(ftdi::Ftdi& ftdi, int cycles, int read_timeout_ms, usb::Status* io) {
  *io = usb::Status::Ok();
  const Frame neutral = EncodeCommand(CommandFrame{});
  FrameParser parser(FrameParser::Direction::kFromDevice);
  ftdi.ClearBuffer();
  for (int cycle = 0; cycle < cycles; ++cycle) {
    usb::Status s = ftdi.Write(neutral.data(), neutral.size(), 100);
    if (s.ok() || s.kind == usb::ErrorKind::kTimeout) s = ftdi.ReadOnce(read_timeout_ms);
    if (!s.ok() && s.kind != usb::ErrorKind::kTimeout) {
      *io = s;
      return false;
    }
    std::vector<uint8_t> data;
    ftdi.TakeAll(&data);
    parser.Append(data);
    ReplyFrame reply;
    if (parser.NextReply(&reply)) return true;
  }
  return false;
}

FirmwareResult UploadOnce(ftdi::Ftdi& ftdi, const std::vector<uint8_t>& image,
                          const FirmwareOptions& options) {
  usb::Status s = EnterFirmwareMode(ftdi);
  if (!s.ok()) return FailUsb(s, "firmware mode set-up");
  FirmwareResult result = Handshake(ftdi, options);
  if (!result.ok()) return result;
  result = StartBootLoader(ftdi, options);
  if (!result.ok()) return result;
  result = SendImage(ftdi, image, options);
  if (!result.ok()) return result;
  s = EnterNormalMode(ftdi);
  if (!s.ok()) return FailUsb(s, "normal mode set-up");
  if (!FirmwareRunning(ftdi, options.detect_cycles, options.detect_read_timeout_ms, &s)) {
    if (!s.ok()) return FailUsb(s, "first frames after upload");
    return Fail(FirmwareError::kRejected,
                "uploaded " + std::to_string(image.size()) + " bytes but no valid frame came "
                "back in " + std::to_string(options.detect_cycles) +
                " cycles (wrong firmware file for this Falcon?)");
  }
  return FirmwareResult{};
}

FirmwareResult EnsureFirmware(usb::UsbTransport* transport, const std::string& path,
                              const FirmwareOptions& options, const FirmwareLog& log) {
  auto say = [&](const std::string& text) {
    if (log) log(text);
  };
  ftdi::Ftdi ftdi(transport);
  usb::Status s = EnterNormalMode(ftdi);
  if (!s.ok()) return FailUsb(s, "normal mode set-up");
  // the firmware lives in DSP RAM and survives until power-off (section 2)
  if (FirmwareRunning(ftdi, options.detect_cycles, options.detect_read_timeout_ms, &s)) {
    say("firmware: already running, no upload");
    return FirmwareResult{};
  }
  if (!s.ok()) return FailUsb(s, "looking for running firmware");

  std::vector<uint8_t> image;
  FirmwareResult result = LoadFirmwareFile(path, &image);
  if (!result.ok()) return result;

  const int tries = std::max(1, options.max_upload_tries);
  for (int attempt = 1; attempt <= tries; ++attempt) {
    if (attempt > 1) {
      // flaky loads are retried with a fresh open (section 2, section 5)
      transport->Close();
      s = transport->Open(usb::kFalconVendorId, usb::kFalconProductId);
      if (!s.ok()) {
        result = FailUsb(s, "reopening the Falcon for upload try " + std::to_string(attempt));
        result.upload_tries = attempt - 1;
        return result;
      }
    }
    say("firmware: upload try " + std::to_string(attempt) + " of " + std::to_string(tries) +
        " (" + std::to_string(image.size()) + " bytes from " + path + ")");
    result = UploadOnce(ftdi, image, options);
    result.upload_tries = attempt;
    if (result.ok()) {
      result.uploaded = true;
      say("firmware: running");
      return result;
    }
    say("firmware: try " + std::to_string(attempt) + " failed: " + result.ToString());
    if (result.error == FirmwareError::kUsb && Fatal(result.usb)) return result;
  }
  result.detail += " (gave up after " + std::to_string(tries) + " upload tries)";
  return result;
}

}  // namespace haptics::falcon
