#pragma once
// VIR's hybrid (docs/ARCHITECTURE.md, "Raster or points"): the cost model
// (points/raster_or_points.h) sends each mesh one of two ways, and the
// meshes it rasterizes are drawn into the maps the points were splatted into:
//
//   vir_points_*, vir_splat     the point meshes                → splat_maps
//   vir_raster_meshes           the raster meshes' outlines      → splat_maps (atomic min, the splat's encoding)
//
// The raster pass draws each outline once per view (instance v into layer v)
// with no attachments; its fragments write by atomic min, as the splat does,
// so the order of the two does not change a bit and the static maps' cache
// (points/static_maps.h) is untouched. A depth-only layered pass and a merge
// into the maps was measured slower on lavapipe (docs/ARCHITECTURE.md, "Raster
// or points"): its compute merge costs ~18 ns a texel of the V x R x R array.
//
// The choice holds for as long as the views do (a mesh that moves keeps it),
// so the point sets stay cached while only meshes move. With the static maps
// kept (VirSettings::cache_static_maps, the demo) static meshes stay points:
// their maps are splatted once and copied each frame, which no per-frame
// raster pass beats; the hybrid then prices only the skinned meshes.
#include <cstdint>
#include <memory>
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
  uint64_t choices_made = 0;                    // how often the model chose (the views changed)
  points::HybridViews views;                    // as the model saw them; they pick the outlines' levels
};

// The views as the cost model sees them: view 0 stands for all (world space,
// so that a camera that moves changes nothing). Empty views: all zero.
points::HybridViews hybrid_views_of(std::span<const shader::ShadowView> views, glm::dvec3 camera_position,
                                    uint32_t resolution);

class HybridRaster {
 public:
  // `draw_layout` and `draw_descriptors` are the renderer's (binding 2: the
  // views; binding 4: the maps).
  static Result<std::unique_ptr<HybridRaster>> create(Device& device, VkPipelineLayout draw_layout,
                                                      const DescriptorLayout& draw_descriptors);
  ~HybridRaster();
  HybridRaster(const HybridRaster&) = delete;
  HybridRaster& operator=(const HybridRaster&) = delete;

  // Error when the device cannot draw the raster meshes (fragment atomics).
  static Status supported(const Device& device);

  // Splits `draws` (`draw_items` in the frame). With the hybrid off, every
  // draw is a point draw.
  const HybridPlan& plan(const points::VirFrame& frame, std::span<const points::TriangleDraw> draws,
                         size_t draw_items);
  const HybridPlan& last_plan() const { return plan_; }

  // Draws the plan's raster meshes into `maps` (V layers, r32ui); returns its
  // next version. When the plan rasterizes nothing no pass is added (with the
  // hybrid on, the plan lists vir_raster_meshes as skipped, and why).
  fg::ImageHandle add_pass(fg::FrameGraph& graph, fg::ImageHandle maps, const SceneInputs& scene,
                           const DrawScene& draw, const Buffer& views, DescriptorArena* arena, uint32_t view_count,
                           uint32_t resolution);

 private:
  HybridRaster(Device& device, VkPipelineLayout layout, const DescriptorLayout& descriptors)
      : device_(device), layout_(layout), descriptors_(descriptors) {}
  Device& device_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  DescriptorLayout descriptors_;  // the renderer's; not owned
  VkPipeline pipeline_ = VK_NULL_HANDLE;  // vir_raster_meshes.vert + .frag
  HybridPlan plan_;
  uint64_t key_ = 0;  // of the views and meshes the choices were made for
};

}  // namespace penumbra::render
