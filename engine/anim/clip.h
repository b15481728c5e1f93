#pragma once
// Clip playback (glTF 2.0 §3.11): choosing an animation, advancing its clock
// with looping or clamping over [start_time, end_time], and sampling every
// channel into a per-node pose array.
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/result.h"
#include "scene/asset.h"

namespace penumbra::anim {

// The local state of one node: TRS and morph weights. Starts as the node's
// rest values; `matrix` holds the node's own matrix while no channel has
// written its TRS (glTF: a node with `matrix` is not animated), and is cleared
// by the first translation/rotation/scale channel that targets the node.
struct NodePose {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  std::optional<glm::mat4> matrix;
  std::vector<float> weights;  // morph weights (node.weights, else the mesh's defaults)
};

struct ClipPlayer {
  int animation = scene::kNone;  // index into Asset::animations
  float time = 0.0f;             // seconds, in the animation's own clock ([start_time, end_time])
  float speed = 1.0f;            // negative plays backwards
  bool loop = true;              // false: clamps at the ends
};

// Index of the first animation called `name`, or an error naming the file.
Result<int> find_animation(const scene::Asset& asset, std::string_view name);

// A player for animation `animation` at its start time. Asserts the index.
ClipPlayer make_player(const scene::Asset& asset, int animation, float speed = 1.0f, bool loop = true);

// time += dt * speed, then wrapped into [start_time, end_time] when looping
// (in either direction) or clamped to it when not.
void advance(const scene::Asset& asset, ClipPlayer& player, float dt);

// The rest pose of every node, from Node::translation/rotation/scale/matrix/
// morph_weights. `poses` is resized to asset.nodes.size().
void reset_poses(const scene::Asset& asset, std::vector<NodePose>& poses);

// Writes the channels of `animation` at time t into the poses of the nodes
// they target (others are left as they are, so clips on disjoint nodes can be
// layered). `poses` must have one entry per node.
void apply_animation(const scene::Asset& asset, int animation, float t, std::vector<NodePose>& poses);

// reset_poses, then apply_animation: the pose of the whole asset at time t.
void sample_animation(const scene::Asset& asset, int animation, float t, std::vector<NodePose>& poses);

// sample_animation at the player's clock.
inline void sample_player(const scene::Asset& asset, const ClipPlayer& player, std::vector<NodePose>& poses) {
  sample_animation(asset, player.animation, player.time, poses);
}

}  // namespace penumbra::anim
