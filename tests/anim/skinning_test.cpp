// Skins (glTF 2.0 §3.7.3): joint matrices, CPU skinning with morphs first,
// and world positions, checked against hand computations.
#include "anim/skinning.h"

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/clip.h"
#include "anim/hierarchy.h"
#include "anim_test_support.h"

namespace penumbra::anim {
namespace {

using scene::Interpolation;
using test_support::AnimTest;
using test_support::make_sampler;

// The structure and numbers of glTF-Sample-Models' SimpleSkin (copied from
// its .gltf and .bin files): node 0 holds mesh 0 and skin 0; node 1 is joint
// 0 at the origin with child node 2, joint 1, at T(0,1,0). Ten vertices in a
// 1 x 2 strip, (+-0.5, 0 / 0.5 / 1 / 1.5 / 2); joint-1 weights 0, 0, 0.25,
// 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1 (joint 0 takes the rest). Inverse bind
// matrices: identity and T(0,-1,0), the inverses of the joints' bind world
// transforms. One LINEAR rotation channel on node 2 with keys every 0.5 s.
scene::Asset make_simple_skin() {
  scene::Asset a;
  a.source_name = "SimpleSkin (hand-built)";
  a.nodes.resize(3);
  a.nodes[0].mesh = 0;
  a.nodes[0].skin = 0;
  a.nodes[1].children = {2};
  a.nodes[2].parent = 1;
  a.nodes[2].translation = {0, 1, 0};
  a.scene_roots = {0, 1};

  scene::Primitive prim;
  const float w1[10] = {0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1};
  for (int v = 0; v < 10; ++v) {
    prim.positions.push_back({v % 2 == 0 ? -0.5f : 0.5f, 0.5f * static_cast<float>(v / 2), 0.0f});
    prim.joints.push_back({0, static_cast<uint16_t>(w1[v] > 0 ? 1 : 0), 0, 0, 0, 0, 0, 0});
    prim.weights.push_back({1.0f - w1[v], w1[v], 0, 0, 0, 0, 0, 0});
  }
  prim.influence_count = 4;
  prim.indices = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4, 4, 5, 7, 4, 7, 6, 6, 7, 9, 6, 9, 8};
  a.meshes.push_back({"strip", {prim}, {}});

  scene::Skin skin;
  skin.joints = {1, 2};
  skin.inverse_bind = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))};
  a.skins.push_back(skin);

  // Rotation keys (x,y,z,w) about Z: 0, 45, 90, 90, 45, 0, 0, -45, -90, -90, -45, 0 degrees.
  const float z[12] = {0, 0.383f, 0.707f, 0.707f, 0.383f, 0, 0, -0.383f, -0.707f, -0.707f, -0.383f, 0};
  const float w[12] = {1, 0.924f, 0.707f, 0.707f, 0.924f, 1, 1, 0.924f, 0.707f, 0.707f, 0.924f, 1};
  std::vector<float> times, values;
  for (int k = 0; k < 12; ++k) {
    times.push_back(0.5f * static_cast<float>(k));
    values.insert(values.end(), {0.0f, 0.0f, z[k], w[k]});
  }
  scene::Animation anim;
  anim.samplers.push_back(make_sampler(Interpolation::Linear, 4, times, values));
  anim.channels.push_back({0, 2, scene::AnimationPath::Rotation});
  anim.start_time = 0.0f;
  anim.end_time = 5.5f;
  a.animations.push_back(anim);
  return a;
}

// The hand computation. Joint 0 never moves and its IBM is identity, so its
// joint matrix is I. Joint 1's is T(0,1,0) R(theta) T(0,-1,0): a rotation by
// theta about the point (0,1) (its bind position). A vertex with weight w on
// joint 1 therefore goes to (1-w) p + w rot_about_(0,1)(p), written out:
glm::vec3 hand_vertex(glm::vec3 p, float w, float theta) {
  const float rx = p.x, ry = p.y - 1.0f;  // relative to the joint at y = 1
  const glm::vec3 rotated(rx * std::cos(theta) - ry * std::sin(theta),
                          rx * std::sin(theta) + ry * std::cos(theta) + 1.0f, p.z);
  return (1.0f - w) * p + w * rotated;
}

