# Tests of the glider models in models/ (glider_test is defined in ../CMakeLists.txt and builds
# ${name}.cc from this folder)
glider_test(gliders_test glider_check)
glider_test(seawing_test glider_check)
glider_test(slocum_calibrated_test glider_check)
glider_test(turning_test glider_check)
glider_test(envelope_test glider_check)
