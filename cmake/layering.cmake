# Layering rules of docs/design.md, enforced by the build, one call per target:
#
#   orbit_layer(<target> ALLOWED <what it may use, in words>
#               [FORBID_INCLUDES <regex of #include paths>]
#               [FORBID_LINKS <library target>...])
#
# FORBID_INCLUDES scans every source and header of the target's folder each time one of them
# changes; an #include whose path matches fails the build naming file and line (the headers
# live in /usr/include and our folders share one include root, so such an include would
# otherwise compile). FORBID_LINKS is checked at the end of configuring, when every target's
# links are known: the target may not link any of those libraries, directly or through what it
# links (private links of static libraries included: linked is linked). tests/layering proves
# that both checks fail when broken.
#
# The rules themselves, for the libraries under renderer/ (named once here, so that every
# CMakeLists.txt states its room by name):
set(ORBIT_NO_WINDOW_OR_CLI_INCLUDES "(GLFW/|imgui|CLI/)")
set(ORBIT_NO_GPU_INCLUDES "(vulkan/|GLFW/|imgui|CLI/)")
set(ORBIT_WINDOW_LIBRARIES glfw PkgConfig::IMGUI)
set(ORBIT_LAYERING_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/check_layering.cmake")

function(orbit_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "ALLOWED;FORBID_INCLUDES" "FORBID_LINKS")
  if(NOT arg_ALLOWED OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "orbit_layer(${target}): ALLOWED <words> is required; unknown: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(arg_FORBID_INCLUDES)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS
         "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.layering.stamp")
    add_custom_command(
      OUTPUT "${stamp}"
      COMMAND "${CMAKE_COMMAND}" -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAMP=${stamp}
              "-DREGEX=${arg_FORBID_INCLUDES}" "-DALLOWED=${arg_ALLOWED}"
              -P "${ORBIT_LAYERING_SCRIPT}"
      DEPENDS ${sources} "${ORBIT_LAYERING_SCRIPT}"
      COMMENT "Checking the includes of ${target}: ${arg_ALLOWED}"
      VERBATIM)
    add_custom_target(${target}_layering DEPENDS "${stamp}")
    add_dependencies(${target} ${target}_layering)
  endif()
  if(arg_FORBID_LINKS)
    # Deferred calls see variables as they are when they run, so the values are written into
    # the call here.
    cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${CMAKE_SOURCE_DIR}]] CALL orbit_check_links \
                   [[${target}]] [[${arg_ALLOWED}]] ${arg_FORBID_LINKS})")
  endif()
endfunction()

# Everything `target` links, transitively through targets: their link and interface links.
function(orbit_linked_closure target out)
  set(seen "")
  set(queue "${target}")
  while(queue)
    list(POP_FRONT queue current)
    foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      if(NOT TARGET "${current}")
        continue()
      endif()
      get_target_property(aliased "${current}" ALIASED_TARGET)
      if(aliased)
        set(current "${aliased}")
      endif()
      get_target_property(links "${current}" ${property})
      if(NOT links)
        continue()
      endif()
      foreach(link IN LISTS links)
        # Linked is linked: the libraries inside LINK_ONLY and BUILD_INTERFACE count.
        foreach(unwrap RANGE 1)  # $<LINK_ONLY:$<BUILD_INTERFACE:x>> is two deep
          string(REGEX REPLACE "^\\$<(LINK_ONLY|BUILD_INTERFACE):(.*)>$" "\\2" link "${link}")
        endforeach()
        if(TARGET "${link}")
          get_target_property(real "${link}" ALIASED_TARGET)
          if(real)
            set(link "${real}")  # orbit::math is orbit_math
          endif()
        endif()
        if(link MATCHES "^\\$<" OR link IN_LIST seen)
          continue()
        endif()
        list(APPEND seen "${link}")
        list(APPEND queue "${link}")
      endforeach()
    endforeach()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()

function(orbit_check_links target allowed)
  orbit_linked_closure("${target}" linked)
  set(bad "")
  foreach(forbidden IN LISTS ARGN)
    if(TARGET "${forbidden}")
      get_target_property(real "${forbidden}" ALIASED_TARGET)
      if(real)
        set(forbidden "${real}")
      endif()
    endif()
    if(forbidden IN_LIST linked)
      list(APPEND bad "${forbidden}")
    endif()
  endforeach()
  if(bad)
    message(FATAL_ERROR "layering: ${target} may use ${allowed}; it links ${bad}")
  endif()
endfunction()
