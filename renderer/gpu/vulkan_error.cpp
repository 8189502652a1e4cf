#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {

std::string resultName(VkResult result) {
  switch (result) {
#define ORBIT_RESULT(name) \
  case name:               \
    return #name;
    ORBIT_RESULT(VK_SUCCESS)
    ORBIT_RESULT(VK_NOT_READY)
    ORBIT_RESULT(VK_TIMEOUT)
    ORBIT_RESULT(VK_INCOMPLETE)
    ORBIT_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    ORBIT_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    ORBIT_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    ORBIT_RESULT(VK_ERROR_DEVICE_LOST)
    ORBIT_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    ORBIT_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    ORBIT_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    ORBIT_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    ORBIT_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    ORBIT_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    ORBIT_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    ORBIT_RESULT(VK_ERROR_FRAGMENTED_POOL)
    ORBIT_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    ORBIT_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    ORBIT_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
    ORBIT_RESULT(VK_SUBOPTIMAL_KHR)
#undef ORBIT_RESULT
    default:
      return "VkResult " + std::to_string(static_cast<int>(result));
  }
}

void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw GpuError(std::string(what) + ": " + resultName(result));
}

}  // namespace orbit::gpu
