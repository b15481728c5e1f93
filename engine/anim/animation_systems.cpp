#include "anim/animation_systems.h"

#include <set>

#include "anim/skinning.h"

namespace penumbra::anim {

ecs::Entity instantiate_asset(ecs::Registry& registry, std::shared_ptr<const scene::Asset> asset, int animation) {
  return instantiate_asset(registry, std::move(asset),
                           animation == scene::kNone ? std::vector<int>{} : std::vector<int>{animation});
}

std::vector<int> default_clips(const scene::Asset& asset) {
  std::vector<int> chosen;
  std::set<int> taken;
  for (int a = 0; a < static_cast<int>(asset.animations.size()); ++a) {
    std::set<int> targets;
    for (const scene::AnimationChannel& channel : asset.animations[a].channels) targets.insert(channel.node);
    bool disjoint = true;
    for (int node : targets) disjoint = disjoint && !taken.contains(node);
    if (!disjoint || targets.empty()) continue;
    chosen.push_back(a);
    taken.insert(targets.begin(), targets.end());
  }
  return chosen;
}

ecs::Entity instantiate_asset(ecs::Registry& registry, std::shared_ptr<const scene::Asset> asset,
                              const std::vector<int>& animations) {
  PENUMBRA_ASSERT(asset != nullptr, "instantiate_asset: no asset");
  AssetInstance instance;
  instance.order = make_hierarchy_order(*asset);
  reset_poses(*asset, instance.poses);
  compute_world_matrices(instance.order, instance.poses, instance.world);
  instance.asset = asset;
  const ecs::Entity entity = registry.create();
  if (!animations.empty()) {
    AnimationPlayback playback;
    for (int animation : animations) playback.layers.push_back(make_player(*asset, animation));
    registry.add(entity, std::move(playback));
  }
  if (!asset->skins.empty()) {
    SkinPalettes palettes;
    palettes.by_skin.resize(asset->skins.size());
    for (size_t s = 0; s < asset->skins.size(); ++s)
      compute_joint_matrices(asset->skins[s], instance.world, palettes.by_skin[s]);
    registry.add(entity, std::move(palettes));
  }
  registry.add(entity, std::move(instance));
  return entity;
}

void animate_assets(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext& frame) {
  registry.view<AnimationPlayback, AssetInstance>().each(
      [&](ecs::Entity, AnimationPlayback& playback, AssetInstance& instance) {
        if (!playback.playing || playback.layers.empty()) return;
        reset_poses(*instance.asset, instance.poses);
        for (ClipPlayer& layer : playback.layers) {
          advance(*instance.asset, layer, frame.dt_s * playback.speed_scale);
          apply_animation(*instance.asset, layer.animation, layer.time, instance.poses);
        }
        ++instance.pose_version;
      });
}

void update_asset_hierarchy(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<AssetInstance>().each([](ecs::Entity, AssetInstance& instance) {
    if (instance.world_version == instance.pose_version && !instance.world.empty()) return;
    compute_world_matrices(instance.order, instance.poses, instance.world);
    instance.world_version = instance.pose_version;
  });
}

void update_skin_palettes(ecs::Registry& registry, ecs::CommandBuffer&, const ecs::FrameContext&) {
  registry.view<const AssetInstance, SkinPalettes>().each(
      [](ecs::Entity, const AssetInstance& instance, SkinPalettes& palettes) {
        if (palettes.pose_version == instance.world_version) return;
        for (size_t s = 0; s < instance.asset->skins.size(); ++s)
          compute_joint_matrices(instance.asset->skins[s], instance.world, palettes.by_skin[s]);
        palettes.pose_version = instance.world_version;
      });
}

void register_animation_systems(ecs::Schedule& schedule) {
  schedule.add_system({.name = "animate_assets",
                       .phase = ecs::Phase::Animate,
                       .writes = ecs::components<AnimationPlayback, AssetInstance>(),
                       .run = &animate_assets});
  schedule.add_system({.name = "update_asset_hierarchy",
                       .phase = ecs::Phase::Hierarchy,
                       .writes = ecs::components<AssetInstance>(),
                       .run = &update_asset_hierarchy});
  schedule.add_system({.name = "update_skin_palettes",
                       .phase = ecs::Phase::Hierarchy,
                       .reads = ecs::components<AssetInstance>(),
                       .writes = ecs::components<SkinPalettes>(),
                       .after = {"update_asset_hierarchy"},
                       .run = &update_skin_palettes});
}

}  // namespace penumbra::anim
