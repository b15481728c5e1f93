#pragma once
// The Render-phase side of skinning: an animated asset instance
// (anim::AssetInstance + SkinPalettes) gets its skinned primitives uploaded
// once to GpuSkinning; each frame, only instances whose pose changed since
// their last dispatch become SkinJobs, so a still or paused character costs
// no GPU work and, when nothing moved, no "skin" pass exists at all.
#include <cstdint>
#include <vector>

#include "ecs/ecs.h"
#include "fg/frame_graph.h"
#include "render/gpu_skinning.h"

namespace penumbra::render {

struct SkinnedPrimitiveRef {
  int node = -1;
  int primitive = -1;
  int skin = -1;
  uint32_t gpu_mesh = 0;  // GpuSkinning mesh id
};

// On an asset-instance entity: its skinned primitives on the GPU.
struct GpuSkinnedInstance {
  std::vector<SkinnedPrimitiveRef> primitives;
  uint64_t dispatched_version = UINT64_MAX;  // AssetInstance pose version last skinned on the GPU
};

// Uploads every skinned or morphed primitive of the instance's asset and adds
// GpuSkinnedInstance.
void upload_skinned_instance(ecs::Registry& registry, ecs::Entity instance, GpuSkinning& skinning);

// Adds the skinning pass for every instance whose pose changed (none: no
// pass) and returns the handles of all skinned-vertex buffers, by GpuSkinning
// mesh id, for the passes that draw them.
std::vector<fg::BufferHandle> add_skinning_for_changed_poses(ecs::Registry& registry, GpuSkinning& skinning,
                                                             fg::FrameGraph& graph, uint32_t slot);

}  // namespace penumbra::render
