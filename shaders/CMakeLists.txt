# GLSL -> SPIR-V at build time, as C arrays in headers under the build tree (glslangValidator
# --vn), so the binary carries its shaders and nothing depends on the working directory.
set(ORBIT_SHADER_DIR "${CMAKE_CURRENT_BINARY_DIR}/include" CACHE INTERNAL "generated shader headers")
set(shader_headers "")
# Each source NAME.STAGE becomes shaders/NAME_STAGE.h holding the array orbit_NAME_STAGE.
foreach(source_name IN ITEMS rotate.comp rotate_baseline.comp mesh.vert mesh_colored.vert mesh.frag surface.frag surface_view.frag edge_filter.comp)
  string(REPLACE "." "_" symbol "${source_name}")
  set(source "${CMAKE_CURRENT_SOURCE_DIR}/${source_name}")
  set(header "${ORBIT_SHADER_DIR}/shaders/${symbol}.h")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${ORBIT_SHADER_DIR}/shaders"
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --quiet
            --vn "orbit_${symbol}" -o "${header}" "${source}"
    DEPENDS "${source}" "${CMAKE_CURRENT_SOURCE_DIR}/rotate_common.glsl" "${CMAKE_CURRENT_SOURCE_DIR}/mesh_interface.glsl"
            "${CMAKE_CURRENT_SOURCE_DIR}/mesh_vertex.glsl"
            "${CMAKE_CURRENT_SOURCE_DIR}/surface_common.glsl"
    COMMENT "Compiling ${source_name} to SPIR-V"
    VERBATIM)
  list(APPEND shader_headers "${header}")
endforeach()
add_custom_target(orbit_shaders DEPENDS ${shader_headers})
