#include "anim/skinning.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/assert.h"

namespace penumbra::anim {
namespace {

glm::vec3 safe_normalize(glm::vec3 v) {
  const float len2 = glm::dot(v, v);
  return len2 > 0.0f ? v / std::sqrt(len2) : v;
}

}  // namespace

void compute_joint_matrices(const scene::Skin& skin, std::span<const glm::mat4> world, std::vector<glm::mat4>& out,
                            InverseBind mode) {
  PENUMBRA_ASSERT(skin.inverse_bind.size() == skin.joints.size(),
                  "anim::compute_joint_matrices: skin \"" + skin.name + "\" has " +
                      std::to_string(skin.inverse_bind.size()) + " inverse bind matrices for " +
                      std::to_string(skin.joints.size()) + " joints");
  out.resize(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    PENUMBRA_ASSERT(node >= 0 && static_cast<size_t>(node) < world.size(),
                    "anim::compute_joint_matrices: joint node " + std::to_string(node) + " has no world matrix");
    out[j] = mode == InverseBind::Apply ? world[node] * skin.inverse_bind[j] : world[node];
  }
}

void morph_primitive(const scene::Primitive& prim, std::span<const float> morph_weights, SkinnedVertices& out) {
  out.positions.assign(prim.positions.begin(), prim.positions.end());
  out.normals.assign(prim.normals.begin(), prim.normals.end());
  const size_t targets = std::min(morph_weights.size(), prim.targets.size());
  bool normals_moved = false;
  for (size_t j = 0; j < targets; ++j) {
    const float w = morph_weights[j];
    if (w == 0.0f) continue;
    const scene::MorphTarget& target = prim.targets[j];
    if (!target.positions.empty()) {
      PENUMBRA_ASSERT(target.positions.size() == out.positions.size(),
                      "anim::morph_primitive: target " + std::to_string(j) + " position count mismatch");
      for (size_t v = 0; v < out.positions.size(); ++v) out.positions[v] += w * target.positions[v];
    }
    if (!target.normals.empty() && !out.normals.empty()) {
      PENUMBRA_ASSERT(target.normals.size() == out.normals.size(),
                      "anim::morph_primitive: target " + std::to_string(j) + " normal count mismatch");
      for (size_t v = 0; v < out.normals.size(); ++v) out.normals[v] += w * target.normals[v];
      normals_moved = true;
    }
  }
  if (normals_moved)
    for (glm::vec3& n : out.normals) n = safe_normalize(n);
}

void skin_primitive(const scene::Primitive& prim, std::span<const glm::mat4> joint_matrices,
                    std::span<const float> morph_weights, SkinnedVertices& out) {
  morph_primitive(prim, morph_weights, out);  // morph targets first, in bind space
  if (prim.influence_count == 0) return;
  PENUMBRA_ASSERT(prim.influence_count <= scene::kMaxInfluences, "anim::skin_primitive: influence_count " +
                                                                     std::to_string(prim.influence_count) +
                                                                     " is more than 8");
  PENUMBRA_ASSERT(prim.joints.size() == prim.positions.size() && prim.weights.size() == prim.positions.size(),
                  "anim::skin_primitive: JOINTS/WEIGHTS count differs from POSITION count");
  const bool has_normals = !out.normals.empty();
  for (size_t v = 0; v < out.positions.size(); ++v) {
    glm::mat4 m(0.0f);
    for (uint32_t i = 0; i < prim.influence_count; ++i) {
      const float w = prim.weights[v][i];
      if (w == 0.0f) continue;  // unused slots may hold any joint index
      const uint16_t j = prim.joints[v][i];
      PENUMBRA_ASSERT(j < joint_matrices.size(), "anim::skin_primitive: vertex " + std::to_string(v) +
                                                     " uses joint " + std::to_string(j) + " of " +
                                                     std::to_string(joint_matrices.size()));
      m += w * joint_matrices[j];
    }
    out.positions[v] = glm::vec3(m * glm::vec4(out.positions[v], 1.0f));
    if (has_normals) out.normals[v] = safe_normalize(glm::inverse(glm::transpose(glm::mat3(m))) * out.normals[v]);
  }
}

void world_positions_of_primitive(const scene::Asset& asset, int node, int primitive, std::span<const NodePose> poses,
                                  std::span<const glm::mat4> world, std::vector<glm::vec3>& out, InverseBind mode) {
  PENUMBRA_ASSERT(node >= 0 && static_cast<size_t>(node) < asset.nodes.size() && poses.size() == asset.nodes.size() &&
                      world.size() == asset.nodes.size(),
                  "anim::world_positions_of_primitive: node " + std::to_string(node) + " or pose/world sizes wrong");
  const scene::Node& n = asset.nodes[node];
  PENUMBRA_ASSERT(n.mesh >= 0 && static_cast<size_t>(n.mesh) < asset.meshes.size(),
                  "anim::world_positions_of_primitive: nodes[" + std::to_string(node) + "] has no mesh");
  const scene::Mesh& mesh = asset.meshes[n.mesh];
  PENUMBRA_ASSERT(primitive >= 0 && static_cast<size_t>(primitive) < mesh.primitives.size(),
                  "anim::world_positions_of_primitive: primitive " + std::to_string(primitive) + " out of range");
  const scene::Primitive& prim = mesh.primitives[primitive];
  SkinnedVertices verts;
  if (n.skin != scene::kNone && prim.influence_count > 0) {
    PENUMBRA_ASSERT(static_cast<size_t>(n.skin) < asset.skins.size(), "anim::world_positions_of_primitive: bad skin");
    std::vector<glm::mat4> joints;
    compute_joint_matrices(asset.skins[n.skin], world, joints, mode);
    skin_primitive(prim, joints, poses[node].weights, verts);
    out = std::move(verts.positions);  // joint space is world space: the mesh node's transform is ignored
    return;
  }
  morph_primitive(prim, poses[node].weights, verts);
  out.resize(verts.positions.size());
  for (size_t v = 0; v < verts.positions.size(); ++v)
    out[v] = glm::vec3(world[node] * glm::vec4(verts.positions[v], 1.0f));
}

}  // namespace penumbra::anim
