# tests of the pilot viewer's parts that need no window (maps: viewer/geo_map)
glider_test(geo_map_test glider_viewer_geo)