// Poses, world matrices and world positions of the strip at time t.
std::vector<glm::vec3> skinned_at(const scene::Asset& a, float t, InverseBind mode = InverseBind::Apply) {
  std::vector<NodePose> poses;
  sample_animation(a, 0, t, poses);
  std::vector<glm::mat4> world;
  compute_world_matrices(make_hierarchy_order(a), poses, world);
  std::vector<glm::vec3> out;
  world_positions_of_primitive(a, 0, 0, poses, world, out, mode);
  return out;
}

// Largest distance from the hand-computed strip at angle theta.
float max_error(const scene::Asset& a, const std::vector<glm::vec3>& got, float theta) {
  const scene::Primitive& prim = a.meshes[0].primitives[0];
  float worst = 0.0f;
  for (size_t v = 0; v < got.size(); ++v)
    worst = std::max(worst, glm::length(got[v] - hand_vertex(prim.positions[v], prim.weights[v][1], theta)));
  return worst;
}

// Angle of the stored key (0,0,0.383,0.924): 2 atan2(0.383, 0.924), ~45.02 deg.
const float kKey45 = 2.0f * std::atan2(0.383f, 0.924f);

TEST(SimpleSkin, MatchesHandComputationOverTheClip) {
  const scene::Asset a = make_simple_skin();
  // t = 0: first key, identity: the bind pose.
  EXPECT_LT(max_error(a, skinned_at(a, 0.0f), 0.0f), 1e-6f);
  // t = 0.25: halfway between 0 and the 45-degree key: slerp gives half its angle.
  EXPECT_LT(max_error(a, skinned_at(a, 0.25f), 0.5f * kKey45), 1e-5f);
  // t = 1.375: between the two 90-degree keys (1.0 s and 1.5 s).
  const std::vector<glm::vec3> at90 = skinned_at(a, 1.375f);
  EXPECT_LT(max_error(a, at90, glm::radians(90.0f)), 1e-5f);
  // Written out: vertex 8 (-0.5, 2), weight 1: relative (-0.5, 1) -> (-1, -0.5) -> (-1, 0.5).
  EXPECT_VEC3_NEAR(at90[8], -1.0f, 0.5f, 0.0f, 1e-5);
  // Vertex 9 (0.5, 2): relative (0.5, 1) -> (-1, 0.5) -> (-1, 1.5).
  EXPECT_VEC3_NEAR(at90[9], -1.0f, 1.5f, 0.0f, 1e-5);
  // Vertex 4 (-0.5, 1), weights 0.5/0.5: 0.5 (-0.5, 1) + 0.5 (0, 0.5) = (-0.25, 0.75).
  EXPECT_VEC3_NEAR(at90[4], -0.25f, 0.75f, 0.0f, 1e-5);
  // t = 2.75: between two identity keys: bind pose again.
  EXPECT_LT(max_error(a, skinned_at(a, 2.75f), 0.0f), 1e-6f);
  // t = 4.25: between the two -90-degree keys.
  EXPECT_LT(max_error(a, skinned_at(a, 4.25f), glm::radians(-90.0f)), 1e-5f);
}

TEST(SimpleSkin, SkippingInverseBindFailsTheHandCheck) {
  // Without the IBM, joint 1's matrix is T(0,1,0) R: at t = 0 vertex 9
  // (0.5, 2) goes to (0.5, 3), a whole unit off. The hand check must catch it.
  const scene::Asset a = make_simple_skin();
  const std::vector<glm::vec3> broken = skinned_at(a, 0.0f, InverseBind::SkipForDebug);
  EXPECT_VEC3_NEAR(broken[9], 0.5f, 3.0f, 0.0f, 1e-6);
  EXPECT_GT(max_error(a, broken, 0.0f), 0.5f);
  EXPECT_GT(max_error(a, skinned_at(a, 1.375f, InverseBind::SkipForDebug), glm::radians(90.0f)), 0.5f);
}

