#pragma once
// The seam between the frame graph and a GPU API. FrameGraph::execute() calls,
// for one frame:
//
//   begin_frame(frame)
//   for each surviving pass, in order:
//     create_image/create_buffer   for transients first used here and not yet realized
//     (create_sharing_memory       for a memory group, all its objects at once)
//     barriers(pass, batch)        always, once, possibly with an empty batch
//     begin_pass(pass)             e.g. debug label + timestamp
//     <the pass's execute callback> records through the backend's context
//     end_pass(pass)
//   final_barriers(batch)          imported resources to their final state (e.g. Present)
//   end_frame()                    e.g. submit (and, when profiling, wait)
//   collect_timings(timings)       fill gpu_ms/gpu_clock where known
//   destroy_image/destroy_buffer   pool entries unused for N frames
//
// Physical objects are opaque uint64_t handles the backend chooses (a VkImage
// cast to uint64_t, or an index into its own table); 0 means "none".
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fg/compiled.h"
#include "fg/resources.h"
#include "fg/timing.h"

namespace penumbra::fg {

// One transient of a memory group (TransientPool::acquire_group): objects of
// different descriptions whose uses never overlap in the frames that use them.
struct SharedMemoryObject {
  bool is_image = true;
  ImageDesc image;    // valid if is_image
  BufferDesc buffer;  // valid if !is_image
  UseMask usage = 0;
  std::string_view debug_name;
};

class Backend {
 public:
  virtual ~Backend() = default;

  // Realize a transient. `usage` is the union of every use the frame makes of
  // it (Vulkan usage flags); `debug_name` is the resource that first needed it.
  virtual uint64_t create_image(const ImageDesc& desc, UseMask usage, std::string_view debug_name) = 0;
  virtual uint64_t create_buffer(const BufferDesc& desc, UseMask usage, std::string_view debug_name) = 0;
  // The pool no longer needs it. With frames in flight, defer the destruction
  // until the GPU is done with the frames that used it.
  virtual void destroy_image(uint64_t physical) = 0;
  virtual void destroy_buffer(uint64_t physical) = 0;
  // Realize a memory group: one allocation as large as the largest object
  // needs, every object bound at its start (the graph orders their uses and
  // puts a barrier between one's last and the next one's first). Returns a
  // handle per object; each is destroyed on its own (destroy_image/_buffer)
  // and the memory goes with the last. This default gives each its own
  // memory: a backend that cannot share loses only the saving.
  virtual std::vector<uint64_t> create_sharing_memory(std::span<const SharedMemoryObject> objects) {
    std::vector<uint64_t> physical;
    for (const SharedMemoryObject& o : objects)
      physical.push_back(o.is_image ? create_image(o.image, o.usage, o.debug_name)
                                    : create_buffer(o.buffer, o.usage, o.debug_name));
    return physical;
  }

  virtual void begin_frame(uint64_t /*frame_index*/) {}
  // The batch to record before `pass` (one vkCmdPipelineBarrier2). Each barrier
  // carries its physical handle.
  virtual void barriers(const CompiledPass& pass, std::span<const Barrier> batch) = 0;
  virtual void begin_pass(const CompiledPass& pass) = 0;
  virtual void end_pass(const CompiledPass& pass) = 0;
  virtual void final_barriers(std::span<const Barrier> batch) = 0;
  virtual void end_frame() {}

  // Fill gpu_ms and gpu_clock of this frame's passes (execution order, names
  // set). Called by execute() after end_frame() and again by
  // FrameGraph::collect_gpu_timings(). Leave GpuClock::None where unknown.
  virtual void collect_timings(std::span<PassTiming> /*timings*/) {}
};

}  // namespace penumbra::fg
