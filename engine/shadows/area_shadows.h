#pragma once
// The area light's shadow passes (docs/ARCHITECTURE.md, "Area-light shadows"):
//
//   mvr_shadow_maps   meshes + V views           → shadow_maps (V layers)   MVR: one depth-only render pass per view
//   mvr_layered       meshes + V views           → shadow_maps (V layers)   one pass, geometry shader picks the layer
//   mvr_multiview     meshes + V views           → shadow_maps (V layers)   one multiview pass (V <= the device's limit)
//   pcss_shadow_map   meshes + the centre view   → shadow_maps (1 layer)
//   shadow_resolve    depth + shadow_maps        → visibility (R32F, one texel per pixel)
//
// VIR's maps come from points::VirPoints (vir_points.h) and, with the
// hybrid, the raster meshes after them (hybrid_raster.h: vir_raster_meshes).
//
// VIR's resolve traces only every points::resolve_stride()-th pixel in x and
// y (every third at 540 lines) when the stride is above 1, and fills in the
// rest (resolve_vir.glsl):
//
//   shadow_resolve_trace  depth + splat_maps (+ vir_raster_depth) → visibility at the traced grid
//   shadow_resolve        depth + visibility   → visibility blended between grid pixels that agree, + edge list
//   shadow_resolve_edges  depth + splat_maps   → visibility traced at the listed edges
//
// The shadow-map array (V x R x R depth texels, the large allocation) is a
// transient of the graph, so it exists only in frames whose shadow passes
// survive culling, and the pool reuses its memory from frame to frame.
// `shade` reads the visibility image; when the technique is Off nobody does,
// and the graph culls every pass here (the MVR ones are added, to show what
// was skipped) and allocates nothing for them.
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "render/components.h"
#include "render/debug_view.h"
#include "shadows/hybrid_raster.h"
#include "render/scene_inputs.h"
#include "points/vir_points.h"

namespace penumbra::fg_vulkan {
class VkPass;
}

namespace penumbra::render {

class AreaShadows {
 public:
  // `draw_layout` is the renderer's pipeline layout (its set 0 has the views
  // storage buffer at binding 2; push constants are DrawPushConstants).
  static Result<std::unique_ptr<AreaShadows>> create(Device& device, VkPipelineLayout draw_layout,
                                                     const DescriptorLayout& draw_descriptors,
                                                     uint32_t frames_in_flight);
  ~AreaShadows();
  AreaShadows(const AreaShadows&) = delete;
  AreaShadows& operator=(const AreaShadows&) = delete;

  // Error when V x R x R does not fit the device (array layers, 2D size).
  Status check_settings(const ShadowSettings& settings) const;

  // The technique's maps this frame: VIR's splatted maps (and the hybrid's
  // raster depth maps, when it has them), or the rasterized V (PCSS: 1) maps.
  struct Maps {
    HybridRaster::Maps maps;  // .points: the map array every technique has
    bool vir = false;
  };
  // Adds the technique's map passes (MVR's for Off, culled when nothing
  // resolves them): the shadow_maps system's work. `triangles` are the draws
  // as VIR's point generation reads them; `width` x `height` the frame's.
  Maps add_maps(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot, const SceneInputs& scene,
                uint32_t width, uint32_t height, const DrawScene& draw, std::span<const points::TriangleDraw> triangles,
                bool readback_maps = false);
  // Adds the resolve of `maps` into a visibility image of the camera's
  // pixels (the shadow_resolve system's work); after add_maps in the same frame.
  fg::ImageHandle add_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot, fg::ImageHandle depth,
                              const Maps& maps, uint32_t width, uint32_t height);
  // The images of the frame add_maps last built that a debug view can
  // show (render/debug_view.h); the visibility is the caller's.
  const DebugSources& debug_sources() const { return debug_sources_; }
  // The maps of the last frame in `slot` that read them back, once it has
  // finished: V x R x R depths, layer-major, row 0 first. Empty texels are
  // 1.0 for rasterized maps and +inf for splatted ones (VIR).
  std::vector<float> read_maps(uint32_t slot) const;
  // VIR's sampling-rate view of view 0 (VirSettings::sampling_view) of the
  // last frame in `slot`, once it has finished: RGBA8, R x R, row 0 first;
  // empty when that frame made none.
  std::vector<uint8_t> read_sampling_view(uint32_t slot, uint32_t* size) const;
  points::VirPoints& vir() { return *vir_; }
  // How the last VIR frame split its meshes between raster and points.
  const HybridPlan& hybrid_plan() const { return hybrid_->last_plan(); }

  // The views buffer of `slot` (the raster pipelines bind it at binding 2).
  const Buffer& views_buffer(uint32_t slot) const { return slots_.at(slot).views; }

  // Broken on purpose for the tests (RenderDebug), set by the renderer each frame.
  struct TestHooks {
    bool raster_into_kept_maps = false;  // the hybrid's atomic form draws into the kept static maps themselves
  } test_hooks;

 private:
  DebugSources debug_sources_;
  struct Slot {  // rewritten when the slot's previous frame has finished
    Buffer views;    // host-visible
    Buffer resolve;  // host-visible
    std::vector<VkImageView> layer_views;  // of this frame's shadow maps, destroyed when the slot comes round again
    Buffer maps_readback;                  // host visible, when asked for
    bool maps_read = false;
    Buffer sampling_view_readback;         // RGBA8, R x R, with VirSettings::sampling_view
    bool sampling_view_read = false;
    uint32_t sampling_view_size = 0;
  };

