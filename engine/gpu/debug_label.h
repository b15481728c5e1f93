#pragma once
// Debug-utils labels and object names, for validation messages and capture
// tools (RenderDoc). Entry points come from vkGetInstanceProcAddr at device
// creation; without VK_EXT_debug_utils every function here does nothing.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>

#include "gpu/device.h"

namespace penumbra {

void begin_label(const Device& device, VkCommandBuffer cmd, const char* name,
                 std::array<float, 4> color = {0.0f, 0.0f, 0.0f, 0.0f});
void end_label(const Device& device, VkCommandBuffer cmd);
void insert_label(const Device& device, VkCommandBuffer cmd, const char* name);

// Begins a label now and ends it when the scope closes.
class ScopedLabel {
 public:
  ScopedLabel(const Device& device, VkCommandBuffer cmd, const char* name) : device_(device), cmd_(cmd) {
    begin_label(device_, cmd_, name);
  }
  ~ScopedLabel() { end_label(device_, cmd_); }
  ScopedLabel(const ScopedLabel&) = delete;
  ScopedLabel& operator=(const ScopedLabel&) = delete;

 private:
  const Device& device_;
  VkCommandBuffer cmd_;
};

void set_object_name(const Device& device, VkObjectType type, uint64_t handle, const char* name);

// name_object(device, buffer.buffer, "points"). One overload per handle type:
// on 64-bit builds every Vulkan handle is a distinct pointer type.
static_assert(sizeof(void*) == 8, "name_object overloads need distinct (64-bit) handle types");
#define PENUMBRA_NAME_OBJECT(Handle, type)                                        \
  inline void name_object(const Device& device, Handle handle, const char* name) { \
    set_object_name(device, type, reinterpret_cast<uint64_t>(handle), name);      \
  }
PENUMBRA_NAME_OBJECT(VkBuffer, VK_OBJECT_TYPE_BUFFER)
PENUMBRA_NAME_OBJECT(VkImage, VK_OBJECT_TYPE_IMAGE)
PENUMBRA_NAME_OBJECT(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
PENUMBRA_NAME_OBJECT(VkPipeline, VK_OBJECT_TYPE_PIPELINE)
PENUMBRA_NAME_OBJECT(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
PENUMBRA_NAME_OBJECT(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
PENUMBRA_NAME_OBJECT(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
PENUMBRA_NAME_OBJECT(VkCommandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER)
PENUMBRA_NAME_OBJECT(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL)
PENUMBRA_NAME_OBJECT(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE)
PENUMBRA_NAME_OBJECT(VkFence, VK_OBJECT_TYPE_FENCE)
PENUMBRA_NAME_OBJECT(VkSampler, VK_OBJECT_TYPE_SAMPLER)
PENUMBRA_NAME_OBJECT(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
#undef PENUMBRA_NAME_OBJECT

}  // namespace penumbra
