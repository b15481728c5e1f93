#pragma once
// The GPU skinning passes: for each skinned mesh whose pose changed this
// frame, one compute dispatch (shaders/anim/skin.comp) applies morph targets
// and up to 8 joint influences to the bind-pose vertices and writes the
// mesh's skinned vertex buffer, which every later pass reads as its vertices.
// One pass per character ("skin_<name>", render/skinning_system.h).
//
// The output buffers persist across frames (the graph's persistent
// resources): a mesh whose pose did not change gets no dispatch and its
// consumers read last frame's result; a character with nothing to do gets
// no pass.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "fg/frame_graph.h"
#include "fg_vulkan/frame_resources.h"
#include "gpu/buffer.h"
#include "gpu/descriptors.h"
#include "gpu/device.h"
#include "scene/asset.h"
#include "shared/skinning_types.h"

namespace penumbra::render {

// A primitive's static skinning inputs, in skin.comp's buffer layouts
// (shaders/shared/skinning_types.h).
struct SkinnedMeshData {
  uint32_t vertex_count = 0;
  uint32_t influence_count = 0;  // 0, 4 or 8
  uint32_t target_count = 0;
  uint32_t joint_count = 0;
  std::vector<float> bind_vertices;    // 6 per vertex: position, normal
  std::vector<uint32_t> joints_packed;  // 4 per vertex: 8 x 16-bit joint indices
  std::vector<float> weights;           // 8 per vertex
  std::vector<float> morph_deltas;      // 6 per vertex per target
};

// Packs an imported primitive (bind pose, influences, morph targets) into
// skin.comp's layouts. `joint_count` is its skin's joint count (0: unskinned).
SkinnedMeshData make_skinned_mesh_data(const scene::Primitive& primitive, uint32_t joint_count);

// This frame's pose of one mesh.
struct SkinJob {
  uint32_t mesh = 0;
  std::span<const glm::mat4> palette;      // joint_count matrices
  std::span<const float> morph_weights;    // target_count weights
};

// One pass's worth of jobs: a character's meshes.
struct SkinGroup {
  std::string pass_name;  // "skin_walker"
  std::vector<SkinJob> jobs;
};

class GpuSkinning {
 public:
  static Result<std::unique_ptr<GpuSkinning>> create(Device& device);
  ~GpuSkinning();
  GpuSkinning(const GpuSkinning&) = delete;
  GpuSkinning& operator=(const GpuSkinning&) = delete;

  // Uploads a mesh's static inputs (once); returns its id.
  uint32_t add_mesh(const SkinnedMeshData& mesh);
  uint32_t mesh_count() const { return static_cast<uint32_t>(meshes_.size()); }

  // Imports every mesh's skinned-vertex buffer into `graph` and adds one
  // pass per group (a character: render/skinning_system.h) that rewrites
  // its posed meshes, all from one upload of the frame's palettes and
  // weights in `frame`'s upload ring (its descriptors from `frame`'s arena).
  // Returns one handle per mesh (by id), the version later passes must read.
  // Call once per frame, after the frame's slot is acquired.
  std::vector<fg::BufferHandle> add_passes(fg::FrameGraph& graph, fg_vulkan::FrameResources& frame,
                                           std::span<const SkinGroup> groups);

  const Buffer& skinned_vertices(uint32_t mesh) const { return meshes_.at(mesh).output; }

 private:
  struct MeshBuffers {
    shader::SkinningPushConstants params{};
    Buffer bind_vertices, joints, weights, morph_deltas, output;
  };
  struct FrameUploads {  // this frame's, in the backend's upload ring
    BufferRange palettes;
    BufferRange morph_weights;
  };

  explicit GpuSkinning(Device& device) : device_(device) {}
  // Where a job's palette and morph weights lie in the frame's upload.
  struct Range { VkDeviceSize palette_offset, palette_bytes, weight_offset, weight_bytes; };
  void add_group_pass(fg::FrameGraph& graph, const SkinGroup& group, const std::vector<Range>& ranges,
                      const FrameUploads& uploads, DescriptorArena* arena, std::vector<fg::BufferHandle>& outputs);

  Device& device_;
  DescriptorLayout descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  Buffer empty_;  // bound where a mesh has no morph targets or no influences
  std::vector<MeshBuffers> meshes_;
};

}  // namespace penumbra::render
