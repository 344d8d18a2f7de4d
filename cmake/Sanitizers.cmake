# GLIDER_SANITIZE=ON builds everything of ours (libraries, the plugin, apps, viewer, tests) with
# AddressSanitizer (LeakSanitizer included) and UndefinedBehaviorSanitizer, every report fatal.
# MuJoCo itself stays the wheel's uninstrumented libmujoco; see mujoco_without_asan_hooks.h for how
# our instrumented code and that library agree on <mujoco/mjsan.h>. scripts/run-sanitizers.sh
# builds and runs this configuration in build-asan/.
option(GLIDER_SANITIZE "build with -fsanitize=address,undefined (for scripts/run-sanitizers.sh)" OFF)

if(GLIDER_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "GLIDER_SANITIZE needs GCC or Clang")
  endif()
  set(_glider_san_flags
    -fsanitize=address,undefined
    -fno-sanitize-recover=all      # undefined behaviour aborts like an ASan report
    -fno-omit-frame-pointer        # whole stacks in the reports
    -fno-optimize-sibling-calls)
  add_compile_options(${_glider_san_flags}
    -include "${CMAKE_CURRENT_LIST_DIR}/mujoco_without_asan_hooks.h")
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "GLIDER_SANITIZE: ASan + UBSan + LSan (${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION})")
endif()
