# the device-independent haptics core (axis mapping, Falcon kinematics, force feedback) and the
# gamepad and SpaceMouse devices; the Falcon driver is in falcon.cmake
set(_haptics_dir "${CMAKE_CURRENT_LIST_DIR}")

# haptics_core: plain C++ and Eigen, no device libraries
add_library(haptics_core STATIC
    "${_haptics_dir}/input_device.h"
    "${_haptics_dir}/falcon_kinematics.h" "${_haptics_dir}/falcon_kinematics.cc"
    "${_haptics_dir}/axis_mapping.h" "${_haptics_dir}/axis_mapping.cc"
    "${_haptics_dir}/force_feedback.h" "${_haptics_dir}/force_feedback.cc")
target_include_directories(haptics_core PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(haptics_core PUBLIC Eigen3::Eigen)

# haptics_devices: the gamepad (GLFW joystick API) and the SpaceMouse (libspnav + spacenavd)
find_package(glfw3 3.3 QUIET)
find_path(SPNAV_INCLUDE_DIR spnav.h)
find_library(SPNAV_LIBRARY spnav)
if(NOT GLIDER_BUILD_HAPTICS)
  # the viewer still gets the core (keyboard and mouse); the device drivers are off
elseif(glfw3_FOUND AND SPNAV_INCLUDE_DIR AND SPNAV_LIBRARY)
  add_library(haptics_devices STATIC
      "${_haptics_dir}/gamepad_device.h" "${_haptics_dir}/gamepad_device.cc"
      "${_haptics_dir}/spacemouse_device.h" "${_haptics_dir}/spacemouse_device.cc")
  target_include_directories(haptics_devices PUBLIC "${CMAKE_SOURCE_DIR}")
  target_include_directories(haptics_devices PRIVATE "${SPNAV_INCLUDE_DIR}")
  target_link_libraries(haptics_devices PUBLIC haptics_core glfw PRIVATE "${SPNAV_LIBRARY}")
else()
  message(WARNING "haptics_devices not built: needs GLFW >= 3.3 (found: ${glfw3_FOUND}) and "
                  "libspnav (spnav.h: ${SPNAV_INCLUDE_DIR}, library: ${SPNAV_LIBRARY}); on Debian "
                  "apt-get install libglfw3-dev libspnav-dev")
endif()
