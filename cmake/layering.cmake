# Layering rules of docs/design.md, enforced by the build, one call per target:
#
#   orbit_layer(<target> ALLOWED <what it may use, in words>
#               [USES [<folder of ours>...]]
#               [FORBID_INCLUDES <regex of #include paths>]
#               [FORBID_LINKS <library target>...])
#
# USES names the folders of ours (ORBIT_FOLDERS) that the target may include besides its own
# folder (the folder of the CMakeLists.txt that calls orbit_layer; USES alone: its own only);
# every other folder of ORBIT_FOLDERS is forbidden to it. FORBID_INCLUDES adds other paths (the
# third-party headers it may not see). Both are checked over every source and header of the
# target's folder each time one of them changes: an #include whose path matches, ignoring case,
# fails the build naming file and line (the headers live in /usr/include and our folders share
# one include root, so such an include would otherwise compile). An include of the target's own
# or used folders written as ours are ("folder/...", in their case) is never refused, so that
# cli/ is ours where CLI11's CLI/ is not.
# FORBID_LINKS is checked at the end of configuring, when every target's links are known: the
# target may not link any of those libraries, directly or through what it links (private links
# of static libraries included: linked is linked). tests/layering proves that the checks fail
# when broken.
#
# Every folder of ours that an #include can name, lowest first: the rooms of renderer/ and the
# generated SPIR-V headers (shaders/).
set(ORBIT_FOLDERS base math camera align image scene gpu render viewer cli shaders)
# The third-party rules for the libraries under renderer/ (named once here, so that every
# CMakeLists.txt states its room by name):
set(ORBIT_NO_WINDOW_OR_CLI_INCLUDES "(GLFW/|imgui|CLI/)")
set(ORBIT_NO_GPU_INCLUDES "(vulkan/|GLFW/|imgui|CLI/)")
set(ORBIT_WINDOW_LIBRARIES glfw PkgConfig::IMGUI)
set(ORBIT_LAYERING_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/check_layering.cmake")

function(orbit_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "ALLOWED;FORBID_INCLUDES" "USES;FORBID_LINKS")
  if(NOT arg_ALLOWED OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "orbit_layer(${target}): ALLOWED <words> is required; unknown: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(forbidden ${arg_FORBID_INCLUDES})  # alternatives of one regex
  set(ours "")
  if(DEFINED arg_USES OR "USES" IN_LIST arg_KEYWORDS_MISSING_VALUES)
    orbit_layer_folders("${target}" "${arg_USES}" ours others)
    if(others)
      list(JOIN others "|" others)
      list(APPEND forbidden "(${others})/")
    endif()
  endif()
  if(forbidden)
    list(JOIN forbidden "|" forbidden)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS
         "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.layering.stamp")
    list(JOIN ours "|" ours)
    add_custom_command(
      OUTPUT "${stamp}"
      COMMAND "${CMAKE_COMMAND}" -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAMP=${stamp}
              "-DREGEX=${forbidden}" "-DOURS=${ours}" "-DALLOWED=${arg_ALLOWED}"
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

# The folders of ORBIT_FOLDERS that `target` may include (its own, the calling CMakeLists.txt's,
# and `uses`) in `ours_out`, and the rest in `others_out`.
function(orbit_layer_folders target uses ours_out others_out)
  get_filename_component(own "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  foreach(folder IN LISTS own uses)
    if(NOT folder IN_LIST ORBIT_FOLDERS)
      message(FATAL_ERROR "orbit_layer(${target}): '${folder}' is not a folder of ORBIT_FOLDERS (${ORBIT_FOLDERS})")
    endif()
  endforeach()
  set(ours ${own} ${uses})
  set(others ${ORBIT_FOLDERS})
  list(REMOVE_ITEM others ${ours})
  set(${ours_out} "${ours}" PARENT_SCOPE)
  set(${others_out} "${others}" PARENT_SCOPE)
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
