// Hierarchy order and world matrices (glTF 2.0 §3.5: world = parent * T*R*S).
#include "anim/hierarchy.h"

#include <algorithm>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim_test_support.h"

namespace penumbra::anim {
namespace {

using test_support::AnimTest;

void link(scene::Asset& a, int parent, int child) {
  a.nodes[child].parent = parent;
  a.nodes[parent].children.push_back(child);
}

// A 3-level chain stored leaf first: nodes[0] leaf, nodes[1] root, nodes[2]
// middle (root -> middle -> leaf), plus nodes[3], a second root.
scene::Asset make_chain() {
  scene::Asset a;
  a.source_name = "chain.gltf";
  a.nodes.resize(4);
  link(a, 1, 2);
  link(a, 2, 0);
  a.nodes[1].translation = {1, 0, 0};                                              // root: T(1,0,0)
  a.nodes[2].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));  // middle: 90 deg about Z
  a.nodes[0].translation = {2, 0, 0};                                              // leaf: T(2,0,0) S(2,1,1)
  a.nodes[0].scale = {2, 1, 1};
  a.nodes[3].translation = {0, 0, 7};
  return a;
}

std::vector<NodePose> rest_poses(const scene::Asset& a) {
  std::vector<NodePose> poses;
  reset_poses(a, poses);
  return poses;
}

TEST(HierarchyOrder, ParentsBeforeChildrenWhenFileListsChildrenFirst) {
  const scene::Asset a = make_chain();
  const HierarchyOrder h = make_hierarchy_order(a);
  // Roots in index order (1, then 3), each followed depth-first by its subtree.
  EXPECT_EQ(h.order, (std::vector<int>{1, 2, 0, 3}));
  EXPECT_EQ(h.parent, (std::vector<int>{2, scene::kNone, 1, scene::kNone}));
  auto position = [&](int node) { return std::find(h.order.begin(), h.order.end(), node) - h.order.begin(); };
  for (int n = 0; n < 4; ++n) {
    if (h.parent[n] != scene::kNone) {
      EXPECT_LT(position(h.parent[n]), position(n)) << "node " << n;
    }
  }
}

TEST(WorldMatrices, ThreeLevelChain) {
  const scene::Asset a = make_chain();
  const HierarchyOrder h = make_hierarchy_order(a);
  std::vector<glm::mat4> world;
  compute_world_matrices(h, rest_poses(a), world);
  ASSERT_EQ(world.size(), 4u);
  // Leaf origin: (2,0,0) in the middle's frame, rotated 90 deg about Z ->
  // (0,2,0), plus the root's (1,0,0) -> (1,2,0).
  EXPECT_VEC3_NEAR(glm::vec3(world[0] * glm::vec4(0, 0, 0, 1)), 1, 2, 0, 1e-6);
  // Leaf +X axis: scaled by 2, then rotated onto +Y -> (0,2,0) as a direction.
  EXPECT_VEC3_NEAR(glm::vec3(world[0] * glm::vec4(1, 0, 0, 0)), 0, 2, 0, 1e-6);
  // Leaf +Y axis: scale 1, rotated onto -X.
  EXPECT_VEC3_NEAR(glm::vec3(world[0] * glm::vec4(0, 1, 0, 0)), -1, 0, 0, 1e-6);
  // Middle: origin at the root's (1,0,0).
  EXPECT_VEC3_NEAR(glm::vec3(world[2] * glm::vec4(0, 0, 0, 1)), 1, 0, 0, 1e-6);
  EXPECT_VEC3_NEAR(glm::vec3(world[3] * glm::vec4(0, 0, 0, 1)), 0, 0, 7, 0);
}

TEST(WorldMatrices, LocalIsTranslateRotateScale) {
  // T*R*S applied to (1,0,0): scale 3 -> (3,0,0), rotate 90 about Z -> (0,3,0), translate -> (5,3,0).
  NodePose p;
  p.translation = {5, 0, 0};
  p.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  p.scale = {3, 1, 1};
  EXPECT_VEC3_NEAR(glm::vec3(local_matrix(p) * glm::vec4(1, 0, 0, 1)), 5, 3, 0, 1e-6);
}

TEST(WorldMatrices, MatrixNodeUsesItsMatrixUntilAnimated) {
  // A shear cannot be decomposed into TRS, so the matrix is the truth: the
  // node's TRS (identity here) must not be used while the node is not animated.
  scene::Asset a = make_chain();
  glm::mat4 shear(1.0f);
  shear[1][0] = 1.0f;  // x += y
  a.nodes[3].matrix = shear;
  a.nodes[3].translation = {0, 0, 0};
  const HierarchyOrder h = make_hierarchy_order(a);
  std::vector<NodePose> poses = rest_poses(a);
  std::vector<glm::mat4> world;
  compute_world_matrices(h, poses, world);
  EXPECT_VEC3_NEAR(glm::vec3(world[3] * glm::vec4(0, 1, 0, 1)), 1, 1, 0, 1e-6);
  // Once a channel has written TRS the pose drops the matrix (clip.cpp), and TRS is used.
  poses[3].matrix.reset();
  poses[3].translation = {0, 0, 1};
  compute_world_matrices(h, poses, world);
  EXPECT_VEC3_NEAR(glm::vec3(world[3] * glm::vec4(0, 1, 0, 1)), 0, 1, 1, 1e-6);
}

class HierarchyMisuse : public AnimTest {};

TEST_F(HierarchyMisuse, CycleAsserts) {
  scene::Asset a;
  a.source_name = "cycle.gltf";
  a.nodes.resize(2);
  link(a, 0, 1);
  link(a, 1, 0);
  EXPECT_NE(assert_message([&] { (void)make_hierarchy_order(a); }).find("not reachable from a root"),
            std::string::npos);
}

}  // namespace
}  // namespace penumbra::anim
