# `cmake --install` and find_package(Orbit): a consumer project built against a copy installed
# into a temporary prefix (cmake/install.cmake). Not in the sanitizer build, whose libraries
# need the sanitizer runtime in every program that links them.
if(NOT ORBIT_SANITIZE)
  add_test(NAME install.consumer
           COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/work"
                   "-DGENERATOR=${CMAKE_GENERATOR}" "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
                   "-DCOMPILER=${CMAKE_CXX_COMPILER}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
  set_tests_properties(install.consumer PROPERTIES LABELS unit COST 5)
endif()
