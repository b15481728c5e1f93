// Clip choice, clock advance (looping and clamping) and sampling into poses.
#include "anim/clip.h"

#include <vector>

#include "anim_test_support.h"

namespace penumbra::anim {
namespace {

using scene::AnimationPath;
using scene::Interpolation;
using test_support::AnimTest;
using test_support::make_sampler;

// Four nodes: 0 unanimated with rest TRS, 1 translated by the clip, 2 a matrix
// node left alone, 3 a morphed node (2 weights, rest 0.1 / 0.2).
// Animation "walk" runs 1..3 s; "idle" is a second, unnamed-by-test clip.
scene::Asset make_clip_asset() {
  scene::Asset a;
  a.source_name = "clip_test.gltf";
  a.nodes.resize(4);
  a.nodes[0].translation = {1, 2, 3};
  a.nodes[0].scale = {2, 2, 2};
  a.nodes[1].translation = {9, 9, 9};
  a.nodes[2].matrix = glm::mat4(1.0f);
  (*a.nodes[2].matrix)[3] = glm::vec4(5, 0, 0, 1);
  a.nodes[2].translation = {5, 0, 0};
  a.nodes[3].morph_weights = {0.1f, 0.2f};

  scene::Animation walk;
  walk.name = "walk";
  walk.samplers.push_back(make_sampler(Interpolation::Linear, 3, {1.0f, 3.0f}, {0, 0, 0, 4, 0, 0}));
  walk.samplers.push_back(make_sampler(Interpolation::Linear, 2, {1.0f, 3.0f}, {0, 1, 1, 0}));
  walk.channels.push_back({0, 1, AnimationPath::Translation});
  walk.channels.push_back({1, 3, AnimationPath::Weights});
  walk.start_time = 1.0f;
  walk.end_time = 3.0f;
  scene::Animation idle;
  idle.name = "idle";
  idle.samplers.push_back(make_sampler(Interpolation::Step, 3, {0.0f}, {0, 0, 0}));
  idle.channels.push_back({0, 0, AnimationPath::Scale});
  a.animations = {idle, walk};
  return a;
}

TEST(FindAnimation, ByNameOrError) {
  const scene::Asset a = make_clip_asset();
  const Result<int> walk = find_animation(a, "walk");
  ASSERT_TRUE(walk.ok());
  EXPECT_EQ(walk.value(), 1);
  const Result<int> missing = find_animation(a, "run");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "clip_test.gltf: no animation named \"run\" (it has \"idle\", \"walk\")");
}

TEST(Advance, LoopsOverStartToEnd) {
  const scene::Asset a = make_clip_asset();
  ClipPlayer p = make_player(a, 1);
  EXPECT_EQ(p.time, 1.0f);  // starts at start_time
  advance(a, p, 0.5f);
  EXPECT_NEAR(p.time, 1.5f, 1e-6);
  advance(a, p, 2.5f);  // 1.5 + 2.5 = 4.0 -> wraps by the length 2 -> 2.0
  EXPECT_NEAR(p.time, 2.0f, 1e-6);
  advance(a, p, 5.25f);  // 7.25 -> 1 + fmod(6.25, 2) = 1.25
  EXPECT_NEAR(p.time, 1.25f, 1e-5);
  p.speed = -1.0f;  // backwards: 1.25 - 0.5 = 0.75 -> wraps to 2.75
  advance(a, p, 0.5f);
  EXPECT_NEAR(p.time, 2.75f, 1e-6);
  p.speed = 2.0f;  // 2.75 + 2 * 0.25 = 3.25 -> 1.25
  advance(a, p, 0.25f);
  EXPECT_NEAR(p.time, 1.25f, 1e-6);
}

TEST(Advance, NonLoopingClamps) {
  const scene::Asset a = make_clip_asset();
  ClipPlayer p = make_player(a, 1, 1.0f, false);
  advance(a, p, 10.0f);
  EXPECT_EQ(p.time, 3.0f);
  p.speed = -1.0f;
  advance(a, p, 0.5f);
  EXPECT_NEAR(p.time, 2.5f, 1e-6);
  advance(a, p, 10.0f);
  EXPECT_EQ(p.time, 1.0f);
}

TEST(Advance, ZeroLengthClipStaysAtStart) {
  const scene::Asset a = make_clip_asset();
  ClipPlayer p = make_player(a, 0);  // idle: one key at 0
  advance(a, p, 0.7f);
  EXPECT_EQ(p.time, 0.0f);
}

TEST(SampleAnimation, WritesAnimatedNodesOverRestPose) {
  const scene::Asset a = make_clip_asset();
  std::vector<NodePose> poses;
  ClipPlayer p = make_player(a, find_animation(a, "walk").value());
  advance(a, p, 0.5f);  // t = 1.5: s = 0.25
  sample_player(a, p, poses);
  ASSERT_EQ(poses.size(), 4u);
  // Node 0: rest values.
  EXPECT_VEC3_NEAR(poses[0].translation, 1, 2, 3, 0);
  EXPECT_VEC3_NEAR(poses[0].scale, 2, 2, 2, 0);
  // Node 1: translation keyed 0 -> 4 in x: 1.0 at s = 0.25; its rest (9,9,9) replaced.
  EXPECT_VEC3_NEAR(poses[1].translation, 1, 0, 0, 1e-6);
  EXPECT_FALSE(poses[1].matrix.has_value());
  // Node 2: unanimated matrix node keeps its matrix.
  ASSERT_TRUE(poses[2].matrix.has_value());
  EXPECT_EQ((*poses[2].matrix)[3].x, 5.0f);
  // Node 3: weights (0,1) -> (1,0): (0.25, 0.75) instead of the rest (0.1, 0.2).
  ASSERT_EQ(poses[3].weights.size(), 2u);
  EXPECT_NEAR(poses[3].weights[0], 0.25f, 1e-6);
  EXPECT_NEAR(poses[3].weights[1], 0.75f, 1e-6);

  // Sampling again at another time starts from the rest pose (no leftovers),
  // and times before the clip clamp to its first keys.
  sample_animation(a, 1, -4.0f, poses);
  EXPECT_VEC3_NEAR(poses[1].translation, 0, 0, 0, 0);
  EXPECT_NEAR(poses[3].weights[0], 0.0f, 1e-6);
  reset_poses(a, poses);
  EXPECT_VEC3_NEAR(poses[1].translation, 9, 9, 9, 0);
  EXPECT_NEAR(poses[3].weights[1], 0.2f, 1e-6);
}

TEST(SampleAnimation, AnimatingAMatrixNodeSwitchesItToTrs) {
  scene::Asset a = make_clip_asset();
  a.animations[1].channels[0].node = 2;  // walk now translates the matrix node
  std::vector<NodePose> poses;
  sample_animation(a, 1, 3.0f, poses);
  EXPECT_FALSE(poses[2].matrix.has_value());
  EXPECT_VEC3_NEAR(poses[2].translation, 4, 0, 0, 1e-6);
}

class ClipMisuse : public AnimTest {};

TEST_F(ClipMisuse, BadIndicesAssert) {
  const scene::Asset a = make_clip_asset();
  std::vector<NodePose> poses;
  EXPECT_NE(assert_message([&] { sample_animation(a, 7, 0.0f, poses); }).find("animation 7 out of range"),
            std::string::npos);
  poses.clear();
  EXPECT_NE(assert_message([&] { apply_animation(a, 1, 0.0f, poses); }).find("call reset_poses first"),
            std::string::npos);
}

}  // namespace
}  // namespace penumbra::anim
