#include "viewer/app_devices.h"

#ifdef GLIDER_HAVE_DEVICES
#include "haptics/gamepad_device.h"
#include "haptics/spacemouse_device.h"
#endif
#ifdef GLIDER_HAVE_FALCON
#include "haptics/falcon_device.h"
#include "haptics/falcon_emulator.h"
#endif

namespace glider::viewer {

namespace {

// the device --device names; null with a message if it is not there
std::unique_ptr<haptics::InputDevice> OpenDevice(const ViewerOptions& o, std::string* error) {
  std::unique_ptr<haptics::InputDevice> device;
#ifdef GLIDER_HAVE_DEVICES
  if (o.device == "gamepad") device = std::make_unique<haptics::GamepadDevice>();
  if (o.device == "spacemouse") device = std::make_unique<haptics::SpaceMouseDevice>();
#endif
#ifdef GLIDER_HAVE_FALCON
  haptics::falcon::FalconOptions falcon;
  falcon.firmware_path = o.firmware_path;
  if (o.device == "falcon") {
    auto f = haptics::falcon::FalconDevice::OpenUsb(falcon, error);
    if (!f) {
      *error = "falcon: " + *error;
      return nullptr;
    }
    device = std::move(f);
  }
  if (o.device == "falcon-emulator") {
    // with a firmware file the emulated Falcon starts cold, as a real one after power-up:
    // the file is uploaded and the grip script has to home it; without one it is ready
    haptics::falcon::EmulatorOptions emulated;
    emulated.firmware_running = emulated.start_homed = o.firmware_path.empty();
    emulated.unplug_after_ms = o.emulator_unplug_ms;
    auto f = haptics::falcon::FalconDevice::OpenEmulated(o.grip_script, falcon, error, &emulated);
    if (!f) {
      *error = "falcon-emulator: " + *error;
      return nullptr;
    }
    device = std::move(f);
  }
#endif
  if (!device) {
    *error = "--device " + o.device + " is not built into this viewer (see haptics/README.md)";
    return nullptr;
  }
  device->Poll();
  const haptics::DeviceState& s = device->State();
  // the Falcon may still need homing: it is there, the keyboard flies until it is homed
  if (!s.connected && o.device != "falcon" && o.device != "falcon-emulator") {
    *error = o.device + ": " + (s.status.empty() ? std::string("not connected") : s.status);
    return nullptr;
  }
  return device;
}

}  // namespace

std::string MappingKind(const ViewerOptions& options) {
  // the emulated Falcon is a Falcon to the mapping
  return options.device == "falcon-emulator" ? "falcon" : options.device;
}

std::optional<haptics::AxisMapping> LoadMapping(const ViewerOptions& options, std::string* error) {
  const std::string kind = MappingKind(options);
  if (options.mapping_path.empty()) return haptics::AxisMapping::Defaults(kind);
  auto loaded = haptics::AxisMapping::Load(options.mapping_path, error);
  if (!loaded) return std::nullopt;
  if (!loaded->device().empty() && loaded->device() != kind) {
    *error = options.mapping_path + ": a mapping for the " + loaded->device() +
             " (its device line), but the viewer flies with the " + kind +
             (options.device == "keyboard" ? " (no --device given)" : " (--device)");
    return std::nullopt;
  }
  return loaded;
}

std::unique_ptr<PilotInput> MakePilotInput(const ViewerOptions& options,
                                           haptics::AxisMapping mapping, std::string* error) {
  std::unique_ptr<haptics::InputDevice> device;
  if (options.device != "keyboard") {
    device = OpenDevice(options, error);
    if (!device) return nullptr;
  }
  haptics::InputDevice* raw = device.get();
  auto input =
      std::make_unique<PilotInput>(std::move(device), std::move(mapping), options.device);
#ifdef GLIDER_HAVE_FALCON
  // the grip's LEDs: green while it flies the glider, blue while it pushes back
  if (auto* falcon = dynamic_cast<haptics::falcon::FalconDevice*>(raw)) {
    input->set_indicator([falcon](bool driving, bool feedback) {
      falcon->SetLeds(false, driving, driving && feedback);
    });
  }
#endif
  (void)raw;
  return input;
}

}  // namespace glider::viewer
