# GPU tests: lavapipe (or any Vulkan 1.2 device), validation layer on, silent.
orbit_gtest(orbit_gpu_tests gpu rotate_test.cpp)
target_link_libraries(orbit_gpu_tests PRIVATE orbit_gpu)
