// The viewer's pilot input from its command line: the keyboard, plus the device --device names
// (opened and checked here) with the mapping --mapping names or the device's defaults.
#ifndef GLIDER_VIEWER_APP_DEVICES_H_
#define GLIDER_VIEWER_APP_DEVICES_H_

#include <memory>
#include <optional>
#include <string>

#include "viewer/options.h"
#include "viewer/pilot_input.h"

namespace glider::viewer {

// the device kind a mapping is for: --device, with the emulated Falcon a Falcon
std::string MappingKind(const ViewerOptions& options);
// the mapping --mapping names (the keyboard's too), else the device's defaults; nullopt with
// "FILE:LINE: what" for a bad file, "FILE: cannot open" for a missing one, or a message when its
// `device` line names another device. Needs no window: call it before glfwInit.
std::optional<haptics::AxisMapping> LoadMapping(const ViewerOptions& options, std::string* error);
// the pilot input with that mapping; null with a message naming the device when it cannot be
// opened; call after glfwInit for a device (the gamepad needs it), any time for the keyboard
std::unique_ptr<PilotInput> MakePilotInput(const ViewerOptions& options,
                                           haptics::AxisMapping mapping, std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_APP_DEVICES_H_
