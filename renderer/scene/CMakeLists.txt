# orbit_scene: meshes (OBJ through tinyobjloader, glTF through tinygltf, built-in generators, textures through
# stb_image) and scene files (JSON through nlohmann-json). Uses base, math and image only: no
# camera, no Vulkan, no GLFW (checked at build).
add_library(orbit_scene STATIC
  mesh.cpp
  builtin_meshes.cpp
  teapot.cpp
  obj_loader.cpp
  obj_screen.cpp
  point_cloud.cpp
  gltf_accessors.cpp
  gltf_loader.cpp
  gltf_parse.cpp
  gltf_resources.cpp
  gltf_materials.cpp
  gltf_meshes.cpp
  gltf_channels.cpp
  gltf_cameras.cpp
  gltf_unapplied.cpp
  gltf_animation.cpp
  texture.cpp
  json_read.cpp
  text_file.cpp
  rotation_json.cpp
  scene_json.cpp
  scene_json_text.cpp
  default_scene.cpp)
add_library(orbit::scene ALIAS orbit_scene)
target_include_directories(orbit_scene PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_scene
  PUBLIC orbit::base orbit::math orbit::image nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::STB meshoptimizer::meshoptimizer orbit_warnings)
if(ORBIT_SANITIZE)
  # The parsers themselves instrumented, from the same Debian packages' headers (see the files).
  target_sources(orbit_scene PRIVATE tinyobj_implementation.cpp tinygltf_implementation.cpp)
  target_include_directories(orbit_scene PRIVATE
    $<TARGET_PROPERTY:tinyobjloader::tinyobjloader,INTERFACE_INCLUDE_DIRECTORIES>
    $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  target_link_libraries(orbit_scene PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
endif()
orbit_layer(orbit_scene ALLOWED "base, math and image: no camera, Vulkan, GLFW, ImGui or CLI11"
            USES base math image
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
