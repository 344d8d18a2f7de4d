#include "viewer/app_devices.h"

namespace glider::viewer {

std::unique_ptr<PilotInput> MakePilotInput(const ViewerOptions& options, std::string* error) {
  haptics::AxisMapping mapping = haptics::AxisMapping::Defaults(options.device);
  if (!options.mapping_path.empty()) {
    auto loaded = haptics::AxisMapping::Load(options.mapping_path, error);
    if (!loaded) return nullptr;
    mapping = std::move(*loaded);
  }
  std::unique_ptr<haptics::InputDevice> device;
  if (options.device != "keyboard") {
    *error = "--device " + options.device + " is not built into this viewer";
    return nullptr;
  }
  return std::make_unique<PilotInput>(std::move(device), std::move(mapping));
}

}  // namespace glider::viewer
