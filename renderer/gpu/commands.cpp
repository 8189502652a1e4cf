#include "gpu/commands.hpp"

#include <array>
#include <cstdint>
#include <limits>

#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {

CommandRunner::CommandRunner(const Context& context) : context_(&context) {
  VkDevice device = context.device();
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  poolInfo.queueFamilyIndex = context.queueFamily();
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
  pool_ = UniqueCommandPool(device, pool);

  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(device, &alloc, &command_), "vkAllocateCommandBuffers");

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  check(vkCreateFence(device, &fenceInfo, nullptr, &fence), "vkCreateFence");
  fence_ = UniqueFence(device, fence);
}

CommandRunner::~CommandRunner() {
  if (pending_) {  // never free a command buffer the device may still run
    VkFence fence = fence_.get();
    vkWaitForFences(context_->device(), 1, &fence, VK_TRUE, std::numeric_limits<std::uint64_t>::max());
  }
}

void CommandRunner::record(const std::function<void(VkCommandBuffer)>& record) {
  wait();
  check(vkResetCommandBuffer(command_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  check(vkBeginCommandBuffer(command_, &begin), "vkBeginCommandBuffer");
  record(command_);
  check(vkEndCommandBuffer(command_), "vkEndCommandBuffer");
}

void CommandRunner::submit(const SubmitSemaphores& semaphores) {
  wait();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &command_;
  if (semaphores.wait != VK_NULL_HANDLE) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &semaphores.wait;
    submit.pWaitDstStageMask = &semaphores.waitStage;
  }
  if (semaphores.signal != VK_NULL_HANDLE) {
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &semaphores.signal;
  }
  VkFence fence = fence_.get();
  check(vkQueueSubmit(context_->queue(), 1, &submit, fence), "vkQueueSubmit");
  pending_ = true;
}

void CommandRunner::wait() {
  if (!pending_) return;
  VkFence fence = fence_.get();
  pending_ = false;  // a lost device is not waited for again
  check(vkWaitForFences(context_->device(), 1, &fence, VK_TRUE, std::numeric_limits<std::uint64_t>::max()),
        "vkWaitForFences");
  check(vkResetFences(context_->device(), 1, &fence), "vkResetFences");
}

TimestampPair::TimestampPair(const Context& context) : context_(&context) {
  if (!context.timestamps()) throw GpuError("this device's queue cannot write timestamps");
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  VkQueryPool pool = VK_NULL_HANDLE;
  check(vkCreateQueryPool(context.device(), &info, nullptr, &pool), "vkCreateQueryPool");
  pool_ = UniqueQueryPool(context.device(), pool);
}

void TimestampPair::reset(VkCommandBuffer cmd) const { vkCmdResetQueryPool(cmd, pool_.get(), 0, 2); }

void TimestampPair::begin(VkCommandBuffer cmd) const {
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_.get(), 0);
}

void TimestampPair::end(VkCommandBuffer cmd) const {
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), 1);
}

double TimestampPair::elapsedNs() const {
  std::array<std::uint64_t, 2> ticks{};
  check(vkGetQueryPoolResults(context_->device(), pool_.get(), 0, 2, sizeof ticks, ticks.data(), sizeof(std::uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  return static_cast<double>(ticks[1] - ticks[0]) * static_cast<double>(context_->properties().limits.timestampPeriod);
}

}  // namespace orbit::gpu
