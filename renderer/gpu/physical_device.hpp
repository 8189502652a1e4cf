#pragma once
// Which Vulkan devices there are, and which one to use: the one named by --device or
// ORBIT_DEVICE (an index from `orbit devices`, or part of a device name), else the first
// discrete GPU, then integrated GPU, then virtual GPU, then CPU implementation (lavapipe).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace orbit::gpu {

struct DeviceInfo {
  std::uint32_t index = 0;  ///< position in vkEnumeratePhysicalDevices
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::string driver;  ///< driver name and info, e.g. "llvmpipe (Mesa 22.3.6 (LLVM 15.0.6))"
  std::uint32_t apiVersion = 0;
  std::uint32_t computeQueueFamily = 0;
  std::string unusable;  ///< empty when Orbit can use it; else why not
};

/// "discrete GPU", "integrated GPU", "virtual GPU", "CPU" or "other".
std::string deviceTypeName(VkPhysicalDeviceType type);
/// "1.3.230".
std::string versionString(std::uint32_t apiVersion);

/// Every physical device of the instance. Throws GpuError when there is none.
std::vector<DeviceInfo> enumerateDevices(VkInstance instance);

/// The device to use. An empty request picks by type as above; digits name an index; anything
/// else matches a device name, case-insensitively, as a substring. Throws GpuError when the
/// request matches nothing usable or no device is usable.
const DeviceInfo& selectDevice(const std::vector<DeviceInfo>& devices, std::string_view request);

}  // namespace orbit::gpu
