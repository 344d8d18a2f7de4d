# the device-independent haptics core (axis mapping, Falcon kinematics, force feedback) and the
# gamepad and SpaceMouse devices; the Falcon driver is in falcon.cmake
set(_haptics_dir "${CMAKE_CURRENT_LIST_DIR}")

# haptics_core: plain C++ and Eigen, no device libraries
set(_haptics_core_sources "${_haptics_dir}/input_device.h" "${_haptics_dir}/falcon_kinematics.h"
    "${_haptics_dir}/falcon_kinematics.cc")
foreach(_part axis_mapping force_feedback)
  if(EXISTS "${_haptics_dir}/${_part}.cc")
    list(APPEND _haptics_core_sources "${_haptics_dir}/${_part}.h" "${_haptics_dir}/${_part}.cc")
  endif()
endforeach()
add_library(haptics_core STATIC ${_haptics_core_sources})
target_include_directories(haptics_core PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(haptics_core PUBLIC Eigen3::Eigen)
