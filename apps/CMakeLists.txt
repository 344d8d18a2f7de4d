add_executable(glider-run glider_run.cc)
target_link_libraries(glider-run PRIVATE glider_sim)
add_executable(glider-check glider_check.cc)
target_link_libraries(glider-check PRIVATE glider_check)
