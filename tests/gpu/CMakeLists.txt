# GPU tests: lavapipe (or any Vulkan 1.2 device), validation layer on, silent.
orbit_gtest(orbit_gpu_tests gpu rotate_test.cpp staging_test.cpp validation_test.cpp)
target_link_libraries(orbit_gpu_tests PRIVATE orbit_gpu)
target_compile_options(orbit_gpu_tests PRIVATE -Wno-missing-field-initializers)

orbit_gtest(orbit_gpu_cli_tests gpu gpu_cli_test.cpp)
target_link_libraries(orbit_gpu_cli_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(orbit_gpu_cli_tests PRIVATE ORBIT_EXECUTABLE="$<TARGET_FILE:orbit>")
add_dependencies(orbit_gpu_cli_tests orbit)
