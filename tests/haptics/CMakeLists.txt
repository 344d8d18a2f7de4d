# haptics tests, without hardware: devices_tests.cmake (mapping, kinematics, feedback, devices)
# and falcon_tests.cmake (the driver against the emulated Falcon)
include("${CMAKE_CURRENT_LIST_DIR}/devices_tests.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/falcon_tests.cmake")
