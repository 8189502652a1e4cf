#pragma once
// Device memory for buffers and images: one allocation per resource (the renderer holds a few
// large ones), from the first memory type that has the wanted properties.

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

constexpr VkMemoryPropertyFlags kMappable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

struct Allocation {
  UniqueMemory memory;
  VkMemoryPropertyFlags properties = 0;  ///< of the memory type chosen
};

/// Allocates memory for `requirements` from the first type with all of `preferred`, else the
/// first with all of `required`. Throws GpuError naming `what` when none fits, when the heap is
/// too small or when the allocation fails.
Allocation allocateMemory(const Context& context, const VkMemoryRequirements& requirements,
                          VkMemoryPropertyFlags preferred, VkMemoryPropertyFlags required, const char* what);

/// Bytes in the heap that device-local memory comes from (as cut by ORBIT_DEVICE_MEMORY_LIMIT):
/// what a scene's buffers and images must fit together.
VkDeviceSize deviceLocalHeapSize(const Context& context);

}  // namespace orbit::gpu
