# A project of someone else's: it finds an installed Orbit and uses its rotation libraries.
cmake_minimum_required(VERSION 3.25)
project(orbit_consumer CXX)
find_package(Orbit 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Orbit::math Orbit::camera)
