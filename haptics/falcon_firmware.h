// Getting the Falcon's DSP to run firmware (FALCON.md sections 1 and 2): detect firmware that
// is already running, otherwise put the FTDI bridge in firmware mode, do the boot handshake and
// the 'A' autobaud, send the image in 62-byte blocks checking the boot ROM's echo, switch to
// normal mode and check that frames come back; retry with close/reopen. The image is supplied
// by the user (Novint's firmware may not be shipped).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "haptics/ftdi.h"
#include "haptics/usb_transport.h"

namespace haptics::falcon {

// the firmware handshake (FALCON.md section 1(a) step 5)
constexpr uint8_t kHandshakeRequest[] = {0x0A, 0x43, 0x0D};
constexpr uint8_t kHandshakeReply[] = {0x0A, 0x44, 0x2C, 0x0D};
// the autobaud byte of the TI boot ROM (section 1(a) step 7, section 2)
constexpr uint8_t kAutobaudByte = 'A';
// every firmware image starts with the boot key 0x08AA, low byte first (section 2)
constexpr uint8_t kImageKey[] = {0xAA, 0x08};
// bytes per upload block (section 2)
constexpr size_t kUploadBlockSize = 62;

struct FirmwareOptions {
  // handshake attempts per firmware-mode entry (section 1(a) step 5)
  int handshake_tries = 100;
  // how long one handshake attempt waits for the reply
  int handshake_timeout_ms = 50;
  // how long the 'A' autobaud waits for its echo
  int autobaud_timeout_ms = 500;
  // how long one 62-byte block waits for its echo
  int block_timeout_ms = 1000;
  // compare each block's echo byte for byte (LNF makes it optional; we default to on)
  bool check_echo = true;
  // whole upload attempts, with close/reopen between them (section 2: 10)
  int max_upload_tries = 10;
  // command/reply cycles that may pass before a valid frame proves firmware runs (section 2)
  int detect_cycles = 1000;
  // how long each detection cycle waits for its reply
  int detect_read_timeout_ms = 5;
};

enum class FirmwareError {
  kNone,
  kMissingFile,    // no firmware file given, or it cannot be read
  kNotFirmware,    // the file does not start 0xAA 0x08
  kUsb,            // the transport failed (see FirmwareResult::usb)
  kHandshake,      // the boot handshake was never answered
  kAutobaud,       // the 'A' was not echoed
  kEchoMismatch,   // a firmware byte came back different
  kRejected,       // uploaded, but no frames came back in normal mode
};

// short lowercase name ("echo mismatch", ...)
const char* FirmwareErrorName(FirmwareError error);

struct FirmwareResult {
  FirmwareError error = FirmwareError::kNone;
  std::string detail;        // human text: what failed and where
  usb::Status usb;           // the transport's status when error == kUsb
  int upload_tries = 0;      // upload attempts made (0: firmware was already running)
  bool uploaded = false;     // true if this call uploaded the image

  bool ok() const { return error == FirmwareError::kNone; }
  // "echo mismatch: ..." (or "ok")
  std::string ToString() const;
};

// progress messages ("firmware: upload try 2 of 10 ...")
using FirmwareLog = std::function<void(const std::string&)>;

// reads a firmware file and checks its header
FirmwareResult LoadFirmwareFile(const std::string& path, std::vector<uint8_t>* image);
// checks an image in memory: not empty, starts 0xAA 0x08; `name` goes in the message
FirmwareResult CheckFirmwareImage(const std::vector<uint8_t>& image, const std::string& name);

// section 1(a) steps 1-4: purge, latency 16 ms, 9600 8N1, no flow control, RTS low, DTR low,
// DTR high
usb::Status EnterFirmwareMode(ftdi::Ftdi& ftdi);
// section 1(a) step 5: up to handshake_tries times 0x0A 0x43 0x0D, expecting 0x0A 0x44 0x2C 0x0D
// (a leading 0x00, as macOS may add, is tolerated)
FirmwareResult Handshake(ftdi::Ftdi& ftdi, const FirmwareOptions& options);
// section 1(a) steps 6-7: DTR low, divisor 0x15, 'A' echoed
FirmwareResult StartBootLoader(ftdi::Ftdi& ftdi, const FirmwareOptions& options);
// section 2: the image in 62-byte blocks, each echo compared when options.check_echo
FirmwareResult SendImage(ftdi::Ftdi& ftdi, const std::vector<uint8_t>& image,
                         const FirmwareOptions& options);
// section 1(b): latency 1 ms, divisor 0x0002 (plus 8N1, no flow control), purge RX and TX
usb::Status EnterNormalMode(ftdi::Ftdi& ftdi);
// section 2: sends neutral command frames until a valid reply frame arrives; false after
// `cycles` cycles without one, or on a transport error (then *io says which)
bool FirmwareRunning(ftdi::Ftdi& ftdi, int cycles, int read_timeout_ms, usb::Status* io);
// one full attempt: firmware mode, handshake, boot loader, image, normal mode, frames back
FirmwareResult UploadOnce(ftdi::Ftdi& ftdi, const std::vector<uint8_t>& image,
                          const FirmwareOptions& options);

// on an open transport: normal mode, and if no frames come back the image from `path`
// uploaded with up to max_upload_tries attempts, the transport closed and reopened (as the
// Falcon) between them. Leaves the transport open in normal mode on success.
FirmwareResult EnsureFirmware(usb::UsbTransport* transport, const std::string& path,
                              const FirmwareOptions& options, const FirmwareLog& log = nullptr);

}  // namespace haptics::falcon
