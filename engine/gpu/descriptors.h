#pragma once
// Descriptor set layouts and binding resources to shaders. Where the device
// has VK_KHR_push_descriptor, bind_descriptors pushes the writes straight into
// the command buffer (no pools, no sets to track). Elsewhere it allocates a
// set from a DescriptorArena, a plain pool that the caller keeps one of per
// frame in flight and resets once that frame's work has finished.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/device.h"

namespace penumbra {

struct Buffer;

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  VkShaderStageFlags stages = VK_SHADER_STAGE_ALL;
  uint32_t count = 1;
};

struct DescriptorLayout {
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  bool pushed = false;  // made for vkCmdPushDescriptorSetKHR
  std::vector<DescriptorBinding> bindings;  // as created
};

// allow_push: bind this set with push descriptors when the device has them.
// Only one set of a pipeline layout may be pushed; pass false for the others.
DescriptorLayout create_descriptor_layout(const Device& device, std::span<const DescriptorBinding> bindings,
                                          bool allow_push = true);
void destroy_descriptor_layout(const Device& device, DescriptorLayout& layout);

// One resource for one binding (array element `array_element`).
struct DescriptorWrite {
  uint32_t binding = 0;
  uint32_t array_element = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  VkDescriptorBufferInfo buffer{};  // buffer types
  VkDescriptorImageInfo image{};    // image and sampler types
};

// Asserts the range fits maxStorageBufferRange / maxUniformBufferRange.
DescriptorWrite buffer_descriptor(const Device& device, uint32_t binding, VkDescriptorType type, const Buffer& buffer,
                                  VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
inline DescriptorWrite buffer_descriptor(const Device& device, uint32_t binding, VkDescriptorType type,
                                         const BufferRange& range) {
  return buffer_descriptor(device, binding, type, *range.buffer, range.offset, range.size);
}
DescriptorWrite image_descriptor(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout,
                                 VkSampler sampler = VK_NULL_HANDLE);

// Pools of `max_sets` sets each: when one is full the next is used (made on
// first need), so an arena never runs out; a reset frees every set and keeps
// the pools for the next frame.
//
// A pass may write only the bindings it uses of a layout others share. A
// pushed set leaves the rest alone; an allocated set would hold garbage
// there, which some drivers read at bind time (lavapipe crashes), so the
// arena's sets get the bindings a pass leaves out pointed at small
// placeholders (a buffer, a 1x1 image in GENERAL layout, a sampler).
struct DescriptorPlaceholders;
struct DescriptorArena {
  std::vector<VkDescriptorPool> pools;
  size_t current = 0;  // the pool allocations come from
  uint32_t max_sets = 0;
  std::shared_ptr<DescriptorPlaceholders> placeholders;
};

DescriptorArena create_descriptor_arena(const Device& device, uint32_t max_sets = 256);
// Frees every set from the arena: only once the GPU is done with them.
void reset_descriptor_arena(const Device& device, DescriptorArena& arena);
void destroy_descriptor_arena(const Device& device, DescriptorArena& arena);

VkDescriptorSet allocate_descriptor_set(const Device& device, DescriptorArena& arena, const DescriptorLayout& layout);
void write_descriptor_set(const Device& device, VkDescriptorSet set, std::span<const DescriptorWrite> writes);

// Pushes (layout.pushed) or allocates from `arena`, writes and binds set
// number `set` of `pipeline_layout`. `arena` may be null only for pushed layouts.
void bind_descriptors(const Device& device, VkCommandBuffer cmd, VkPipelineBindPoint bind_point,
                      VkPipelineLayout pipeline_layout, uint32_t set, const DescriptorLayout& layout,
                      std::span<const DescriptorWrite> writes, DescriptorArena* arena);

}  // namespace penumbra
