# `cmake --install BUILD [--prefix P]`: the `orbit` executable (its shaders are embedded in it:
# nothing else to install for it), and the rotation libraries for other projects: Orbit::math
# (quaternions, Euler angles in all 24 sequences, axis/angle, matrices, interpolation) and
# Orbit::camera (camera geometry, Shoemake's arcball, the orbit/turntable controller, fly-through
# paths, COLMAP and NeRF pose export), with Orbit::base below them, their headers and a CMake
# package:
#
#   find_package(Orbit 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE Orbit::math Orbit::camera)
#   #include "math/quaternion.hpp"      // headers under P/include/orbit
#
# tests/install builds and runs such a project against a copy installed into a temporary prefix.
include(CMakePackageConfigHelpers)

install(TARGETS orbit RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

foreach(library base math camera)
  set_target_properties(orbit_${library} PROPERTIES EXPORT_NAME ${library})
  # Their headers are C++20 (std::span, designated initializers): so is whoever includes them.
  target_compile_features(orbit_${library} PUBLIC cxx_std_20)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/renderer/${library}"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/orbit" FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS orbit_base orbit_math orbit_camera EXPORT OrbitTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
set(ORBIT_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Orbit")
install(EXPORT OrbitTargets NAMESPACE Orbit:: DESTINATION "${ORBIT_PACKAGE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/OrbitConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/OrbitConfig.cmake" INSTALL_DESTINATION "${ORBIT_PACKAGE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/OrbitConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/OrbitConfig.cmake" "${PROJECT_BINARY_DIR}/OrbitConfigVersion.cmake"
        DESTINATION "${ORBIT_PACKAGE_DIR}")
