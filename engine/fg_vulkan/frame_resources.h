#pragma once
// What one frame's passes allocate and the backend frees, per frame slot:
// host-written data (uniforms, parameters) from an upload ring, and
// descriptor sets from a growing arena. Both are recycled when
// VulkanBackend::acquire_frame_slot hands the slot to a new frame (the GPU
// has finished the slot's last one), so a module asks for what this frame
// needs and keeps no per-slot buffers or pools of its own.
//
//   UploadSpan u = frame.upload(&uniforms, sizeof(uniforms));   // before the frame is submitted
//   buffer_descriptor(device, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, *u.buffer, u.offset, u.size);
//   bind_descriptors(..., frame.descriptors());                 // null with push descriptors
//
// A frame needing more than the slot's buffer holds gets another buffer for
// the rest (nothing already handed out moves); from the slot's next frame on
// one buffer of the combined size takes their place.
#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"

namespace penumbra::fg_vulkan {

// A piece of the upload ring: valid until the slot's next frame begins.
struct UploadSpan {
  const Buffer* buffer = nullptr;  // host-visible, coherent; bind it at `offset`, `size` bytes
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;          // where to write the bytes
  BufferRange range() const { return {buffer, offset, size}; }
};

class FrameResources {
 public:
  // `initial_bytes`: the slot buffer's first size.
  FrameResources(Device& device, VkDeviceSize initial_bytes = 64 * 1024);
  ~FrameResources();
  FrameResources(const FrameResources&) = delete;
  FrameResources& operator=(const FrameResources&) = delete;

  // `size` bytes aligned for any uniform or storage binding.
  UploadSpan allocate(VkDeviceSize size);
  // allocate(size) holding a copy of `data`.
  UploadSpan upload(const void* data, VkDeviceSize size);
  // The frame's descriptor arena (gpu/descriptors.h); null where the device
  // pushes descriptors and no layout needs an arena.
  DescriptorArena* descriptors() { return descriptors_.pools.empty() ? nullptr : &descriptors_; }

  // The slot's new frame: every span and set handed out before is free.
  void recycle();
  VkDeviceSize bytes_used() const { return used_; }           // this frame so far
  VkDeviceSize bytes_reserved() const { return reserved_; }   // the buffers behind the ring

 private:
  struct Chunk {
    std::unique_ptr<Buffer> buffer;  // stable address: imports and spans point at it
    VkDeviceSize head = 0;
  };
  Chunk make_chunk(VkDeviceSize size) const;

  Device& device_;
  VkDeviceSize alignment_ = 256;
  std::vector<Chunk> chunks_;  // the slot's buffer, then any a frame overflowed into
  VkDeviceSize used_ = 0, reserved_ = 0;
  DescriptorArena descriptors_;
};

}  // namespace penumbra::fg_vulkan
