orbit_gtest(orbit_unit_tests unit
  course_notes_matrices_test.cpp
  course_notes_quaternions_test.cpp
  quaternion_test.cpp
  axis_angle_test.cpp
  frame_test.cpp
  matrix_test.cpp
  euler_test.cpp
  interpolation_test.cpp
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
  frame_quality_test.cpp
  quality_test.cpp
  compare_test.cpp
  frame_setup_test.cpp
  sequence_plan_test.cpp
  viewer_input_test.cpp)
target_link_libraries(orbit_unit_tests PRIVATE orbit_math orbit_camera orbit_scene orbit_image orbit_render orbit_viewer orbit_cli
                                               orbit_golden)
# Real meshes, when ../shared is beside the checkout; the tests that need them skip otherwise.
target_compile_definitions(orbit_unit_tests PRIVATE ORBIT_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
target_compile_definitions(orbit_unit_tests PRIVATE ORBIT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
