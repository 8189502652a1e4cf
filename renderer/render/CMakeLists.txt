# orbit_render: the headless frame pipeline that every front end shares: load a scene and its
# meshes, prepare the GPU side (and the memory policy), frame the camera, make the frame
# renderer, render a picture or a sequence (output folder, resume, frame loop), write frames and
# poses. It takes typed options: the command line's flags are parsed in cli/ (the rotation SPEC,
# a notation every front end shares, is read here). No window, no ImGui, no CLI11.
add_library(orbit_render STATIC
  rotation_spec.cpp
  gltf_camera.cpp
  align_posing.cpp
  scene_posing.cpp
  scene_loading.cpp
  frame_setup.cpp
  resident_memory.cpp
  scene_setup.cpp
  sequence_plan.cpp
  pose_files.cpp
  surface_outputs.cpp
  frame_files.cpp
  frame_renderer.cpp
  still_render.cpp
  output_folder.cpp
  sequence_runner.cpp
  frame_writer.cpp
  heap_tuning.cpp)
add_library(orbit::render ALIAS orbit_render)
target_include_directories(orbit_render PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_render
  PUBLIC orbit::base orbit::math orbit::camera orbit::align orbit::scene orbit::image orbit::gpu
  PRIVATE nlohmann_json::nlohmann_json orbit_warnings)
orbit_layer(orbit_render ALLOWED "every library below it, but no window system, ImGui or CLI11"
            USES base math camera align image scene gpu
            FORBID_INCLUDES "${ORBIT_NO_WINDOW_OR_CLI_INCLUDES}"
            FORBID_LINKS ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
