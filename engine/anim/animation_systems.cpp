#include "anim/animation_systems.h"

#include "anim/skinning.h"

namespace penumbra::anim {

ecs::Entity instantiate_asset(ecs::Registry& registry, std::shared_ptr<const scene::Asset> asset, int animation) {
  PENUMBRA_ASSERT(asset != nullptr, "instantiate_asset: no asset");
  AssetInstance instance;
  instance.order = make_hierarchy_order(*asset);
  reset_poses(*asset, instance.poses);
  compute_world_matrices(instance.order, instance.poses, instance.world);
  instance.asset = asset;
  const ecs::Entity entity = registry.create();
  if (animation != scene::kNone) registry.add(entity, AnimationPlayback{make_player(*asset, animation), true});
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
        if (!playback.playing) return;
        advance(*instance.asset, playback.player, frame.dt_s);
        sample_player(*instance.asset, playback.player, instance.poses);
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
