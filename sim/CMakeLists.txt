# the simulation library the runner, the viewer and the Python package share
add_library(glider_sim STATIC plugin_library.cc glider_model.cc pitch_controller.cc
  schedule.cc current_ramp.cc flight.cc flight_flags.cc mujoco_guard.cc output_file.cc
  run_log.cc run.cc added_mass_margin.cc lateral_kick.cc)
target_link_libraries(glider_sim PUBLIC glider_physics mujoco::mujoco)
target_compile_definitions(glider_sim PRIVATE
  GLIDER_PLUGIN_LIBRARY="$<TARGET_FILE:glider_plugin>")
add_dependencies(glider_sim glider_plugin)

# the model builder's checks (glider-check and its test); they fly against reference/'s oracles
add_library(glider_check STATIC model_params.cc model_check.cc check_table.cc)
target_link_libraries(glider_check PUBLIC glider_sim glider_reference)

# the C interface the Python package loads with ctypes
add_library(glidersim_c SHARED c_api.cc)
target_link_libraries(glidersim_c PRIVATE glider_sim)
target_link_options(glidersim_c PRIVATE "-Wl,--no-undefined")