  AreaShadows(Device& device, VkPipelineLayout draw_layout, const DescriptorLayout& draw_descriptors)
      : device_(device), draw_layout_(draw_layout), draw_descriptors_(draw_descriptors) {}
  Status create_pipelines();
  void release_layer_views(Slot& slot);
  // `raster_rect`: the hybrid's (HybridPlan::raster_rect), for the VIR resolve.
  void write_slot(uint32_t slot, const FramePacket& packet, uint32_t width, uint32_t height, glm::vec4 raster_rect);
  void add_maps_readback(fg::FrameGraph& graph, uint32_t slot, fg::ImageHandle maps, bool splatted);
  void add_sampling_view(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot, const SceneInputs& scene,
                         const DrawScene& draw, fg::ImageHandle counts);
  DescriptorLayout sampling_descriptors_;
  VkPipelineLayout sampling_layout_ = VK_NULL_HANDLE;
  VkPipeline sampling_view_ = VK_NULL_HANDLE;
  fg::ImageDesc maps_readback_desc_;
  fg::ImageHandle add_shadow_map_pass(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                      const SceneInputs& scene, const DrawScene& draw);

  Device& device_;
  VkPipelineLayout draw_layout_ = VK_NULL_HANDLE;
  DescriptorLayout draw_descriptors_;  // the renderer's; not owned
  VkPipeline serial_ = VK_NULL_HANDLE;   // shadow_view.vert, one view per render pass
  VkPipeline layered_ = VK_NULL_HANDLE;  // shadow_layered.vert + .geom; null without geometry shaders
  // shadow_multiview.vert, one pipeline per view count (the view mask is part
  // of the pipeline), made on first use.
  VkPipeline multiview_pipeline(uint32_t views);
  VkShaderModule multiview_vert_ = VK_NULL_HANDLE;
  std::vector<VkPipeline> multiview_;  // by view count
  DescriptorLayout resolve_descriptors_;
  VkPipelineLayout resolve_layout_ = VK_NULL_HANDLE;
  VkPipeline resolve_mvr_ = VK_NULL_HANDLE;
  // VIR's resolve (resolve_vir.glsl) in its three forms (trace; blend
  // between traced pixels and list the rest; trace the listed), specialized
  // for each stride, and with or without the hybrid's raster depth maps, on
  // first use: bindings 0-5 as the other resolves' (5: the raster depth maps
  // when there are some), 6 and 7 the edge count and list; push constants
  // VirResolvePush.
  DescriptorLayout vir_resolve_descriptors_;
  VkPipelineLayout vir_resolve_layout_ = VK_NULL_HANDLE;
  VkShaderModule resolve_vir_shader_ = VK_NULL_HANDLE;         // the points' maps alone
  VkShaderModule resolve_vir_raster_shader_ = VK_NULL_HANDLE;  // and the hybrid's raster depth maps
  struct VirResolvePipelines { VkPipeline trace = VK_NULL_HANDLE, fill = VK_NULL_HANDLE, edges = VK_NULL_HANDLE; };
  std::map<std::pair<uint32_t, bool>, VirResolvePipelines> resolve_vir_;  // by stride, raster depth maps
  const VirResolvePipelines& vir_resolve_pipelines(uint32_t stride, bool raster_depth);
  // VIR's resolve passes (above); returns the visibility image.
  struct VirResolveResources { fg::ImageHandle depth, maps, raster_depth, visibility; fg::BufferHandle count, edges; };
  struct VirResolveFrame {  // what the three forms' recording needs beside the pass's resources
    uint32_t slot = 0, stride = 1, width = 0, height = 0;
    size_t view_count = 0;
    float blend_spread = 0.0f, same_surface = 0.0f;
  };
  enum class VirResolveDispatch { Grid, Cells, Edges };  // the traced grid, its cells, the listed edges
  void record_vir_resolve(const VirResolveResources& d, const VirResolveFrame& frame, const fg_vulkan::VkPass& ctx,
                          VkPipeline pipeline, VirResolveDispatch dispatch);
  fg::ImageHandle add_vir_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                                  fg::ImageHandle depth, const HybridRaster::Maps& maps, uint32_t width,
                                  uint32_t height);
  std::unique_ptr<points::VirPoints> vir_;
  std::unique_ptr<HybridRaster> hybrid_;  // VIR's raster meshes
  // resolve_pcss.comp specialized for (blocker, filter) sample counts, made on first use.
  VkPipeline pcss_pipeline(uint32_t blocker_samples, uint32_t filter_samples);
  VkShaderModule resolve_pcss_shader_ = VK_NULL_HANDLE;
  std::map<std::pair<uint32_t, uint32_t>, VkPipeline> resolve_pcss_;
  VkSampler compare_linear_ = VK_NULL_HANDLE;   // bilinear PCF
  VkSampler compare_nearest_ = VK_NULL_HANDLE;  // one binary test
  VkSampler nearest_ = VK_NULL_HANDLE;          // raw depths
  std::vector<DescriptorArena> arenas_;         // without push descriptors only
  std::vector<Slot> slots_;
  // PCSS's Poisson disks, made again only when the count or seed changes
  // (dart throwing is too slow to repeat every frame).
  struct Disk {
    uint32_t count = 0;
    uint64_t seed = 0;
    std::vector<glm::vec2> points;
  };
  const std::vector<glm::vec2>& disk(Disk& cache, uint32_t count, uint64_t seed);
  Disk blocker_disk_, filter_disk_;
};

// The maps as a component of the frame entity (frame/render_systems.h):
// shadow_maps writes them, shadow_resolve and the debug views read them.
struct AreaShadowMaps {
  AreaShadows::Maps maps;
  bool made = false;  // false: no area light this frame
};

}  // namespace penumbra::render
