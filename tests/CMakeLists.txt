# CTest labels (DESIGN.md, "Tests"): unit, gpu, cli, viewer.
include(GoogleTest)

# A GoogleTest binary whose cases become CTest tests carrying `label`.
function(orbit_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main orbit_warnings)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_MODE PRE_TEST)
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(gpu)
add_subdirectory(viewer)
