# Layering rule of DESIGN.md, enforced by the build: math, camera and scene never include
# Vulkan, GLFW or ImGui. Their targets do not link those libraries, and this check turns an
# include that would still compile (the headers live in /usr/include) into a build error.
#
#   orbit_forbid_gpu_includes(<target>)  scans every source and header of the target's folder
#   each time one of them changes; a forbidden include fails the build naming file and line.
function(orbit_forbid_gpu_includes target)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS
       "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.layering.stamp")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND "${CMAKE_COMMAND}" -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAMP=${stamp}
            -P "${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake"
    DEPENDS ${sources} "${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake"
    COMMENT "Checking that ${target} includes no Vulkan, GLFW or ImGui header"
    VERBATIM)
  add_custom_target(${target}_layering DEPENDS "${stamp}")
  add_dependencies(${target} ${target}_layering)
endfunction()
