# orbit_math: rotations in double precision. GLM only: no Vulkan, no GLFW (checked at build).
add_library(orbit_math STATIC
  types.cpp
  quaternion.cpp
  axis_angle.cpp
  matrix.cpp
  euler.cpp
  frame.cpp
  interpolation.cpp
  keyframes.cpp
  symmetric_eigen.cpp
  scatter.cpp
  horn.cpp
  vertex_transform.cpp)
add_library(orbit::math ALIAS orbit_math)
# Installed (cmake/install.cmake): its headers under include/orbit/math/, so that "math/..." includes
# work the same in the build tree and for a project that uses find_package(Orbit).
target_include_directories(orbit_math PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/renderer>"
                                           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbit>")
target_link_libraries(orbit_math PUBLIC glm::glm orbit::base PRIVATE $<BUILD_INTERFACE:orbit_warnings> Threads::Threads)
# The float posing loop is meant to vectorize: -O3 for that file whatever the build type.
set_source_files_properties(vertex_transform.cpp PROPERTIES COMPILE_OPTIONS "-O3")
# No GLM_FORCE_CTOR_INIT: it makes GLM's copies user-provided, so vertex structs stop being
# trivially copyable and matrix copies in hot loops go through the stack (measured 2.8x slower
# compositions). Every value here is initialized explicitly instead.
orbit_layer(orbit_math ALLOWED "no Vulkan, GLFW, ImGui or CLI11"
            USES base
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
