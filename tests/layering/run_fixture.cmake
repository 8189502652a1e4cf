# cmake -DORBIT_SOURCE_DIR=<root> -DWORK=<folder> -DGENERATOR=<gen> -DBREAK=<none|include|case|upper|link|alias>
#       -P run_fixture.cmake
# Configures and builds tests/layering/fixture in WORK. With BREAK=none it must build; with a
# broken rule it must fail, and with the layering check's own message (not any failure).
file(REMOVE_RECURSE "${WORK}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${ORBIT_SOURCE_DIR}/tests/layering/fixture" -B "${WORK}" -G "${GENERATOR}"
          "-DORBIT_SOURCE_DIR=${ORBIT_SOURCE_DIR}" "-DBREAK=${BREAK}"
  RESULT_VARIABLE configured OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(log "${out}${err}")
set(built 1)
if(configured EQUAL 0)
  execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK}" RESULT_VARIABLE built OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(APPEND log "${out}${err}")
endif()
file(REMOVE_RECURSE "${WORK}")
if(BREAK STREQUAL "none")
  if(NOT configured EQUAL 0 OR NOT built EQUAL 0)
    message(FATAL_ERROR "the fixture that keeps every rule did not build:\n${log}")
  endif()
elseif(BREAK STREQUAL "include" OR BREAK STREQUAL "case" OR BREAK STREQUAL "upper")
  set(refused "#include <GLFW/glfw3.h>")
  if(BREAK STREQUAL "case")
    set(refused "#include \"glfw/glfw3.h\"")
  elseif(BREAK STREQUAL "upper")
    set(refused "#include \"upper/upper.hpp\"")
  endif()
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${log}")  # CMake wraps long messages
  string(FIND "${flat}" "layering: this library may include no window system, and of our folders only lower/; found:" message)
  string(FIND "${flat}" "lower.cpp: ${refused}" line)
  if(built EQUAL 0 OR message EQUAL -1 OR line EQUAL -1)
    message(FATAL_ERROR "a forbidden include (${refused}) was not refused by the layering check:\n${log}")
  endif()
elseif(BREAK STREQUAL "link" OR BREAK STREQUAL "alias")
  if(configured EQUAL 0 OR NOT log MATCHES "layering: lower may use no window system; it links window_system")
    message(FATAL_ERROR "a forbidden link was not refused by the layering check:\n${log}")
  endif()
else()
  message(FATAL_ERROR "BREAK must be none, include, case, upper, link or alias")
endif()
message(STATUS "layering fixture, BREAK=${BREAK}: as expected")
