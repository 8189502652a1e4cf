# orbit_image: PNG writing and reading (libpng), float EXR (OpenEXR), image comparison, image quality (SSIM, PSNR).
# The golden-image harness is test support (tests/support/golden.hpp).
# No Vulkan, no GLFW (checked at build).
add_library(orbit_image STATIC
  file_bytes.cpp
  png.cpp
  exr.cpp
  compare.cpp
  alpha.cpp
  quality.cpp)
add_library(orbit::image ALIAS orbit_image)
target_include_directories(orbit_image PUBLIC "${PROJECT_SOURCE_DIR}/renderer")
target_link_libraries(orbit_image PUBLIC orbit::base PRIVATE PNG::PNG OpenEXR::OpenEXR orbit_warnings)
orbit_layer(orbit_image ALLOWED "no Vulkan, GLFW, ImGui or CLI11"
            USES base
            FORBID_INCLUDES "${ORBIT_NO_GPU_INCLUDES}"
            FORBID_LINKS Vulkan::Vulkan ${ORBIT_WINDOW_LIBRARIES} CLI11::CLI11)
