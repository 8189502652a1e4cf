#pragma once
// RAII ownership of Vulkan handles (docs/design.md: every handle owned by an RAII object). A
// DeviceObject destroys its handle with the device that made it; move-only.

#include <utility>

#include <vulkan/vulkan.h>

namespace orbit::gpu {

template <class Handle, auto Destroy>
class DeviceObject {
 public:
  DeviceObject() = default;
  DeviceObject(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
  ~DeviceObject() { reset(); }
  DeviceObject(const DeviceObject&) = delete;
  DeviceObject& operator=(const DeviceObject&) = delete;
  DeviceObject(DeviceObject&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, Handle{VK_NULL_HANDLE})) {}
  DeviceObject& operator=(DeviceObject&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, Handle{VK_NULL_HANDLE});
    }
    return *this;
  }

  Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != Handle{VK_NULL_HANDLE}; }
  void reset() {
    if (handle_ != Handle{VK_NULL_HANDLE}) Destroy(device_, handle_, nullptr);
    handle_ = Handle{VK_NULL_HANDLE};
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};

using UniqueBuffer = DeviceObject<VkBuffer, vkDestroyBuffer>;
using UniqueMemory = DeviceObject<VkDeviceMemory, vkFreeMemory>;
using UniqueShaderModule = DeviceObject<VkShaderModule, vkDestroyShaderModule>;
using UniqueDescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = DeviceObject<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniquePipelineLayout = DeviceObject<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipeline = DeviceObject<VkPipeline, vkDestroyPipeline>;
using UniqueCommandPool = DeviceObject<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = DeviceObject<VkFence, vkDestroyFence>;
using UniqueQueryPool = DeviceObject<VkQueryPool, vkDestroyQueryPool>;
using UniqueBufferView = DeviceObject<VkBufferView, vkDestroyBufferView>;
using UniqueImage = DeviceObject<VkImage, vkDestroyImage>;
using UniqueImageView = DeviceObject<VkImageView, vkDestroyImageView>;
using UniqueSampler = DeviceObject<VkSampler, vkDestroySampler>;
using UniqueRenderPass = DeviceObject<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = DeviceObject<VkFramebuffer, vkDestroyFramebuffer>;
using UniqueSemaphore = DeviceObject<VkSemaphore, vkDestroySemaphore>;

/// A window surface, destroyed with the instance that made it; move-only.
class UniqueSurface {
 public:
  UniqueSurface() = default;
  UniqueSurface(VkInstance instance, VkSurfaceKHR surface) : instance_(instance), surface_(surface) {}
  ~UniqueSurface() {
    if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  }
  UniqueSurface(UniqueSurface&& other) noexcept
      : instance_(other.instance_), surface_(std::exchange(other.surface_, VK_NULL_HANDLE)) {}
  UniqueSurface& operator=(UniqueSurface&& other) noexcept {
    std::swap(instance_, other.instance_);
    std::swap(surface_, other.surface_);
    return *this;
  }
  UniqueSurface(const UniqueSurface&) = delete;
  UniqueSurface& operator=(const UniqueSurface&) = delete;
  VkSurfaceKHR get() const { return surface_; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};
using UniqueSwapchain = DeviceObject<VkSwapchainKHR, vkDestroySwapchainKHR>;

}  // namespace orbit::gpu
