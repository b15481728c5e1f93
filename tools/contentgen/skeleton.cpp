#include "skeleton.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra::contentgen {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kFps = 30.0f;

glm::quat axis_angle(float radians, glm::vec3 axis) {
  return glm::normalize(glm::angleAxis(radians, axis));
}

const glm::vec3 kX{1.0f, 0.0f, 0.0f};
const glm::vec3 kY{0.0f, 1.0f, 0.0f};
const glm::vec3 kZ{0.0f, 0.0f, 1.0f};

// Keys at kFps over `duration` seconds; the last key repeats the first so the clip loops.
Clip sample_clip(const char* name, float duration,
                 void (*pose)(float phase, std::vector<glm::quat>& rot, glm::vec3& hips)) {
  Clip clip;
  clip.name = name;
  clip.rotations.assign(kJointCount, {});
  const int keys = static_cast<int>(std::lround(duration * kFps));
  for (int k = 0; k <= keys; ++k) {
    const float t = static_cast<float>(k) / kFps;
    const float phase = 2.0f * kPi * static_cast<float>(k % keys) / static_cast<float>(keys);
    std::vector<glm::quat> rot(kJointCount, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
    glm::vec3 hips = joint_defs()[kHips].bind_translation;
    pose(phase, rot, hips);
    clip.times.push_back(t);
    for (int j = 0; j < kJointCount; ++j) clip.rotations[static_cast<size_t>(j)].push_back(rot[static_cast<size_t>(j)]);
    clip.hips_translation.push_back(hips);
  }
  return clip;
}

// Two strides per clip: the phase runs twice round the gait cycle.
void walk_pose(float phase, std::vector<glm::quat>& rot, glm::vec3& hips) {
  const float s = std::sin(2.0f * phase);
  const float c = std::cos(2.0f * phase);
  const float knee_l = 0.25f + 0.35f * std::max(0.0f, std::sin(2.0f * phase + 0.8f));
  const float knee_r = 0.25f + 0.35f * std::max(0.0f, std::sin(2.0f * phase + 0.8f + kPi));
  rot[kHips] = axis_angle(0.08f * s, kY);
  rot[kSpine] = axis_angle(-0.12f * s, kY) * axis_angle(0.06f, kX);
  rot[kHead] = axis_angle(0.06f * s, kY);
  rot[kUpperLegL] = axis_angle(-0.5f * s, kX);
  rot[kUpperLegR] = axis_angle(0.5f * s, kX);
  rot[kLowerLegL] = axis_angle(knee_l, kX);
  rot[kLowerLegR] = axis_angle(knee_r, kX);
  rot[kUpperArmL] = axis_angle(0.4f * s, kX) * axis_angle(0.08f, kZ);
  rot[kUpperArmR] = axis_angle(-0.4f * s, kX) * axis_angle(-0.08f, kZ);
  rot[kLowerArmL] = axis_angle(-0.35f - 0.15f * s, kX);
  rot[kLowerArmR] = axis_angle(-0.35f + 0.15f * s, kX);
  hips.y += 0.03f * c * c - 0.015f;
}

// Breathing (spine pitch), a slow sway of the hips and a glance of the head.
void idle_pose(float phase, std::vector<glm::quat>& rot, glm::vec3& hips) {
  const float breath = std::sin(2.0f * phase);
  const float sway = std::sin(phase);
  rot[kHips] = axis_angle(0.03f * sway, kZ);
  rot[kSpine] = axis_angle(0.025f * breath, kX) * axis_angle(-0.03f * sway, kZ);
  rot[kHead] = axis_angle(0.2f * std::sin(phase + 0.5f), kY);
  rot[kUpperArmL] = axis_angle(0.12f + 0.02f * breath, kZ);
  rot[kUpperArmR] = axis_angle(-0.12f - 0.02f * breath, kZ);
  rot[kLowerArmL] = axis_angle(-0.15f, kX);
  rot[kLowerArmR] = axis_angle(-0.15f, kX);
  rot[kUpperLegL] = axis_angle(-0.03f * sway, kZ);
  rot[kUpperLegR] = axis_angle(-0.03f * sway, kZ);
  hips.x += 0.02f * sway;
  hips.y += 0.005f * breath;
}

}  // namespace

const std::vector<JointDef>& joint_defs() {
  static const std::vector<JointDef> defs = {
      {"hips", -1, {0.0f, 1.0f, 0.0f}},
      {"spine", kHips, {0.0f, 0.15f, 0.0f}},
      {"head", kSpine, {0.0f, 0.45f, 0.0f}},
      {"upper_arm.L", kSpine, {0.25f, 0.38f, 0.0f}},
      {"lower_arm.L", kUpperArmL, {0.0f, -0.31f, 0.0f}},
      {"upper_arm.R", kSpine, {-0.25f, 0.38f, 0.0f}},
      {"lower_arm.R", kUpperArmR, {0.0f, -0.31f, 0.0f}},
      {"upper_leg.L", kHips, {0.1f, -0.06f, 0.0f}},
      {"lower_leg.L", kUpperLegL, {0.0f, -0.44f, 0.0f}},
      {"upper_leg.R", kHips, {-0.1f, -0.06f, 0.0f}},
      {"lower_leg.R", kUpperLegR, {0.0f, -0.44f, 0.0f}},
  };
  return defs;
}

glm::vec3 bind_position(int joint) {
  glm::vec3 p{0.0f};
  for (int j = joint; j >= 0; j = joint_defs()[static_cast<size_t>(j)].parent)
    p += joint_defs()[static_cast<size_t>(j)].bind_translation;
  return p;
}

std::vector<glm::mat4> inverse_bind_matrices() {
  std::vector<glm::mat4> ibms;
  for (int j = 0; j < kJointCount; ++j)
    ibms.push_back(glm::translate(glm::mat4(1.0f), -bind_position(j)));
  return ibms;
}

Clip make_walk_clip() { return sample_clip("walk", 2.0f, walk_pose); }
Clip make_idle_clip() { return sample_clip("idle", 4.0f, idle_pose); }

}  // namespace penumbra::contentgen
