# orbit_scene: meshes (OBJ through tinyobjloader, built-in generators) and, later, scene files.
# math only: no Vulkan, no GLFW (checked at build).
add_library(orbit_scene STATIC
  mesh.cpp
  builtin_meshes.cpp
  obj_loader.cpp)
add_library(orbit::scene ALIAS orbit_scene)
target_include_directories(orbit_scene PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_scene PUBLIC orbit::math PRIVATE tinyobjloader::tinyobjloader orbit_warnings)
orbit_forbid_gpu_includes(orbit_scene)
