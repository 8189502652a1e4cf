#pragma once
// The GPU context: instance, the chosen physical device, a logical device and its queue, and
// for the viewer the window's surface (the window system itself stays in viewer/). Members are declared in destruction
// order's reverse: the device goes before the instance.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/instance.hpp"
#include "gpu/physical_device.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

struct ContextOptions {
  bool validation = false;  ///< Khronos validation layer, messages to stderr
  std::string device;       ///< a device's index or part of its name; empty: pick by type
  /// Treat device-local memory as if the host could not see it, so that uploads and downloads
  /// go through staging buffers as on a discrete GPU: lets tests run that path on lavapipe.
  bool forceStaging = false;
  /// Treat every memory heap of the device as at most this many bytes (0: as the device says;
  /// ORBIT_DEVICE_MEMORY_LIMIT): shows whether a scene fits a smaller GPU, and lets tests force
  /// an allocation that cannot succeed.
  std::uint64_t memoryLimit = 0;
  /// For a window (the viewer): instance extensions the window system needs, and a function
  /// that creates the window's surface once the instance exists. With a surface, the device
  /// gets VK_KHR_swapchain and its queue must be able to present to the surface.
  std::vector<std::string> instanceExtensions;
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
};

/// Options from the environment: ORBIT_VALIDATION=1, ORBIT_DEVICE and ORBIT_DEVICE_MEMORY_LIMIT
/// (bytes, or a whole number with K, M or G: 64M); `deviceFlag`, when not empty, overrides
/// ORBIT_DEVICE. Throws InputError for a memory limit that is not such a size.
ContextOptions contextOptionsFromEnvironment(const std::string& deviceFlag = "");

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physicalDevice() const { return info_.handle; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return info_.computeQueueFamily; }
  const DeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  /// The device's memory types and heaps, heaps cut to ContextOptions::memoryLimit.
  const VkPhysicalDeviceMemoryProperties& memory() const { return memory_; }
  /// The largest single allocation the device allows (maxMemoryAllocationSize).
  VkDeviceSize maxAllocationSize() const { return maxAllocationSize_; }
  /// True when the queue can write timestamps (for `orbit bench`).
  bool timestamps() const { return timestampBits_ > 0 && properties_.limits.timestampComputeAndGraphics; }
  const Instance& instance() const { return *instance_; }
  bool forceStaging() const { return forceStaging_; }
  /// The window's surface, or VK_NULL_HANDLE offscreen.
  VkSurfaceKHR surface() const { return surface_.get(); }
  /// The files the driver keeps this device's memory in (Mesa's lavapipe 24 and later: one;
  /// lavapipe 22.3 and GPUs: none), which the file size limit bounds (gpu/memory_file.hpp).
  const std::vector<int>& memoryFiles() const { return memoryFiles_; }

 private:
  std::vector<int> memoryFilesBefore_;  // first: read before the instance makes the driver's screen
  std::unique_ptr<Instance> instance_;
  DeviceInfo info_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDeviceSize maxAllocationSize_ = 0;
  std::uint32_t timestampBits_ = 0;
  bool forceStaging_ = false;
  UniqueSurface surface_;             // after instance_: destroyed before it, and after the device
  VkDevice device_ = VK_NULL_HANDLE;  // destroyed in ~Context, before instance_
  VkQueue queue_ = VK_NULL_HANDLE;
  std::vector<int> memoryFiles_;
};

}  // namespace orbit::gpu
