#include "fg_vulkan/frame_resources.h"

#include <algorithm>
#include <cstring>

#include "core/assert.h"
#include "gpu/debug_label.h"

namespace penumbra::fg_vulkan {
namespace {

constexpr VkBufferUsageFlags kUploadUsage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

}  // namespace

FrameResources::FrameResources(Device& device, VkDeviceSize initial_bytes) : device_(device) {
  alignment_ = std::max<VkDeviceSize>({16, device.limits.minUniformBufferOffsetAlignment,
                                       device.limits.minStorageBufferOffsetAlignment});
  chunks_.push_back(make_chunk(align_up(std::max<VkDeviceSize>(initial_bytes, alignment_), alignment_)));
  reserved_ = chunks_.front().buffer->size;
  // Without push descriptors every layout allocates its sets here.
  if (!device.extensions.push_descriptor) descriptors_ = create_descriptor_arena(device, 64);
}

FrameResources::~FrameResources() {
  for (Chunk& chunk : chunks_) destroy_buffer(device_, *chunk.buffer);
  destroy_descriptor_arena(device_, descriptors_);
}

FrameResources::Chunk FrameResources::make_chunk(VkDeviceSize size) const {
  Chunk chunk;
  chunk.buffer = std::make_unique<Buffer>(create_buffer(device_, size, kUploadUsage, true));
  name_object(device_, chunk.buffer->buffer, "frame_uploads");
  return chunk;
}

UploadSpan FrameResources::allocate(VkDeviceSize size) {
  PENUMBRA_ASSERT(size > 0, "FrameResources::allocate: size 0");
  const VkDeviceSize rounded = align_up(size, alignment_);
  Chunk* chunk = &chunks_.back();
  if (chunk->head + rounded > chunk->buffer->size) {
    // Overflow: another buffer for the rest of this frame, twice what the
    // ring held, so a growing frame needs few of them.
    chunks_.push_back(make_chunk(std::max(rounded, 2 * reserved_)));
    reserved_ += chunks_.back().buffer->size;
    chunk = &chunks_.back();
  }
  UploadSpan span{chunk->buffer.get(), chunk->head, size, static_cast<uint8_t*>(chunk->buffer->mapped) + chunk->head};
  chunk->head += rounded;
  used_ += rounded;
  return span;
}

UploadSpan FrameResources::upload(const void* data, VkDeviceSize size) {
  const UploadSpan span = allocate(size);
  std::memcpy(span.mapped, data, size);
  return span;
}

void FrameResources::recycle() {
  if (chunks_.size() > 1) {
    // The last frame overflowed: one buffer of the combined size from now on.
    VkDeviceSize total = 0;
    for (Chunk& chunk : chunks_) {
      total += chunk.buffer->size;
      destroy_buffer(device_, *chunk.buffer);
    }
    chunks_.clear();
    chunks_.push_back(make_chunk(total));
  }
  chunks_.front().head = 0;
  used_ = 0;
  reserved_ = chunks_.front().buffer->size;
  if (!descriptors_.pools.empty()) reset_descriptor_arena(device_, descriptors_);
}

}  // namespace penumbra::fg_vulkan
