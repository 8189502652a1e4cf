# The layering check (cmake/layering.cmake) must fail when a rule is broken: a tiny fixture
# project is configured and built four ways: keeping every rule, with a forbidden include, with a
# forbidden link reached through another library, and the same through an alias.
foreach(case none include link alias)
  add_test(NAME layering.${case}
           COMMAND "${CMAKE_COMMAND}" "-DORBIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/fixture-${case}" "-DGENERATOR=${CMAKE_GENERATOR}"
                   -DBREAK=${case} -P "${CMAKE_CURRENT_SOURCE_DIR}/run_fixture.cmake")
  set_tests_properties(layering.${case} PROPERTIES LABELS unit)
endforeach()
