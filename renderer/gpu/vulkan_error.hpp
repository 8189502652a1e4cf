#pragma once
// Vulkan failures become exceptions that say which call failed and how (docs/design.md, "Errors"):
// a GpuError is a runtime failure, exit status 1.

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace orbit::gpu {

class GpuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The enumerant's name, e.g. "VK_ERROR_OUT_OF_DEVICE_MEMORY".
std::string resultName(VkResult result);

/// Throws GpuError("<what>: <result name>") unless result is VK_SUCCESS.
void check(VkResult result, const char* what);

}  // namespace orbit::gpu
