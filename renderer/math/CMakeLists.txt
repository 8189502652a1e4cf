# orbit_math: rotations in double precision. GLM only: no Vulkan, no GLFW (checked at build).
add_library(orbit_math STATIC
  types.cpp
  quaternion.cpp
  axis_angle.cpp
  matrix.cpp
  euler.cpp
  frame.cpp
  interpolation.cpp
  vertex_transform.cpp)
add_library(orbit::math ALIAS orbit_math)
target_include_directories(orbit_math PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_math PUBLIC glm::glm PRIVATE orbit_warnings Threads::Threads)
# The float posing loop is meant to vectorize: -O3 for that file whatever the build type.
set_source_files_properties(vertex_transform.cpp PROPERTIES COMPILE_OPTIONS "-O3")
# GLM leaves its types uninitialized unless told otherwise; a default Quat is the identity.
target_compile_definitions(orbit_math PUBLIC GLM_FORCE_CTOR_INIT)
orbit_forbid_gpu_includes(orbit_math)
