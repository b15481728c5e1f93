#include "gpu/commands.h"

#include <vector>

#include "gpu/vk_check.h"

namespace penumbra {
namespace {

VkSemaphoreSubmitInfo semaphore_info(const SemaphoreSubmit& s) {
  VkSemaphoreSubmitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  info.semaphore = s.semaphore;
  info.value = s.value;
  info.stageMask = s.stages;
  return info;
}

}  // namespace

VkCommandBuffer allocate_command_buffer(const Device& device) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = device.command_pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device.device, &info, &cmd));
  return cmd;
}

void free_command_buffer(const Device& device, VkCommandBuffer cmd) {
  vkFreeCommandBuffers(device.device, device.command_pool, 1, &cmd);
}

void begin_commands(VkCommandBuffer cmd, VkCommandBufferUsageFlags flags) {
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = flags;
  VK_CHECK(vkBeginCommandBuffer(cmd, &info));
}

VkCommandBuffer begin_one_time_commands(const Device& device) {
  VkCommandBuffer cmd = allocate_command_buffer(device);
  begin_commands(cmd);
  return cmd;
}

void submit_and_wait(const Device& device, VkCommandBuffer cmd) {
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkFence fence = create_fence(device);
  submit(device, cmd, {}, {}, fence);
  VK_CHECK(vkWaitForFences(device.device, 1, &fence, VK_TRUE, UINT64_MAX));
  vkDestroyFence(device.device, fence, nullptr);
  free_command_buffer(device, cmd);
}

void submit(const Device& device, VkCommandBuffer cmd, std::span<const SemaphoreSubmit> waits,
            std::span<const SemaphoreSubmit> signals, VkFence fence) {
  std::vector<VkSemaphoreSubmitInfo> wait_infos;
  std::vector<VkSemaphoreSubmitInfo> signal_infos;
  for (const SemaphoreSubmit& w : waits) wait_infos.push_back(semaphore_info(w));
  for (const SemaphoreSubmit& s : signals) signal_infos.push_back(semaphore_info(s));

  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  info.waitSemaphoreInfoCount = static_cast<uint32_t>(wait_infos.size());
  info.pWaitSemaphoreInfos = wait_infos.data();
  info.commandBufferInfoCount = 1;
  info.pCommandBufferInfos = &cmd_info;
  info.signalSemaphoreInfoCount = static_cast<uint32_t>(signal_infos.size());
  info.pSignalSemaphoreInfos = signal_infos.data();
  VK_CHECK(vkQueueSubmit2(device.queue, 1, &info, fence));
}

VkSemaphore create_binary_semaphore(const Device& device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device.device, &info, nullptr, &semaphore));
  return semaphore;
}

VkFence create_fence(const Device& device, bool signaled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signaled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device.device, &info, nullptr, &fence));
  return fence;
}

Timeline create_timeline(const Device& device, uint64_t initial_value) {
  VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
  type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
  type.initialValue = initial_value;
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  info.pNext = &type;
  Timeline timeline;
  timeline.value = initial_value;
  VK_CHECK(vkCreateSemaphore(device.device, &info, nullptr, &timeline.semaphore));
  return timeline;
}

void destroy_timeline(const Device& device, Timeline& timeline) {
  if (timeline.semaphore) vkDestroySemaphore(device.device, timeline.semaphore, nullptr);
  timeline = {};
}

uint64_t submit_signal_timeline(const Device& device, VkCommandBuffer cmd, Timeline& timeline,
                                std::span<const SemaphoreSubmit> waits, std::span<const SemaphoreSubmit> signals) {
  std::vector<SemaphoreSubmit> all_signals(signals.begin(), signals.end());
  all_signals.push_back({timeline.semaphore, ++timeline.value, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT});
  submit(device, cmd, waits, all_signals);
  return timeline.value;
}

bool wait_timeline(const Device& device, const Timeline& timeline, uint64_t value, uint64_t timeout_ns) {
  VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
  info.semaphoreCount = 1;
  info.pSemaphores = &timeline.semaphore;
  info.pValues = &value;
  const VkResult result = vkWaitSemaphores(device.device, &info, timeout_ns);
  if (result == VK_TIMEOUT) return false;
  VK_CHECK(result);
  return true;
}

uint64_t timeline_completed_value(const Device& device, const Timeline& timeline) {
  uint64_t value = 0;
  VK_CHECK(vkGetSemaphoreCounterValue(device.device, timeline.semaphore, &value));
  return value;
}

}  // namespace penumbra
