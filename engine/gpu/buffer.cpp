#include "gpu/buffer.h"

#include <algorithm>
#include <cstring>

#include "gpu/barrier.h"
#include "gpu/commands.h"
#include "gpu/vk_check.h"

namespace penumbra {

uint32_t find_memory_type(const Device& device, uint32_t type_bits, VkMemoryPropertyFlags required) {
  const VkPhysicalDeviceMemoryProperties& memory = device.memory_properties;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & required) == required) return i;
  PENUMBRA_ASSERT(false, "no memory type with property flags " + std::to_string(required) + " in type bits " +
                             std::to_string(type_bits));
  return 0;
}

Status check_buffer_limits(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                           VkDeviceSize binding_range) {
  const DeviceLimits& limits = device.limits;
  if (size == 0) return Error{"buffer size is 0"};
  if (limits.maxBufferSize && size > limits.maxBufferSize)
    return Error{"buffer of " + std::to_string(size) + " bytes exceeds maxBufferSize (" +
                 std::to_string(limits.maxBufferSize) + ")"};
  const VkDeviceSize bound = binding_range ? std::min(binding_range, size) : size;
  if ((usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) && bound > limits.maxStorageBufferRange)
    return Error{"storage buffer binding of " + std::to_string(bound) + " bytes exceeds maxStorageBufferRange (" +
                 std::to_string(limits.maxStorageBufferRange) + " bytes); split it or use an image array"};
  return Ok{};
}

namespace {

Buffer create_buffer_object(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                            VkDeviceSize binding_range) {
  Status fits = check_buffer_limits(device, size, usage, binding_range);
  PENUMBRA_ASSERT(fits.ok(), "create_buffer: " + fits.error().message);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  Buffer buffer;
  buffer.size = size;
  VK_CHECK(vkCreateBuffer(device.device, &info, nullptr, &buffer.buffer));
  return buffer;
}

}  // namespace

Buffer create_unbound_buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) {
  PENUMBRA_ASSERT(!(usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT),
                  "create_unbound_buffer: addressed buffers need memory of their own");
  return create_buffer_object(device, size, usage, 0);
}

Buffer create_buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible,
                     VkDeviceSize binding_range) {
  Buffer buffer = create_buffer_object(device, size, usage, binding_range);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device.device, buffer.buffer, &requirements);
  const VkMemoryPropertyFlags flags = host_visible
                                          ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                          : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  // Buffers whose address shaders take need memory allocated for it.
  VkMemoryAllocateFlagsInfo address{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  const bool addressed = usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  if (addressed) {
    PENUMBRA_ASSERT(device.features.vulkan12.bufferDeviceAddress, "create_buffer: bufferDeviceAddress is not enabled");
    address.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  }
  buffer.memory = allocate_memory(device, requirements, flags, addressed ? &address : nullptr);
  VK_CHECK(vkBindBufferMemory(device.device, buffer.buffer, buffer.memory.memory, 0));
  if (host_visible) VK_CHECK(vkMapMemory(device.device, buffer.memory.memory, 0, size, 0, &buffer.mapped));
  return buffer;
}

void destroy_buffer(const Device& device, Buffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(device.device, buffer.buffer, nullptr);
  free_memory(device, buffer.memory);
  buffer = {};
}

void upload_buffer(const Device& device, const Buffer& buffer, const void* data, VkDeviceSize size,
                   VkDeviceSize offset) {
  PENUMBRA_ASSERT(offset + size <= buffer.size, "upload_buffer: " + std::to_string(size) + " bytes at offset " +
                                                    std::to_string(offset) + " overrun a buffer of " +
                                                    std::to_string(buffer.size));
  if (size == 0) return;
  if (buffer.mapped) {
    // Coherent memory: the write is visible to the device at the next submit.
    std::memcpy(static_cast<uint8_t*>(buffer.mapped) + offset, data, size);
    return;
  }
  Buffer staging = create_buffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging.mapped, data, size);
  VkCommandBuffer cmd = begin_one_time_commands(device);
  VkBufferCopy region{0, offset, size};
  vkCmdCopyBuffer(cmd, staging.buffer, buffer.buffer, 1, &region);
  // Later submissions' reads wait on this copy.
  VkMemoryBarrier2 after = memory_barrier(VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                          VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                          VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
  pipeline_barrier(cmd, {}, {}, {&after, 1});
  submit_and_wait(device, cmd);
  destroy_buffer(device, staging);
}

std::vector<uint8_t> read_buffer(const Device& device, const Buffer& buffer) {
  std::vector<uint8_t> bytes(buffer.size);
  // A fence wait makes device writes available but not visible to the host;
  // that takes a barrier with HOST_READ as its destination.
  VkMemoryBarrier2 to_host = memory_barrier(VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  VkCommandBuffer cmd = begin_one_time_commands(device);
  if (buffer.mapped) {
    pipeline_barrier(cmd, {}, {}, {&to_host, 1});
    submit_and_wait(device, cmd);
    std::memcpy(bytes.data(), buffer.mapped, bytes.size());
    return bytes;
  }
  Buffer staging = create_buffer(device, buffer.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  VkMemoryBarrier2 before = memory_barrier(VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                                           VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  pipeline_barrier(cmd, {}, {}, {&before, 1});
  VkBufferCopy region{0, 0, buffer.size};
  vkCmdCopyBuffer(cmd, buffer.buffer, staging.buffer, 1, &region);
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  pipeline_barrier(cmd, {}, {}, {&to_host, 1});
  submit_and_wait(device, cmd);
  std::memcpy(bytes.data(), staging.mapped, bytes.size());
  destroy_buffer(device, staging);
  return bytes;
}

}  // namespace penumbra
