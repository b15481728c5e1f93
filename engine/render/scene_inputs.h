#pragma once
// The geometry and per-frame uniforms every drawing pass reads, as frame-graph
// handles, and the draw loop they feed.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "fg/pass_builder.h"
#include "fg/pass_context.h"

namespace penumbra::points {
struct HybridViews;
}  // namespace penumbra::points
namespace penumbra::fg_vulkan {
class VkPass;
}  // namespace penumbra::fg_vulkan

namespace penumbra::render {

struct SceneInputs {
  fg::BufferHandle vertices, indices, uniforms;
  std::vector<fg::BufferHandle> skinned;  // by GpuSkinning mesh id
};

// Declares the reads of one drawing pass and returns the handles it may use.
SceneInputs read_scene(fg::PassBuilder& builder, const SceneInputs& in, fg::Stage uniform_stages);

// The skinned-vertex buffers of a pass's declared reads, by mesh id.
std::vector<VkBuffer> skinned_buffers(const SceneInputs& scene, const fg_vulkan::VkPass& ctx);

// Which of the frame's draws a pass records, and with which triangles.
struct DrawSubset {
  std::span<const uint8_t> only;  // by FramePacket::draws index, non-zero: drawn; empty: every draw
  bool outlines = false;          // each mesh's raster outline (render/mesh_outline.h) instead of its triangles
  // With outlines: the views that pick each mesh's level (points::choose_outline); null: the finest.
  const points::HybridViews* outline_views = nullptr;
};

// Records the frame's draws (`subset` of them) with `layout`'s push constants
// (DrawPushConstants, draw_params as given) and `instances` instances each.
using DrawScene = std::function<void(VkCommandBuffer cmd, VkPipelineLayout layout, std::span<const VkBuffer> skinned,
                                     glm::uvec4 draw_params, uint32_t instances, const DrawSubset& subset)>;

}  // namespace penumbra::render
