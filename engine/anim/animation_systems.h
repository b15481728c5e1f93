#pragma once
// Animation as ECS systems. An imported asset becomes one entity whose
// components hold its nodes as flat arrays (poses, world matrices in
// parents-first order, skin palettes) rather than one entity per node: the
// systems walk packed arrays and the GPU skinning pass reads the palettes.
//
//   animate_assets          (Animate)    advance each playing clip, sample it into local poses
//   update_asset_hierarchy  (Hierarchy)  poses -> world matrices, parents before children
//   update_skin_palettes    (Hierarchy)  world x inverse bind per joint, per skin
//
// `pose_version` counts pose changes, so the render side adds a skinning
// dispatch only for instances whose pose changed this frame.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "anim/clip.h"
#include "anim/hierarchy.h"
#include "ecs/ecs.h"
#include "scene/asset.h"

namespace penumbra::anim {

struct AssetInstance {
  std::shared_ptr<const scene::Asset> asset;
  HierarchyOrder order;
  std::vector<NodePose> poses;    // by node index
  std::vector<glm::mat4> world;   // by node index
  uint64_t pose_version = 0;      // bumped whenever poses change
  uint64_t world_version = 0;     // the pose_version `world` was computed from
};

// Clips played together on one instance. Each layer writes only the nodes its
// channels target (over the rest pose), so clips of different characters in
// one file play side by side; where two layers target one node the later wins.
struct AnimationPlayback {
  std::vector<ClipPlayer> layers;
  bool playing = true;
  float speed_scale = 1.0f;  // multiplies every layer's own speed (the demo's animation speed)
};

struct SkinPalettes {
  std::vector<std::vector<glm::mat4>> by_skin;  // joint matrices, one vector per Asset::skins entry
  uint64_t pose_version = 0;                    // the pose they were computed from
};

// One entity for the asset in its rest pose; with `animation` != kNone it
// also plays that clip (looping). Skinned assets get their palettes.
ecs::Entity instantiate_asset(ecs::Registry& registry, std::shared_ptr<const scene::Asset> asset,
                              int animation = scene::kNone);
// The same, playing every clip of `animations` as a layer.
ecs::Entity instantiate_asset(ecs::Registry& registry, std::shared_ptr<const scene::Asset> asset,
                              const std::vector<int>& animations);

// The clips a scene plays when nobody chose: in file order, each clip whose
// target nodes are disjoint from those of the clips already chosen. A file
// with one character and clips Walk/Run/Idle plays its first clip; a file with
// two characters, each with its own clips, plays the first clip of each.
std::vector<int> default_clips(const scene::Asset& asset);

void animate_assets(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void update_asset_hierarchy(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);
void update_skin_palettes(ecs::Registry& registry, ecs::CommandBuffer& commands, const ecs::FrameContext& frame);

void register_animation_systems(ecs::Schedule& schedule);

}  // namespace penumbra::anim
