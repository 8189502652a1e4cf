#pragma once
// Recording and submitting work: a command pool with one primary command buffer and a fence,
// for "record, submit, wait" use (offscreen work, tests, benchmarks); and timestamp queries.

#include <cstdint>
#include <functional>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

/// Semaphores a submission waits on (at `waitStage`) and signals, for work that meets the
/// swapchain; VK_NULL_HANDLE for none.
struct SubmitSemaphores {
  VkSemaphore wait = VK_NULL_HANDLE;
  VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSemaphore signal = VK_NULL_HANDLE;
};

class CommandRunner {
 public:
  explicit CommandRunner(const Context& context);

  /// Records with `record` into a fresh command buffer, submits it, and waits for the fence.
  /// Throws GpuError on failure (including a lost device).
  void run(const std::function<void(VkCommandBuffer)>& record) {
    this->record(record);
    submitAndWait();
  }

  ~CommandRunner();
  CommandRunner(const CommandRunner&) = delete;
  CommandRunner& operator=(const CommandRunner&) = delete;

  /// Records the command buffer (replacing what it held) without submitting it; waits first
  /// for its last submission, if that is still running.
  void record(const std::function<void(VkCommandBuffer)>& record);
  /// Submits what was recorded last and waits for it; may be called again to rerun it.
  void submitAndWait(const SubmitSemaphores& semaphores = {}) {
    submit(semaphores);
    wait();
  }
  /// Submits what was recorded last without waiting (a frame in flight): wait(), record() or
  /// the destructor waits for it.
  void submit(const SubmitSemaphores& semaphores = {});
  /// Waits for the last submission, if one is still pending.
  void wait();

 private:
  const Context* context_;
  UniqueCommandPool pool_;  // frees command_ with it
  UniqueFence fence_;
  VkCommandBuffer command_ = VK_NULL_HANDLE;
  bool pending_ = false;  // submitted, fence not yet waited for
};

/// Two GPU timestamps around recorded work; elapsed time in nanoseconds after it has run.
class TimestampPair {
 public:
  explicit TimestampPair(const Context& context);
  void reset(VkCommandBuffer cmd) const;
  void begin(VkCommandBuffer cmd) const;
  void end(VkCommandBuffer cmd) const;
  /// Nanoseconds between begin and end, from the last completed submission.
  double elapsedNs() const;

 private:
  const Context* context_;
  UniqueQueryPool pool_;
};

}  // namespace orbit::gpu
