#include "render/skinning_system.h"

#include "anim/animation_systems.h"

namespace penumbra::render {

void upload_skinned_instance(ecs::Registry& registry, ecs::Entity instance, GpuSkinning& skinning) {
  const scene::Asset& asset = *registry.get<anim::AssetInstance>(instance).asset;
  GpuSkinnedInstance gpu;
  for (int n = 0; n < static_cast<int>(asset.nodes.size()); ++n) {
    const scene::Node& node = asset.nodes[n];
    if (node.mesh == scene::kNone || node.skin == scene::kNone) continue;
    const auto joints = static_cast<uint32_t>(asset.skins[node.skin].joints.size());
    const std::vector<scene::Primitive>& primitives = asset.meshes[node.mesh].primitives;
    for (int p = 0; p < static_cast<int>(primitives.size()); ++p)
      gpu.primitives.push_back({n, p, node.skin, skinning.add_mesh(make_skinned_mesh_data(primitives[p], joints))});
  }
  registry.add(instance, std::move(gpu));
}

std::vector<fg::BufferHandle> add_skinning_for_changed_poses(ecs::Registry& registry, GpuSkinning& skinning,
                                                             fg::FrameGraph& graph, uint32_t slot) {
  std::vector<SkinJob> jobs;
  registry.view<const anim::AssetInstance, const anim::SkinPalettes, GpuSkinnedInstance>().each(
      [&](ecs::Entity, const anim::AssetInstance& instance, const anim::SkinPalettes& palettes,
          GpuSkinnedInstance& gpu) {
        if (palettes.pose_version == gpu.dispatched_version) return;
        for (const SkinnedPrimitiveRef& ref : gpu.primitives)
          jobs.push_back({ref.gpu_mesh, palettes.by_skin[ref.skin], instance.poses[ref.node].weights});
        gpu.dispatched_version = palettes.pose_version;
      });
  // The spans in `jobs` point into the components, which stay put until the
  // pass's setup (inside add_pass) has copied what it needs.
  return skinning.add_pass(graph, slot, jobs);
}

}  // namespace penumbra::render
