#pragma once
// World matrices of every node (glTF 2.0 §3.5.2-3.5.3): world = world(parent)
// * local, with local = T * R * S (or the node's matrix while it is not
// animated). Nodes are visited in a flat order computed once per asset in
// which every parent comes before its children, so one forward pass suffices
// whatever order the file's nodes array has.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "anim/clip.h"
#include "scene/asset.h"

namespace penumbra::anim {

struct HierarchyOrder {
  std::vector<int> order;   // node indices, parents before children
  std::vector<int> parent;  // parent of each node (by node index), scene::kNone for roots
};

// Roots (nodes without a parent) in index order, each followed depth-first by
// its subtree in the order of Node::children. Deterministic. Asserts that
// parent/children links agree and every node is reached once (the importer
// has rejected cycles and nodes with two parents).
HierarchyOrder make_hierarchy_order(const scene::Asset& asset);

// T * R * S from the pose, or pose.matrix when it is set.
glm::mat4 local_matrix(const NodePose& pose);

// out[i] = world matrix of node i. `poses` has one entry per node.
void compute_world_matrices(const HierarchyOrder& order, std::span<const NodePose> poses,
                            std::vector<glm::mat4>& out);

}  // namespace penumbra::anim
