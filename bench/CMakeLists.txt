# Benchmarks (Google Benchmark). Not part of the test suite: timings never decide pass/fail.
add_executable(orbit_math_bench math_bench.cpp)
target_link_libraries(orbit_math_bench PRIVATE orbit_math benchmark::benchmark_main orbit_warnings)
