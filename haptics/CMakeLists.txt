# input devices: the interface, the axis mapping, Falcon kinematics and force feedback, the
# gamepad and SpaceMouse (devices.cmake), and the Falcon driver over libusb with its emulated
# device (falcon.cmake). With GLIDER_BUILD_HAPTICS off only the core is built, for the viewer's
# keyboard and mouse.
include("${CMAKE_CURRENT_LIST_DIR}/devices.cmake")
if(GLIDER_BUILD_HAPTICS)
  include("${CMAKE_CURRENT_LIST_DIR}/falcon.cmake")
endif()
