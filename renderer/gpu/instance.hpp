#pragma once
// The Vulkan instance, with the Khronos validation layer on request. Window-system extensions
// only when a window asks for them (the viewer): offscreen work needs no display at all.

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace orbit::gpu {

/// True when ORBIT_VALIDATION is set to 1 in the environment.
bool validationRequestedByEnvironment();

class Instance {
 public:
  /// Creates a Vulkan 1.2 instance. With `validation`, enables VK_LAYER_KHRONOS_validation with
  /// synchronization validation on, and
  /// routes its warnings and errors to stderr, counting them. `windowExtensions` are enabled too
  /// (those glfwGetRequiredInstanceExtensions names). Throws GpuError when there is no
  /// Vulkan driver or the layer is not installed.
  explicit Instance(bool validation, const std::vector<std::string>& windowExtensions = {});
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance get() const { return instance_; }
  bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
  /// Warnings and errors the validation layer has reported so far.
  std::size_t validationMessages() const { return messages_.load(); }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;  // destroyed before the instance
  std::atomic<std::size_t> messages_{0};
};

}  // namespace orbit::gpu
