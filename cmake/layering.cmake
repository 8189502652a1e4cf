# Layering rules of DESIGN.md, enforced by the build: a target does not link what it must not
# use, and this check turns an include that would still compile (the headers live in
# /usr/include, and every folder of ours shares one include root) into a build error.
#
#   orbit_forbid_includes(<target> <regex> <what is allowed>)  scans every source and header of
#   the target's folder each time one of them changes; an #include whose path matches <regex>
#   fails the build naming file and line.
#   orbit_forbid_gpu_includes(<target>)  the rule of math, camera, scene and image: no Vulkan,
#   GLFW or ImGui.
function(orbit_forbid_includes target regex allowed)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS
       "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.layering.stamp")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND "${CMAKE_COMMAND}" -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAMP=${stamp} "-DREGEX=${regex}"
            "-DALLOWED=${allowed}" -P "${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake"
    DEPENDS ${sources} "${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake"
    COMMENT "Checking the includes of ${target}: ${allowed}"
    VERBATIM)
  add_custom_target(${target}_layering DEPENDS "${stamp}")
  add_dependencies(${target} ${target}_layering)
endfunction()

function(orbit_forbid_gpu_includes target)
  orbit_forbid_includes(${target} "(vulkan/|GLFW/|imgui)" "no Vulkan, GLFW or ImGui header")
endfunction()
