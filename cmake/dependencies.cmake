# Every dependency is a Debian package that scripts/setup.sh installs; they are found here,
# once, so that every folder sees the same imported targets. Nothing is downloaded.
find_package(glm REQUIRED CONFIG)                  # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED CONFIG)   # nlohmann-json3-dev
find_package(CLI11 2.1 REQUIRED CONFIG)            # libcli11-dev
find_package(tinyobjloader REQUIRED CONFIG)        # libtinyobjloader-dev
find_package(TinyGLTF 2.7 REQUIRED CONFIG)         # libtinygltf-dev (glTF 2.0)
find_package(PNG REQUIRED)                         # libpng-dev
find_package(OpenEXR 3 REQUIRED CONFIG)            # libopenexr-dev (depth and normal maps)
find_package(meshoptimizer REQUIRED CONFIG)        # libmeshoptimizer-dev (triangle order)
find_package(nanoflann 1.4 REQUIRED CONFIG)        # libnanoflann-dev (k-d trees for ICP)
if(ORBIT_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)              # libgtest-dev
endif()
if(ORBIT_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)          # libbenchmark-dev
endif()
find_package(Vulkan 1.2 REQUIRED COMPONENTS glslangValidator)  # libvulkan-dev, glslang-tools
find_package(Threads REQUIRED)
find_package(glfw3 3.3 REQUIRED CONFIG)            # libglfw3-dev (the viewer only)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # libimgui-dev, with its GLFW and Vulkan backends
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)      # libstb-dev (texture decoding)
if(ORBIT_BUILD_TESTS)
  # The system's Python, which has python3-scipy (the tests' oracle), whatever else is on PATH.
  find_program(ORBIT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
endif()
