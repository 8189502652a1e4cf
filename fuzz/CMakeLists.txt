# Fuzz targets (docs/testing.md, "Fuzzing"): the rotation SPEC parser, scene files, the OBJ path, glTF
# files, the viewer's scripts and align's point files. Each NAME_fuzz.cpp defines LLVMFuzzerTestOneInput; its seed corpus of real
# files is fuzz/corpus/NAME, and every input that ever broke it is kept in fuzz/regressions/NAME.
#
# With clang in the sanitizer build (-DORBIT_SANITIZE=ON, as scripts/test.sh builds it) each target is a libFuzzer binary: CTest's
# fuzz.NAME.smoke fuzzes it for ORBIT_FUZZ_SECONDS over its corpus and regressions, under
# AddressSanitizer and UndefinedBehaviorSanitizer, with the code it drives instrumented for
# coverage. In any other build each target is linked with replay_main.cpp instead, and
# fuzz.NAME.replay runs the corpus and the regressions through it once.

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
  #include <cstddef>
  #include <cstdint>
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] ORBIT_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)

set(ORBIT_FUZZ_SECONDS 15 CACHE STRING "How long each fuzz.NAME.smoke test fuzzes, in seconds")
set(fuzz_targets rotation_spec scene_json obj gltf view_script point_text)
# Room for grow_mutator.hpp's deep nests and repeated spans (libFuzzer's default is the largest
# seed, here about 4 KiB).
set(fuzz_max_len_scene_json -max_len=131072)
set(fuzz_max_len_obj -max_len=65536)  # OBJ parsing is slower per byte
set(fuzz_max_len_gltf -max_len=16384)
set(fuzz_max_len_point_text -max_len=32768)  # room for 5,000 points: the threaded paths

if(ORBIT_SANITIZE AND ORBIT_HAVE_LIBFUZZER)
  # Coverage feedback from the code the targets reach (libFuzzer's main is linked below); not
  # orbit_align, whose k-d tree searches the coverage hooks make 15x slower in the ICP tests,
  # while point_text's coverage is its parser's, in orbit_scene.
  foreach(library orbit_math orbit_camera orbit_scene orbit_render orbit_viewer)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

foreach(name IN LISTS fuzz_targets)
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzz.cpp)
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  # Each fuzzer links the room of the code it feeds: view scripts are the viewer's.
  if(name STREQUAL "view_script")
    target_link_libraries(${target} PRIVATE orbit_viewer orbit_warnings)
  else()
    target_link_libraries(${target} PRIVATE orbit_render orbit_warnings)
    orbit_layer(${target} ALLOWED "render and below" FORBID_LINKS ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
  endif()
  orbit_link_sanitizer_support(${target})
  set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  set(inputs "${seeds}")
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
  endif()
  if(ORBIT_SANITIZE AND ORBIT_HAVE_LIBFUZZER)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE ORBIT_LIBFUZZER)
    # New inputs go to the build tree's corpus (the first folder), never into the sources.
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
    file(MAKE_DIRECTORY "${work}" "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
    add_test(NAME fuzz.${name}.smoke
             COMMAND ${target} -max_total_time=${ORBIT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 ${fuzz_max_len_${name}}
                     -seed=1
                     -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                     "${work}" ${inputs})
    # COST: among the longest tests, started first so that the short ones fill the other core.
    set_tests_properties(fuzz.${name}.smoke PROPERTIES LABELS fuzz COST 25 ${ORBIT_TEST_ENVIRONMENT})
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz.${name}.replay COMMAND ${target} ${inputs})
    set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz)
  endif()
endforeach()
