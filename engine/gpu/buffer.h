#pragma once
// Buffers: one VkDeviceMemory per buffer. That is wasteful on drivers with a
// low maxMemoryAllocationCount (4096 is the spec minimum) but the engine
// creates tens of buffers, not thousands; a sub-allocator can replace it
// behind these functions if that changes.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "gpu/device.h"
#include "gpu/memory.h"

namespace penumbra {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  Allocation memory;  // counted in Device::memory_use
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped when host visible (coherent memory), else null
};

// Part of a buffer bound on its own: a piece of the frame's upload ring
// (fg_vulkan/frame_resources.h).
struct BufferRange {
  const Buffer* buffer = nullptr;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;  // bytes from offset
};

// The index of a memory type in `type_bits` with all of `required` flags;
// asserts when there is none (no conformant driver lacks the combinations used here).
uint32_t find_memory_type(const Device& device, uint32_t type_bits, VkMemoryPropertyFlags required);

// Error when a buffer of `size` with `usage` breaks a device limit:
// maxBufferSize, or maxStorageBufferRange for storage buffers. A storage
// buffer is bound whole unless `binding_range` says how much of it one
// descriptor binds at most (a buffer of several ranges may then be larger).
// For sizes that come from user input; create_buffer asserts the same.
Status check_buffer_limits(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                           VkDeviceSize binding_range = 0);

// host_visible: HOST_VISIBLE|HOST_COHERENT and mapped; else DEVICE_LOCAL.
// Size 0 or a size past a limit is a programmer error (asserts, naming the limit).
Buffer create_buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible,
                     VkDeviceSize binding_range = 0);
// A device-local buffer without memory (Buffer::memory stays empty), for
// memory it shares with others (fg's memory groups); destroy_buffer then
// frees no memory: the sharer owns it.
Buffer create_unbound_buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);
void destroy_buffer(const Device& device, Buffer& buffer);

// Copies `size` bytes into `buffer` at `offset`: memcpy when mapped, else
// through a staging buffer (needs TRANSFER_DST usage). Blocks until done.
void upload_buffer(const Device& device, const Buffer& buffer, const void* data, VkDeviceSize size,
                   VkDeviceSize offset = 0);

// The whole buffer's contents after all work submitted so far has finished:
// waits for the queue, makes device writes visible to the host and copies
// (through staging unless mapped; needs TRANSFER_SRC usage then).
std::vector<uint8_t> read_buffer(const Device& device, const Buffer& buffer);

}  // namespace penumbra
