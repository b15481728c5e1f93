#pragma once
// The Render phase as ECS systems. Each GPU feature of the frame is a system
// registered with its declared access, whose body adds that feature's passes
// to the frame graph; the frame-graph handles one system makes and another
// reads travel in components of the frame entity, so the schedule orders the
// systems from their declared access as it does the CPU systems (and
// Schedule::validate reports a conflict between two of them the same way).
//
//   skin_meshes         posed characters          -> SkinnedVertices   (skin_<character> each, or skipped with the reason)
//   upload_scene        FramePacket               -> SceneBuffers      (uniforms written, mesh buffers imported)
//   depth_prepass       SceneBuffers              -> CameraDepth
//   directional_shadow  SceneBuffers              -> HardShadowMap     (the built-in scene's light)
//   shadow_points       SceneBuffers              -> AreaShadowPoints  (VIR's point sets: generate, split, tiles, cull)
//   shadow_maps         AreaShadowPoints          -> AreaShadowMaps    (VIR's splat and raster meshes, MVR's or PCSS's maps)
//   shadow_resolve      CameraDepth, AreaShadowMaps -> ShadowVisibility (the technique's resolve)
//   shade               depth, shadow             -> FrameColor
//   debug_view          ShadowVisibility          -> FrameColor        (only while a debug view is shown)
//   present_blit        FrameColor                -> FrameColor        (windowed: the swapchain image)
//   overlay             FrameColor                -> FrameColor        (only with FrameOutput::overlay)
//   output_frame        FrameColor                -> presented (windowed)
//   capture             FrameColor, ShadowVisibility, AreaShadowMaps -> host buffers (what FrameLoop::capture asked for)
//
// All of them are serial systems (ecs::SystemDesc::serial): they share the one
// frame graph, so they add their passes one at a time in the schedule's order
// and the plan is the same bit for bit whatever the thread count. The
// schedule's serial hook names each pass's system (FrameGraph::set_pass_owner).
#include <string>
#include <vector>

#include "ecs/ecs.h"
#include "fg/frame_graph.h"
#include "frame/frame_capture.h"
#include "render/renderer.h"
#include "shadows/area_shadows.h"
#include "render/scene_inputs.h"

namespace penumbra::render {

class GpuSkinning;

// On the frame entity, written by FrameLoop before the schedule runs: the GPU
// services the Render systems drive and where this frame goes. The services
// are mutated only by serial systems, one at a time.
struct RenderContext {
  fg::FrameGraph* graph = nullptr;
  Renderer* renderer = nullptr;
  AreaShadows* area_shadows = nullptr;
  GpuSkinning* skinning = nullptr;  // null: no skinned meshes (the built-in scene)
  FrameCaptures* captures = nullptr;
  fg_vulkan::FrameResources* frame = nullptr;  // the slot's upload ring and descriptors (VulkanBackend::frame_resources)
  uint32_t slot = 0;                // VulkanBackend::acquire_frame_slot's
  FrameOutput output;
};

// This frame's frame-graph handles, on the frame entity; each is rewritten by
// the one system that makes it (invalid: not made this frame).
struct SkinnedVertices {
  std::vector<fg::BufferHandle> by_mesh;  // GpuSkinning mesh id -> the version to read
};
struct SceneBuffers {
  SceneInputs inputs;
};
struct CameraDepth {
  fg::ImageHandle depth;
};
struct HardShadowMap {
  fg::ImageHandle map;  // valid when the directional light casts a shadow
};
struct AreaShadowPoints {
  ShadowCasters casters;  // the area light's casters this frame (Renderer::shadow_casters)
  ShadowPoints points;    // what the technique's maps are made from (VIR's point sets)
  bool made = false;      // false: no area light this frame
};
struct ShadowVisibility {
  fg::ImageHandle visibility;  // valid when an area light's shadow is on
};
struct FrameColor {
  fg::ImageHandle color;  // the image the frame ends in so far
  bool swapchain = false;
};

// Adds RenderContext and the handle components to the frame entity.
void add_render_components(ecs::Registry& registry, ecs::Entity frame);

// Registers the systems above in the Render phase.
void register_render_phase(ecs::Schedule& schedule);

// The schedule as run in the last frame: every system in execution order with
// its phase, stage and access, and for each system the passes it added to
// `graph` (after compile: executed, culled, or skipped with the reason).
// Deterministic text, like the plan dump.
std::string describe_frame_schedule(const ecs::Schedule& schedule, const fg::FrameGraph& graph);

}  // namespace penumbra::render
