#pragma once
// Skins and CPU skinning (glTF 2.0 §3.7.3). A joint matrix is
//   jointMatrix_j = world(joints[j]) * inverseBindMatrix_j
// and a skinned vertex is  v' = sum_i w_i * jointMatrix_{J_i} * v, already in
// world space: the transform of the node that instantiates the skinned mesh
// is ignored ("only the joint transforms are applied"). Morph targets apply
// first, to the bind-pose vertex (§3.7.2.2, then skinning).
//
// This is the reference the GPU skinning pass is checked against.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "anim/clip.h"
#include "scene/asset.h"

namespace penumbra::anim {

// Debug-only switch for the deliberately broken variant that tests use to
// prove the hand checks can fail: world(joint) alone, no inverse bind.
enum class InverseBind : uint8_t { Apply, SkipForDebug };

// out[j] = world[skin.joints[j]] * skin.inverse_bind[j]; out is resized to the
// joint count. `world` holds one matrix per node (compute_world_matrices).
void compute_joint_matrices(const scene::Skin& skin, std::span<const glm::mat4> world, std::vector<glm::mat4>& out,
                            InverseBind mode = InverseBind::Apply);

struct SkinnedVertices {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty when the primitive has none
};

// Morph only: positions/normals += sum_j w_j * targets[j].positions/normals.
// Missing weights (fewer than targets) count as 0; targets without a
// displacement array are skipped. Normals are renormalized.
void morph_primitive(const scene::Primitive& prim, std::span<const float> morph_weights, SkinnedVertices& out);

// Morph, then skin: with M = sum_i w_i * joint_matrices[J_i] over the
// primitive's influence_count (4 or 8) slots, position' = M * p and normal' =
// normalize(inverse(transpose(mat3(M))) * n). An unskinned primitive
// (influence_count 0) is only morphed. Asserts joint indices are in range.
void skin_primitive(const scene::Primitive& prim, std::span<const glm::mat4> joint_matrices,
                    std::span<const float> morph_weights, SkinnedVertices& out);

// World-space positions of asset.meshes[node.mesh].primitives[primitive] as
// node `node` instantiates it in the given pose: skinned (node.skin set and
// the primitive has joints) gives the joint-space result unchanged, the node's
// own world matrix ignored; otherwise world[node] * morphed position. Morph
// weights come from poses[node].weights. `world` is from compute_world_matrices.
void world_positions_of_primitive(const scene::Asset& asset, int node, int primitive, std::span<const NodePose> poses,
                                  std::span<const glm::mat4> world, std::vector<glm::vec3>& out,
                                  InverseBind mode = InverseBind::Apply);

}  // namespace penumbra::anim
