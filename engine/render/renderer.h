#pragma once
// The GPU side of drawing the scene: meshes in device memory, the depth,
// shadow and shading pipelines, and the passes the Render-phase systems
// (frame/render_systems.h) add to the frame graph:
//
//   (skin_*)       posed characters          → skinned vertex buffers  (render/skinning_system.h)
//   depth_prepass  meshes + camera          → depth
//   shadow_map     meshes + light           → shadow_map   (culled when the shade pass does not read it)
//   shade          depth (+ shadow_map)     → color
//   present_blit   color                    → swapchain image (presented)      windowed
//   (overlay)      swapchain image / color  → the same, drawn over (after present_blit;
//                                                                   only with FrameOutput::overlay)
// An offscreen frame's colour is read back by the capture system
// (frame/frame_capture.h), as every other image a test or tool reads.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/frame_resources.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "gpu/image.h"
#include "render/components.h"
#include "render/debug_view.h"
#include "points/hybrid/raster_or_points.h"
#include "points/vir_points.h"
#include "render/mesh_shapes.h"
#include "render/overlay_hook.h"
#include "render/scene_inputs.h"

namespace penumbra::render {

// What the area light's shadow techniques draw (shadows/area_shadows.h):
// the frame's draws as the Renderer records them, and, for VIR, as
// triangles its point generation reads.
struct ShadowCasters {
  DrawScene draw;
  std::vector<points::TriangleDraw> triangles;  // VIR only
};

// The overlay pass: `overlay` draws over `target` as a colour attachment
// (loading what is there); returns the version it leaves.
fg::ImageHandle add_overlay_pass(fg::FrameGraph& graph, fg::ImageHandle target, const OverlayRecorder& overlay);

// Every pipeline that takes DrawPushConstants declares them for these stages.
inline constexpr VkShaderStageFlags kDrawPushStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Where the frame ends: the swapchain image, or (null) offscreen, for the
// frame's captures.
struct FrameOutput {
  uint32_t width = 0;
  uint32_t height = 0;
  const Image* swapchain_image = nullptr;  // present into it (acquired this frame)
  // Set: an "overlay" pass draws over the final image (the swapchain image
  // after present_blit, or the offscreen colour). Unset: no such pass.
  OverlayRecorder overlay;
};

class Renderer {
 public:
  // `meshes` is the mesh table DrawItem::mesh indexes. A mesh without
  // vertices holds only indices: its vertices come from a skinned-vertex
  // buffer named by DrawItem::skinned_vertices.
  static Result<std::unique_ptr<Renderer>> create(Device& device, const std::vector<MeshData>& meshes);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame's passes, one call per Render-phase system
  // (frame/render_systems.h, which calls them in this order).
  //
  // begin_frame writes the frame's uniforms into `frame` (the backend's
  // upload ring and descriptor arena of this frame's slot:
  // VulkanBackend::frame_resources) and imports the scene's buffers;
  // `skinned_vertices` are this frame's handles of GpuSkinning's outputs, by
  // mesh id (GpuSkinning::add_pass), which every drawing pass reads. The
  // other calls use the frame given here.
  SceneInputs begin_frame(fg::FrameGraph& graph, const FramePacket& packet, fg_vulkan::FrameResources& frame,
                          std::span<const fg::BufferHandle> skinned_vertices = {});
  fg::ImageHandle add_depth_prepass(fg::FrameGraph& graph, const FramePacket& packet, const SceneInputs& scene,
                                    uint32_t width, uint32_t height);
  // The casters the area light's shadow maps draw (the shadow_maps system
  // hands them to AreaShadows::add_maps); `packet` must outlive the frame.
  ShadowCasters shadow_casters(const FramePacket& packet) const;
  // The built-in scene's directional light: its hard shadow map.
  fg::ImageHandle add_directional_shadow(fg::FrameGraph& graph, const FramePacket& packet, const SceneInputs& scene);
  // `hard_shadow` and `visibility` are read when valid; the colour image.
  fg::ImageHandle add_shade(fg::FrameGraph& graph, const FramePacket& packet, const SceneInputs& scene,
                            fg::ImageHandle depth, fg::ImageHandle hard_shadow, fg::ImageHandle visibility,
                            uint32_t width, uint32_t height);
  // The debug view's image in place of `shaded` (set_debug_view) from
  // `sources` (the area shadows' images and the visibility), or `shaded` itself.
  fg::ImageHandle add_debug_view(fg::FrameGraph& graph, const DebugSources& sources, fg::ImageHandle shaded,
                                 uint32_t width, uint32_t height);
  // Blits `color` into the acquired swapchain image; returns the swapchain's handle.
  fg::ImageHandle add_present_blit(fg::FrameGraph& graph, fg::ImageHandle color, const Image& target, uint32_t width,
                                   uint32_t height);

  // The draw layout every mesh-drawing pipeline shares (the area shadows'
  // raster passes too): set 0 as its shaders declare it, DrawPushConstants.
  VkPipelineLayout draw_layout() const { return pipelines_.layout; }
  const DescriptorLayout& draw_descriptors() const { return descriptors_; }

  // What the frame shows instead of the shaded image (needs an area light;
  // `layer`: which depth map for DebugView::ShadowMap).
  void set_debug_view(DebugView view, uint32_t layer) {
    debug_view_ = view;
    debug_layer_ = layer;
  }

 private:
  struct MeshRange {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0;
    uint32_t vertex_count = 0;  // 0: skinned (its own vertices)
    // The raster outlines (render/mesh_outline.h), finest first, later in the
    // same index buffer; one level, the mesh's own range, where it has none
    // (skinned meshes).
    points::OutlineLevels outlines;
    std::array<uint32_t, points::kOutlineLevels> outline_first{};
    glm::vec3 axis_areas{0.0f};
  };
  struct Pipelines {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline depth = VK_NULL_HANDLE;
    VkPipeline shadow = VK_NULL_HANDLE;
    VkPipeline shade_shadowed = VK_NULL_HANDLE;
    VkPipeline shade_unshadowed = VK_NULL_HANDLE;
    VkPipeline shade_visibility = VK_NULL_HANDLE;  // area light: reads the resolve pass's visibility image
  };

  explicit Renderer(Device& device) : device_(device) {}
  Status create_pipelines();
  void upload_meshes(const std::vector<MeshData>& meshes);
  void draw_meshes(VkCommandBuffer cmd, VkPipelineLayout layout, const FramePacket& packet,
                   std::span<const VkBuffer> skinned, glm::uvec4 draw_params, uint32_t instances,
                   const DrawSubset& subset = {}) const;

  Device& device_;
  Buffer vertices_;
  Buffer indices_;
  std::vector<MeshRange> meshes_;
  DescriptorLayout descriptors_;
  VkSampler shadow_sampler_ = VK_NULL_HANDLE;
  VkSampler visibility_sampler_ = VK_NULL_HANDLE;
  Pipelines pipelines_;
  fg_vulkan::UploadSpan frame_uniforms_;     // begin_frame's, in the backend's upload ring
  DescriptorArena* frame_arena_ = nullptr;   // the frame's arena (null with push descriptors)
  DebugViewPass debug_view_pass_;
  DebugView debug_view_ = DebugView::Shaded;
  uint32_t debug_layer_ = 0;
};

}  // namespace penumbra::render
