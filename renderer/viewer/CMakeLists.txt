# orbit_viewer: `orbit view`: the window (GLFW), input and scripts, the readout (Dear ImGui), the
# choice of quality per frame, and the view loop. The only room that sees GLFW and ImGui.
add_library(orbit_viewer STATIC
  viewer_input.cpp
  view_script.cpp
  readout.cpp
  frame_quality.cpp
  window.cpp
  overlay.cpp
  view_command.cpp
  align_mode.cpp)
add_library(orbit::viewer ALIAS orbit_viewer)
target_include_directories(orbit_viewer PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_viewer PUBLIC orbit::render PRIVATE glfw PkgConfig::IMGUI orbit_warnings)
# Vulkan structs are written {sType} with the rest zero-initialized, the API's idiom.
set_source_files_properties(overlay.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
orbit_layer(orbit_viewer ALLOWED "render and below, GLFW and ImGui, but not CLI11"
            USES base math camera align image scene gpu render
            FORBID_INCLUDES "(CLI/)"
            FORBID_LINKS CLI11::CLI11)
