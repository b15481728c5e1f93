#pragma once
// VIR's sampling-rate view (the dissertation's Fig. 5.4; VirSettings::
// sampling_view): light-sample view 0 coloured by how many points its
// texels received (vir_sampling_count) within the coverage of view 0
// rasterized: in mode 1 black one, red none (undersampled), cyan two or more
// (oversampled), white no surface, yellow points outside the coverage; in
// mode 2 a ramp of the count (shaders/points/vir_sampling_view.comp).
// A debug view or a capture reads it (frame/frame_capture.h); nothing else
// does, so the graph culls it otherwise.
#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"

namespace penumbra::points {

class SamplingView {
 public:
  static Result<std::unique_ptr<SamplingView>> create(Device& device);
  ~SamplingView();
  SamplingView(const SamplingView&) = delete;
  SamplingView& operator=(const SamplingView&) = delete;

  // `counts`: points per texel of view 0 (r32ui); `coverage`: view 0
  // rasterized (D32), both resolution^2; `mode` is VirSettings::sampling_view.
  // Returns the view (RGBA8, resolution^2) of pass `vir_sampling_view`.
  fg::ImageHandle add_pass(fg::FrameGraph& graph, fg::ImageHandle counts, fg::ImageHandle coverage, uint32_t mode,
                           uint32_t resolution, DescriptorArena* arena);

 private:
  explicit SamplingView(Device& device) : device_(device) {}
  Device& device_;
  DescriptorLayout descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkSampler nearest_ = VK_NULL_HANDLE;
};

}  // namespace penumbra::points
