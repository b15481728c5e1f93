#pragma once
// VIR: V maps splatted from one point set (points::VirPoints: generation,
// culling, splat), the hybrid's raster meshes drawn beside them
// (hybrid_raster.h), and the resolve that traces every
// points::resolve_stride()-th pixel and fills in the rest (resolve_vir.glsl):
//
//   shadow_resolve_trace  depth + splat_maps (+ vir_raster_depth) → visibility at the traced grid
//   shadow_resolve        depth + visibility   → visibility blended between grid pixels that agree, + edge list
//   shadow_resolve_edges  depth + splat_maps   → visibility traced at the listed edges
//
// With VirSettings::sampling_view, also the sampling-rate view of view 0
// (the dissertation's Fig. 5.4), read back for tools.
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "shadows/hybrid_raster.h"
#include "shadows/raster_maps.h"
#include "shadows/shadow_technique.h"

namespace penumbra::fg_vulkan {
class VkPass;
}

namespace penumbra::render {

class VirShadows : public AreaShadowTechnique {
 public:
  // `maps` (the serial raster pipeline, for the sampling view's coverage) outlives this.
  static Result<std::unique_ptr<VirShadows>> create(Device& device, const RasterMaps& maps, uint32_t frames_in_flight);
  ~VirShadows() override;

  Status check(const ShadowSettings& settings) const override;
  // Also writes the hybrid's raster rectangle into the frame's resolve uniforms.
  ShadowMapSet add_maps(ShadowMapsFrame& frame) override;
  fg::ImageHandle add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) override;

  points::VirPoints& points() { return *vir_; }
  // How the last frame split its meshes between raster and points.
  const HybridPlan& hybrid_plan() const { return hybrid_->last_plan(); }
  // The sampling-rate view of the last frame in `slot`, once it has finished:
  // RGBA8, R x R, row 0 first; empty when that frame made none.
  std::vector<uint8_t> read_sampling_view(uint32_t slot, uint32_t* size) const;
  // `slot`'s frame makes none (called for every frame before its maps).
  void forget_sampling_view(uint32_t slot) { sampling_readbacks_.at(slot).read = false; }

  // Broken on purpose for the tests (RenderDebug), set each frame.
  bool raster_into_kept_maps = false;  // the hybrid's atomic form draws into the kept static maps themselves

 private:
  VirShadows(Device& device, const RasterMaps& maps) : device_(device), raster_maps_(maps) {}
  Status create_pipelines();
  fg::ImageHandle add_sampling_view(ShadowMapsFrame& frame, fg::ImageHandle counts);

  // The resolve's three forms (trace; blend between traced pixels and list
  // the rest; trace the listed), specialized for each stride, and with or
  // without the hybrid's raster depth maps, on first use.
  struct ResolvePipelines { VkPipeline trace = VK_NULL_HANDLE, fill = VK_NULL_HANDLE, edges = VK_NULL_HANDLE; };
  const ResolvePipelines& resolve_pipelines(uint32_t stride, bool raster_depth);
  struct ResolveResources { fg::ImageHandle depth, maps, raster_depth, visibility; fg::BufferHandle count, edges; };
  struct ResolveFrame {  // what the three forms' recording needs beside the pass's resources
    const ShadowSlotBuffers* slot = nullptr;
    uint32_t stride = 1, width = 0, height = 0;
    size_t view_count = 0;
    float blend_spread = 0.0f, same_surface = 0.0f;
  };
  enum class ResolveDispatch { Grid, Cells, Edges };  // the traced grid, its cells, the listed edges
  void record_resolve(const ResolveResources& d, const ResolveFrame& frame, const fg_vulkan::VkPass& ctx,
                      VkPipeline pipeline, ResolveDispatch dispatch) const;

  Device& device_;
  const RasterMaps& raster_maps_;
  std::unique_ptr<points::VirPoints> vir_;
  std::unique_ptr<HybridRaster> hybrid_;  // VIR's raster meshes
  // Bindings 0-5 as the other resolves' (5: the raster depth maps when there
  // are some), 6 and 7 the edge count and list; push constants VirResolvePush.
  DescriptorLayout resolve_descriptors_;
  VkPipelineLayout resolve_layout_ = VK_NULL_HANDLE;
  VkShaderModule resolve_shader_ = VK_NULL_HANDLE;         // the points' maps alone
  VkShaderModule resolve_raster_shader_ = VK_NULL_HANDLE;  // and the hybrid's raster depth maps
  std::map<std::pair<uint32_t, bool>, ResolvePipelines> resolve_;  // by stride, raster depth maps
  DescriptorLayout sampling_descriptors_;
  VkPipelineLayout sampling_layout_ = VK_NULL_HANDLE;
  VkPipeline sampling_view_ = VK_NULL_HANDLE;
  VkSampler nearest_ = VK_NULL_HANDLE;  // raw depths
  struct SamplingReadback {
    Buffer buffer;  // RGBA8, R x R, host-visible
    bool read = false;
    uint32_t size = 0;
  };
  std::vector<SamplingReadback> sampling_readbacks_;  // by frame slot
};

}  // namespace penumbra::render
