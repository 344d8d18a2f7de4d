# input devices: the interface, the axis mapping, Falcon kinematics and force feedback
# (devices.cmake), and the Falcon driver over libusb with its emulated device (falcon.cmake)
include("${CMAKE_CURRENT_LIST_DIR}/devices.cmake" OPTIONAL)
include("${CMAKE_CURRENT_LIST_DIR}/falcon.cmake" OPTIONAL)
