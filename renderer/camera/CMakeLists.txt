# orbit_camera: camera geometry (orbit poses, view and projection), later the arcball,
# turntable controller, fly-through paths and pose export. math only: no Vulkan, no GLFW.
add_library(orbit_camera STATIC
  camera_geometry.cpp)
add_library(orbit::camera ALIAS orbit_camera)
target_include_directories(orbit_camera PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_camera PUBLIC orbit::math PRIVATE orbit_warnings)
orbit_forbid_gpu_includes(orbit_camera)
