# cmake -DBUILD_DIR=<Orbit's build> -DWORK=<folder> -DGENERATOR=<gen> -DSOURCE=<consumer source>
#       -DCOMPILER=<the C++ compiler Orbit was built with>
#       -P run_consumer.cmake
# Installs Orbit from BUILD_DIR into WORK/prefix, builds the consumer project against that
# prefix alone, runs it, and checks what it prints against the rotations worked out here:
# 30 degrees about +Y is (cos 15°, 0, sin 15°, 0); Shoemake's arcball turns by twice the arc
# between its two points, so 30 degrees along the equator from the ball's front is 60 degrees
# about +Y, (cos 30°, 0, sin 30°, 0).
file(REMOVE_RECURSE "${WORK}")
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
step("installing" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK}/prefix")
step("configuring the consumer" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${WORK}/build" -G "${GENERATOR}"
     "-DCMAKE_PREFIX_PATH=${WORK}/prefix" "-DCMAKE_CXX_COMPILER=${COMPILER}")
step("building the consumer" "${CMAKE_COMMAND}" --build "${WORK}/build")
step("running the consumer" "${WORK}/build/consumer")
set(expected "euler 0.965926 0.000000 0.258819 0.000000\narcball 0.866025 0.000000 0.500000 0.000000\n")
if(NOT output STREQUAL expected)
  message(FATAL_ERROR "the consumer printed:\n${output}\nexpected:\n${expected}")
endif()
if(NOT EXISTS "${WORK}/prefix/bin/orbit" OR NOT EXISTS "${WORK}/prefix/include/orbit/math/quaternion.hpp")
  message(FATAL_ERROR "the install lacks bin/orbit or include/orbit/math/quaternion.hpp")
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "the consumer found Orbit in the prefix and printed the expected rotations")
