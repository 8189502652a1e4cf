#include "gpu/context.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "gpu/memory_file.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

/// "1048576", "64K", "64M", "2G": bytes, binary multiples.
std::uint64_t parseMemoryLimit(const std::string& text) {
  const auto bad = [&] {
    return InputError("ORBIT_DEVICE_MEMORY_LIMIT '" + text +
                      "' is not a size: bytes, or a whole number with K, M or G");
  };
  std::size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  if (digits == 0 || digits > 12 || text.size() > digits + 1) throw bad();
  int shift = 0;
  if (text.size() == digits + 1) {
    const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
    if (unit == 'K')
      shift = 10;
    else if (unit == 'M')
      shift = 20;
    else if (unit == 'G')
      shift = 30;
    else
      throw bad();
  }
  const std::uint64_t count = std::stoull(text.substr(0, digits));
  if (count == 0 || count > (std::numeric_limits<std::uint64_t>::max() >> shift)) throw bad();
  return count << shift;
}

}  // namespace

ContextOptions contextOptionsFromEnvironment(const std::string& deviceFlag) {
  ContextOptions options;
  options.validation = validationRequestedByEnvironment();
  if (!deviceFlag.empty()) {
    options.device = deviceFlag;
  } else if (const char* env = std::getenv("ORBIT_DEVICE")) {
    options.device = env;
  }
  if (const char* limit = std::getenv("ORBIT_DEVICE_MEMORY_LIMIT")) options.memoryLimit = parseMemoryLimit(limit);
  return options;
}

Context::Context(const ContextOptions& options)
    : memoryFilesBefore_(driverMemoryFiles()),
      instance_(std::make_unique<Instance>(options.validation, options.instanceExtensions)),
      info_(selectDevice(enumerateDevices(instance_->get()), options.device)),
      forceStaging_(options.forceStaging) {
  if (options.createSurface) {
    surface_ = UniqueSurface(instance_->get(), options.createSurface(instance_->get()));
    VkBool32 presentable = VK_FALSE;
    check(vkGetPhysicalDeviceSurfaceSupportKHR(info_.handle, info_.computeQueueFamily, surface_.get(), &presentable),
          "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!presentable)
      throw GpuError(std::string(info_.name) + " cannot present to this window from its compute and graphics queue");
    std::uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(info_.handle, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> extensions(n);
    vkEnumerateDeviceExtensionProperties(info_.handle, nullptr, &n, extensions.data());
    bool swapchain = false;
    for (const VkExtensionProperties& e : extensions)
      swapchain = swapchain || std::strcmp(e.extensionName, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0;
    if (!swapchain) throw GpuError(std::string(info_.name) + " has no swapchain support (VK_KHR_swapchain)");
  }
  vkGetPhysicalDeviceProperties(info_.handle, &properties_);
  vkGetPhysicalDeviceMemoryProperties(info_.handle, &memory_);
  if (options.memoryLimit > 0)
    for (std::uint32_t i = 0; i < memory_.memoryHeapCount; ++i)
      memory_.memoryHeaps[i].size = std::min<VkDeviceSize>(memory_.memoryHeaps[i].size, options.memoryLimit);
  VkPhysicalDeviceMaintenance3Properties maintenance3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties2.pNext = &maintenance3;
  vkGetPhysicalDeviceProperties2(info_.handle, &properties2);
  maxAllocationSize_ = maintenance3.maxMemoryAllocationSize;
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(info_.handle, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(info_.handle, &count, families.data());
  timestampBits_ = families.at(info_.computeQueueFamily).timestampValidBits;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = info_.computeQueueFamily;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  const char* swapchain = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (surface_.get() != VK_NULL_HANDLE) {
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &swapchain;
  }
  check(vkCreateDevice(info_.handle, &info, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, info_.computeQueueFamily, 0, &queue_);
  memoryFiles_ = newMemoryFiles(memoryFilesBefore_, driverMemoryFiles());
}

Context::~Context() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
  }
}

}  // namespace orbit::gpu
