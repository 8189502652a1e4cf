# orbit_app: the `orbit` command (subcommands and CLI parsing); the executable is main.cpp.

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
  frame_writer.cpp
  sequence_command.cpp
  heap_tuning.cpp
  cli.cpp)
target_include_directories(orbit_app PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_app
  PUBLIC orbit::math orbit::camera orbit::scene orbit::image orbit::gpu nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 orbit_warnings)

add_executable(orbit main.cpp)
target_link_libraries(orbit PRIVATE orbit_app orbit_warnings)
