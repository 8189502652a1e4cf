#include "gpu/buffer.hpp"

#include <cstring>
#include <optional>
#include <string>

#include "gpu/commands.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

std::optional<std::uint32_t> findType(const VkPhysicalDeviceMemoryProperties& mem, std::uint32_t allowed,
                                      VkMemoryPropertyFlags want) {
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (mem.memoryTypes[i].propertyFlags & want) == want) return i;
  return std::nullopt;
}

constexpr VkMemoryPropertyFlags kMappable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

}  // namespace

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
  const VkPhysicalDeviceMemoryProperties& mem = context.memory();
  std::optional<std::uint32_t> type;
  if (use == MemoryUse::Device) {
    // Device-local and mappable where there is such a type (lavapipe, integrated GPUs, ReBAR).
    type = findType(mem, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | kMappable);
    if (!type) type = findType(mem, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  } else {
    type = findType(mem, req.memoryTypeBits, kMappable);
  }
  if (!type) throw GpuError("no suitable memory type for a buffer of " + std::to_string(size) + " bytes");
  if (req.size > mem.memoryHeaps[mem.memoryTypes[*type].heapIndex].size)
    throw GpuError("a buffer of " + std::to_string(size) + " bytes is larger than the device's memory heap");

  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(device, &alloc, nullptr, &memory);
  if (result != VK_SUCCESS)
    throw GpuError("cannot allocate " + std::to_string(req.size) + " bytes of GPU memory: " + resultName(result));
  memory_ = UniqueMemory(device, memory);
  check(vkBindBufferMemory(device, raw, memory, 0), "vkBindBufferMemory");
  const bool hidden = use == MemoryUse::Device && context.forceStaging();
  if ((mem.memoryTypes[*type].propertyFlags & kMappable) == kMappable && !hidden)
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
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
  });
  std::memcpy(data, staging.mapped(), bytes);
}

}  // namespace orbit::gpu
