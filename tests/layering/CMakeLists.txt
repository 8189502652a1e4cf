# The layering check (cmake/layering.cmake) must fail when a rule is broken: a tiny fixture
# project is configured and built six ways: keeping every rule, with a forbidden include, the
# same in another case, with an include of a folder of ours above its own, with a forbidden link
# reached through another library, and the same through an alias.
foreach(case none include case upper link alias)
  add_test(NAME layering.${case}
           COMMAND "${CMAKE_COMMAND}" "-DORBIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/fixture-${case}" "-DGENERATOR=${CMAKE_GENERATOR}"
                   -DBREAK=${case} -P "${CMAKE_CURRENT_SOURCE_DIR}/run_fixture.cmake")
  set_tests_properties(layering.${case} PROPERTIES LABELS unit)
endforeach()
