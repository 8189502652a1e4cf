# Tests of the `orbit` process itself: exit status, stdout, stderr.
orbit_gtest(orbit_cli_tests cli cli_test.cpp)
target_link_libraries(orbit_cli_tests PRIVATE orbit_math nlohmann_json::nlohmann_json)
target_compile_definitions(orbit_cli_tests PRIVATE ORBIT_EXECUTABLE="$<TARGET_FILE:orbit>")
add_dependencies(orbit_cli_tests orbit)

# The independent oracle: scipy.spatial.transform (Debian's python3-scipy, in /usr/bin/python3).
# Under the sanitizers each process starts ~20x slower: check a deterministic 32nd of the cases
# (the numbers are the normal build's to check; this run is for what the sanitizers catch).
set(oracle_subset "")
if(ORBIT_SANITIZE)
  set(oracle_subset --every 32)
endif()
add_test(NAME cli.scipy_oracle
         COMMAND "${ORBIT_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/scipy_oracle.py"
                 "$<TARGET_FILE:orbit>" ${oracle_subset})
# COST: the longest test of the normal build, started first so that the short ones fill the
# other core around it (a fresh clone has no timings from an earlier run to schedule by).
set_tests_properties(cli.scipy_oracle PROPERTIES LABELS cli COST 30)

# `orbit align --method horn` against scipy's Rotation.align_vectors (tests/cli/align_oracle.py).
add_test(NAME cli.align_oracle COMMAND "${ORBIT_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/align_oracle.py"
                                       "$<TARGET_FILE:orbit>")
set_tests_properties(cli.align_oracle PROPERTIES LABELS cli)
