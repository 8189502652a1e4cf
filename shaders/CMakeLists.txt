# GLSL -> SPIR-V at build time, as C arrays in headers under the build tree (glslangValidator
# --vn), so the binary carries its shaders and nothing depends on the working directory.
set(ORBIT_SHADER_DIR "${CMAKE_CURRENT_BINARY_DIR}/include" CACHE INTERNAL "generated shader headers")
set(shader_headers "")
foreach(name IN ITEMS rotate rotate_baseline)
  set(source "${CMAKE_CURRENT_SOURCE_DIR}/${name}.comp")
  set(header "${ORBIT_SHADER_DIR}/shaders/${name}_comp.h")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${ORBIT_SHADER_DIR}/shaders"
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --quiet
            --vn "orbit_${name}_comp" -o "${header}" "${source}"
    DEPENDS "${source}" "${CMAKE_CURRENT_SOURCE_DIR}/rotate_common.glsl"
    COMMENT "Compiling ${name}.comp to SPIR-V"
    VERBATIM)
  list(APPEND shader_headers "${header}")
endforeach()
add_custom_target(orbit_shaders DEPENDS ${shader_headers})
