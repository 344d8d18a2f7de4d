# independent reference integration of the Zhang 2013 glider equations (test oracle)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(glider_reference STATIC
  zhang_reference.cc
  high_incidence.cc
  steady_glide.cc)
# users include "reference/zhang_reference.h" relative to the project root
get_filename_component(GLIDER_REFERENCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
target_include_directories(glider_reference PUBLIC "${GLIDER_REFERENCE_ROOT}")
target_compile_features(glider_reference PUBLIC cxx_std_17)
target_link_libraries(glider_reference PUBLIC Eigen3::Eigen)