TEST(SimpleSkin, MeshNodeTransformIsIgnored) {
  // glTF: skinned vertices are in the joints' space; the node that holds the
  // mesh contributes nothing. A big translation/rotation/scale on it must not move them.
  scene::Asset a = make_simple_skin();
  a.nodes[0].translation = {100, -50, 25};
  a.nodes[0].rotation = glm::angleAxis(1.0f, glm::normalize(glm::vec3(1, 2, 3)));
  a.nodes[0].scale = {3, 3, 3};
  EXPECT_LT(max_error(a, skinned_at(a, 1.375f), glm::radians(90.0f)), 1e-5f);
}

TEST(Unskinned, NodeWorldTimesMorphedPosition) {
  // One vertex (1,0,0) with one target (0,2,0) at weight 0.5 -> (1,1,0);
  // the node is at T(100,0,0) R(90 about Z): (1,1,0) -> (-1,1,0) -> (99,1,0).
  scene::Asset a;
  a.nodes.resize(1);
  a.nodes[0].mesh = 0;
  a.nodes[0].translation = {100, 0, 0};
  a.nodes[0].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  a.nodes[0].morph_weights = {0.5f};
  scene::Primitive prim;
  prim.positions = {{1, 0, 0}};
  prim.targets.push_back({{{0, 2, 0}}, {}, {}});
  a.meshes.push_back({"m", {prim}, {0.5f}});
  std::vector<NodePose> poses;
  reset_poses(a, poses);
  std::vector<glm::mat4> world;
  compute_world_matrices(make_hierarchy_order(a), poses, world);
  std::vector<glm::vec3> out;
  world_positions_of_primitive(a, 0, 0, poses, world, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_VEC3_NEAR(out[0], 99, 1, 0, 1e-5);
}

// One vertex, one joint slot used: the joint matrix `m` with weight 1.
scene::Primitive one_vertex(glm::vec3 p, glm::vec3 n) {
  scene::Primitive prim;
  prim.positions = {p};
  prim.normals = {n};
  prim.joints = {{0, 0, 0, 0, 0, 0, 0, 0}};
  prim.weights = {{1, 0, 0, 0, 0, 0, 0, 0}};
  prim.influence_count = 4;
  return prim;
}

TEST(SkinPrimitive, MorphsBeforeSkinning) {
  // p = (1,0,0), target +(0,1,0), weight 1; joint = R(90 about Z).
  // Morph then skin: R (1,1,0) = (-1,1,0). Skin then morph would give
  // R (1,0,0) + (0,1,0) = (0,2,0).
  // Normal n = (1,0,0), target +(-1,1,0): (0,1,0) -> R -> (-1,0,0)
  // (skin-then-morph: (0,1,0) + (-1,1,0) = (-1,2,0)/sqrt 5).
  scene::Primitive prim = one_vertex({1, 0, 0}, {1, 0, 0});
  prim.targets.push_back({{{0, 1, 0}}, {{-1, 1, 0}}, {}});
  const glm::mat4 joint = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1));
  const float weights[1] = {1.0f};
  SkinnedVertices out;
  skin_primitive(prim, std::span<const glm::mat4>(&joint, 1), weights, out);
  EXPECT_VEC3_NEAR(out.positions[0], -1, 1, 0, 1e-6);
  EXPECT_VEC3_NEAR(out.normals[0], -1, 0, 0, 1e-6);
}

TEST(SkinPrimitive, NormalsUseInverseTransposeAndAreRenormalized) {
  // Joint = S(2,1,1). A surface with normal (1,1,0)/sqrt2 (the plane x + y = c)
  // becomes 2x' ... i.e. x'/2 + y = c, normal (0.5,1,0)/|.| = (0.4472, 0.8944).
  // Transforming the normal like a position would give (0.8944, 0.4472).
  const float r = std::sqrt(0.5f);
  const scene::Primitive prim = one_vertex({1, 1, 0}, {r, r, 0});
  const glm::mat4 joint = glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
  SkinnedVertices out;
  skin_primitive(prim, std::span<const glm::mat4>(&joint, 1), {}, out);
  EXPECT_VEC3_NEAR(out.positions[0], 2, 1, 0, 1e-6);
  EXPECT_VEC3_NEAR(out.normals[0], 0.4472136f, 0.8944272f, 0, 1e-6);
}

