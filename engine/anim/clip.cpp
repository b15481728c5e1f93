#include "anim/clip.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "anim/sampler.h"
#include "core/assert.h"

namespace penumbra::anim {
namespace {

void check_animation_index(const scene::Asset& asset, int animation, const char* what) {
  PENUMBRA_ASSERT(animation >= 0 && animation < static_cast<int>(asset.animations.size()),
                  std::string(what) + ": animation " + std::to_string(animation) + " out of range (" +
                      asset.source_name + " has " + std::to_string(asset.animations.size()) + ")");
}

}  // namespace

Result<int> find_animation(const scene::Asset& asset, std::string_view name) {
  for (size_t i = 0; i < asset.animations.size(); ++i)
    if (asset.animations[i].name == name) return static_cast<int>(i);
  std::string names;
  for (const scene::Animation& a : asset.animations) names += (names.empty() ? "" : ", ") + ("\"" + a.name + "\"");
  return Error{asset.source_name + ": no animation named \"" + std::string(name) + "\" (it has " +
               (names.empty() ? std::string("none") : names) + ")"};
}

ClipPlayer make_player(const scene::Asset& asset, int animation, float speed, bool loop) {
  check_animation_index(asset, animation, "anim::make_player");
  return ClipPlayer{animation, asset.animations[animation].start_time, speed, loop};
}

void advance(const scene::Asset& asset, ClipPlayer& player, float dt) {
  check_animation_index(asset, player.animation, "anim::advance");
  const scene::Animation& a = asset.animations[player.animation];
  const float start = a.start_time, end = a.end_time, length = end - start;
  float t = player.time + dt * player.speed;
  if (length <= 0.0f) {
    t = start;
  } else if (player.loop) {
    t = std::fmod(t - start, length);  // in (-length, length)
    if (t < 0.0f) t += length;
    t = std::min(start + t, end);  // float rounding may land a hair above end
  } else {
    t = std::clamp(t, start, end);
  }
  player.time = t;
}

void reset_poses(const scene::Asset& asset, std::vector<NodePose>& poses) {
  poses.resize(asset.nodes.size());
  for (size_t i = 0; i < asset.nodes.size(); ++i) {
    const scene::Node& n = asset.nodes[i];
    NodePose& p = poses[i];
    p.translation = n.translation;
    p.rotation = n.rotation;
    p.scale = n.scale;
    p.matrix = n.matrix;
    p.weights.assign(n.morph_weights.begin(), n.morph_weights.end());
  }
}

void apply_animation(const scene::Asset& asset, int animation, float t, std::vector<NodePose>& poses) {
  check_animation_index(asset, animation, "anim::apply_animation");
  PENUMBRA_ASSERT(poses.size() == asset.nodes.size(), "anim::apply_animation: " + std::to_string(poses.size()) +
                                                          " poses for " + std::to_string(asset.nodes.size()) +
                                                          " nodes (call reset_poses first)");
  const scene::Animation& a = asset.animations[animation];
  for (const scene::AnimationChannel& ch : a.channels) {
    PENUMBRA_ASSERT(ch.sampler >= 0 && ch.sampler < static_cast<int>(a.samplers.size()),
                    "anim::apply_animation: channel sampler out of range");
    if (ch.node == scene::kNone) continue;  // glTF allows channels without a target node (extensions)
    PENUMBRA_ASSERT(ch.node >= 0 && ch.node < static_cast<int>(poses.size()),
                    "anim::apply_animation: channel node out of range");
    const scene::AnimationSampler& s = a.samplers[ch.sampler];
    NodePose& p = poses[ch.node];
    switch (ch.path) {
      case scene::AnimationPath::Translation:
        p.translation = sample_vec3(s, t);
        p.matrix.reset();
        break;
      case scene::AnimationPath::Rotation:
        p.rotation = sample_rotation(s, t);
        p.matrix.reset();
        break;
      case scene::AnimationPath::Scale:
        p.scale = sample_vec3(s, t);
        p.matrix.reset();
        break;
      case scene::AnimationPath::Weights:
        sample_weights(s, t, p.weights);
        break;
    }
  }
}

void sample_animation(const scene::Asset& asset, int animation, float t, std::vector<NodePose>& poses) {
  reset_poses(asset, poses);
  apply_animation(asset, animation, t, poses);
}

}  // namespace penumbra::anim
