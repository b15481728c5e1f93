#pragma once
// Command buffers, queue submission (vkQueueSubmit2) and timeline semaphores.
// Everything records from device.command_pool, so one thread at a time.
//
// Frame pacing with a timeline, N frames in flight:
//   Timeline timeline = create_timeline(device);
//   uint64_t frame_done[N] = {};
//   each frame f:  wait_timeline(device, timeline, frame_done[f % N]);   // that slot's last use is over
//                  ... reset and record cmd[f % N] ...
//                  frame_done[f % N] = submit_signal_timeline(device, cmd[f % N], timeline, waits, signals);
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include "gpu/device.h"

namespace penumbra {

VkCommandBuffer allocate_command_buffer(const Device& device);
void free_command_buffer(const Device& device, VkCommandBuffer cmd);
void begin_commands(VkCommandBuffer cmd, VkCommandBufferUsageFlags flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT);

// For uploads, readbacks and tests: allocate + begin, then end + submit +
// wait for completion + free. Blocks the calling thread until the GPU is done.
VkCommandBuffer begin_one_time_commands(const Device& device);
void submit_and_wait(const Device& device, VkCommandBuffer cmd);

// One semaphore wait or signal. `value` is ignored for binary semaphores.
struct SemaphoreSubmit {
  VkSemaphore semaphore = VK_NULL_HANDLE;
  uint64_t value = 0;
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
};

// Ends nothing: `cmd` must already be ended (vkEndCommandBuffer).
void submit(const Device& device, VkCommandBuffer cmd, std::span<const SemaphoreSubmit> waits = {},
            std::span<const SemaphoreSubmit> signals = {}, VkFence fence = VK_NULL_HANDLE);

VkSemaphore create_binary_semaphore(const Device& device);
VkFence create_fence(const Device& device, bool signaled = false);

// A timeline semaphore and the last value a submit was asked to signal.
struct Timeline {
  VkSemaphore semaphore = VK_NULL_HANDLE;
  uint64_t value = 0;
};

Timeline create_timeline(const Device& device, uint64_t initial_value = 0);
void destroy_timeline(const Device& device, Timeline& timeline);

// Submits `cmd` (already ended) signalling ++timeline.value on completion,
// besides `signals`; returns the value to wait for.
uint64_t submit_signal_timeline(const Device& device, VkCommandBuffer cmd, Timeline& timeline,
                                std::span<const SemaphoreSubmit> waits = {},
                                std::span<const SemaphoreSubmit> signals = {});

// Host wait until the timeline reaches `value`; false on timeout.
bool wait_timeline(const Device& device, const Timeline& timeline, uint64_t value, uint64_t timeout_ns = UINT64_MAX);
uint64_t timeline_completed_value(const Device& device, const Timeline& timeline);

}  // namespace penumbra
