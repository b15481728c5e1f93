#pragma once
// VIR's hybrid (docs/ARCHITECTURE.md, "Raster or points"): the cost model
// (points/hybrid/raster_or_points.h) sends each mesh one of two ways, and the
// meshes it rasterizes are drawn into the maps the points were splatted into:
//
//   vir_points_*, vir_splat      the point meshes             → splat_maps
//   vir_raster_meshes            the raster meshes' outlines  → vir_raster_depth (D32, V layers)
//   shadow_resolve*              splat_maps + vir_raster_depth, the nearer of the two
//   vir_merge_raster_depth       splat_maps + vir_raster_depth → vir_merged_maps, only
//                                when something reads the maps whole (readback, debug view)
//
// By default (VirSettings::raster_depth_maps) the raster meshes are drawn as
// MVR draws: depth-tested, one depth-only render pass per view, into a map
// array of their own that the resolve reads beside the points' maps. On
// lavapipe that is 1.6x (1024²) to 3.6x (the 10 k scenes) faster than the
// other form, which draws each outline once per view (instance v into layer
// v) with no attachments and writes the points' maps by atomic min from the
// fragment shader; the atomic form is kept for the A/B. One depth-tested pass
// over every layer (gl_Layer from the vertex shader) measured as fast at 2 M
// triangles and 1.8x slower at 10 k, and merging the depth map into the
// points' maps every frame costs ~18 ns a texel of the V x R x R array, so
// the merge runs only for the readbacks. Either form gives the same shadows
// bit for bit, and the static maps' cache (points/sets/static_maps.h) is untouched.
//
// The choice holds for as long as the views do (a mesh that moves keeps it),
// so the point sets stay cached while only meshes move. With the static maps
// kept (VirSettings::cache_static_maps, the demo) static meshes stay points:
// their maps are splatted once and copied each frame, which no per-frame
// raster pass beats; the hybrid then prices only the skinned meshes.
#include <cstdint>
#include <map>
#include <array>
#include <memory>
#include <set>
#include <span>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "points/vir_points.h"
#include "render/scene_inputs.h"

namespace penumbra::render {

// The split of one frame's draws, for the plan, the overlay and the bench.
struct HybridPlan {
  std::vector<uint8_t> raster;                  // by FramePacket::draws index
  std::vector<points::TriangleDraw> point_draws;
  uint32_t raster_meshes = 0, point_meshes = 0;
  uint64_t raster_triangles = 0;                // as drawn: their outlines, at the level chosen for the views
  uint64_t point_triangles = 0;
  // The model's estimate of the texels each side covers in one view
  // (MeshPrice::texels): what `penumbra-bench --fit-costs` fits against.
  double raster_texels = 0.0, point_texels = 0.0;
  // The raster meshes in depth maps of their own this frame (else by atomic
  // min into the points' maps): VirSettings::raster_depth_maps and
  // raster_depth_coverage, or a device without fragment atomics.
  bool depth_maps = false;
  uint64_t choices_made = 0;                    // how often the model chose (the views changed)
  // Static meshes rasterized because their vertices fit no storage binding
  // (VirSettings::max_vertex_binding_bytes), whatever the model or the hybrid setting says.
  uint32_t unbindable_meshes = 0;
  // Meshes rasterized because their point set outgrew one storage binding
  // (PointSetStats::overflow_at_limit): the largest, one a generation, until it fits.
  uint32_t spilled_meshes = 0;
  // Where in the maps (uv: min xy, max zw) some view may see a raster mesh:
  // their world bounds projected into every view, two texels wider; made
  // every frame (skinned meshes move). Empty (min > max) with none.
  glm::vec4 raster_rect{1.0f, 1.0f, 0.0f, 0.0f};
  points::HybridViews views;                    // as the model saw them; they pick the outlines' levels
};

// The views as the cost model sees them: view 0 stands for all (world space,
// so that a camera that moves changes nothing). Empty views: all zero.
// `outline_texels`: VirSettings::outline_texels.
points::HybridViews hybrid_views_of(std::span<const shader::ShadowView> views, glm::dvec3 camera_position,
                                    uint32_t resolution, float outline_texels);

class HybridRaster {
 public:
  // `draw_layout` and `draw_descriptors` are the renderer's (binding 2: the
  // views; binding 4: the maps).
  static Result<std::unique_ptr<HybridRaster>> create(Device& device, VkPipelineLayout draw_layout,
                                                      const DescriptorLayout& draw_descriptors);
  ~HybridRaster();
  HybridRaster(const HybridRaster&) = delete;
  HybridRaster& operator=(const HybridRaster&) = delete;

