# orbit_cli: the `orbit` command: argument parsing (CLI11, only here) into the typed options of
# render/, align/ and viewer/, one file a subcommand, JSON output, the progress line, the
# benchmarks' front ends. The executable is main.cpp.
add_library(orbit_cli STATIC
  json_output.cpp
  progress.cpp
  rotation_commands.cpp
  devices_command.cpp
  rotate_benchmark.cpp
  render_overrides.cpp
  output_options.cpp
  render_command.cpp
  view_command.cpp
  sequence_command.cpp
  align_command.cpp
  cli.cpp)
target_include_directories(orbit_cli PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_cli
  PUBLIC orbit::render orbit::viewer nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 orbit_warnings)
orbit_layer(orbit_cli ALLOWED "every room below it and CLI11, but no GLFW or ImGui header (the viewer's)"
            USES base math camera align image scene gpu render viewer
            FORBID_INCLUDES "(GLFW/|imgui)")

add_executable(orbit main.cpp)
target_link_libraries(orbit PRIVATE orbit_cli orbit_warnings)
orbit_link_sanitizer_support(orbit)
