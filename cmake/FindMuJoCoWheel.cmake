# Locates MuJoCo from its PyPI wheel inside the project venv (the wheel ships no CMake config).
# Sets MUJOCO_INCLUDE_DIR, MUJOCO_LIBRARY, MUJOCO_PACKAGE_DIR and the imported target mujoco::mujoco.
# the project venv's python, or the one a wheel build runs in (scikit-build-core sets SKBUILD
# and Python_EXECUTABLE, with mujoco-core among the build requirements)
if(DEFINED SKBUILD AND DEFINED Python_EXECUTABLE)
  set(_glider_python_default "${Python_EXECUTABLE}")
else()
  set(_glider_python_default "${CMAKE_SOURCE_DIR}/.venv/bin/python")
endif()
set(GLIDER_PYTHON "${_glider_python_default}" CACHE FILEPATH "python with the pinned mujoco wheel")
execute_process(
  COMMAND "${GLIDER_PYTHON}" -c "import mujoco, os; print(os.path.dirname(mujoco.__file__)); print(mujoco.__version__)"
  OUTPUT_VARIABLE _mj_out RESULT_VARIABLE _mj_rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _mj_rc EQUAL 0)
  message(FATAL_ERROR "cannot import mujoco with ${GLIDER_PYTHON}: run scripts/setup.sh first")
endif()
string(REPLACE "\n" ";" _mj_lines "${_mj_out}")
list(GET _mj_lines 0 MUJOCO_PACKAGE_DIR)
list(GET _mj_lines 1 MUJOCO_VERSION)
if(NOT MUJOCO_VERSION STREQUAL GLIDER_MUJOCO_VERSION)
  message(FATAL_ERROR "${GLIDER_PYTHON} has mujoco ${MUJOCO_VERSION}, but this build is for "
          "MuJoCo ${GLIDER_MUJOCO_VERSION}: install mujoco==${GLIDER_MUJOCO_VERSION} there, or "
          "configure with -DGLIDER_MUJOCO_VERSION=${MUJOCO_VERSION} (README: supported versions)")
endif()
set(MUJOCO_INCLUDE_DIR "${MUJOCO_PACKAGE_DIR}/include")
set(MUJOCO_LIBRARY "${MUJOCO_PACKAGE_DIR}/libmujoco.so.${MUJOCO_VERSION}")
if(NOT EXISTS "${MUJOCO_LIBRARY}")
  message(FATAL_ERROR "MuJoCo library not found at ${MUJOCO_LIBRARY}")
endif()
add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
  IMPORTED_NO_SONAME FALSE
  INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
message(STATUS "MuJoCo ${MUJOCO_VERSION} from ${MUJOCO_PACKAGE_DIR}")
