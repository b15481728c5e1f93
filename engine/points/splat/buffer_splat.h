#pragma once
// The compute splat into a storage buffer instead of the r32ui image array
// (VirSettings::splat_buffer), the other side of the splat-layout A/B:
//
//   vir_clear_maps      → splat_buffer    (fill with +inf)
//     or vir_copy_static_maps  kept static maps → splat_buffer
//   vir_splat           points + views → splat_buffer   (vir_splat_buffer.comp)
//   vir_buffer_to_maps  splat_buffer → splat_maps       (the image the resolve and
//                                                         the raster meshes use)
//
// The buffer is layer-major and tightly packed, depth[(layer * R + y) * R + x],
// which is what one vkCmdCopyBufferToImage reads. One binding may not exceed
// maxStorageBufferRange (128 MiB on lavapipe: 32 layers at 1024^2), so the
// buffer is bound as up to PENUMBRA_SPLAT_BUFFER_CHUNKS ranges of whole layers.
// It is not a graph transient for that reason (the graph's buffers are bound
// whole): one buffer per frame slot, imported each frame with no state to keep
// (it is filled or copied over first, and the slot's last frame has finished).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "points/splat/splat_pipelines.h"
#include "shared/point_types.h"

namespace penumbra::points {

// One point set as the splat reads it.
struct SplatSource {
  fg::BufferHandle counters, points;  // the graph's versions (read)
  const Buffer* counter_buffer = nullptr;  // the indirect dispatch arguments live here
  DescriptorWrite points_binding;     // binding 2: the splatted level's points
  glm::vec3 offset{0.0f};             // set origin minus this frame's camera
};

class BufferSplat {
 public:
  static Result<std::unique_ptr<BufferSplat>> create(Device& device, uint32_t frames_in_flight);
  ~BufferSplat();
  BufferSplat(const BufferSplat&) = delete;
  BufferSplat& operator=(const BufferSplat&) = delete;

  // Layers per binding at resolution R, and whether V layers fit the bindings there.
  uint32_t layers_per_chunk(uint32_t resolution) const;
  bool fits(uint32_t views, uint32_t resolution) const;

  // The passes above; `start` holds the maps the splat starts from (the kept
  // static maps), else they start empty. `group` views per traversal of the
  // points (the serial and partial methods), `base` the frame's push constants,
  // `read_first` the splat's form (points/splat/splat_pipelines.h).
  fg::ImageHandle add_passes(fg::FrameGraph& graph, uint32_t slot, const std::vector<SplatSource>& sources,
                             std::optional<fg::ImageHandle> start, const fg::ImageDesc& maps_desc, uint32_t group,
                             const shader::SplatPush& base, const BufferRange& views, DescriptorArena* arena,
                             bool read_first);

 private:
  explicit BufferSplat(Device& device) : device_(device) {}
  // The slot's buffer, made (again) when the maps need another size.
  const Buffer& buffer_for(uint32_t slot, uint64_t bytes, uint64_t chunk_bytes);

  Device& device_;
  std::vector<Buffer> buffers_;  // one per frame slot
  DescriptorLayout descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  SplatPipelines pipelines_;
};

}  // namespace penumbra::points
