#include "anim/hierarchy.h"

#include <string>

#include "core/assert.h"

namespace penumbra::anim {

HierarchyOrder make_hierarchy_order(const scene::Asset& asset) {
  const int n = static_cast<int>(asset.nodes.size());
  HierarchyOrder h;
  h.parent.resize(asset.nodes.size());
  h.order.reserve(asset.nodes.size());
  std::vector<char> visited(asset.nodes.size(), 0);
  std::vector<int> stack;
  for (int root = 0; root < n; ++root) {
    h.parent[root] = asset.nodes[root].parent;
    if (asset.nodes[root].parent != scene::kNone) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      PENUMBRA_ASSERT(!visited[node], "anim::make_hierarchy_order: " + asset.source_name + ": nodes[" +
                                          std::to_string(node) + "] is reached twice (cycle or two parents)");
      visited[node] = 1;
      h.order.push_back(node);
      const std::vector<int>& children = asset.nodes[node].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) {  // reversed: pop in file order
        const int c = *it;
        PENUMBRA_ASSERT(c >= 0 && c < n && asset.nodes[c].parent == node,
                        "anim::make_hierarchy_order: " + asset.source_name + ": nodes[" + std::to_string(node) +
                            "] lists child " + std::to_string(c) + " whose parent does not point back");
        stack.push_back(c);
      }
    }
  }
  PENUMBRA_ASSERT(h.order.size() == asset.nodes.size(),
                  "anim::make_hierarchy_order: " + asset.source_name + ": " +
                      std::to_string(asset.nodes.size() - h.order.size()) +
                      " nodes are not reachable from a root (a parent cycle)");
  return h;
}

glm::mat4 local_matrix(const NodePose& pose) {
  if (pose.matrix) return *pose.matrix;
  glm::mat4 m = glm::mat4_cast(pose.rotation);  // R
  m[0] *= pose.scale.x;                         // R * S: scale the columns
  m[1] *= pose.scale.y;
  m[2] *= pose.scale.z;
  m[3] = glm::vec4(pose.translation, 1.0f);  // T * R * S
  return m;
}

void compute_world_matrices(const HierarchyOrder& order, std::span<const NodePose> poses,
                            std::vector<glm::mat4>& out) {
  PENUMBRA_ASSERT(poses.size() == order.parent.size(),
                  "anim::compute_world_matrices: " + std::to_string(poses.size()) + " poses for " +
                      std::to_string(order.parent.size()) + " nodes");
  out.resize(poses.size());
  for (const int node : order.order) {
    const int parent = order.parent[node];
    const glm::mat4 local = local_matrix(poses[node]);
    out[node] = parent == scene::kNone ? local : out[parent] * local;
  }
}

}  // namespace penumbra::anim
