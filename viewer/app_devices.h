// The viewer's pilot input from its command line: the keyboard, plus the device --device names
// (opened and checked here) with the mapping --mapping names or the device's defaults.
#ifndef GLIDER_VIEWER_APP_DEVICES_H_
#define GLIDER_VIEWER_APP_DEVICES_H_

#include <memory>
#include <string>

#include "viewer/options.h"
#include "viewer/pilot_input.h"

namespace glider::viewer {

// null with a message naming the device, file or line when the device cannot be opened or the
// mapping is bad; call after glfwInit (the gamepad needs it)
std::unique_ptr<PilotInput> MakePilotInput(const ViewerOptions& options, std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_APP_DEVICES_H_
