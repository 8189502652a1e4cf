# orbit_align: registration of point sets, ICP point-to-point and point-to-plane (and normals
# fitted to bare points for it), on math's Horn solver and nanoflann's k-d tree
# (libnanoflann-dev, header only). No Vulkan, no GLFW, no CLI (checked at build): the posing of
# each iteration comes in as a function, so that render/ can hand it the GPU's compute pass.
add_library(orbit_align STATIC icp.cpp nearest.cpp normals.cpp)
add_library(orbit::align ALIAS orbit_align)
target_include_directories(orbit_align PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_align PUBLIC orbit::math PRIVATE nanoflann::nanoflann Threads::Threads orbit_warnings)
orbit_layer(orbit_align ALLOWED "math and nanoflann: no Vulkan, GLFW, ImGui or CLI11"
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