  // Error when the device cannot draw the raster meshes in the form asked
  // for (the atomic form needs fragment stores and atomics).
  static Status supported(const Device& device, bool depth_maps);

  // Splits `draws` (`draw_items` in the frame). With the hybrid off, every
  // draw is a point draw.
  // `last`: the point sets' latest counters (a set past one binding spills its largest mesh).
  const HybridPlan& plan(const points::VirFrame& frame, std::span<const points::TriangleDraw> draws,
                         size_t draw_items, const points::PointStats* last = nullptr);
  const HybridPlan& last_plan() const { return plan_; }

  struct Maps {
    fg::ImageHandle points;        // the points' maps (r32ui), with the raster meshes in them in the atomic form
    fg::ImageHandle raster_depth;  // the raster meshes' own maps (D32) in the depth form; invalid otherwise
  };
  // Draws the plan's raster meshes: into `points_maps` (V layers, r32ui) by
  // atomic min, or (HybridPlan::depth_maps) into a depth map array of their own
  // whose per-view layer views go to `layer_views` (the caller destroys them
  // once the frame is done). When the plan rasterizes nothing no pass is
  // added (with the hybrid on, the plan lists vir_raster_meshes as skipped).
  Maps add_pass(fg::FrameGraph& graph, fg::ImageHandle points_maps, const SceneInputs& scene, const DrawScene& draw,
                const BufferRange& views, DescriptorArena* arena, uint32_t view_count, uint32_t resolution,
                std::vector<VkImageView>* layer_views);
  // `maps` as one r32ui array (the splat's encoding): the points' maps
  // themselves when there is no raster depth map, else both folded by
  // vir_merge_raster_depth, a pass the graph culls when nothing reads it.
  // `nearest`: a non-comparison sampler for the depth map.
  fg::ImageHandle merged(fg::FrameGraph& graph, const Maps& maps, DescriptorArena* arena, VkSampler nearest);

 private:
  HybridRaster(Device& device, VkPipelineLayout layout, const DescriptorLayout& descriptors)
      : device_(device), layout_(layout), descriptors_(descriptors) {}
  Device& device_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  DescriptorLayout descriptors_;  // the renderer's; not owned
  fg::ImageHandle add_atomic_pass(fg::FrameGraph& graph, fg::ImageHandle maps, const SceneInputs& scene,
                                  const DrawScene& draw, const BufferRange& views, DescriptorArena* arena,
                                  uint32_t view_count, uint32_t resolution);
  fg::ImageHandle add_depth_pass(fg::FrameGraph& graph, const SceneInputs& scene, const DrawScene& draw,
                                 const BufferRange& views, DescriptorArena* arena, uint32_t view_count,
                                 uint32_t resolution, std::vector<VkImageView>* layer_views);
  VkPipeline pipeline_ = VK_NULL_HANDLE;  // vir_raster_meshes.vert + .frag (the atomic form)
  VkPipeline depth_pipeline_ = VK_NULL_HANDLE;  // shadow_view.vert, depth-tested (the depth form)
  VkPipeline merge_pipeline_ = VK_NULL_HANDLE;  // vir_merge_raster_depth.comp
  VkPipelineLayout merge_layout_ = VK_NULL_HANDLE;
  DescriptorLayout merge_descriptors_;  // owned
  void raster_unbindable_meshes(const points::VirSettings& vir, std::span<const points::TriangleDraw> draws);
  void spill_past_binding(std::span<const points::TriangleDraw> draws, const points::PointStats& stats,
                          std::span<const points::PointCharacter> characters);
  HybridPlan plan_;
  uint64_t key_ = 0;  // of the views and meshes the choices were made for
  std::set<uint32_t> unbindable_warned_;  // meshes said once in the log
  std::set<uint32_t> spilled_;            // meshes rasterized for a point set past one binding
  std::map<std::string, uint64_t> spilled_at_generation_;  // by point set: its generation that spilled last
};

}  // namespace penumbra::render
