# orbit_align: registration of point sets as steps that callers compose: the nearest-neighbour
# search for correspondences (nanoflann's k-d tree, libnanoflann-dev, header only), their
# filtering, the estimation of a transform from them (point-to-point on math's Horn solver, or
# point-to-plane) and the convergence test; ICP is one such caller, and normals are fitted to bare
# points for point-to-plane. No Vulkan, no GLFW, no CLI (checked at build): the posing of each
# iteration comes in as a function, so that render/ can hand it the GPU's compute pass.
add_library(orbit_align STATIC
  correspondences.cpp correspondence_filter.cpp estimation.cpp point_to_point.cpp point_to_plane.cpp
  icp.cpp nearest.cpp normals.cpp)
add_library(orbit::align ALIAS orbit_align)
target_include_directories(orbit_align PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_align PUBLIC orbit::math PRIVATE nanoflann::nanoflann Threads::Threads orbit_warnings)
orbit_layer(orbit_align ALLOWED "math and nanoflann: no Vulkan, GLFW, ImGui or CLI11"
            USES base math
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
