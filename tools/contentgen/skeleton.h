// The humanoid skeleton: joints, bind pose, inverse bind matrices and the
// two looping clips ("walk", "idle") sampled as LINEAR keyframes.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace penumbra::contentgen {

enum Joint : int {
  kHips, kSpine, kHead,
  kUpperArmL, kLowerArmL, kUpperArmR, kLowerArmR,
  kUpperLegL, kLowerLegL, kUpperLegR, kLowerLegR,
  kJointCount
};

struct JointDef {
  const char* name;
  int parent;               // -1 for the hips (child of the character's root node)
  glm::vec3 bind_translation;  // local, relative to the parent; bind rotations are identity
};

// The joint table, in index order (parents before children).
const std::vector<JointDef>& joint_defs();

// Joint position relative to the character's root node, in the bind pose.
glm::vec3 bind_position(int joint);

// Column-major inverse bind matrices, one per joint.
std::vector<glm::mat4> inverse_bind_matrices();

// One clip: shared key times; per joint a rotation track; a hips translation track.
struct Clip {
  std::string name;
  std::vector<float> times;
  std::vector<std::vector<glm::quat>> rotations;  // [joint][key]
  std::vector<glm::vec3> hips_translation;        // [key]
};

Clip make_walk_clip();
Clip make_idle_clip();

}  // namespace penumbra::contentgen
