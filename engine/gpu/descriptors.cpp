#include "gpu/descriptors.h"

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "gpu/barrier.h"
#include "gpu/buffer.h"
#include "gpu/commands.h"
#include "gpu/image.h"
#include "gpu/vk_check.h"

namespace penumbra {

struct DescriptorPlaceholders {
  const Device* device = nullptr;
  Buffer buffer;
  Image image;
  VkSampler sampler = VK_NULL_HANDLE;
  ~DescriptorPlaceholders() {
    destroy_buffer(*device, buffer);
    destroy_image(*device, image);
    vkDestroySampler(device->device, sampler, nullptr);
  }
};

namespace {

std::shared_ptr<DescriptorPlaceholders> create_placeholders(const Device& device) {
  auto p = std::make_shared<DescriptorPlaceholders>();
  p->device = &device;
  p->buffer = create_buffer(device, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false);
  ImageCreateInfo info;
  info.format = VK_FORMAT_R32_SFLOAT;
  info.extent = {1, 1};
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
  p->image = create_image(device, info);
  VkCommandBuffer cmd = begin_one_time_commands(device);
  const VkImageMemoryBarrier2 to_general =
      image_barrier(p->image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                    VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_READ_BIT);
  pipeline_barrier(cmd, std::span(&to_general, 1));
  submit_and_wait(device, cmd);
  p->sampler = create_sampler(device, VK_FILTER_NEAREST, false);
  return p;
}

// `writes`, and a placeholder for every binding element of `layout` they leave out.
std::vector<DescriptorWrite> with_placeholders(const DescriptorLayout& layout, std::span<const DescriptorWrite> writes,
                                               const DescriptorPlaceholders& p) {
  std::vector<DescriptorWrite> all(writes.begin(), writes.end());
  for (const DescriptorBinding& b : layout.bindings)
    for (uint32_t element = 0; element < b.count; ++element) {
      const bool written = std::any_of(writes.begin(), writes.end(), [&](const DescriptorWrite& w) {
        return w.binding == b.binding && w.array_element == element;
      });
      if (written) continue;
      DescriptorWrite w;
      w.binding = b.binding;
      w.array_element = element;
      w.type = b.type;
      w.buffer = {p.buffer.buffer, 0, VK_WHOLE_SIZE};
      const bool sampler = b.type == VK_DESCRIPTOR_TYPE_SAMPLER || b.type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.image = {sampler ? p.sampler : VK_NULL_HANDLE,
                 b.type == VK_DESCRIPTOR_TYPE_SAMPLER ? VK_NULL_HANDLE : p.image.view, VK_IMAGE_LAYOUT_GENERAL};
      all.push_back(w);
    }
  return all;
}

bool is_buffer_type(VkDescriptorType type) {
  return type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER || type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ||
         type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC || type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
}

std::vector<VkWriteDescriptorSet> to_vk_writes(VkDescriptorSet set, std::span<const DescriptorWrite> writes) {
  std::vector<VkWriteDescriptorSet> vk_writes;
  vk_writes.reserve(writes.size());
  for (const DescriptorWrite& w : writes) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;  // ignored when pushed
    write.dstBinding = w.binding;
    write.dstArrayElement = w.array_element;
    write.descriptorCount = 1;
    write.descriptorType = w.type;
    if (is_buffer_type(w.type)) write.pBufferInfo = &w.buffer;
    else write.pImageInfo = &w.image;
    vk_writes.push_back(write);
  }
  return vk_writes;
}

}  // namespace

DescriptorLayout create_descriptor_layout(const Device& device, std::span<const DescriptorBinding> bindings,
                                          bool allow_push) {
  std::vector<VkDescriptorSetLayoutBinding> vk_bindings;
  for (const DescriptorBinding& b : bindings)
    vk_bindings.push_back({b.binding, b.type, b.count, b.stages, nullptr});
  DescriptorLayout layout;
  layout.pushed = allow_push && device.extensions.push_descriptor;
  layout.bindings.assign(bindings.begin(), bindings.end());
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  if (layout.pushed) info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  info.bindingCount = static_cast<uint32_t>(vk_bindings.size());
  info.pBindings = vk_bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device.device, &info, nullptr, &layout.layout));
  return layout;
}

void destroy_descriptor_layout(const Device& device, DescriptorLayout& layout) {
  if (layout.layout) vkDestroyDescriptorSetLayout(device.device, layout.layout, nullptr);
  layout = {};
}

