#include "gpu/physical_device.hpp"

#include <algorithm>
#include <cctype>

#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 3;
    default:
      return 4;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

DeviceInfo describe(VkPhysicalDevice handle, std::uint32_t index) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  VkPhysicalDeviceProperties basic{};
  vkGetPhysicalDeviceProperties(handle, &basic);
  DeviceInfo info;
  info.index = index;
  info.handle = handle;
  info.name = basic.deviceName;
  info.type = basic.deviceType;
  info.apiVersion = basic.apiVersion;
  if (basic.apiVersion >= VK_API_VERSION_1_2) {
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(handle, &props);
    info.driver = std::string(driver.driverName) + " (" + driver.driverInfo + ")";
  } else {
    info.unusable = "Vulkan " + versionString(basic.apiVersion) + " is older than 1.2";
  }
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(handle, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(handle, &count, families.data());
  // Prefer a family that does graphics too: the raster pass shares the queue.
  const auto findFamily = [&](VkQueueFlags need) {
    for (std::uint32_t f = 0; f < count; ++f)
      if ((families[f].queueFlags & need) == need) return static_cast<int>(f);
    return -1;
  };
  int family = findFamily(VK_QUEUE_COMPUTE_BIT | VK_QUEUE_GRAPHICS_BIT);
  if (family < 0) family = findFamily(VK_QUEUE_COMPUTE_BIT);
  if (family >= 0) {
    info.computeQueueFamily = static_cast<std::uint32_t>(family);
  } else if (info.unusable.empty()) {
    info.unusable = "no compute queue";
  }
  return info;
}

}  // namespace

std::string deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "CPU";
    default:
      return "other";
  }
}

std::string versionString(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::vector<DeviceInfo> enumerateDevices(VkInstance instance) {
  std::uint32_t count = 0;
  check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  if (count == 0) throw GpuError("no Vulkan device found (the driver reports none)");
  std::vector<VkPhysicalDevice> handles(count);
  check(vkEnumeratePhysicalDevices(instance, &count, handles.data()), "vkEnumeratePhysicalDevices");
  std::vector<DeviceInfo> devices;
  for (std::uint32_t i = 0; i < count; ++i) devices.push_back(describe(handles[i], i));
  return devices;
}

const DeviceInfo& selectDevice(const std::vector<DeviceInfo>& devices, std::string_view request) {
  if (!request.empty()) {
    const bool isIndex = std::all_of(request.begin(), request.end(),
                                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
    for (const DeviceInfo& d : devices) {
      const bool match =
          isIndex ? std::to_string(d.index) == request : lower(d.name).find(lower(request)) != std::string::npos;
      if (!match) continue;
      if (!d.unusable.empty())
        throw GpuError("device " + std::to_string(d.index) + " (" + d.name + ") cannot be used: " + d.unusable);
      return d;
    }
    throw GpuError("no Vulkan device matches '" + std::string(request) + "' (see orbit devices)");
  }
  const DeviceInfo* best = nullptr;
  for (const DeviceInfo& d : devices)
    if (d.unusable.empty() && (best == nullptr || typeRank(d.type) < typeRank(best->type))) best = &d;
  if (best == nullptr)
    throw GpuError("no usable Vulkan device: " + devices.front().name + ": " + devices.front().unusable);
  return *best;
}

}  // namespace orbit::gpu
