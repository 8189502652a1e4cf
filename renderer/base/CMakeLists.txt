# orbit_base: what every layer may use (docs/design.md): the error types, the one output writer,
# the inputs it must never overwrite, and stopping on signals. The standard library and POSIX
# only: no other folder of ours, no third-party header (checked at build).
add_library(orbit_base STATIC
  input_files.cpp
  user_file.cpp
  number_text.cpp
  interrupt.cpp
  output_file.cpp)
add_library(orbit::base ALIAS orbit_base)
# Installed (cmake/install.cmake): its headers under include/orbit/base/, so that "base/..." includes
# work the same in the build tree and for a project that uses find_package(Orbit).
target_include_directories(orbit_base PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/renderer>"
                                           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbit>")
target_link_libraries(orbit_base PRIVATE $<BUILD_INTERFACE:orbit_warnings>)
orbit_layer(orbit_base ALLOWED "the standard library and POSIX only"
            USES
            FORBID_INCLUDES
  "(vulkan/|GLFW/|imgui|glm/|nlohmann/|CLI/|png\\.h|stb|tiny_obj)"
            FORBID_LINKS orbit_math orbit_scene orbit_image orbit_gpu Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
