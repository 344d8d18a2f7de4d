# haptics_falcon: our Novint Falcon driver on libusb-1.0 (USB transport, FTDI layer, frame codec,
# firmware loader, the FalconDevice input device) and the emulated Falcon the tests drive it with
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(Threads REQUIRED)

set(_falcon_dir "${CMAKE_CURRENT_LIST_DIR}")
add_library(haptics_falcon STATIC
  "${_falcon_dir}/usb_transport.h"
  "${_falcon_dir}/libusb_transport.h" "${_falcon_dir}/libusb_transport.cc"
  "${_falcon_dir}/ftdi.h" "${_falcon_dir}/ftdi.cc"
  "${_falcon_dir}/falcon_protocol.h" "${_falcon_dir}/falcon_protocol.cc"
  "${_falcon_dir}/falcon_firmware.h" "${_falcon_dir}/falcon_firmware.cc"
  "${_falcon_dir}/falcon_device.h" "${_falcon_dir}/falcon_device.cc"
  "${_falcon_dir}/falcon_emulator.h" "${_falcon_dir}/falcon_emulator.cc")
target_include_directories(haptics_falcon PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(haptics_falcon PUBLIC haptics_core PkgConfig::LIBUSB Threads::Threads)
