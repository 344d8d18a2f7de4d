# the Falcon driver against the emulated Falcon, and the libusb transport with no device
if(TARGET haptics_falcon)
  foreach(_test falcon_protocol_test falcon_ftdi_test falcon_firmware_test falcon_emulator_test
          falcon_device_test libusb_transport_test)
    add_executable(${_test} "${CMAKE_CURRENT_LIST_DIR}/${_test}.cc")
    target_link_libraries(${_test} PRIVATE haptics_falcon GTest::gtest_main)
    add_test(NAME ${_test} COMMAND ${_test})
    set_tests_properties(${_test} PROPERTIES TIMEOUT 60)
  endforeach()
endif()
