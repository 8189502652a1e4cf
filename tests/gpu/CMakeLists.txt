# GPU tests: lavapipe (or any Vulkan 1.2 device), validation layer on, silent.
orbit_gtest(orbit_gpu_tests gpu rotate_test.cpp staging_test.cpp validation_test.cpp render_test.cpp
            memory_file_test.cpp)
target_link_libraries(orbit_gpu_tests PRIVATE orbit_gpu orbit_render orbit_golden)
orbit_layer(orbit_gpu_tests ALLOWED "the libraries up to render" FORBID_LINKS ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
# Golden images and example scenes from the source tree; failed image comparisons write their
# actual, expected and diff PNGs under the build tree; real meshes when ../shared is there.
target_compile_definitions(orbit_gpu_tests PRIVATE
  ORBIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ORBIT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  ORBIT_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
target_compile_options(orbit_gpu_tests PRIVATE -Wno-missing-field-initializers)

orbit_gtest(orbit_gpu_cli_tests gpu gpu_cli_test.cpp render_cli_test.cpp sequence_cli_test.cpp surface_cli_test.cpp
            gltf_cli_test.cpp align_cli_test.cpp
            bad_input_test.cpp)
target_link_libraries(orbit_gpu_cli_tests PRIVATE nlohmann_json::nlohmann_json orbit_image)
target_compile_definitions(orbit_gpu_cli_tests PRIVATE ORBIT_EXECUTABLE="$<TARGET_FILE:orbit>"
                           ORBIT_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
add_dependencies(orbit_gpu_cli_tests orbit)
if(ORBIT_SANITIZE)
  # A share of the bad-input table under the sanitizers (bad_input_test.cpp says which).
  target_compile_definitions(orbit_gpu_cli_tests PRIVATE ORBIT_BAD_INPUT_SUBSET)
endif()

# Alone: lavapipe takes a few MiB more once, when it first has two frames in flight, and on a
# loaded machine that moment can come after frame 100 (soak_test.cpp).
orbit_gtest(orbit_soak_tests gpu SERIAL soak_test.cpp)
target_compile_definitions(orbit_soak_tests PRIVATE ORBIT_EXECUTABLE="$<TARGET_FILE:orbit>")
add_dependencies(orbit_soak_tests orbit)
