#pragma once
// The Render-phase side of skinning, per character. An animated asset
// instance (anim::AssetInstance + SkinPalettes) gets its skinned primitives
// uploaded once to GpuSkinning, grouped into characters: the primitives of
// one skin (a skeleton), or a morphed node without one. Each frame a
// character costs GPU work only when it must:
//
//   hidden          cull_hidden_characters (Extract) found that neither it nor
//                   its shadow can reach the camera's view: its draws leave the
//                   frame packet (no depth, no shading, no VIR points) and its
//                   "skin_<name>" and "vir_points_dynamic_<name>" passes are
//                   skipped with that reason
//   pose unchanged  its palette and morph weights are the bits of its last
//                   dispatch (paused, or a still character beside a walking
//                   one): skipped, the persistent vertices keep last pose, and
//                   VIR keeps the character's own point set
//   otherwise       a "skin_<name>" pass of its meshes' dispatches
//
// The packet lists every character (FramePacket::characters, hidden ones
// with the reason) and names each kept skinned draw's (DrawItem::character).
#include <cstdint>
#include <string>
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

struct SkinnedCharacter {
  std::string name;                // the skin's (or the morphed node's) name, unique in the scene
  std::vector<size_t> primitives;  // into GpuSkinnedInstance::primitives
  uint64_t dispatched_pose = 0;    // hash of the palette and weights last dispatched
  bool dispatched = false;
  std::string hidden;              // why its draws left this frame's packet; empty: drawn
};

// On an asset-instance entity: its skinned primitives on the GPU.
struct GpuSkinnedInstance {
  std::vector<SkinnedPrimitiveRef> primitives;
  std::vector<SkinnedCharacter> characters;
};

// Uploads every skinned or morphed primitive of the instance's asset and adds
// GpuSkinnedInstance with its characters.
void upload_skinned_instance(ecs::Registry& registry, ecs::Entity instance, GpuSkinning& skinning);

// Extract, after the frame packet and before the light views: drops the
// draws of every character whose shadow-reach box (its bounds swept away
// from the light to the scene's bounds) is outside the camera's frustum, and
// lists the characters in the packet, their kept draws marked as theirs.
void cull_hidden_characters(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);

// The skin pass of every character that needs one, the skips of the rest
// with their reasons; returns the handles of all skinned-vertex buffers, by
// GpuSkinning mesh id, for the passes that draw them.
std::vector<fg::BufferHandle> add_character_skinning(ecs::Registry& registry, GpuSkinning& skinning,
                                                     fg::FrameGraph& graph, fg_vulkan::FrameResources& frame);

}  // namespace penumbra::render
