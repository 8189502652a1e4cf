# Benchmarks (Google Benchmark). Not part of the test suite: timings never decide pass/fail.
add_executable(orbit_math_bench math_bench.cpp)
target_link_libraries(orbit_math_bench PRIVATE orbit_math benchmark::benchmark_main orbit_warnings)
# The course notes' quaternion-vs-matrix claims, measured (issue 3, item 5).
add_executable(orbit_course_notes_bench compose_claims_bench.cpp rotate_claims_bench.cpp)
target_link_libraries(orbit_course_notes_bench PRIVATE orbit_math benchmark::benchmark_main orbit_warnings)
# The plain-draw baseline (issue 13): its own two shaders, compiled like Orbit's into headers.
set(plain_shader_dir "${CMAKE_CURRENT_BINARY_DIR}/plain")
set(plain_headers "")
foreach(stage IN ITEMS vert frag)
  set(header "${plain_shader_dir}/plain_${stage}.h")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${plain_shader_dir}"
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --quiet --vn "orbit_plain_${stage}" -o "${header}"
            "${CMAKE_CURRENT_SOURCE_DIR}/plain/plain.${stage}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plain/plain.${stage}"
    COMMENT "Compiling the plain baseline's ${stage} shader"
    VERBATIM)
  list(APPEND plain_headers "${header}")
endforeach()
add_executable(orbit_plain_draw plain_draw.cpp ${plain_headers})
target_include_directories(orbit_plain_draw PRIVATE "${plain_shader_dir}")
target_link_libraries(orbit_plain_draw PRIVATE orbit_render orbit_warnings)
target_compile_options(orbit_plain_draw PRIVATE -Wno-missing-field-initializers)
