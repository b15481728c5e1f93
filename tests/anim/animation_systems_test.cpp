// The animation systems on an ECS schedule, with SimpleSkin loaded from the
// real file: the schedule has no conflicts, a playing clip changes the pose and
// the palettes exactly as the plain functions do, a paused one changes
// nothing (so no skinning dispatch would be needed), and a rest instance
// stays put.
#include <gtest/gtest.h>

#include "anim/animation_systems.h"
#include "anim/skinning.h"
#include "scene/gltf_loader.h"

namespace penumbra::anim {
namespace {

std::shared_ptr<const scene::Asset> load_simple_skin() {
  auto loaded = scene::load_gltf(std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/SimpleSkin/glTF/SimpleSkin.gltf");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::make_shared<const scene::Asset>(std::move(loaded).value()) : nullptr;
}

TEST(AnimationSystems, ScheduleHasNoConflicts) {
  ecs::Schedule schedule;
  register_animation_systems(schedule);
  EXPECT_TRUE(schedule.validate().empty()) << schedule.describe();
  EXPECT_EQ(schedule.execution_order(),
            (std::vector<std::string>{"animate_assets", "update_asset_hierarchy", "update_skin_palettes"}));
}

TEST(AnimationSystems, PlayingClipMatchesThePlainFunctionsAndPausedOneStays) {
  const auto asset = load_simple_skin();
  ASSERT_TRUE(asset);
  ecs::Registry registry;
  const ecs::Entity playing = instantiate_asset(registry, asset, 0);
  const ecs::Entity rest = instantiate_asset(registry, asset);
  ecs::Schedule schedule;
  register_animation_systems(schedule);

  // 11 frames of 0.125 s: the clock stands at 1.375 s, between the 90-degree keys.
  for (uint64_t f = 0; f < 11; ++f) schedule.run(registry, {f, 0.125 * static_cast<double>(f + 1), 0.125f});
  const AnimationPlayback& playback = registry.get<AnimationPlayback>(playing);
  EXPECT_NEAR(playback.layers.at(0).time, 1.375f, 1e-5f);

  std::vector<NodePose> poses;
  sample_animation(*asset, 0, playback.layers.at(0).time, poses);
  std::vector<glm::mat4> world, expected;
  compute_world_matrices(make_hierarchy_order(*asset), poses, world);
  compute_joint_matrices(asset->skins[0], world, expected);
  const SkinPalettes& palettes = registry.get<SkinPalettes>(playing);
  ASSERT_EQ(palettes.by_skin.size(), 1u);
  ASSERT_EQ(palettes.by_skin[0].size(), expected.size());
  for (size_t j = 0; j < expected.size(); ++j)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(palettes.by_skin[0][j][c][r], expected[j][c][r], 1e-6f);
  // Joint 1 turned 90 degrees about (0, 1): it takes (0, 2) to (-1, 1).
  const glm::vec4 moved = palettes.by_skin[0][1] * glm::vec4(0, 2, 0, 1);
  EXPECT_NEAR(moved.x, -1.0f, 1e-5f);
  EXPECT_NEAR(moved.y, 1.0f, 1e-5f);

  const uint64_t version = registry.get<AssetInstance>(playing).pose_version;
  EXPECT_EQ(version, 11u);
  EXPECT_EQ(registry.get<AssetInstance>(rest).pose_version, 0u) << "an instance without a clip never changes";

  registry.get<AnimationPlayback>(playing).playing = false;
  schedule.run(registry, {11, 1.5, 0.125f});
  EXPECT_EQ(registry.get<AssetInstance>(playing).pose_version, version) << "a paused clip changes no pose";
  EXPECT_EQ(registry.get<SkinPalettes>(playing).pose_version, version);
}

// Two characters in one file, each with its own walk and idle clips: by
// default each plays its first clip, and both layers move their own nodes.
TEST(AnimationSystems, DefaultClipsPlayOneClipPerCharacterAsLayers) {
  auto loaded = scene::load_gltf(std::string(PENUMBRA_CONTENT_DIR) + "/scene_10k.gltf");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto asset = std::make_shared<const scene::Asset>(std::move(loaded).value());
  const std::vector<int> clips = default_clips(*asset);
  std::vector<std::string> names;
  for (int c : clips) names.push_back(asset->animations[c].name);
  EXPECT_EQ(names, (std::vector<std::string>{"walker/walk", "bystander/walk"}));

  ecs::Registry registry;
  const ecs::Entity scene = instantiate_asset(registry, asset, clips);
  ecs::Schedule schedule;
  register_animation_systems(schedule);
  schedule.run(registry, {0, 0.4, 0.4f});
  std::vector<NodePose> expected;
  reset_poses(*asset, expected);
  apply_animation(*asset, clips[0], asset->animations[clips[0]].start_time + 0.4f, expected);
  apply_animation(*asset, clips[1], asset->animations[clips[1]].start_time + 0.4f, expected);
  const AssetInstance& instance = registry.get<AssetInstance>(scene);
  int moved = 0;
  for (size_t n = 0; n < expected.size(); ++n) {
    EXPECT_NEAR(glm::length(instance.poses[n].translation - expected[n].translation), 0.0f, 1e-6f) << n;
    EXPECT_NEAR(std::abs(glm::dot(instance.poses[n].rotation, expected[n].rotation)), 1.0f, 1e-6f) << n;
    moved += glm::length(expected[n].translation - asset->nodes[n].translation) > 1e-4f;
  }
  EXPECT_GE(moved, 2) << "both characters' roots walk";
}

TEST(AnimationSystems, DefaultClipsOfOneCharacterIsItsFirstClip) {
  auto loaded = scene::load_gltf(std::string(PENUMBRA_SHARED_DIR) + "/gltf-samples/CesiumMan/glTF-Binary/CesiumMan.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(default_clips(loaded.value()), std::vector<int>{0});
}

}  // namespace
}  // namespace penumbra::anim
