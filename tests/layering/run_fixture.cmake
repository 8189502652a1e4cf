# cmake -DORBIT_SOURCE_DIR=<root> -DWORK=<folder> -DGENERATOR=<gen> -DBREAK=<include|link|none>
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
elseif(BREAK STREQUAL "include")
  if(built EQUAL 0 OR NOT log MATCHES "layering: this library may include no window system; found:.*lower.cpp: #include <GLFW/glfw3.h>")
    message(FATAL_ERROR "a forbidden include was not refused by the layering check:\n${log}")
  endif()
elseif(BREAK STREQUAL "link" OR BREAK STREQUAL "alias")
  if(configured EQUAL 0 OR NOT log MATCHES "layering: lower may use no window system; it links window_system")
    message(FATAL_ERROR "a forbidden link was not refused by the layering check:\n${log}")
  endif()
else()
  message(FATAL_ERROR "BREAK must be none, include, link or alias")
endif()
message(STATUS "layering fixture, BREAK=${BREAK}: as expected")
