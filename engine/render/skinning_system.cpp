#include "render/skinning_system.h"

#include "anim/animation_systems.h"

namespace penumbra::render {

void upload_skinned_instance(ecs::Registry& registry, ecs::Entity instance, GpuSkinning& skinning) {
  const scene::Asset& asset = *registry.get<anim::AssetInstance>(instance).asset;
  GpuSkinnedInstance gpu;
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh == scene::kNone) continue;
    const auto joints = node.skin == scene::kNone ? 0u : static_cast<uint32_t>(asset.skins[node.skin].joints.size());
    const std::vector<scene::Primitive>& primitives = asset.meshes[node.mesh].primitives;
    for (int p = 0; p < static_cast<int>(primitives.size()); ++p) {
      // Morph targets need the pass too (their weights are part of the pose);
      // an unskinned one stays in mesh space and is drawn with the node's matrix.
      if (node.skin == scene::kNone && primitives[p].targets.empty()) continue;
      gpu.primitives.push_back({n, p, node.skin, skinning.add_mesh(make_skinned_mesh_data(primitives[p], joints))});
    }
  }
  registry.add(instance, std::move(gpu));
}

std::vector<fg::BufferHandle> add_skinning_for_changed_poses(ecs::Registry& registry, GpuSkinning& skinning,
                                                             fg::FrameGraph& graph, uint32_t slot) {
  std::vector<SkinJob> jobs;
  registry.view<const anim::AssetInstance, GpuSkinnedInstance>().each(
      [&](ecs::Entity entity, const anim::AssetInstance& instance, GpuSkinnedInstance& gpu) {
        const auto* palettes = registry.try_get<const anim::SkinPalettes>(entity);
        // Palettes carry the pose they were computed from; morph-only assets have none.
        const uint64_t version = palettes ? palettes->pose_version : instance.pose_version;
        if (version == gpu.dispatched_version) return;
        for (const SkinnedPrimitiveRef& ref : gpu.primitives) {
          std::span<const glm::mat4> palette;
          if (ref.skin != scene::kNone) palette = palettes->by_skin.at(static_cast<size_t>(ref.skin));
          jobs.push_back({ref.gpu_mesh, palette, instance.poses[ref.node].weights});
        }
        gpu.dispatched_version = version;
      });
  // The spans in `jobs` point into the components, which stay put until the
  // pass's setup (inside add_pass) has copied what it needs.
  return skinning.add_pass(graph, slot, jobs);
}

}  // namespace penumbra::render
