#pragma once
// The one small interface every area-light shadow technique implements
// (shadows/area_shadows.h picks one per frame by ShadowSettings::technique):
//
//   check        the settings against what this device can do for it
//   add_points   what its maps are made from, when that is work of its own
//                (VIR's point sets; the raster techniques have none)
//   add_maps     its shadow maps this frame (rasterized views, or VIR's splat)
//   add_resolve  those maps resolved into the camera's visibility image
//
// Each is one Render-phase system's work (frame/render_systems.h:
// shadow_points, shadow_maps, shadow_resolve).
//
// MVR (mvr_shadows.h, and its layered and multiview forms), PCSS
// (pcss_shadows.h) and VIR (vir_shadows.h). The rasterized maps MVR and PCSS
// share are raster_maps.h's.
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/frame_resources.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "points/vir_points.h"
#include "render/components.h"
#include "render/scene_inputs.h"
#include "shared/shadow_types.h"

namespace penumbra::render {

// What one frame slot's passes read: rewritten when the slot's previous
// frame has finished.
struct ShadowSlotBuffers {
  BufferRange views;  // the light views in the backend's upload ring (a uniform buffer to the resolves, storage to the raster passes)
  fg_vulkan::UploadSpan resolve;  // shader::ResolveUniforms, in the backend's upload ring
  std::vector<VkImageView> layer_views;  // of this frame's maps, destroyed when the slot comes round again
  fg_vulkan::FrameResources* resources = nullptr;  // the slot's upload ring and arena (VulkanBackend::frame_resources)
  // The backend's descriptor arena for this frame (null with push descriptors).
  DescriptorArena* arena() const { return resources ? resources->descriptors() : nullptr; }
};

// One frame of one technique: what its resolve needs ...
struct ShadowFrame {
  fg::FrameGraph& graph;
  const FramePacket& packet;
  ShadowSlotBuffers& slot;
  uint32_t slot_index = 0;         // VulkanBackend::acquire_frame_slot's
  uint32_t width = 0, height = 0;  // the camera's image
};

// ... and what its maps need beside.
struct ShadowMapsFrame : ShadowFrame {
  const SceneInputs& scene;
  const DrawScene& draw;
  std::span<const points::TriangleDraw> triangles;  // VIR's casters (Renderer::shadow_casters)
  // The resolve's uniforms, the common part written; a technique adds its
  // own (PCSS's disks, VIR's raster rectangle) in add_maps. Copied into the
  // slot's buffer after add_maps.
  shader::ResolveUniforms& uniforms;
};

// What add_points made this frame, handed to add_maps (VIR: the point sets the
// splat reads; empty for the raster techniques).
struct ShadowPoints {
  points::VirPoints::FramePoints vir;
};

// A technique's maps this frame.
struct ShadowMapSet {
  fg::ImageHandle maps;          // every technique's V (PCSS: 1) maps: D32, or VIR's r32ui depth bits
  fg::ImageHandle raster_depth;  // VIR's hybrid: its raster meshes' own D32 maps, when it has them
  fg::ImageHandle whole;         // what reads the maps whole (readback, debug views): one array with everything
  fg::ImageHandle sampling_view; // VIR with VirSettings::sampling_view: RGBA8, view 0's sampling rate
  bool splatted = false;         // VIR: depth bits in r32ui texels
};

class AreaShadowTechnique {
 public:
  virtual ~AreaShadowTechnique() = default;
  // Error when the settings need what this device lacks (the caller has
  // checked the view count and the maps' memory already).
  virtual Status check(const ShadowSettings& settings) const = 0;
  virtual ShadowPoints add_points(ShadowMapsFrame& /*frame*/) { return {}; }
  virtual ShadowMapSet add_maps(ShadowMapsFrame& frame, const ShadowPoints& points) = 0;
  // The visibility image (R32F, width x height).
  virtual fg::ImageHandle add_resolve(const ShadowFrame& frame, fg::ImageHandle depth, const ShadowMapSet& maps) = 0;
};

}  // namespace penumbra::render
