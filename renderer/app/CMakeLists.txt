# orbit_app: the `orbit` command (subcommands and CLI parsing); the executable is main.cpp.
# GLFW and Dear ImGui (the viewer's window and readout) are linked here and nowhere else.

add_library(orbit_app STATIC
  rotation_spec.cpp
  json_output.cpp
  rotation_commands.cpp
  devices_command.cpp
  rotate_benchmark.cpp
  scene_loading.cpp
  frame_setup.cpp
  scene_setup.cpp
  render_command.cpp
  sequence_plan.cpp
  pose_files.cpp
  progress.cpp
  resident_memory.cpp
  frame_writer.cpp
  sequence_command.cpp
  viewer_input.cpp
  view_script.cpp
  readout.cpp
  window.cpp
  overlay.cpp
  frame_quality.cpp
  view_command.cpp
  heap_tuning.cpp
  cli.cpp)
target_include_directories(orbit_app PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_app
  PUBLIC orbit::math orbit::camera orbit::scene orbit::image orbit::gpu nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 glfw PkgConfig::IMGUI orbit_warnings)

add_executable(orbit main.cpp)
target_link_libraries(orbit PRIVATE orbit_app orbit_warnings)
orbit_link_sanitizer_support(orbit)
# Vulkan structs are written {sType} with the rest zero-initialized, the API's idiom.
set_source_files_properties(overlay.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