TEST(SkinPrimitive, EightInfluences) {
  // Joint j is T(j+1, 0, 0); weights 0.3 0.2 0.1 0.1 0.1 0.1 0.05 0.05 (sum 1).
  // p = (0,1,0): x = 0.3*1 + 0.2*2 + 0.1*(3+4+5+6) + 0.05*(7+8) = 0.3+0.4+1.8+0.75 = 3.25;
  // using only the first four slots would give 1.4.
  scene::Primitive prim = one_vertex({0, 1, 0}, {0, 0, 1});
  prim.joints = {{0, 1, 2, 3, 4, 5, 6, 7}};
  prim.weights = {{0.3f, 0.2f, 0.1f, 0.1f, 0.1f, 0.1f, 0.05f, 0.05f}};
  prim.influence_count = 8;
  std::vector<glm::mat4> joints;
  for (int j = 0; j < 8; ++j)
    joints.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(j + 1), 0, 0)));
  SkinnedVertices out;
  skin_primitive(prim, joints, {}, out);
  EXPECT_VEC3_NEAR(out.positions[0], 3.25f, 1, 0, 1e-5);
  EXPECT_VEC3_NEAR(out.normals[0], 0, 0, 1, 1e-6);  // translations leave normals alone
  // And influence_count 4 really ignores slots 4..7.
  prim.influence_count = 4;
  skin_primitive(prim, joints, {}, out);
  EXPECT_NEAR(out.positions[0].x, 1.4f, 1e-5);
}

TEST(JointMatrices, WorldTimesInverseBind) {
  const scene::Asset a = make_simple_skin();
  std::vector<NodePose> poses;
  sample_animation(a, 0, 1.375f, poses);
  std::vector<glm::mat4> world, joints;
  compute_world_matrices(make_hierarchy_order(a), poses, world);
  compute_joint_matrices(a.skins[0], world, joints);
  ASSERT_EQ(joints.size(), 2u);
  // Joint 1 fixes its own bind position (0,1,0) and turns (0,2,0) to (-1,1,0).
  EXPECT_VEC3_NEAR(glm::vec3(joints[1] * glm::vec4(0, 1, 0, 1)), 0, 1, 0, 1e-5);
  EXPECT_VEC3_NEAR(glm::vec3(joints[1] * glm::vec4(0, 2, 0, 1)), -1, 1, 0, 1e-5);
}

TEST(SkinPrimitive, ZeroWeightSlotsIgnoreTheirJointIndex) {
  // An unused slot (weight 0) may carry any joint index; it must neither
  // contribute nor be looked up. Joint 200 does not exist here.
  scene::Primitive prim = one_vertex({1, 2, 3}, {0, 0, 1});
  prim.joints = {{0, 200, 0, 0, 0, 0, 0, 0}};
  const glm::mat4 joint = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
  SkinnedVertices out;
  skin_primitive(prim, std::span<const glm::mat4>(&joint, 1), {}, out);
  EXPECT_VEC3_NEAR(out.positions[0], 2, 2, 3, 1e-6);
}

class SkinMisuse : public AnimTest {};

TEST_F(SkinMisuse, JointIndexOutOfRangeAsserts) {
  scene::Primitive prim = one_vertex({0, 0, 0}, {0, 0, 1});
  prim.joints = {{3, 0, 0, 0, 0, 0, 0, 0}};
  const glm::mat4 joint(1.0f);
  SkinnedVertices out;
  EXPECT_NE(assert_message([&] { skin_primitive(prim, std::span<const glm::mat4>(&joint, 1), {}, out); })
                .find("uses joint 3 of 1"),
            std::string::npos);
}

}  // namespace
}  // namespace penumbra::anim
