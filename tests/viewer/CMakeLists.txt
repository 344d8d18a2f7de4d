# tests of the pilot viewer's parts that need no window (maps: viewer/geo_map)
glider_test(geo_map_test glider_viewer_geo)
# the command line, input scripts, model catalog, keyboard and pilot input (no window needed)
glider_test(viewer_input_test glider_viewer_lib)
# the screenshot writer: PNG bytes, device nodes and symlinks kept, failed writes leave no trace
glider_test(png_writer_test glider_viewer_lib)
# a mission in the viewer: options, origins, the session flying it, manual takeover (no window)
glider_test(viewer_mission_test glider_viewer_lib)
glider_test(mission_plan_test glider_viewer_lib)
# the pilot's fixes: plot axes and labels, figures that fit, key steps per glider, round-off,
# device names (no window needed)
glider_test(viewer_pilot_test glider_viewer_lib)
# the ocean on screen: ticks, contours, the water's colour, the orthographic mapping (no window)
glider_test(ocean_view_test glider_viewer_lib)
