#pragma once
// Buffers and their memory, one allocation each. Works whether or not device-local memory is
// host-visible: on lavapipe (one memory type, both) a device buffer is simply mapped; on a
// discrete GPU uploads and downloads go through a staging buffer.

#include <cstddef>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

enum class MemoryUse {
  Device,   ///< device-local; mapped as well when the device-local type is host-visible
  Staging,  ///< host-visible and coherent, for transfers
};

class Buffer {
 public:
  /// Throws GpuError when no memory type fits or the allocation fails (e.g. too large).
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  /// The persistently mapped, host-coherent contents, or nullptr when not host-visible.
  void* mapped() const { return mapped_; }

 private:
  // Declared memory first so that the buffer is destroyed before the memory it is bound to.
  UniqueMemory memory_;
  UniqueBuffer buffer_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

/// Copies host data into dst at offset: directly when dst is mapped, else through a staging
/// buffer and a transfer on the context's queue (waited for).
void upload(const Context& context, const Buffer& dst, const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);

/// Copies bytes from src at offset to host memory, directly or through a staging buffer.
void download(const Context& context, const Buffer& src, void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);

}  // namespace orbit::gpu
