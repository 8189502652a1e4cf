# Benchmarks (Google Benchmark). Not part of the test suite: timings never decide pass/fail.
add_executable(orbit_math_bench math_bench.cpp)
target_link_libraries(orbit_math_bench PRIVATE orbit_math benchmark::benchmark_main orbit_warnings)
# The course notes' quaternion-vs-matrix claims, measured (issue 3, item 5).
add_executable(orbit_course_notes_bench compose_claims_bench.cpp rotate_claims_bench.cpp)
target_link_libraries(orbit_course_notes_bench PRIVATE orbit_math benchmark::benchmark_main orbit_warnings)
