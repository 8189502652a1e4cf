# CTest labels (docs/design.md, "Tests"): unit, gpu, cli, viewer.
include(GoogleTest)

# orbit_gtest(<name> <label> [SERIAL] <sources>...): a GoogleTest binary whose cases become
# CTest tests carrying `label`; with SERIAL, CTest runs each of them with no other test beside it.
function(orbit_gtest name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "SERIAL" "" "")
  set(sources ${arg_UNPARSED_ARGUMENTS})
  set(serial "")
  if(arg_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest_main orbit_warnings)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  orbit_link_sanitizer_support(${name})
  # Test files are compiled a few at a time as one (a unity build): GoogleTest, nlohmann-json
  # and GLM are parsed and instantiated once per batch instead of once per file, which takes
  # minutes off the two builds of scripts/test.sh. Each file's helpers live in its own named
  # namespace, so batching cannot make two of them collide.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # The code under test is built as configured; the tests themselves are built at -O0, which
  # compiles GoogleTest's and nlohmann-json's templates in about half the time of -O1 (their
  # heavy loops call into the code under test, or are the double-precision references of
  # renderer/math).
  if(ORBIT_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    target_compile_options(${name} PRIVATE -O0)
  endif()
  if(label STREQUAL "unit" AND NOT serial)
    # The unit tests (290 cases of milliseconds each) run as one process per binary: a process
    # takes tens of milliseconds to start here, and a fifth of a second under the sanitizers,
    # which was most of their time (25 and 51 s of CPU in the two builds, 3 and 10 s this way).
    # GoogleTest's output names every failing case; run one with --gtest_filter. The cases that
    # need ../shared have "Shared" in their names and stay CTest tests of their own, so that
    # CTest reports them as skipped in a fresh clone instead of inside a passing process.
    add_test(NAME ${name} COMMAND ${name} --gtest_filter=-*Shared*)
    set_tests_properties(${name} PROPERTIES LABELS ${label} ${ORBIT_TEST_ENVIRONMENT})
    gtest_discover_tests(${name} TEST_FILTER "*Shared*" PROPERTIES LABELS ${label} ${ORBIT_TEST_ENVIRONMENT}
                         DISCOVERY_MODE PRE_TEST)
  else()
    # Parameterized tests name their rows (bad_input_test.cpp): CTest names them by those names,
    # without the printed parameter value after them.
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${serial} ${ORBIT_TEST_ENVIRONMENT} DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES)
  endif()
endfunction()

# Test support that needs compiling: the golden-image check with its ORBIT_UPDATE_GOLDENS switch.
add_library(orbit_golden STATIC support/golden.cpp)
target_include_directories(orbit_golden PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(orbit_golden PUBLIC orbit_image PRIVATE orbit_warnings)

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(gpu)
add_subdirectory(viewer)
add_subdirectory(layering)
add_subdirectory(install)
