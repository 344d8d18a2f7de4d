# the pilot viewer (GLFW + MuJoCo rendering)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)  # the water's fog is GL state (water_view.cc)
# maps: geo maths, the map sidecar, the map in a model (no GL; the tests link it too)
add_library(glider_viewer_geo STATIC geo_map.cc)
target_link_libraries(glider_viewer_geo PUBLIC glider_sim mujoco::mujoco)
# everything but main, so the tests can link it
add_library(glider_viewer_lib STATIC views.cc png_writer.cc replay.cc marks.cc model_catalog.cc
            plot_vars.cc plot_axis.cc input_script.cc options.cc session.cc keyboard_device.cc
            pilot_input.cc pilot_ui.cc text_fit.cc overlays.cc app_devices.cc map_inset.cc
            mouse_device.cc mission_view.cc mission_plan.cc view_axes.cc water_view.cc
            seabed_view.cc contours.cc current_arrows.cc glider_symbol.cc)
target_link_libraries(glider_viewer_lib PUBLIC glider_sim glider_viewer_geo haptics_core glfw
                      glider_plugin_glue OpenGL::GL)
target_include_directories(glider_viewer_lib PUBLIC "${CMAKE_SOURCE_DIR}")
if(TARGET haptics_devices)
  target_link_libraries(glider_viewer_lib PUBLIC haptics_devices)
  target_compile_definitions(glider_viewer_lib PUBLIC GLIDER_HAVE_DEVICES=1)
endif()
if(TARGET haptics_falcon)
  target_link_libraries(glider_viewer_lib PUBLIC haptics_falcon)
  target_compile_definitions(glider_viewer_lib PUBLIC GLIDER_HAVE_FALCON=1)
endif()
add_executable(glider-viewer main.cc app_setup.cc app_events.cc app_draw.cc app_plan.cc)
target_link_libraries(glider-viewer PRIVATE glider_viewer_lib)
