#pragma once
// The area light's shadow (docs/ARCHITECTURE.md, "Area-light shadows"): one
// technique per frame by ShadowSettings::technique, each behind the one
// interface of shadow_technique.h:
//
//   MVR, mvr_layered, mvr_multiview   mvr_shadows.h   V rasterized maps (raster_maps.h), V tests per pixel
//   PCSS                              pcss_shadows.h  one map from the centre, blocker search and filter
//   VIR                               vir_shadows.h   V maps splatted from one point set, traced and filled
//
// AreaShadows owns what they share: the frame slots' views and resolve
// uniforms, the limits every technique has (the resolve's uniform buffer of
// views, the maps' memory, the image array) and the debug views' sources
// (readbacks are frame/frame_capture.h's). The shadow-map array (V x R x R, the large
// allocation) is a transient of the graph, so it exists only in frames whose
// shadow passes survive culling. `shade` reads the visibility image; when the
// technique is Off nobody does, and the graph culls every pass here (MVR's
// are added, to show what was skipped) and allocates nothing for them.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "gpu/device.h"
#include "render/components.h"
#include "render/debug_view.h"
#include "render/scene_inputs.h"
#include "shadows/hybrid_raster.h"
#include "shadows/shadow_technique.h"

namespace penumbra::render {

class MvrShadows;
class PcssShadows;
class RasterMaps;
class RasterResolve;
class VirShadows;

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

  // Error when the settings exceed the device (views, memory, array layers,
  // the technique's own needs).
  Status check_settings(const ShadowSettings& settings) const;

  // The frame's first call (the shadow_points system's work): the slot's
  // views and uniforms written, and what the technique's maps are made from
  // when that is work of its own (VIR's point sets). `triangles` are the
  // draws as VIR's point generation reads them; `width` x `height` the frame's.
  // `frame_resources` is the slot's (VulkanBackend::frame_resources).
  ShadowPoints add_points(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot,
                          fg_vulkan::FrameResources& frame_resources, const SceneInputs& scene, uint32_t width,
                          uint32_t height, const DrawScene& draw, std::span<const points::TriangleDraw> triangles);
  // Then the technique's map passes from `points` (the shadow_maps system's
  // work; MVR's for Off, culled when nothing resolves them), the same inputs.
  ShadowMapSet add_maps(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot, const SceneInputs& scene,
                        uint32_t width, uint32_t height, const DrawScene& draw,
                        std::span<const points::TriangleDraw> triangles, const ShadowPoints& points);
  // Adds the resolve of `maps` into a visibility image of the camera's
  // pixels (the shadow_resolve system's work); after add_maps in the same frame.
  fg::ImageHandle add_resolve(fg::FrameGraph& graph, const FramePacket& packet, uint32_t slot, fg::ImageHandle depth,
                              const ShadowMapSet& maps, uint32_t width, uint32_t height);
  // The images of the frame add_maps last built that a debug view can
  // show (render/debug_view.h); the visibility is the caller's.
  const DebugSources& debug_sources() const { return debug_sources_; }
  points::VirPoints& vir();
  // How the last VIR frame split its meshes between raster and points.
  const HybridPlan& hybrid_plan() const;

 private:
  using Slot = ShadowSlotBuffers;

  explicit AreaShadows(Device& device);  // out of line: the techniques are incomplete here
  AreaShadowTechnique& technique(ShadowTechnique technique) const;
  // The resolve uniforms every technique reads; each adds its own in add_maps.
  shader::ResolveUniforms common_uniforms(const FramePacket& packet, uint32_t width, uint32_t height) const;
  void write_views(Slot& slot, const FramePacket& packet, fg_vulkan::FrameResources& frame_resources);
  void release_layer_views(Slot& slot);
  void set_debug_sources(const FramePacket& packet, const ShadowMapSet& maps);

  Device& device_;
  std::unique_ptr<RasterMaps> raster_maps_;
  std::unique_ptr<RasterResolve> raster_resolve_;
  std::unique_ptr<MvrShadows> mvr_;
  std::unique_ptr<PcssShadows> pcss_;
  std::unique_ptr<VirShadows> vir_;
  std::vector<Slot> slots_;
  DebugSources debug_sources_;
  // This frame's resolve uniforms, from add_points until add_maps copies them.
  shader::ResolveUniforms uniforms_{};
  bool points_added_ = false;
};

// The maps as a component of the frame entity (frame/render_systems.h):
// shadow_maps writes them, shadow_resolve and the debug views read them.
struct AreaShadowMaps {
  ShadowMapSet maps;
  bool made = false;  // false: no area light this frame
};

}  // namespace penumbra::render
