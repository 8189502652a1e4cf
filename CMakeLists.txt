cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo with line tables only (-g1): backtraces, perf and sanitizer reports keep file and
# line, and template-heavy files (nlohmann-json, CLI11, GoogleTest) compile about a third faster
# than with full -g. Set CMAKE_CXX_FLAGS_RELWITHDEBINFO to get full debug information.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO_INIT "-O2 -g1 -DNDEBUG")
project(orbit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Vulkan renderer built around rotations done right")

# Every dependency is a Debian package (scripts/setup.sh installs them); nothing is downloaded
# at configure or build time.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ORBIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ORBIT_BUILD_TESTS "Build the test suite" ON)
option(ORBIT_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
include(cmake/warnings.cmake)
include(cmake/layering.cmake)
include(cmake/dependencies.cmake)
if(ORBIT_SANITIZE)
  include(cmake/sanitizers.cmake)
else()
  function(orbit_link_sanitizer_support target)
  endfunction()
endif()

add_subdirectory(shaders)
add_subdirectory(renderer)

if(ORBIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(ORBIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
