#include "gpu/buffer.hpp"

#include <cstring>
#include <string>
#include <utility>

#include "gpu/commands.hpp"
#include "gpu/memory.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use) : size_(size) {
  VkDevice device = context.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size == 0 ? 16 : size;  // a zero-sized buffer is not allowed; keep a token one
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer raw = VK_NULL_HANDLE;
  check(vkCreateBuffer(device, &info, nullptr, &raw), "vkCreateBuffer");
  buffer_ = UniqueBuffer(device, raw);

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(device, raw, &req);
  // Device: device-local and mappable where there is such a type (lavapipe, integrated GPUs,
  // ReBAR), else device-local alone. Staging: mappable.
  Allocation allocation = use == MemoryUse::Device
                              ? allocateMemory(context, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | kMappable,
                                               VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "a buffer")
                              : allocateMemory(context, req, kMappable, kMappable, "a buffer");
  memory_ = std::move(allocation.memory);
  VkDeviceMemory memory = memory_.get();
  check(vkBindBufferMemory(device, raw, memory, 0), "vkBindBufferMemory");
  const bool hidden = use == MemoryUse::Device && context.forceStaging();
  if ((allocation.properties & kMappable) == kMappable && !hidden)
    check(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
}

void upload(const Context& context, const Buffer& dst, const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (bytes == 0) return;
  if (dst.mapped() != nullptr) {
    std::memcpy(static_cast<char*>(dst.mapped()) + offset, data, bytes);
    return;
  }
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging);
  std::memcpy(staging.mapped(), data, bytes);
  CommandRunner(context).run([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, offset, bytes};
    vkCmdCopyBuffer(cmd, staging.get(), dst.get(), 1, &region);
    // The fence wait makes the copy finished, not visible: later submissions read the buffer
    // as vertices, indices, uniforms or storage, so make the write available to all of them.
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_INDEX_READ_BIT |
                            VK_ACCESS_UNIFORM_READ_BIT | VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                            VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
  });
}

void download(const Context& context, const Buffer& src, void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (bytes == 0) return;
  if (src.mapped() != nullptr) {
    std::memcpy(data, static_cast<const char*>(src.mapped()) + offset, bytes);
    return;
  }
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Staging);
  CommandRunner(context).run([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{offset, 0, bytes};
    vkCmdCopyBuffer(cmd, src.get(), staging.get(), 1, &region);
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0,
                         nullptr);
  });
  std::memcpy(data, staging.mapped(), bytes);
}

}  // namespace orbit::gpu
