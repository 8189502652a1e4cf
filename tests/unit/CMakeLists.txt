orbit_gtest(orbit_unit_tests unit
  course_notes_matrices_test.cpp
  course_notes_quaternions_test.cpp
  quaternion_test.cpp
  axis_angle_test.cpp
  frame_test.cpp
  matrix_test.cpp
  euler_test.cpp
  interpolation_test.cpp
  keyframes_test.cpp
  gltf_loader_test.cpp
  gltf_animation_test.cpp
  rotation_spec_test.cpp
  vertex_transform_test.cpp
  mesh_test.cpp
  texture_test.cpp
  scene_json_test.cpp
  camera_test.cpp
  arcball_test.cpp
  orbit_controller_test.cpp
  flythrough_path_test.cpp
  pose_export_test.cpp
  png_test.cpp
  output_file_test.cpp
  error_test.cpp
  quality_test.cpp
  compare_test.cpp
  frame_setup_test.cpp
  sequence_plan_test.cpp
  view_sampling_test.cpp
  surface_outputs_test.cpp
  registration_test.cpp)
target_link_libraries(orbit_unit_tests PRIVATE orbit_math orbit_camera orbit_align orbit_scene orbit_image orbit_render orbit_golden
                      PkgConfig::STB)  # an independent PNG decoder for the 16-bit maps
# The libraries' tests link the libraries, not the window system or the command line.
orbit_layer(orbit_unit_tests ALLOWED "the libraries up to render" FORBID_LINKS ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)

# The viewer's and the command line's pieces (no window, no process): their own binary, so
# that only it links GLFW, ImGui and CLI11.
orbit_gtest(orbit_front_unit_tests unit
  frame_quality_test.cpp
  viewer_input_test.cpp
  cli_pieces_test.cpp
  cli_options_test.cpp)
target_link_libraries(orbit_front_unit_tests PRIVATE orbit_viewer orbit_cli)
# Real meshes, when ../shared is beside the checkout; the tests that need them skip otherwise.
target_compile_definitions(orbit_unit_tests PRIVATE ORBIT_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
target_compile_definitions(orbit_unit_tests PRIVATE ORBIT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