DescriptorWrite buffer_descriptor(const Device& device, uint32_t binding, VkDescriptorType type, const Buffer& buffer,
                                  VkDeviceSize offset, VkDeviceSize range) {
  PENUMBRA_ASSERT(is_buffer_type(type), "buffer_descriptor: descriptor type " + std::to_string(type) + " is not a buffer type");
  PENUMBRA_ASSERT(offset < buffer.size, "buffer_descriptor: offset past the end of the buffer");
  const VkDeviceSize bound = range == VK_WHOLE_SIZE ? buffer.size - offset : range;
  const bool storage = type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER || type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC;
  const uint32_t limit = storage ? device.limits.maxStorageBufferRange : device.limits.maxUniformBufferRange;
  PENUMBRA_ASSERT(bound <= limit, "buffer_descriptor: binding " + std::to_string(binding) + " range of " +
                                      std::to_string(bound) + " bytes exceeds " +
                                      (storage ? "maxStorageBufferRange (" : "maxUniformBufferRange (") +
                                      std::to_string(limit) + ")");
  DescriptorWrite write;
  write.binding = binding;
  write.type = type;
  write.buffer = {buffer.buffer, offset, bound};
  return write;
}

DescriptorWrite image_descriptor(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout,
                                 VkSampler sampler) {
  DescriptorWrite write;
  write.binding = binding;
  write.type = type;
  write.image = {sampler, view, layout};
  return write;
}

namespace {

VkDescriptorPool create_pool(const Device& device, uint32_t max_sets) {
  // Room for a handful of each common type per set; the engine's sets are small.
  const uint32_t per_type = max_sets * 8;
  const VkDescriptorPoolSize sizes[] = {
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, per_type},         {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, per_type},
      {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, per_type},          {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, per_type},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, per_type}, {VK_DESCRIPTOR_TYPE_SAMPLER, per_type},
  };
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = max_sets;
  info.poolSizeCount = static_cast<uint32_t>(std::size(sizes));
  info.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device.device, &info, nullptr, &pool));
  return pool;
}

}  // namespace

DescriptorArena create_descriptor_arena(const Device& device, uint32_t max_sets) {
  PENUMBRA_ASSERT(max_sets > 0, "create_descriptor_arena: max_sets is 0");
  DescriptorArena arena;
  arena.max_sets = max_sets;
  arena.pools.push_back(create_pool(device, max_sets));
  arena.placeholders = create_placeholders(device);
  return arena;
}

void reset_descriptor_arena(const Device& device, DescriptorArena& arena) {
  for (VkDescriptorPool pool : arena.pools) VK_CHECK(vkResetDescriptorPool(device.device, pool, 0));
  arena.current = 0;
}

void destroy_descriptor_arena(const Device& device, DescriptorArena& arena) {
  for (VkDescriptorPool pool : arena.pools) vkDestroyDescriptorPool(device.device, pool, nullptr);
  arena = {};
}

VkDescriptorSet allocate_descriptor_set(const Device& device, DescriptorArena& arena, const DescriptorLayout& layout) {
  PENUMBRA_ASSERT(!layout.pushed, "allocate_descriptor_set: the layout was made for push descriptors");
  PENUMBRA_ASSERT(!arena.pools.empty(), "allocate_descriptor_set: the arena was not created");
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout.layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  for (;;) {
    info.descriptorPool = arena.pools[arena.current];
    const VkResult result = vkAllocateDescriptorSets(device.device, &info, &set);
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL) {
      VK_CHECK(result);
      return set;
    }
    // This pool is full: the next one, made the first time it is needed.
    if (++arena.current == arena.pools.size()) arena.pools.push_back(create_pool(device, arena.max_sets));
  }
}

void write_descriptor_set(const Device& device, VkDescriptorSet set, std::span<const DescriptorWrite> writes) {
  std::vector<VkWriteDescriptorSet> vk_writes = to_vk_writes(set, writes);
  vkUpdateDescriptorSets(device.device, static_cast<uint32_t>(vk_writes.size()), vk_writes.data(), 0, nullptr);
}

void bind_descriptors(const Device& device, VkCommandBuffer cmd, VkPipelineBindPoint bind_point,
                      VkPipelineLayout pipeline_layout, uint32_t set, const DescriptorLayout& layout,
                      std::span<const DescriptorWrite> writes, DescriptorArena* arena) {
  if (layout.pushed) {
    std::vector<VkWriteDescriptorSet> vk_writes = to_vk_writes(VK_NULL_HANDLE, writes);
    device.fn.cmd_push_descriptor_set(cmd, bind_point, pipeline_layout, set, static_cast<uint32_t>(vk_writes.size()),
                                      vk_writes.data());
    return;
  }
  PENUMBRA_ASSERT(arena, "bind_descriptors: this layout is not pushed, so it needs a DescriptorArena");
  VkDescriptorSet descriptor_set = allocate_descriptor_set(device, *arena, layout);
  write_descriptor_set(device, descriptor_set, with_placeholders(layout, writes, *arena->placeholders));
  vkCmdBindDescriptorSets(cmd, bind_point, pipeline_layout, set, 1, &descriptor_set, 0, nullptr);
}

}  // namespace penumbra
