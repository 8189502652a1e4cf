#include "gpu/memory.hpp"

#include <optional>
#include <string>

#include "gpu/memory_file.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

std::optional<std::uint32_t> findType(const VkPhysicalDeviceMemoryProperties& mem, std::uint32_t allowed,
                                      VkMemoryPropertyFlags want) {
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (mem.memoryTypes[i].propertyFlags & want) == want) return i;
  return std::nullopt;
}

}  // namespace

Allocation allocateMemory(const Context& context, const VkMemoryRequirements& req, VkMemoryPropertyFlags preferred,
                          VkMemoryPropertyFlags required, const char* what) {
  const VkPhysicalDeviceMemoryProperties& mem = context.memory();
  std::optional<std::uint32_t> type = findType(mem, req.memoryTypeBits, preferred);
  if (!type) type = findType(mem, req.memoryTypeBits, required);
  const std::string size = std::to_string(req.size) + " bytes";
  if (!type) throw GpuError(std::string("no suitable memory type for ") + what + " of " + size);
  const VkDeviceSize heap = mem.memoryHeaps[mem.memoryTypes[*type].heapIndex].size;
  if (req.size > heap)
    throw GpuError(std::string(what) + " of " + size + " is larger than the device's memory heap (" +
                   std::to_string(heap) + " bytes)");
  if (context.maxAllocationSize() > 0 && req.size > context.maxAllocationSize())
    throw GpuError(std::string(what) + " of " + size + " is larger than the device's largest allocation (" +
                   std::to_string(context.maxAllocationSize()) + " bytes)");

  checkMemoryFileRoom(context.memoryFiles(), req.size, what);

  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(context.device(), &alloc, nullptr, &memory);
  if (result != VK_SUCCESS)
    throw GpuError("cannot allocate " + size + " of GPU memory for " + what + ": " + resultName(result));
  return {UniqueMemory(context.device(), memory), mem.memoryTypes[*type].propertyFlags};
}

VkDeviceSize deviceLocalHeapSize(const Context& context) {
  const VkPhysicalDeviceMemoryProperties& mem = context.memory();
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if (mem.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
      return mem.memoryHeaps[mem.memoryTypes[i].heapIndex].size;
  return mem.memoryHeapCount > 0 ? mem.memoryHeaps[0].size : 0;
}

}  // namespace orbit::gpu
