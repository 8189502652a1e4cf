# orbit_camera: camera geometry (orbit poses, view and projection), Shoemake's arcball, the
# orbit/turntable controller with bookmarks, fly-through paths and pose export (COLMAP, NeRF).
# math only: no Vulkan, no GLFW (checked at build).
add_library(orbit_camera STATIC
  camera_geometry.cpp
  node_pose.cpp
  arcball.cpp
  orbit_controller.cpp
  flythrough_path.cpp
  pose_export.cpp
  view_sampling.cpp)
add_library(orbit::camera ALIAS orbit_camera)
# Installed (cmake/install.cmake): its headers under include/orbit/camera/, so that "camera/..." includes
# work the same in the build tree and for a project that uses find_package(Orbit).
target_include_directories(orbit_camera PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/renderer>"
                                           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbit>")
target_link_libraries(orbit_camera PUBLIC orbit::math PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:orbit_warnings>)
orbit_layer(orbit_camera ALLOWED "no Vulkan, GLFW, ImGui or CLI11"
            USES base math
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
