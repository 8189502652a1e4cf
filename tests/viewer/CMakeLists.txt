# Viewer tests: `orbit view` as a process under a private Xvfb (tests/support/xvfb.hpp), input
# scripted or sent as real X events with xdotool; validation layer on, silent.
orbit_gtest(orbit_viewer_tests viewer viewer_test.cpp)
target_link_libraries(orbit_viewer_tests PRIVATE orbit_golden glm::glm)
target_compile_definitions(orbit_viewer_tests PRIVATE
  ORBIT_EXECUTABLE="$<TARGET_FILE:orbit>"
  ORBIT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(orbit_viewer_tests orbit)
